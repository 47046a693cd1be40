// Small DOM and canvas helpers shared by the run and sweep pages.
(function (FV) {
  'use strict';

  function rgb(c, a) {
    return a === undefined ? 'rgb(' + c.join(',') + ')' : 'rgba(' + c.join(',') + ',' + a + ')';
  }

  // `c` blended by `a` over the world view's background (#f4f4f4).
  function tint(c, a) {
    return c.map((v) => Math.round(244 + (v - 244) * a));
  }

  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    for (const k of Object.keys(attrs || {})) {
      if (k === 'text') e.textContent = attrs[k];
      else if (k === 'class') e.className = attrs[k];
      else e.setAttribute(k, attrs[k]);
    }
    for (const c of children || []) e.appendChild(c);
    return e;
  }

  // A canvas sized to its box in CSS pixels, drawn at the device's pixel ratio.
  function fitCanvas(canvas) {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return {ctx: ctx, w: w, h: h};
  }

  FV.rgb = rgb;
  FV.tint = tint;
  FV.el = el;
  FV.fitCanvas = fitCanvas;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
