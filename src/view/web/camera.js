// The world view's camera: a world point (cx, cy) at the canvas centre, `scale` pixels per
// metre, y up in the world and down on the screen.
(function (FV) {
  'use strict';

  const MIN_SCALE = 0.05, MAX_SCALE = 20000;  // px/m

  function makeCamera(width, height) {
    return {cx: 0, cy: 0, scale: 50, width: width, height: height};
  }

  function worldToScreen(cam, x, y) {
    return [cam.width / 2 + (x - cam.cx) * cam.scale, cam.height / 2 - (y - cam.cy) * cam.scale];
  }

  function screenToWorld(cam, sx, sy) {
    return [cam.cx + (sx - cam.width / 2) / cam.scale, cam.cy - (sy - cam.height / 2) / cam.scale];
  }

  // Zoom by `factor` keeping the world point under the screen point (sx, sy) where it is.
  function zoomAt(cam, sx, sy, factor) {
    const [wx, wy] = screenToWorld(cam, sx, sy);
    cam.scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, cam.scale * factor));
    cam.cx = wx - (sx - cam.width / 2) / cam.scale;
    cam.cy = wy + (sy - cam.height / 2) / cam.scale;
    return cam;
  }

  // Move the view by a drag of (dx, dy) pixels: the world follows the pointer.
  function pan(cam, dx, dy) {
    cam.cx -= dx / cam.scale;
    cam.cy += dy / cam.scale;
    return cam;
  }

  // The whole box [xmin, ymin, xmax, ymax] in view with `margin` pixels on every side.
  function fit(cam, box, margin) {
    const m = margin === undefined ? 20 : margin;
    const w = Math.max(box[2] - box[0], 1e-3), h = Math.max(box[3] - box[1], 1e-3);
    const sx = (cam.width - 2 * m) / w, sy = (cam.height - 2 * m) / h;
    cam.scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, Math.min(sx, sy)));
    cam.cx = (box[0] + box[2]) / 2;
    cam.cy = (box[1] + box[3]) / 2;
    return cam;
  }

  // The smallest box holding `box` and the points (x, y) of a flat [x0, y0, ...] list or an
  // (n, k) array whose first two columns are x and y.
  function extendBox(box, arr, cols) {
    const k = cols || 2;
    for (let i = 0; i + 1 < arr.length; i += k) {
      const x = arr[i], y = arr[i + 1];
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      if (x < box[0]) box[0] = x;
      if (y < box[1]) box[1] = y;
      if (x > box[2]) box[2] = x;
      if (y > box[3]) box[3] = y;
    }
    return box;
  }

  FV.makeCamera = makeCamera;
  FV.worldToScreen = worldToScreen;
  FV.screenToWorld = screenToWorld;
  FV.zoomAt = zoomAt;
  FV.pan = pan;
  FV.fit = fit;
  FV.extendBox = extendBox;
  FV.emptyBox = () => [Infinity, Infinity, -Infinity, -Infinity];
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
