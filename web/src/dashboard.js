// The Sprung dashboard: the studies of a coordinator with live progress, and one study's
// convergence, Pareto front (scatter and parallel coordinates), TOPSIS ranking, evaluations
// and stored analyses. Charts are Chart.js (installed from npm, web/package.json); this file
// only arranges data. Live mode polls the coordinator's JSON API (docs/dashboard.md); report
// mode (`sprung report`) renders the bundle inlined as window.SPRUNG_REPORT, with no network.
(function () {
  'use strict';
  const POLL_MS = 1500;
  const app = document.getElementById('app');
  const statusLine = document.getElementById('status-line');
  const charts = {};
  let timer = null;
  let generationOfView = 0;  // bumped on navigation so stale polls are dropped

  function esc(s) {
    return String(s).replace(/[&<>"']/g, (c) => ({
      '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;'
    }[c]));
  }
  function fmt(v) {
    if (v === null || v === undefined) return '—';
    if (typeof v !== 'number') return esc(v);
    if (Number.isInteger(v)) return String(v);
    const a = Math.abs(v);
    return (a !== 0 && (a < 1e-3 || a >= 1e6)) ? v.toExponential(4) : v.toPrecision(6).replace(/\.?0+$/, '');
  }
  function duration(s) {
    if (!s || s <= 0) return '—';
    if (s < 90) return Math.round(s) + ' s';
    if (s < 5400) return Math.round(s / 60) + ' min';
    return (s / 3600).toFixed(1) + ' h';
  }
  function stateSpan(state) {
    return '<span class="state state-' + esc(state) + '">' + esc(state) + '</span>';
  }
  function progressBar(done, total) {
    const pct = total > 0 ? Math.min(100, 100 * done / total) : 0;
    return '<span class="bar"><span style="width:' + pct.toFixed(1) + '%"></span></span> ' +
      '<span class="count">' + done + ' / ' + total + ' evaluations</span>';
  }
  function table(headers, rows, attrs) {
    return '<table' + (attrs || '') + '><thead><tr>' + headers.map((h) => '<th>' + esc(h) + '</th>').join('') +
      '</tr></thead><tbody>' + rows.map((r) => '<tr>' + r.map((c) => '<td>' + c + '</td>').join('') + '</tr>').join('') +
      '</tbody></table>';
  }
  // A coordinator started with --token-file answers the API only with a bearer token
  // (docs/security.md): ask for it once per tab and keep it in sessionStorage.
  const TOKEN_KEY = 'sprung-token';
  async function getJson(path) {
    const token = sessionStorage.getItem(TOKEN_KEY);
    const headers = token ? { Authorization: 'Bearer ' + token } : {};
    const response = await fetch(path, { cache: 'no-store', headers: headers });
    if (response.status === 401) {
      const entered = window.prompt('This coordinator needs your Sprung token:');
      if (entered) {
        sessionStorage.setItem(TOKEN_KEY, entered.trim());
        return getJson(path);
      }
    }
    const body = await response.json();
    if (!response.ok) throw new Error(body.error || response.statusText);
    return body;
  }

  // ---- charts -------------------------------------------------------------------------
  function chart(id, config) {
    if (charts[id]) charts[id].destroy();
    const canvas = document.getElementById(id);
    if (!canvas || typeof Chart === 'undefined') return;
    config.options = Object.assign({ animation: false, responsive: true, maintainAspectRatio: false }, config.options || {});
    charts[id] = new Chart(canvas, config);
  }
  function destroyCharts() {
    for (const id of Object.keys(charts)) { charts[id].destroy(); delete charts[id]; }
  }
  const PALETTE = ['#2f7de1', '#e8743b', '#19a979', '#945ecf', '#ed4a7b', '#13a4b4', '#525df4', '#bf399e'];

  function drawConvergence(bundle) {
    const rows = bundle.convergence;
    const objectives = bundle.study.spec.objectives;
    const datasets = [];
    if (rows.some((r) => r.hypervolume !== null)) {
      datasets.push({ label: 'hypervolume', yAxisID: 'hv', borderColor: PALETTE[0], pointRadius: 0, spanGaps: true,
        data: rows.map((r) => ({ x: r.generation, y: r.hypervolume })) });
    }
    objectives.forEach((o, j) => {
      datasets.push({ label: 'best ' + o.name + ' (' + o.sense + ')', yAxisID: 'best',
        borderColor: PALETTE[(j + 1) % PALETTE.length], pointRadius: 0,
        data: rows.map((r) => ({ x: r.generation, y: r.best[j] })) });
    });
    chart('convergence-chart', { type: 'line', data: { datasets },
      options: { parsing: true, scales: {
        x: { type: 'linear', title: { display: true, text: 'generation' } },
        hv: { type: 'linear', position: 'left', display: datasets.some((d) => d.yAxisID === 'hv'),
          title: { display: true, text: 'hypervolume' } },
        best: { type: 'linear', position: 'right', title: { display: true, text: 'best objective' },
          grid: { drawOnChartArea: false } } } } });
  }

  function drawFront(bundle) {
    const front = bundle.front;
    const names = front.objective_names;
    if (names.length >= 2) {
      chart('front-scatter', { type: 'scatter', data: { datasets: [{ label: 'front, generation ' + front.generation,
        backgroundColor: PALETTE[0], data: front.points.map((p) => ({ x: p.objectives[0], y: p.objectives[1], id: p.eval_id })) }] },
        options: { scales: { x: { title: { display: true, text: names[0] } }, y: { title: { display: true, text: names[1] } } },
          plugins: { tooltip: { callbacks: { label: (c) => '#' + c.raw.id + ' (' + fmt(c.raw.x) + ', ' + fmt(c.raw.y) + ')' } } } } });
    }
    // Parallel coordinates: one polyline per point across the objectives and the variables,
    // each axis scaled to [0, 1] over the front so different units share one chart.
    const axes = names.map((n, j) => ({ name: n, value: (p) => p.objectives[j] }))
      .concat(bundle.study.spec.variables.map((v) => ({ name: v.name, value: (p) => p.params[v.name] })));
    const ranges = axes.map((a) => {
      const vals = front.points.map(a.value).filter((v) => typeof v === 'number');
      return [Math.min(...vals), Math.max(...vals)];
    });
    const datasets = front.points.map((p, i) => ({ label: '#' + p.eval_id, borderColor: PALETTE[i % PALETTE.length] + '99',
      borderWidth: 1, pointRadius: 2, data: axes.map((a, k) => {
        const [lo, hi] = ranges[k];
        const v = a.value(p);
        return hi > lo ? (v - lo) / (hi - lo) : 0.5;
      }) }));
    chart('front-parallel', { type: 'line', data: { labels: axes.map((a) => a.name), datasets },
      options: { plugins: { legend: { display: false } }, scales: { y: { min: 0, max: 1, title: { display: true, text: 'scaled over the front' } } } } });
  }

  // ---- generic JSON (stored analyses of any kind) -------------------------------------
  function renderJson(v, depth) {
    if (v === null || v === undefined) return '—';
    if (typeof v !== 'object') return fmt(v);
    if (Array.isArray(v)) {
      if (v.length === 0) return '<span class="muted">none</span>';
      if (v.every((x) => x !== null && typeof x === 'object' && !Array.isArray(x))) {
        const keys = [];
        v.forEach((x) => Object.keys(x).forEach((k) => { if (!keys.includes(k)) keys.push(k); }));
        return '<div class="scroll">' + table(keys, v.map((x) => keys.map((k) =>
          (x[k] !== null && typeof x[k] === 'object') ? renderJson(x[k], depth + 1) : fmt(x[k])))) + '</div>';
      }
      return v.map((x) => renderJson(x, depth + 1)).join(', ');
    }
    return '<dl class="json">' + Object.keys(v).map((k) => '<dt>' + esc(k) + '</dt><dd>' + renderJson(v[k], depth + 1) + '</dd>').join('') + '</dl>';
  }

  // ---- views --------------------------------------------------------------------------
  function progressText(p) {
    return 'generation ' + p.generation + ' · ' + progressBar(p.evaluations_done, p.evaluations_total) +
      ' · ' + p.evaluations_failed + ' failed · front ' + p.front_size +
      (p.hypervolume ? ' · hypervolume ' + fmt(p.hypervolume) : '') +
      (p.best_objective !== null && p.best_objective !== undefined ? ' · best ' + fmt(p.best_objective) : '') +
      (p.evaluations_per_second ? ' · ' + fmt(p.evaluations_per_second) + ' eval/s · eta ' + duration(p.eta_seconds) : '') +
      (p.message ? ' · <span class="muted">' + esc(p.message) + '</span>' : '');
  }

  function renderStudy(bundle) {
    const s = bundle.study;
    const p = bundle.progress;
    const front = bundle.front;
    const objectives = s.spec.objectives.map((o) => o.name);
    const variables = s.spec.variables.map((v) => v.name);
    const frontRows = front.points.map((pt) => ['<span class="eval-id">' + pt.eval_id + '</span>']
      .concat(pt.objectives.map(fmt), variables.map((n) => fmt(pt.params[n]))));
    const t = bundle.topsis;
    const topsis = t.error ? '<p class="muted">' + esc(t.error) + '</p>' :
      '<p>weights (' + esc(t.weighting) + '): ' + t.criteria.map((c) => esc(c.name) + ' ' + fmt(c.weight) + ' (' + esc(c.sense) + ')').join(', ') + '</p>' +
      '<div class="scroll">' + table(['rank', 'alternative', 'closeness', 'distance to ideal', 'distance to anti-ideal'],
        t.order.map((name) => t.alternatives.find((a) => a.name === name)).map((a) =>
          [a.rank, esc(a.name), fmt(a.closeness), fmt(a.distance_to_ideal), fmt(a.distance_to_anti_ideal)])) + '</div>';
    const ev = bundle.evaluations;
    const evRows = ev.rows.slice().reverse().map((e) => [e.eval_id, e.generation, esc(e.status)]
      .concat(e.objectives.map(fmt), [esc(e.worker), fmt(e.sim_ms)]));
    const decisions = bundle.decisions || [];
    const analyses = (bundle.analyses.length + decisions.length === 0) ? '<p class="muted">No analyses or decisions stored for this study.</p>' :
      bundle.analyses.map((a) => '<h3>' + esc(a.kind) + '</h3>' + renderJson(a.result, 0)).join('') +
      decisions.map((d) => '<h3>decision: ' + esc(d.method) + '</h3>' + renderJson({ asked: d.spec, ranking: d.ranking }, 0)).join('');
    app.innerHTML =
      '<h1 id="study-title" data-study-id="' + esc(s.id) + '">' + esc(s.name) + ' <span class="muted">' + esc(s.id) + '</span> ' + stateSpan(p.state) + '</h1>' +
      '<section id="progress" data-evaluations-done="' + p.evaluations_done + '" data-state="' + esc(p.state) + '"><h2>Progress</h2>' + progressText(p) +
      '<p class="muted">' + esc(s.spec.algorithm) + ', seed ' + esc(s.spec.seed) + ', objectives ' + objectives.map((o, j) => esc(o) + ' (' + s.spec.objectives[j].sense + ')').join(', ') + '</p></section>' +
      '<div class="grid">' +
      '<section><h2>Convergence</h2><div class="chart"><canvas id="convergence-chart"></canvas></div></section>' +
      (objectives.length >= 2 ? '<section><h2>Pareto front</h2><div class="chart"><canvas id="front-scatter"></canvas></div></section>' : '') +
      '<section><h2>Parallel coordinates</h2><div class="chart"><canvas id="front-parallel"></canvas></div></section>' +
      '</div>' +
      '<section id="front" data-generation="' + front.generation + '" data-points="' + front.points.length + '"><h2>Front: generation ' + front.generation +
      ', ' + front.points.length + ' points, hypervolume ' + fmt(front.hypervolume) + '</h2><div class="scroll">' +
      table(['eval'].concat(objectives, variables), frontRows) + '</div></section>' +
      '<section id="topsis"><h2>TOPSIS ranking of the front</h2>' + topsis + '</section>' +
      '<section id="evaluations"><h2>Evaluations: newest ' + ev.shown + ' of ' + ev.total + '</h2><div class="scroll">' +
      table(['eval', 'generation', 'status'].concat(objectives, ['worker', 'sim ms']), evRows) + '</div></section>' +
      '<section id="analyses"><h2>Analyses and decisions</h2>' + analyses + '</section>';
    drawConvergence(bundle);
    drawFront(bundle);
  }

  function renderList(studies) {
    destroyCharts();
    if (studies.length === 0) { app.innerHTML = '<p>No studies yet. Submit one with <code>sprung submit SPEC.yaml</code>.</p>'; return; }
    app.innerHTML = '<section id="studies"><h2>Studies</h2>' + table(['study', 'name', 'state', 'progress', 'generation', 'created'],
      studies.map((s) => ['<a href="#/study/' + encodeURIComponent(s.id) + '">' + esc(s.id) + '</a>', esc(s.name), stateSpan(s.progress.state),
        progressBar(s.progress.evaluations_done, s.progress.evaluations_total), s.progress.generation,
        new Date(s.created_at_ms).toLocaleString()])) + '</section>';
  }

  async function poll(view) {
    const hash = location.hash || '#/';
    const m = hash.match(/^#\/study\/(.+)$/);
    let again = true;
    try {
      if (m) {
        const bundle = await getJson('/api/studies/' + m[1] + '/bundle');
        if (view !== generationOfView) return;
        renderStudy(bundle);
        again = !['completed', 'failed', 'cancelled'].includes(bundle.progress.state);
      } else {
        const list = await getJson('/api/studies');
        if (view !== generationOfView) return;
        renderList(list.studies);
      }
      statusLine.textContent = 'updated ' + new Date().toLocaleTimeString();
    } catch (e) {
      statusLine.textContent = 'error: ' + e.message;
    }
    if (again && view === generationOfView) timer = setTimeout(() => poll(view), POLL_MS);
  }

  function navigate() {
    clearTimeout(timer);
    destroyCharts();
    poll(++generationOfView);
  }

  if (window.SPRUNG_REPORT) {
    const b = window.SPRUNG_REPORT;
    statusLine.textContent = 'report generated ' + new Date(b.generated_at_ms).toLocaleString();
    renderStudy(b);
  } else {
    window.addEventListener('hashchange', navigate);
    navigate();
  }
})();
