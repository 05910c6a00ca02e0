"""Shared parts of the serve benchmarks: starting and stopping `stp-iwc serve` and `osrm-routed`,
making drives on a map from OSRM's own routes, and a bounded HTTP load loop (Python 3 stdlib only).

Every server is started on 127.0.0.1 by the script that uses it and stopped by it (SIGTERM to the pid
it started, then SIGKILL to that pid if it does not stop). Every loop here is bounded in count and time.
"""
import http.client
import json
import math
import os
import random
import re
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.parse
from pathlib import Path

REPO = Path(__file__).resolve().parents[4]
ANDORRA_PBF = REPO / "src/test/resources/io/github/stpiwc/osm/andorra.osm.pbf"
JAR = REPO / "target/stp-iwc.jar"
WORK = REPO / "target/bench"
HOST = "127.0.0.1"


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def free_port():
    with socket.socket() as s:
        s.bind((HOST, 0))
        return s.getsockname()[1]


# --- processes ---------------------------------------------------------------------------------------

class Proc:
    """A server process this script started; stop() ends that pid only."""

    def __init__(self, name, argv, logfile, ready, timeout_s=300):
        self.name = name
        self.logfile = Path(logfile)
        self.logfile.parent.mkdir(parents=True, exist_ok=True)
        self._out = open(self.logfile, "wb")
        log(f"[{name}] {' '.join(map(str, argv))}")
        self.p = subprocess.Popen([str(a) for a in argv], stdout=self._out, stderr=subprocess.STDOUT,
                                  stdin=subprocess.DEVNULL)
        self.pid = self.p.pid
        deadline = time.monotonic() + timeout_s
        while True:
            text = self.logfile.read_text(errors="replace")
            m = ready(text)
            if m:
                self.ready_match = m
                break
            if self.p.poll() is not None:
                raise RuntimeError(f"{name} exited with {self.p.returncode} before it was ready:\n{text[-3000:]}")
            if time.monotonic() > deadline:
                self.stop()
                raise RuntimeError(f"{name} was not ready within {timeout_s} s:\n{text[-3000:]}")
            time.sleep(0.2)

    def alive(self):
        return self.p.poll() is None

    def stop(self, timeout_s=30):
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGTERM)
            try:
                self.p.wait(timeout_s)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait(10)
        self._out.close()
        return self.p.returncode

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()


def start_serve(osm, *args, java_opts=(), logfile=None, port=0):
    """stp-iwc serve on 127.0.0.1; returns (Proc, port)."""
    if not JAR.exists():
        raise SystemExit(f"{JAR} is missing: build it first with  mvn -o -q -B -DskipTests package")
    java = shutil.which("java") or "java"
    argv = [java, *java_opts, "-jar", JAR, "serve", "--osm", osm, "--host", HOST, "--port", str(port), *args]
    logfile = logfile or WORK / "logs/serve.log"

    def ready(text):
        return re.search(r"ready at http://[^:]+:(\d+)/", text)

    p = Proc("serve", argv, logfile, ready)
    return p, int(p.ready_match.group(1))


def osrm_setup():
    """Runs .ci/osrm-setup; returns the path of osrm-routed, or None when OSRM is unavailable here."""
    r = subprocess.run(["bash", str(REPO / ".ci/osrm-setup")], capture_output=True, text=True, timeout=3600)
    m = re.search(r"^osrm-routed: (.+)$", r.stdout, re.M)
    if r.returncode != 0 or not m or m.group(1).strip() == "UNAVAILABLE":
        log(r.stdout[-2000:], r.stderr[-2000:])
        return None
    return Path(m.group(1).strip())


def osrm_data(routed, osm):
    """The .osrm base of a map prepared for MLD with car.lua: Andorra's from .ci/osrm-setup, any other made
    once under target/bench/osrm/NAME/ (an OSM XML map is first converted to PBF with `osmium cat`)."""
    osm = Path(osm).resolve()
    if osm == ANDORRA_PBF.resolve():
        return REPO / "target/osrm/andorra.osrm"
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", str(osm.relative_to(osm.anchor)))
    name = re.sub(r"\.(osm|osm\.pbf|pbf|osm\.gz)$", "", name)
    out = WORK / "osrm" / name
    base = out / "map.osrm"
    stamp = out / "ready"
    if stamp.exists() and stamp.stat().st_mtime > osm.stat().st_mtime:
        return base
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    pbf = out / "map.osm.pbf"
    if osm.name.endswith(".pbf"):
        shutil.copy(osm, pbf)
    else:
        if not shutil.which("osmium"):
            raise SystemExit("osmium is missing: apt-get install osmium-tool (it converts the OSM XML map to PBF for OSRM)")
        subprocess.run(["osmium", "cat", str(osm), "-o", str(pbf), "--overwrite"], check=True, timeout=1800)
    bindir = routed.parent
    profile = bindir.parent / "share/profiles/car.lua"
    for step in (["osrm-extract", "-p", profile, pbf], ["osrm-partition", base], ["osrm-customize", base]):
        log(f"[osrm] {step[0]} ...")
        with open(out / f"{step[0]}.log", "wb") as f:
            subprocess.run([str(bindir / step[0]), *map(str, step[1:])], stdout=f, stderr=subprocess.STDOUT,
                           check=True, timeout=3600)
    pbf.unlink()
    stamp.write_text("ok\n")
    return base


