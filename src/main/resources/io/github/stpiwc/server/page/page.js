// The match page: reads a trip (dropped, chosen or pasted), has the server match it, and draws the
// fixes, the route, each fix's snapped point and the roads around them in an SVG. Coordinates are
// drawn in metres of an equirectangular frame at the trip's centre (y grows south, as SVG's does).
'use strict';
(function () {
  const SVG = 'http://www.w3.org/2000/svg';
  const $ = (id) => document.getElementById(id);
  const map = $('map');
  const statusEl = $('status');
  const errorEl = $('error');
  const st = { info: null, frame: null, view: null, answer: null, ways: new Map(), roadsBox: null,
    roadsSeq: 0, matchSeq: 0, last: null, roadsTimer: 0 };

  function frameAt(lat0, lon0) {
    const k = 111320, c = Math.cos(lat0 * Math.PI / 180);
    return { x: (lon) => (lon - lon0) * k * c, y: (lat) => (lat0 - lat) * k,
      lon: (x) => lon0 + x / (k * c), lat: (y) => lat0 - y / k };
  }
  const fmt = (v, d) => Number(v).toLocaleString('en', { maximumFractionDigits: d, minimumFractionDigits: d });
  const xy = (lon, lat) => st.frame.x(lon).toFixed(2) + ' ' + st.frame.y(lat).toFixed(2);

  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }

  function setStatus(state, text, data) {
    statusEl.textContent = text;
    for (const k of Object.keys(statusEl.dataset)) delete statusEl.dataset[k];
    statusEl.dataset.state = state;
    for (const k in data || {}) statusEl.dataset[k] = String(data[k]);
  }
  function showError(message) {
    errorEl.textContent = message;
    if (message.includes('skip_bad_rows=true')) {
      const hint = document.createElement('span');
      hint.className = 'hint';
      hint.textContent = ' Tick \u201cskip unreadable rows\u201d and drop the file again to skip such rows.';
      errorEl.appendChild(hint);
    }
    errorEl.hidden = false;
    setStatus('error', 'Not matched: see the message below.', { error: message });
  }

  async function getJson(url, options) {
    let r;
    try { r = await fetch(url, options); } catch (e) { throw new Error('cannot reach the server: ' + e.message); }
    let body = null;
    try { body = await r.json(); } catch (e) { body = null; }
    if (!r.ok) {
      const err = new Error(body && body.message ? body.message : 'the server answered HTTP ' + r.status);
      err.status = r.status;
      err.body = body;
      throw err;
    }
    if (body === null) throw new Error('the server answered no JSON');
    return body;
  }

  // --- the view: a box of the frame, kept to the SVG's aspect ---
  function aspect() { return Math.max(map.clientWidth, 1) / Math.max(map.clientHeight, 1); }
  function setView(cx, cy, w) {
    st.view = { cx, cy, w, h: w / aspect() };
    const v = st.view;
    map.setAttribute('viewBox', [v.cx - v.w / 2, v.cy - v.h / 2, v.w, v.h].map((n) => n.toFixed(2)).join(' '));
    clearTimeout(st.roadsTimer);
    if (st.frame) st.roadsTimer = setTimeout(() => roadsForView(false), 350);
  }
  function fit(box) {  // box: [minLon, minLat, maxLon, maxLat]
    const x0 = st.frame.x(box[0]), x1 = st.frame.x(box[2]), y0 = st.frame.y(box[3]), y1 = st.frame.y(box[1]);
    const w = Math.max(x1 - x0, (y1 - y0) * aspect(), 300) * 1.3;
    setView((x0 + x1) / 2, (y0 + y1) / 2, w);
  }
  function viewBox(pad) {
    const v = st.view, w = v.w * (1 + 2 * pad), h = v.h * (1 + 2 * pad), f = st.frame;
    const b = [f.lon(v.cx - w / 2), f.lat(v.cy + h / 2), f.lon(v.cx + w / 2), f.lat(v.cy - h / 2)];
    return [Math.max(b[0], -180), Math.max(b[1], -90), Math.min(b[2], 180), Math.min(b[3], 90)];
  }
  function zoom(factor, px, py) {
    const v = st.view;
    if (!v) return;
    const x = px === undefined ? v.cx : px, y = py === undefined ? v.cy : py;
    setView(x + (v.cx - x) / factor, y + (v.cy - y) / factor, v.w / factor);
  }
  function pan(fx, fy) { setView(st.view.cx + fx * st.view.w, st.view.cy + fy * st.view.h, st.view.w); }
  function toFrame(ev) {
    const r = map.getBoundingClientRect(), v = st.view;
    return [v.cx + ((ev.clientX - r.left) / r.width - 0.5) * v.w, v.cy + ((ev.clientY - r.top) / r.height - 0.5) * v.h];
  }

  // --- roads ---
  function level(highway) {
    const h = (highway || '').replace(/_link$/, '');
    if (['motorway', 'trunk', 'primary'].includes(h)) return 0;
    if (['secondary', 'tertiary'].includes(h)) return 1;
    if (['unclassified', 'residential', 'living_street', 'road', 'busway'].includes(h)) return 2;
    return 3;
  }
  function drawRoads(geo) {
    const d = [[], [], [], []];
    for (const f of geo.features) {
      d[level(f.properties.highway)].push('M' + f.geometry.coordinates.map((c) => xy(c[0], c[1])).join('L'));
    }
    const g = $('layer-roads');
    g.replaceChildren();
    for (let i = 3; i >= 0; i--) if (d[i].length) el('path', { class: 'road-' + i, d: d[i].join('') }, g);
  }
  const inside = (a, b) => a && b && b[0] >= a[0] && b[1] >= a[1] && b[2] <= a[2] && b[3] <= a[3];
  // the segments a box would hold were the map's roads spread evenly over the map's box
  function estimate(box) {
    const m = st.info && st.info.bbox;
    if (!m) return 0;
    const w = Math.max(0, Math.min(box[2], m[2]) - Math.max(box[0], m[0]));
    const h = Math.max(0, Math.min(box[3], m[3]) - Math.max(box[1], m[1]));
    const area = (m[2] - m[0]) * (m[3] - m[1]);
    return area > 0 ? st.info.segments * w * h / area : st.info.segments;
  }
  async function roadsForView(first) {
    const box = viewBox(first ? 0.05 : 0.25);
    if (!first && inside(st.roadsBox, viewBox(0))) return null;
    const seq = ++st.roadsSeq, note = $('roads-note'), guess = estimate(box);
    if (st.info && guess > st.info.max_segments) {  // not asked: the server would refuse it
      st.tooMany = guess;
      note.textContent = 'Zoom in to draw the roads: the view holds about ' + fmt(guess, 0)
        + ' road segments, more than the ' + fmt(st.info.max_segments, 0) + ' one answer carries.';
      return null;
    }
    try {
      const geo = await getJson('/v1/roads?bbox=' + box.map((v) => v.toFixed(6)).join(','));
      if (seq !== st.roadsSeq) return null;
      drawRoads(geo);
      st.roadsBox = box;
      note.textContent = fmt(geo.segments, 0) + ' road segments drawn.';
      return geo.segments;
    } catch (e) {
      st.tooMany = e.body && e.body.code === 'TooBig' ? e.body.segments : 0;
      if (seq === st.roadsSeq) note.textContent = 'Roads not redrawn: ' + e.message;
      return null;
    }
  }

  // --- the match ---
  function drawMatch(a) {
    const segs = $('layer-segments'), route = $('layer-route'), links = $('layer-links');
    const fixes = $('layer-fixes'), snaps = $('layer-snaps');
    for (const g of [segs, route, links, fixes, snaps, $('layer-selected')]) g.replaceChildren();
    st.ways = new Map();
    const sd = [];
    for (const f of a.matched_segments.features) {
      st.ways.set(f.properties.way_id, f.properties);
      sd.push('M' + f.geometry.coordinates.map((c) => xy(c[0], c[1])).join('L'));
    }
    if (sd.length) el('path', { class: 'segment', d: sd.join('') }, segs);
    let routePoints = 0;
    const rb = [Infinity, Infinity, -Infinity, -Infinity];
    for (const f of a.route.features) {
      const c = f.geometry.coordinates;
      routePoints += c.length;
      for (const p of c) {
        rb[0] = Math.min(rb[0], p[0]); rb[1] = Math.min(rb[1], p[1]);
        rb[2] = Math.max(rb[2], p[0]); rb[3] = Math.max(rb[3], p[1]);
      }
      el('path', { class: 'route', 'data-part': f.properties.part, d: 'M' + c.map((q) => xy(q[0], q[1])).join('L') }, route);
    }
    const ld = [];
    let markers = 0;
    for (const p of a.points) {
      if (p.status !== 'matched') continue;
      const fix = a.fixes[p.point];
      ld.push('M' + xy(fix.lon, fix.lat) + 'L' + xy(p.lon, p.lat));
      el('path', { class: 'snap', 'data-point': p.point, d: 'M' + xy(p.lon, p.lat) + 'h0' }, snaps);
      markers++;
    }
    if (ld.length) el('path', { class: 'links', d: ld.join('') }, links);
    for (const f of a.fixes) el('path', { class: 'fix', 'data-point': f.point, d: 'M' + xy(f.lon, f.lat) + 'h0' }, fixes);
    return { routePoints, markers, routeBox: routePoints ? rb.map((v) => v.toFixed(7)).join(',') : '' };
  }

  function summary(a) {
    const s = a.summary, dl = $('summary');
    const rows = [['variant', a.variant], ['fixes', fmt(a.trip.fixes, 0)], ['points asked', fmt(s.points, 0)],
      ['matched', fmt(s.matched, 0)], ['no candidate', fmt(s.no_candidate, 0)],
      ['time not increasing', fmt(s.time_not_increasing, 0)], ['route parts', fmt(s.route_parts, 0)],
      ['route length', fmt(s.route_length_m / 1000, 2) + ' km'], ['restarts', fmt(s.restarts, 0)],
      ['matching time', fmt(s.match_ms, 0) + ' ms']];
    dl.replaceChildren();
    for (const [k, v] of rows) {
      const div = document.createElement('div'), dt = document.createElement('dt'), dd = document.createElement('dd');
      dt.textContent = k; dd.textContent = v;
      div.append(dt, dd); dl.appendChild(div);
    }
    const w = $('warnings');
    w.replaceChildren();
    for (const text of a.trip.warnings) { const li = document.createElement('li'); li.textContent = text; w.appendChild(li); }
    $('point').max = String(a.fixes.length - 1);
    $('result').hidden = false;
  }

  function select(i) {
    const a = st.answer;
    if (!a || !(i >= 0 && i < a.fixes.length)) return;
    const fix = a.fixes[i], p = a.points.find((q) => q.point === i);
    const rows = [['fix', fmt(fix.lat, 6) + ', ' + fmt(fix.lon, 6) + ' (lat, lon)'], ['time', fix.time || 'none']];
    if (!p) rows.push(['status', 'not asked: ' + a.variant + ' matches a point from the window of the two before it']);
    else if (p.status !== 'matched') rows.push(['status', p.status.replace(/_/g, ' ')]);
    else {
      const way = st.ways.get(p.way_id) || {};
      rows.push(['status', 'matched among ' + p.candidates + ' candidate' + (p.candidates === 1 ? '' : 's')],
        ['way', p.way_id + (way.name ? ' ' + way.name : '') + (way.highway ? ' (' + way.highway + ')' : '')],
        ['segment', p.segment + ' of the way, node ' + p.source + ' to ' + p.target],
        ['snapped', fmt(p.lat, 6) + ', ' + fmt(p.lon, 6)], ['distance', fmt(p.distance_m, 1) + ' m']);
    }
    const body = $('details').tBodies[0];
    body.replaceChildren();
    for (const [k, v] of rows) {
      const tr = body.insertRow(), th = document.createElement('th');
      th.scope = 'row'; th.textContent = k; tr.appendChild(th); tr.insertCell().textContent = v;
    }
    const g = $('layer-selected');
    g.replaceChildren();
    el('path', { class: 'selected', d: 'M' + xy(fix.lon, fix.lat) + 'h0' }, g);
    if (p && p.status === 'matched') el('path', { class: 'selected', d: 'M' + xy(p.lon, p.lat) + 'h0' }, g);
    $('point').value = String(i);
  }

  async function match(body, name, input, type) {
    st.last = { body, name, input, type };
    errorEl.hidden = true;
    const variant = $('variant').value, seq = ++st.matchSeq;
    setStatus('matching', 'Matching ' + name + ' with ' + variant + '\u2026', { variant });
    const q = new URLSearchParams({ variant, name, input });
    if ($('skip-bad-rows').checked) q.set('skip_bad_rows', 'true');
    try {
      const a = await getJson('/v1/trips/match?' + q, { method: 'POST', body, headers: { 'Content-Type': type } });
      if (seq !== st.matchSeq) return;
      const box = a.summary.bbox;
      if (!box) throw new Error(name + ': no fix to draw');
      st.answer = a;
      st.frame = frameAt((box[1] + box[3]) / 2, (box[0] + box[2]) / 2);
      $('layer-extent').replaceChildren();
      fit(box);
      clearTimeout(st.roadsTimer);
      const roads = await roadsForView(true);
      if (seq !== st.matchSeq) return;
      const drawn = drawMatch(a);
      summary(a);
      const s = a.summary;
      setStatus('drawn', a.variant + ' matched ' + fmt(s.matched, 0) + ' of ' + fmt(s.points, 0) + ' points of '
        + a.trip.name + (s.route_parts ? '; route ' + fmt(s.route_length_m / 1000, 2) + ' km in ' + s.route_parts
        + ' part' + (s.route_parts === 1 ? '' : 's') : '; no route: ' + a.variant + ' matches each point alone') + '.', {
        variant: a.variant, points: a.fixes.length, matched: s.matched, markers: drawn.markers,
        routePoints: drawn.routePoints, routeParts: s.route_parts, routeBbox: drawn.routeBox, roads: roads === null ? 0 : roads });
    } catch (e) {
      if (seq === st.matchSeq) showError(e.message);
    }
  }

  function matchFile(file) {
    if (!file) return;
    if (st.info && file.size > st.info.max_body_bytes) {
      showError(file.name + ': ' + fmt(file.size / 1e6, 1) + ' MB, more than the ' + fmt(st.info.max_body_bytes / 1e6, 1)
        + ' MB this server takes in one request');
      return;
    }
    match(file, file.name, 'file', file.type || 'application/octet-stream');
  }
  function matchText(text) { match(text, 'pasted', 'coordinates', 'text/plain; charset=utf-8'); }

  // --- input: drop anywhere on the page, file input, pasted text ---
  const drop = $('drop');
  document.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
  document.addEventListener('dragleave', (e) => { if (!e.relatedTarget) drop.classList.remove('over'); });
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    drop.classList.remove('over');
    const dt = e.dataTransfer;
    if (dt.files && dt.files.length) matchFile(dt.files[0]);
    else if (dt.getData('text/plain')) { $('coords').value = dt.getData('text/plain'); matchText($('coords').value); }
  });
  $('file').addEventListener('change', (e) => { matchFile(e.target.files[0]); });
  $('match-coords').addEventListener('click', () => { matchText($('coords').value); });
  $('variant').addEventListener('change', () => { if (st.last) match(st.last.body, st.last.name, st.last.input, st.last.type); });
  $('point').addEventListener('input', (e) => select(Number(e.target.value)));
  for (const box of document.querySelectorAll('#layers input')) {
    box.addEventListener('change', () => map.classList.toggle('hide-' + box.dataset.layer, !box.checked));
  }

  // --- moving the map: keys, buttons, drag, wheel ---
  $('zoom-in').addEventListener('click', () => zoom(1.5));
  $('zoom-out').addEventListener('click', () => zoom(1 / 1.5));
  $('zoom-fit').addEventListener('click', () => { if (st.answer) fit(st.answer.summary.bbox); else if (st.info) fit(st.info.bbox); });
  map.addEventListener('keydown', (e) => {
    const keys = { ArrowLeft: () => pan(-0.15, 0), ArrowRight: () => pan(0.15, 0), ArrowUp: () => pan(0, -0.15),
      ArrowDown: () => pan(0, 0.15), '+': () => zoom(1.5), '=': () => zoom(1.5), '-': () => zoom(1 / 1.5),
      '0': () => $('zoom-fit').click() };
    if (st.view && keys[e.key]) { e.preventDefault(); keys[e.key](); }
  });
  let drag = null;
  map.addEventListener('pointerdown', (e) => { if (st.view) drag = { x: e.clientX, y: e.clientY, v: st.view, moved: false, id: e.pointerId }; });
  map.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (!drag.moved && Math.hypot(dx, dy) < 4) return;
    if (!drag.moved) { map.setPointerCapture(drag.id); map.classList.add('dragging'); }
    drag.moved = true;
    const r = map.getBoundingClientRect();
    setView(drag.v.cx - dx * drag.v.w / r.width, drag.v.cy - dy * drag.v.h / r.height, drag.v.w);
  });
  map.addEventListener('pointerup', (e) => {
    const d = drag;
    drag = null;
    map.classList.remove('dragging');
    if (d && !d.moved && e.target.dataset && e.target.dataset.point !== undefined) select(Number(e.target.dataset.point));
  });
  map.addEventListener('wheel', (e) => {
    if (!st.view) return;
    e.preventDefault();
    const [x, y] = toFrame(e);
    zoom(e.deltaY < 0 ? 1.25 : 0.8, x, y);
  }, { passive: false });
  window.addEventListener('resize', () => { if (st.view) setView(st.view.cx, st.view.cy, st.view.w); });

  // --- start: the map's box, and its roads when they are few enough ---
  async function start() {
    try {
      const info = await getJson('/v1/map');
      st.info = info;
      const b = info.bbox;
      $('map-info').textContent = 'Map: ' + fmt(info.segments, 0) + ' road segments (' + info.profile + ' profile)'
        + (b ? ', ' + fmt(b[1], 3) + '\u00b0 to ' + fmt(b[3], 3) + '\u00b0 N, ' + fmt(b[0], 3) + '\u00b0 to '
        + fmt(b[2], 3) + '\u00b0 E' : ', no road') + '. At most ' + fmt(info.max_points, 0) + ' fixes a trip.';
      if (b && !st.answer) {
        st.frame = frameAt((b[1] + b[3]) / 2, (b[0] + b[2]) / 2);
        fit(b);
        el('rect', { class: 'extent', x: st.frame.x(b[0]), y: st.frame.y(b[3]), width: st.frame.x(b[2]) - st.frame.x(b[0]),
          height: st.frame.y(b[1]) - st.frame.y(b[3]) }, $('layer-extent'));
        // a map with more roads than one answer carries starts zoomed in on its centre, to a box
        // that would hold 40 % of that bound were its roads spread evenly
        for (let i = 0; i < 4 && !st.answer; i++) {
          const guess = estimate(viewBox(0.05));
          if (guess > 0.4 * info.max_segments) zoom(Math.sqrt(guess / (0.4 * info.max_segments)));
          clearTimeout(st.roadsTimer);
          if (await roadsForView(true) !== null || !st.tooMany) break;
        }
      }
      if (!st.answer && statusEl.dataset.state === 'loading') {
        setStatus('ready', 'Ready: drop a trip file, choose one, or paste coordinates.', { segments: info.segments });
      }
    } catch (e) {
      showError('The map could not be read: ' + e.message);
    }
  }
  start();
}());
