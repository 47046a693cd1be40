// The run page's side panel: provenance, warnings, what the page holds of the recorded scans
// and particles, the resolved scenario, the metrics table and the keys.
(function (FV) {
  'use strict';

  function buildRunSide(sideEl, run, prov, robots) {
    const el = FV.el;
    const pv = prov || {};
    const rows = [['file', pv.file], ['scenario', pv.scenario_name], ['scenario file', pv.scenario_file],
      ['seed', pv.seed], ['formsim', (pv.formsim_version || '') + ' (git ' + (pv.git_revision || '?') + ')'],
      ['dt', pv.dt !== undefined ? pv.dt + ' s' : undefined], ['ticks', pv.ticks], ['end', pv.end_reason],
      ['robots', robots.length], ['frames', run.time.length + (run.frame_stride > 1 ? ' (every ' + run.frame_stride + 'th of ' + run.recorded_samples + ')' : '')]];
    if (pv.index !== undefined) rows.unshift(['run index', pv.index]);
    const table = el('table', {class: 'prov'});
    for (const [k, v] of rows) if (v !== undefined && v !== '') table.appendChild(el('tr', {}, [el('th', {text: k}), el('td', {text: String(v)})]));
    sideEl.appendChild(el('h2', {text: 'Provenance'}));
    sideEl.appendChild(table);
    for (const w of run.warnings || []) sideEl.appendChild(el('p', {class: 'warning', text: w}));
    for (const r of robots)
      if (r.not_recorded && r.not_recorded.length)
        sideEl.appendChild(el('p', {class: 'warning', text: r.name + ': the file records no ' + r.not_recorded.join(', ') +
          ' (written by an older formsim); those panels are left out'}));
    // What of the recorded scans and particle sets the page holds (pack.hpp's limits).
    for (const r of robots) {
      const kept = [];
      if (r.scans) kept.push(r.scans.time.shape[0] + ' of ' + r.scans.recorded + ' scans');
      if (r.particles) kept.push(r.particles.time.shape[0] + ' of ' + r.particles.recorded_frames + ' particle sets');
      if (kept.length) sideEl.appendChild(el('p', {class: 'kept', text: r.name + ': ' + kept.join(', ')}));
    }
    if (pv.scenario_yaml) {
      const d = el('details', {}, [el('summary', {text: 'resolved scenario'}), el('pre', {text: pv.scenario_yaml})]);
      sideEl.appendChild(d);
    }
    sideEl.appendChild(el('h2', {text: 'Metrics'}));
    // Up to three robots side by side; more through a chooser, one robot at a time.
    const names = Object.keys(run.metrics || {});
    const mt = el('table', {class: 'metrics'});
    function fillMetrics(shown) {
      mt.innerHTML = '';
      const keys = [];
      for (const n of shown) for (const k of Object.keys(run.metrics[n])) if (!keys.includes(k)) keys.push(k);
      mt.appendChild(el('tr', {}, [el('th', {text: 'metric'})].concat(shown.map((n) => el('th', {text: n})))));
      for (const k of keys)
        mt.appendChild(el('tr', {}, [el('td', {text: k})].concat(shown.map((n) => el('td', {text: FV.fmt(run.metrics[n][k])})))));
    }
    if (names.length > 3) {
      const pickRobot = el('select', {class: 'metrics-robot'});
      for (const n of names) pickRobot.appendChild(el('option', {value: n, text: n}));
      pickRobot.addEventListener('change', () => fillMetrics([pickRobot.value]));
      sideEl.appendChild(el('p', {}, [document.createTextNode('robot '), pickRobot, document.createTextNode(' (' + names.length + ' robots)')]));
      fillMetrics([names[0]]);
    } else {
      fillMetrics(names);
    }
    sideEl.appendChild(mt);
    sideEl.appendChild(el('h2', {text: 'Keys'}));
    sideEl.appendChild(el('p', {class: 'keys', text: 'space play/pause \u00b7 \u2190/\u2192 frame (shift: 1 s) \u00b7 +/- speed \u00b7 f fit \u00b7 wheel zoom \u00b7 drag pan \u00b7 click a robot to follow it'}));
  }

  FV.buildRunSide = buildRunSide;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
