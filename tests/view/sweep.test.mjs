// The sweep table's sorting, filtering and per-parameter statistics (src/view/web/sweep.js).
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {createRequire} from 'node:module';

const require = createRequire(import.meta.url);
const FV = require('../../src/view/web/sweep.js');

const data = {
  index: Float64Array.from([0, 1, 2, 3, 4, 5]),
  seed: Float64Array.from([1, 2, 1, 2, 1, 2]),
  params: [{key: 'robots.follower.controller.head_margin', numeric: true, values: Float64Array.from([0.2, 0.2, 0.3, 0.3, 0.4, 0.4])},
    {key: 'robots.follower.localization', numeric: false, values: ['amcl', 'odometry', 'amcl', 'odometry', 'amcl', 'odometry']}],
  status: ['ok', 'ok', 'broken', 'ok', 'failed', 'ok'],
  cause: ['', '', 'collision', '', '', ''],
  message: ['', '', 'collision: leader at 3 s', '', 'NaN in metric', ''],
  metrics: {'follower/formation_error_mean': Float64Array.from([0.5, 0.7, NaN, 0.2, NaN, 0.3])},
  wall_time: Float64Array.from([1, 1, 1, 1, 1, 1]),
};
const cols = FV.sweepColumns(data);
const col = (name) => cols.find((c) => c.name === name);
const all = [0, 1, 2, 3, 4, 5];

test('columns come in export order', () => {
  assert.deepEqual(cols.map((c) => c.name), ['index', 'seed', 'robots.follower.controller.head_margin',
    'robots.follower.localization', 'status', 'cause', 'follower/formation_error_mean', 'wall_time', 'message']);
});

test('sorting by a metric puts NaN last both ways, ties by index', () => {
  const m = col('follower/formation_error_mean');
  assert.deepEqual(FV.sortRows(all, m, false), [3, 5, 0, 1, 2, 4]);
  assert.deepEqual(FV.sortRows(all, m, true), [1, 0, 5, 3, 2, 4]);
  assert.deepEqual(FV.sortRows(all, col('seed'), false), [0, 2, 4, 1, 3, 5]);
  assert.deepEqual(FV.sortRows(all, col('status'), false), [2, 4, 0, 1, 3, 5]);
});

test('filters: words, comparisons on a column by its last name part, and both together', () => {
  assert.deepEqual(FV.filterRows(all, cols, ''), all);
  assert.deepEqual(FV.filterRows(all, cols, 'broken'), [2]);
  assert.deepEqual(FV.filterRows(all, cols, 'COLLISION'), [2]);
  assert.deepEqual(FV.filterRows(all, cols, 'status=ok'), [0, 1, 3, 5]);
  assert.deepEqual(FV.filterRows(all, cols, 'head_margin>=0.3'), [2, 3, 4, 5]);
  assert.deepEqual(FV.filterRows(all, cols, 'head_margin>=0.3 odometry'), [3, 5]);
  assert.deepEqual(FV.filterRows(all, cols, 'formation_error_mean<0.4'), [3, 5]);
  assert.deepEqual(FV.filterRows(all, cols, 'seed!=1'), [1, 3, 5]);
  assert.deepEqual(FV.filterRows(all, cols, 'nothing-matches'), []);
});

test('statistics per parameter value over ok runs, broken and failed counted apart', () => {
  const g = FV.groupStats(col('robots.follower.controller.head_margin').values,
    col('follower/formation_error_mean').values, data.status, all);
  assert.deepEqual(g.map((x) => x.x), [0.2, 0.3, 0.4]);
  assert.ok(Math.abs(g[0].mean - 0.6) < 1e-12);
  assert.ok(Math.abs(g[0].std - Math.sqrt(0.02)) < 1e-12);
  assert.equal(g[1].n, 1);
  assert.equal(g[1].broken, 1);
  assert.equal(g[1].std, 0);
  assert.equal(g[2].failed, 1);
  assert.equal(g[2].mean, 0.3);
});
