// Time on the page: which recorded frame holds time t, values between frames, the playback
// speeds. Records are instants (docs/hdf5_layout.md: row k is the end of a tick), so a time
// between two records is interpolated linearly, the heading along the shorter way round.
(function (FV) {
  'use strict';

  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];

  // {k, u}: t lies between times[k] and times[k + 1], u in [0, 1] of the way; clamped at the ends.
  function frameAt(times, t) {
    const n = times.length;
    if (n === 0) return {k: 0, u: 0};
    if (!(t > times[0])) return {k: 0, u: 0};
    if (t >= times[n - 1]) return {k: n - 1, u: 0};
    let lo = 0, hi = n - 1;  // times[lo] <= t < times[hi]
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    const span = times[hi] - times[lo];
    return {k: lo, u: span > 0 ? (t - times[lo]) / span : 0};
  }

  // The last index whose time is <= t, or -1 (for scans and particle sets, which are not
  // interpolated: each is shown from its time until the next).
  function lastAtOrBefore(times, t) {
    let lo = -1, hi = times.length;  // times[lo] <= t < times[hi]
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }

  function lerpAngle(a, b, u) {
    const d = Math.atan2(Math.sin(b - a), Math.cos(b - a));
    return a + u * d;
  }

  // Column `col` of row k of an (n, cols) array, interpolated u of the way to row k + 1.
  function valueAt(arr, cols, col, f) {
    const i = f.k * cols + col;
    if (f.u === 0 || (f.k + 1) * cols >= arr.length) return arr[i];
    return arr[i] + f.u * (arr[i + cols] - arr[i]);
  }

  // The pose [x, y, theta] of an (n, 3) array at frame position f.
  function poseAt(arr, f) {
    const i = f.k * 3;
    if (f.u === 0 || i + 3 >= arr.length) return [arr[i], arr[i + 1], arr[i + 2]];
    return [arr[i] + f.u * (arr[i + 3] - arr[i]), arr[i + 1] + f.u * (arr[i + 4] - arr[i + 1]),
      lerpAngle(arr[i + 2], arr[i + 5], f.u)];
  }

  // The next faster (dir > 0) or slower speed of SPEEDS.
  function nextSpeed(speed, dir) {
    let i = SPEEDS.indexOf(speed);
    if (i < 0) i = SPEEDS.indexOf(1);
    return SPEEDS[Math.max(0, Math.min(SPEEDS.length - 1, i + (dir > 0 ? 1 : -1)))];
  }

  // The time of the frame after (dir > 0) or before the one at t.
  function stepFrame(times, t, dir) {
    if (times.length === 0) return t;
    const k = lastAtOrBefore(times, t + 1e-9);
    const j = dir > 0 ? k + 1 : (times[Math.max(k, 0)] < t - 1e-9 ? k : k - 1);
    return times[Math.max(0, Math.min(times.length - 1, j))];
  }

  // Whether t lies in one of the [begin, end] intervals.
  function inIntervals(intervals, t) {
    for (const [a, b] of intervals) if (t >= a && t <= b) return true;
    return false;
  }

  FV.SPEEDS = SPEEDS;
  FV.frameAt = frameAt;
  FV.lastAtOrBefore = lastAtOrBefore;
  FV.lerpAngle = lerpAngle;
  FV.valueAt = valueAt;
  FV.poseAt = poseAt;
  FV.nextSpeed = nextSpeed;
  FV.stepFrame = stepFrame;
  FV.inIntervals = inIntervals;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
