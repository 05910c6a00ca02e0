#!/usr/bin/env python3
"""Draws the peer-suite fixtures (OSM XML maps and CSV traces) from the facts of the peers' tests.

Run from this folder: python3 draw_fixtures.py. Every map is placed at lat 1.0, lon 1.0 (planar
metres converted with 111,320 m per degree of latitude and 111,320 cos(lat) per degree of longitude),
except Barefoot's, which is given in lon/lat already. Traces that the peer gives without times are
timed as if driven at 15 m/s along the straight lines between fixes (whole seconds, at least 1 s).
"""
import math
import os

ORIGIN_LAT = 1.0
ORIGIN_LON = 1.0
M_PER_DEG_LAT = 111320.0
M_PER_DEG_LON = 111320.0 * math.cos(math.radians(ORIGIN_LAT))
SPEED_MPS = 15.0
T0 = 1704067200  # 2024-01-01T00:00:00Z
HERE = os.path.dirname(os.path.abspath(__file__))


def to_latlon(east_m, north_m):
    return ORIGIN_LAT + north_m / M_PER_DEG_LAT, ORIGIN_LON + east_m / M_PER_DEG_LON


def dist_m(a, b):
    dn = (a[0] - b[0]) * M_PER_DEG_LAT
    de = (a[1] - b[1]) * 111320.0 * math.cos(math.radians((a[0] + b[0]) / 2))
    return math.hypot(dn, de)


def write_osm(path, nodes, ways, relations=()):
    """nodes: {key: (lat, lon)}; ways: [(way_id, [node keys], {tag: value})]."""
    ids = {}
    for k in nodes:
        ids[k] = len(ids) + 1
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6" generator="draw_fixtures.py">']
    used = [k for k in nodes if any(k in w[1] for w in ways)]
    for k in used:
        lat, lon = nodes[k]
        lines.append(f'  <node id="{ids[k]}" lat="{lat:.9f}" lon="{lon:.9f}"/>')
    for wid, refs, tags in ways:
        lines.append(f'  <way id="{wid}">')
        for r in refs:
            lines.append(f'    <nd ref="{ids[r]}"/>')
        for tk, tv in tags.items():
            lines.append(f'    <tag k="{tk}" v="{tv}"/>')
        lines.append('  </way>')
    for rid, members, tags in relations:
        lines.append(f'  <relation id="{rid}">')
        for mtype, ref, role in members:
            lines.append(f'    <member type="{mtype}" ref="{ref}" role="{role}"/>')
        for tk, tv in tags.items():
            lines.append(f'    <tag k="{tk}" v="{tv}"/>')
        lines.append('  </relation>')
    lines.append('</osm>')
    write(path, '\n'.join(lines) + '\n')
    return ids


def write_trace(path, points, times=None):
    """points: [(lat, lon)]; times: epoch seconds, or None to time them at SPEED_MPS."""
    if times is None:
        times = [T0]
        for a, b in zip(points, points[1:]):
            times.append(times[-1] + max(1, math.ceil(dist_m(a, b) / SPEED_MPS)))
    rows = ['timestamp,latitude,longitude']
    for t, (lat, lon) in zip(times, points):
        rows.append(f'{t},{lat:.9f},{lon:.9f}')
    write(path, '\n'.join(rows) + '\n')


def write(path, text):
    full = os.path.join(HERE, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, 'w', encoding='utf-8', newline='\n') as f:
        f.write(text)


# ---------------------------------------------------------------- Valhalla (gurka ASCII maps)

def grid(ascii_map, gridsize):
    """Each character is gridsize metres, origin top-left, rows going south."""
    pts = {}
    for row, line in enumerate(ascii_map.split('\n')):
        for col, ch in enumerate(line):
            if ch.isalnum():
                pts[ch] = to_latlon(col * gridsize, -row * gridsize)
    return pts


