#!/usr/bin/env python3
"""10,000 live sessions of 100 fixes each against `stp-iwc serve -Xmx512m`: opens 10,000 vehicles and sends
each 100 fixes of a drive in calls of 10-25 fixes, round by round (every vehicle its first call, then every
vehicle its second, ...), so that all 10,000 are live at once at the end. Then reads the heap after a full
GC (jcmd PID GC.run, then stpiwc_heap_used_bytes of /metrics, and jcmd GC.heap_info) against the same
before the first session, and gives the heap per live session. Then DELETEs every vehicle and reads the
heap again. Python 3 stdlib only; starts and stops the server itself on 127.0.0.1.

  python3 src/test/scripts/serve/sessions.py                  # 10,000 x 100 fixes, -Xmx512m
  python3 src/test/scripts/serve/sessions.py --xmx 256m       # find the smallest heap that works

Exits non-zero unless every call was answered 200 and every vehicle holds its 100 fixes.
"""
import argparse
import http.client
import json
import random
import subprocess
import sys
import threading
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as c  # noqa: E402


def full_gc_heap(pid, port):
    subprocess.run(["jcmd", str(pid), "GC.run"], capture_output=True, timeout=120, check=True)
    time.sleep(0.5)
    info = subprocess.run(["jcmd", str(pid), "GC.heap_info"], capture_output=True, text=True, timeout=60).stdout
    return c.metrics(port)["stpiwc_heap_used_bytes"], info


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--map", default=str(c.ANDORRA_PBF))
    ap.add_argument("--vehicles", type=int, default=10_000)
    ap.add_argument("--fixes", type=int, default=100)
    ap.add_argument("--xmx", default="512m")
    ap.add_argument("--clients", type=int, default=8, help="client threads (default 8)")
    ap.add_argument("--max-seconds", type=float, default=1500, help="give up after this long [s]")
    ap.add_argument("--serve-args", default="--threads 2 --no-access-log --session-idle 3600")
    a = ap.parse_args()
    osm = Path(a.map).resolve()
    drives = c.drives_file(osm)
    wins = c.windows(drives, size=a.fixes, step=25)
    rng = random.Random(7)
    plans = []  # per vehicle: (id, [batch bodies])
    for v in range(a.vehicles):
        w = wins[v % len(wins)]
        cuts, i = [], 0
        while i < len(w):
            k = rng.randint(10, 25)
            cuts.append(w[i:i + k])
            i += k
        bodies = [json.dumps({"fixes": [{"lat": lat, "lon": lon, "time": t} for lon, lat, t in b]}) for b in cuts]
        plans.append((f"veh{v:05d}", bodies))
    rounds = max(len(p[1]) for p in plans)
    calls = sum(len(p[1]) for p in plans)
    machine = c.machine()
    proc, port = c.start_serve(osm, *a.serve_args.split(), java_opts=[f"-Xmx{a.xmx}"],
                               logfile=c.WORK / f"logs/sessions-serve-{a.xmx}.log")
    deadline = time.monotonic() + a.max_seconds
    results = Counter()
    bad = []
    lat = []
    last = {}
    lock = threading.Lock()
    try:
        heap0, info0 = full_gc_heap(proc.pid, port)
        rss0 = c.rss_bytes(proc.pid)
        t0 = time.monotonic()

        def work(part, r):
            conn = http.client.HTTPConnection(c.HOST, port, timeout=60)
            mine = []
            for vid, bodies in part:
                if r >= len(bodies) or time.monotonic() > deadline:
                    continue
                ts = time.monotonic()
                try:
                    conn.request("POST", f"/v1/vehicles/{vid}/fixes", body=bodies[r],
                                 headers={"Content-Type": "application/json"})
                    resp = conn.getresponse()
                    data = resp.read()
                    status = resp.status
                except (OSError, http.client.HTTPException) as e:
                    status, data = 0, repr(e).encode()
                    conn.close()
                mine.append((vid, status, data, time.monotonic() - ts))
            conn.close()
            with lock:
                for vid, status, data, l in mine:
                    lat.append(l)
                    results[status] += 1
                    if status == 200:
                        last[vid] = json.loads(data)["fixes"]
                    elif len(bad) < 20:
                        bad.append((vid, r, status, data[:300]))

        for r in range(rounds):
            ts = [threading.Thread(target=work, args=(plans[k::a.clients], r), daemon=True) for k in range(a.clients)]
            for t in ts:
                t.start()
            for t in ts:
                t.join(max(1, deadline - time.monotonic()) + 60)
            m = c.metrics(port)
            c.log(f"round {r + 1}/{rounds}: {sum(results.values())} calls, {dict(results)}, live "
                  f"{m['stpiwc_live_sessions']:.0f}, heap {m['stpiwc_heap_used_bytes'] / 2**20:.0f} MB, "
                  f"RSS {c.rss_bytes(proc.pid) / 2**20:.0f} MB, {time.monotonic() - t0:.0f} s")
            if time.monotonic() > deadline or not proc.alive():
                break
        feed_s = time.monotonic() - t0
        live = c.metrics(port)["stpiwc_live_sessions"]
        heap1, info1 = full_gc_heap(proc.pid, port)
        rss1 = c.rss_bytes(proc.pid)
        t1 = time.monotonic()
        deleted = Counter()
        conn = http.client.HTTPConnection(c.HOST, port, timeout=60)
        for vid, _ in plans:
            if time.monotonic() > deadline + 600:
                break
            try:
                conn.request("DELETE", f"/v1/vehicles/{vid}")
                resp = conn.getresponse()
                resp.read()
                deleted[resp.status] += 1
            except (OSError, http.client.HTTPException):
                deleted[0] += 1
                conn.close()
        conn.close()
        delete_s = time.monotonic() - t1
        heap2, _ = full_gc_heap(proc.pid, port)
        health, _ = c.request(port, "GET", "/health")
    finally:
        rc = proc.stop(60)
    full = sum(1 for vid, _ in plans if last.get(vid) == a.fixes)
    mb = 2**20
    per = (heap1 - heap0) / max(1, live)
    print(f"sessions: {a.vehicles} vehicles x {a.fixes} fixes in calls of 10-25 ({calls} calls, {rounds} rounds, "
          f"{a.clients} client threads), serve -Xmx{a.xmx} {a.serve_args}; map {osm.name}; nproc {machine['nproc']}, "
          f"load average {machine['loadavg']} at start, {machine['date']}")
    print(f"calls by status: {dict(sorted(results.items()))}; p50 {c.percentile([x * 1000 for x in lat], 50):.1f} ms, "
          f"p99 {c.percentile([x * 1000 for x in lat], 99):.1f} ms; feeding took {feed_s:.0f} s "
          f"({calls / feed_s:.0f} calls/s, {a.vehicles * a.fixes / feed_s:.0f} fixes/s)")
    print(f"vehicles holding all {a.fixes} fixes: {full} of {a.vehicles}; live sessions by /metrics: {live:.0f}")
    print(f"heap after full GC: before {heap0 / mb:.1f} MB, with {live:.0f} live sessions {heap1 / mb:.1f} MB "
          f"-> {per / 1024:.1f} KiB per session; after DELETE of all ({dict(deleted)}, {delete_s:.0f} s; "
          f"finished sessions keep their last answer for --session-keep) {heap2 / mb:.1f} MB")
    print(f"RSS: before {rss0 / mb:.0f} MB, with the sessions {rss1 / mb:.0f} MB; /health after {health}; "
          f"server exit code {rc}")
    print("jcmd GC.heap_info with the sessions:\n" + "\n".join("  " + x for x in info1.strip().splitlines()[1:4]))
    for b in bad:
        print(f"  failed: {b}")
    ok = full == a.vehicles and set(results) == {200} and health == 200 and deleted.get(200, 0) == a.vehicles
    print("all finished without error" if ok else "NOT all finished without error")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
