// The sweep table's logic: columns of the /runs table, sorting, filtering, and the statistics
// of a metric over the seeds of each value of a swept parameter.
(function (FV) {
  'use strict';

  // The table's columns, each {name, values, numeric}: index, seed, each parameter, status,
  // cause, each metric, wall_time, message (as `formsim export` orders them).
  function sweepColumns(d) {
    const cols = [{name: 'index', values: d.index, numeric: true},
      {name: 'seed', values: d.seed, numeric: true}];
    for (const p of d.params) cols.push({name: p.key, values: p.values, numeric: p.numeric, param: true});
    cols.push({name: 'status', values: d.status, numeric: false});
    cols.push({name: 'cause', values: d.cause, numeric: false});
    for (const k of Object.keys(d.metrics)) cols.push({name: k, values: d.metrics[k], numeric: true, metric: true});
    cols.push({name: 'wall_time', values: d.wall_time, numeric: true});
    cols.push({name: 'message', values: d.message, numeric: false});
    return cols;
  }

  // Row indices ordered by `col` (ascending unless `descending`), ties by index; NaN and empty
  // values last either way.
  function sortRows(rows, col, descending) {
    const v = col.values, sign = descending ? -1 : 1;
    const missing = (x) => (col.numeric ? !Number.isFinite(x) : x === '' || x === undefined);
    return rows.slice().sort((a, b) => {
      const ma = missing(v[a]), mb = missing(v[b]);
      if (ma || mb) return ma === mb ? a - b : (ma ? 1 : -1);
      if (v[a] < v[b]) return -sign;
      if (v[a] > v[b]) return sign;
      return a - b;
    });
  }

  const OPS = ['<=', '>=', '!=', '<', '>', '='];

  // The filter's terms: `name OP number` compares a column (a name that ends a column's name
  // matches it: `head_margin>0.3`), `name=text` matches a text column exactly, any other word
  // must occur (case-insensitive) in the row's status, cause, message or parameter texts.
  function parseFilter(text, cols) {
    const terms = [];
    for (const word of text.trim().split(/\s+/)) {
      if (!word) continue;
      let term = null;
      for (const op of OPS) {
        const at = word.indexOf(op);
        if (at <= 0) continue;
        const name = word.slice(0, at), value = word.slice(at + op.length);
        const col = cols.find((c) => c.name === name) ||
          cols.find((c) => c.name.endsWith('.' + name) || c.name.endsWith('/' + name));
        if (!col) break;
        term = {col: col, op: op, value: col.numeric ? Number(value) : value};
        break;
      }
      terms.push(term || {text: word.toLowerCase()});
    }
    return terms;
  }

  function compare(a, op, b) {
    switch (op) {
      case '<': return a < b;
      case '>': return a > b;
      case '<=': return a <= b;
      case '>=': return a >= b;
      case '!=': return a !== b;
      default: return a === b;
    }
  }

  // The rows (of `rows`) that meet every term of `text`.
  function filterRows(rows, cols, text) {
    const terms = parseFilter(text, cols);
    if (terms.length === 0) return rows.slice();
    const textCols = cols.filter((c) => !c.numeric || c.param);
    return rows.filter((r) => terms.every((t) => {
      if (t.col) return compare(t.col.values[r], t.op, t.value);
      return textCols.some((c) => String(c.values[r]).toLowerCase().includes(t.text));
    }));
  }

  // Per distinct x (sorted): mean, standard deviation, min and max of y over the ok runs with
  // a finite y, and the counts of broken and failed runs - what the metric-vs-parameter plot
  // draws.
  function groupStats(xs, ys, status, rows) {
    const groups = new Map();
    for (const r of rows) {
      const x = xs[r];
      if (!groups.has(x)) groups.set(x, {x: x, values: [], broken: 0, failed: 0, rows: []});
      const g = groups.get(x);
      g.rows.push(r);
      if (status[r] === 'broken') g.broken++;
      else if (status[r] === 'failed') g.failed++;
      else if (Number.isFinite(ys[r])) g.values.push(ys[r]);
    }
    const out = [...groups.values()];
    out.sort((a, b) => (a.x < b.x ? -1 : a.x > b.x ? 1 : 0));
    for (const g of out) {
      const n = g.values.length;
      g.n = n;
      g.mean = n ? g.values.reduce((a, b) => a + b, 0) / n : NaN;
      g.std = n > 1 ? Math.sqrt(g.values.reduce((a, b) => a + (b - g.mean) ** 2, 0) / (n - 1)) : 0;
      g.min = n ? Math.min(...g.values) : NaN;
      g.max = n ? Math.max(...g.values) : NaN;
    }
    return out;
  }

  FV.sweepColumns = sweepColumns;
  FV.sortRows = sortRows;
  FV.parseFilter = parseFilter;
  FV.filterRows = filterRows;
  FV.groupStats = groupStats;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