def valhalla(case, ascii_map, gridsize, ways, traces, relations=()):
    """ways: [(key, {tags})]: the way runs through the nodes its key names and is named after it
    (as gurka does unless a name is given); way ids 101, 102, ... in the order given."""
    pts = grid(ascii_map, gridsize)
    osm_ways = []
    for i, (key, tags) in enumerate(ways):
        t = dict(tags)
        t.setdefault('name', key)
        osm_ways.append((101 + i, list(key), t))
    rels = []
    ids = write_osm(f'valhalla/{case}.osm', pts, osm_ways)
    if relations:
        way_ids = {key: 101 + i for i, (key, _) in enumerate(ways)}
        for rid, members, tags in relations:
            rels.append((rid, [(m, way_ids[r] if m == 'way' else ids[r], role) for m, r, role in members], tags))
        write_osm(f'valhalla/{case}.osm', pts, osm_ways, rels)
    for name, letters in traces.items():
        write_trace(f'valhalla/{case}-{name}.csv', [pts[c] for c in letters])


valhalla('basic_match', """
      1
    A---2B-3-4C
              |
              |5
              D
         """, 10, [('AB', {'highway': 'primary'}), ('BC', {'highway': 'primary'}), ('CD', {'highway': 'primary'})],
         {'12345': '12345'})

valhalla('uturn_match', "A--1--2--B", 10, [('AB', {'highway': 'primary'})], {'1212': '1212'})

valhalla('uturn_trimming', """
A--1--2--B
         |
         |
D--3--4--C--5--6--E""", 10,
         [('AB', {'highway': 'primary'}), ('BC', {'highway': 'primary'}), ('DCE', {'highway': 'primary'})],
         {'263': '263'})

valhalla('node_snap_fix', """
      B-C------------1----F---------D
  """, 10, [('BC', {'highway': 'primary'}), ('CF', {'highway': 'primary'}), ('FD', {'highway': 'primary'})],
         {'B1F': 'B1F'})

valhalla('ignore_restrictions', """
    A------B----C
     """, 100, [('AB', {'highway': 'motorway'}), ('BC', {'highway': 'motorway'})], {'AC': 'AC'},
         relations=[(1, [('way', 'AB', 'from'), ('way', 'BC', 'to'), ('node', 'B', 'via')],
                     {'type': 'restriction', 'restriction': 'no_straight_on'})])

valhalla('discontinuity', """
                   D
                  /
    A--1--B--2---C
           F---3--G--4--H
          /
         E
  """, 100, [('ABCD', {'highway': 'primary'}), ('EFGH', {'highway': 'primary'})], {'1234': '1234'})

valhalla('trivial_single_edge', """
    A---1----2---B---C
  """, 100, [('AB', {'highway': 'primary', 'name': 'Main St'}), ('BC', {'highway': 'primary', 'name': 'Main St'})],
         {'12': '12'})

valhalla('backward_oneway', """
    D
    |
    0
    |
    A--1--2-----------3--4--B
  """, 10, [('AB', {'highway': 'residential', 'oneway': 'yes'}), ('DA', {'highway': 'residential'})],
         {t: t for t in ['3412', '1324', '2431', '03412', '01324', '02431', '4321']})

valhalla('aggregated_loop', """
      d      c      b      a
      |      4   3  |      |
      D------C------B------A
      |                    |
      |1                   J------K
      |                    |
      F----2-G------H------I
      |      |      |      |
      f      g      h      i
  """, 5, [('ABCDFGHIJA', {'highway': 'service', 'service': 'parking_aisle', 'maxspeed': '30'}),
           ('KJ', {'highway': 'service'})] + [(x, {'highway': 'footway'}) for x in
                                              ['Aa', 'Bb', 'Cc', 'Dd', 'Ff', 'Gg', 'Hh', 'Ii']],
         {'1234': '1234'})

# ---------------------------------------------------------------- Barefoot (lon/lat WKT)

BAREFOOT_ROADS = [  # id, oneway, [(lon, lat)]
    (0, False, [(11.000, 48.000), (11.010, 48.000)]),
    (1, False, [(11.010, 48.000), (11.020, 48.000)]),
    (2, False, [(11.020, 48.000), (11.030, 48.000)]),
    (3, True, [(11.010, 48.000), (11.011, 47.999)]),
    (4, True, [(11.011, 47.999), (11.021, 47.999)]),
    (5, True, [(11.021, 47.999), (11.021, 48.010)]),
    (6, False, [(11.021, 48.010), (11.021, 48.020)]),
]
bf_nodes = {}
bf_ways = []
for rid, oneway, coords in BAREFOOT_ROADS:
    keys = []
    for lon, lat in coords:
        k = f'{lon:.3f},{lat:.3f}'
        bf_nodes[k] = (lat, lon)
        keys.append(k)
    tags = {'highway': 'primary', 'name': f'road {rid}'}
    if oneway:
        tags['oneway'] = 'yes'
    bf_ways.append((rid + 1, keys, tags))
