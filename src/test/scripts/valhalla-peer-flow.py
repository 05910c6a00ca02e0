#!/usr/bin/env python3
"""Point by point, TP against Valhalla on the 40 drives of valhalla-peer.sh (held-out 00000013 apart):
how many judged points both, only one or neither put on the true route, the union's share (what a
matcher right wherever either is right would score), and, of the points neither gets, how many have
TP and Valhalla on the same segment, and how many of those lie at a trip's start or end.

usage: valhalla-peer-flow.py OUT [RATE [offline|online]]    (OUT as written by valhalla-peer.sh)
"""
import collections, csv, os, sys

out = sys.argv[1]
rate = sys.argv[2] if len(sys.argv) > 2 else "1"
mode = sys.argv[3] if len(sys.argv) > 3 else "offline"
HELD_OUT = "00000013"
START, END = 400, 60  # a trip's first and last fixes [fixes]

tp, vh = {}, {}
for s in ("kubicka", "kubicka-more"):
    for r in csv.DictReader(open(os.path.join(out, f"{s}-{rate}-{mode}-points.csv"))):
        if r["matcher"] == "TP" and r["track"] != HELD_OUT:
            tp[(r["track"], int(r["index"]))] = r
    for r in csv.DictReader(open(os.path.join(out, f"{s}-{rate}-online-points.csv"))):
        if r["matcher"] == "VH" and r["track"] != HELD_OUT:
            vh[(r["track"], int(r["index"]))] = r

right = lambda r: r["score"] == "2"
n = len(tp)
both = sum(1 for k in tp if right(tp[k]) and right(vh[k]))
tp_only = sum(1 for k in tp if right(tp[k]) and not right(vh[k]))
vh_only = [k for k in tp if right(vh[k]) and not right(tp[k])]
neither = [k for k in tp if not right(vh[k]) and not right(tp[k])]
last = collections.Counter()
for t, i in tp:
    last[t] = max(last[t], i)
same = [k for k in neither if (tp[k]["way_id"], tp[k]["segment_index"]) == (vh[k]["way_id"], vh[k]["segment_index"])]
at_ends = [k for k in same if k[1] < START or k[1] > last[k[0]] - END]

pct = lambda p: 100.0 * p / n
print(f"one fix per {rate} s, TP {mode}: {n} judged points")
print(f"  both right {both}, TP only {tp_only}, Valhalla only {len(vh_only)}, neither {len(neither)}")
print(f"  TP {pct(both + tp_only):.2f} %, Valhalla {pct(both + len(vh_only)):.2f} %, "
      f"TP - Valhalla {pct(tp_only - len(vh_only)):+.2f}")
print(f"  union {pct(both + tp_only + len(vh_only)):.2f} %: at most {pct(tp_only):+.2f} over Valhalla "
      f"without a point Valhalla misses too")
print(f"  neither: {len(same)} with TP and Valhalla on the same segment, {len(at_ends)} of them in a trip's "
      f"first {START} or last {END} fixes")
for name, ks in (("Valhalla only", vh_only), ("neither", neither)):
    print(f"  {name}, by drive:", ", ".join(f"{t} {c}" for t, c in collections.Counter(k[0] for k in ks).most_common(8)))
