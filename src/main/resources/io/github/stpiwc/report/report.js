/*
 * The report's map: draws the embedded data (see ReportJson) on a canvas. World coordinates are
 * metres east (x) and north (y) of data.frame; the view is a centre (cx, cy) [m] and a scale
 * [CSS px per m]. Only what is in view is drawn; road segments are found through a grid of cells,
 * and minor road levels are left out while too many segments would be in view.
 */
(function () {
  'use strict';

  var statusEl = document.getElementById('status');
  var errorCount = 0;
  window.addEventListener('error', function (e) {
    errorCount++;
    statusEl.className = 'error';
    statusEl.dataset.errors = String(errorCount);
    statusEl.textContent = 'Script error: ' + e.message;
  });

  var data = JSON.parse(document.getElementById('report-data').textContent);

  /** Marker colours of the scores 2, 1 and -1, and of points not judged. */
  var SCORE_COLOURS = { '2': '#1e9e3a', '1': '#f08c00', '-1': '#d62828' };
  var UNJUDGED_COLOUR = '#8a8a8a';
  /** Stroke of the road levels 0 (major) .. 3 (minor) [CSS px]. */
  var LEVEL_STYLE = [
    { colour: '#5f6670', width: 2.4 },
    { colour: '#7d848d', width: 1.7 },
    { colour: '#a3a8af', width: 1.1 },
    { colour: '#c3c7cc', width: 0.8 }
  ];
  /** Most road segments of whole levels drawn in one frame; levels beyond it are thinned. */
  var SEGMENT_BUDGET = 40000;
  /** Screen cell of the thinned levels: one segment each [CSS px]. */
  var THIN_CELL_PX = 4;
  /** Cells of the segment grid along the longer side of the network's bounds. */
  var GRID_CELLS = 64;
  /** Hover radius around a GPS point [CSS px]. */
  var HOVER_PX = 9;
  /** A GPS point closer than this to the last one drawn is skipped [CSS px]. */
  var THIN_PX = 1.5;

  var net = data.network;
  var nodes = net.nodes;
  var segs = net.segments;
  var levels = net.level;
  var segCount = levels.length;
  var pts = data.points;
  var pointCount = pts.index.length;
  var statusNames = data.statusNames;

  var stage = document.getElementById('stage');
  var canvas = document.getElementById('map');
  var overlay = document.getElementById('overlay');
  var ctx = canvas.getContext('2d');
  var octx = overlay.getContext('2d');
  var tooltip = document.getElementById('tooltip');
  var W = 0;
  var H = 0;
  var dpr = 1;
  var view = { cx: 0, cy: 0, scale: 1 };
  var layerOn = {};
  var hovered = -1;

  // ---- preparation --------------------------------------------------------------------------

  function boundsOf() {
    var b = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
    function add(x, y) {
      if (x < b.minX) { b.minX = x; }
      if (x > b.maxX) { b.maxX = x; }
      if (y < b.minY) { b.minY = y; }
      if (y > b.maxY) { b.maxY = y; }
    }
    for (var i = 0; i < nodes.length; i += 2) { add(nodes[i], nodes[i + 1]); }
    for (var j = 0; j < pointCount; j++) { add(pts.x[j], pts.y[j]); }
    if (!isFinite(b.minX)) { b = { minX: -100, minY: -100, maxX: 100, maxY: 100 }; }
    return b;
  }

  var bounds = boundsOf();

  /** Buckets the segments of each level into grid cells by their bounding boxes. */
  function buildGrid() {
    var w = bounds.maxX - bounds.minX;
    var h = bounds.maxY - bounds.minY;
    var cell = Math.max(w, h, 1) / GRID_CELLS;
    var gw = Math.max(1, Math.ceil(w / cell) + 1);
    var gh = Math.max(1, Math.ceil(h / cell) + 1);
    var cells = [];
    for (var L = 0; L < LEVEL_STYLE.length; L++) { cells.push(new Array(gw * gh)); }
    for (var s = 0; s < segCount; s++) {
      var a = segs[2 * s];
      var b = segs[2 * s + 1];
      var ax = nodes[2 * a];
      var ay = nodes[2 * a + 1];
      var bx = nodes[2 * b];
      var by = nodes[2 * b + 1];
      var x0 = Math.floor((Math.min(ax, bx) - bounds.minX) / cell);
      var x1 = Math.floor((Math.max(ax, bx) - bounds.minX) / cell);
      var y0 = Math.floor((Math.min(ay, by) - bounds.minY) / cell);
      var y1 = Math.floor((Math.max(ay, by) - bounds.minY) / cell);
      var lv = cells[Math.min(levels[s], LEVEL_STYLE.length - 1)];
      for (var cy = y0; cy <= y1; cy++) {
        for (var cx = x0; cx <= x1; cx++) {
          var k = cy * gw + cx;
          (lv[k] || (lv[k] = [])).push(s);
        }
      }
    }
    return { cell: cell, gw: gw, gh: gh, cells: cells, seen: new Int32Array(segCount), frame: 0 };
  }

  var grid = buildGrid();

  /** Per variant: where each fix is in its columns, its chosen segments, and the snapped positions. */
  function prepareVariant(v) {
    var n = v.point.length;
    v.row = new Int32Array(pointCount).fill(-1);
    v.sx = new Float64Array(n);
    v.sy = new Float64Array(n);
    var unique = {};
    v.chosen = [];
    for (var i = 0; i < n; i++) {
      var p = v.point[i];
      if (p >= 0 && p < pointCount) { v.row[p] = i; }
      var s = v.segment[i];
      if (s < 0) { continue; }
      if (!unique[s]) { unique[s] = true; v.chosen.push(s); }
      var a = segs[2 * s];
      var b = segs[2 * s + 1];
      var ax = nodes[2 * a];
      var ay = nodes[2 * a + 1];
      var dx = nodes[2 * b] - ax;
      var dy = nodes[2 * b + 1] - ay;
      var len2 = dx * dx + dy * dy;
      var t = len2 > 0 ? ((pts.x[p] - ax) * dx + (pts.y[p] - ay) * dy) / len2 : 0;
      t = Math.max(0, Math.min(1, t));
      v.sx[i] = ax + t * dx;
      v.sy[i] = ay + t * dy;
    }
  }

  data.variants.forEach(prepareVariant);

  // ---- view ---------------------------------------------------------------------------------

  function resize() {
    dpr = window.devicePixelRatio || 1;
    W = Math.max(1, stage.clientWidth);
    H = Math.max(1, stage.clientHeight);
    [canvas, overlay].forEach(function (c) {
      c.width = Math.round(W * dpr);
      c.height = Math.round(H * dpr);
    });
  }

  /** Centres the view on the trip's points, with a small margin. */
  function fit() {
    var b = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
    for (var i = 0; i < pointCount; i++) {
      b.minX = Math.min(b.minX, pts.x[i]);
      b.maxX = Math.max(b.maxX, pts.x[i]);
      b.minY = Math.min(b.minY, pts.y[i]);
      b.maxY = Math.max(b.maxY, pts.y[i]);
    }
    if (!isFinite(b.minX)) { b = bounds; }
    var w = Math.max(b.maxX - b.minX, 50);
    var h = Math.max(b.maxY - b.minY, 50);
    view.cx = (b.minX + b.maxX) / 2;
    view.cy = (b.minY + b.maxY) / 2;
    view.scale = 0.92 * Math.min(W / w, H / h);
  }

  function sx(x) { return (x - view.cx) * view.scale + W / 2; }
  function sy(y) { return H / 2 - (y - view.cy) * view.scale; }

  function viewRect() {
    var hw = W / 2 / view.scale;
    var hh = H / 2 / view.scale;
    return { minX: view.cx - hw, maxX: view.cx + hw, minY: view.cy - hh, maxY: view.cy + hh };
  }

  function segmentInView(s, r) {
    var a = segs[2 * s];
    var b = segs[2 * s + 1];
    var ax = nodes[2 * a];
    var ay = nodes[2 * a + 1];
    var bx = nodes[2 * b];
    var by = nodes[2 * b + 1];
    return !(Math.max(ax, bx) < r.minX || Math.min(ax, bx) > r.maxX
      || Math.max(ay, by) < r.minY || Math.min(ay, by) > r.maxY);
  }

  function pathSegment(c, s) {
    var a = segs[2 * s];
    var b = segs[2 * s + 1];
    c.moveTo(sx(nodes[2 * a]), sy(nodes[2 * a + 1]));
    c.lineTo(sx(nodes[2 * b]), sy(nodes[2 * b + 1]));
  }

  // ---- drawing ------------------------------------------------------------------------------

  /** The grid cells in view, as an index range. */
  function cellRange(r) {
    function clampX(v) { return Math.max(0, Math.min(grid.gw - 1, v)); }
    function clampY(v) { return Math.max(0, Math.min(grid.gh - 1, v)); }
    return {
      x0: clampX(Math.floor((r.minX - bounds.minX) / grid.cell)),
      x1: clampX(Math.floor((r.maxX - bounds.minX) / grid.cell)),
      y0: clampY(Math.floor((r.minY - bounds.minY) / grid.cell)),
      y1: clampY(Math.floor((r.maxY - bounds.minY) / grid.cell))
    };
  }

  /**
   * Draws the road network in view: whole levels while they fit the budget, and of the levels beyond
   * it only one segment per screen cell of THIN_CELL_PX (by its midpoint), so that a zoomed-out view of
   * a large map stays quick yet shows where the roads are. Returns {drawn, maxLevel, thinned}.
   */
  function drawNetwork(r) {
    var cr = cellRange(r);
    var maxLevel = -1;
    var total = 0;
    for (var L = 0; L < LEVEL_STYLE.length; L++) {
      var count = 0;
      for (var cy = cr.y0; cy <= cr.y1; cy++) {
        for (var cx = cr.x0; cx <= cr.x1; cx++) {
          var list = grid.cells[L][cy * grid.gw + cx];
          if (list) { count += list.length; }
        }
      }
      if (total + count > SEGMENT_BUDGET) { break; }
      total += count;
      maxLevel = L;
    }
    var ow = Math.ceil(W / THIN_CELL_PX) + 1;
    var occupied = maxLevel < LEVEL_STYLE.length - 1 ? new Uint8Array(ow * (Math.ceil(H / THIN_CELL_PX) + 1)) : null;
    var drawn = 0;
    var thinned = 0;
    var paths = [];
    grid.frame++;
    for (var lv = 0; lv < LEVEL_STYLE.length; lv++) {
      var path = new Path2D();
      paths.push(path);
      var thin = lv > maxLevel;
      for (var y = cr.y0; y <= cr.y1; y++) {
        for (var x = cr.x0; x <= cr.x1; x++) {
          var cell = grid.cells[lv][y * grid.gw + x];
          if (!cell) { continue; }
          for (var i = 0; i < cell.length; i++) {
            var s = cell[i];
            if (grid.seen[s] === grid.frame || !segmentInView(s, r)) { continue; }
            grid.seen[s] = grid.frame;
            var a = segs[2 * s];
            var b = segs[2 * s + 1];
            var ax = sx(nodes[2 * a]);
            var ay = sy(nodes[2 * a + 1]);
            var bx = sx(nodes[2 * b]);
            var by = sy(nodes[2 * b + 1]);
            if (thin) {
              var mx = Math.floor((ax + bx) / 2 / THIN_CELL_PX);
              var my = Math.floor((ay + by) / 2 / THIN_CELL_PX);
              if (mx >= 0 && my >= 0 && mx < ow) {
                var k = my * ow + mx;
                if (occupied[k]) { continue; }
                occupied[k] = 1;
              }
              thinned++;
            }
            path.moveTo(ax, ay);
            path.lineTo(bx, by);
            drawn++;
          }
        }
      }
    }
    for (var j = LEVEL_STYLE.length - 1; j >= 0; j--) {
      ctx.strokeStyle = LEVEL_STYLE[j].colour;
      ctx.lineWidth = LEVEL_STYLE[j].width;
      ctx.stroke(paths[j]);
    }
    return { drawn: drawn, maxLevel: maxLevel, thinned: thinned };
  }

  function drawTruth(r) {
    var route = data.truth.route;
    ctx.beginPath();
    for (var i = 0; i + 3 < route.length; i += 4) {
      var ax = route[i];
      var ay = route[i + 1];
      var bx = route[i + 2];
      var by = route[i + 3];
      if (Math.max(ax, bx) < r.minX || Math.min(ax, bx) > r.maxX
        || Math.max(ay, by) < r.minY || Math.min(ay, by) > r.maxY) { continue; }
      ctx.moveTo(sx(ax), sy(ay));
      ctx.lineTo(sx(bx), sy(by));
    }
    ctx.globalAlpha = 0.6;
    ctx.strokeStyle = '#f2b705';
    ctx.lineWidth = 16;
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  /** The route a variant with a path drove, part by part, as a broad band along the roads. */
  function drawRoute(v, r) {
    v.route.forEach(function (part) {
      ctx.beginPath();
      for (var i = 0; i < part.length; i++) {
        if (segmentInView(part[i], r)) { pathSegment(ctx, part[i]); }
      }
      ctx.globalAlpha = 0.45;
      ctx.strokeStyle = v.colour;
      ctx.lineCap = 'round';
      ctx.lineWidth = 12;
      ctx.stroke();
      ctx.lineCap = 'butt';
      ctx.globalAlpha = 1;
    });
  }

  /** The chosen segments of one variant: wider for earlier layers, so that all stay visible. */
  function drawChosen(v, order, visibleCount, r) {
    ctx.beginPath();
    for (var i = 0; i < v.chosen.length; i++) {
      if (segmentInView(v.chosen[i], r)) { pathSegment(ctx, v.chosen[i]); }
    }
    ctx.globalAlpha = 0.85;
    ctx.strokeStyle = v.colour;
    ctx.lineWidth = 2 + 2 * (visibleCount - 1 - order);
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  function inView(x, y, r) {
    return x >= r.minX && x <= r.maxX && y >= r.minY && y <= r.maxY;
  }

  /** The line from every matched point to its place on the chosen segment. */
  function drawLinks(v, r) {
    ctx.beginPath();
    for (var i = 0; i < v.point.length; i++) {
      if (v.segment[i] < 0) { continue; }
      var p = v.point[i];
      if (!inView(pts.x[p], pts.y[p], r) && !inView(v.sx[i], v.sy[i], r)) { continue; }
      ctx.moveTo(sx(pts.x[p]), sy(pts.y[p]));
      ctx.lineTo(sx(v.sx[i]), sy(v.sy[i]));
    }
    ctx.strokeStyle = v.colour;
    ctx.lineWidth = 1;
    ctx.stroke();
  }

  /** The matched position of every point: coloured by its score with ground truth, else by the variant. */
  function drawMarkers(v, r) {
    var size = view.scale > 0.5 ? 6 : 4;
    var groups = {};
    var drawn = 0;
    for (var i = 0; i < v.point.length; i++) {
      if (v.segment[i] < 0 || !inView(v.sx[i], v.sy[i], r)) { continue; }
      var colour = v.colour;
      if (v.score) {
        var sc = v.score[i];
        colour = sc === null ? UNJUDGED_COLOUR : SCORE_COLOURS[String(sc)];
      }
      (groups[colour] || (groups[colour] = [])).push(i);
    }
    Object.keys(groups).forEach(function (colour) {
      var list = groups[colour];
      ctx.beginPath();
      for (var k = 0; k < list.length; k++) {
        ctx.rect(sx(v.sx[list[k]]) - size / 2, sy(v.sy[list[k]]) - size / 2, size, size);
      }
      ctx.fillStyle = colour;
      ctx.fill();
      ctx.strokeStyle = 'rgba(0,0,0,0.55)';
      ctx.lineWidth = 0.75;
      ctx.stroke();
      drawn += list.length;
    });
    return drawn;
  }

  /** The GPS points in trip order: a thin line through them and a dot each (crowded dots thinned). */
  function drawPoints(r) {
    ctx.beginPath();
    for (var i = 1; i < pointCount; i++) {
      var ax = pts.x[i - 1];
      var ay = pts.y[i - 1];
      var bx = pts.x[i];
      var by = pts.y[i];
      if (Math.max(ax, bx) < r.minX || Math.min(ax, bx) > r.maxX
        || Math.max(ay, by) < r.minY || Math.min(ay, by) > r.maxY) { continue; }
      ctx.moveTo(sx(ax), sy(ay));
      ctx.lineTo(sx(bx), sy(by));
    }
    ctx.strokeStyle = 'rgba(20,20,20,0.55)';
    ctx.lineWidth = 1;
    ctx.stroke();
    ctx.beginPath();
    var lastX = -1e9;
    var lastY = -1e9;
    var drawn = 0;
    for (var j = 0; j < pointCount; j++) {
      if (!inView(pts.x[j], pts.y[j], r)) { continue; }
      var px = sx(pts.x[j]);
      var py = sy(pts.y[j]);
      if (Math.abs(px - lastX) < THIN_PX && Math.abs(py - lastY) < THIN_PX) { continue; }
      ctx.moveTo(px + 2.5, py);
      ctx.arc(px, py, 2.5, 0, 2 * Math.PI);
      lastX = px;
      lastY = py;
      drawn++;
    }
    ctx.fillStyle = '#111111';
    ctx.fill();
    if (pointCount > 0) {
      label(0, 'start');
      label(pointCount - 1, 'end');
    }
    return drawn;
  }

  function label(i, text) {
    ctx.font = 'bold 12px system-ui, sans-serif';
    ctx.lineWidth = 3;
    ctx.strokeStyle = '#ffffff';
    ctx.fillStyle = '#111111';
    ctx.strokeText(text, sx(pts.x[i]) + 6, sy(pts.y[i]) - 6);
    ctx.fillText(text, sx(pts.x[i]) + 6, sy(pts.y[i]) - 6);
  }

  function drawScaleBar() {
    var target = 120 / view.scale;
    var pow = Math.pow(10, Math.floor(Math.log(target) / Math.LN10));
    var len = [5, 2, 1].map(function (f) { return f * pow; }).find(function (l) { return l <= target; }) || pow;
    var px = len * view.scale;
    ctx.fillStyle = 'rgba(255,255,255,0.8)';
    ctx.fillRect(8, H - 30, px + 16, 22);
    ctx.fillStyle = '#222222';
    ctx.fillRect(16, H - 14, px, 3);
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillText(len >= 1000 ? (len / 1000) + ' km' : len + ' m', 16, H - 18);
  }

  function visibleVariants() {
    return data.variants.filter(function (v) { return layerOn['variant:' + v.code]; });
  }

  function draw() {
    var t0 = performance.now();
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, W, H);
    var r = viewRect();
    var network = { drawn: 0, maxLevel: -1, thinned: 0 };
    var points = 0;
    var markers = 0;
    if (layerOn.network) { network = drawNetwork(r); }
    if (layerOn.truth && data.truth) { drawTruth(r); }
    data.variants.forEach(function (v) {
      if (v.route && layerOn['route:' + v.code]) { drawRoute(v, r); }
    });
    var shown = visibleVariants();
    shown.forEach(function (v, i) { drawChosen(v, i, shown.length, r); });
    shown.forEach(function (v) { drawLinks(v, r); });
    if (layerOn.points) { points = drawPoints(r); }
    shown.forEach(function (v) { markers += drawMarkers(v, r); });
    drawScaleBar();
    var ms = performance.now() - t0;
    report(network, points, markers, shown, ms);
    drawHover();
  }

  function report(netDrawn, points, markers, shown, ms) {
    if (errorCount > 0) { return; }
    var d = statusEl.dataset;
    d.state = 'drawn';
    d.segments = String(netDrawn.drawn);
    d.level = String(netDrawn.maxLevel);
    d.thinned = String(netDrawn.thinned);
    d.points = String(points);
    d.markers = String(markers);
    d.layers = Object.keys(layerOn).filter(function (k) { return layerOn[k]; }).join(',');
    d.drawMs = ms.toFixed(1);
    var text = 'In view: ' + netDrawn.drawn.toLocaleString('en') + ' road segments';
    if (netDrawn.thinned > 0) {
      text += ' (' + netDrawn.thinned.toLocaleString('en') + ' of them thinned: one per ' + THIN_CELL_PX
        + ' px; zoom in for every road)';
    }
    text += ', ' + points.toLocaleString('en') + ' GPS points, ' + markers.toLocaleString('en')
      + ' matched positions of ' + shown.length + ' variant' + (shown.length === 1 ? '' : 's')
      + '; drawn in ' + ms.toFixed(0) + ' ms.';
    statusEl.textContent = text;
  }

  var pending = false;
  function redraw() {
    if (pending) { return; }
    pending = true;
    window.requestAnimationFrame(function () {
      pending = false;
      draw();
    });
  }

  // ---- hover --------------------------------------------------------------------------------

  function nearestPoint(mx, my) {
    var best = -1;
    var bestD = HOVER_PX * HOVER_PX;
    for (var i = 0; i < pointCount; i++) {
      var dx = sx(pts.x[i]) - mx;
      var dy = sy(pts.y[i]) - my;
      var d = dx * dx + dy * dy;
      if (d <= bestD) { best = i; bestD = d; }
    }
    return best;
  }

  function drawHover() {
    octx.setTransform(dpr, 0, 0, dpr, 0, 0);
    octx.clearRect(0, 0, W, H);
    if (hovered < 0) { return; }
    octx.beginPath();
    octx.arc(sx(pts.x[hovered]), sy(pts.y[hovered]), 7, 0, 2 * Math.PI);
    octx.strokeStyle = '#ff1744';
    octx.lineWidth = 2.5;
    octx.stroke();
  }

  function esc(s) {
    return String(s).replace(/[&<>"']/g, function (c) {
      return { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c];
    });
  }

  function num(v, digits) {
    return v === null || v === undefined ? '\u2013' : Number(v).toFixed(digits);
  }

  function angle(v) {
    return v === null || v === undefined ? '\u2013'
      : Number(v).toFixed(3) + ' (' + (v * 180 / Math.PI).toFixed(1) + '\u00b0)';
  }

  function tooltipHtml(p) {
    var speed = pts.speedMps[p];
    var when = pts.time[p] === null ? 'no time' : pts.time[p];
    var h = '<b>Point ' + pts.index[p] + '</b> &middot; ' + esc(when) + ' &middot; speed '
      + (speed === null ? 'unknown' : num(speed, 2) + ' m/s (' + num(speed * 3.6, 1) + ' km/h)')
      + '<br>' + num(pts.latDeg[p], 6) + ', ' + num(pts.lonDeg[p], 6);
    var rows = '';
    data.variants.forEach(function (v) {
      var i = v.row[p];
      var hidden = layerOn['variant:' + v.code] ? '' : ' style="color:#999"';
      if (i < 0) {
        rows += '<tr' + hidden + '><th>' + esc(v.code) + '</th><td colspan="10" style="text-align:left">'
          + 'not asked (the first two points open the window)</td></tr>';
        return;
      }
      var status = statusNames[v.status[i]];
      var seg = v.segment[i];
      rows += '<tr' + hidden + '><th>' + esc(v.code) + '</th><td>' + esc(status.toLowerCase().replace(/_/g, ' '))
        + '</td><td>' + v.candidates[i] + '</td><td style="text-align:left">'
        + (seg < 0 ? '\u2013' : esc(data.segmentLabels[String(seg)] || ('segment ' + seg))) + '</td><td>'
        + num(v.distanceM[i], 2) + '</td><td>' + angle(v.aRad[i]) + '</td><td>' + angle(v.bRad[i]) + '</td><td>'
        + num(v.distanceWeight[i], 3) + '</td><td>' + (v.weight[i] === null ? '\u2013' : esc(v.weight[i])
        + (v.lowerWins ? ' cost' : '')) + '</td>'
        + (v.score ? '<td>' + (v.score[i] === null ? 'not judged' : v.score[i]) + '</td>' : '') + '</tr>';
    });
    return h + '<table><thead><tr><th>variant</th><th>status</th><th>candidates</th><th>chosen segment</th>'
      + '<th>d [m]</th><th>a [rad]</th><th>b [rad]</th><th>w_d</th><th>weight</th>'
      + (data.truth ? '<th>score</th>' : '') + '</tr></thead><tbody>' + rows + '</tbody></table>';
  }

  function showTooltip(p, mx, my) {
    tooltip.innerHTML = tooltipHtml(p);
    tooltip.hidden = false;
    var tw = tooltip.offsetWidth;
    var th = tooltip.offsetHeight;
    tooltip.style.left = Math.max(0, Math.min(W - tw, mx + 14)) + 'px';
    tooltip.style.top = (my + 14 + th > H ? Math.max(0, my - 14 - th) : my + 14) + 'px';
  }

  function hover(mx, my) {
    var p = nearestPoint(mx, my);
    if (p !== hovered) {
      hovered = p;
      drawHover();
    }
    if (p < 0) {
      tooltip.hidden = true;
    } else {
      showTooltip(p, mx, my);
    }
  }

  // ---- interaction --------------------------------------------------------------------------

  var drag = null;

  function local(e) {
    var b = canvas.getBoundingClientRect();
    return { x: e.clientX - b.left, y: e.clientY - b.top };
  }

  function zoomAt(mx, my, factor) {
    var wx = view.cx + (mx - W / 2) / view.scale;
    var wy = view.cy - (my - H / 2) / view.scale;
    view.scale = Math.max(1e-4, Math.min(400, view.scale * factor));
    view.cx = wx - (mx - W / 2) / view.scale;
    view.cy = wy + (my - H / 2) / view.scale;
    redraw();
  }

  canvas.addEventListener('mousedown', function (e) {
    if (e.button !== 0) { return; }
    drag = { x: e.clientX, y: e.clientY, cx: view.cx, cy: view.cy };
    canvas.style.cursor = 'grabbing';
    e.preventDefault();
  });
  window.addEventListener('mousemove', function (e) {
    if (drag) {
      view.cx = drag.cx - (e.clientX - drag.x) / view.scale;
      view.cy = drag.cy + (e.clientY - drag.y) / view.scale;
      tooltip.hidden = true;
      redraw();
      return;
    }
    if (e.target === canvas) {
      var m = local(e);
      hover(m.x, m.y);
    }
  });
  window.addEventListener('mouseup', function () {
    drag = null;
    canvas.style.cursor = 'grab';
  });
  canvas.addEventListener('mouseleave', function () {
    if (!drag) {
      hovered = -1;
      tooltip.hidden = true;
      drawHover();
    }
  });
  canvas.addEventListener('wheel', function (e) {
    e.preventDefault();
    var m = local(e);
    var dy = e.deltaMode === 1 ? e.deltaY * 40 : e.deltaMode === 2 ? e.deltaY * 400 : e.deltaY;
    zoomAt(m.x, m.y, Math.exp(-dy * 0.0015));
  }, { passive: false });
  canvas.addEventListener('dblclick', function (e) {
    var m = local(e);
    zoomAt(m.x, m.y, e.shiftKey ? 0.5 : 2);
  });
  document.getElementById('fit').addEventListener('click', function () {
    fit();
    redraw();
  });
  window.addEventListener('resize', function () {
    resize();
    redraw();
  });
  document.querySelectorAll('#layers input[data-layer]').forEach(function (box) {
    layerOn[box.dataset.layer] = box.checked;
    box.addEventListener('change', function () {
      layerOn[box.dataset.layer] = box.checked;
      redraw();
    });
  });

  function legend() {
    var el = document.getElementById('legend');
    if (data.truth) {
      el.innerHTML = 'Matched positions (squares on the chosen segments), by score: '
        + '<span class="swatch" style="background:' + SCORE_COLOURS['2'] + '"></span>2 on the true route'
        + '<span class="swatch" style="background:' + SCORE_COLOURS['1'] + '"></span>1 right direction'
        + '<span class="swatch" style="background:' + SCORE_COLOURS['-1'] + '"></span>-1 wrong'
        + '<span class="swatch" style="background:' + UNJUDGED_COLOUR + '"></span>not judged (over 50 m from the '
        + 'route)' + (data.truth.missing > 0 ? '; ' + data.truth.missing + ' true segments are not in the map' : '');
    } else {
      el.textContent = 'Matched positions (squares on the chosen segments) and the chosen segments are drawn in '
        + 'the colour of their variant; thin lines join each GPS point to its matched position.';
    }
  }

  /**
   * A view asked for in the address: #point=N centres on GPS point N (its position in the trip) and
   * shows its details, #zoom=Z sets the scale [CSS px per m], #layers=A,B shows only the layers named
   * (network, truth, points, variant:CODE, route:CODE); e.g. report.html#point=500&zoom=2&layers=points,variant:AV.
   */
  function viewFromAddress() {
    var q = {};
    window.location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      var i = kv.indexOf('=');
      if (i > 0) { q[decodeURIComponent(kv.slice(0, i))] = decodeURIComponent(kv.slice(i + 1)); }
    });
    var p = parseInt(q.point, 10);
    if (p >= 0 && p < pointCount) {
      view.cx = pts.x[p];
      view.cy = pts.y[p];
    }
    var z = parseFloat(q.zoom);
    if (z > 0 && isFinite(z)) { view.scale = Math.max(1e-4, Math.min(400, z)); }
    if (q.layers !== undefined) {
      var wanted = q.layers.split(',');
      document.querySelectorAll('#layers input[data-layer]').forEach(function (box) {
        box.checked = wanted.indexOf(box.dataset.layer) >= 0;
        layerOn[box.dataset.layer] = box.checked;
      });
    }
    return p >= 0 && p < pointCount ? p : -1;
  }

  legend();
  resize();
  fit();
  var asked = viewFromAddress();
  draw();
  if (asked >= 0) {
    hovered = asked;
    drawHover();
    showTooltip(asked, sx(pts.x[asked]), sy(pts.y[asked]));
  }
}());
