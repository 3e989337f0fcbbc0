// occnav replay viewer: draws one recorded episode (the data in a <script type="application/json"
// class="occnav-replay-data"> inside a .replay element, or set by a replay-data.js loaded there) top-down as the snapshots do, with
// play / pause / step / scrub, and a speed and lateral-velocity plot with a cursor.
// URL hash options (for links and tests): t=SECONDS (start there, paused), play, view=X,Y,WIDTH
// (fixed window in metres), shot (only the scene canvas, no legend), rate=N.
(function () {
  'use strict';
  var errors = [];
  window.addEventListener('error', function (e) {
    errors.push(String(e.message));
    var el = document.getElementById('js-errors');
    if (el) el.textContent = errors.join('\n');
  });
  function hashOptions() {
    var o = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      if (!kv) return;
      var i = kv.indexOf('=');
      o[i < 0 ? kv : kv.slice(0, i)] = i < 0 ? true : decodeURIComponent(kv.slice(i + 1));
    });
    return o;
  }
  function rgba(c, a) { return 'rgba(' + c[0] + ',' + c[1] + ',' + c[2] + ',' + (a === undefined ? c[3] / 255 : a) + ')'; }

  function Replay(root, data, opts) {
    var self = this;
    this.root = root; this.d = data; this.opts = opts;
    this.index = 0; this.time = data.steps.length ? data.steps[0].t : 0; this.playing = false;
    this.rate = opts.rate ? parseFloat(opts.rate) : 1;
    var P = data.palette;
    this.P = P;
    this.canvas = root.querySelector('canvas.scene');
    this.plot = root.querySelector('canvas.plot');
    this.slider = root.querySelector('input.scrub');
    this.label = root.querySelector('.time');
    this.state = root.querySelector('.replay-state');
    this.slider.max = Math.max(0, data.steps.length - 1);
    if (opts.view) {
      var v = String(opts.view).split(',').map(parseFloat);
      if (v.length === 3 && v[2] > 0) this.fixedView = { cx: v[0], cy: v[1], w: v[2] };
    }
    if (opts.shot) {
      document.body.classList.add('shot');
      var w = parseInt(opts.w || this.canvas.width, 10), h = parseInt(opts.h || this.canvas.height, 10);
      this.canvas.width = w; this.canvas.height = h;
    }
    root.querySelector('.play').addEventListener('click', function () { self.toggle(); });
    root.querySelector('.back').addEventListener('click', function () { self.pause(); self.seekIndex(self.index - 1); });
    root.querySelector('.fwd').addEventListener('click', function () { self.pause(); self.seekIndex(self.index + 1); });
    var rate = root.querySelector('select.rate');
    rate.value = String(this.rate);
    rate.addEventListener('change', function () { self.rate = parseFloat(rate.value); });
    this.slider.addEventListener('input', function () { self.pause(); self.seekIndex(parseInt(self.slider.value, 10)); });
    this.plot.addEventListener('click', function (e) {
      var r = self.plot.getBoundingClientRect();
      var x = (e.clientX - r.left) * self.plot.width / r.width;
      self.pause(); self.seekTime(self.plotT0 + (x - self.plotX0) / self.plotSx);
    });
    if (opts.t !== undefined) this.seekTime(parseFloat(opts.t)); else this.seekIndex(0);
    if (opts.play) this.play();
  }
  Replay.prototype.stepAt = function (t) {
    var s = this.d.steps, lo = 0, hi = s.length - 1;
    if (!s.length) return -1;
    if (t < s[0].t) return 0;
    while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (s[mid].t <= t + 1e-6) lo = mid; else hi = mid - 1; }
    return lo;
  };
  Replay.prototype.seekTime = function (t) {
    var s = this.d.steps;
    if (!s.length) return;
    this.time = Math.max(s[0].t, Math.min(t, s[s.length - 1].t));
    this.index = this.stepAt(this.time);
    this.draw();
  };
  Replay.prototype.seekIndex = function (i) {
    var s = this.d.steps;
    if (!s.length) return;
    this.index = Math.max(0, Math.min(i, s.length - 1));
    this.time = s[this.index].t;
    this.draw();
  };
  Replay.prototype.toggle = function () { if (this.playing) this.pause(); else this.play(); };
  Replay.prototype.pause = function () {
    this.playing = false;
    this.root.querySelector('.play').textContent = '\u25b6 play';
    this.draw();
  };
  Replay.prototype.play = function () {
    var self = this, s = this.d.steps;
    if (!s.length) return;
    if (this.index >= s.length - 1) this.seekIndex(0);
    this.playing = true;
    this.root.querySelector('.play').textContent = '\u275a\u275a pause';
    // Timers rather than animation frames: they run in background tabs and under a headless
    // browser's virtual time alike; the clock is performance.now().
    var last = performance.now();
    function tick() {
      if (!self.playing) return;
      var now = performance.now(), t = self.time + self.rate * (now - last) / 1000;
      last = now;
      if (t >= s[s.length - 1].t) { self.seekTime(t); self.pause(); return; }
      self.seekTime(t);
      setTimeout(tick, 40);
    }
    setTimeout(tick, 40);
  };
  // World → canvas pixels for the current step: a fixed window, or following the robot and
  // looking ahead along the reference path (as the snapshots do).
  Replay.prototype.view = function (step) {
    var c = this.canvas, W = c.width, H = c.height, cx, cy, scale;
    if (this.fixedView) {
      cx = this.fixedView.cx; cy = this.fixedView.cy; scale = W / this.fixedView.w;
    } else {
      var ext = this.d.follow_extent, ahead = this.d.follow_ahead * ext, tan = step.tan || [Math.cos(step.p[2]), Math.sin(step.p[2])];
      cx = step.p[0] + tan[0] * ahead; cy = step.p[1] + tan[1] * ahead; scale = Math.min(W, H) / ext;
    }
    return { s: scale, x: function (x) { return (x - cx) * scale + 0.5 * W; }, y: function (y) { return 0.5 * H - (y - cy) * scale; } };
  };
  function poly(ctx, v, pts, close) {
    ctx.beginPath();
    for (var i = 0; i < pts.length; i += 2) {
      var X = v.x(pts[i]), Y = v.y(pts[i + 1]);
      if (i === 0) ctx.moveTo(X, Y); else ctx.lineTo(X, Y);
    }
    if (close) ctx.closePath();
  }
  function boxPts(cx, cy, w, h, yaw) {
    var c = Math.cos(yaw), s = Math.sin(yaw), out = [];
    [[-1, -1], [1, -1], [1, 1], [-1, 1]].forEach(function (k) {
      var dx = k[0] * w / 2, dy = k[1] * h / 2;
      out.push(cx + c * dx - s * dy, cy + s * dx + c * dy);
    });
    return out;
  }
  // One path of an obstacle's pieces (in its bounding box's frame) placed at the recorded box
  // o = [cx, cy, w, h, yaw, visible].
  function shapePath(ctx, v, pieces, o) {
    var c = Math.cos(o[4]), s = Math.sin(o[4]);
    function wx(x, y) { return o[0] + c * x - s * y; }
    function wy(x, y) { return o[1] + s * x + c * y; }
    ctx.beginPath();
    pieces.forEach(function (pc) {
      if (pc.r !== undefined) {
        var X = v.x(wx(pc.c[0], pc.c[1])), Y = v.y(wy(pc.c[0], pc.c[1]));
        ctx.moveTo(X + pc.r * v.s, Y); ctx.arc(X, Y, pc.r * v.s, 0, 2 * Math.PI); ctx.closePath();
        return;
      }
      for (var k = 0; k < pc.p.length; k += 2) {
        var PX = v.x(wx(pc.p[k], pc.p[k + 1])), PY = v.y(wy(pc.p[k], pc.p[k + 1]));
        if (k === 0) ctx.moveTo(PX, PY); else ctx.lineTo(PX, PY);
      }
      ctx.closePath();
    });
  }
  Replay.prototype.draw = function () {
    var d = this.d, P = this.P, step = d.steps[this.index];
    var c = this.canvas, ctx = c.getContext('2d'), W = c.width, H = c.height;
    ctx.fillStyle = rgba(P.background); ctx.fillRect(0, 0, W, H);
    if (!step) return;
    var v = this.view(step), lw = Math.max(1, 1.8 * Math.min(W, H) / 900);
    // Grid, 1 m (coarser when small).
    var pitch = 1; while (pitch * v.s < 24) pitch *= (pitch === 1 ? 2 : 2.5);
    ctx.fillStyle = 'rgb(238,238,238)';
    var k;
    var wx0 = step.p[0] - W / v.s, wx1 = step.p[0] + W / v.s, wy0 = step.p[1] - H / v.s, wy1 = step.p[1] + H / v.s;
    if (this.fixedView) { wx0 = this.fixedView.cx - this.fixedView.w; wx1 = this.fixedView.cx + this.fixedView.w; wy0 = this.fixedView.cy - this.fixedView.w; wy1 = this.fixedView.cy + this.fixedView.w; }
    for (k = Math.ceil(wx0 / pitch) * pitch; k <= wx1; k += pitch) ctx.fillRect(v.x(k) - 0.5, 0, 1, H);
    for (k = Math.ceil(wy0 / pitch) * pitch; k <= wy1; k += pitch) ctx.fillRect(0, v.y(k) - 0.5, W, 1);
    // Reference path.
    ctx.lineJoin = 'round'; ctx.lineCap = 'round';
    ctx.strokeStyle = 'rgb(200,200,200)'; ctx.lineWidth = Math.max(1, 0.8 * lw);
    poly(ctx, v, d.scene.reference_path, false); ctx.stroke();
    // Occluded regions: the annular sector behind each occluder.
    ctx.fillStyle = rgba(P.occluded);
    (step.oc || []).forEach(function (r) {
      var ax = r[0], ay = r[1], lo = r[2], hi = r[3], range = r[4] > 0 ? r[4] : d.scene.sensor_range;
      var span = hi - lo; span = Math.atan2(Math.sin(span), Math.cos(span));
      if (span < 0) { lo = hi; span = -span; }
      var dist = Math.hypot(r[5] - ax, r[6] - ay), near = Math.sqrt(Math.max(dist * dist - r[7] * r[7], 0));
      if (range <= near || span <= 0) return;
      var pts = [ax + Math.cos(lo) * near, ay + Math.sin(lo) * near], n = Math.max(2, Math.ceil(span / 0.03));
      for (var i = 0; i <= n; i++) pts.push(ax + Math.cos(lo + span * i / n) * range, ay + Math.sin(lo + span * i / n) * range);
      pts.push(ax + Math.cos(lo + span) * near, ay + Math.sin(lo + span) * near);
      poly(ctx, v, pts, true); ctx.fill();
    });
    // Risk regions in their branch's colour.
    (step.rr || []).forEach(function (r) {
      var col = P.branches[((r[0] % 8) + 8) % 8];
      ctx.beginPath(); ctx.arc(v.x(r[1]), v.y(r[2]), r[3] * v.s, 0, 2 * Math.PI);
      ctx.fillStyle = rgba(col, 34 / 255); ctx.fill();
      ctx.strokeStyle = rgba(col, 170 / 255); ctx.lineWidth = Math.max(1, 0.6 * lw); ctx.stroke();
    });
    // Obstacles: hidden first, then visible on top; each as its shape, placed by its recorded box.
    var shapes = d.scene.shapes || [];
    [0, 1].forEach(function (pass) {
      step.o.forEach(function (o, i) {
        if (o[5] !== pass) return;
        ctx.fillStyle = rgba(pass ? P.visible_obstacle : P.hidden_obstacle);
        ctx.strokeStyle = pass ? 'rgb(45,45,45)' : 'rgb(160,160,160)'; ctx.lineWidth = Math.max(1, 0.6 * lw);
        var sh = shapes[i];
        if (!sh) {
          poly(ctx, v, boxPts(o[0], o[1], o[2], o[3], o[4]), true); ctx.fill(); ctx.stroke();
          return;
        }
        shapePath(ctx, v, sh.pieces, o);
        // A wall's segments overlap at the joints: outline first, fill over it (one band).
        if (sh.kind === 'wall') { ctx.stroke(); ctx.fill(); } else { ctx.fill(); ctx.stroke(); }
      });
    });
    // Goal.
    var g = d.scene.goal, gr = Math.max(d.scene.goal_tolerance * v.s, 4);
    ctx.strokeStyle = 'rgb(40,40,40)'; ctx.lineWidth = Math.max(1, 0.7 * lw);
    ctx.beginPath(); ctx.arc(v.x(g[0]), v.y(g[1]), gr, 0, 2 * Math.PI); ctx.stroke();
    // Driven path up to now (trace rows), guidance path dashed.
    var tr = d.trace, driven = [];
    for (var i = 0; i < tr.t.length && tr.t[i] <= step.t + 1e-6; i++) driven.push(tr.x[i], tr.y[i]);
    driven.push(step.p[0], step.p[1]);
    ctx.strokeStyle = rgba(P.driven); ctx.lineWidth = 1.1 * lw; poly(ctx, v, driven, false); ctx.stroke();
    if (step.gp && step.gp.length >= 4) {
      ctx.setLineDash([6 * lw / 1.8 + 3, 4 * lw / 1.8 + 2]);
      ctx.strokeStyle = rgba(P.guidance); ctx.lineWidth = 1.1 * lw; poly(ctx, v, step.gp, false); ctx.stroke();
      ctx.setLineDash([]);
    }
    // Every branch, then the consensus segment (green) of the executed branch.
    (step.b || []).forEach(function (b, bi) {
      ctx.strokeStyle = rgba(P.branches[bi % 8]); ctx.lineWidth = 1.3 * lw; poly(ctx, v, b, false); ctx.stroke();
    });
    if (step.nc > 0 && step.b && step.b.length) {
      var eb = step.b[Math.max(0, Math.min(step.eb, step.b.length - 1))];
      ctx.strokeStyle = rgba(P.consensus); ctx.lineWidth = 1.9 * lw;
      poly(ctx, v, eb.slice(0, 2 * (step.nc + 1)), false); ctx.stroke();
    }
    if (step.gt && step.gp && step.gp.length) {
      ctx.strokeStyle = rgba(P.guidance); ctx.lineWidth = Math.max(1, 0.8 * lw);
      ctx.beginPath(); ctx.arc(v.x(step.gt[0]), v.y(step.gt[1]), 3.5 * lw / 1.8 + 2, 0, 2 * Math.PI); ctx.stroke();
    }
    // The robot: body, wheels (front steered), velocity arrow.
    var R = d.scene.robot, p = step.p;
    poly(ctx, v, boxPts(p[0], p[1], R.length, R.width, p[2]), true);
    ctx.fillStyle = rgba(P.robot); ctx.fill();
    ctx.strokeStyle = rgba(P.robot_edge); ctx.lineWidth = Math.max(1, 0.6 * lw); ctx.stroke();
    var wl = Math.min(0.22 * R.length, 0.45 * R.wheelbase), ww = 0.22 * R.width;
    [0, 1].forEach(function (axle) {
      var ax = (axle ? 0.5 : -0.5) * R.wheelbase, yaw = p[2] + (axle ? step.st : 0);
      [-1, 1].forEach(function (side) {
        var ly = side * (0.5 * R.width - 0.15 * ww);
        var wx = p[0] + Math.cos(p[2]) * ax - Math.sin(p[2]) * ly, wy = p[1] + Math.sin(p[2]) * ax + Math.cos(p[2]) * ly;
        poly(ctx, v, boxPts(wx, wy, wl, ww, yaw), true); ctx.fillStyle = rgba(P.wheel); ctx.fill();
      });
    });
    if (Math.hypot(step.vel[0], step.vel[1]) > 0.05) {
      var X0 = v.x(p[0]), Y0 = v.y(p[1]), X1 = v.x(p[0] + step.vel[0]), Y1 = v.y(p[1] + step.vel[1]);
      var ang = Math.atan2(Y1 - Y0, X1 - X0), head = 10 * lw / 1.8 + 4;
      ctx.strokeStyle = ctx.fillStyle = rgba(P.driven); ctx.lineWidth = 1.2 * lw;
      ctx.beginPath(); ctx.moveTo(X0, Y0); ctx.lineTo(X1 - Math.cos(ang) * head * 0.8, Y1 - Math.sin(ang) * head * 0.8); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(X1, Y1);
      ctx.lineTo(X1 - Math.cos(ang - 0.4) * head, Y1 - Math.sin(ang - 0.4) * head);
      ctx.lineTo(X1 - Math.cos(ang + 0.4) * head, Y1 - Math.sin(ang + 0.4) * head); ctx.closePath(); ctx.fill();
    }
    if (!this.opts.shot) {
      ctx.font = Math.round(Math.max(11, 17 * Math.min(W, H) / 900)) + 'px sans-serif';
      var txt = 't = ' + step.t.toFixed(1) + ' s';
      ctx.fillStyle = 'rgba(255,255,255,0.88)'; ctx.fillRect(6, 6, ctx.measureText(txt).width + 14, 26);
      ctx.fillStyle = 'rgb(20,20,20)'; ctx.fillText(txt, 13, 24);
    }
    this.drawPlot();
    this.slider.value = String(this.index);
    var ev = '';
    d.events.forEach(function (e) { if (e.t <= step.t + 1e-6) ev = e.kind + (e.name ? ' ' + e.name : '') + ' at ' + e.t.toFixed(2) + ' s'; });
    this.label.textContent = 't = ' + this.time.toFixed(2) + ' s  \u00b7  step ' + (this.index + 1) + '/' + d.steps.length +
      '  \u00b7  v ' + step.v.toFixed(2) + ' m/s  \u00b7  ' + step.status + (ev ? '  \u00b7  last event: ' + ev : '');
    if (this.state) this.state.textContent = JSON.stringify({ t: +this.time.toFixed(3), index: this.index, playing: this.playing,
      robot_px: [+v.x(p[0]).toFixed(1), +v.y(p[1]).toFixed(1)], errors: errors.length });
  };
  // Speed and lateral velocity against time, events as dashed lines, the cursor at the current time.
  Replay.prototype.drawPlot = function () {
    var c = this.plot, ctx = c.getContext('2d'), W = c.width, H = c.height, tr = this.d.trace, P = this.P;
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, W, H);
    if (!tr.t.length) return;
    var t0 = tr.t[0], t1 = Math.max(tr.t[tr.t.length - 1], t0 + 1e-3), lo = 0, hi = 0.5;
    tr.v.concat(tr.v_lat).forEach(function (y) { if (isFinite(y)) { lo = Math.min(lo, y); hi = Math.max(hi, y); } });
    var pad = 0.08 * (hi - lo); lo -= pad; hi += pad;
    var X0 = 46, X1 = W - 10, Y0 = 10, Y1 = H - 24;
    var sx = (X1 - X0) / (t1 - t0), sy = (Y1 - Y0) / (hi - lo);
    this.plotT0 = t0; this.plotX0 = X0; this.plotSx = sx;
    function X(t) { return X0 + (t - t0) * sx; } function Y(y) { return Y1 - (y - lo) * sy; }
    ctx.strokeStyle = '#ddd'; ctx.lineWidth = 1; ctx.fillStyle = '#444'; ctx.font = '11px sans-serif';
    var step = Math.pow(10, Math.floor(Math.log10((hi - lo) / 5)));
    [1, 2, 5, 10].some(function (m) { if ((hi - lo) / (m * step) <= 5) { step *= m; return true; } return false; });
    for (var y = Math.ceil(lo / step) * step; y <= hi; y += step) {
      ctx.beginPath(); ctx.moveTo(X0, Y(y)); ctx.lineTo(X1, Y(y)); ctx.stroke(); ctx.fillText(y.toFixed(step < 1 ? 1 : 0), 4, Y(y) + 4);
    }
    var ts = t1 - t0 > 30 ? 10 : t1 - t0 > 8 ? 2 : 1;
    for (var t = Math.ceil(t0 / ts) * ts; t <= t1; t += ts) ctx.fillText(t + ' s', X(t) - 8, H - 8);
    ctx.strokeStyle = '#999'; ctx.setLineDash([4, 3]);
    this.d.events.forEach(function (e) { if (e.kind !== 'closest_approach') { ctx.beginPath(); ctx.moveTo(X(e.t), Y0); ctx.lineTo(X(e.t), Y1); ctx.stroke(); } });
    ctx.setLineDash([]);
    [['v', P.branches[0], 'speed (m/s)'], ['v_lat', P.branches[1], 'lateral velocity (m/s)']].forEach(function (s, si) {
      ctx.strokeStyle = rgba(s[1]); ctx.lineWidth = 1.8; ctx.beginPath();
      for (var i = 0; i < tr.t.length; i++) { if (i === 0) ctx.moveTo(X(tr.t[i]), Y(tr[s[0]][i])); else ctx.lineTo(X(tr.t[i]), Y(tr[s[0]][i])); }
      ctx.stroke(); ctx.fillStyle = rgba(s[1]); ctx.fillText(s[2], X0 + 8 + si * 120, Y0 + 12);
    });
    ctx.strokeStyle = 'rgb(20,20,20)'; ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(X(this.time), Y0); ctx.lineTo(X(this.time), Y1); ctx.stroke();
  };

  function start() {
    var opts = hashOptions();
    var all = [];
    document.querySelectorAll('.replay').forEach(function (root) {
      // The data inline (a JSON script element) or loaded beside the page (replay-data.js sets
      // occnavReplayData on the script element that loaded it).
      var src = root.querySelector('script.occnav-replay-data');
      var data = src ? JSON.parse(src.textContent) : null;
      if (!data) root.querySelectorAll('script[src]').forEach(function (s) { if (s.occnavReplayData) data = s.occnavReplayData; });
      if (!data) return;
      all.push(new Replay(root, data, all.length === 0 ? opts : {}));
    });
    window.occnavReplays = all;
    window.addEventListener('hashchange', function () {
      var o = hashOptions();
      if (all.length && o.t !== undefined) { all[0].pause(); all[0].seekTime(parseFloat(o.t)); all[0].root.scrollIntoView(); }
    });
    document.documentElement.setAttribute('data-ready', '1');
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start); else start();
})();