write_osm('barefoot/seven_roads.osm', bf_nodes, bf_ways)
# testShortenTurns, last sequence: samples at 0 s, 60 s and 180 s
write_trace('barefoot/shorten_turns.csv', [(48.001, 11.001), (48.001, 11.011), (48.010, 11.021)],
            [T0, T0 + 60, T0 + 180])

# ---------------------------------------------------------------- FMM (planar grid, 1 unit = 100 m)

FMM_UNIT_M = 100.0
fmm_dir = '/work/shared/data/peer-suites/fmm'


def fmm_pt(x, y):
    return to_latlon(x * FMM_UNIT_M, y * FMM_UNIT_M)


def parse_linestring(wkt):
    inner = wkt[wkt.index('(') + 1:wkt.rindex(')')]
    return [tuple(float(v) for v in p.split()) for p in inner.split(',')]


edges = []
with open(os.path.join(fmm_dir, 'network_edges_wkt.csv')) as f:
    next(f)
    for line in f:
        eid, src, tgt, geom = line.strip().split(';')
        edges.append((int(eid), int(src), int(tgt), parse_linestring(geom)))
node_xy = {}
for eid, src, tgt, geom in edges:
    node_xy[src] = geom[0]
    node_xy[tgt] = geom[-1]
pairs = {}
for eid, src, tgt, geom in edges:
    pairs.setdefault(frozenset((src, tgt)), []).append((eid, src, tgt))
fmm_nodes = {f'n{n}': fmm_pt(*xy) for n, xy in sorted(node_xy.items())}
fmm_ways = []
for key, members in sorted(pairs.items(), key=lambda kv: min(m[0] for m in kv[1])):
    first = min(members)
    wid, src, tgt = first
    tags = {'highway': 'residential', 'name': 'edges ' + ','.join(str(m[0]) for m in sorted(members))}
    if len(members) == 1:
        tags['oneway'] = 'yes'
    fmm_ways.append((wid, [f'n{src}', f'n{tgt}'], tags))
write_osm('fmm/grid.osm', fmm_nodes, fmm_ways)
with open(os.path.join(fmm_dir, 'trips.csv')) as f:
    next(f)
    for line in f:
        tid, geom = line.strip().split(';')
        write_trace(f'fmm/trip{tid}.csv', [fmm_pt(x, y) for x, y in parse_linestring(geom)])

# ---------------------------------------------------------------- Leuven (planar graphs, 1 unit = 50 m)

LEUVEN_UNIT_M = 50.0


def lv_pt(a, b):
    """Leuven gives (y, x): the first coordinate is drawn northwards, the second eastwards."""
    return to_latlon(b * LEUVEN_UNIT_M, a * LEUVEN_UNIT_M)


def leuven_map(name, graph):
    """graph: {node: ((y, x), [neighbours])}; one way per pair of nodes, named by the two letters
    in alphabetical order, oneway=yes where the graph lists only one direction."""
    nodes = {k: lv_pt(*v[0]) for k, v in graph.items()}
    done = set()
    ways = []
    for a, (_, nbs) in graph.items():
        for b in nbs:
            if a == b or frozenset((a, b)) in done:
                continue
            done.add(frozenset((a, b)))
            both = a in graph[b][1]
            tags = {'highway': 'residential', 'name': ''.join(sorted(a + b))}
            if not both:
                tags['oneway'] = 'yes'
            ways.append((len(ways) + 1, [a, b], tags))
    write_osm(f'leuven/{name}.osm', nodes, ways)


def leuven_trace(name, path):
    write_trace(f'leuven/{name}.csv', [lv_pt(a, b) for a, b in path])


LV_PATH = [(0.8, 0.7), (0.9, 0.7), (1.1, 1.0), (1.2, 1.5), (1.2, 1.6), (1.1, 2.0),
           (1.1, 2.3), (1.3, 2.9), (1.2, 3.1), (1.5, 3.2), (1.8, 3.5), (2.0, 3.7),
           (2.1, 3.3), (2.4, 3.2), (2.6, 3.1), (2.9, 3.1), (3.0, 3.2), (3.1, 3.8),
           (3.0, 4.0), (3.1, 4.3), (3.1, 4.6), (3.0, 4.9)]
