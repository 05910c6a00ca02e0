#!/usr/bin/env python3
"""Load: 32 concurrent clients for 60 s against `stp-iwc serve --threads 2 --queue 64`, mixing GET /match
(100 fixes of a drive, with timestamps) and live sessions (each client drives a vehicle: POST
/v1/vehicles/{id}/fixes with 1-10 fixes per call, DELETE at the end of its drive, then a new vehicle).
Python 3 stdlib only; starts and stops the server itself on 127.0.0.1.

  python3 src/test/scripts/serve/load.py                    # 32 clients, 60 s, 30 % of calls /match

Reports requests and answers by status per request type, p50/p99 latency, the server's resident memory
(VmRSS of the java process, sampled each second) and heap (stpiwc_heap_used_bytes of /metrics, sampled;
and after a full GC by jcmd before and after the load). Exits non-zero on any 500, any 503 whose code is
not TooBusy, a broken connection, or a server that is not healthy after.
"""
import argparse
import http.client
import json
import os
import random
import subprocess
import sys
import threading
import time
from collections import Counter, defaultdict
from datetime import datetime, timezone
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as c  # noqa: E402


def iso(t):
    return datetime.fromtimestamp(t, timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def gc_heap(pid, port):
    """Heap in use after a full GC (jcmd GC.run), from /metrics [bytes]; None without jcmd."""
    try:
        subprocess.run(["jcmd", str(pid), "GC.run"], capture_output=True, timeout=60, check=True)
    except (OSError, subprocess.SubprocessError):
        return None
    time.sleep(0.5)
    return c.metrics(port).get("stpiwc_heap_used_bytes")


class Client(threading.Thread):
    def __init__(self, k, port, drives, windows, stop_at, match_share, max_requests):
        super().__init__(daemon=True)
        self.k, self.port, self.drives, self.windows = k, port, drives, windows
        self.stop_at, self.match_share, self.max_requests = stop_at, match_share, max_requests
        self.rng = random.Random(1000 + k)
        self.results = []  # (type, latency_s, status, code)
        self.vehicles = 0
        self.live = None  # (id, fixes, next index, iso?)
        self.bad_bodies = []

    def new_vehicle(self):
        d = self.drives[self.rng.randrange(len(self.drives))]
        n = self.rng.randint(50, min(300, len(d)))
        s = self.rng.randrange(0, len(d) - n + 1)
        self.vehicles += 1
        self.live = (f"c{self.k}-v{self.vehicles}", d[s:s + n], 0, self.vehicles % 2 == 0)

    def call(self, conn, kind, method, path, body=None):
        headers = {"Content-Type": "application/json"} if body is not None else {}
        t = time.monotonic()
        try:
            conn.request(method, path, body=body, headers=headers)
            r = conn.getresponse()
            data = r.read()
        except (OSError, http.client.HTTPException) as e:
            self.results.append((kind, time.monotonic() - t, 0, "conn:" + type(e).__name__))
            conn.close()
            return None, None
        lat = time.monotonic() - t
        try:
            j = json.loads(data)
            code = j.get("code", "Ok" if r.status == 200 else "?")
        except ValueError:
            j, code = None, "not-json"
        self.results.append((kind, lat, r.status, code))
        if (r.status >= 500 and not (r.status == 503 and code == "TooBusy")) or j is None:
            self.bad_bodies.append((kind, method, path[:200], r.status, data[:300]))
        if r.will_close:
            conn.close()
        return r.status, j

    def run(self):
        conn = http.client.HTTPConnection(c.HOST, self.port, timeout=60)
        n = 0
        while time.monotonic() < self.stop_at and n < self.max_requests:
            n += 1
            if self.rng.random() < self.match_share:
                w = self.windows[self.rng.randrange(len(self.windows))]
                self.call(conn, "match", "GET", c.match_path(w))
                continue
            if self.live is None:
                self.new_vehicle()
            vid, fixes, i, use_iso = self.live
            if i >= len(fixes):
                self.call(conn, "delete", "DELETE", f"/v1/vehicles/{vid}")
                self.live = None
                continue
            k = self.rng.randint(1, 10)
            batch = fixes[i:i + k]
            body = json.dumps({"fixes": [{"lat": lat, "lon": lon, "time": iso(t) if use_iso else t}
                                         for lon, lat, t in batch]})
            status, _ = self.call(conn, "post", "POST", f"/v1/vehicles/{vid}/fixes", body)
            if status == 200:
                self.live = (vid, fixes, i + k, use_iso)
            # on a 503 the same fixes are sent again next time
        if self.live is not None:  # finish the vehicle: not timed against the deadline
            self.call(conn, "delete", "DELETE", f"/v1/vehicles/{self.live[0]}")
        conn.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--map", default=str(c.ANDORRA_PBF))
    ap.add_argument("--clients", type=int, default=32)
    ap.add_argument("--seconds", type=float, default=60)
    ap.add_argument("--match-share", type=float, default=0.3, help="share of calls that are /match (default 0.3)")
    ap.add_argument("--serve-args", default="--threads 2 --queue 64 --no-access-log")
    ap.add_argument("--java-opts", default="")
    ap.add_argument("--warmup", type=float, default=10, help="2-client warm-up before the load [s]")
    ap.add_argument("--json")
    a = ap.parse_args()
    osm = Path(a.map).resolve()
    drives = c.drives_file(osm)
    wins = c.windows(drives)
    machine = c.machine()
    proc, port = c.start_serve(osm, *a.serve_args.split(), java_opts=a.java_opts.split(),
                               logfile=c.WORK / "logs/load-serve.log")
    failures = []
    try:
        c.log(f"warm-up {a.warmup} s")
        c.run_load(port, [c.match_path(w) for w in wins[:200]], 2, a.warmup)
        heap_before = gc_heap(proc.pid, port)
        rss_before = c.rss_bytes(proc.pid)
        stop_at = time.monotonic() + a.seconds
        clients = [Client(k, port, drives, wins, stop_at, a.match_share, 1_000_000) for k in range(a.clients)]
        samples = []
        c.log(f"{a.clients} clients for {a.seconds} s")
        t0 = time.monotonic()
        for cl in clients:
            cl.start()
        while time.monotonic() < stop_at and proc.alive():
            time.sleep(1)
            try:
                ts = time.monotonic()
                m = c.metrics(port)
                samples.append({"t": round(ts - t0, 1), "rss": c.rss_bytes(proc.pid),
                                "heap": m.get("stpiwc_heap_used_bytes"), "live": m.get("stpiwc_live_sessions"),
                                "waiting": m.get("stpiwc_requests_waiting"),
                                "metrics_ms": (time.monotonic() - ts) * 1000})
            except OSError as e:
                failures.append(f"/metrics failed under load: {e!r}")
        for cl in clients:
            cl.join(120)
        wall = time.monotonic() - t0
        hung = [cl.k for cl in clients if cl.is_alive()]
        if hung:
            failures.append(f"clients {hung} did not finish within 120 s of the end")
        time.sleep(1)
        heap_after = gc_heap(proc.pid, port)
        rss_after = c.rss_bytes(proc.pid)
        hs, _ = c.request(port, "GET", "/health")
        if hs != 200:
            failures.append(f"/health answered {hs} after the load")
        final = c.metrics(port)
    finally:
        rc = proc.stop()
    res = [r for cl in clients for r in cl.results]
    by = defaultdict(list)
    for r in res:
        by[r[0]].append(r)
    print(f"load: {a.clients} clients, {a.seconds:g} s, {a.match_share:.0%} /match, serve {a.serve_args}; "
          f"map {osm.name}; nproc {machine['nproc']}, load average {machine['loadavg']} at start, {machine['date']}")
    print("| request | count | req/s | answers by status (code) | p50 ms | p99 ms | max ms |")
    print("|---|---|---|---|---|---|---|")
    for kind in ("match", "post", "delete"):
        rs = by.get(kind, [])
        lat = [r[1] * 1000 for r in rs]
        st = Counter(f"{r[2]} {r[3]}" if r[2] != 200 else "200" for r in rs)
        print(f"| {kind} | {len(rs)} | {len(rs) / wall:.1f} | "
              f"{', '.join(f'{k}: {v}' for k, v in sorted(st.items()))} | {c.percentile(lat, 50):.1f} | "
              f"{c.percentile(lat, 99):.1f} | {max(lat) if lat else float('nan'):.1f} |")
    allst = Counter(r[2] for r in res)
    print(f"all: {len(res)} requests in {wall:.1f} s ({len(res) / wall:.1f}/s), by status {dict(sorted(allst.items()))}; "
          f"vehicles {sum(cl.vehicles for cl in clients)}; fixes matched by the server "
          f"{sum(v for k, v in final.items() if k.startswith('stpiwc_points_matched_total')):.0f}")
    mb = 2**20
    rss = [s["rss"] for s in samples]
    heap = [s["heap"] for s in samples if s["heap"] is not None]
    print(f"server RSS: before {rss_before / mb:.0f} MB, during min {min(rss) / mb:.0f} / max {max(rss) / mb:.0f} MB, "
          f"after {rss_after / mb:.0f} MB; heap used (sampled) min {min(heap) / mb:.0f} / max {max(heap) / mb:.0f} MB "
          f"of max {final.get('stpiwc_heap_max_bytes', 0) / mb:.0f} MB; heap after full GC: before "
          f"{(heap_before or 0) / mb:.0f} MB, after {(heap_after or 0) / mb:.0f} MB "
          f"(finished sessions are kept --session-keep, 600 s by default)")
    neg = [s for s in samples if s["heap"] is not None and s["heap"] < 0]
    if neg:
        print(f"NOTE: stpiwc_heap_used_bytes was negative in {len(neg)} of {len(samples)} samples "
              f"(e.g. {neg[0]['heap']:.0f} at {neg[0]['t']} s): it reads totalMemory() and freeMemory() apart")
    print(f"/metrics under load: p50 {c.percentile([s['metrics_ms'] for s in samples], 50):.1f} ms, max "
          f"{max(s['metrics_ms'] for s in samples):.1f} ms; requests waiting max "
          f"{max(s['waiting'] or 0 for s in samples):.0f}; server exit code {rc}")
    for r in res:
        if r[2] >= 500 and not (r[2] == 503 and r[3] == "TooBusy"):
            failures.append(f"{r[0]}: {r[2]} {r[3]}")
        if r[2] == 0:
            failures.append(f"{r[0]}: broken connection {r[3]}")
    for cl in clients:
        for b in cl.bad_bodies[:3]:
            failures.append(f"body of {b}")
    if a.json:
        Path(a.json).write_text(json.dumps({"machine": machine, "samples": samples,
                                            "counts": {k: len(v) for k, v in by.items()}}, indent=1))
    if failures:
        print("FAILURES:")
        for f in failures[:50]:
            print("  " + f)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
