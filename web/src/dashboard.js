// The Sprung dashboard: the studies of a coordinator with live progress, and one study's
// convergence, surrogate forecasts (bayesian), Pareto front (scatter and parallel
// coordinates), TOPSIS ranking, evaluations and stored analyses. Charts are Chart.js
// (installed from npm, web/package.json); this file only arranges data. Live mode polls the
// coordinator's JSON API (docs/dashboard.md); report mode (`sprung report`) renders the bundle
// inlined as window.SPRUNG_REPORT, with no network.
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
    if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(4);
    const s = v.toPrecision(6);  // trailing zeros go only after a decimal point (120000.4 stays)
    return (s.includes('.') && !s.includes('e')) ? s.replace(/\.?0+$/, '') : s;
  }
  function percent(v) {
    if (v === null || v === undefined) return '—';
    return (v > 0 ? '+' : '') + (100 * v).toFixed(2) + ' %';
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

  // ---- surrogate forecasts (bayesian studies, docs/dashboard.md) ----------------------
  // Every point the model chose carries the Gaussian process's forecast made when it was
  // proposed; the section sets it beside what the evaluation gave, per objective.
  const Z95 = 1.959963984540054;
  function surrogateOf(bundle) {
    const s = bundle.surrogate;
    return (s && Array.isArray(s.points) && s.points.length > 0) ? s : null;
  }
  function coverageText(c) {
    return c.coverage === null ? '—' : (100 * c.coverage).toFixed(1) + ' %';
  }
  function surrogateSection(s) {
    const rows = s.calibration.map((c) => [esc(c.name), fmt(c.forecasts), fmt(c.within_95), coverageText(c),
      fmt(c.rmse), fmt(c.rms_sd)]);
    return '<section id="surrogate" data-forecasts="' + s.points.length + '"><h2>Surrogate: forecast and result</h2>' +
      '<p class="muted">Each point the model chose, in evaluation order: the Gaussian process\'s mean and 95 % interval ' +
      '(mean ± 1.96 sd) when it proposed the point, and what the evaluation gave. A model that knows its error covers ' +
      'about 95 % of the results, with an RMSE near its RMS sd; a much lower coverage means it is overconfident.</p>' +
      '<div class="scroll">' + table(['objective', 'forecasts', 'within 95 %', 'coverage', 'RMSE of the mean', 'RMS sd'],
        rows, ' id="surrogate-calibration"') + '</div>' +
      '<div class="grid">' + s.calibration.map((c, j) => '<div><h3>' + esc(c.name) + '</h3><div class="chart">' +
        '<canvas id="surrogate-chart-' + j + '"></canvas></div></div>').join('') + '</div></section>';
  }
  function drawSurrogate(s) {
    s.calibration.forEach((c, j) => {
      const interval = s.points.map((p) => ({ x: p.eval_id, y: [p.mean[j] - Z95 * p.sd[j], p.mean[j] + Z95 * p.sd[j]] }));
      const mean = s.points.map((p) => ({ x: p.eval_id, y: p.mean[j] }));
      const observed = s.points.filter((p) => p.observed !== null).map((p) => ({ x: p.eval_id, y: p.observed[j] }));
      chart('surrogate-chart-' + j, { type: 'bar', data: { datasets: [
        { type: 'bar', label: '95 % interval', data: interval, backgroundColor: PALETTE[0] + '44', barThickness: 5 },
        { type: 'scatter', label: 'forecast mean', data: mean, backgroundColor: PALETTE[0], pointStyle: 'line', pointRadius: 5,
          borderColor: PALETTE[0], borderWidth: 2 },
        { type: 'scatter', label: 'result', data: observed, backgroundColor: PALETTE[1], pointRadius: 3 }] },
        options: { parsing: true, scales: { x: { type: 'linear', title: { display: true, text: 'evaluation' } },
          y: { title: { display: true, text: c.name } } } } });
    });
  }

  // ---- generic JSON (stored analyses of any kind) -------------------------------------
  // Long series (an identification's time series, spectra) are summarised, not printed: a
  // page of thousands of numbers shows nothing.
  const LONGEST_PRINTED_ARRAY = 12;
  function numberSummary(v) {
    let lo = Infinity, hi = -Infinity;
    for (const x of v) if (typeof x === 'number') { lo = Math.min(lo, x); hi = Math.max(hi, x); }
    return '<span class="muted series">' + v.length + ' values' +
      (lo <= hi ? ', ' + fmt(lo) + ' .. ' + fmt(hi) : '') + '</span>';
  }
  function renderJson(v, depth) {
    if (v === null || v === undefined) return '—';
    if (typeof v !== 'object') return fmt(v);
    if (Array.isArray(v)) {
      if (v.length === 0) return '<span class="muted">none</span>';
      if (v.every((x) => x === null || typeof x === 'number')) {
        return v.length > LONGEST_PRINTED_ARRAY ? numberSummary(v) : v.map(fmt).join(', ');
      }
      if (v.every((x) => Array.isArray(x))) {  // a matrix: one bracketed row a line
        if (v.length > LONGEST_PRINTED_ARRAY) return '<span class="muted series">' + v.length + ' rows</span>';
        return v.map((row) => '[' + renderJson(row, depth + 1) + ']').join('<br>');
      }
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

  // ---- identification studies (docs/identification.md) --------------------------------
  // An identification study stores one "identification_step" analysis per completed step
  // and, at the end, the whole result as "identification" (with each step's diagnosis
  // series); its evaluations carry fit_error and validation_error and their loop step.
  function algorithmName(spec) {
    const a = spec.algorithm;
    if (a && typeof a === 'object') return a.identification ? 'identification' : (Object.keys(a)[0] || '');
    return a || '';
  }
  // The spec summary of an identification study has no objectives (its spec is the
  // identification spec), which no other study kind may lack.
  function isIdentificationStudy(bundle) {
    const spec = bundle.study.spec;
    const algorithm = algorithmName(spec);
    return algorithm === 'identification' || ((spec.objectives || []).length === 0 && algorithm === '');
  }
  function isStep(s) {
    return s !== null && typeof s === 'object' && typeof s.index === 'number' && Array.isArray(s.parameters);
  }
  // {result (the final analysis or null), steps (by index), kinds (the analyses shown here)}
  // or null when the study stored nothing of the kind; an analysis of another layout under
  // the same kind is left to the generic view.
  function identificationOf(bundle) {
    const final = bundle.analyses.find((a) => a.kind === 'identification' && a.result &&
      Array.isArray(a.result.steps) && a.result.steps.length > 0 && a.result.steps.every(isStep));
    if (final) return { result: final.result, steps: final.result.steps, shown: [final] };
    const byIndex = new Map();
    const shown = bundle.analyses.filter((a) => a.kind === 'identification_step' && isStep(a.result));
    shown.forEach((a) => byIndex.set(a.result.index, a.result));
    if (byIndex.size === 0) return null;
    return { result: null, steps: [...byIndex.values()].sort((x, y) => x.index - y.index), shown };
  }
  function effectName(step) {
    return step.effect ? esc(step.effect) : '<span class="muted">nominal</span>';
  }
  function stepLabel(step) {
    return 'step ' + step.index + (step.effect ? ' (' + step.effect + ')' : ' (nominal)');
  }
  function identificationStepTable(steps) {
    return table(['step', 'effect added', 'fit error', 'validation error', 'BIC', 'delta BIC', 'k', 'evaluations'],
      steps.map((s) => [s.index, effectName(s), fmt(s.fit_error), fmt(s.validation_error), fmt(s.bic),
        s.index === 0 ? '—' : fmt(s.delta_bic), fmt(s.k), fmt(s.evaluations)]), ' id="ident-steps"');
  }
  function identificationParameters(step) {
    return table(['parameter', 'value', 'std error', 'relative', 'lower', 'upper'],
      step.parameters.map((p) => [esc(p.name), fmt(p.value), fmt(p.std_error),
        (p.std_error !== null && p.value) ? (100 * p.std_error / Math.abs(p.value)).toFixed(2) + ' %' : '—',
        fmt(p.lower), fmt(p.upper)]), ' id="ident-parameters"');
  }
  // The nominal model's parameters through the steps: each step's value with its stored
  // move against the step before, and the last value against the nominal fit.
  function identificationMoves(steps) {
    const first = steps[0];
    const last = steps[steps.length - 1];
    const valueIn = (step, name) => { const p = step.parameters.find((q) => q.name === name); return p ? p.value : null; };
    return table(['parameter'].concat(steps.map(stepLabel), ['last vs nominal']),
      first.parameters.map((p) => [esc(p.name)].concat(steps.map((s) => {
        const moved = s.moved && s.moved[p.name];
        return fmt(valueIn(s, p.name)) + (s.index > 0 && moved !== undefined ? ' <span class="muted">(' + percent(moved) + ')</span>' : '');
      }), [(p.value && valueIn(last, p.name) !== null) ? percent(valueIn(last, p.name) / p.value - 1) : '—'])),
      ' id="ident-moves"');
  }
  function identificationCandidates(steps) {
    return steps.filter((s) => (s.candidates || []).length > 0).map((s) => {
      const next = steps.find((t) => t.index === s.index + 1);
      return '<h3>Candidates after ' + esc(stepLabel(s)) + '</h3><div class="scroll">' +
        table(['effect', 'explained', 'refitted', 'validation error', 'delta BIC', 'accepted', 'verdict'],
          s.candidates.map((c) => [esc(c.effect),
            c.explained === null ? '—' : (100 * c.explained).toFixed(1) + ' %',
            c.refitted ? 'yes' : 'no',
            c.refitted ? fmt(c.validation_error) : '—',
            c.refitted ? fmt(c.delta_bic) : '—',
            c.accepted ? '<span class="accepted">' + (next && next.effect === c.effect ? 'yes: step ' + next.index : 'yes') + '</span>'
              : '<span class="refused">no</span>',
            '<span class="verdict">' + esc(c.verdict) + '</span>']), ' class="ident-candidates"') + '</div>';
    }).join('');
  }
  function identificationWarnings(steps) {
    const rows = [];
    steps.forEach((s) => (s.warnings || []).forEach((w) => rows.push(esc(stepLabel(s)) + ': ' + esc(w))));
    return rows.length ? '<h3>Identifiability warnings</h3><ul>' + rows.map((r) => '<li>' + r + '</li>').join('') + '</ul>' : '';
  }
  function hasSeries(step) {
    return step.diagnosis && Array.isArray(step.diagnosis.measured) && step.diagnosis.measured.length > 0;
  }
  // The validation window when the result carries it, else the fit window.
  function overlaySeries(d) {
    const v = Array.isArray(d.validation_measured) && d.validation_measured.length > 0;
    return { window: v ? 'validation' : 'fit', measured: v ? d.validation_measured : d.measured,
      simulated: v ? d.validation_simulated : d.simulated };
  }

  function identificationSection(ident, state) {
    const steps = ident.steps;
    const first = steps[0];
    const last = steps[steps.length - 1];
    const r = ident.result;
    const summary = r ?
      '<p class="ident-summary">' + (r.effects.length ? 'effects added: <b>' + r.effects.map(esc).join(', ') + '</b>' : 'no effect added') +
        ' · validation error ' + fmt(r.initial_validation_error) + ' → <b id="ident-final-validation">' + fmt(r.final_validation_error) + '</b>' +
        (r.final_validation_error > 0 ? ' (÷ ' + fmt(r.initial_validation_error / r.final_validation_error) + ')' : '') +
        ' · ' + fmt(r.evaluations) + ' evaluations</p>' :
      '<p class="ident-summary">' + steps.length + ' step' + (steps.length === 1 ? '' : 's') + ' completed so far (' + esc(state) +
        ') · validation error ' + fmt(first.validation_error) + (last !== first ? ' → ' + fmt(last.validation_error) : '') +
        '<br><span class="muted">The charts appear with the whole result when the study completes.</span></p>';
    const charts = r && hasSeries(first) && hasSeries(last);
    const overlay = charts ? overlaySeries(last.diagnosis) : null;
    const restoring = charts && Array.isArray(first.diagnosis.deflection) && first.diagnosis.deflection.length > 0;
    const rate = charts && Array.isArray(first.diagnosis.velocity) && first.diagnosis.velocity.length > 0;
    return '<section id="identification" data-steps="' + steps.length + '" data-complete="' + (r ? 'yes' : 'no') + '">' +
      '<h2>Identification' + (r && r.name ? ': ' + esc(r.name) : '') + '</h2>' + summary +
      '<h3>Steps</h3><div class="scroll">' + identificationStepTable(steps) + '</div>' +
      (charts ? '<div class="grid">' +
        '<div><h3>' + (overlay.window === 'validation' ? 'Validation' : 'Fit') + ' window: measured and simulated</h3><div class="chart"><canvas id="ident-overlay"></canvas></div></div>' +
        '<div><h3>Residual spectrum</h3><div class="chart"><canvas id="ident-psd"></canvas></div></div>' +
        (restoring ? '<div><h3>Residual against deflection (restoring force)</h3><div class="chart"><canvas id="ident-restoring"></canvas></div></div>' : '') +
        (rate ? '<div><h3>Residual against deflection rate</h3><div class="chart"><canvas id="ident-rate"></canvas></div></div>' : '') +
        '</div>' : '') +
      '<h3>Parameters of ' + esc(stepLabel(last)) + '</h3><div class="scroll">' + identificationParameters(last) + '</div>' +
      (steps.length > 1 ? '<h3>How the nominal parameters moved</h3><div class="scroll">' + identificationMoves(steps) + '</div>' : '') +
      identificationCandidates(steps) + identificationWarnings(steps) +
      '</section>';
  }

  function lineData(ys, rate) {
    return ys.map((y, i) => ({ x: i / rate, y }));
  }
  function drawIdentification(ident) {
    if (!ident.result) return;
    const steps = ident.steps;
    const first = steps[0];
    const last = steps[steps.length - 1];
    if (!hasSeries(first) || !hasSeries(last)) return;
    const d0 = first.diagnosis, d1 = last.diagnosis;
    const rate = d1.sample_rate || 1;
    const o0 = overlaySeries(d0), o1 = overlaySeries(d1);
    const thin = { pointRadius: 0, borderWidth: 1.2 };
    const overlay = [Object.assign({ label: 'measured', borderColor: '#1d2330', data: lineData(o1.measured, rate) }, thin),
      Object.assign({ label: stepLabel(first), borderColor: PALETTE[1], data: lineData(o0.simulated, rate) }, thin)];
    if (last !== first) overlay.push(Object.assign({ label: stepLabel(last), borderColor: PALETTE[0], data: lineData(o1.simulated, rate) }, thin));
    chart('ident-overlay', { type: 'line', data: { datasets: overlay },
      options: { parsing: true, scales: { x: { type: 'linear', title: { display: true, text: 'time in the window (s)' } },
        y: { title: { display: true, text: 'first output' } } } } });

    // Log axis: only positive densities.
    const psd = (d, ys) => d.frequency.map((f, i) => ({ x: f, y: ys[i] })).filter((p) => p.y > 0);
    const spectra = [Object.assign({ label: 'residual, ' + stepLabel(first), borderColor: PALETTE[1], data: psd(d0, d0.residual_psd) }, thin)];
    if (last !== first) spectra.push(Object.assign({ label: 'residual, ' + stepLabel(last), borderColor: PALETTE[0], data: psd(d1, d1.residual_psd) }, thin));
    if (Array.isArray(d1.measured_psd) && d1.measured_psd.length) {
      spectra.push(Object.assign({ label: 'measured', borderColor: '#9aa1ad', borderDash: [4, 3], data: psd(d1, d1.measured_psd) }, thin));
    }
    chart('ident-psd', { type: 'line', data: { datasets: spectra },
      options: { parsing: true, scales: { x: { type: 'linear', title: { display: true, text: 'frequency (Hz)' } },
        y: { type: 'logarithmic', title: { display: true, text: 'PSD (first output)' } } } } });

    const against = (d, xs) => xs.slice(0, d.residual.length).map((x, i) => ({ x, y: d.residual[i] }));
    const scatter = (key, id, axis) => {
      if (!Array.isArray(d0[key]) || d0[key].length === 0) return;
      const sets = [{ label: stepLabel(first), backgroundColor: PALETTE[1] + '88', pointRadius: 1.5, data: against(d0, d0[key]) }];
      if (last !== first && Array.isArray(d1[key])) {
        sets.push({ label: stepLabel(last), backgroundColor: PALETTE[0] + '88', pointRadius: 1.5, data: against(d1, d1[key]) });
      }
      chart(id, { type: 'scatter', data: { datasets: sets },
        options: { scales: { x: { title: { display: true, text: axis } }, y: { title: { display: true, text: 'residual (first output)' } } } } });
    };
    scatter('deflection', 'ident-restoring', 'deflection');
    scatter('velocity', 'ident-rate', 'deflection rate');
  }

  // ---- views --------------------------------------------------------------------------
  function progressText(p, identification) {
    return (identification ? 'batch ' : 'generation ') + p.generation + ' · ' + progressBar(p.evaluations_done, p.evaluations_total) +
      ' · ' + p.evaluations_failed + ' failed' + (identification ? '' : ' · front ' + p.front_size) +
      (p.hypervolume ? ' · hypervolume ' + fmt(p.hypervolume) : '') +
      (p.best_objective !== null && p.best_objective !== undefined ? ' · best ' + (identification ? 'fit_error ' : '') + fmt(p.best_objective) : '') +
      (p.evaluations_per_second ? ' · ' + fmt(p.evaluations_per_second) + ' eval/s · eta ' + duration(p.eta_seconds) : '') +
      (p.message ? ' · <span class="muted">' + esc(p.message) + '</span>' : '');
  }

  // What the study's header, front and evaluation tables show: an optimisation's objectives
  // and variables from its spec; an identification's objective fit_error and, as variables,
  // the parameters of its best point (the final step's order first).
  function studyColumns(bundle, ident) {
    const s = bundle.study;
    if (!isIdentificationStudy(bundle)) {
      return { identification: false, algorithm: algorithmName(s.spec),
        objectives: s.spec.objectives.map((o) => o.name), senses: s.spec.objectives.map((o) => o.sense),
        variables: s.spec.variables.map((v) => v.name), metrics: [] };
    }
    const names = [];
    if (ident) ident.steps[ident.steps.length - 1].parameters.forEach((p) => names.push(p.name));
    bundle.front.points.forEach((pt) => Object.keys(pt.params).forEach((n) => { if (!names.includes(n)) names.push(n); }));
    const inFront = new Set();
    bundle.front.points.forEach((pt) => Object.keys(pt.params).forEach((n) => inFront.add(n)));
    return { identification: true, algorithm: 'identification', objectives: ['fit_error'], senses: ['min'],
      variables: names.filter((n) => inFront.has(n)), metrics: ['validation_error'] };
  }

  function renderStudy(bundle) {
    const s = bundle.study;
    const p = bundle.progress;
    const front = bundle.front;
    const ident = identificationOf(bundle);
    const surrogate = surrogateOf(bundle);
    const cols = studyColumns(bundle, ident);
    const objectives = cols.objectives;
    const variables = cols.variables;
    const metric = (pt, n) => (pt.metrics ? pt.metrics[n] : undefined);
    const frontRows = front.points.map((pt) => ['<span class="eval-id">' + pt.eval_id + '</span>']
      .concat(pt.objectives.map(fmt), cols.metrics.map((n) => fmt(metric(pt, n))), variables.map((n) => fmt(pt.params[n]))));
    const t = bundle.topsis;
    const topsis = t.error ? '<p class="muted">' + esc(t.error) + '</p>' :
      '<p>weights (' + esc(t.weighting) + '): ' + t.criteria.map((c) => esc(c.name) + ' ' + fmt(c.weight) + ' (' + esc(c.sense) + ')').join(', ') + '</p>' +
      '<div class="scroll">' + table(['rank', 'alternative', 'closeness', 'distance to ideal', 'distance to anti-ideal'],
        t.order.map((name) => t.alternatives.find((a) => a.name === name)).map((a) =>
          [a.rank, esc(a.name), fmt(a.closeness), fmt(a.distance_to_ideal), fmt(a.distance_to_anti_ideal)])) + '</div>';
    const ev = bundle.evaluations;
    const evRows = ev.rows.slice().reverse().map((e) => [e.eval_id, e.generation]
      .concat(cols.identification ? [e.step !== undefined ? e.step : ''] : [], [esc(e.status)], e.objectives.map(fmt),
        cols.metrics.map((n) => fmt(metric(e, n))), [esc(e.worker), fmt(e.sim_ms)]));
    const decisions = bundle.decisions || [];
    // The analyses the identification section shows are not printed again.
    // A running identification's resume points are its state for a restart, not results.
    const generic = bundle.analyses.filter((a) => a.kind !== 'identification_resume' &&
      !(ident && (ident.shown.includes(a) || (ident.result && a.kind === 'identification_step'))));
    const analyses = (generic.length + decisions.length === 0) ?
      (ident ? '' : '<section id="analyses"><h2>Analyses and decisions</h2><p class="muted">No analyses or decisions stored for this study.</p></section>') :
      '<section id="analyses"><h2>Analyses and decisions</h2>' +
      generic.map((a) => '<h3>' + esc(a.kind) + '</h3>' + renderJson(a.result, 0)).join('') +
      decisions.map((d) => '<h3>decision: ' + esc(d.method) + '</h3>' + renderJson({ asked: d.spec, ranking: d.ranking }, 0)).join('') +
      '</section>';
    const frontTitle = cols.identification ?
      (['completed', 'failed', 'cancelled'].includes(p.state) ? 'Best fit: batch ' : 'Best fit so far: batch ') + front.generation + (front.points.length ? ', evaluation ' + front.points[0].eval_id : ', none yet') :
      'Front: generation ' + front.generation + ', ' + front.points.length + ' points, hypervolume ' + fmt(front.hypervolume);
    app.innerHTML =
      '<h1 id="study-title" data-study-id="' + esc(s.id) + '">' + esc(s.name) + ' <span class="muted">' + esc(s.id) + '</span> ' + stateSpan(p.state) + '</h1>' +
      '<section id="progress" data-evaluations-done="' + p.evaluations_done + '" data-state="' + esc(p.state) + '"><h2>Progress</h2>' + progressText(p, cols.identification) +
      '<p class="muted">' + esc(cols.algorithm) + (cols.identification ? '' : ', seed ' + esc(s.spec.seed)) +
        ', objective' + (objectives.length === 1 ? ' ' : 's ') + objectives.map((o, j) => esc(o) + ' (' + esc(cols.senses[j]) + ')').join(', ') +
        (cols.identification && variables.length ? ', parameters ' + variables.map(esc).join(', ') : '') + '</p></section>' +
      (cols.identification ? '' : '<div class="grid">' +
        '<section><h2>Convergence</h2><div class="chart"><canvas id="convergence-chart"></canvas></div></section>' +
        (objectives.length >= 2 ? '<section><h2>Pareto front</h2><div class="chart"><canvas id="front-scatter"></canvas></div></section>' : '') +
        '<section><h2>Parallel coordinates</h2><div class="chart"><canvas id="front-parallel"></canvas></div></section>' +
        '</div>') +
      (surrogate ? surrogateSection(surrogate) : '') +
      (ident ? identificationSection(ident, p.state) : '') +
      '<section id="front" data-generation="' + front.generation + '" data-points="' + front.points.length + '"><h2>' + frontTitle + '</h2><div class="scroll">' +
      table(['eval'].concat(objectives, cols.metrics, variables), frontRows) + '</div></section>' +
      (cols.identification ? '' : '<section id="topsis"><h2>TOPSIS ranking of the front</h2>' + topsis + '</section>') +
      '<section id="evaluations"><h2>Evaluations: newest ' + ev.shown + ' of ' + ev.total + '</h2><div class="scroll">' +
      table(['eval', cols.identification ? 'batch' : 'generation'].concat(cols.identification ? ['step'] : [], ['status'], objectives, cols.metrics, ['worker', 'sim ms']), evRows) +
      '</div></section>' + analyses;
    if (!cols.identification) {
      drawConvergence(bundle);
      drawFront(bundle);
    }
    if (surrogate) drawSurrogate(surrogate);
    if (ident) drawIdentification(ident);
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
    // Which build answers, beside the Sprung link (GET /api/version).
    getJson('/api/version').then((v) => {
      const span = document.createElement('span');
      span.id = 'build';
      span.className = 'count';
      const workers = [...new Set(v.workers.map((w) => w.build).filter((b) => b))];
      span.textContent = v.program + ' ' + v.version + ' (commit ' + v.commit + ', ' + v.build_type + ')' +
        (workers.length ? '; workers: ' + workers.join(', ') : '');
      statusLine.before(span, ' ');
    }).catch(() => {});
    window.addEventListener('hashchange', navigate);
    navigate();
  }
})();
