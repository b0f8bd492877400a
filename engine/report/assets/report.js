// The HTML report's script, shared by every page (written once as
// DIR/assets/report.js; engine/report/embedded.cmake builds it into the
// binary). A run's data is its script file runs/<key12>.js, which calls
// jumpsweepRun(data) (engine/report/html_run_data.h); this script defines
// jumpsweepRun and draws:
//  - on a run page (loaded before its data file), into the page's
//    placeholders: #film (key frames of the motion), #animation (every step
//    in a loop), #phases (the phase timeline) and #plots (the time series),
//    the timeline and every plot on one time axis;
//  - on a comparison page (#compare, engine/report/html_compare.h), the runs
//    of its data-runs (or of the address after "#"), each data file loaded
//    with a <script> element (file:// allows no fetch): a legend, a plot per
//    joint quantity with a line per run and the COM height on one time axis,
//    and each run's film strip at one scale;
//  - on index.html (#all-runs), a box per run and a button that opens
//    compare/chosen.html#KEY12,KEY12,... with the runs ticked.
// Plain ES2017, no libraries, nothing fetched. Drawing only, no physics: the
// figure's geometry repeats engine/report/stick_figure.cpp.
'use strict';

(function () {

  // ---- numbers and markup ----

  // A series of html_run_data.h's EncodeSeries: the steps of q in "d", each
  // zigzag-coded, 5 bits a character of DIGITS (the first 32 end a number),
  // low bits first; "~" and a number: that many zero steps; "." a missing
  // value (NaN here). The value is q x 10^e.
  const DIGITS = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
  function decode(s) {
    const out = [], unit = Math.pow(10, Math.abs(s.e));
    const value = () => (s.e < 0 ? q / unit : q * unit);
    let q = 0, z = 0, bit = 1, run = false;
    for (const c of s.d) {
      if (c === '.') { out.push(NaN); continue; }
      if (c === '~') { run = true; continue; }
      const v = DIGITS.indexOf(c);
      z += (v & 31) * bit;
      if (v >= 32) { bit *= 32; continue; }
      if (run) {
        for (let i = 0; i < z; ++i) out.push(value());
      } else {
        q += z % 2 ? -(z + 1) / 2 : z / 2;
        out.push(value());
      }
      z = 0, bit = 1, run = false;
    }
    return out;
  }
  // C's %g: 6 significant digits, no trailing zeros.
  const short = v => (Number.isFinite(v) ? String(Number(v.toPrecision(6))) : 'nan');
  const esc = s => String(s).replace(/[&<>"']/g, c => '&#' + c.charCodeAt(0) + ';');
  const px = v => v.toFixed(1);

  // A run's data decoded: its times t (s), its series S by samples column, n samples.
  function decoded(key, data) {
    const t = decode(data.t), S = {};
    for (const name of Object.keys(data.series)) S[name] = decode(data.series[name]);
    return { data, key, t, S, n: t.length };
  }

  // ---- the time axis shared by the plots and the timeline ----
  // A plot is 480 x 300 px, its area from x = 60 to 360 px, the legend right
  // of it; the timeline has the same x axis.
  const W = 480, H = 300, L = 60, R = 120, T = 30, B = 45;  // px
  const PW = W - L - R, PH = H - T - B;                      // px
  // The axis over the times of `ts` (arrays of s): its ends t0, t1 (s) and X: s -> px.
  function timeAxis(ts) {
    let t0 = Infinity, t1 = -Infinity;
    for (const t of ts) for (const v of t) if (Number.isFinite(v)) t0 = Math.min(t0, v), t1 = Math.max(t1, v);
    if (!(t1 > t0)) t1 = t0 + 1;
    return { t0, t1, X: s => L + (s - t0) / (t1 - t0) * PW };
  }
  const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e',
                  '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf'];
  // The plots: title, unit, [legend, samples column] (html_run_data.cpp sends these columns).
  const PLOTS = [
    ['Joint angles', 'rad', [['hip', 'q_hip_rad'], ['knee', 'q_knee_rad'], ['ankle', 'q_ankle_rad']]],
    ['Joint torques', 'N m', [['hip', 'tau_hip_Nm'], ['knee', 'tau_knee_Nm'], ['ankle', 'tau_ankle_Nm']]],
    ['Joint power', 'W', [['hip', 'power_hip_W'], ['knee', 'power_knee_W'], ['ankle', 'power_ankle_W']]],
    ['Centre of mass', 'm', [['x', 'com_x_m'], ['z', 'com_z_m']]],
    ['Contact normal forces', 'N', [['heel', 'f_heel_n_N'], ['toe', 'f_toe_n_N']]],
    ['Spring tension', 'N', [['tension', 'spring_tension_N']]],
  ].map(([title, unit, lines]) => ({ title, unit, lines }));

  // A plot of `lines` ([{name, t, y, color, width}]: color or one of COLORS
  // in order, width px or 1.5; a line without y, a column its data lacks,
  // left out) against time on axis `ax`.
  function plotSvg(title, unit, all, ax) {
    const lines = all.map((l, i) => Object.assign({ color: COLORS[i % COLORS.length] }, l)).filter(l => l.y);
    const p = { title, unit }, { t0, t1, X } = ax;
    const n = Math.max(...lines.map(l => l.t.length));
    let y0 = Infinity, y1 = -Infinity;
    for (const l of lines) for (const v of l.y) if (Number.isFinite(v)) y0 = Math.min(y0, v), y1 = Math.max(y1, v);
    if (!(y1 >= y0)) y0 = 0, y1 = 1;
    if (y1 === y0) y0 -= 0.5, y1 += 0.5;
    const Y = v => T + (y1 - v) / (y1 - y0) * PH;
    const label = `${p.title} (${p.unit}) against time over ${n} samples: ${lines.map(l => l.name).join(' ')}`;
    let s = `<svg class="plot" viewBox="0 0 ${W} ${H}" width="${W}" height="${H}" font-family="sans-serif" ` +
      `font-size="11" role="img" aria-label="${esc(label)}"><rect width="100%" height="100%" fill="white"/>` +
      `<text x="${W / 2}" y="18" text-anchor="middle" font-size="13">${esc(p.title)}</text>` +
      `<rect x="${L}" y="${T}" width="${PW}" height="${PH}" fill="none" stroke="#444"/>`;
    if (y0 < 0 && y1 > 0) {
      s += `<line x1="${L}" x2="${L + PW}" y1="${px(Y(0))}" y2="${px(Y(0))}" stroke="#bbb" stroke-dasharray="3 3"/>`;
    }
    // Tick labels at the ends of each range.
    s += `<text x="${L}" y="${T + PH + 14}" text-anchor="middle">${short(t0)}</text>` +
      `<text x="${L + PW}" y="${T + PH + 14}" text-anchor="middle">${short(t1)}</text>` +
      `<text x="${L - 4}" y="${T + PH}" text-anchor="end">${short(y0)}</text>` +
      `<text x="${L - 4}" y="${T + 4}" text-anchor="end">${short(y1)}</text>` +
      `<text x="${L + PW / 2}" y="${H - 8}" text-anchor="middle">t (s)</text>` +
      `<text x="14" y="${T + PH / 2}" text-anchor="middle" transform="rotate(-90 14 ${T + PH / 2})">${esc(p.unit)}</text>`;
    lines.forEach((l, i) => {
      const color = l.color;
      let d = '', down = false;
      for (let k = 0; k < l.t.length; ++k) {
        if (!Number.isFinite(l.y[k]) || !Number.isFinite(l.t[k])) { down = false; continue; }
        d += (down ? 'L' : 'M') + px(X(l.t[k])) + ' ' + px(Y(l.y[k]));
        down = true;
      }
      const ly = T + 10 + 16 * i;
      s += `<path d="${d}" fill="none" stroke="${color}" stroke-width="${l.width || 1.5}"/>` +
        `<line x1="${L + PW + 10}" x2="${L + PW + 28}" y1="${ly}" y2="${ly}" stroke="${color}" stroke-width="2"/>` +
        `<text x="${L + PW + 32}" y="${ly + 4}">${esc(l.name)}</text>`;
    });
    return `<figure>${s}</svg><figcaption>${esc(p.title)}</figcaption></figure>`;
  }
  // A run page's plot `p` of PLOTS: a line per column.
  const runPlot = (r, p, ax) => plotSvg(p.title, p.unit, p.lines.map(([name, c]) => ({ name, t: r.t, y: r.S[c] })), ax);

  // The phase timeline: a band per phase, spans of steps [k0, k1) on the plots' axis.
  function timelineHtml(ph, t, ax) {
    const { t0, t1, X } = ax;
    const BAND = 16, GAP = 4, TOP = 14;  // px
    const height = TOP + ph.bands.length * (BAND + GAP) + 30;
    let s = `<svg class="phases" viewBox="0 0 ${W} ${height}" width="${W}" height="${height}" ` +
      `font-family="sans-serif" font-size="11" role="img" ` +
      `aria-label="Phases against time: contacts, flight, spring, torque limits"><rect width="100%" height="100%" fill="white"/>`;
    ph.bands.forEach((b, i) => {
      const y = TOP + i * (BAND + GAP);
      s += `<rect x="${L}" y="${y}" width="${PW}" height="${BAND}" fill="#f2f2f2"/>`;
      for (const [k0, k1, note, color] of b.spans) {
        const name = b.name + (note ? ` (${note})` : '');
        s += `<rect x="${px(X(t[k0]))}" y="${y}" width="${px(Math.max(0.5, X(t[k1]) - X(t[k0])))}" ` +
          `height="${BAND}" fill="${esc(color || b.color)}"><title>${esc(name)}: ${t[k0].toFixed(3)} to ` +
          `${t[k1].toFixed(3)} s</title></rect>`;
      }
      s += `<text x="${L + PW + 6}" y="${y + BAND - 4}">${esc(b.name)}</text>`;
    });
    // Touchdowns (and near misses) on the heel and toe bands: a tick, the approach speed in its tooltip.
    for (const td of ph.touchdowns) {
      const y = TOP + (td.point === 'toe' ? 1 : 0) * (BAND + GAP);
      const v = td.approach_speed_mps === null ? NaN : td.approach_speed_mps;
      s += `<path d="M${px(X(td.t_s))} ${y - 2}l-4 -6h8z" fill="#000"><title>${esc(td.point + ' ' + td.kind)} ` +
        `at ${td.t_s.toFixed(3)} s, approach speed ${short(v)} m/s</title></path>`;
    }
    const axis = TOP + ph.bands.length * (BAND + GAP) + 2;
    s += `<line x1="${L}" x2="${L + PW}" y1="${axis}" y2="${axis}" stroke="#444"/>` +
      `<text x="${L}" y="${axis + 13}" text-anchor="middle">${short(t0)}</text>` +
      `<text x="${L + PW}" y="${axis + 13}" text-anchor="middle">${short(t1)}</text>` +
      `<text x="${L + PW / 2}" y="${axis + 24}" text-anchor="middle">t (s)</text></svg>`;
    const bound = ph.linear_motor ? "the linear motor's bound (τ_s (1 − |q̇|/ω₀) when driving, τ_s braking)"
                                  : 'limits.torque';
    return `<figure class="timeline">${s}<figcaption>Phases, on the plots' time axis: contact where the ` +
      `step's normal force is &gt; 0 (touchdowns ▼, approach speed in the tooltip), flight where both ` +
      `are 0 (a jump dark, an unweighting light), a joint at its torque limit where |τ| ≥ 0.99 × ${bound}` +
      `</figcaption></figure>`;
  }

  // ---- the figure (engine/report/stick_figure.cpp) ----
  // Drawing units: 1 mm of the plane, SVG's y = -z.

  const mm = v => { const r = Math.round(v * 1000); return r === 0 ? 0 : r; };
  const pt = p => mm(p[0]) + ',' + mm(-p[1]);
  // `from` + R(alpha) (rx, rz), m.
  function along(from, alpha, rx, rz) {
    const c = Math.cos(alpha), s = Math.sin(alpha);
    return [from[0] + c * rx - s * rz, from[1] + s * rx + c * rz];
  }
  // A series' value at a fractional step kf (linear between steps).
  function at(y, kf) {
    const k = Math.min(Math.floor(kf), y.length - 2), f = kf - k;
    return f <= 0 ? y[k] : y[k] + (y[k + 1] - y[k]) * f;
  }
  function figureAt(S, fig, kf) {
    const leg = fig.leg_m;
    const aFoot = at(S.alpha_foot_rad, kf);
    const aCalf = aFoot - at(S.q_ankle_rad, kf), aThigh = aCalf - at(S.q_knee_rad, kf);
    const aTrunk = aThigh - at(S.q_hip_rad, kf);
    const ankle = [at(S.x_m, kf), at(S.z_m, kf)];
    const knee = along(ankle, aCalf, 0, leg.c), hip = along(knee, aThigh, 0, leg.b);
    return {
      heel: along(ankle, aFoot, -leg.heel, -leg.d), toe: along(ankle, aFoot, leg.toe, -leg.d),
      ankle, knee, hip, top: along(hip, aTrunk, 0, leg.a),
      springFrom: fig.spring === 'calf' ? along(ankle, aCalf, -leg.f, leg.c) : along(knee, aThigh, -leg.f, 0),
      springTo: along(ankle, aFoot, -leg.f, 0),
    };
  }
  const footPoints = f => [f.heel, f.toe, f.ankle].map(pt).join(' ');
  const legPoints = f => [f.ankle, f.knee, f.hip, f.top].map(pt).join(' ');
  const springPath = f => 'M' + pt(f.springFrom) + 'L' + pt(f.springTo);
  // A normal force as an upward arrow from the contact point p, mmPerN mm per N.
  function arrowPath(p, force, mmPerN) {
    const len = Number.isFinite(force) && force > 0 ? force * mmPerN : 0;
    const l = Math.round(len), h = Math.round(Math.min(15, len / 3));
    return `M${pt(p)}v${-l}m${-h},${h}l${h},${-h}l${h},${h}`;
  }
  // The view of the motion's extent padded by pad_m, at pxPerM.
  function viewBox(e, pad, pxPerM) {
    const x0 = e[0] - pad * 1000, x1 = e[1] + pad * 1000, z0 = e[2] - pad * 500, z1 = e[3] + pad * 1000;  // mm
    const w = Math.round(x1 - x0), h = Math.round(z1 - z0);
    return { x0, x1, z0, z1, attrs: `viewBox="${Math.round(x0)} ${Math.round(-z1)} ${w} ${h}" ` +
      `width="${Math.round(w * pxPerM / 1000)}" height="${Math.round(h * pxPerM / 1000)}"` };
  }
  // Every stride-th step up to 100 frames, and the last.
  function frames(count) {
    const stride = Math.max(1, Math.ceil((count - 1) / 99));
    const f = [];
    for (let k = 0; k < count; k += stride) f.push(k);
    if (f[f.length - 1] !== count - 1) f.push(count - 1);
    return f;
  }

  // What the film strip and the animation share: the run's figure, its
  // steps m, the arrows' scale (the peak normal force, N, is 250 mm long),
  // the COM path and the ground.
  function scene(r) {
    const S = r.S, fig = r.data.figure, m = fig.n;
    let peak = 0;  // N
    for (let k = 0; k < m; ++k) {
      for (const f of [S.f_heel_n_N[k], S.f_toe_n_N[k]]) if (Number.isFinite(f)) peak = Math.max(peak, f);
    }
    const comPath = '<polyline points="' + frames(m).filter(k => Number.isFinite(S.com_x_m[k]))
      .map(k => pt([S.com_x_m[k], S.com_z_m[k]])).join(' ') + '" class="m-com"/>';
    return { S, t: r.t, fig, m, ext: fig.extent_mm, peak, mmPerN: peak > 0 ? 250 / peak : 0, comPath };
  }
  const ground = b => `<line x1="${Math.round(b.x0)}" x2="${Math.round(b.x1)}" y1="0" y2="0" class="m-ground"/>`;

  // The film strip: the key frames at one scale (pxPerM px per m of the
  // plane), each frame's label led by `name` (a comparison's run).
  function filmHtml(r, pxPerM, name) {
    const { S, t, fig, peak, mmPerN, comPath } = scene(r);
    const keys = fig.keys, box = viewBox(fig.extent_mm, 0.06, pxPerM);
    const panels = [['start', keys.start], ['deepest crouch', keys.crouch]];
    if (keys.takeoff >= 0) panels.push(['take-off', keys.takeoff]);
    panels.push(['apex', keys.apex], ['end', keys.end]);
    let film = '<div class="film">';
    for (const [what, k] of panels) {
      const f = figureAt(S, fig, k), label = `${what}, t = ${t[k].toFixed(3)} s`;
      film += `<figure class="frame"><svg ${box.attrs} role="img" aria-label="${esc((name ? name + ': ' : '') + 'The leg at ' + label)}">` +
        ground(box) + comPath;
      if (fig.spring && S.spring_engaged[k] > 0.5) film += `<path d="${springPath(f)}" class="m-spring"/>`;
      film += `<polygon points="${footPoints(f)}" class="m-foot"/><polyline points="${legPoints(f)}" class="m-leg"/>`;
      for (const j of [f.ankle, f.knee, f.hip]) film += `<circle cx="${mm(j[0])}" cy="${mm(-j[1])}" r="12" class="m-joint"/>`;
      film += `<path d="${arrowPath(f.heel, S.f_heel_n_N[k], mmPerN)}" class="m-force"/>` +
        `<path d="${arrowPath(f.toe, S.f_toe_n_N[k], mmPerN)}" class="m-force"/>`;
      if (Number.isFinite(S.com_x_m[k])) {
        film += `<circle cx="${mm(S.com_x_m[k])}" cy="${mm(-S.com_z_m[k])}" r="14" class="m-dot"/>`;
      }
      film += `</svg><figcaption>${esc(label)}</figcaption></figure>`;
    }
    return film + '</div><p class="legend">One scale in every ' +
      `frame (${pxPerM} px per m): the leg (blue), the COM (orange dot) and its path over the motion (dashed), ` +
      'the spring while engaged (green), the heel and toe normal forces (red arrows, ' +
      `${peak.toFixed(0)} N, the motion's peak, is 25 cm); the ground is z = 0.</p>`;
  }

  // The animation into `box`: every step in a loop at 1/slow_motion speed, interpolated between steps.
  function animate(r, box) {
    const { S, t, fig, m, ext, peak, mmPerN, comPath } = scene(r);
    const span = t[m - 1] - t[0], slow = fig.slow_motion, ab = viewBox(ext, 0.08, 320);
    const barY = Math.round(-ab.z0) - 20, barW = Math.round(ab.x1 - ab.x0);
    box.innerHTML =
      `<svg class="motion" ${ab.attrs} data-frames="${m}" role="img" aria-label="The motion, ` +
      `${span.toFixed(3)} s played in a loop at 1/${slow} speed"><title>The motion at 1/${slow} speed</title>` +
      ground(ab) + comPath + (fig.spring ? '<path class="m-spring"/>' : '') +
      '<polygon class="m-foot"/><polyline class="m-leg"/><path class="m-force heel"/>' +
      '<path class="m-force toe"/><circle r="16" class="m-dot"/>' +
      `<rect x="${Math.round(ab.x0)}" y="${barY}" width="${barW}" height="12" fill="#ddd"/>` +
      `<rect class="bar" x="${Math.round(ab.x0)}" y="${barY}" width="0" height="12" fill="#444"/></svg>` +
      `<p class="legend">The whole motion (${span.toFixed(3)} s, ${m} steps) in a loop at 1/${slow} ` +
      'speed: the leg, the spring while engaged (green), the heel and toe normal forces (red, ' +
      `${peak.toFixed(0)} N is 25 cm), the COM (orange) and its path; the grey bar is the time.</p>`;
    const svg = box.querySelector('svg.motion');
    const el = sel => svg.querySelector(sel);
    let lastCom = 0;  // the latest step with a COM: a missing COM holds the dot
    function draw(kf) {
      const f = figureAt(S, fig, kf), k = Math.floor(kf);
      el('.m-foot').setAttribute('points', footPoints(f));
      el('.m-leg').setAttribute('points', legPoints(f));
      el('.heel').setAttribute('d', arrowPath(f.heel, at(S.f_heel_n_N, kf), mmPerN));
      el('.toe').setAttribute('d', arrowPath(f.toe, at(S.f_toe_n_N, kf), mmPerN));
      if (fig.spring) {
        el('.m-spring').setAttribute('d', springPath(f));
        el('.m-spring').setAttribute('opacity', S.spring_engaged[k] > 0.5 ? 1 : 0);
      }
      if (Number.isFinite(S.com_x_m[k])) lastCom = k;
      el('.m-dot').setAttribute('cx', mm(S.com_x_m[lastCom]));
      el('.m-dot').setAttribute('cy', mm(-S.com_z_m[lastCom]));
      el('.bar').setAttribute('width', Math.round(barW * kf / (m - 1)));
    }
    draw(0);
    const start = performance.now();
    function tick(now) {
      const played = (Math.max(0, now - start) / 1000 / slow) % span;  // s of the motion (a frame's time may precede start)
      draw(Math.min(m - 1, played / span * (m - 1)));       // uniform steps
      requestAnimationFrame(tick);
    }
    if (m >= 2 && span > 0) requestAnimationFrame(tick);
  }

  // ---- the pages ----

  function drawRun(r) {
    const ax = timeAxis([r.t]);
    if (r.data.figure) {
      document.getElementById('film').innerHTML = filmHtml(r, 150, '');
      animate(r, document.getElementById('animation'));
    }
    if (r.data.phases) document.getElementById('phases').innerHTML = timelineHtml(r.data.phases, r.t, ax);
    document.getElementById('plots').innerHTML = PLOTS.map(p => runPlot(r, p, ax)).join('');
  }

  // A comparison's plots: a joint quantity each (a line per run), and the COM height.
  const JOINTS = ['hip', 'knee', 'ankle'];
  const COMPARED = [].concat(
    JOINTS.map(j => [`${j[0].toUpperCase() + j.slice(1)} angle`, 'rad', `q_${j}_rad`]),
    JOINTS.map(j => [`${j[0].toUpperCase() + j.slice(1)} torque`, 'N m', `tau_${j}_Nm`]),
    JOINTS.map(j => [`${j[0].toUpperCase() + j.slice(1)} power`, 'W', `power_${j}_W`]),
    [['COM height', 'm', 'com_z_m']]);

  function drawCompare(box, runs, missing) {
    let s = '';
    if (missing.length) {
      s += `<p class="mark">No stored motion for ${missing.map(esc).join(', ')} (no data file ` +
        'runs/KEY12.js: the run has no time series, or no such run).</p>';
    }
    if (runs.length < 2) {
      box.innerHTML = s + '<p>Choose two or more runs with a stored motion: tick them in the report\'s ' +
        '<a href="../index.html#runs">All runs</a> table and press its compare button.</p>';
      return;
    }
    const color = i => COLORS[i % COLORS.length];
    s += '<table class="compare-legend"><caption>The runs compared (a color each)</caption><thead><tr>' +
      '<th scope="col">line</th><th scope="col">run</th><th scope="col">what</th>' +
      '<th scope="col">value (m): height or distance, as the task</th></tr></thead><tbody>';
    runs.forEach((r, i) => {
      const v = r.data.value_m;  // text, 4 decimals
      s += `<tr><td><span class="swatch" style="background:${color(i)}"></span></td>` +
        `<td><a href="../runs/${r.key}.html">${r.key}</a></td><td>${esc(r.data.label)}</td>` +
        `<td class="value">${v === null ? 'none' : esc(v)}</td></tr>`;
    });
    s += '</tbody></table>';
    const ax = timeAxis(runs.map(r => r.t));
    s += '<h2>Time series, one time axis</h2><div id="compare-plots">' + COMPARED.map(([title, unit, c]) =>
      // Earlier runs drawn wider (4.8 px down to 1.2 px), so runs that coincide still show.
      plotSvg(title, unit, runs.map((r, i) => ({ name: r.key, t: r.t, y: r.S[c],
        width: (1.2 + 3.6 * (runs.length - 1 - i) / (runs.length - 1)).toFixed(1) })), ax)).join('') + '</div>' +
      '<h2>The motions, one scale</h2>';
    runs.forEach((r, i) => {
      s += `<h3><span class="swatch" style="background:${color(i)}"></span> ` +
        `<a href="../runs/${r.key}.html">${r.key}</a> ${esc(r.data.label)}</h3>` +
        (r.data.figure ? filmHtml(r, 100, r.key) : '<p>No figure stored.</p>');
    });
    box.innerHTML = s;
  }

  // Loads each run's data file (a <script> element: file:// allows no
  // fetch), then draws the comparison in the keys' order.
  function loadCompare(box) {
    const keys = (box.dataset.runs || decodeURIComponent(location.hash.slice(1))).split(',')
      .map(k => k.trim()).filter(k => /^[0-9a-f]{12}$/.test(k))
      .filter((k, i, all) => all.indexOf(k) === i);
    let left = keys.length;
    const done = () => {
      if (--left > 0) return;
      drawCompare(box, keys.filter(k => runs[k]).map(k => decoded(k, runs[k])), keys.filter(k => !runs[k]));
    };
    if (!keys.length) { left = 1; done(); return; }
    for (const k of keys) {
      const el = document.createElement('script');
      el.src = `../runs/${k}.js`;
      el.onload = el.onerror = done;
      document.head.appendChild(el);
    }
  }

  // index.html: "All runs" has a box per row; a button opens the comparison of the ticked runs.
  function chooser(table, box) {
    box.innerHTML = '<button type="button">Compare the ticked runs</button> <span>0 ticked</span>';
    const ticked = () => Array.from(table.querySelectorAll('input:checked')).map(i => i.value);
    table.addEventListener('change', () => { box.querySelector('span').textContent = ticked().length + ' ticked'; });
    box.querySelector('button').addEventListener('click', () => {
      location.href = box.getAttribute('data-compare') + '#' + ticked().join(',');
    });
  }

  // The runs' data by key12 (the data file's name), as their files arrive (a test reads it too).
  const runs = window.jumpsweepRuns = {};
  const compareBox = document.getElementById('compare');
  window.jumpsweepRun = function (data) {
    const key = document.currentScript.src.replace(/^.*\//, '').replace(/\.js$/, '');
    runs[key] = data;
    if (!compareBox) drawRun(decoded(key, data));
  };
  if (compareBox) loadCompare(compareBox);
  const all = document.getElementById('all-runs');
  if (all) chooser(all, document.getElementById('chooser'));
})();
