/* dynopt report page.
 *
 * Renders the JSON in <script id="dynopt-data"> (tasks/report/report_data.hpp describes it):
 * a run (summary, metrics, animated skeleton, time plots) or a sweep (metrics against the
 * first axis, one line per combination of the other axes, minima marked, links to the points'
 * reports). Charts use uPlot (MIT, inlined by tasks/report/report_html.cpp); without it the
 * page still shows the summary and the animation. No network access: everything is inline.
 *
 * For tests, window.dynoptReport exposes {data, plots: [{id, uplot}], anim, ready}.
 */
(function () {
  'use strict';

  const data = JSON.parse(document.getElementById('dynopt-data').textContent);
  const app = document.getElementById('app');
  const hasCharts = typeof window.uPlot === 'function';
  const api = (window.dynoptReport = { data: data, plots: [], anim: null, ready: false });

  // ---- helpers ---------------------------------------------------------------------------
  function el(tag, cls, text) {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined && text !== null) e.textContent = text;
    return e;
  }
  function add(parent, tag, cls, text) {
    const e = el(tag, cls, text);
    parent.appendChild(e);
    return e;
  }
  /** At most 4 significant digits; exponent form for very large or small magnitudes. */
  function fmt(v) {
    if (v === null || v === undefined) return '–';
    if (typeof v === 'boolean') return v ? 'yes' : 'no';
    if (typeof v !== 'number') return String(v);
    if (!isFinite(v)) return String(v);
    if (Number.isInteger(v) && Math.abs(v) < 1e6) return String(v);
    const a = Math.abs(v);
    if (a !== 0 && (a >= 1e5 || a < 1e-3)) return v.toExponential(3).replace(/\.?0+e/, 'e');
    return String(Number(v.toPrecision(4)));
  }
  function kvTable(parent, rows) {
    const t = add(parent, 'table', 'kv');
    for (const [k, v, unit] of rows) {
      const tr = add(t, 'tr');
      add(tr, 'td', 'k', k);
      add(tr, 'td', 'v', fmt(v) + (unit ? ' ' + unit : ''));
    }
    return t;
  }
  function card(parent, title, rows) {
    const c = add(parent, 'div', 'card');
    add(c, 'h3', null, title);
    kvTable(c, rows);
    return c;
  }
  function flatten(obj, prefix, out) {
    for (const [k, v] of Object.entries(obj)) {
      const key = prefix ? prefix + '.' + k : k;
      if (v !== null && typeof v === 'object' && !Array.isArray(v)) flatten(v, key, out);
      else out.push([key, Array.isArray(v) ? v.map(fmt).join(', ') : v]);
    }
    return out;
  }
  const TAB10 = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2',
    '#7f7f7f', '#bcbd22', '#17becf'];
  function colour(i, n) {
    if (n <= TAB10.length) return TAB10[i % TAB10.length];
    const h = Math.round((360 * i) / n);
    return 'hsl(' + h + ',65%,' + (i % 2 ? 38 : 50) + '%)';
  }
  /** Blue (0) -> purple -> red (1): muscle activation. */
  function activationColour(a) {
    a = Math.max(0, Math.min(1, a || 0));
    const stops = [[60, 90, 200], [150, 60, 160], [220, 40, 40]];
    const s = a * 2, i = Math.min(1, Math.floor(s)), f = s - i;
    const c = stops[i].map((x, k) => Math.round(x + f * (stops[i + 1][k] - x)));
    return 'rgb(' + c.join(',') + ')';
  }
  /** Viridis-like map for the heat map. */
  function heatColour(v) {
    v = Math.max(0, Math.min(1, v || 0));
    const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
    const s = v * 4, i = Math.min(3, Math.floor(s)), f = s - i;
    const c = stops[i].map((x, k) => Math.round(x + f * (stops[i + 1][k] - x)));
    return 'rgb(' + c.join(',') + ')';
  }
  function header(title, sub) {
    const h = el('header');
    add(h, 'h1', null, title);
    add(h, 'div', 'sub', sub);
    document.body.insertBefore(h, app);
  }
  function chartsMissingBanner(parent) {
    if (hasCharts) return;
    add(parent, 'div', 'banner',
      'Charts are missing from this report: ' + (data.charts_missing ||
        'the charting library (uPlot) was not found when it was written') +
      '. The summary and the animation work without it.');
  }
  /** uPlot axis size that fits the longest tick label (so the axis label never overlaps). */
  function axisSize(self, values, axisIdx, cycleNum) {
    const axis = self.axes[axisIdx];
    if (cycleNum > 1) return axis._size;
    let size = axis.ticks.size + axis.gap;
    const longest = (values || []).reduce((a, v) => (String(v).length > a.length ? String(v) : a), '');
    if (longest !== '') {
      self.ctx.font = axis.font[0];
      size += self.ctx.measureText(longest).width / devicePixelRatio;
    }
    return Math.ceil(size);
  }
  /** Tick labels with at most 4 significant digits, no repeats from rounding. */
  function ticks(u, splits) {
    return splits.map((v) => (v === null ? '' : Math.abs(v) < 1e-12 ? '0' : fmt(Number(v.toPrecision(4)))));
  }
  function plotWidth(div) {
    return Math.max(320, Math.floor((div.clientWidth || 560) - 10));
  }

  // ---- run report ---------------------------------------------------------------------
  function renderRun() {
    const s = data.summary || {};
    document.title = 'dynopt report: ' + data.title;
    header('dynopt report: ' + data.title,
      (data.plant || '') + ', ' + (data.transcription || '') + ' · ' + (data.folder || '') +
      ' · dynopt ' + (data.dynopt_version || ''));
    chartsMissingBanner(app);

    const sec = add(app, 'section');
    add(sec, 'h2', null, 'Summary');
    const badge = add(sec, 'div');
    const b = add(badge, 'span', 'badge ' + (s.converged ? 'ok' : 'bad'), s.status || 'unknown');
    b.id = 'status';
    add(badge, 'span', 'muted', ' ' + (s.ipopt_status_name || ''));
    const cards = add(sec, 'div', 'cards');
    const t = s.time || {};
    const p = s.problem || {};
    card(cards, 'Solution', [['objective', s.objective], ['max constraint violation',
      s.max_constraint_violation], ['iterations', s.iterations], ['final time', s.final_time_s, 's']]);
    card(cards, 'Cost terms', Object.entries(s.cost_terms || {}));
    card(cards, 'Time', [['total (setup + solve)', s.wall_seconds, 's'], ['setup', t.setup_s, 's'],
      ['solve', t.solve_wall_s, 's'], ['NLP evaluations', t.nlp_evaluation_s, 's'],
      ['inside Ipopt', t.ipopt_internal_s, 's']]);
    card(cards, 'Problem size', [['variables', p.variables], ['constraints', p.constraints],
      ['Jacobian non-zeros', p.jacobian_nonzeros], ['Hessian non-zeros', p.hessian_nonzeros],
      ['Hessian', p.hessian]]);
    if (data.mass_kg) card(cards, 'Model', [['mass', data.mass_kg, 'kg'],
      ['body weight', data.body_weight_N, 'N']]);

    const metrics = data.metrics || {};
    if (Object.keys(metrics).length) {
      const ms = add(app, 'section');
      add(ms, 'h2', null, 'Task metrics');
      for (const [file, m] of Object.entries(metrics)) {
        const d = add(ms, 'details');
        d.open = true;
        add(d, 'summary', null, file);
        const box = add(d, 'div', 'kvgrid');
        for (const [k, v] of flatten(m, '', [])) {
          const item = add(box, 'div', 'kvitem');
          add(item, 'span', 'k', k);
          add(item, 'span', 'v', fmt(v));
        }
      }
    }
    if (data.skeleton) renderAnimation(add(app, 'section'));
    renderPlots(add(app, 'section'));
  }

  // ---- animation ------------------------------------------------------------------------
  function renderAnimation(sec) {
    const sk = data.skeleton;
    const time = data.time;
    const n = time.length, np = sk.point_body.length;
    add(sec, 'h2', null, 'Animation');
    const controls = add(sec, 'div', 'controls');
    const playBtn = add(controls, 'button', null, 'Play');
    playBtn.id = 'play';
    const scrub = add(controls, 'input');
    scrub.type = 'range';
    scrub.min = 0;
    scrub.max = 1000;
    scrub.value = 0;
    scrub.id = 'scrubber';
    const tLabel = add(controls, 'span', 't', '');
    add(controls, 'label', null, 'speed ');
    const speedSel = add(controls, 'select');
    speedSel.id = 'speed';
    const t0 = time[0], tf = time[n - 1], dur = Math.max(tf - t0, 1e-9);
    const speeds = [0.05, 0.1, 0.25, 0.5, 1, 2];
    let defSpeed = speeds[0];
    for (const v of speeds) if (dur / v >= 2) defSpeed = v;  // the loop lasts >= 2 s
    for (const v of speeds) {
      const o = add(speedSel, 'option', null, v + '×');
      o.value = v;
      if (v === defSpeed) o.selected = true;
    }
    const followBox = add(controls, 'label');
    const followChk = add(followBox, 'input');
    followChk.type = 'checkbox';
    followChk.id = 'follow';
    followBox.appendChild(document.createTextNode(' follow'));
    const muscleBox = add(controls, 'label');
    const muscleChk = add(muscleBox, 'input');
    muscleChk.type = 'checkbox';
    muscleChk.checked = true;
    muscleBox.appendChild(document.createTextNode(' muscles'));
    const legend = add(controls, 'span', 'muted');
    legend.appendChild(document.createTextNode('activation 0 '));
    add(legend, 'span', 'colourbar');
    legend.appendChild(document.createTextNode(' 1'));

    const wrap = add(sec, 'div', 'anim');
    const views = [
      { name: 'sagittal', yaw: 0, pitch: 0, caption: 'sagittal view (x forward, y up)' },
      { name: 'frontal', yaw: -Math.PI / 2, pitch: 0, caption: 'frontal view (from the front)' },
    ];
    for (const v of views) {
      const box = add(wrap, 'div', 'view');
      v.canvas = add(box, 'canvas');
      v.canvas.width = 520;
      v.canvas.height = 440;
      v.canvas.id = 'view-' + v.name;
      v.home = [v.yaw, v.pitch];
      add(box, 'div', 'cap', v.caption + ' · drag to orbit, double-click to reset');
      attachOrbit(v);
    }
    add(sec, 'div', 'muted', 'Segments join joint centres; dots: contact spheres (feet), ' +
      'markers; arrows: ground reaction force per foot (length 1 BW = 40 % of the model ' +
      'height), starting at its centre of pressure; muscle paths coloured by activation.');

    // world extent of all frames (for the fit and the force arrows)
    let ymin = Infinity, ymax = -Infinity;
    for (const f of sk.frames) for (let i = 0; i < np; ++i) {
      ymin = Math.min(ymin, f[3 * i + 1]);
      ymax = Math.max(ymax, f[3 * i + 1]);
    }
    const height = Math.max(ymax - ymin, 1e-3);
    const bw = data.body_weight_N || 1;
    const arrowScale = (0.4 * height) / bw;  // m per N
    const bodyPoints = sk.bodies.map(() => []);
    sk.point_body.forEach((b, i) => { if (b >= 0) bodyPoints[b].push(i); });

    const anim = (api.anim = {
      t: t0, playing: false, speed: defSpeed, t0: t0, tf: tf, views: views,
      setTime: function (t) { anim.t = Math.max(t0, Math.min(tf, t)); update(); },
      play: function () { anim.playing = true; playBtn.textContent = 'Pause'; last = null; },
      pause: function () { anim.playing = false; playBtn.textContent = 'Play'; },
      listeners: [],
    });
    playBtn.onclick = () => (anim.playing ? anim.pause() : anim.play());
    scrub.oninput = () => { anim.setTime(t0 + (scrub.value / 1000) * dur); };
    speedSel.onchange = () => { anim.speed = Number(speedSel.value); };
    muscleChk.onchange = () => update();

    function frameAt(t) {
      let lo = 0, hi = n - 1;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (time[mid] <= t) lo = mid; else hi = mid;
      }
      const f = time[hi] > time[lo] ? (t - time[lo]) / (time[hi] - time[lo]) : 0;
      return [lo, hi, Math.max(0, Math.min(1, f))];
    }
    function lerp(a, b, f) { return a + f * (b - a); }
    function pointsAt(t) {
      const [a, b, f] = frameAt(t);
      const A = sk.frames[a], B = sk.frames[b], P = new Float64Array(3 * np);
      for (let i = 0; i < 3 * np; ++i) P[i] = lerp(A[i], B[i], f);
      return { P: P, a: a, b: b, f: f };
    }
    function projector(v) {
      const cy = Math.cos(v.yaw), sy = Math.sin(v.yaw), cp = Math.cos(v.pitch), sp = Math.sin(v.pitch);
      return function (x, y, z) {
        const x1 = x * cy + z * sy, z1 = -x * sy + z * cy;
        return [x1, y * cp - z1 * sp];
      };
    }
    function fit(v) {
      const pr = projector(v);
      let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
      const stride = Math.max(1, Math.floor(n / 50));
      for (let k = 0; k < n; k += stride) {
        const f = sk.frames[k];
        for (let i = 0; i < np; ++i) {
          const [X, Y] = pr(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
          x0 = Math.min(x0, X); x1 = Math.max(x1, X); y0 = Math.min(y0, Y); y1 = Math.max(y1, Y);
        }
      }
      const W = v.canvas.width, H = v.canvas.height, m = 30;
      const w = Math.max(x1 - x0, 1e-3), h = Math.max(y1 - y0, 1e-3);
      // following the mass centre: the scale of the widest single frame
      let wf = 1e-3;
      for (let k = 0; k < n; k += stride) {
        const f = sk.frames[k];
        let a = Infinity, b = -Infinity;
        for (let i = 0; i < np; ++i) {
          const X = pr(f[3 * i], f[3 * i + 1], f[3 * i + 2])[0];
          a = Math.min(a, X); b = Math.max(b, X);
        }
        wf = Math.max(wf, 1.4 * (b - a));
      }
      v.scale = Math.min((W - 2 * m) / w, (H - 2 * m) / h);
      v.followScale = Math.min((W - 2 * m) / wf, (H - 2 * m) / h);
      v.wide = w > 2 * wf;  // travels more than a body width: follow by default
      v.cx0 = (x0 + x1) / 2;
      v.cy = (y0 + y1) / 2;
      v.pr = pr;
    }
    function hull(pts) {
      pts.sort((p, q) => p[0] - q[0] || p[1] - q[1]);
      const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
      const lower = [], upper = [];
      for (const p of pts) {
        while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], p) <= 0) lower.pop();
        lower.push(p);
      }
      for (let i = pts.length - 1; i >= 0; --i) {
        const p = pts[i];
        while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], p) <= 0) upper.pop();
        upper.push(p);
      }
      return lower.slice(0, -1).concat(upper.slice(0, -1));
    }
    function draw(v, st) {
      const ctx = v.canvas.getContext('2d');
      const W = v.canvas.width, H = v.canvas.height;
      const follow = followChk.checked && sk.contacts.length > 0;
      const scale = follow ? v.followScale : v.scale;
      if (follow) {
        const ca = sk.com[st.a], cb = sk.com[st.b];
        v.cx = v.pr(lerp(ca[0], cb[0], st.f), lerp(ca[1], cb[1], st.f), lerp(ca[2], cb[2], st.f))[0];
      } else {
        v.cx = v.cx0;
      }
      ctx.fillStyle = '#fcfcfd';
      ctx.fillRect(0, 0, W, H);
      const S = (x, y, z) => {
        const [X, Y] = v.pr(x, y, z);
        return [W / 2 + scale * (X - v.cx), H / 2 - scale * (Y - v.cy)];
      };
      const P = st.P;
      const at = (i) => S(P[3 * i], P[3 * i + 1], P[3 * i + 2]);
      // ground plane
      if (sk.contacts.length) {
        let x0 = Infinity, x1 = -Infinity, z0 = Infinity, z1 = -Infinity;
        for (const f of [sk.frames[0], sk.frames[n - 1]]) for (let i = 0; i < np; ++i) {
          x0 = Math.min(x0, f[3 * i]); x1 = Math.max(x1, f[3 * i]);
          z0 = Math.min(z0, f[3 * i + 2]); z1 = Math.max(z1, f[3 * i + 2]);
        }
        const g = sk.ground_height, pad = 0.3 * height;
        const quad = [[x0 - pad, z0 - pad], [x1 + pad, z0 - pad], [x1 + pad, z1 + pad], [x0 - pad, z1 + pad]]
          .map(([x, z]) => S(x, g, z));
        ctx.fillStyle = 'rgba(120,110,90,0.12)';
        ctx.strokeStyle = 'rgba(120,110,90,0.7)';
        ctx.beginPath();
        quad.forEach((q, i) => (i ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1])));
        ctx.closePath();
        ctx.fill();
        ctx.stroke();
      }
      // bodies: light hulls of the points fixed in them
      ctx.fillStyle = 'rgba(90,100,110,0.10)';
      ctx.strokeStyle = 'rgba(90,100,110,0.35)';
      ctx.lineWidth = 1;
      for (const idx of bodyPoints) {
        if (idx.length < 3) continue;
        const h = hull(idx.map(at));
        if (h.length < 3) continue;
        ctx.beginPath();
        h.forEach((q, i) => (i ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1])));
        ctx.closePath();
        ctx.fill();
        ctx.stroke();
      }
      // segments
      ctx.strokeStyle = '#3b4248';
      ctx.lineWidth = 4;
      ctx.lineCap = 'round';
      for (const [a, b] of sk.segments) {
        const A = at(a), B = at(b);
        ctx.beginPath();
        ctx.moveTo(A[0], A[1]);
        ctx.lineTo(B[0], B[1]);
        ctx.stroke();
      }
      ctx.fillStyle = '#ffffff';
      ctx.lineWidth = 1.5;
      sk.point_kind.forEach((k, i) => {
        if (k !== 'joint') return;
        const A = at(i);
        ctx.beginPath();
        ctx.arc(A[0], A[1], 3, 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
      });
      // muscles
      if (muscleChk.checked) {
        const actA = sk.activation[st.a], actB = sk.activation[st.b];
        sk.muscles.forEach((m, mi) => {
          const a = lerp(actA[mi], actB[mi], st.f);
          const bits = sk.active[String(mi)] ? sk.active[String(mi)][st.f < 0.5 ? st.a : st.b] : null;
          ctx.strokeStyle = activationColour(a);
          ctx.lineWidth = 1.2 + 2.5 * a;
          ctx.beginPath();
          let first = true;
          m.points.forEach((p, k) => {
            if (bits && bits[k] === '0') return;
            const A = at(p);
            if (first) ctx.moveTo(A[0], A[1]); else ctx.lineTo(A[0], A[1]);
            first = false;
          });
          ctx.stroke();
        });
      }
      // contacts
      ctx.fillStyle = 'rgba(30,110,60,0.55)';
      ctx.strokeStyle = 'rgba(20,80,40,0.9)';
      ctx.lineWidth = 1;
      for (const c of sk.contacts) {
        const A = at(c.point);
        ctx.beginPath();
        ctx.arc(A[0], A[1], Math.max(2.5, c.radius * scale), 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
      }
      // markers
      ctx.fillStyle = '#c06000';
      for (const mk of sk.markers) {
        const A = at(mk.point);
        ctx.beginPath();
        ctx.arc(A[0], A[1], 3, 0, 2 * Math.PI);
        ctx.fill();
      }
      // ground reaction forces
      for (const g of sk.grf) {
        const Fa = g.force[st.a], Fb = g.force[st.b], Ca = g.cop[st.a], Cb = g.cop[st.b];
        const F = [0, 1, 2].map((k) => lerp(Fa[k], Fb[k], st.f));
        const C = [0, 1, 2].map((k) => lerp(Ca[k], Cb[k], st.f));
        if (Math.hypot(F[0], F[1], F[2]) < 0.01 * bw) continue;
        const A = S(C[0], C[1], C[2]);
        const B = S(C[0] + arrowScale * F[0], C[1] + arrowScale * F[1], C[2] + arrowScale * F[2]);
        ctx.strokeStyle = ctx.fillStyle = g.group === 'left' ? '#7b3fb0' : '#0b7a75';
        ctx.lineWidth = 3;
        ctx.beginPath();
        ctx.moveTo(A[0], A[1]);
        ctx.lineTo(B[0], B[1]);
        ctx.stroke();
        const ang = Math.atan2(B[1] - A[1], B[0] - A[0]);
        ctx.beginPath();
        ctx.moveTo(B[0], B[1]);
        ctx.lineTo(B[0] - 10 * Math.cos(ang - 0.4), B[1] - 10 * Math.sin(ang - 0.4));
        ctx.lineTo(B[0] - 10 * Math.cos(ang + 0.4), B[1] - 10 * Math.sin(ang + 0.4));
        ctx.closePath();
        ctx.fill();
      }
      // mass centre
      if (sk.contacts.length) {
        const ca = sk.com[st.a], cb = sk.com[st.b];
        const A = S(lerp(ca[0], cb[0], st.f), lerp(ca[1], cb[1], st.f), lerp(ca[2], cb[2], st.f));
        ctx.strokeStyle = '#000';
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.arc(A[0], A[1], 6, 0, 2 * Math.PI);
        ctx.moveTo(A[0] - 6, A[1]); ctx.lineTo(A[0] + 6, A[1]);
        ctx.moveTo(A[0], A[1] - 6); ctx.lineTo(A[0], A[1] + 6);
        ctx.stroke();
      }
      ctx.fillStyle = '#5f6b73';
      ctx.font = '12px sans-serif';
      ctx.fillText(v.name + '   t = ' + anim.t.toFixed(3) + ' s', 8, 16);
    }
    function attachOrbit(v) {
      let drag = null;
      v.canvas.addEventListener('pointerdown', (e) => { drag = [e.clientX, e.clientY]; v.canvas.setPointerCapture(e.pointerId); });
      v.canvas.addEventListener('pointerup', () => { drag = null; });
      v.canvas.addEventListener('pointermove', (e) => {
        if (!drag) return;
        v.yaw += (e.clientX - drag[0]) * 0.01;
        v.pitch = Math.max(-1.5, Math.min(1.5, v.pitch + (e.clientY - drag[1]) * 0.01));
        drag = [e.clientX, e.clientY];
        fit(v);
        update();
      });
      v.canvas.addEventListener('dblclick', () => { [v.yaw, v.pitch] = v.home; fit(v); update(); });
    }
    function update() {
      const st = pointsAt(anim.t);
      for (const v of views) draw(v, st);
      scrub.value = Math.round(((anim.t - t0) / dur) * 1000);
      tLabel.textContent = 't = ' + anim.t.toFixed(3) + ' s';
      for (const f of anim.listeners) f(anim.t);
    }
    let last = null;
    function step(ts) {
      if (anim.playing) {
        if (last !== null) {
          let t = anim.t + ((ts - last) / 1000) * anim.speed;
          if (t > tf) t = t0 + ((t - t0) % dur);
          anim.t = t;
          update();
        }
        last = ts;
      } else {
        last = null;
      }
      requestAnimationFrame(step);
    }
    views.forEach(fit);
    followChk.checked = sk.contacts.length > 0 && views[0].wide;
    followChk.onchange = () => update();
    if (!sk.contacts.length) followBox.style.display = 'none';
    update();
    requestAnimationFrame(step);
  }

  // ---- time plots -----------------------------------------------------------------------
  function timeLine(u) {
    const line = el('div', 'timeline');
    u.over.appendChild(line);
    const place = () => {
      const t = api.anim ? api.anim.t : null;
      if (t === null || t < u.scales.x.min || t > u.scales.x.max) {
        line.style.display = 'none';
        return;
      }
      line.style.display = 'block';
      line.style.left = u.valToPos(t, 'x') + 'px';
    };
    if (api.anim) api.anim.listeners.push(place);
    return place;
  }
  function clickToSeek(u) {
    let down = null;
    u.over.addEventListener('mousedown', (e) => { down = [e.clientX, e.clientY]; });
    u.over.addEventListener('mouseup', (e) => {
      if (!down || !api.anim) return;
      const moved = Math.abs(e.clientX - down[0]) + Math.abs(e.clientY - down[1]);
      down = null;
      if (moved > 3) return;
      const r = u.over.getBoundingClientRect();
      api.anim.setTime(u.posToVal(e.clientX - r.left, 'x'));
    });
  }
  function renderPlots(sec) {
    add(sec, 'h2', null, 'Time plots');
    add(sec, 'div', 'muted', 'Drag across a plot to zoom in time, double-click to zoom out, ' +
      'click a legend entry to hide or show a series, hover for values' +
      (data.skeleton ? ', click a plot to move the animation to that time.' : '.'));
    if (!hasCharts) return;
    const grid = add(sec, 'div', 'plots');
    const byId = {};
    for (const spec of data.plots || []) byId[spec.id] = spec;
    for (const spec of data.plots || []) {
      const div = add(grid, 'div', 'plot' + (spec.type === 'heatmap' ? ' wide' : ''));
      div.dataset.plot = spec.id;
      add(div, 'h3', null, spec.title);
      const u = spec.type === 'heatmap' ? heatmap(div, spec, byId[spec.of]) : linePlot(div, spec);
      if (u) api.plots.push({ id: spec.id, uplot: u, expected: spec.type === 'heatmap' ? 1 : spec.series.length });
    }
    window.addEventListener('resize', () => {
      for (const p of api.plots) p.uplot.setSize({ width: plotWidth(p.uplot.root.parentNode), height: p.uplot.height });
    });
  }
  function linePlot(div, spec) {
    const time = data.time;
    const n = spec.series.length;
    const series = [{ label: 'time', value: (u, v) => (v === null ? '–' : fmt(v) + ' s') }];
    const values = [time];
    spec.series.forEach((s, i) => {
      series.push({ label: s.name, stroke: colour(i, n), width: 1.5, value: (u, v) => fmt(v) + ' ' + spec.unit });
      values.push(s.data);
    });
    const axes = [
      { label: 'time (s)', size: axisSize, values: ticks },
      { label: spec.ylabel || spec.title + ' (' + spec.unit + ')', size: axisSize, labelSize: 20, values: ticks },
    ];
    const scales = { x: { time: false } };
    if (spec.range) scales.y = { range: (u, lo, hi) => [Math.min(spec.range[0], lo), Math.max(spec.range[1], hi)] };
    if (spec.body_weight_N) {
      // a second axis in body weights on the same data range
      let lo = 0, hi = 0;
      for (const s of spec.series) for (const v of s.data) if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      const pad = 0.05 * (hi - lo || 1);
      lo -= pad;
      hi += pad;
      const BW = spec.body_weight_N;
      scales.y = { range: () => [lo, hi] };
      scales.bw = { range: () => [lo / BW, hi / BW] };
      axes.push({ scale: 'bw', side: 1, label: 'force (BW)', size: axisSize, labelSize: 20, grid: { show: false }, values: ticks });
      add(div, 'div', 'hint', 'right axis in body weights: 1 BW = ' + fmt(BW) + ' N');
      const y = spec.series.find((s) => s.name === 'y') || spec.series[0];
      series.push({ label: y.name + ' in BW', scale: 'bw', stroke: 'rgba(0,0,0,0)', width: 0, points: { show: false }, value: (u, v) => fmt(v) + ' BW' });
      values.push(y.data.map((v) => (v === null ? null : v / BW)));
    }
    const opts = {
      width: plotWidth(div), height: 250, series: series, axes: axes, scales: scales,
      cursor: { sync: { key: 'dynopt-time' }, drag: { x: true, y: false } },
      legend: { live: true },
    };
    const u = new uPlot(opts, values, div);
    const place = timeLine(u);
    u.hooks.setScale = [place];
    place();
    clickToSeek(u);
    return u;
  }
  function heatmap(div, spec, of) {
    if (!of) return null;
    const time = data.time, names = of.series.map((s) => s.name), m = names.length;
    const tip = add(div, 'div', 'tip');
    const rowOf = (i) => m - 1 - i + 0.5;  // muscle 0 at the top
    const draw = (u) => {
      const ctx = u.ctx;
      ctx.save();
      ctx.beginPath();
      ctx.rect(u.bbox.left, u.bbox.top, u.bbox.width, u.bbox.height);
      ctx.clip();
      for (let i = 0; i < m; ++i) {
        const y0 = u.valToPos(rowOf(i) + 0.5, 'y', true), y1 = u.valToPos(rowOf(i) - 0.5, 'y', true);
        const d = of.series[i].data;
        for (let k = 0; k < time.length; ++k) {
          const ta = k > 0 ? (time[k - 1] + time[k]) / 2 : time[0];
          const tb = k + 1 < time.length ? (time[k] + time[k + 1]) / 2 : time[k];
          const x0 = u.valToPos(ta, 'x', true), x1 = u.valToPos(tb, 'x', true);
          ctx.fillStyle = heatColour(d[k]);
          ctx.fillRect(x0, y0, x1 - x0 + 0.5, y1 - y0 + 0.5);
        }
      }
      ctx.restore();
    };
    const opts = {
      width: plotWidth(div), height: Math.max(250, 13 * m + 70),
      series: [{ label: 'time', value: (u, v) => (v === null ? '–' : fmt(v) + ' s') },
        { label: 'excitation (-), viridis: 0 dark, 1 yellow', stroke: 'rgba(0,0,0,0)', points: { show: false } }],
      axes: [{ label: 'time (s)', size: axisSize, values: ticks },
        { label: 'muscle', size: axisSize, labelSize: 20, grid: { show: false }, font: '10px sans-serif',
          splits: () => names.map((_, i) => rowOf(i)), values: () => names }],
      scales: { x: { time: false }, y: { range: () => [0, m] } },
      cursor: { sync: { key: 'dynopt-time' }, drag: { x: true, y: false }, points: { show: false } },
      legend: { live: false },
      hooks: { draw: [draw] },
    };
    const u = new uPlot(opts, [time, time.map(() => null)], div);
    u.hooks.setCursor = [(u) => {
      const { left, top } = u.cursor;
      if (left === undefined || left < 0) { tip.style.display = 'none'; return; }
      const t = u.posToVal(left, 'x'), row = u.posToVal(top, 'y');
      const i = m - 1 - Math.floor(row);
      if (i < 0 || i >= m) { tip.style.display = 'none'; return; }
      let k = 0;
      for (let j = 1; j < time.length; ++j) if (Math.abs(time[j] - t) < Math.abs(time[k] - t)) k = j;
      tip.textContent = names[i] + ': ' + fmt(of.series[i].data[k]) + ' at ' + fmt(time[k]) + ' s';
      tip.style.display = 'block';
      tip.style.left = u.over.offsetLeft + left + 12 + 'px';
      tip.style.top = u.over.offsetTop + top + 12 + 'px';
    }];
    const place = timeLine(u);
    u.hooks.setScale = [place];
    place();
    clickToSeek(u);
    return u;
  }

  // ---- sweep report ---------------------------------------------------------------------
  function unitOf(col) {
    const tail = [['_mm_s', 'mm/s'], ['_J', 'J'], ['_W', 'W'], ['_mm', 'mm'], ['_s', 's'],
      ['_hz', 'Hz'], ['_Hz', 'Hz'], ['_kg', 'kg'], ['_N', 'N'], ['_m', 'm']];
    for (const [suffix, unit] of tail) if (col.endsWith(suffix)) return unit;
    if (col === 'wall_seconds') return 's';
    if (col === 'objective') return "task's units";
    return '-';
  }
  function renderSweep() {
    document.title = 'dynopt sweep report: ' + data.title;
    header('dynopt sweep report: ' + data.title, (data.folder || '') + ' · dynopt ' + (data.dynopt_version || ''));
    chartsMissingBanner(app);
    const axes = data.axes, pts = data.points;
    const first = axes[0];
    const xs = Array.from(new Set(pts.map((p) => p[first.key]))).filter((v) => typeof v === 'number').sort((a, b) => a - b);
    const lineKey = (p) => axes.slice(1).map((a) => a.label + ' = ' + fmt(p[a.key])).join(', ');
    const lines = [];
    for (const p of pts) if (!lines.includes(lineKey(p))) lines.push(lineKey(p));

    const sec = add(app, 'section');
    add(sec, 'h2', null, 'Metrics against ' + first.label);
    add(sec, 'div', 'muted', 'One line per ' + (axes.length > 1 ? axes.slice(1).map((a) => a.label).join(', ') : 'sweep') +
      '; circles mark each line\u2019s minimum; click a point to open its run report.');
    if (hasCharts) {
      const grid = add(sec, 'div', 'plots');
      // the task's metrics first, then the solver's numbers
      const rank = (c) => (c === 'objective' ? 1 : ['iterations', 'wall_seconds'].includes(c) ? 2 : 0);
      const cols = data.columns.slice().sort((a, b) => rank(a) - rank(b));
      for (const col of cols) {
        if (col === 'converged') continue;
        if (!pts.some((p) => typeof p[col] === 'number')) continue;
        const div = add(grid, 'div', 'plot');
        div.dataset.plot = col;
        add(div, 'h3', null, col);
        const u = sweepPlot(div, col, xs, lines, lineKey);
        api.plots.push({ id: col, uplot: u, expected: lines.length });
      }
    }
    const ts = add(app, 'section');
    add(ts, 'h2', null, 'Points');
    const box = add(ts, 'div', 'scroll');
    const table = add(box, 'table', 'grid');
    const hr = add(table, 'tr');
    for (const a of axes) add(hr, 'th', null, a.label);
    for (const c of data.columns) add(hr, 'th', null, c);
    add(hr, 'th', null, 'report');
    for (const p of pts) {
      const tr = add(table, 'tr');
      for (const a of axes) add(tr, 'td', null, fmt(p[a.key]));
      for (const c of data.columns) add(tr, 'td', typeof p[c] === 'number' ? null : 's', fmt(p[c]));
      const td = add(tr, 'td', 's');
      if (p.report) {
        const a = add(td, 'a', 'point-report', 'open');
        a.href = p.report;
      } else {
        td.textContent = '–';
      }
    }
  }
  function sweepPlot(div, col, xs, lines, lineKey) {
    const pts = data.points, first = data.axes[0];
    const values = [xs];
    const links = [];
    const series = [{ label: first.label, value: (u, v) => fmt(v) }];
    lines.forEach((name, li) => {
      const ys = xs.map(() => null), ls = xs.map(() => null);
      for (const p of pts) {
        if (lineKey(p) !== name) continue;
        const k = xs.indexOf(p[first.key]);
        if (k < 0) continue;
        if (typeof p[col] === 'number' && p.converged !== false) ys[k] = p[col];
        ls[k] = p.report;
      }
      values.push(ys);
      links.push(ls);
      series.push({ label: name || col, stroke: colour(li, lines.length), width: 2, points: { show: true, size: 6 }, value: (u, v) => fmt(v) });
    });
    const minima = (u) => {
      const ctx = u.ctx;
      ctx.save();
      ctx.font = Math.round(11 * devicePixelRatio) + 'px sans-serif';
      ctx.textAlign = 'center';
      for (let s = 1; s < values.length; ++s) {
        if (!u.series[s].show) continue;
        let best = -1;
        values[s].forEach((v, k) => { if (v !== null && (best < 0 || v < values[s][best])) best = k; });
        if (best < 0) continue;
        const x = u.valToPos(xs[best], 'x', true), y = u.valToPos(values[s][best], 'y', true);
        ctx.strokeStyle = ctx.fillStyle = u.series[s].stroke();
        ctx.lineWidth = 2 * devicePixelRatio;
        ctx.beginPath();
        ctx.arc(x, y, 8 * devicePixelRatio, 0, 2 * Math.PI);
        ctx.stroke();
        ctx.fillText('min at ' + fmt(xs[best]), x, y - 12 * devicePixelRatio);
      }
      ctx.restore();
    };
    const u = new uPlot({
      width: plotWidth(div), height: 260, series: series,
      axes: [{ label: first.label, size: axisSize, values: ticks },
        { label: col.replace(/^[^:]*:/, '') + ' (' + unitOf(col) + ')', size: axisSize, labelSize: 20, values: ticks }],
      scales: { x: { time: false } },
      cursor: { drag: { x: true, y: false } },
      hooks: { draw: [minima] },
    }, values, div);
    u.over.addEventListener('click', (e) => {
      const r = u.over.getBoundingClientRect();
      const cx = e.clientX - r.left, cy = e.clientY - r.top;
      let best = null, bd = 12;
      for (let s = 1; s < values.length; ++s) {
        if (!u.series[s].show) continue;
        values[s].forEach((v, k) => {
          if (v === null || !links[s - 1][k]) return;
          const d = Math.hypot(u.valToPos(xs[k], 'x') - cx, u.valToPos(v, 'y') - cy);
          if (d < bd) { bd = d; best = links[s - 1][k]; }
        });
      }
      if (best) window.location.href = best;
    });
    return u;
  }

  // ---- go ---------------------------------------------------------------------------------
  if (data.kind === 'sweep') renderSweep(); else renderRun();
  api.ready = true;
})();
