#!/usr/bin/env python3
"""Hostile requests against `stp-iwc serve` (defaults: --max-points 10000, --max-body 8 MiB, 16 kB of
headers, --read-timeout 10 s): 2,000 malformed or oversized requests on raw sockets from 16 threads, then
slow clients (one byte a second, for 30 s) while normal requests must still be answered fast, and a small
valid body uploaded slowly (over 12 s) on an otherwise idle server. Python 3
stdlib only; starts and stops the server itself on 127.0.0.1.

  python3 src/test/scripts/serve/hostile.py
  python3 src/test/scripts/serve/hostile.py --count 500 --slow-seconds 10      # shorter

Kinds: random bytes (half-closed or not), garbage request lines, byte-flipped valid requests, a request
line of 100 kB, headers of 1 MB (one value, one name, 10,000 headers), Content-Length of 1 GB with 4 MB
sent, broken Content-Length and chunked framing, 10 million coordinates in a URL and in POST bodies
(declared, chunked, polyline), 10,001 fixes, NaN/Infinity/1e999 and other odd numbers in coordinates
and timestamps (GET and POST, /match and live sessions), JSON nested 100,000 deep, invalid UTF-8 in the
path, query, body, vehicle id and headers, odd methods and protocol versions, pipelining.

Asserts (exit 1 otherwise): never a 500 (nor a 503 but TooBusy; 505 for a bad version is HTTP's own); every request answered or its connection closed within
--bound seconds (read-timeout + 5 s); no body holding 'Exception', 'at io.', '.java', '.jar' or a file path of
the server; the normal requests during the slow clients all 200 Ok and none slower than --fast-ms; the
server alive and /health 200 after, a normal /match still Ok.
"""
import argparse
import json
import os
import random
import re
import socket
import sys
import threading
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as c  # noqa: E402

TRIP = c.REPO / "src/test/resources/io/github/stpiwc/osm/andorra_trip.csv"
FORBIDDEN = [b"Exception", b"at io.", b".java", b".jar", b"\tat ", str(c.REPO).encode(), b"/root/", b"/usr/",
             b"/home/", b"/tmp/", b"root:x:0:0", b"org.eclipse", b"com.fasterxml"]


def trip():
    rows = [line.split(",") for line in TRIP.read_text().splitlines()[1:]]
    return [(float(lon), float(lat), int(t)) for t, lat, lon in rows]


FIX = trip()
MATCH = c.match_path(FIX)
FIXES_BODY = json.dumps({"fixes": [{"lat": lat, "lon": lon, "time": t} for lon, lat, t in FIX]})


def req(method, target, body=b"", headers=(), version="HTTP/1.1", close=True, length=True):
    """The bytes of one request."""
    if isinstance(target, str):
        target = target.encode()
    if isinstance(body, str):
        body = body.encode()
    h = [b"Host: 127.0.0.1"]
    if close:
        h.append(b"Connection: close")
    if body and length:
        h.append(b"Content-Length: %d" % len(body))
    for x in headers:
        h.append(x if isinstance(x, bytes) else x.encode())
    return method.encode() + b" " + target + b" " + version.encode() + b"\r\n" + b"\r\n".join(h) + b"\r\n\r\n" + body


def post_json(target, obj_or_text, **kw):
    body = obj_or_text if isinstance(obj_or_text, (str, bytes)) else json.dumps(obj_or_text)
    kw["headers"] = ["Content-Type: application/json", *kw.get("headers", ())]
    return req("POST", target, body, **kw)


class Case:
    def __init__(self, kind, data, half_close=True, stream=None, note=""):
        self.kind, self.data, self.half_close, self.stream, self.note = kind, data, half_close, stream, note


# --- the cases ------------------------------------------------------------------------------------------

def odd_numbers():
    return ["NaN", "nan", "-NaN", "Infinity", "-Infinity", "inf", "1e999", "-1e999", "1e-999", "1E308", "-0",
            "0x10", "1_0", "+1.5", "1.5.5", "", " ", "1,5", "9" * 400, "0." + "0" * 400 + "1", "1e", "--1",
            "4294967296", "18446744073709551616", "-1", "1.5e10", "１", "٣"]


