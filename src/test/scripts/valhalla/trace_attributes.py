#!/usr/bin/env python3
"""Valhalla's own /trace_attributes answer for a request, through pyvalhalla's Actor (for the differential test).

usage: trace_attributes.py MAP [--cache DIR] [--lines]

MAP is an OSM PBF file; its routing tiles are built once (key: the file's SHA-1 and pyvalhalla's version) under
--cache (default ~/.cache/valhalla-peer). The Actor runs Valhalla's default configuration with one change:
`breakage_distance` is made customizable (stock Valhalla ignores it in a request's trace_options).

Reads one request JSON on stdin and prints the answer JSON on stdout. With --lines, reads one request per line
and prints one answer per line (the Actor is built once). An answer is either Actor.trace_attributes's JSON or,
when Valhalla refuses the request, the error body Valhalla's HTTP service sends:
{"error_code": N, "error": "...", "status_code": 400, "status": "Bad Request"}.
"""
import argparse, fcntl, hashlib, json, os, subprocess, sys, tempfile, time

import valhalla

BIN = os.path.join(os.path.dirname(valhalla.__file__), "bin")
CACHE_FORMAT = "ta1"


def config(tile_dir):
    c = valhalla.get_config(tile_extract="", tile_dir=tile_dir)
    m = c["mjolnir"]
    for k in ("admin", "timezone", "landmarks", "traffic_extract", "transit_dir", "transit_feeds_dir"):
        m[k] = ""  # none of these exist here; the builder falls back to defaults
    m["concurrency"] = 1
    if "breakage_distance" not in c["meili"]["customizable"]:
        c["meili"]["customizable"].append("breakage_distance")
    return c


def tiles(pbf, cache_root):
    """The folder of the map's tiles, built on first use (a lock keeps two builders apart)."""
    h = hashlib.sha1()
    with open(pbf, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    key = hashlib.sha1(f"{h.hexdigest()}|{valhalla.__version__}|{CACHE_FORMAT}".encode()).hexdigest()[:16]
    d = os.path.join(cache_root, f"{os.path.basename(pbf).split('.')[0]}-{key}")
    done = os.path.join(d, "DONE")
    os.makedirs(cache_root, exist_ok=True)
    if os.path.exists(done):
        return d
    with open(os.path.join(cache_root, f".{key}.lock"), "w") as lk:
        fcntl.flock(lk, fcntl.LOCK_EX)
        if not os.path.exists(done):
            t0 = time.time()
            subprocess.run(["rm", "-rf", d], check=True)
            os.makedirs(os.path.join(d, "tiles"))
            with open(os.path.join(d, "build.json"), "w") as f:
                json.dump(config(os.path.join(d, "tiles")), f)
            with open(os.path.join(d, "build.log"), "w") as log:
                subprocess.run([os.path.join(BIN, "valhalla_build_tiles"), "-c", os.path.join(d, "build.json"),
                                os.path.realpath(pbf)], check=True, stdout=log, stderr=subprocess.STDOUT)
            with open(done, "w") as f:
                json.dump({"map": os.path.realpath(pbf), "build_s": round(time.time() - t0, 2)}, f)
    return d


def actor(tile_dir):
    """An Actor of the configuration (written to a temporary file, read at construction)."""
    fd, path = tempfile.mkstemp(prefix="vh_conf_", suffix=".json")
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(config(tile_dir), f)
        return valhalla.Actor(path)
    finally:
        os.unlink(path)


def answer(a, text):
    """Valhalla's answer to one request text, or its HTTP error body."""
    try:
        return json.loads(a.trace_attributes(text))
    except valhalla.ValhallaError as e:
        return {"error_code": e.code, "error": e.message, "status_code": e.http_code, "status": e.http_message}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("map")
    ap.add_argument("--cache", default=os.environ.get("VH_CACHE")
                    or os.path.join(os.path.expanduser("~"), ".cache", "valhalla-peer"))
    ap.add_argument("--lines", action="store_true")
    args = ap.parse_args()
    a = actor(os.path.join(tiles(args.map, args.cache), "tiles"))
    if args.lines:
        for line in sys.stdin:
            if line.strip():
                print(json.dumps(answer(a, line)), flush=True)
    else:
        print(json.dumps(answer(a, sys.stdin.read())))


if __name__ == "__main__":
    main()
