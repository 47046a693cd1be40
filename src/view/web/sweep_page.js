// The sweep page: the /runs table (sortable, filterable, coloured by status), a plot of any
// metric against any swept parameter, and the replay of a run whose series were recorded.
(function (FV) {
  'use strict';

  const PAGE_ROWS = 500;  // rows rendered at once; the rest are a click away

  const el = FV.el;

  function cell(col, r) {
    const v = col.values[r];
    if (col.numeric) return col.name === 'index' || col.name === 'seed' ? String(v) : FV.fmt(v);
    return String(v);
  }

  function createSweepPage(container, d) {
    const prov = d.provenance;
    const cols = FV.sweepColumns(d);
    const all = [...Array(d.rows).keys()];
    const state = {sort: cols[0], descending: false, filter: '', rows: all, limit: PAGE_ROWS, replay: null};
    container.innerHTML = '';

    // Header: provenance.
    const head = el('div', {class: 'sweep-head'}, [
      el('h1', {text: (prov.experiment_file || prov.file) + ' - ' + d.rows + ' runs'}),
      el('p', {text: 'formsim ' + prov.formsim_version + ' (git ' + prov.git_revision + '), experiment ' +
        prov.experiment_hash + (prov.shard ? ', shard ' + prov.shard : '') + ', ' + prov.run_count + ' runs in the experiment' +
        (d.series_recorded ? ', ' + d.series_recorded + ' with series (' + Object.keys(d.series).length + ' replayable here)' : ', no series recorded (run with --series to replay runs)')}),
      el('details', {}, [el('summary', {text: 'experiment'}), el('pre', {text: prov.experiment})]),
      el('details', {}, [el('summary', {text: 'base scenario'}), el('pre', {text: prov.base_scenario})]),
    ]);
    // Plot controls.
    const params = cols.filter((c) => c.param);
    const metrics = cols.filter((c) => c.metric);
    const xSel = el('select', {class: 'plot-x'});
    for (const c of params.concat(cols.filter((c) => c.name === 'seed'))) xSel.appendChild(el('option', {value: c.name, text: c.name}));
    const ySel = el('select', {class: 'plot-y'});
    for (const c of metrics.concat(cols.filter((c) => c.name === 'wall_time'))) ySel.appendChild(el('option', {value: c.name, text: c.name}));
    const preferred = metrics.find((c) => /formation_error_mean$/.test(c.name)) || metrics[0];
    if (preferred) ySel.value = preferred.name;
    const plotCanvas = el('canvas', {class: 'sweep-plot'});
    const plotBox = el('div', {class: 'sweep-plot-box'}, [
      el('div', {class: 'controls'}, [el('span', {text: 'y '}), ySel, el('span', {text: ' against x '}), xSel,
        el('span', {class: 'legend', text: ' \u25cf mean, thick: \u00b11 sd, thin: min-max of ok runs; \u25b2 broken, \u2715 failed'})]),
      plotCanvas]);
    // Table.
    const filterInput = el('input', {type: 'search', class: 'filter', placeholder: 'filter: words, or column<value, e.g. status=broken head_margin>=0.3'});
    const countLabel = el('span', {class: 'count'});
    const table = el('table', {class: 'runs'});
    const more = el('button', {class: 'more', text: 'show more rows'});
    const replayBox = el('div', {class: 'replay-box'});
    container.appendChild(el('div', {class: 'sweep'}, [head, plotBox,
      el('div', {class: 'controls'}, [filterInput, countLabel]), el('div', {class: 'table-box'}, [table]), more, replayBox]));

    function render() {
      table.innerHTML = '';
      const tr = el('tr');
      tr.appendChild(el('th', {text: ''}));
      for (const c of cols) {
        const th = el('th', {text: c.name + (state.sort === c ? (state.descending ? ' \u25bc' : ' \u25b2') : ''), 'data-col': c.name});
        th.addEventListener('click', () => api.sortBy(c.name, state.sort === c ? !state.descending : false));
        tr.appendChild(th);
      }
      table.appendChild(tr);
      for (const r of state.rows.slice(0, state.limit)) {
        const row = el('tr', {class: 'status-' + d.status[r], 'data-index': String(d.index[r])});
        const open = el('td');
        if (d.series[String(d.index[r])]) {
          const b = el('button', {class: 'open', text: '\u25b6', title: 'replay this run'});
          b.addEventListener('click', () => api.openRun(d.index[r]));
          open.appendChild(b);
        }
        row.appendChild(open);
        for (const c of cols) row.appendChild(el('td', {text: cell(c, r), class: c.numeric ? 'num' : ''}));
        table.appendChild(row);
      }
      countLabel.textContent = ' ' + state.rows.length + ' of ' + d.rows + ' runs' +
        (state.rows.length > state.limit ? ' (first ' + state.limit + ' shown)' : '');
      more.style.display = state.rows.length > state.limit ? '' : 'none';
      drawPlot();
    }
    function drawPlot() {
      const x = cols.find((c) => c.name === xSel.value), y = cols.find((c) => c.name === ySel.value);
      const r = plotCanvas.getBoundingClientRect();
      const dpr = window.devicePixelRatio || 1;
      plotCanvas.width = Math.round(r.width * dpr); plotCanvas.height = Math.round(r.height * dpr);
      const ctx = plotCanvas.getContext('2d');
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      if (!x || !y) { ctx.fillText('no swept parameter or metric to plot', 20, 30); return; }
      const groups = FV.groupStats(x.values, y.values, d.status, state.rows);
      FV.drawSweepPlot(ctx, r.width, r.height, {groups: groups, title: y.name, xLabel: x.name});
    }
    function apply() {
      state.rows = FV.sortRows(FV.filterRows(all, cols, state.filter), state.sort, state.descending);
      render();
    }
    filterInput.addEventListener('input', () => { state.filter = filterInput.value; state.limit = PAGE_ROWS; apply(); });
    more.addEventListener('click', () => { state.limit += PAGE_ROWS; render(); });
    xSel.addEventListener('change', drawPlot);
    ySel.addEventListener('change', drawPlot);
    window.addEventListener('resize', drawPlot);

    const api = {
      kind: 'sweep',
      columns: cols.map((c) => c.name),
      // Visible rows as run indices, in table order.
      rows() { return state.rows.map((r) => d.index[r]); },
      sortBy(name, descending) {
        const c = cols.find((k) => k.name === name);
        if (!c) throw new Error('no column ' + name);
        state.sort = c; state.descending = !!descending;
        apply();
      },
      setFilter(text) { filterInput.value = text; state.filter = text; apply(); },
      setPlot(x, y) { if (x) xSel.value = x; if (y) ySel.value = y; drawPlot(); },
      replayable: Object.keys(d.series).map(Number),
      replay: null,
      // Opens the replay of run `index` below the table; returns its page state.
      openRun(index) {
        const run = d.series[String(index)];
        if (!run) return null;
        if (api.replay) api.replay.destroy();
        replayBox.innerHTML = '';
        const r = all.find((i) => d.index[i] === index);
        const p = {file: prov.file, index: index, seed: d.seed[r], scenario_name: 'run ' + index + ' of ' + (prov.experiment_file || 'the sweep'),
          formsim_version: prov.formsim_version, git_revision: prov.git_revision,
          scenario_file: params.map((c) => c.name + '=' + cell(c, r)).join(', ')};
        const title = el('h2', {text: 'Run ' + index + ' (seed ' + d.seed[r] + ', ' + d.status[r] + ')'});
        const close = el('button', {text: 'close replay'});
        const holder = el('div');
        replayBox.appendChild(el('div', {class: 'controls'}, [title, close]));
        replayBox.appendChild(holder);
        close.addEventListener('click', () => { api.replay.destroy(); api.replay = null; replayBox.innerHTML = ''; });
        api.replay = FV.createReplay(holder, run, p);
        replayBox.scrollIntoView();
        return api.replay;
      },
    };
    apply();
    return api;
  }

  FV.createSweepPage = createSweepPage;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
