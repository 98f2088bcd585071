// The stwo report page. Data come from the JSON block above; every name in it
// is untrusted text and reaches the page only through textContent or canvas
// fillText. Per-step UAV positions are precomputed in typed arrays; the
// background (buildings, holes, BSs) is a cached canvas redrawn only when the
// view changes, and trails are added to a copy of its pixels step by step.
// Part 1 of 2 (report_panels.js follows): data, the map and its layers. Both
// parts run inside one function in page.html, so they share its scope.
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
  const aggLabel = aggNames.map((name) => bss.find((b) => b.agg === name).agg_name);
  // Links have their own colours (the load chart and its legend), apart from the BSs'.
  const linkPalette = ['#e69f00', '#56b4e9', '#009e73', '#0072b2', '#d55e00', '#cc79a7', '#000000', '#6a3d9a',
    '#999933', '#b15928'];
  const linkColour = sc.links.map((_, l) => l < linkPalette.length ? linkPalette[l]
    : 'hsl(' + ((l * 137.508 + 60) % 360).toFixed(1) + ',70%,32%)');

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
    // Airborne UAVs per step; the first view opens at the last step with the
    // most airborne (all of them at t = 0 when all depart at once): the most
    // UAVs, and the most of their trails.
    const flying = new Int32Array(steps);
    for (const u of r.uavs) for (let s = 0; s < u.path.length; ++s) ++flying[u.departure + s];
    let busiest = 0;
    for (let s = 1; s < steps; ++s) if (flying[s] >= flying[busiest]) busiest = s;
    const index = new Map(r.uavs.map((u, k) => [u.id, k]));
    let maxRatio = 1;
    const ratios = r.link_loads.map((series, l) => series.map((v) => v / sc.links[l].capacity_gbps));
    for (const s of ratios) for (const v of s) maxRatio = Math.max(maxRatio, v);
    return { r, n, steps, xs, ys, serv, index, ratios, maxRatio, flying, busiest };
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
    const markers = [], labelled = [];  // [x, y, half size]; [text, x, y, half size of its marker, colour]
    aggNames.forEach((name, g) => {
      const members = bss.filter((_, b) => aggOf[b] === g);
      let cx = px(members.reduce((s, b) => s + b.x, 0) / members.length);
      let cy = py(members.reduce((s, b) => s + b.y, 0) / members.length);
      if (members.length === 1) {  // beside its one BS, towards the map's centre, not hidden under it
        const dx = px(worldW / 2) - cx, dy = py(worldH / 2) - cy, d = Math.hypot(dx, dy) || 1;
        cx += 26 * dpr * dx / d;
        cy += 26 * dpr * dy / d;
      }
      bg.strokeStyle = aggColour[g];
      bg.lineWidth = 1.5 * dpr;
      bg.setLineDash([6 * dpr, 4 * dpr]);
      bg.beginPath();
      for (const b of members) { bg.moveTo(cx, cy); bg.lineTo(px(b.x), py(b.y)); }
      bg.stroke();
      bg.setLineDash([]);
      const s = 6 * dpr;
      bg.fillStyle = aggColour[g];
      bg.beginPath();
      bg.moveTo(cx, cy - s); bg.lineTo(cx + s, cy); bg.lineTo(cx, cy + s); bg.lineTo(cx - s, cy);
      bg.fill();
      markers.push([cx, cy, s]);
      labelled.push([aggLabel[g], cx, cy, s, aggColour[g]]);
    });
    bss.forEach((b, i) => {
      bg.beginPath();
      bg.arc(px(b.x), py(b.y), 7 * dpr, 0, 2 * Math.PI);
      bg.fillStyle = bsColour[i];
      bg.fill();
      bg.lineWidth = 2.5 * dpr;
      bg.strokeStyle = aggColour[aggOf[i]];
      bg.stroke();
      markers.push([px(b.x), py(b.y), 8 * dpr]);
      labelled.push([b.name, px(b.x), py(b.y), 8 * dpr, '#111']);
    });
    placeLabels(labelled, markers);
    bgPixels = new Uint32Array(bg.getImageData(0, 0, bgCanvas.width, bgCanvas.height).data.buffer);
    bgDirty = false;
    trailUpTo = -1;
  }

  // Map labels go beside their marker on the side (right, left, above, below,
  // then the diagonals) that keeps them inside the canvas and off the other
  // markers and labels; one that fits nowhere is left out rather than drawn
  // over another. `labelBoxes` (canvas pixels) is what the test hook reports.
  let labelBoxes = [];
  function placeLabels(items, markers) {
    const h = 13 * dpr, gap = 3 * dpr, w = bgCanvas.width, H = bgCanvas.height, placed = [];
    const overlap = (a, b) => Math.max(0, Math.min(a[0] + a[2], b[0] + b[2]) - Math.max(a[0], b[0])) *
      Math.max(0, Math.min(a[1] + a[3], b[1] + b[3]) - Math.max(a[1], b[1]));
    bg.font = 11 * dpr + 'px sans-serif';
    bg.textBaseline = 'middle';
    labelBoxes = [];
    for (const [text, x, y, r, colour] of items) {
      if (x < 0 || y < 0 || x > w || y > H) continue;  // its marker is off the map
      const tw = bg.measureText(text).width + 2 * dpr, d = r + gap;
      const candidates = [[x + d, y - h / 2], [x - d - tw, y - h / 2], [x - tw / 2, y - d - h], [x - tw / 2, y + d],
        [x + d * 0.7, y - d * 0.7 - h], [x + d * 0.7, y + d * 0.7], [x - d * 0.7 - tw, y - d * 0.7 - h],
        [x - d * 0.7 - tw, y + d * 0.7]];
      let best = null, bestCost = Infinity;
      for (const [l, t] of candidates) {
        const box = [l, t, tw, h];
        if (l < 0 || t < 0 || l + tw > w || t + h > H) continue;
        let cost = 0;
        for (const p of placed) cost += overlap(box, p) * 4;
        for (const [mx, my, mr] of markers) cost += overlap(box, [mx - mr, my - mr, 2 * mr, 2 * mr]);
        if (cost < bestCost) { best = box; bestCost = cost; }
        if (cost === 0) break;
      }
      if (!best || placed.some((p) => overlap(best, p) > 0)) continue;
      placed.push(best);
      const [l, t] = best;
      labelBoxes.push({ text, x: l, y: t, w: tw, h, colour });
    }
    bg.textBaseline = 'alphabetic';
  }
  // Drawn over trails and UAVs, each frame, so that nothing hides them.
  function drawLabels() {
    ctx.font = 11 * dpr + 'px sans-serif';
    ctx.textBaseline = 'middle';
    for (const { text, x, y, w, h, colour } of labelBoxes) {
      ctx.fillStyle = 'rgba(255,255,255,0.8)';
      ctx.fillRect(x, y, w, h);
      ctx.fillStyle = colour;
      ctx.fillText(text, x + dpr, y + h / 2);
    }
    ctx.textBaseline = 'alphabetic';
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
    drawLabels();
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