LV_PATH4 = LV_PATH[:12] + [(2.3, 3.5)] + LV_PATH[13:]

leuven_map('six_nodes', {
    "A": ((1, 1), ["B", "C"]), "B": ((1, 3), ["A", "C", "D"]), "C": ((2, 2), ["A", "B", "D", "E"]),
    "D": ((2, 4), ["B", "C", "D", "E"]), "E": ((3, 3), ["C", "D", "F"]), "F": ((3, 5), ["D", "E"])})
TEN = {
    "A": ((1, 1), ["B", "C", "X"]), "B": ((1, 3), ["A", "C", "D", "K"]),
    "C": ((2, 2), ["A", "B", "D", "E", "X", "Y"]), "D": ((2, 4), ["B", "C", "F", "E", "K", "L"]),
    "E": ((3, 3), ["C", "D", "F", "Y"]), "F": ((3, 5), ["D", "E", "L"]), "X": ((2, 0), ["A", "C", "Y"]),
    "Y": ((3, 1), ["X", "C", "E"]), "K": ((1, 5), ["B", "D", "L"]), "L": ((2, 6), ["K", "D", "F"])}
leuven_map('ten_nodes', TEN)
leuven_map('ten_nodes_missing', {
    "A": ((1, 1), ["B", "C", "X"]), "B": ((1, 3), ["A", "C"]), "C": ((2, 2), ["A", "B", "X", "Y"]),
    "D": ((2, 4), ["E", "K", "L"]), "E": ((3, 3), ["D", "F"]), "F": ((3, 5), ["D", "E", "L"]),
    "X": ((2, 0), ["A", "C", "Y"]), "Y": ((3, 1), ["X", "C"]), "K": ((1, 5), ["D", "L"]),
    "L": ((2, 6), ["K", "D", "F"])})
leuven_map('two_nodes', {"E": ((3, 3), ["F"]), "F": ((3, 5), ["E"])})
leuven_map('chain', {
    "A": ((1, 0.00), ["B"]), "B": ((3, 0.00), ["A", "C"]), "C": ((4, 0.70), ["B", "D"]),
    "D": ((5, 1.00), ["C", "E"]), "E": ((6, 1.00), ["D", "F"]), "F": ((7, 0.70), ["E", "G"]),
    "G": ((8, 0.00), ["F", "H"]), "H": ((10, 0.0), ["G", "I"]), "I": ((10, 2.0), ["H"])})
leuven_map('chain_transposed', {
    "A": ((0.00, 1), ["B"]), "B": ((0.00, 3), ["A", "C"]), "C": ((0.70, 3), ["B", "D"]),
    "D": ((1.00, 5), ["C", "E"]), "E": ((1.00, 6), ["D", "F"]), "F": ((0.70, 7), ["E", "G"]),
    "G": ((0.00, 8), ["F", "H"]), "H": ((0.0, 10), ["G", "I"]), "I": ((2.0, 10), ["H"])})

leuven_trace('path', LV_PATH)
leuven_trace('path_outlier', LV_PATH[:13] + [(2.3, 1.8)] + LV_PATH[13:])
leuven_trace('path3', [(3.0, 3.2), (3.1, 3.8), (3.0, 4.0), (3.1, 4.3), (3.1, 4.6), (3.0, 4.9)])
leuven_trace('path4', LV_PATH4)
leuven_trace('nonemitting_path1', [(1.8, 0.1), (1.8, 3.5), (3.0, 4.9)])
leuven_trace('nonemitting_path2', [(1.8, 0.1), (1.8, 2.0), (1.8, 3.5), (3.0, 4.9)])
leuven_trace('chain_many_obs', [(1, 0), (3, -0.1), (3.7, 0.6), (4.5, 0.7), (5.5, 1.2), (6.5, 0.88),
                                (7.5, 0.65), (8.5, -0.1), (9.8, 0.1), (10.1, 1.9)])
leuven_trace('chain_few_obs', [(1, 0), (7.5, 0.65), (10.1, 1.9)])
leuven_trace('chain_transposed_few_obs', [(0, 1), (0.65, 7.5), (1.9, 10.1)])
