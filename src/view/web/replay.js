// The run page: the world view, the timeline and the time-series panels of one run, built by
// FV.createReplay(container, run, provenance). One requestAnimationFrame loop draws when the
// time or the view changed; its frame times are the page's FPS meter.
(function (FV) {
  'use strict';

  const PALETTE = [[31, 119, 180], [214, 39, 40], [44, 160, 44], [148, 103, 189], [255, 127, 14],
    [23, 190, 207], [227, 119, 194], [140, 86, 75], [188, 189, 34], [127, 127, 127]];
  const TRAIL_SECONDS = 8;  // s of trail behind each robot (2 s for crowds)

  const {rgb, el, fitCanvas} = FV;

  function createReplay(container, run, prov, opts) {
    const times = run.time;
    const t0 = times.length ? times[0] : 0, t1 = times.length ? times[times.length - 1] : 0;
    const robots = run.robots;
    const byName = new Map(robots.map((r, i) => [r.name, i]));
    robots.forEach((r, i) => { r.color = PALETTE[i % PALETTE.length]; });
    const crowd = robots.length > 50;
    const state = {t: t0, playing: false, speed: 1, follow: '', dirty: true, hover: null,
      layers: {trails: true, estimate: true, laser: true, particles: true, paths: true, links: true,
        names: true, targets: true, map: true}};
    const frameTimes = [];  // performance.now() of the last drawn frames
    const drawMs = [];
    let lastTick = null;

    // ---- layout ----
    container.innerHTML = '';
    const world = el('canvas', {class: 'world', tabindex: '0'});
    const tooltip = el('div', {class: 'tooltip'});
    const worldBox = el('div', {class: 'world-box'}, [world, tooltip]);
    const slider = el('input', {type: 'range', min: String(t0), max: String(t1), step: 'any', value: String(t0), class: 'slider'});
    const playBtn = el('button', {class: 'play', title: 'play / pause (space)', text: 'Play'});
    const backBtn = el('button', {title: 'previous frame (\u2190)', text: '\u25c0|'});
    const fwdBtn = el('button', {title: 'next frame (\u2192)', text: '|\u25b6'});
    const speedSel = el('select', {title: 'speed (+/-)', class: 'speed'});
    for (const s of FV.SPEEDS) speedSel.appendChild(el('option', {value: String(s), text: '\u00d7' + s}));
    speedSel.value = '1';
    const timeLabel = el('span', {class: 'time'});
    const fitBtn = el('button', {title: 'fit the world in view (f)', text: 'Fit'});
    const followSel = el('select', {title: 'follow a robot', class: 'follow'});
    followSel.appendChild(el('option', {value: '', text: 'follow: none'}));
    for (const r of robots) followSel.appendChild(el('option', {value: r.name, text: 'follow: ' + r.name}));
    const fpsLabel = el('span', {class: 'fps'});
    const marks = el('canvas', {class: 'marks'});
    const controls = el('div', {class: 'controls'}, [playBtn, backBtn, fwdBtn, speedSel, timeLabel, fitBtn, followSel, fpsLabel]);
    const layerBox = el('div', {class: 'layers'});
    for (const k of Object.keys(state.layers)) {
      const cb = el('input', {type: 'checkbox'});
      cb.checked = true;
      cb.addEventListener('change', () => { state.layers[k] = cb.checked; state.dirty = true; });
      layerBox.appendChild(el('label', {}, [cb, document.createTextNode(' ' + k)]));
    }
    const timelineBox = el('div', {class: 'timeline'}, [el('div', {class: 'slider-box'}, [slider, marks]), controls, layerBox]);
    const plotDefs = [
      {key: 'formation_distance', title: 'formation distance (m), d_target dashed, band shaded'},
      {key: 'target_distance', title: 'distance to the optimal point |truth - formation_target| (m)'},
      {key: 'localization_error', title: 'localization error |estimate - truth| (m)'},
    ];
    const plots = plotDefs.map((d) => {
      const c = el('canvas', {class: 'plot'});
      const cursor = el('canvas', {class: 'plot-cursor'});
      const box = el('div', {class: 'plot-box'}, [c, cursor]);
      return Object.assign({canvas: c, cursor: cursor, box: box, frame: null}, d);
    });
    const plotsBox = el('div', {class: 'plots'}, plots.map((p) => p.box));
    const side = el('div', {class: 'side'});
    container.appendChild(el('div', {class: 'replay'}, [
      el('div', {class: 'main'}, [worldBox, timelineBox, plotsBox]), side]));
    FV.buildRunSide(side, run, prov, robots);
    const T = (FV.timings = {});
    let tm = performance.now();
    const mark = (name) => { const n = performance.now(); T[name] = n - tm; tm = n; };

    // ---- data derived once ----
    const box = FV.emptyBox();
    if (run.world.map) {
      const m = run.world.map;
      box[0] = Math.min(box[0], m.origin[0]); box[1] = Math.min(box[1], m.origin[1]);
      box[2] = Math.max(box[2], m.origin[0] + m.width * m.resolution);
      box[3] = Math.max(box[3], m.origin[1] + m.height * m.resolution);
    }
    for (const b of run.world.boxes) FV.extendBox(box, [b.center[0] - b.size[0] / 2, b.center[1] - b.size[1] / 2, b.center[0] + b.size[0] / 2, b.center[1] + b.size[1] / 2]);
    for (const w of run.world.walls) FV.extendBox(box, w.points.flat());
    for (const r of robots) {
      if (r.truth) FV.extendBox(box, r.truth, 3);
      if (r.path) FV.extendBox(box, r.path);
    }
    if (!Number.isFinite(box[0])) { box[0] = box[1] = -5; box[2] = box[3] = 5; }
    // With a map, fit what the robots used rather than the whole map.
    const useBox = FV.emptyBox();
    for (const r of robots) { if (r.truth) FV.extendBox(useBox, r.truth, 3); if (r.path) FV.extendBox(useBox, r.path); }
    const fitBox = Number.isFinite(useBox[0]) ? [useBox[0] - 1.5, useBox[1] - 1.5, useBox[2] + 1.5, useBox[3] + 1.5] : box;
    mark('layout');
    const mapCanvas = run.world.map ? FV.mapImage(run.world.map) : null;
    mark('map');
    const frameDt = times.length > 1 ? (t1 - t0) / (times.length - 1) : 0.01;
    const trailFrames = Math.max(2, Math.round((crowd ? 2 : TRAIL_SECONDS) / frameDt));

    // Robots with a trajectory by colour: one stroke or fill per colour draws them all.
    const colourGroups = new Map();
    for (const r of robots) {
      if (!r.truth) continue;
      if (!colourGroups.has(r.color)) colourGroups.set(r.color, []);
      colourGroups.get(r.color).push(r);
    }
    const cam = FV.makeCamera(800, 600);
    const scene = {run, robots, byName, times, cam, mapCanvas, trailFrames, crowd, colourGroups};
    let size = fitCanvas(world);
    cam.width = size.w; cam.height = size.h;
    FV.fit(cam, fitBox, 20);

    function poseOf(r, t) {
      if (!r.truth) return null;
      return FV.poseAt(r.truth, FV.frameAt(times, t));
    }

    // ---- the time-series panels (static curves, a cursor canvas above) ----
    function curvesFor(key) {
      const cs = [];
      for (const r of robots) if (r[key] && r.detailed) cs.push({t: times, y: r[key], color: rgb(r.color), label: r.name, robot: r});
      return cs;
    }
    // Why a panel has no curve: a file from before the series was recorded is told apart from a
    // run that has nothing to show (the page never recomputes a series the file lacks).
    function emptyNote(key) {
      if (robots.some((r) => (r.not_recorded || []).includes(key))) return key + ' not recorded in this file (an older formsim)';
      return key === 'localization_error' ? 'no robot localises (ground truth only)' : 'no followers in this run';
    }
    function drawPlots() {
      for (const p of plots) {
        const s = fitCanvas(p.canvas);
        const curves = curvesFor(p.key);
        const lines = [], bands = [], extra = [];
        if (p.key === 'formation_distance') {
          // One line and band per distinct (d_target, band): a platoon's followers share them.
          const seen = new Map();
          for (const r of robots) {
            if (!r.formation_distance || !r.detailed || !Number.isFinite(r.d_target)) continue;
            const key = r.d_target + '/' + r.band;
            seen.set(key, seen.has(key) ? null : r);
          }
          for (const [key, r] of seen) {
            const [d, band] = key.split('/').map(Number);
            // The robot's colour when it alone has these values, grey when several share them.
            const c = r ? r.color : [90, 90, 90];
            lines.push({y: d, color: rgb(c)});
            extra.push(d);
            if (Number.isFinite(band)) {
              bands.push({lo: d - band, hi: d + band, color: rgb(c, 0.12)});
              extra.push(d - band, d + band);
            }
          }
        }
        p.curves = curves;
        p.frame = FV.drawSeries(s.ctx, s.w, s.h, {t0: t0, t1: t1, curves: curves, lines: lines, bands: bands, extra: extra,
          title: p.title, empty: emptyNote(p.key)});
      }
    }
    function drawCursors() {
      for (const p of plots) {
        const s = fitCanvas(p.cursor);
        s.ctx.clearRect(0, 0, s.w, s.h);
        if (!p.frame) continue;
        const x = p.frame.x(state.t);
        s.ctx.strokeStyle = '#000'; s.ctx.lineWidth = 1;
        s.ctx.beginPath(); s.ctx.moveTo(x, p.frame.top); s.ctx.lineTo(x, p.frame.bottom); s.ctx.stroke();
        const f = FV.frameAt(times, state.t);
        for (const c of p.curves) {
          const v = FV.valueAt(c.y, 1, 0, f);
          if (!Number.isFinite(v)) continue;
          s.ctx.fillStyle = c.color;
          s.ctx.beginPath(); s.ctx.arc(x, p.frame.y(v), 3, 0, 2 * Math.PI); s.ctx.fill();
        }
      }
    }
    // Contact and wait marks under the slider.
    function drawMarks() {
      const s = fitCanvas(marks);
      s.ctx.clearRect(0, 0, s.w, s.h);
      const x = (t) => 8 + (t - t0) / (t1 - t0 || 1) * (s.w - 16);
      for (const r of robots) {
        s.ctx.fillStyle = 'rgba(255,152,0,0.6)';
        for (const [a, b] of r.waits || []) s.ctx.fillRect(x(a), 0, Math.max(1, x(b) - x(a)), s.h);
        s.ctx.fillStyle = '#d00';
        for (const tc of r.contacts || []) s.ctx.fillRect(x(tc) - 1, 0, 2, s.h);
      }
    }

    // ---- side panel: provenance, metrics, warnings ----
    // ---- hover ----
    function robotAt(sx, sy) {
      const [wx, wy] = FV.screenToWorld(cam, sx, sy);
      const f = FV.frameAt(times, state.t);
      let best = -1, bestD = Infinity;
      robots.forEach((r, i) => {
        if (!r.truth) return;
        const p = FV.poseAt(r.truth, f);
        const dx = wx - p[0], dy = wy - p[1];
        const c = Math.cos(p[2]), s = Math.sin(p[2]);
        const along = c * dx + s * dy, across = -s * dx + c * dy;
        const slack = 4 / cam.scale;
        if (Math.abs(along) <= r.length / 2 + slack && Math.abs(across) <= r.width / 2 + slack) {
          const d = Math.hypot(dx, dy);
          if (d < bestD) { bestD = d; best = i; }
        }
      });
      return best;
    }
    function robotInfo(r) {
      const f = FV.frameAt(times, state.t);
      const p = FV.poseAt(r.truth, f);
      const lines = [r.name + ' (' + (r.controller || '?') + ', ' + (r.localization || '?') + ')',
        'x ' + p[0].toFixed(3) + ' m, y ' + p[1].toFixed(3) + ' m, \u03b8 ' + (p[2] * 180 / Math.PI).toFixed(1) + '\u00b0'];
      if (r.leader) lines.push('leader ' + r.leader + (Number.isFinite(r.d_target) ? ', d_target ' + r.d_target + ' m' : ''));
      for (const k of ['formation_distance', 'target_distance', 'localization_error'])
        if (r[k]) lines.push(k.replace('_', ' ') + ' ' + FV.fmt(FV.valueAt(r[k], 1, 0, f)) + ' m');
      if (r.waits && FV.inIntervals(r.waits, state.t)) lines.push('waiting (safety rule)');
      return lines.join('\n');
    }
    function showTip(x, y, text) {
      tooltip.textContent = text;
      tooltip.style.display = 'block';
      tooltip.style.left = (x + 14) + 'px';
      tooltip.style.top = (y + 10) + 'px';
    }

    // ---- input ----
    let drag = null;
    world.addEventListener('wheel', (e) => {
      e.preventDefault();
      const r = world.getBoundingClientRect();
      FV.zoomAt(cam, e.clientX - r.left, e.clientY - r.top, Math.exp(-e.deltaY * 0.0015));
      state.dirty = true;
    }, {passive: false});
    world.addEventListener('mousedown', (e) => { drag = {x: e.clientX, y: e.clientY, moved: false}; });
    // Window listeners are kept to be removed by destroy() (a sweep page opens many replays).
    const listeners = [];
    const listen = (type, fn) => { window.addEventListener(type, fn); listeners.push([type, fn]); };
    listen('mouseup', (e) => {
      if (drag && !drag.moved) {
        const r = world.getBoundingClientRect();
        const i = robotAt(e.clientX - r.left, e.clientY - r.top);
        if (e.target === world && i >= 0) setFollow(robots[i].name);
      }
      drag = null;
    });
    listen('mousemove', (e) => {
      if (drag) {
        const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
        if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
        if (drag.moved) {
          if (state.follow) setFollow('');
          FV.pan(cam, dx, dy);
          drag.x = e.clientX; drag.y = e.clientY;
          state.dirty = true;
        }
      }
    });
    world.addEventListener('mousemove', (e) => {
      const r = world.getBoundingClientRect();
      const sx = e.clientX - r.left, sy = e.clientY - r.top;
      const i = robotAt(sx, sy);
      state.hover = i >= 0 ? {robot: i, x: sx, y: sy} : null;
      if (i >= 0) showTip(sx, sy, robotInfo(robots[i])); else tooltip.style.display = 'none';
    });
    world.addEventListener('mouseleave', () => { tooltip.style.display = 'none'; state.hover = null; });
    for (const p of plots) {
      p.cursor.addEventListener('mousemove', (e) => {
        if (!p.frame) return;
        const r = p.cursor.getBoundingClientRect();
        const t = p.frame.xInv(e.clientX - r.left);
        const f = FV.frameAt(times, t);
        const text = ['t ' + t.toFixed(2) + ' s'].concat(p.curves.map((c) => c.label + ': ' + FV.fmt(FV.valueAt(c.y, 1, 0, f)) + ' m')).join('\n');
        p.box.title = '';
        showPlotTip(p, e.clientX - r.left, e.clientY - r.top, text);
      });
      p.cursor.addEventListener('mouseleave', () => { p.tip && (p.tip.style.display = 'none'); });
      p.cursor.addEventListener('click', (e) => {
        if (!p.frame) return;
        const r = p.cursor.getBoundingClientRect();
        api.setTime(p.frame.xInv(e.clientX - r.left));
      });
    }
    function showPlotTip(p, x, y, text) {
      if (!p.tip) { p.tip = el('div', {class: 'tooltip'}); p.box.appendChild(p.tip); }
      p.tip.textContent = text; p.tip.style.display = 'block';
      p.tip.style.left = Math.min(x + 12, p.box.clientWidth - 160) + 'px'; p.tip.style.top = (y + 8) + 'px';
    }
    slider.addEventListener('input', () => { api.setTime(Number(slider.value)); });
    playBtn.addEventListener('click', () => (state.playing ? api.pause() : api.play()));
    backBtn.addEventListener('click', () => api.step(-1));
    fwdBtn.addEventListener('click', () => api.step(1));
    speedSel.addEventListener('change', () => { state.speed = Number(speedSel.value); });
    fitBtn.addEventListener('click', () => api.fit());
    followSel.addEventListener('change', () => setFollow(followSel.value));
    function setFollow(name) { state.follow = name; followSel.value = name; state.dirty = true; }
    function onKey(e) {
      if (!container.isConnected || e.target.tagName === 'INPUT' && e.target.type !== 'range' || e.target.tagName === 'SELECT') return;
      if (e.key === ' ') { e.preventDefault(); state.playing ? api.pause() : api.play(); }
      else if (e.key === 'ArrowRight') { e.preventDefault(); e.shiftKey ? api.setTime(state.t + 1) : api.step(1); }
      else if (e.key === 'ArrowLeft') { e.preventDefault(); e.shiftKey ? api.setTime(state.t - 1) : api.step(-1); }
      else if (e.key === '+' || e.key === '=') api.setSpeed(FV.nextSpeed(state.speed, 1));
      else if (e.key === '-' || e.key === '_') api.setSpeed(FV.nextSpeed(state.speed, -1));
      else if (e.key === 'f') api.fit();
    }
    listen('keydown', onKey);
    listen('resize', () => { state.resized = true; state.dirty = true; });

    // ---- the loop ----
    let raf = 0;
    function loop(now) {
      raf = requestAnimationFrame(loop);
      if (state.playing) {
        if (lastTick !== null) {
          let t = state.t + (now - lastTick) / 1000 * state.speed;
          if (t >= t1) { t = t1; state.playing = false; playBtn.textContent = 'Play'; }
          state.t = t;
          state.dirty = true;
        }
        lastTick = now;
      }
      if (!state.dirty) return;
      const start = performance.now();
      if (state.resized) {
        state.resized = false;
        size = fitCanvas(world);
        cam.width = size.w; cam.height = size.h;
        drawPlots(); drawMarks();
      }
      state.dirty = false;
      FV.drawWorld(size, scene, state);
      drawCursors();
      slider.value = String(state.t);
      timeLabel.textContent = state.t.toFixed(2) + ' / ' + t1.toFixed(2) + ' s';
      if (state.hover) showTip(state.hover.x, state.hover.y, robotInfo(robots[state.hover.robot]));
      frameTimes.push(now);
      drawMs.push(performance.now() - start);
      if (frameTimes.length > 240) { frameTimes.shift(); drawMs.shift(); }
      if (frameTimes.length % 15 === 0) fpsLabel.textContent = api.fps().toFixed(0) + ' fps';
    }

    const api = {
      kind: 'run',
      get time() { return state.t; },
      get playing() { return state.playing; },
      get speed() { return state.speed; },
      get follow() { return state.follow; },
      t0: t0, t1: t1,
      frameTimes: frameTimes,
      drawMs: drawMs,
      robots: robots.map((r) => r.name),
      setTime(t) {
        state.t = Math.max(t0, Math.min(t1, Number(t)));
        state.dirty = true;
        draw();
        return state.t;
      },
      play() {
        if (state.t >= t1) state.t = t0;
        state.playing = true; lastTick = null; playBtn.textContent = 'Pause'; state.dirty = true;
      },
      pause() { state.playing = false; playBtn.textContent = 'Play'; },
      step(dir) { api.pause(); api.setTime(FV.stepFrame(times, state.t, dir)); },
      setSpeed(s) { state.speed = s; speedSel.value = String(s); },
      fit() { setFollow(''); FV.fit(cam, fitBox, 20); state.dirty = true; },
      setFollow: setFollow,
      redraw() { state.dirty = true; },
      layers: state.layers,
      setLayer(name, on) { state.layers[name] = !!on; state.dirty = true; },
      camera: cam,
      // Where robot `name` is drawn at the current time, in CSS pixels from the world
      // canvas's top-left corner, with the truth pose there; null for an unknown robot.
      robotScreenPosition(name) {
        const r = robots[byName.get(name)];
        if (!r || !r.truth) return null;
        const p = poseOf(r, state.t);
        const [x, y] = FV.worldToScreen(cam, p[0], p[1]);
        const rect = world.getBoundingClientRect();
        return {x: x, y: y, pageX: rect.left + x, pageY: rect.top + y, pose: p};
      },
      // A world point (m) in CSS pixels on the page.
      worldToScreen(x, y) {
        const [sx, sy] = FV.worldToScreen(cam, x, y);
        const rect = world.getBoundingClientRect();
        return {x: sx, y: sy, pageX: rect.left + sx, pageY: rect.top + sy};
      },
      robotColor(name) { const r = robots[byName.get(name)]; return r ? r.color.slice() : null; },
      // Frames per second over the last second of drawn frames.
      fps() {
        const n = frameTimes.length;
        if (n < 2) return 0;
        const last = frameTimes[n - 1];
        let i = n - 1;
        while (i > 0 && last - frameTimes[i - 1] <= 1000) i--;
        return (n - 1 - i) / Math.max(1e-3, (last - frameTimes[i]) / 1000);
      },
      resetFrameTimer() { frameTimes.length = 0; drawMs.length = 0; },
      destroy() {
        cancelAnimationFrame(raf);
        for (const [type, fn] of listeners) window.removeEventListener(type, fn);
      },
    };
    function draw() {
      // Draw now (setTime is synchronous for tests); the loop draws again only if dirty.
      state.dirty = false;
      FV.drawWorld(size, scene, state); drawCursors();
      slider.value = String(state.t);
      timeLabel.textContent = state.t.toFixed(2) + ' / ' + t1.toFixed(2) + ' s';
    }
    // The panels: now, or (opts.deferPanels) when the page calls finish() in the task after it
    // is ready - they take as long as the world view and nothing waits for them.
    api.finish = () => {
      const start = performance.now();
      drawPlots();
      drawMarks();
      drawCursors();
      T.plots = performance.now() - start;
    };
    mark('setup');
    draw();
    mark('draw');
    if (!(opts && opts.deferPanels)) api.finish();
    raf = requestAnimationFrame(loop);
    return api;
  }

  FV.createReplay = createReplay;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