def cases(rng, count):
    out = []
    add = out.append
    # random bytes
    for i in range(300):
        add(Case("random bytes, half-closed", rng.randbytes(rng.randint(1, 8192)), True))
    for i in range(60):
        add(Case("random bytes + CRLFCRLF, kept open", rng.randbytes(rng.randint(1, 2048)) + b"\r\n\r\n", False))
    for i in range(150):
        junk = bytes(rng.choice(b"abcXYZ/%;:,.?&=\x00\x7f\xff\r\n \t") for _ in range(rng.randint(1, 300)))
        add(Case("garbage request line", b"GET /" + junk + b" HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"))
    # valid requests with flipped bytes
    base = [req("GET", MATCH), post_json("/v1/vehicles/fuzz/fixes", FIXES_BODY),
            post_json("/match/v1/driving", {"coordinates": [[lon, lat] for lon, lat, _ in FIX],
                                            "timestamps": [t for _, _, t in FIX]}),
            req("DELETE", "/v1/vehicles/fuzz"), req("GET", "/metrics")]
    for i in range(300):
        b = bytearray(rng.choice(base))
        for _ in range(rng.randint(1, 8)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        add(Case("byte-flipped valid request", bytes(b)))
    # a request line of 100 kB
    for i in range(15):
        add(Case("request line 100 kB (path)", req("GET", "/match/v1/driving/" + "1.5,42.5;" * 11_200)))
        add(Case("request line 100 kB (query)", req("GET", MATCH + "&radiuses=" + "5;" * 50_000)))
    # headers of 1 MB
    for i in range(10):
        add(Case("one header value of 1 MB", req("GET", "/health", headers=["X-Big: " + "a" * 2**20])))
        add(Case("one header name of 1 MB", req("GET", "/health", headers=["X" * 2**20 + ": 1"])))
        add(Case("10,000 headers (1 MB)", req("GET", "/health", headers=[f"X-H{k}: {'b' * 90}" for k in range(10_000)])))
        add(Case("1 MB of headers, cookie", req("GET", MATCH, headers=["Cookie: " + "c=d; " * 200_000])))
    # Content-Length lies
    chunk = b'{"fixes":[' + b'{"lat":42.5,"lon":1.5,"time":1},' * 2000

    def body_stream(total):
        def gen():
            sent = 0
            while sent < total:
                yield chunk
                sent += len(chunk)
        return gen
    for i in range(8):
        add(Case("Content-Length 1 GB, 4 MB sent", b"POST /v1/vehicles/big/fixes HTTP/1.1\r\nHost: x\r\n"
                 b"Content-Type: application/json\r\nContent-Length: 1073741824\r\n\r\n", stream=body_stream(4 << 20)))
        add(Case("Content-Length 1 GB, 4 MB sent (/match)", b"POST /match/v1/driving HTTP/1.1\r\nHost: x\r\n"
                 b"Content-Type: application/json\r\nContent-Length: 1073741824\r\n\r\n", stream=body_stream(4 << 20)))
    for cl in ["-1", "99999999999999999999999", "1e3", "0x10", " 5", "5, 6", "abc", ""]:
        add(Case(f"Content-Length {cl!r}", b"POST /v1/vehicles/cl/fixes HTTP/1.1\r\nHost: x\r\nConnection: close\r\n"
                 b"Content-Type: application/json\r\nContent-Length: " + cl.encode() + b"\r\n\r\n" + FIXES_BODY.encode()))
    add(Case("two Content-Lengths", b"POST /v1/vehicles/cl/fixes HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\n"
             b"Content-Length: 50\r\nContent-Type: application/json\r\n\r\n" + FIXES_BODY.encode()))
    add(Case("Content-Length and chunked", b"POST /v1/vehicles/cl/fixes HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\n"
             b"Transfer-Encoding: chunked\r\nContent-Type: application/json\r\n\r\n0\r\n\r\n"))
    for size in [b"zz", b"ffffffffffffffff", b"-5", b"7fffffff", b"10;" + b"e" * 100_000, b"1\r\nab", b""]:
        add(Case(f"bad chunk size {size[:20]!r}", b"POST /v1/vehicles/ch/fixes HTTP/1.1\r\nHost: x\r\nConnection: close\r\n"
                 b"Transfer-Encoding: chunked\r\nContent-Type: application/json\r\n\r\n" + size + b"\r\n{}\r\n0\r\n\r\n"))
    add(Case("Transfer-Encoding gzip, chunked", b"POST /v1/vehicles/ch/fixes HTTP/1.1\r\nHost: x\r\nConnection: close\r\n"
             b"Transfer-Encoding: gzip, chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n"))
    add(Case("Content-Encoding gzip of junk", post_json("/v1/vehicles/gz/fixes", b"\x1f\x8b\x08junk",
                                                         headers=["Content-Encoding: gzip"])))

    # 10 million coordinates
    def url_stream(n):
        def gen():
            yield b"GET /match/v1/driving/"
            piece = b"1.5,42.5;" * 10_000
            for _ in range(n // 10_000):
                yield piece
            yield b"1.5,42.5 HTTP/1.1\r\nHost: x\r\n\r\n"
        return gen

    def post_stream(n, chunked):
        def gen():
            piece = b"[1.5,42.5]," * 10_000
            head = b'{"coordinates":['
            total = len(head) + len(piece) * (n // 10_000) + len(b"[1.5,42.5]]}")
            yield (b"POST /match/v1/driving HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                   + (b"Transfer-Encoding: chunked\r\n\r\n" if chunked else b"Content-Length: %d\r\n\r\n" % total))
            parts = [head] + [piece] * (n // 10_000) + [b"[1.5,42.5]]}"]
            for p in parts:
                yield (b"%x\r\n%s\r\n" % (len(p), p)) if chunked else p
            if chunked:
                yield b"0\r\n\r\n"
        return gen
    for i in range(3):
        add(Case("10 M coordinates in the URL (90 MB)", b"", stream=url_stream(10_000_000)))
        add(Case("10 M coordinates, POST, Content-Length (110 MB)", b"", stream=post_stream(10_000_000, False)))
        add(Case("10 M coordinates, POST, chunked (110 MB)", b"", stream=post_stream(10_000_000, True)))
    poly = "_p~iF~ps|U" + "_ulLnnqC" * 900_000  # ~7 MB, 900,001 points
    for i in range(3):
        add(Case("polyline of 900,001 points (7 MB POST)", post_json("/match/v1/driving",
                                                                      '{"coordinates":"polyline(' + poly + ')"}')))
        add(Case("10,001 fixes to a vehicle", post_json(f"/v1/vehicles/many{i}/fixes", {"fixes": [
            {"lat": 42.5 + k * 1e-6, "lon": 1.5, "time": 1_600_000_000 + k} for k in range(10_001)]})))
        add(Case("10,001 coordinates, POST /match", post_json("/match/v1/driving", {"coordinates": [
            [1.5, 42.5 + k * 1e-6] for k in range(10_001)]})))
        add(Case("600 coordinates in the URL (16 kB+)", req("GET", c.match_path(
            [(1.5 + k * 1e-5, 42.5, 1_600_000_000 + k) for k in range(600)]))))
    # odd numbers
    nums = odd_numbers()
    for x in nums:
        add(Case("odd number in GET coordinate", req("GET", f"/match/v1/driving/{x},42.5;1.533,42.6235")))
        add(Case("odd number in GET latitude", req("GET", f"/match/v1/driving/1.5329,{x};1.533,42.6235")))
        add(Case("odd number in GET timestamp", req("GET", f"/match/v1/driving/1.5329,42.6236;1.533,42.6235"
                                                           f"?timestamps=1420070400;{x}")))
        add(Case("odd number in GET radius", req("GET", f"/match/v1/driving/1.5329,42.6236;1.533,42.6235"
                                                        f"?radiuses={x};5")))
        add(Case("odd number in GET waypoints", req("GET", f"/match/v1/driving/1.5329,42.6236;1.533,42.6235"
                                                           f"?waypoints=0;{x}")))
        for key in ("lat", "lon", "time", "speed"):
            fx = {"lat": 42.6236, "lon": 1.5329, "time": 1420070400}
            add(Case(f"odd number in fix {key} (raw JSON)", post_json(f"/v1/vehicles/odd-{key}/fixes",
                     json.dumps({"fixes": [fx]}).replace(json.dumps(fx[key]) if key in fx else "}", x if key in fx
                                                         else f', "speed": {x}}}', 1))))
            add(Case(f"odd number in fix {key} (string)", post_json(f"/v1/vehicles/odds-{key}/fixes",
                     {"fixes": [dict(fx, **{key: x})]})))
        add(Case("odd number in POST /match coordinates", post_json("/match/v1/driving",
                 '{"coordinates":[[%s,42.5],[1.533,42.6235]],"timestamps":[1,2]}' % (x or '""'))))
        add(Case("odd number in POST /match timestamps", post_json("/match/v1/driving",
                 '{"coordinates":[[1.5329,42.6236],[1.533,42.6235]],"timestamps":[1,%s]}' % (x or '""'))))
    for t in ["-999999999-01-01T00:00:00Z", "+999999999-12-31T23:59:59.999999999Z", "2026-13-45T25:61:61Z",
              "2026-12-21T10:00:00", "2026-12-21", "2026-12-21T10:00:00+25:00", "x" * 41, "", "\u0000", "1e999",
              99_999_999_999.999, 1e11, -1e-9, 2**63, 2**64, -2**63]:
        add(Case("odd time in a fix", post_json("/v1/vehicles/oddtime/fixes", {"fixes": [
            {"lat": 42.6236, "lon": 1.5329, "time": t}, {"lat": 42.6235, "lon": 1.533, "time": t}]})))
    for body in ["", "null", "[]", "{}", '{"fixes":null}', '{"fixes":{}}', '{"fixes":[null]}', '{"fixes":[[]]}',
                 '{"fixes":"x"}', '{"fixes":[{}]}', '{"fixes":[1,2,3]}', "\"" + "a" * 100000 + "\"", "{" * 10,
                 '{"fixes":[],"fixes":[]}', '{"fixes":[{"lat":42.5,"lon":1.5,"time":1,"lat":0}]}']:
        add(Case("odd fixes body", post_json("/v1/vehicles/oddbody/fixes", body)))
        add(Case("odd /match body", post_json("/match/v1/driving", body)))
    # deep JSON
    for i in range(4):
        add(Case("JSON arrays nested 100,000 deep (fixes)", post_json("/v1/vehicles/deep/fixes",
                 '{"fixes":' + "[" * 100_000 + "]" * 100_000 + "}")))
        add(Case("JSON objects nested 100,000 deep (fixes)", post_json("/v1/vehicles/deep/fixes",
                 '{"fixes":[{"lat":' + '{"a":' * 100_000 + "1" + "}" * 100_000 + "}]}")))
        add(Case("JSON arrays nested 100,000 deep (/match)", post_json("/match/v1/driving",
                 '{"coordinates":' + "[" * 100_000 + "]" * 100_000 + "}")))
        add(Case("JSON nested 100,000 deep, unclosed", post_json("/match/v1/driving", "[" * 100_000)))
        add(Case("JSON option nested 100,000 deep", post_json("/match/v1/driving",
                 '{"coordinates":[[1.5,42.5],[1.5,42.6]],"radiuses":' + "[" * 100_000 + "]" * 100_000 + "}")))
    # invalid UTF-8
    bad_utf8 = [b"\xff", b"\xfe\xff", b"\xc0\xaf", b"\xed\xa0\x80", b"\xf4\x90\x80\x80", b"\xe2\x82", b"\x80"]
    pct = ["%FF", "%C0%AF", "%ED%A0%80", "%F4%90%80%80", "%E2%82", "%80", "%", "%z", "%0", "%00", "%%"]
    for b in bad_utf8:
        add(Case("invalid UTF-8 raw in the path", b"GET /match/v1/driving/1.5," + b + b"42.5;1.5,42.6 HTTP/1.1\r\n"
                 b"Host: x\r\nConnection: close\r\n\r\n"))
        add(Case("invalid UTF-8 raw in a vehicle id", b"POST /v1/vehicles/v" + b + b"/fixes HTTP/1.1\r\nHost: x\r\n"
                 b"Connection: close\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n" % len(FIXES_BODY)
                 + FIXES_BODY.encode()))
        add(Case("invalid UTF-8 raw in the query", b"GET " + MATCH.encode() + b"&variant=" + b + b" HTTP/1.1\r\n"
                 b"Host: x\r\nConnection: close\r\n\r\n"))
        add(Case("invalid UTF-8 in a header", b"GET /health HTTP/1.1\r\nHost: x\r\nX-A: " + b + b"\r\n"
                 b"Connection: close\r\n\r\n"))
        add(Case("invalid UTF-8 in a JSON string", post_json("/v1/vehicles/u8/fixes",
                 b'{"fixes":[{"lat":42.5,"lon":1.5,"time":"2026' + b + b'"}]}')))
        add(Case("invalid UTF-8 in a JSON key", post_json("/match/v1/driving",
                 b'{"coordinates":[[1.5,42.5],[1.5,42.6]],"k' + b + b'":1}')))
        add(Case("invalid UTF-8 in Content-Type", b"POST /match/v1/driving HTTP/1.1\r\nHost: x\r\nConnection: close\r\n"
                 b"Content-Type: application/json" + b + b"\r\nContent-Length: 2\r\n\r\n{}"))
    for p in pct:
        add(Case("bad %-escape in the path", req("GET", f"/match/v1/driving/1.5,42.5{p};1.5,42.6")))
        add(Case("bad %-escape in a vehicle id", req("DELETE", f"/v1/vehicles/a{p}b")))
        add(Case("bad %-escape in the query", req("GET", MATCH + f"&variant={p}")))
        add(Case("bad %-escape in a query key", req("GET", MATCH + f"&{p}=1")))
    # protocol oddities
    for m in ["BREW", "CONNECT", "TRACE", "OPTIONS", "PATCH", "PUT", "HEAD", "get", "G\x00T", "PRI", "X" * 5000]:
        add(Case(f"method {m[:10]!r}", req(m, MATCH)))
        add(Case(f"method {m[:10]!r} on vehicles", req(m, "/v1/vehicles/m/fixes")))
    for v in ["HTTP/1.0", "HTTP/0.9", "HTTP/2.0", "HTTP/9.9", "HTTP/1.1.1", "http/1.1", "", "HTTP/1.1 extra"]:
        add(Case(f"version {v!r}", req("GET", MATCH, version=v)))
    add(Case("HTTP/0.9 simple request", b"GET /health\r\n"))
    add(Case("HTTP/2 preface", b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + b"\x00" * 100))
    add(Case("TLS client hello", bytes.fromhex("16030100a5010000a10303") + rng.randbytes(160)))
    for target in ["*", "http://127.0.0.1/health", "http://evil.example/health", "//health", "/../../etc/passwd",
                   "/%2e%2e/%2e%2e/etc/passwd", "/match/v1/driving/../../../etc/passwd", "health", "/health?" + "a=b&" * 3000,
                   "/v1/vehicles/" + "a" * 129 + "/fixes", "/v1/vehicles//fixes", "/v1/vehicles/x/fixes/extra",
                   "/match/v1/driving/;;;;", "/match/v1/driving/,", "/match/v2/driving/1,2;3,4", "/match/v1//1,2;3,4",
                   "/match/v1/driving/1.5,42.5;1.5,42.6.flatbuffers", "/match/v1/driving/polyline(" + "?" * 1000 + ")",
                   "/match/v1/driving/polyline(_p~iF~ps|U", MATCH + "&waypoints=0;999999999",
                   MATCH + "&" * 1000, MATCH + "&timestamps=1", "/v1/vehicles/nobody", "/metrics?x=" + "%FF" * 100,
                   "/" + "a/" * 4000]:
        add(Case("odd target", req("GET", target)))
    add(Case("no Host", b"GET /health HTTP/1.1\r\nConnection: close\r\n\r\n"))
    add(Case("two Hosts", b"GET /health HTTP/1.1\r\nHost: a\r\nHost: b\r\nConnection: close\r\n\r\n"))
    add(Case("header without colon", b"GET /health HTTP/1.1\r\nHost: a\r\nNoColon\r\nConnection: close\r\n\r\n"))
    add(Case("NUL in a header", b"GET /health HTTP/1.1\r\nHost: a\r\nX-A: a\x00b\r\nConnection: close\r\n\r\n"))
    add(Case("obs-fold", b"GET /health HTTP/1.1\r\nHost: a\r\nX-A: a\r\n b\r\nConnection: close\r\n\r\n"))
    add(Case("bare LF", b"GET /health HTTP/1.1\nHost: a\nConnection: close\n\n"))
    add(Case("bare CR", b"GET /health HTTP/1.1\rHost: a\rConnection: close\r\r"))
    add(Case("space before colon", b"GET /health HTTP/1.1\r\nHost : a\r\nConnection: close\r\n\r\n"))
    add(Case("Expect 100-continue, 1 GB", b"POST /v1/vehicles/e/fixes HTTP/1.1\r\nHost: a\r\nExpect: 100-continue\r\n"
             b"Content-Type: application/json\r\nContent-Length: 1073741824\r\n\r\n"))
    add(Case("Expect: nonsense", req("GET", "/health", headers=["Expect: 42-nonsense"])))
    add(Case("100 pipelined requests", req("GET", "/health", close=False) * 99 + req("GET", "/health")))
    add(Case("50 pipelined matches", req("GET", MATCH, close=False) * 49 + req("GET", MATCH)))
    add(Case("GET with a body", req("GET", MATCH, body="x" * 5000)))
    add(Case("POST /match with the wrong Content-Type", req("POST", "/match/v1/driving", body="{}",
                                                             headers=["Content-Type: text/plain"])))
    add(Case("fixes out of order", post_json("/v1/vehicles/ooo/fixes", {"fixes": [
        {"lat": 42.5, "lon": 1.5, "time": 20}, {"lat": 42.5, "lon": 1.5, "time": 10}]})))
    add(Case("POST the same vehicle twice in one connection", post_json("/v1/vehicles/twice/fixes", FIXES_BODY, close=False)
             + post_json("/v1/vehicles/twice/fixes", FIXES_BODY)))
    add(Case("partial request line, kept open", b"GET /match/v1/driving/1.5,42.5", False))
    add(Case("partial headers, kept open", b"GET /health HTTP/1.1\r\nHost: x\r\nX-A: b", False))
    add(Case("partial body, kept open", b"POST /v1/vehicles/p/fixes HTTP/1.1\r\nHost: x\r\nContent-Length: 100\r\n"
             b"Content-Type: application/json\r\n\r\n{\"fixes\":", False))
    add(Case("connect and say nothing", b"", False))
    add(Case("connect and close", b"", True))
    # fill up to `count` with more random and byte-flipped ones
    while len(out) < count:
        if rng.random() < 0.5:
            add(Case("random bytes, half-closed", rng.randbytes(rng.randint(1, 8192)), True))
        else:
            b = bytearray(rng.choice(base))
            for _ in range(rng.randint(1, 8)):
                b[rng.randrange(len(b))] = rng.randrange(256)
            add(Case("byte-flipped valid request", bytes(b)))
    if len(out) > count:  # keep every kind: drop random and byte-flipped ones first
        common_kinds = {"random bytes, half-closed", "byte-flipped valid request", "garbage request line"}
        rare = [x for x in out if x.kind not in common_kinds]
        many = [x for x in out if x.kind in common_kinds]
        out = rare[:count] + rng.sample(many, max(0, count - len(rare)))
    return out


# --- sending -------------------------------------------------------------------------------------------------

def parse_first(buf):
    """(status, headers, body) of the first complete response in buf, or None while incomplete."""
    i = buf.find(b"\r\n\r\n")
    if i < 0:
        return None
    head = buf[:i].decode("latin-1")
    m = re.match(r"HTTP/\d\.\d (\d{3})", head)
    if not m:
        return ("not-http", head, b"")
    n = re.search(r"(?im)^content-length:\s*(\d+)", head)
    if n and len(buf) - i - 4 >= int(n.group(1)):
        return (int(m.group(1)), head, buf[i + 4:i + 4 + int(n.group(1))])
    return None


def run_case(port, case, bound):
    """Sends a case; returns (outcome, status, body, seconds, response heads). outcome: 'answered', 'closed'
    (EOF or reset with no answer), 'hang' (neither within bound)."""
    t0 = time.monotonic()
    deadline = t0 + bound
    buf = b""
    s = socket.create_connection((c.HOST, port), timeout=bound)
    sent_error = None
    try:
        try:
            chunks = [case.data] if case.data else []
            if case.stream:
                chunks = [case.data] + list(case.stream()) if case.data else case.stream()
            for ch in chunks:
                if time.monotonic() > deadline:
                    break
                s.settimeout(max(0.1, deadline - time.monotonic()))
                s.sendall(ch)
            if case.half_close:
                s.shutdown(socket.SHUT_WR)
        except (BrokenPipeError, ConnectionResetError, socket.timeout, OSError) as e:
            sent_error = type(e).__name__
        while time.monotonic() < deadline:
            s.settimeout(max(0.05, deadline - time.monotonic()))
            try:
                d = s.recv(65536)
            except socket.timeout:
                break
            except (ConnectionResetError, OSError):
                d = None
            if not d:
                dt = time.monotonic() - t0
                return ("answered" if buf else "closed",) + status_of(buf) + (dt, sent_error)
            buf += d
            if len(buf) > 50 << 20:
                break
            if parse_first(buf) and not case.half_close:
                break  # answered; a kept-open connection may rightly stay open
            if parse_first(buf):
                deadline = min(deadline, time.monotonic() + 2)  # answered: a little longer for more answers or EOF
        dt = time.monotonic() - t0
        if buf and parse_first(buf):
            return ("answered",) + status_of(buf) + (dt, sent_error)
        return ("hang",) + status_of(buf) + (dt, sent_error)
    finally:
        s.close()


def status_of(buf):
    """(first status or None, all bytes after the first head) of what came back."""
    m = re.match(rb"HTTP/\d\.\d (\d{3})", buf)
    return (int(m.group(1)) if m else (None if not buf else "not-http"), buf)


# --- slow clients -------------------------------------------------------------------------------------------------

def slow_client(port, head, drip, seconds, out, key):
    t0 = time.monotonic()
    s = socket.create_connection((c.HOST, port), timeout=5)
    closed_at, answer = None, b""
    try:
        s.sendall(head)
        for k in range(int(seconds)):
            time.sleep(1)
            try:
                s.sendall(drip[k % len(drip):k % len(drip) + 1])
            except OSError:
                closed_at = time.monotonic() - t0
                break
            s.setblocking(False)
            try:
                d = s.recv(65536)
                if d == b"":
                    closed_at = time.monotonic() - t0
                    break
                answer += d
            except BlockingIOError:
                pass
            except OSError:
                closed_at = time.monotonic() - t0
                break
            finally:
                s.setblocking(True)
    finally:
        s.close()
    out[key] = (closed_at, answer[:200])


def slow_whole_body(port, seconds, out):
    """A valid fixes body of 43 bytes sent evenly over `seconds`, then the answer read: a slow upload, not
    an attack; the server is idle otherwise, so it must not be 503 TooBusy."""
    body = b'{"fixes":[{"lat":42.5,"lon":1.5,"time":1}]}'
    s = socket.create_connection((c.HOST, port), timeout=30)
    try:
        s.sendall(b"POST /v1/vehicles/slow-upload/fixes HTTP/1.1\r\nHost: x\r\nConnection: close\r\n"
                  b"Content-Type: application/json\r\nContent-Length: %d\r\n\r\n" % len(body))
        t0 = time.monotonic()
        for i in range(len(body)):
            time.sleep(seconds / len(body))
            s.sendall(body[i:i + 1])
        buf = b""
        while len(buf) < 65536:
            d = s.recv(65536)
            if not d:
                break
            buf += d
        out.append((time.monotonic() - t0, buf))
    except OSError as e:
        out.append((None, repr(e).encode()))
    finally:
        s.close()


def normal_loop(port, seconds, out):
    stop = time.monotonic() + seconds
    n = 0
    while time.monotonic() < stop and n < 100_000:
        n += 1
        t = time.monotonic()
        try:
            st, body = c.request(port, "GET", MATCH, timeout=30)
            code = json.loads(body).get("code")
        except (OSError, ValueError) as e:
            st, code = 0, type(e).__name__
        out.append((time.monotonic() - t, st, code))
        time.sleep(0.05)


def gc_heap(pid, port):
    """Heap in use after a full GC (jcmd GC.run), from /metrics [bytes]; None without jcmd."""
    import subprocess
    try:
        subprocess.run(["jcmd", str(pid), "GC.run"], capture_output=True, timeout=60, check=True)
    except (OSError, subprocess.SubprocessError):
        return None
    time.sleep(0.5)
    return c.metrics(port).get("stpiwc_heap_used_bytes")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--map", default=str(c.ANDORRA_PBF))
    ap.add_argument("--count", type=int, default=2000)
    ap.add_argument("--threads", type=int, default=16)
    ap.add_argument("--bound", type=float, default=15, help="seconds by which each request must be answered or "
                                                            "closed (default 15 = read-timeout 10 + 5)")
    ap.add_argument("--slow", type=int, default=6, help="slow clients (default 6)")
    ap.add_argument("--slow-seconds", type=float, default=30)
    ap.add_argument("--fast-ms", type=float, default=2000, help="slowest a normal request may be during the slow "
                                                                "clients [ms] (default 2000)")
    ap.add_argument("--upload-seconds", type=float, default=12, help="time over which a small valid body is sent "
                                                                      "(default 12: longer than --read-timeout)")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    all_cases = cases(rng, a.count)
    machine = c.machine()
    proc, port = c.start_serve(Path(a.map).resolve(), logfile=c.WORK / "logs/hostile-serve.log")
    failures = []
    outcomes = Counter()
    by_kind = {}
    slowest = (0, None)
    try:
        st, body = c.request(port, "GET", MATCH)  # warm
        rss0 = c.rss_bytes(proc.pid)
        heap0 = gc_heap(proc.pid, port)
        t0 = time.monotonic()
        with ThreadPoolExecutor(a.threads) as ex:
            results = list(ex.map(lambda cs: (cs, run_case(port, cs, a.bound)), all_cases))
        hostile_s = time.monotonic() - t0
        for cs, (outcome, status, buf, dt, sent_error) in results:
            key = f"{outcome} {status}" if outcome == "answered" else outcome
            outcomes[key] += 1
            by_kind.setdefault(cs.kind, Counter())[key] += 1
            if dt > slowest[0]:
                slowest = (dt, cs.kind)
            if outcome == "hang":
                failures.append(f"hang ({dt:.1f} s, nothing within {a.bound} s): {cs.kind}: {cs.data[:120]!r}")
            for m in re.finditer(rb"HTTP/\d\.\d (\d{3})", buf):
                tail = buf[m.end():m.end() + 2000]
                if m.group(1) == b"500" or (m.group(1) == b"503" and b'"TooBusy"' not in tail
                                            and b'"TooManySessions"' not in tail):
                    failures.append(f"{m.group(1).decode()} to {cs.kind}: {cs.data[:200]!r} -> {buf[:400]!r}")
            for f in FORBIDDEN:
                if f in buf:
                    failures.append(f"body holds {f!r}: {cs.kind}: {cs.data[:120]!r} -> {buf[:600]!r}")
        # slow clients in parallel with normal requests
        base = []
        normal_loop(port, 5, base)
        slow_out = {}
        ts = []
        heads = [(b"GET /health HTTP/1.1\r\nHost: x\r\nX-Slow: ", b"abcdefgh"),
                 (b"G", b"ET /health HTTP/1.1\r\nHost: x\r\n\r\n"),
                 (b"POST /v1/vehicles/slow/fixes HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                  b"Content-Length: 1000\r\n\r\n", b'{"fixes":[ ')]
        for k in range(a.slow):
            h, d = heads[k % len(heads)]
            ts.append(threading.Thread(target=slow_client, args=(port, h, d, a.slow_seconds, slow_out, k), daemon=True))
        idle = []
        for k in range(200):
            idle.append(socket.create_connection((c.HOST, port), timeout=5))  # 200 silent connections as well
        normal = []
        for t in ts:
            t.start()
        normal_loop(port, a.slow_seconds, normal)
        for t in ts:
            t.join(a.slow_seconds + 30)
        idle_closed = 0
        for s in idle:
            s.setblocking(False)
            try:
                if s.recv(1) == b"":
                    idle_closed += 1
            except BlockingIOError:
                pass
            except OSError:
                idle_closed += 1
            s.close()
        upload = []
        slow_whole_body(port, a.upload_seconds, upload)
        alive = proc.alive()
        hs, _ = c.request(port, "GET", "/health") if alive else (0, b"")
        ms, mb = c.request(port, "GET", MATCH) if alive else (0, b"{}")
        rss1 = c.rss_bytes(proc.pid) if alive else 0
        heap1 = gc_heap(proc.pid, port) if alive else None
    finally:
        rc = proc.stop()
    log_text = (c.WORK / "logs/hostile-serve.log").read_text(errors="replace")
    internal = log_text.count("internal error")
    print(f"hostile: {len(all_cases)} requests from {a.threads} threads in {hostile_s:.0f} s against serve (defaults); "
          f"nproc {machine['nproc']}, load average {machine['loadavg']} at start, {machine['date']}")
    print("outcomes: " + ", ".join(f"{k}: {v}" for k, v in sorted(outcomes.items(), key=lambda kv: -kv[1])))
    print(f"slowest to be answered or closed: {slowest[0]:.1f} s ({slowest[1]}); bound {a.bound} s")
    print("| kind | n | outcomes |")
    print("|---|---|---|")
    for k, v in by_kind.items():
        print(f"| {k} | {sum(v.values())} | {', '.join(f'{x}: {y}' for x, y in sorted(v.items()))} |")
    bl = [x[0] * 1000 for x in base]
    nl = [x[0] * 1000 for x in normal]
    bad_normal = [x for x in normal if x[1] != 200 or x[2] != "Ok"]
    print(f"normal /match (21 fixes) alone: {len(base)}, p50 {c.percentile(bl, 50):.1f} ms, max {max(bl):.1f} ms; "
          f"with {a.slow} slow clients and 200 silent connections: {len(normal)}, p50 {c.percentile(nl, 50):.1f} ms, "
          f"p99 {c.percentile(nl, 99):.1f} ms, max {max(nl):.1f} ms, not 200 Ok: {len(bad_normal)}")
    for k in sorted(slow_out):
        closed_at, ans = slow_out[k]
        print(f"  slow client {k} ({heads[k % len(heads)][0][:30]!r}...): "
              + (f"closed by the server after {closed_at:.0f} s" if closed_at else f"still open after {a.slow_seconds:.0f} s")
              + (f", answer {ans[:60]!r}" if ans else ""))
    up_s, up = upload[0]
    up_body = up.split(b"\r\n\r\n", 1)[-1][:160].decode(errors="replace")
    up_status = (re.match(rb"HTTP/\d\.\d (\d{3})", up) or [None, b"none"])[1]
    print(f"a 43-byte fixes body sent evenly over {a.upload_seconds:g} s (an idle server otherwise): answered "
          f"{up_status.decode()} after {up_s or 0:.0f} s: {up_body}")
    if up_status == b"503":
        failures.append(f"503 to a body that took {a.upload_seconds:g} s to arrive on an idle server: {up[:400]!r}")
    slow_open = [k for k in slow_out if slow_out[k][0] is None and heads[k % len(heads)][0].startswith(b"POST")]
    if slow_open:
        print(f"NOTE: {len(slow_open)} slow body client(s) at 1 byte/s were still open after {a.slow_seconds:.0f} s "
              f"(--min-data-rate is 4096 bytes/s by default)")
    print(f"silent connections closed by the server within {a.slow_seconds:.0f} s: {idle_closed} of 200")
    print(f"after: server alive {alive}, /health {hs}, /match {ms} {json.loads(mb).get('code') if mb else ''}; "
          f"RSS {rss0 / 2**20:.0f} -> {rss1 / 2**20:.0f} MB; heap after full GC {(heap0 or 0) / 2**20:.1f} -> "
          f"{(heap1 or 0) / 2**20:.1f} MB; 'internal error' lines in its log: {internal}; exit code {rc}")
    if bad_normal:
        failures.append(f"normal requests not 200 Ok during the slow clients: {bad_normal[:5]}")
    if nl and max(nl) > a.fast_ms:
        failures.append(f"a normal request took {max(nl):.0f} ms during the slow clients (> {a.fast_ms:.0f})")
    if not alive or hs != 200 or ms != 200:
        failures.append(f"after: alive {alive}, /health {hs}, /match {ms}")
    if internal:
        failures.append(f"{internal} internal errors in the server log")
    if failures:
        print(f"FAILURES ({len(failures)}):")
        for f in failures[:40]:
            print("  " + f)
        return 1
    print("no 500, no hang, no leak of code or paths; healthy after")
    return 0


if __name__ == "__main__":
    sys.exit(main())
