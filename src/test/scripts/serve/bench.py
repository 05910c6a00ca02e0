#!/usr/bin/env python3
"""Throughput of `stp-iwc serve` beside `osrm-routed --algorithm mld` on the same map: GET /match of 100
consecutive fixes of a drive (with timestamps), from 1 and 2 client threads, each on one keep-alive
connection. Python 3 stdlib only. Starts and stops both servers itself, one at a time (the other is not
running while one is measured), on 127.0.0.1.

  python3 src/test/scripts/serve/bench.py                         # Andorra, 20 s per run
  python3 src/test/scripts/serve/bench.py --map ../shared/data/kubicka/00000013/map.osm

Drives: OSRM's /route between seeded random points of the map's box (overview=full, geojson), resampled
every 10 m with 1 s between fixes, Gaussian noise of 3 m; requests are every 100-fix window (one every 50
fixes) of the drives, in a seeded order, the same list for both servers. Each run: warm-up, then a fixed
time measured. A request counts as Ok when its status is 200 and its JSON's code is "Ok"; any other answer
(and a broken connection) is counted and shown by code. Also shows the server's CPU time per request
(from /proc, robust to other load on the machine) and the client's.
"""
import argparse
import json
import random
import sys
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common as c  # noqa: E402


def measure(name, pid, port, paths, threads, warmup, seconds, seed):
    c.log(f"[{name}] {threads} client thread(s): warm-up {warmup} s")
    c.run_load(port, paths, threads, warmup, offset_seed=seed + 1)
    cpu0 = c.cpu_seconds(pid)
    import resource
    ru0 = resource.getrusage(resource.RUSAGE_SELF)
    t0 = time.monotonic()
    c.log(f"[{name}] {threads} client thread(s): measuring {seconds} s")
    stats = {}
    res = c.run_load(port, paths, threads, seconds, offset_seed=seed, stats=stats)
    wall = time.monotonic() - t0
    cpu = c.cpu_seconds(pid) - cpu0
    ru1 = resource.getrusage(resource.RUSAGE_SELF)
    client_cpu = (ru1.ru_utime - ru0.ru_utime) + (ru1.ru_stime - ru0.ru_stime)
    lat = [r[1] * 1000 for r in res]
    codes = Counter((r[2], r[3]) for r in res)
    ok = codes.get((200, "Ok"), 0)
    n = len(res)
    return {
        "server": name, "threads": threads, "requests": n, "seconds": round(wall, 2),
        "rps": n / wall, "p50_ms": c.percentile(lat, 50), "p90_ms": c.percentile(lat, 90),
        "p99_ms": c.percentile(lat, 99), "max_ms": max(lat) if lat else float("nan"),
        "ok": ok, "not_ok": n - ok, "retries": stats["retries"], "answers": {f"{s} {k}": v for (s, k), v in sorted(codes.items())},
        "server_cpu_ms_per_req": cpu * 1000 / n if n else float("nan"),
        "client_cpu_ms_per_req": client_cpu * 1000 / n if n else float("nan"),
        "rss_mb": c.rss_bytes(pid) / 2**20,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--map", default=str(c.ANDORRA_PBF), help="OSM PBF or XML map (default: the Andorra PBF)")
    ap.add_argument("--seconds", type=float, default=20, help="measured time of each run [s] (default 20)")
    ap.add_argument("--first-warmup", type=float, default=30,
                    help="warm-up before a server's first run [s] (default 30: the JIT's compilations)")
    ap.add_argument("--warmup", type=float, default=5, help="warm-up before its other runs [s] (default 5)")
    ap.add_argument("--threads", default="1,2", help="client threads, comma-separated (default 1,2)")
    ap.add_argument("--drives", type=int, default=40, help="drives made on the map (default 40)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--servers", default="osrm,serve", help="which to measure, in order (default osrm,serve)")
    ap.add_argument("--serve-threads", type=int, default=2, help="serve --threads (default 2)")
    ap.add_argument("--osrm-threads", type=int, default=2, help="osrm-routed -t (default 2)")
    ap.add_argument("--java-opts", default="", help="JVM options for serve, space-separated (e.g. -Xmx1g)")
    ap.add_argument("--json", help="also write the results to this file")
    a = ap.parse_args()
    threads = [int(x) for x in a.threads.split(",")]
    servers = a.servers.split(",")
    osm = Path(a.map).resolve()

    routed = c.osrm_setup()
    if routed is None and "osrm" in servers:
        c.log("OSRM is unavailable here: measuring serve alone")
        servers = [s for s in servers if s != "osrm"]
    drives = c.drives_file(osm, a.drives, a.seed, routed)
    paths = [c.match_path(w) for w in c.windows(drives)]
    random.Random(a.seed).shuffle(paths)
    c.log(f"{len(drives)} drives, {len(paths)} requests of 100 fixes, "
          f"mean URL {sum(map(len, paths)) // len(paths)} bytes")
    machine = c.machine()
    rows = []
    for s in servers:
        if s == "osrm":
            data = c.osrm_data(routed, osm)
            proc, port = c.start_osrm(routed, data, threads=a.osrm_threads, logfile=c.WORK / "logs/bench-osrm.log")
            label = f"osrm-routed mld -t {a.osrm_threads}"
        else:
            proc, port = c.start_serve(osm, "--no-access-log", "--threads", str(a.serve_threads),
                                       java_opts=a.java_opts.split(), logfile=c.WORK / "logs/bench-serve.log")
            label = f"stp-iwc serve --threads {a.serve_threads}"
        try:
            for k, t in enumerate(threads):
                r = measure(label, proc.pid, port, paths, t, a.first_warmup if k == 0 else a.warmup, a.seconds, a.seed)
                r["loadavg_after"] = "%.2f %.2f %.2f" % __import__("os").getloadavg()
                rows.append(r)
                c.log(json.dumps(r))
            if not proc.alive():
                raise SystemExit(f"{s} died during the benchmark: see {proc.logfile}")
        finally:
            proc.stop()

    print(f"map {osm.name} ({osm.stat().st_size / 2**20:.1f} MB), {len(paths)} requests of 100 fixes from "
          f"{len(drives)} drives; {a.first_warmup:g} s warm-up ({a.warmup:g} s between runs) + {a.seconds:g} s "
          f"measured per run; "
          f"nproc {machine['nproc']}, load average {machine['loadavg']} at start, {machine['date']}")
    head = ("server", "client thr", "requests", "req/s", "p50 ms", "p90 ms", "p99 ms", "max ms", "not Ok",
            "srv CPU ms/req", "cli CPU ms/req", "RSS MB")
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        print(f"| {r['server']} | {r['threads']} | {r['requests']} | {r['rps']:.1f} | {r['p50_ms']:.2f} | "
              f"{r['p90_ms']:.2f} | {r['p99_ms']:.2f} | {r['max_ms']:.1f} | {r['not_ok']} | "
              f"{r['server_cpu_ms_per_req']:.2f} | {r['client_cpu_ms_per_req']:.2f} | {r['rss_mb']:.0f} |")
    for r in rows:
        if r["not_ok"] or r["retries"]:
            print(f"  {r['server']}, {r['threads']} thr: answers {r['answers']}; requests retried once on a new "
                  f"connection after the server closed a kept-alive one: {r['retries']}")
    if a.json:
        Path(a.json).write_text(json.dumps({"machine": machine, "map": str(osm), "rows": rows}, indent=1))
    bad = [r for r in rows if r["requests"] == 0 or r["not_ok"] > 0.05 * r["requests"]]
    if bad:
        print("more than 5% of the requests were not Ok in: " + ", ".join(f"{r['server']}/{r['threads']}" for r in bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
