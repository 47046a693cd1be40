// The world view of a run page at one instant: map, walls, boxes, paths, trails, laser rays,
// links, formation targets, estimate ghosts, robots, particles, contacts, waits, names and a
// scale bar, in that order (later layers on top). `scene` is what does not change while the
// page plays (the run, its robots, the camera); `state` the time, the followed robot, the layers.
(function (FV) {
  'use strict';

  const CONTACT_SECONDS = 3;

  // The map grid as an image: one pixel a cell, row 0 at the bottom (ROS convention).
  function mapImage(map) {
    const c = document.createElement('canvas');
    c.width = map.width;
    c.height = map.height;
    const ctx = c.getContext('2d');
    const img = ctx.createImageData(map.width, map.height);
    // One 32-bit write a pixel (RGBA bytes little-endian: alpha in the top byte).
    const px = new Uint32Array(img.data.buffer);
    for (let y = 0; y < map.height; y++) {
      const row = (map.height - 1 - y) * map.width, src = y * map.width;
      for (let x = 0; x < map.width; x++) {
        const v = map.cells[src + x];
        px[row + x] = 0xff000000 | (v << 16) | (v << 8) | v;
      }
    }
    ctx.putImageData(img, 0, 0);
    return c;
  }

  // The outline of robot (or box) `r` of length x width at pose p, as a closed sub-path.
  function robotOutline(ctx, cam, r, p, grow) {
    const c = Math.cos(p[2]), s = Math.sin(p[2]);
    const hl = r.length / 2 + (grow || 0), hw = r.width / 2 + (grow || 0);
    const pts = [[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]];
    pts.forEach(([a, b], i) => {
      const [sx, sy] = FV.worldToScreen(cam, p[0] + c * a - s * b, p[1] + s * a + c * b);
      if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
    });
    ctx.closePath();
  }

  function drawWorld(size, scene, state) {
    const {run, robots, byName, times, cam, mapCanvas, trailFrames, crowd, colourGroups} = scene;
    const poseOf = (r, t) => (r.truth ? FV.poseAt(r.truth, FV.frameAt(times, t)) : null);
    const robotPath = (c, r, p, grow) => robotOutline(c, cam, r, p, grow);
    const {rgb, tint} = FV;
    const ctx = size.ctx;
    ctx.fillStyle = '#f4f4f4';
    ctx.fillRect(0, 0, size.w, size.h);
    const f = FV.frameAt(times, state.t);
    if (state.follow && byName.has(state.follow)) {
      const p = poseOf(robots[byName.get(state.follow)], state.t);
      if (p) { cam.cx = p[0]; cam.cy = p[1]; }
    }
    // Map image, then walls and boxes.
    if (mapCanvas && state.layers.map) {
      const m = run.world.map;
      // The origin pose is the lower-left corner of cell (0, 0); the map turns about it by
      // its yaw (counter-clockwise in the world, so clockwise on the screen).
      const [sx, sy] = FV.worldToScreen(cam, m.origin[0], m.origin[1]);
      const w = m.width * m.resolution * cam.scale, h = m.height * m.resolution * cam.scale;
      ctx.save();
      ctx.imageSmoothingEnabled = false;
      ctx.translate(sx, sy);
      ctx.rotate(-m.origin[2]);
      ctx.drawImage(mapCanvas, 0, -h, w, h);
      ctx.restore();
    }
    ctx.fillStyle = '#555';
    ctx.strokeStyle = '#333';
    for (const b of run.world.boxes) {
      ctx.beginPath();
      robotPath(ctx, {length: b.size[0], width: b.size[1]}, [b.center[0], b.center[1], b.angle]);
      ctx.fill();
    }
    ctx.lineWidth = 3;
    for (const w of run.world.walls) {
      ctx.beginPath();
      w.points.forEach((pt, i) => {
        const [sx, sy] = FV.worldToScreen(cam, pt[0], pt[1]);
        if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
      });
      if (w.closed) ctx.closePath();
      ctx.stroke();
    }
    // Paths.
    ctx.lineWidth = 1;
    if (state.layers.paths)
      for (const r of robots) {
        if (!r.path) continue;
        ctx.strokeStyle = rgb(r.color, 0.45);
        ctx.setLineDash([4, 3]);
        ctx.beginPath();
        for (let i = 0; i < r.path.length; i += 2) {
          const [sx, sy] = FV.worldToScreen(cam, r.path[i], r.path[i + 1]);
          if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
        }
        ctx.stroke();
        ctx.setLineDash([]);
      }
    // Fading trails: age bands, each one stroke for all robots of one colour. About 20,000
    // vertices a frame in all (a crowd's trails are coarser), on frames that are multiples of
    // the step so that a trail's corners do not move while it plays.
    if (state.layers.trails) {
      const k1 = f.k;
      const bands = crowd ? 2 : 4;
      const perRobot = Math.max(2, Math.min(240, Math.floor(20000 / Math.max(1, robots.length))));
      const step = Math.max(1, Math.floor(trailFrames / perRobot));
      for (let band = 0; band < bands; band++) {
        const a = Math.max(0, k1 - Math.round(trailFrames * (bands - band) / bands));
        const b = Math.max(0, k1 - Math.round(trailFrames * (bands - 1 - band) / bands));
        if (b <= a) continue;
        ctx.lineWidth = crowd ? 1 : 2;
        for (const [color, rs] of colourGroups) {
          // An opaque tint of the colour on the background rather than alpha: a translucent
          // stroke of a thousand sub-paths costs the rasterizer several times more.
          ctx.strokeStyle = rgb(tint(color, 0.12 + (0.54 / bands) * band));
          ctx.beginPath();
          for (const r of rs) {
            let [sx, sy] = FV.worldToScreen(cam, r.truth[a * 3], r.truth[a * 3 + 1]);
            ctx.moveTo(sx, sy);
            for (let k = Math.ceil((a + 1) / step) * step; k < b; k += step) {
              [sx, sy] = FV.worldToScreen(cam, r.truth[k * 3], r.truth[k * 3 + 1]);
              ctx.lineTo(sx, sy);
            }
            [sx, sy] = FV.worldToScreen(cam, r.truth[b * 3], r.truth[b * 3 + 1]);
            ctx.lineTo(sx, sy);
          }
          ctx.stroke();
        }
      }
    }
    const poses = robots.map((r) => (r.truth ? FV.poseAt(r.truth, f) : null));
    // Laser rays of the last scan at or before t, from the truth pose at the scan's time.
    if (state.layers.laser)
      for (const r of robots) {
        const S = r.scans, L = r.laser;
        if (!S || !L || !(S.time instanceof Float64Array)) continue;
        const j = FV.lastAtOrBefore(S.time, state.t);
        if (j < 0 || state.t - S.time[j] > 1.0) continue;
        const p = poseOf(r, S.time[j]);
        if (!p) continue;
        const c = Math.cos(p[2]), s = Math.sin(p[2]);
        const ox = p[0] + c * L.mount[0] - s * L.mount[1], oy = p[1] + s * L.mount[0] + c * L.mount[1];
        const [sx0, sy0] = FV.worldToScreen(cam, ox, oy);
        const beams = S.ranges.shape[1];
        ctx.lineWidth = 1;
        // The scan as its fan (the polygon of the beams' ends, filled lightly), every beam's
        // end with a return as a dot, and about 45 of the beams as rays: 271 separate rays of up
        // to 20 m cost the rasterizer more than the rest of the view together.
        const ends = [], hits = [];
        for (let b = 0; b < beams; b++) {
          const range = S.ranges[j * beams + b];
          if (!Number.isFinite(range)) continue;
          const ang = p[2] + L.mount[2] + L.angle_min + b * L.increment;
          const [sx, sy] = FV.worldToScreen(cam, ox + range * Math.cos(ang), oy + range * Math.sin(ang));
          ends.push(sx, sy);
          if (range < L.range_max - 1e-3) hits.push(sx, sy);
        }
        if (ends.length < 4) continue;
        ctx.fillStyle = rgb(r.color, 0.07);
        ctx.beginPath();
        ctx.moveTo(sx0, sy0);
        for (let i = 0; i < ends.length; i += 2) ctx.lineTo(ends[i], ends[i + 1]);
        ctx.closePath();
        ctx.fill();
        const every = Math.max(1, Math.round(ends.length / 2 / 45));
        ctx.strokeStyle = rgb(r.color, 0.22);
        ctx.lineWidth = 1;
        ctx.beginPath();
        for (let i = 0; i < ends.length; i += 2 * every) { ctx.moveTo(sx0, sy0); ctx.lineTo(ends[i], ends[i + 1]); }
        ctx.stroke();
        ctx.fillStyle = rgb(r.color, 0.9);
        for (let i = 0; i < hits.length; i += 2) ctx.fillRect(hits[i] - 1, hits[i + 1] - 1, 2, 2);
      }
    // Leader -> follower links and formation targets.
    robots.forEach((r, i) => {
      const p = poses[i];
      if (!p) return;
      if (state.layers.links && r.leader && byName.has(r.leader)) {
        const q = poses[byName.get(r.leader)];
        if (q) {
          const [ax, ay] = FV.worldToScreen(cam, q[0], q[1]), [bx, by] = FV.worldToScreen(cam, p[0], p[1]);
          ctx.strokeStyle = 'rgba(80,80,80,0.6)'; ctx.lineWidth = 1; ctx.setLineDash([2, 3]);
          ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke(); ctx.setLineDash([]);
        }
      }
      if (state.layers.targets && r.formation_target) {
        const tx = FV.valueAt(r.formation_target, 2, 0, f), ty = FV.valueAt(r.formation_target, 2, 1, f);
        if (Number.isFinite(tx) && Number.isFinite(ty)) {
          const [sx, sy] = FV.worldToScreen(cam, tx, ty);
          ctx.strokeStyle = rgb(r.color); ctx.lineWidth = 2;
          ctx.beginPath(); ctx.moveTo(sx - 6, sy - 6); ctx.lineTo(sx + 6, sy + 6);
          ctx.moveTo(sx + 6, sy - 6); ctx.lineTo(sx - 6, sy + 6); ctx.stroke();
          ctx.beginPath(); ctx.arc(sx, sy, 8, 0, 2 * Math.PI); ctx.stroke();
        }
      }
    });
    // Estimate ghosts (outline only).
    if (state.layers.estimate)
      for (const r of robots) {
        if (!r.estimate || !r.detailed) continue;
        const e = FV.poseAt(r.estimate, f);
        ctx.strokeStyle = rgb(r.color, 0.8); ctx.lineWidth = 1.5; ctx.setLineDash([3, 2]);
        ctx.beginPath(); robotPath(ctx, r, e); ctx.stroke(); ctx.setLineDash([]);
      }
    // Robots: true size, opaque fill in the robot's colour (what the browser test samples at
    // the centre), a white heading wedge in the front half.
    const byColor = new Map();
    robots.forEach((r, i) => {
      if (!poses[i]) return;
      const key = r.color;
      if (!byColor.has(key)) byColor.set(key, []);
      byColor.get(key).push(i);
    });
    for (const [color, idx] of byColor) {
      ctx.fillStyle = rgb(color);
      ctx.beginPath();
      for (const i of idx) robotPath(ctx, robots[i], poses[i]);
      ctx.fill();
    }
    const big = cam.scale * 0.3 > 6;
    if (big) {
      ctx.fillStyle = 'rgba(255,255,255,0.9)';
      ctx.beginPath();
      robots.forEach((r, i) => {
        const p = poses[i];
        if (!p) return;
        const c = Math.cos(p[2]), s = Math.sin(p[2]);
        const tip = [p[0] + c * r.length * 0.45, p[1] + s * r.length * 0.45];
        const bl = [p[0] + c * r.length * 0.2 - s * r.width * 0.25, p[1] + s * r.length * 0.2 + c * r.width * 0.25];
        const br = [p[0] + c * r.length * 0.2 + s * r.width * 0.25, p[1] + s * r.length * 0.2 - c * r.width * 0.25];
        [tip, bl, br].forEach((q, j) => {
          const [sx, sy] = FV.worldToScreen(cam, q[0], q[1]);
          if (j === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
        });
        ctx.closePath();
      });
      ctx.fill();
    }
    // Particles (the last set at or before t) above the robots, which they mostly lie under;
    // a darker shade of the robot's colour, alpha by weight.
    if (state.layers.particles)
      for (const r of robots) {
        const P = r.particles;
        if (!P || !(P.time instanceof Float64Array)) continue;
        const j = FV.lastAtOrBefore(P.time, state.t);
        if (j < 0) continue;
        // Four weight levels, one fill each (the heaviest quarter opaque).
        const dark = r.color.map((v) => Math.round(v * 0.45));
        for (let level = 0; level < 4; level++) {
          ctx.fillStyle = rgb(dark, 0.25 + 0.75 * (level + 1) / 4);
          ctx.beginPath();
          for (let i = P.offset[j]; i < P.offset[j + 1]; i++) {
            if (Math.min(3, P.weight[i] >> 6) !== level) continue;
            const [sx, sy] = FV.worldToScreen(cam, P.pose[i * 3], P.pose[i * 3 + 1]);
            ctx.rect(Math.round(sx) - 1, Math.round(sy) - 1, 2, 2);  // whole pixels: crisp dots
          }
          ctx.fill();
        }
      }
    // Contacts (fading rings where a contact began) and safety waits (an orange outline).
    robots.forEach((r, i) => {
      const p = poses[i];
      if (!p) return;
      for (const tc of r.contacts || []) {
        if (tc > state.t || state.t - tc > CONTACT_SECONDS) continue;
        const q = poseOf(r, tc);
        const [sx, sy] = FV.worldToScreen(cam, q[0], q[1]);
        ctx.strokeStyle = 'rgba(220,0,0,' + (1 - (state.t - tc) / CONTACT_SECONDS).toFixed(2) + ')';
        ctx.lineWidth = 3;
        ctx.beginPath(); ctx.arc(sx, sy, Math.max(10, r.length * cam.scale * 0.8), 0, 2 * Math.PI); ctx.stroke();
      }
      if (r.waits && FV.inIntervals(r.waits, state.t)) {
        ctx.strokeStyle = '#ff9800'; ctx.lineWidth = 3;
        ctx.beginPath(); robotPath(ctx, r, p, 0.06); ctx.stroke();
      }
    });
    // Names above the robots, when they fit.
    if (state.layers.names && (!crowd || big)) {
      ctx.font = '12px sans-serif'; ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
      ctx.fillStyle = '#111';
      robots.forEach((r, i) => {
        const p = poses[i];
        if (!p) return;
        const [sx, sy] = FV.worldToScreen(cam, p[0], p[1]);
        const rad = 0.5 * Math.hypot(r.length, r.width) * cam.scale;
        if (sx < -50 || sy < -50 || sx > size.w + 50 || sy > size.h + 50) return;
        ctx.fillText(r.name, sx, sy - rad - 2);
      });
    }
    // Scale bar.
    // The largest 1, 2 or 5 times a power of ten that fits in 120 px.
    const most = 120 / cam.scale, p10 = Math.pow(10, Math.floor(Math.log10(most)));
    const meters = [5, 2, 1].map((m) => m * p10).find((m) => m <= most) || p10;
    ctx.fillStyle = '#222'; ctx.fillRect(12, size.h - 14, meters * cam.scale, 3);
    ctx.font = '11px sans-serif'; ctx.textAlign = 'left'; ctx.textBaseline = 'bottom';
    ctx.fillText(FV.fmt(meters) + ' m', 12, size.h - 16);
  }

  FV.mapImage = mapImage;
  FV.robotOutline = robotOutline;
  FV.drawWorld = drawWorld;
})(typeof module !== 'undefined' ? module.exports : (globalThis.FV = globalThis.FV || {}));
