// Part 2 of 2 of the page's script (after report_map.js, in the same scope):
// charts, the UAV panel, metrics, interaction, the URL state and the test
// hook window.stwoReport (docs/FORMATS.md).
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
      g.strokeStyle = linkColour[l];
      g.lineWidth = linkWidth(l) * dpr;
      g.stroke();
    });
    // 1.0 labelled above its line, theta (just below 1 as a rule) below its line.
    for (const [v, colour, label, dy] of [[sc.theta, '#ef6c00', '\u03b8 = ' + sc.theta, 11], [1, '#c62828', '1.0', -3]]) {
      g.setLineDash([5 * dpr, 4 * dpr]);
      g.strokeStyle = colour;
      g.beginPath(); g.moveTo(f.l, f.y(v)); g.lineTo(f.r, f.y(v)); g.stroke();
      g.setLineDash([]);
      g.fillStyle = colour;
      g.fillText(label, f.r - 40 * dpr, f.y(v) + dy * dpr);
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
  // AGG-core links carry whole groups: drawn thicker than the BS-AGG links.
  const linkWidth = (l) => sc.links[l].kind === 'agg_core' ? 2.4 : 1.2;
  function buildLinkLegend() {
    const legend = $('link-legend');
    sc.links.forEach((link, l) => {
      const item = el('span'), sw = el('span');
      item.className = 'link-item';
      item.title = link.kind + ', ' + link.capacity_gbps + ' Gbps';
      sw.className = 'line-swatch';
      sw.style.background = linkColour[l];
      sw.style.height = linkWidth(l) + 1 + 'px';
      item.append(sw, document.createTextNode(link.name));
      legend.append(item);
    });
  }
  loadChart.addEventListener('mousemove', (e) => {
    if (!loadFrame) return;
    const s = Math.max(0, Math.min(cur.steps - 1, loadFrame.s(e.offsetX * dpr)));
    const rows = cur.ratios.map((series, l) => [series[s] ?? 0, l]).sort((a, b) => b[0] - a[0]).slice(0, 3);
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
    if (k === undefined) { drawFleetChart(g); return; }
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

  // With no UAV selected the panel shows the fleet: how many fly, wait and
  // have arrived, and the busiest link now; its chart, UAVs airborne per step.
  function drawFleetChart(g) {
    let top = 1;
    for (const v of cur.flying) top = Math.max(top, v);
    const f = chartFrame(uavChart, cur.steps, 0, top * 1.05), ticks = [];
    for (let v = 0, d = Math.max(1, Math.ceil(top / 4)); v <= top; v += d) ticks.push(v);
    axes(g, f, 0, top * 1.05, ticks, String, cur.steps);
    g.beginPath();
    cur.flying.forEach((v, s) => (s ? g.lineTo(f.x(s), f.y(v)) : g.moveTo(f.x(s), f.y(v))));
    g.strokeStyle = '#37474f';
    g.lineWidth = 1.5 * dpr;
    g.stroke();
    g.strokeStyle = '#000';
    g.lineWidth = 1;
    g.beginPath(); g.moveTo(f.x(t), f.top); g.lineTo(f.x(t), f.b); g.stroke();
  }
  function fleetSummary() {
    let waiting = 0, arrived = 0, busiest = -1;
    for (const u of cur.r.uavs) {
      if (u.departure > t) ++waiting;
      else if (u.departure + u.path.length <= t) ++arrived;
    }
    cur.ratios.forEach((series, l) => { if (busiest < 0 || series[t] > cur.ratios[busiest][t]) busiest = l; });
    let text = 't = ' + t + ': ' + cur.flying[t] + ' of ' + cur.n + ' UAVs airborne, ' + waiting + ' waiting, ' +
      arrived + ' arrived; most airborne: ' + cur.flying[cur.busiest] + ' at t = ' + cur.busiest;
    if (busiest >= 0)
      text += '\nbusiest link now: ' + sc.links[busiest].name + ', ' + (100 * (cur.ratios[busiest][t] ?? 0)).toFixed(2) +
        ' % of capacity';
    return text + '\n(line: UAVs airborne per step; click a UAV or type its id to see its flight)';
  }

  function updateUavInfo() {
    const info = $('uav-info');
    const k = selected === null ? undefined : cur.index.get(selected);
    $('panel-title').textContent = k === undefined ? 'Fleet' : 'UAV';
    $('selected-id').textContent = k === undefined ? '' : String(selected);
    if (k === undefined) { info.textContent = fleetSummary(); return; }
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
    for (const row of data.metric_rows) {
      const tr = el('tr');
      tr.append(el('td', row.label));
      for (const r of data.results) {
        let v = r.metrics[row.key];
        if (row.sub) v = v ? v[row.sub] : undefined;
        const td = el('td', typeof v === 'number' ? (v * row.scale).toFixed(row.decimals) : '\u2013');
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
      item.append(sw, document.createTextNode(b.name + ' (' + aggLabel[aggOf[i]] + ')'));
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
  buildLinkLegend();
  buildMetrics();
  resize();

  // The test hook (docs/FORMATS.md).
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
    // The map's labels as last drawn: [{text, x, y, w, h}] in canvas pixels.
    labels: () => labelBoxes.map((b) => ({ ...b })),
  };
  setMethod(data.results[0].name);
  setTime(cur.busiest);
  // A link can open a state: report.html#method=stwo&t=120&uav=42&follow=0.
  const state = new URLSearchParams(location.hash.slice(1));
  if (state.has('method')) setMethod(state.get('method'));
  if (state.get('follow') === '0') $('follow').checked = false;
  if (state.has('uav')) selectUav(Number(state.get('uav')));
  if (state.has('t')) setTime(state.get('t'));
  // Page-load milestones (ms since navigation), for measurements.
  window.stwoReport.timing = { scriptStartMs, readyMs: performance.now() };
  window.stwoReport.ready = true;
