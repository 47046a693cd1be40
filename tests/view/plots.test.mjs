// The plots' pure helpers (src/view/web/plots.js).
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {createRequire} from 'node:module';

const require = createRequire(import.meta.url);
const FV = require('../../src/view/web/plots.js');

test('ticks are round and cover the range', () => {
  const a = FV.niceTicks(0, 1, 5);
  assert.equal(a.length, 6);
  a.forEach((v, i) => assert.ok(Math.abs(v - 0.2 * i) < 1e-12));
  const t = FV.niceTicks(0.13, 65.6, 8);
  assert.deepEqual(t, [10, 20, 30, 40, 50, 60]);
  const u = FV.niceTicks(-0.03, 0.12, 4);
  assert.ok(u.includes(0));
  assert.ok(u.every((v) => v >= -0.03 - 1e-12 && v <= 0.12 + 1e-12));
});

test('the y range holds the curves and the reference values, padded', () => {
  const [lo, hi] = FV.yRange([{y: [1, 2, NaN]}, {y: [3]}], [0.5]);
  assert.ok(lo < 0.5 && hi > 3);
  assert.deepEqual(FV.yRange([{y: [NaN]}], []), [0, 1]);
});

test('numbers are shown short', () => {
  assert.equal(FV.fmt(0.123456), '0.1235');
  assert.equal(FV.fmt(NaN), '-');
  assert.equal(FV.fmt(1234567), '1.23e+6');
});
