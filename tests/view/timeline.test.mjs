// Time on the page (src/view/web/timeline.js): frames, interpolation, speeds, steps.
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {createRequire} from 'node:module';

const require = createRequire(import.meta.url);
const FV = require('../../src/view/web/timeline.js');

const times = new Float64Array([0.01, 0.02, 0.03, 0.04]);
const close = (a, b, tol = 1e-12) => assert.ok(Math.abs(a - b) <= tol, `${a} != ${b}`);

test('frameAt finds the surrounding records and clamps at the ends', () => {
  assert.deepEqual(FV.frameAt(times, -1), {k: 0, u: 0});
  assert.deepEqual(FV.frameAt(times, 0.01), {k: 0, u: 0});
  const f = FV.frameAt(times, 0.025);
  assert.equal(f.k, 1);
  close(f.u, 0.5, 1e-9);
  assert.deepEqual(FV.frameAt(times, 0.03), {k: 2, u: 0});
  assert.deepEqual(FV.frameAt(times, 9), {k: 3, u: 0});
  assert.deepEqual(FV.frameAt(new Float64Array(0), 1), {k: 0, u: 0});
});

test('a pose between records is interpolated, the heading the short way round', () => {
  // Heading from 170 deg to -170 deg passes through 180, not through 0.
  const a = 170 * Math.PI / 180, b = -170 * Math.PI / 180;
  const poses = new Float64Array([0, 0, a, 2, -4, b, 2, -4, b, 2, -4, b]);
  const p = FV.poseAt(poses, {k: 0, u: 0.25});
  close(p[0], 0.5);
  close(p[1], -1);
  close(Math.cos(p[2]), Math.cos(175 * Math.PI / 180), 1e-12);
  close(Math.sin(p[2]), Math.sin(175 * Math.PI / 180), 1e-12);
  assert.deepEqual(FV.poseAt(poses, {k: 3, u: 0}), [2, -4, b]);
});

test('valueAt interpolates one column of a multi-column array', () => {
  const xy = new Float64Array([0, 10, 1, 20, 2, 40]);
  close(FV.valueAt(xy, 2, 1, {k: 1, u: 0.5}), 30);
  close(FV.valueAt(xy, 2, 0, {k: 2, u: 0}), 2);
});

test('lastAtOrBefore picks the scan shown at t', () => {
  const scans = [1, 2, 3];
  assert.equal(FV.lastAtOrBefore(scans, 0.5), -1);
  assert.equal(FV.lastAtOrBefore(scans, 1), 0);
  assert.equal(FV.lastAtOrBefore(scans, 2.99), 1);
  assert.equal(FV.lastAtOrBefore(scans, 30), 2);
});

test('speeds step through x0.25 to x16 and stop at the ends', () => {
  assert.equal(FV.nextSpeed(1, 1), 2);
  assert.equal(FV.nextSpeed(16, 1), 16);
  assert.equal(FV.nextSpeed(0.25, -1), 0.25);
  assert.equal(FV.nextSpeed(0.5, -1), 0.25);
  let s = 0.25;
  for (let i = 0; i < 6; i++) s = FV.nextSpeed(s, 1);
  assert.equal(s, 16);
});

test('frame steps go to the neighbouring record, from a record or between two', () => {
  assert.equal(FV.stepFrame(times, 0.02, 1), 0.03);
  assert.equal(FV.stepFrame(times, 0.02, -1), 0.01);
  assert.equal(FV.stepFrame(times, 0.025, 1), 0.03);
  assert.equal(FV.stepFrame(times, 0.025, -1), 0.02);
  assert.equal(FV.stepFrame(times, 0.04, 1), 0.04);
  assert.equal(FV.stepFrame(times, 0.01, -1), 0.01);
});

test('inIntervals', () => {
  assert.ok(FV.inIntervals([[1, 2], [5, 6]], 5.5));
  assert.ok(!FV.inIntervals([[1, 2], [5, 6]], 3));
});
