// Hand-drawn canvas plots: axes with round ticks, time series with a band and a cursor, and the
// sweep's metric-vs-parameter plot. No library: the page must work offline and stay small.
(function (FV) {
  'use strict';

  // About `count` round tick values covering [lo, hi] (steps of 1, 2 or 5 times a power of 10).
  function niceTicks(lo, hi, count) {
    if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [];
    if (hi <= lo) { hi = lo + 1; }
    const raw = (hi - lo) / Math.max(count || 5, 1);
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) || 10 * p;
    const ticks = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
      ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return ticks;
  }

  function fmt(v) {
    if (!Number.isFinite(v)) return '-';
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(2);
    return String(Number(v.toPrecision(4)));
  }

  // The y range of every curve between t0 and t1, with extra values (d_target, the band) in it.
  function yRange(curves, extra) {
    let lo = Infinity, hi = -Infinity;
    for (const c of curves)
      for (let i = 0; i < c.y.length; i++) {
        const v = c.y[i];
        if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
      }
    for (const v of extra || []) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    if (!(lo <= hi)) return [0, 1];
    if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
    const pad = (hi - lo) * 0.05;
    return [lo - pad, hi + pad];
  }

  // A plot area inside a canvas of css size (w, h): the data-to-pixel maps of its axes.
  function frame(w, h, x0, x1, y0, y1) {
    const L = 46, R = 8, T = 18, B = 20;
    return {
      left: L, right: w - R, top: T, bottom: h - B,
      x: (v) => L + (v - x0) / (x1 - x0 || 1) * (w - L - R),
      y: (v) => h - B - (v - y0) / (y1 - y0 || 1) * (h - T - B),
      xInv: (px) => x0 + (px - L) / (w - L - R) * (x1 - x0),
      x0: x0, x1: x1, y0: y0, y1: y1,
    };
  }

  function drawAxes(ctx, f, title, xLabel) {
    ctx.strokeStyle = '#bbb';
    ctx.fillStyle = '#333';
    ctx.lineWidth = 1;
    ctx.font = '11px sans-serif';
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (const v of niceTicks(f.y0, f.y1, 4)) {
      const y = Math.round(f.y(v)) + 0.5;
      ctx.beginPath(); ctx.moveTo(f.left, y); ctx.lineTo(f.right, y);
      ctx.globalAlpha = 0.4; ctx.stroke(); ctx.globalAlpha = 1;
      ctx.fillText(fmt(v), f.left - 4, y);
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    if (typeof f.x0 === 'number')
      for (const v of niceTicks(f.x0, f.x1, 8)) ctx.fillText(fmt(v), f.x(v), f.bottom + 3);
    ctx.strokeStyle = '#888';
    ctx.strokeRect(f.left + 0.5, f.top + 0.5, f.right - f.left, f.bottom - f.top);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    ctx.font = 'bold 11px sans-serif';
    ctx.fillText(title + (xLabel ? '  [' + xLabel + ']' : ''), f.left, 3);
  }

  // Time series: curves [{t, y, color, label}], optional horizontal lines [{y, color, dash}]
  // and bands [{lo, hi, color}]. Returns the frame, for the cursor and hover.
  function drawSeries(ctx, w, h, opts) {
    ctx.clearRect(0, 0, w, h);
    const [y0, y1] = yRange(opts.curves, opts.extra);
    const f = frame(w, h, opts.t0, opts.t1, y0, y1);
    for (const b of opts.bands || []) {
      ctx.fillStyle = b.color;
      const ya = f.y(Math.min(b.hi, y1)), yb = f.y(Math.max(b.lo, y0));
      if (yb > ya) ctx.fillRect(f.left, ya, f.right - f.left, yb - ya);
    }
    drawAxes(ctx, f, opts.title, 's');
    ctx.save();
    ctx.beginPath();
    ctx.rect(f.left, f.top, f.right - f.left, f.bottom - f.top);
    ctx.clip();
    for (const l of opts.lines || []) {
      ctx.strokeStyle = l.color;
      ctx.setLineDash(l.dash || [5, 4]);
      ctx.beginPath(); ctx.moveTo(f.left, f.y(l.y)); ctx.lineTo(f.right, f.y(l.y)); ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.lineWidth = 1.25;
    for (const c of opts.curves) {
      ctx.strokeStyle = c.color;
      ctx.beginPath();
      // At most about two points a pixel: min and max of each pixel column keep the shape.
      const n = c.y.length, per = Math.max(1, Math.floor(n / ((f.right - f.left) * 2)));
      let pen = false;
      for (let i = 0; i < n; i += per) {
        let lo = Infinity, hi = -Infinity;
        for (let j = i; j < Math.min(n, i + per); j++) {
          const v = c.y[j];
          if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
        }
        if (!(lo <= hi)) { pen = false; continue; }
        const x = f.x(c.t[i]);
        if (!pen) { ctx.moveTo(x, f.y(lo)); pen = true; } else ctx.lineTo(x, f.y(lo));
        if (hi !== lo) ctx.lineTo(x, f.y(hi));
      }
      ctx.stroke();
    }
    ctx.restore();
    if (opts.curves.length === 0) {
      ctx.fillStyle = '#888';
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText(opts.empty || 'nothing recorded', (f.left + f.right) / 2, (f.top + f.bottom) / 2);
    }
    return f;
  }

  // The sweep plot: per x group the mean with +-1 standard deviation and the min-max range,
  // each ok run as a dot, broken runs as orange triangles, failed ones as red crosses at the
  // bottom. `xs` numbers, or strings (then evenly spaced categories).
  function drawSweepPlot(ctx, w, h, opts) {
    ctx.clearRect(0, 0, w, h);
    const groups = opts.groups;
    const categorical = groups.some((g) => typeof g.x !== 'number');
    const xOf = (g, i) => (categorical ? i : g.x);
    const xsv = groups.map(xOf);
    let x0 = Math.min(...xsv), x1 = Math.max(...xsv);
    if (!(x0 < x1)) { x0 -= 1; x1 += 1; }
    const padX = (x1 - x0) * 0.06;
    const ys = [];
    for (const g of groups) ys.push(...g.values);
    const [y0, y1] = yRange([{y: ys}], []);
    const f = frame(w, h, x0 - padX, x1 + padX, y0, y1);
    drawAxes(ctx, f, opts.title, opts.xLabel);
    if (categorical) {
      ctx.fillStyle = '#333'; ctx.textAlign = 'center'; ctx.font = '11px sans-serif';
      groups.forEach((g, i) => ctx.fillText(String(g.x), f.x(i), f.bottom + 3));
    }
    groups.forEach((g, i) => {
      const x = f.x(xOf(g, i));
      if (g.n > 0) {
        ctx.strokeStyle = '#1f77b4'; ctx.lineWidth = 1;
        ctx.globalAlpha = 0.35;
        ctx.beginPath(); ctx.moveTo(x, f.y(g.min)); ctx.lineTo(x, f.y(g.max)); ctx.stroke();
        ctx.globalAlpha = 1; ctx.lineWidth = 3;
        ctx.beginPath(); ctx.moveTo(x, f.y(g.mean - g.std)); ctx.lineTo(x, f.y(g.mean + g.std)); ctx.stroke();
        ctx.fillStyle = '#1f77b4';
        ctx.beginPath(); ctx.arc(x, f.y(g.mean), 4, 0, 2 * Math.PI); ctx.fill();
        ctx.fillStyle = 'rgba(60,60,60,0.5)';
        for (const v of g.values) ctx.fillRect(x + 6, f.y(v) - 1, 3, 3);
      }
      for (let k = 0; k < g.broken; k++) {
        const yb = f.bottom - 6 - k * 7;
        ctx.fillStyle = '#e69500';
        ctx.beginPath(); ctx.moveTo(x - 4 - 8, yb + 3); ctx.lineTo(x - 8, yb - 4); ctx.lineTo(x + 4 - 8, yb + 3); ctx.fill();
      }
      for (let k = 0; k < g.failed; k++) {
        const yb = f.bottom - 6 - k * 7;
        ctx.strokeStyle = '#d62728'; ctx.lineWidth = 1.5;
        ctx.beginPath(); ctx.moveTo(x + 9, yb - 3); ctx.lineTo(x + 15, yb + 3);
        ctx.moveTo(x + 15, yb - 3); ctx.lineTo(x + 9, yb + 3); ctx.stroke();
      }
    });
    return f;
  }

  FV.niceTicks = niceTicks;
  FV.fmt = fmt;
  FV.yRange = yRange;
  FV.drawSeries = drawSeries;
  FV.drawSweepPlot = drawSweepPlot;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
