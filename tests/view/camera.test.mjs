// The world view's camera maths (src/view/web/camera.js).
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {createRequire} from 'node:module';

const require = createRequire(import.meta.url);
const FV = require('../../src/view/web/camera.js');
const close = (a, b, tol = 1e-9) => assert.ok(Math.abs(a - b) <= tol, `${a} != ${b}`);

test('world and screen are inverse maps, y up in the world', () => {
  const cam = Object.assign(FV.makeCamera(800, 600), {cx: 2, cy: -1, scale: 40});
  assert.deepEqual(FV.worldToScreen(cam, 2, -1), [400, 300]);
  assert.deepEqual(FV.worldToScreen(cam, 3, 0), [440, 260]);
  for (const [x, y] of [[0, 0], [-7.5, 3.25], [100, -42]]) {
    const [sx, sy] = FV.worldToScreen(cam, x, y);
    const [wx, wy] = FV.screenToWorld(cam, sx, sy);
    close(wx, x);
    close(wy, y);
  }
});

test('zooming keeps the world point under the cursor in place', () => {
  const cam = Object.assign(FV.makeCamera(800, 600), {cx: 0, cy: 0, scale: 50});
  const before = FV.screenToWorld(cam, 123, 456);
  FV.zoomAt(cam, 123, 456, 2.5);
  close(cam.scale, 125);
  const after = FV.screenToWorld(cam, 123, 456);
  close(after[0], before[0]);
  close(after[1], before[1]);
  FV.zoomAt(cam, 0, 0, 1e-9);  // clamped, never zero
  assert.ok(cam.scale > 0);
});

test('a drag moves the world with the pointer', () => {
  const cam = Object.assign(FV.makeCamera(800, 600), {cx: 0, cy: 0, scale: 10});
  const [sx, sy] = FV.worldToScreen(cam, 1, 1);
  FV.pan(cam, 30, -20);
  const [tx, ty] = FV.worldToScreen(cam, 1, 1);
  close(tx, sx + 30);
  close(ty, sy - 20);
});

test('fit puts the whole box in view with the margin, centred', () => {
  const cam = FV.makeCamera(800, 600);
  FV.fit(cam, [-1, -2, 9, 3], 20);
  // 10 m x 5 m into 760 x 560 px: the width limits, 76 px/m.
  close(cam.scale, 76);
  const [x0, y0] = FV.worldToScreen(cam, -1, -2), [x1, y1] = FV.worldToScreen(cam, 9, 3);
  close(x0, 20);
  close(x1, 780);
  assert.ok(y1 >= 20 && y0 <= 580);
  close((y0 + y1) / 2, 300);
});

test('extendBox grows over finite points of a k-column array', () => {
  const box = FV.extendBox(FV.emptyBox(), new Float64Array([1, 2, 0, -3, 5, 1, NaN, 99, 0]), 3);
  assert.deepEqual(box, [-3, 2, 1, 5]);
});
