// Starts the page: decodes the data block and builds the run or the sweep page. Everything the
// browser tests read is on window.formsimView; `ready` is set last, with the time it took.
(function (FV) {
  'use strict';
  if (typeof document === 'undefined') return;

  function start() {
    const app = document.getElementById('app');
    try {
      const t = performance.now();
      const raw = JSON.parse(document.getElementById('formsim-data').textContent);
      // Scans and particles are decoded right after the page is ready (they only add layers).
      const pending = [];
      const data = FV.decodeAll(raw, ['scans', 'particles'], pending);
      const decodeMs = performance.now() - t;
      const buildStart = performance.now();
      let view;
      if (data.kind === 'run') {
        document.body.classList.add('run-page');
        view = FV.createReplay(app, data.run, data.provenance, {deferPanels: true});
      } else {
        view = FV.createSweepPage(app, data);
      }
      view.data = data;
      view.decodeMs = decodeMs;
      view.buildMs = performance.now() - buildStart;
      view.startMs = t;
      // Milliseconds from the start of navigation until the page answers input.
      view.readyMs = performance.now();
      view.ready = true;
      window.formsimView = view;
      setTimeout(() => {
        const t2 = performance.now();
        FV.decodeLater(pending);
        if (view.finish) view.finish();
        view.laterMs = performance.now() - t2;
        if (view.redraw) view.redraw();
        // Milliseconds from the start of navigation until everything is drawn.
        view.completeMs = performance.now();
        view.complete = true;
      }, 0);
    } catch (e) {
      app.innerHTML = '';
      const p = document.createElement('pre');
      p.className = 'error';
      p.textContent = 'formsim view: cannot show this page: ' + e.message;
      app.appendChild(p);
      window.formsimView = {ready: false, error: String(e)};
      throw e;
    }
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