def start_osrm(routed, data, threads=2, logfile=None, extra=()):
    """osrm-routed --algorithm mld on 127.0.0.1; returns (Proc, port)."""
    port = free_port()
    argv = [routed, "--algorithm", "mld", "-t", str(threads), "--ip", HOST, "--port", str(port), *extra, data]
    logfile = logfile or WORK / "logs/osrm.log"
    p = Proc("osrm", argv, logfile, lambda t: "running and waiting for requests" in t)
    return p, port


# --- /proc -----------------------------------------------------------------------------------------------

def rss_bytes(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    return 0


def cpu_seconds(pid):
    """User + system CPU time of a process (all its threads) [s]."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def machine():
    load = os.getloadavg()
    return {"nproc": os.cpu_count(), "loadavg": "%.2f %.2f %.2f" % load,
            "date": time.strftime("%Y-%m-%d %H:%M:%S %z"), "uptime": subprocess.run(
                ["uptime"], capture_output=True, text=True).stdout.strip()}


# --- HTTP -------------------------------------------------------------------------------------------------

def request(port, method, path, body=None, headers=None, timeout=30):
    """One request on a fresh connection: (status, body bytes)."""
    c = http.client.HTTPConnection(HOST, port, timeout=timeout)
    try:
        c.request(method, path, body=body, headers=headers or {})
        r = c.getresponse()
        return r.status, r.read()
    finally:
        c.close()


def get_json(port, path, timeout=30):
    s, b = request(port, "GET", path, timeout=timeout)
    return s, json.loads(b)


def metrics(port):
    """/metrics as {name{labels}: value}."""
    s, b = request(port, "GET", "/metrics")
    out = {}
    for line in b.decode().splitlines():
        if line and not line.startswith("#"):
            k, _, v = line.rpartition(" ")
            out[k] = float(v)
    return out


def percentile(values, p):
    if not values:
        return float("nan")
    v = sorted(values)
    k = (len(v) - 1) * p / 100
    lo, hi = math.floor(k), math.ceil(k)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


# --- drives -------------------------------------------------------------------------------------------------

def bbox(osm):
    """(min_lon, min_lat, max_lon, max_lat) of a map: the PBF header's box or the XML <bounds>, else the data's."""
    osm = Path(osm)
    if not osm.name.endswith(".pbf"):
        with open(osm, "rb") as f:
            head = f.read(4096).decode("utf-8", "replace")
        m = re.search(r'<bounds\s+minlat="([-\d.]+)"\s+minlon="([-\d.]+)"\s+maxlat="([-\d.]+)"\s+maxlon="([-\d.]+)"', head)
        if m:
            a = [float(x) for x in m.groups()]
            return a[1], a[0], a[3], a[2]
    for g in ("header.boxes", "data.bbox"):
        cmd = ["osmium", "fileinfo", "-g", g, str(osm)] if g == "header.boxes" else \
            ["osmium", "fileinfo", "-e", "-g", g, str(osm)]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        m = re.search(r"\(([-\d.]+),([-\d.]+),([-\d.]+),([-\d.]+)\)", r.stdout)
        if m:
            return tuple(float(x) for x in m.groups())
    raise SystemExit(f"no bounding box for {osm} (install osmium-tool)")


EARTH_R = 6371008.8


def _dist(a, b):
    """Metres between (lon, lat) points (equirectangular: fine at these distances)."""
    x = math.radians(b[0] - a[0]) * math.cos(math.radians((a[1] + b[1]) / 2))
    y = math.radians(b[1] - a[1])
    return EARTH_R * math.hypot(x, y)


def resample(line, step_m):
    """Points every step_m along a polyline of (lon, lat)."""
    out = [line[0]]
    need = step_m  # from the current vertex to the next sample [m]
    for a, b in zip(line, line[1:]):
        d = _dist(a, b)
        pos = need
        while pos <= d:
            f = pos / d
            out.append((a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f))
            pos += step_m
        need = pos - d
    return out


def make_drives(osrm_port, box, count, seed, min_points=100, step_m=10.0, dt_s=1, noise_m=3.0, max_tries=None):
    """Drives on the map: OSRM's /route between random points of the box (overview=full, geojson),
    resampled every step_m metres at dt_s seconds each, with seeded Gaussian noise of noise_m metres.
    Each is [(lon, lat, unix_s), ...] with at least min_points fixes."""
    rng = random.Random(seed)
    drives = []
    tries = 0
    max_tries = max_tries or count * 30
    t0 = 1_767_000_000
    while len(drives) < count and tries < max_tries:
        tries += 1
        a = (rng.uniform(box[0], box[2]), rng.uniform(box[1], box[3]))
        b = (rng.uniform(box[0], box[2]), rng.uniform(box[1], box[3]))
        path = "/route/v1/driving/%.6f,%.6f;%.6f,%.6f?overview=full&geometries=geojson" % (*a, *b)
        try:
            s, j = get_json(osrm_port, path)
        except (OSError, ValueError):
            continue
        if s != 200 or j.get("code") != "Ok":
            continue
        line = j["routes"][0]["geometry"]["coordinates"]
        pts = resample([tuple(p) for p in line], step_m)
        if len(pts) < min_points:
            continue
        drive = []
        start = t0 + len(drives) * 100_000
        for i, (lon, lat) in enumerate(pts):
            dx, dy = rng.gauss(0, noise_m), rng.gauss(0, noise_m)
            lat2 = lat + math.degrees(dy / EARTH_R)
            lon2 = lon + math.degrees(dx / (EARTH_R * math.cos(math.radians(lat))))
            drive.append((round(lon2, 6), round(lat2, 6), start + i * dt_s))
        drives.append(drive)
    if len(drives) < count:
        log(f"only {len(drives)} drives of {min_points}+ fixes after {tries} routes")
    return drives


def drives_file(osm, count=40, seed=1, routed=None):
    """The drives of a map, made once with OSRM and kept in target/bench/drives-NAME-COUNT-SEED.json."""
    osm = Path(osm)
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", osm.parent.name + "_" + osm.name)
    f = WORK / f"drives-{name}-{count}-{seed}.json"
    if f.exists():
        return json.loads(f.read_text())
    routed = routed or osrm_setup()
    if routed is None:
        raise SystemExit("OSRM is unavailable here (.ci/osrm-setup), and the drives are made from its routes")
    data = osrm_data(routed, osm)
    p, port = start_osrm(routed, data, logfile=WORK / "logs/osrm-drives.log")
    try:
        drives = make_drives(port, bbox(osm), count, seed)
    finally:
        p.stop()
    f.parent.mkdir(parents=True, exist_ok=True)
    f.write_text(json.dumps(drives))
    return drives


def windows(drives, size=100, step=50):
    """Every window of `size` consecutive fixes of each drive, starting every `step` fixes."""
    out = []
    for d in drives:
        for s in range(0, len(d) - size + 1, step):
            out.append(d[s:s + size])
    return out


def match_path(fixes):
    coords = ";".join("%.6f,%.6f" % (lon, lat) for lon, lat, _ in fixes)
    ts = ";".join(str(t) for _, _, t in fixes)
    return f"/match/v1/driving/{coords}?timestamps={ts}"


# --- load loop ----------------------------------------------------------------------------------------------

class Worker(threading.Thread):
    """Sends `paths` (cycling from `offset`) on one keep-alive connection until `stop_at` or `max_requests`.
    Records (start, latency_s, status, code) per request; a broken connection is an error ("conn") and the
    request is not retried."""

    OK = re.compile(rb'^\{"code":"([A-Za-z]+)"')

    def __init__(self, port, paths, offset, stop_at, max_requests=10_000_000, timeout=30):
        super().__init__(daemon=True)
        self.port, self.paths, self.i = port, paths, offset
        self.stop_at, self.max_requests, self.timeout = stop_at, max_requests, timeout
        self.results = []
        self.retries = 0

    def run(self):
        conn = None
        reused = False
        n = 0
        while time.monotonic() < self.stop_at and n < self.max_requests:
            path = self.paths[self.i % len(self.paths)]
            self.i += 1
            n += 1
            t = time.monotonic()
            try:
                if conn is None:
                    conn = http.client.HTTPConnection(HOST, self.port, timeout=self.timeout)
                    reused = False
                try:
                    conn.request("GET", path)
                    r = conn.getresponse()
                except (http.client.RemoteDisconnected, ConnectionResetError, BrokenPipeError):
                    if not reused:
                        raise
                    # the server closed a kept-alive connection between two requests (osrm-routed does
                    # after 512 requests on one): one retry on a new connection, as HTTP clients do
                    self.retries += 1
                    conn.close()
                    conn = http.client.HTTPConnection(HOST, self.port, timeout=self.timeout)
                    conn.request("GET", path)
                    r = conn.getresponse()
                reused = True
                body = r.read()
                lat = time.monotonic() - t
                m = self.OK.match(body)
                code = m.group(1).decode() if m else (json.loads(body).get("code", "?") if body[:1] == b"{" else "?")
                self.results.append((t, lat, r.status, code))
                if r.will_close:
                    conn.close()
                    conn = None
            except (OSError, http.client.HTTPException, ValueError) as e:
                self.results.append((t, time.monotonic() - t, 0, "conn:" + type(e).__name__))
                if conn is not None:
                    conn.close()
                conn = None
        if conn is not None:
            conn.close()


def run_load(port, paths, threads, seconds, offset_seed=0, stats=None):
    stop_at = time.monotonic() + seconds
    ws = [Worker(port, paths, (offset_seed * 7919 + k * len(paths) // max(1, threads)) % len(paths), stop_at)
          for k in range(threads)]
    for w in ws:
        w.start()
    for w in ws:
        w.join(seconds + 120)
    if stats is not None:
        stats["retries"] = sum(w.retries for w in ws)
    return [r for w in ws for r in w.results]
