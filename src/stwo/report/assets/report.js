// The stwo report page. Data come from the JSON block above; every name in it
// is untrusted text and reaches the page only through textContent or canvas
// fillText. Per-step UAV positions are precomputed in typed arrays; the
// background (buildings, holes, BSs) and the trails live on their own canvases
// and are redrawn only when the view changes, trails incrementally in time.
(function () {
  'use strict';
  const scriptStartMs = performance.now();
  const data = JSON.parse(document.getElementById('stwo-data').textContent);
  const sc = data.scenario;
  const W = sc.width, res = sc.resolution_m;
  const worldW = Math.max(1, (sc.width - 1) * res), worldH = Math.max(1, (sc.height - 1) * res);
  const bss = sc.base_stations;
  const $ = (id) => document.getElementById(id);
  const el = (tag, text) => { const e = document.createElement(tag); if (text !== undefined) e.textContent = text; return e; };
  const dpr = window.devicePixelRatio || 1;

  const palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#17becf',
    '#bcbd22', '#7f7f7f'];
  const colourOf = (i) => i < palette.length ? palette[i] : 'hsl(' + ((i * 137.508) % 360).toFixed(1) + ',65%,42%)';
  const bsColour = bss.map((_, b) => colourOf(b));
  const aggNames = [...new Set(bss.map((b) => b.agg))];
  const aggOf = bss.map((b) => aggNames.indexOf(b.agg));
  const aggColour = aggNames.map((_, g) => 'hsl(' + ((g * 97 + 200) % 360) + ',45%,35%)');

  // Coverage holes as row runs [i0, j, i1] (node indices, inclusive).
  const holeRects = [];
  {
    let n = 0, hole = false;
    for (const run of sc.holes) {
      if (hole) {
        let a = n;
        const end = n + run;
        while (a < end) {
          const j = Math.floor(a / W), rowEnd = Math.min(end, (j + 1) * W);
          holeRects.push([a - j * W, j, rowEnd - 1 - j * W]);
          a = rowEnd;
        }
      }
      n += run;
      hole = !hole;
    }
  }
  const maxBuildingH = Math.max(1, ...sc.buildings.map((b) => b.height_m));

  // Per result: positions and serving BS per (step, UAV), -1 when not airborne.
  function prepare(r) {
    const n = r.uavs.length;
    let steps = r.link_loads.length ? r.link_loads[0].length : 1;
    for (const u of r.uavs) steps = Math.max(steps, u.departure + u.path.length);
    const xs = new Float32Array(steps * n), ys = new Float32Array(steps * n);
    const serv = new Int32Array(steps * n).fill(-1);
    r.uavs.forEach((u, k) => {
      for (let s = 0; s < u.path.length; ++s) {
        const idx = (u.departure + s) * n + k, node = u.path[s];
        xs[idx] = (node % W) * res;
        ys[idx] = Math.floor(node / W) * res;
        serv[idx] = u.serving[s];
      }
    });
    const index = new Map(r.uavs.map((u, k) => [u.id, k]));
    let maxRatio = 1;
    const ratios = r.link_loads.map((series, l) => series.map((v) => v / sc.links[l].capacity_gbps));
    for (const s of ratios) for (const v of s) maxRatio = Math.max(maxRatio, v);
    return { r, n, steps, xs, ys, serv, index, ratios, maxRatio };
  }

  const prepared = new Map();
  let cur = null, t = 0, selected = null, playing = false;
  const view = { scale: 1, ox: 0, oy: 0 };
  const canvas = $('map'), ctx = canvas.getContext('2d');
  const bgCanvas = document.createElement('canvas'), bg = bgCanvas.getContext('2d');
  const tr = canvas.getContext('2d');  // creates the trails' ImageData
  let bgDirty = true, trailUpTo = -1;  // trails drawn for steps (0, trailUpTo]
  let userMovedView = false;

  const px = (x) => view.ox + x * view.scale;
  const py = (y) => view.oy + (worldH - y) * view.scale;

  function fitView() {
    const pad = 24 * dpr;
    view.scale = Math.min((canvas.width - 2 * pad) / worldW, (canvas.height - 2 * pad) / worldH);
    view.ox = (canvas.width - worldW * view.scale) / 2;
    view.oy = (canvas.height - worldH * view.scale) / 2;
    viewChanged();
  }
  function viewChanged() { bgDirty = true; trailUpTo = -1; }

  function resize() {
    const wrap = $('map-wrap');
    const w = Math.max(1, Math.round(wrap.clientWidth * dpr)), h = Math.max(1, Math.round(wrap.clientHeight * dpr));
    if (w === canvas.width && h === canvas.height) return;
    for (const c of [canvas, bgCanvas]) { c.width = w; c.height = h; }
    if (userMovedView) viewChanged(); else fitView();
  }

  function drawBackground() {
    bg.setTransform(1, 0, 0, 1, 0, 0);
    bg.fillStyle = '#fafafa';
    bg.fillRect(0, 0, bgCanvas.width, bgCanvas.height);
    const cell = res * view.scale;
    bg.fillStyle = '#ffffff';
    bg.strokeStyle = '#bbb';
    bg.fillRect(px(0) - cell / 2, py(worldH) - cell / 2, worldW * view.scale + cell, worldH * view.scale + cell);
    bg.strokeRect(px(0) - cell / 2, py(worldH) - cell / 2, worldW * view.scale + cell, worldH * view.scale + cell);
    bg.fillStyle = 'rgba(123, 31, 162, 0.16)';
    for (const [i0, j, i1] of holeRects)
      bg.fillRect(px(i0 * res) - cell / 2, py(j * res) - cell / 2, (i1 - i0 + 1) * cell, cell);
    for (const b of sc.buildings) {
      const shade = Math.round(215 - 150 * Math.min(1, b.height_m / maxBuildingH));
      bg.beginPath();
      for (const ring of b.rings) {
        ring.forEach(([x, y], i) => (i ? bg.lineTo(px(x), py(y)) : bg.moveTo(px(x), py(y))));
        bg.closePath();
      }
      bg.fillStyle = 'rgb(' + shade + ',' + shade + ',' + (shade + 8) + ')';
      bg.fill('evenodd');
      bg.lineWidth = (b.no_fly ? 2 : 1) * dpr;
      bg.strokeStyle = b.no_fly ? '#222' : '#777';
      bg.stroke();
    }
    // Backhaul grouping: each AGG at the centre of its BSs, joined to them.
    bg.font = 11 * dpr + 'px sans-serif';
    aggNames.forEach((name, g) => {
      const members = bss.filter((_, b) => aggOf[b] === g);
      const cx = members.reduce((s, b) => s + b.x, 0) / members.length;
      const cy = members.reduce((s, b) => s + b.y, 0) / members.length;
      bg.strokeStyle = aggColour[g];
      bg.lineWidth = 1.5 * dpr;
      bg.setLineDash([6 * dpr, 4 * dpr]);
      bg.beginPath();
      for (const b of members) { bg.moveTo(px(cx), py(cy)); bg.lineTo(px(b.x), py(b.y)); }
      bg.stroke();
      bg.setLineDash([]);
      const s = 6 * dpr;
      bg.fillStyle = aggColour[g];
      bg.beginPath();
      bg.moveTo(px(cx), py(cy) - s); bg.lineTo(px(cx) + s, py(cy)); bg.lineTo(px(cx), py(cy) + s); bg.lineTo(px(cx) - s, py(cy));
      bg.fill();
      bg.fillText(name, px(cx) + s + 2, py(cy) + 4 * dpr);
    });
    bss.forEach((b, i) => {
      bg.beginPath();
      bg.arc(px(b.x), py(b.y), 7 * dpr, 0, 2 * Math.PI);
      bg.fillStyle = bsColour[i];
      bg.fill();
      bg.lineWidth = 2.5 * dpr;
      bg.strokeStyle = aggColour[aggOf[i]];
      bg.stroke();
      bg.fillStyle = '#111';
      bg.fillText(b.name, px(b.x) + 9 * dpr, py(b.y) - 8 * dpr);
    });
    bgPixels = new Uint32Array(bg.getImageData(0, 0, bgCanvas.width, bgCanvas.height).data.buffer);
    bgDirty = false;
    trailUpTo = -1;
  }

  const trailMode = () => $('trails').value;
  // Trails are rasterised by hand into a copy of the background's pixels
  // (1-pixel lines blended 60 % over the background in the colour of the
  // serving BS): a million segments cost tens of milliseconds this way,
  // seconds as canvas strokes; a frame then costs one putImageData.
  let bgPixels = null, trailPixels = null, trailImage = null;
  const rgbOf = bsColour.map((c) => {
    const probe = document.createElement('canvas').getContext('2d');
    probe.fillStyle = c;
    probe.fillRect(0, 0, 1, 1);
    return Array.from(probe.getImageData(0, 0, 1, 1).data.slice(0, 3));
  });
  function clearTrails() {
    if (!trailImage || trailImage.width !== bgCanvas.width || trailImage.height !== bgCanvas.height) {
      trailImage = tr.createImageData(bgCanvas.width, bgCanvas.height);
      trailPixels = new Uint32Array(trailImage.data.buffer);
    }
    trailPixels.set(bgPixels);
  }
  function addTrails(a, b) {
    const { n, xs, ys, serv } = cur, w = trailImage.width, h = trailImage.height, pix = trailPixels, base = bgPixels;
    const scale = view.scale, ox = view.ox, oy = view.oy;
    for (let s = Math.max(1, a + 1); s <= b; ++s) {
      const o = s * n, p = (s - 1) * n;
      for (let k = 0; k < n; ++k) {
        const bs = serv[o + k];
        if (bs < 0 || serv[p + k] < 0) continue;
        const x0 = ox + xs[p + k] * scale, y0 = oy + (worldH - ys[p + k]) * scale;
        const x1 = ox + xs[o + k] * scale, y1 = oy + (worldH - ys[o + k]) * scale;
        if ((x0 < 0 && x1 < 0) || (y0 < 0 && y1 < 0) || (x0 >= w && x1 >= w) || (y0 >= h && y1 >= h)) continue;
        const len = Math.ceil(Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0))) || 1;
        const dx = (x1 - x0) / len, dy = (y1 - y0) / len, [cr, cg, cb] = rgbOf[bs];
        const r6 = cr * 154, g6 = cg * 154, b6 = cb * 154;
        for (let i = 0, x = x0, y = y0; i <= len; ++i, x += dx, y += dy) {
          const xi = x | 0, yi = y | 0;
          if (xi < 0 || yi < 0 || xi >= w || yi >= h) continue;
          const at = yi * w + xi, under = base[at];
          pix[at] = (255 << 24 | ((under >>> 16 & 255) * 102 + b6) >> 8 << 16 |
                     ((under >>> 8 & 255) * 102 + g6) >> 8 << 8 | ((under & 255) * 102 + r6) >> 8) >>> 0;
        }
      }
    }
  }

  function updateTrails() {
    const mode = trailMode();
    if (mode === 'none') return;
    if (mode === 'recent' || trailUpTo < 0 || t < trailUpTo) {
      clearTrails();
      trailUpTo = mode === 'recent' ? Math.max(0, t - 30) : 0;
    }
    if (t > trailUpTo) { addTrails(trailUpTo, t); trailUpTo = t; }
  }

  function airborne(k) { return cur.serv[t * cur.n + k] >= 0; }

  function follow() {
    if (selected === null || !$('follow').checked) return;
    const k = cur.index.get(selected);
    if (k === undefined || !airborne(k)) return;
    const x = px(cur.xs[t * cur.n + k]), y = py(cur.ys[t * cur.n + k]);
    const m = 0.2;  // recentre only when the UAV leaves the middle of the map
    if (x < canvas.width * m || x > canvas.width * (1 - m) || y < canvas.height * m || y > canvas.height * (1 - m)) {
      view.ox += canvas.width / 2 - x;
      view.oy += canvas.height / 2 - y;
      viewChanged();
    }
  }

  function render() {
    follow();
    if (bgDirty) drawBackground();
    updateTrails();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (trailMode() === 'none') ctx.drawImage(bgCanvas, 0, 0);
    else ctx.putImageData(trailImage, 0, 0);
    const { n, xs, ys, serv } = cur;
    const o = t * n, dots = bss.map(() => new Path2D()), rad = 3.2 * dpr;
    for (let k = 0; k < n; ++k) {
      const bs = serv[o + k];
      if (bs < 0) continue;
      const x = px(xs[o + k]), y = py(ys[o + k]);
      dots[bs].moveTo(x + rad, y);
      dots[bs].arc(x, y, rad, 0, 2 * Math.PI);
    }
    dots.forEach((d, bs) => { ctx.fillStyle = bsColour[bs]; ctx.fill(d); });
    if (selected !== null) drawSelected();
    drawUavChart();
    drawLoadCursor();
  }

  function drawSelected() {
    const k = cur.index.get(selected);
    if (k === undefined) return;
    const u = cur.r.uavs[k];
    ctx.beginPath();
    u.path.forEach((node, s) => {
      const x = px((node % W) * res), y = py(Math.floor(node / W) * res);
      s ? ctx.lineTo(x, y) : ctx.moveTo(x, y);
    });
    ctx.strokeStyle = 'rgba(0,0,0,0.75)';
    ctx.lineWidth = 2 * dpr;
    ctx.setLineDash([5 * dpr, 3 * dpr]);
    ctx.stroke();
    ctx.setLineDash([]);
    if (!airborne(k)) return;
    const x = px(cur.xs[t * cur.n + k]), y = py(cur.ys[t * cur.n + k]);
    ctx.beginPath();
    ctx.arc(x, y, 7 * dpr, 0, 2 * Math.PI);
    ctx.lineWidth = 2.5 * dpr;
    ctx.strokeStyle = '#000';
    ctx.stroke();
    ctx.font = 'bold ' + 12 * dpr + 'px sans-serif';
    ctx.fillStyle = '#000';
    ctx.fillText('UAV ' + selected, x + 9 * dpr, y + 4 * dpr);
  }

  // Charts: a static layer per method and size, a cursor per frame.
  function sizeChart(c) {
    const w = Math.round(c.clientWidth * dpr), h = Math.round(c.clientHeight * dpr);
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; return true; }
    return false;
  }
  const chartPad = { l: 40, r: 8, t: 8, b: 18 };
  function chartFrame(c, steps, y0, y1) {
    const l = chartPad.l * dpr, r = c.width - chartPad.r * dpr, top = chartPad.t * dpr, b = c.height - chartPad.b * dpr;
    return {
      l, r, top, b,
      x: (s) => l + (r - l) * (steps > 1 ? s / (steps - 1) : 0),
      y: (v) => b - (b - top) * (v - y0) / (y1 - y0),
      s: (cx) => Math.round((cx - l) / (r - l) * (steps - 1)),
    };
  }
  function axes(g, f, y0, y1, ticks, fmt, steps) {
    g.strokeStyle = '#999';
    g.lineWidth = 1;
    g.strokeRect(f.l, f.top, f.r - f.l, f.b - f.top);
    g.fillStyle = '#444';
    g.font = 10 * dpr + 'px sans-serif';
    for (const v of ticks) if (v >= y0 && v <= y1) g.fillText(fmt(v), 2 * dpr, f.y(v) + 3 * dpr);
    g.fillText('t = 0', f.l, g.canvas.height - 4 * dpr);
    g.fillText(String(steps - 1), f.r - 24 * dpr, g.canvas.height - 4 * dpr);
  }

  const loadChart = $('load-chart'), loadStatic = document.createElement('canvas');
  let loadFrame = null;
  function drawLoadStatic() {
    sizeChart(loadChart);
    loadStatic.width = loadChart.width;
    loadStatic.height = loadChart.height;
    const g = loadStatic.getContext('2d'), y1 = cur.maxRatio * 1.05;
    const f = chartFrame(loadStatic, cur.steps, 0, y1);
    loadFrame = f;
    g.clearRect(0, 0, loadStatic.width, loadStatic.height);
    axes(g, f, 0, y1, [0, 0.5, 1, 1.5, 2, 3, 4, 5], (v) => v.toFixed(1), cur.steps);
    cur.ratios.forEach((series, l) => {
      g.beginPath();
      series.forEach((v, s) => (s ? g.lineTo(f.x(s), f.y(v)) : g.moveTo(f.x(s), f.y(v))));
      g.strokeStyle = colourOf(l);
      g.lineWidth = 1.2 * dpr;
      g.stroke();
    });
    for (const [v, colour, label] of [[sc.theta, '#ef6c00', '\u03b8 = ' + sc.theta], [1, '#c62828', '1.0']]) {
      g.setLineDash([5 * dpr, 4 * dpr]);
      g.strokeStyle = colour;
      g.beginPath(); g.moveTo(f.l, f.y(v)); g.lineTo(f.r, f.y(v)); g.stroke();
      g.setLineDash([]);
      g.fillStyle = colour;
      g.fillText(label, f.r - 40 * dpr, f.y(v) - 3 * dpr);
    }
  }
  function drawLoadCursor() {
    if (sizeChart(loadChart) || !loadFrame) drawLoadStatic();
    const g = loadChart.getContext('2d');
    g.clearRect(0, 0, loadChart.width, loadChart.height);
    g.drawImage(loadStatic, 0, 0);
    g.strokeStyle = '#000';
    g.beginPath(); g.moveTo(loadFrame.x(t), loadFrame.top); g.lineTo(loadFrame.x(t), loadFrame.b); g.stroke();
  }
  loadChart.addEventListener('mousemove', (e) => {
    if (!loadFrame) return;
    const s = Math.max(0, Math.min(cur.steps - 1, loadFrame.s(e.offsetX * dpr)));
    const rows = cur.ratios.map((series, l) => [series[s] ?? 0, l]).sort((a, b) => b[0] - a[0]).slice(0, 5);
    $('load-hover').textContent = 't = ' + s + '\n' + rows.map(([v, l]) =>
      sc.links[l].name + ': ' + v.toFixed(3) + '  (' + cur.r.link_loads[l][s] + ' / ' + sc.links[l].capacity_gbps +
      ' Gbps)').join('\n');
  });

  const uavChart = $('uav-chart');
  function drawUavChart() {
    sizeChart(uavChart);
    const g = uavChart.getContext('2d');
    g.clearRect(0, 0, uavChart.width, uavChart.height);
    const k = selected === null ? undefined : cur.index.get(selected);
    if (k === undefined) {
      g.fillStyle = '#777';
      g.font = 12 * dpr + 'px sans-serif';
      g.fillText('select a UAV (click it on the map, or type its id)', 10 * dpr, 30 * dpr);
      return;
    }
    const u = cur.r.uavs[k];
    const lo = Math.min(sc.rsrp_target_dbm, ...u.rsrp) - 2, hi = Math.max(sc.rsrp_target_dbm, ...u.rsrp) + 2;
    const f = chartFrame(uavChart, cur.steps, lo, hi);
    const ticks = [];
    for (let v = Math.ceil(lo / 5) * 5; v <= hi; v += 5) ticks.push(v);
    axes(g, f, lo, hi, ticks, (v) => String(v), cur.steps);
    g.setLineDash([5 * dpr, 4 * dpr]);
    g.strokeStyle = '#555';
    g.beginPath(); g.moveTo(f.l, f.y(sc.rsrp_target_dbm)); g.lineTo(f.r, f.y(sc.rsrp_target_dbm)); g.stroke();
    g.setLineDash([]);
    g.lineWidth = 2 * dpr;
    for (let s = 1; s < u.rsrp.length; ++s) {  // coloured by the serving BS
      g.strokeStyle = bsColour[u.serving[s]];
      g.beginPath();
      g.moveTo(f.x(u.departure + s - 1), f.y(u.rsrp[s - 1]));
      g.lineTo(f.x(u.departure + s), f.y(u.rsrp[s]));
      g.stroke();
    }
    g.strokeStyle = '#000';
    g.lineWidth = 1;
    g.beginPath(); g.moveTo(f.x(t), f.top); g.lineTo(f.x(t), f.b); g.stroke();
  }

  function updateUavInfo() {
    const info = $('uav-info');
    const k = selected === null ? undefined : cur.index.get(selected);
    $('selected-id').textContent = k === undefined ? 'none selected' : String(selected);
    if (k === undefined) { info.textContent = ''; return; }
    const u = cur.r.uavs[k], s = t - u.departure;
    let now = 'not airborne at t = ' + t;
    if (s >= 0 && s < u.path.length)
      now = 't = ' + t + ': served by ' + bss[u.serving[s]].name + ', RSRP ' + u.rsrp[s].toFixed(2) + ' dBm';
    info.textContent = 'departure ' + u.departure + ', arrival ' + (u.departure + u.path.length - 1) + ', length ' +
      u.length_m.toFixed(1) + ' m\n' + now + '\n(line: RSRP coloured by serving BS; dashed: target ' +
      sc.rsrp_target_dbm + ' dBm)';
  }

  function setTime(v) {
    t = Math.max(0, Math.min(cur.steps - 1, Math.round(Number(v) || 0)));
    $('slider').value = String(t);
    $('time-label').textContent = 't = ' + t + ' / ' + (cur.steps - 1);
    updateUavInfo();
    render();
  }

  function selectUav(id) {
    const k = cur.index.get(Number(id));
    if (id === null || k === undefined) {
      selected = null;
      if (id !== null) $('status').textContent = 'no UAV with id ' + id;
    } else {
      selected = Number(id);
      $('status').textContent = '';
    }
    updateUavInfo();
    render();
    return selected !== null;
  }

  function buildMetrics() {
    const table = $('metrics');
    table.replaceChildren();
    const head = el('tr');
    head.append(el('th', 'metric'));
    data.results.forEach((r) => { const th = el('th', r.label + (r.name !== r.label ? ' (' + r.name + ')' : '')); th.dataset.method = r.name; head.append(th); });
    table.append(head);
    const keys = [];
    for (const [key, v] of Object.entries(data.results[0].metrics)) {
      if (v !== null && typeof v === 'object') for (const sub of Object.keys(v)) keys.push([key, sub]);
      else keys.push([key, null]);
    }
    for (const [key, sub] of keys) {
      const tr = el('tr');
      tr.append(el('td', sub ? key + '.' + sub : key));
      for (const r of data.results) {
        let v = r.metrics[key];
        if (sub) v = v ? v[sub] : undefined;
        const td = el('td', typeof v === 'number' ? (Number.isInteger(v) ? String(v) : v.toFixed(4)) : String(v ?? ''));
        td.dataset.method = r.name;
        tr.append(td);
      }
      table.append(tr);
    }
  }

  function setMethod(name) {
    const r = data.results.find((x) => x.name === name);
    if (!r) return false;
    if (!prepared.has(name)) prepared.set(name, prepare(r));
    cur = prepared.get(name);
    $('method').value = name;
    $('slider').max = String(cur.steps - 1);
    for (const c of $('metrics').querySelectorAll('[data-method]')) c.classList.toggle('current', c.dataset.method === name);
    if (selected !== null && !cur.index.has(selected)) selected = null;
    trailUpTo = -1;
    loadFrame = null;
    setTime(t);
    return true;
  }

  function buildLegend() {
    const legend = $('legend');
    bss.forEach((b, i) => {
      const item = el('span'), sw = el('span');
      sw.className = 'swatch';
      sw.style.background = bsColour[i];
      item.append(sw, document.createTextNode(b.name + ' (' + b.agg + ')'));
      legend.append(item);
    });
    const holes = el('span'), sw = el('span');
    sw.className = 'swatch';
    sw.style.background = 'rgba(123, 31, 162, 0.3)';
    holes.append(sw, document.createTextNode('coverage hole'));
    legend.append(holes, el('span', 'buildings: darker = taller, black outline = no-fly; UAVs and trails coloured by serving BS'));
  }

  // Interaction.
  let drag = null;
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const f = Math.exp(-e.deltaY * 0.0015), x = e.offsetX * dpr, y = e.offsetY * dpr;
    view.ox = x - (x - view.ox) * f;
    view.oy = y - (y - view.oy) * f;
    view.scale *= f;
    userMovedView = true;
    viewChanged();
    render();
  }, { passive: false });
  canvas.addEventListener('mousedown', (e) => { drag = { x: e.offsetX, y: e.offsetY, moved: 0 }; });
  window.addEventListener('mouseup', (e) => {
    if (drag && drag.moved < 4 && e.target === canvas) pick(e.offsetX * dpr, e.offsetY * dpr);
    drag = null;
  });
  canvas.addEventListener('mousemove', (e) => {
    if (!drag) return;
    const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
    drag.moved += Math.abs(dx) + Math.abs(dy);
    drag.x = e.offsetX;
    drag.y = e.offsetY;
    if (drag.moved < 4) return;
    view.ox += dx * dpr;
    view.oy += dy * dpr;
    userMovedView = true;
    viewChanged();
    render();
  });
  function pick(x, y) {
    let best = null, bestD = (10 * dpr) ** 2;
    const o = t * cur.n;
    for (let k = 0; k < cur.n; ++k) {
      if (cur.serv[o + k] < 0) continue;
      const d = (px(cur.xs[o + k]) - x) ** 2 + (py(cur.ys[o + k]) - y) ** 2;
      if (d < bestD) { bestD = d; best = cur.r.uavs[k].id; }
    }
    selectUav(best);
  }

  let lastFrame = 0, carry = 0;
  function tick(now) {
    if (!playing) return;
    carry += (now - lastFrame) / 1000 * Number($('speed').value);
    lastFrame = now;
    if (carry >= 1) {
      const step = Math.floor(carry);
      carry -= step;
      setTime(t + step);
      if (t >= cur.steps - 1) { setPlaying(false); return; }
    }
    requestAnimationFrame(tick);
  }
  function setPlaying(on) {
    playing = on;
    $('play').textContent = on ? 'pause' : 'play';
    if (on) {
      if (t >= cur.steps - 1) setTime(0);
      lastFrame = performance.now();
      carry = 0;
      requestAnimationFrame(tick);
    }
  }

  $('scenario-name').textContent = sc.name;
  document.title = 'stwo report: ' + sc.name;
  for (const r of data.results) {
    const o = el('option', r.label + ' (' + r.name + ')');
    o.value = r.name;
    $('method').append(o);
  }
  const ids = $('uav-ids');
  for (const u of data.results[0].uavs) { const o = el('option'); o.value = String(u.id); ids.append(o); }
  $('method').addEventListener('change', (e) => setMethod(e.target.value));
  $('slider').addEventListener('input', (e) => setTime(e.target.value));
  $('play').addEventListener('click', () => setPlaying(!playing));
  $('trails').addEventListener('change', () => { trailUpTo = -1; render(); });
  $('fit').addEventListener('click', () => { userMovedView = false; fitView(); render(); });
  $('search').addEventListener('change', (e) => { if (e.target.value.trim() !== '') selectUav(Number(e.target.value)); });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== 'range') return;
    if (e.key === ' ') { e.preventDefault(); setPlaying(!playing); }
    else if (e.key === 'ArrowRight') setTime(t + 1);
    else if (e.key === 'ArrowLeft') setTime(t - 1);
  });
  window.addEventListener('resize', () => { resize(); loadFrame = null; render(); });

  buildLegend();
  buildMetrics();
  resize();

  // The test hook (SPEC §11).
  window.stwoReport = {
    ready: false,
    methods: data.results.map((r) => r.name),
    setMethod,
    get steps() { return cur.steps; },
    setTime,
    time: () => t,
    uavIds: data.results[0].uavs.map((u) => u.id),
    selectUav: (id) => selectUav(id),
    selectedUav: () => selected,
    uavPixel(id) {
      const k = cur.index.get(Number(id));
      if (k === undefined || !airborne(k)) return null;
      return [px(cur.xs[t * cur.n + k]), py(cur.ys[t * cur.n + k])];
    },
    // canvas pixel = (offsetX + x * scale, offsetY + (worldHeight - y) * scale), x, y in metres
    view: () => ({ scale: view.scale, offsetX: view.ox, offsetY: view.oy, worldHeight: worldH }),
  };
  setMethod(data.results[0].name);
  // A link can open a state: report.html#method=stwo&t=120&uav=42&follow=0.
  const state = new URLSearchParams(location.hash.slice(1));
  if (state.has('method')) setMethod(state.get('method'));
  if (state.get('follow') === '0') $('follow').checked = false;
  if (state.has('uav')) selectUav(Number(state.get('uav')));
  if (state.has('t')) setTime(state.get('t'));
  // Page-load milestones (ms since navigation), for measurements.
  window.stwoReport.timing = { scriptStartMs, readyMs: performance.now() };
  window.stwoReport.ready = true;
})();
