// The virtual Chladni experiment (docs/explore.md). Plain JavaScript, Canvas 2D, no network: the
// modal data comes from explore-data.js, loaded by a <script> tag before this one.
//
// Response: x(s) = Σ_k φ_k(s) φ_k(d) F / ((1 + 2iζ) λ_k − ω²), the modal method of
// `chladni drive` with structural damping (loss factor 2ζ) over the computed modes only, without
// the residual correction `chladni drive --method modal` adds by default for the modes left out.
"use strict";
(function () {
  const D = window.CHLADNI_EXPLORE;
  const H = D.header;
  const SX = H.sampling.sx, SY = H.sampling.sy, STRIDE = H.sampling.stride;
  const NX = H.lattice.nx, NY = H.lattice.ny, CELLS = SX * SY;
  const MODES = H.modes;
  const query = new URLSearchParams(window.location.search);
  const GRAINS = Math.max(100, Math.min(200000, Number(query.get("grains")) || 30000));
  const $ = (id) => document.getElementById(id);

  // ---- data ----
  function decode(text) {
    const raw = atob(text);
    const bytes = new Uint8Array(raw.length);
    for (let k = 0; k < raw.length; ++k) bytes[k] = raw.charCodeAt(k);
    return new Float32Array(bytes.buffer);
  }
  const all = decode(D.data);
  const mask = all.subarray(0, CELLS), mass = all.subarray(CELLS, 2 * CELLS);
  const phi = MODES.map((m, k) => all.subarray(CELLS * (k + 2), CELLS * (k + 3)));
  const freeCells = [];
  for (let s = 0; s < CELLS; ++s) if (mask[s] === 1) freeCells.push(s);
  const positive = MODES.filter((m) => !m.zero_mode && m.frequency_hz > 0);
  const F_LO = positive.length ? positive[0].frequency_hz : 1;
  const F_HI = MODES[MODES.length - 1].frequency_hz;
  const F_MIN = F_LO * 0.75, F_MAX = Math.max(F_HI * 1.05, F_LO * 1.5);

  // ---- state ----
  const state = { drive: 0, f: 0, zeta: H.damping.zeta, mode: 0, showAmp: false };
  const field = { re: new Float64Array(CELLS), im: new Float64Array(CELLS),
                  amp: new Float64Array(CELLS), max: 0 };
  let view = new Float64Array(CELLS);  // what moves the sand, scaled to max 1
  const grains = { x: new Float32Array(GRAINS), y: new Float32Array(GRAINS) };

  // ---- geometry: fractions, lattice columns, samples ----
  const fracOf = (a, b) => [SX > 1 ? (a * STRIDE) / (NX - 1) : 0, SY > 1 ? (b * STRIDE) / (NY - 1) : 0];
  // The free sample nearest to fractions (fx, fy) of the lattice, as `chladni drive --at` picks
  // the free node nearest to them (ties to the lower index, as there).
  function nearestFree(fx, fy) {
    const ti = fx * (NX - 1), tj = fy * (NY - 1);
    let best = -1, bestD = Infinity;
    for (const s of freeCells) {
      const di = (s % SX) * STRIDE - ti, dj = Math.floor(s / SX) * STRIDE - tj;
      const d = Math.hypot(di, dj);
      if (d < bestD - 1e-12) { best = s; bestD = d; }
    }
    return best;
  }

  // ---- the response ----
  function modalCoefficients(f, zeta, drive) {
    const w2 = (2 * Math.PI * f) ** 2;
    return MODES.map((m, k) => {
      const load = H.force * phi[k][drive];
      const dr = m.eigenvalue - w2, di = 2 * zeta * m.eigenvalue;  // (1 + 2iζ)λ − ω²
      const n = dr * dr + di * di;
      return [(load * dr) / n, (-load * di) / n];
    });
  }
  function computeField() {
    const c = modalCoefficients(state.f, state.zeta, state.drive);
    field.re.fill(0); field.im.fill(0);
    c.forEach(([cr, ci], k) => {
      const p = phi[k];
      for (let s = 0; s < CELLS; ++s) { field.re[s] += cr * p[s]; field.im[s] += ci * p[s]; }
    });
    field.max = 0;
    for (let s = 0; s < CELLS; ++s) {
      field.amp[s] = Math.hypot(field.re[s], field.im[s]);
      if (field.amp[s] > field.max) field.max = field.amp[s];
    }
  }
  function driveResponse(f) {
    let re = 0, im = 0;
    modalCoefficients(f, state.zeta, state.drive).forEach(([cr, ci], k) => {
      re += cr * phi[k][state.drive]; im += ci * phi[k][state.drive];
    });
    return Math.hypot(re, im);
  }
  // chladni drive's bound on ‖x_exact − x‖_M for the modes left out (modal_response.hpp, no
  // residual terms): ‖f_left‖_{M⁻¹} / min_{λ≥λ_N} |(1 + 2iζ)λ − ω²|, with
  // ‖f_left‖²_{M⁻¹} = F²/M_dd − Σ_k (F φ_k(d))² for a point force F at d.
  function truncation() {
    const md = mass[state.drive];
    if (!(md > 0)) return null;
    let left = (H.force * H.force) / md;
    for (const p of phi) left -= (H.force * p[state.drive]) ** 2;
    const w2 = (2 * Math.PI * state.f) ** 2, z = state.zeta;
    const top = MODES[MODES.length - 1].eigenvalue, l = Math.max(top, w2 / (1 + 4 * z * z));
    const bound = Math.sqrt(Math.max(left, 0)) / Math.hypot(l - w2, 2 * z * l);
    let norm = 0;
    for (let s = 0; s < CELLS; ++s) norm += mass[s] * field.amp[s] ** 2;
    norm = Math.sqrt(norm * STRIDE * STRIDE);  // over the samples; exact when every node is one
    return { bound, relative: bound / norm, exact_norm: STRIDE === 1 };
  }
  function updateView() {
    const src = state.mode ? phi[state.mode - 1].map(Math.abs) : field.amp;
    let max = 0;
    for (let s = 0; s < CELLS; ++s) max = Math.max(max, src[s]);
    view = Float64Array.from(src, (v, s) => (mask[s] === 0 || max === 0 ? 0 : v / max));
  }

  // ---- sand: kicked in proportion to the local amplitude, at rest where the sheet is still ----
  function sample(a, b) {
    const a0 = Math.min(Math.floor(a), SX - 2), b0 = Math.min(Math.floor(b), SY - 2);
    const fa = a - a0, fb = b - b0, s = b0 * SX + a0;
    return (1 - fb) * ((1 - fa) * view[s] + fa * view[s + 1]) +
           fb * ((1 - fa) * view[s + SX] + fa * view[s + SX + 1]);
  }
  const onSheet = (a, b) => a >= 0 && b >= 0 && a <= SX - 1 && b <= SY - 1 &&
                            mask[Math.round(b) * SX + Math.round(a)] !== 0;
  function resetSand() {
    for (let g = 0; g < GRAINS; ++g) {
      do { grains.x[g] = Math.random() * (SX - 1); grains.y[g] = Math.random() * (SY - 1); }
      while (!onSheet(grains.x[g], grains.y[g]));
    }
  }
  // A grain hops a random step in proportion to the local amplitude, up to KICK samples at an
  // antinode. Where the amplitude is below REST of its maximum it stays: the plate there does not
  // accelerate faster than gravity, so it cannot throw the grain.
  const KICK = Math.max(3, Math.max(SX, SY) / 8), REST = 0.05;
  function stepSand(steps) {
    for (let n = 0; n < steps; ++n)
      for (let g = 0; g < GRAINS; ++g) {
        const a = grains.x[g], b = grains.y[g], v = sample(a, b);
        if (v < REST) continue;
        const k = KICK * v;
        const na = a + k * (2 * Math.random() - 1), nb = b + k * (2 * Math.random() - 1);
        if (onSheet(na, nb)) { grains.x[g] = na; grains.y[g] = nb; }
      }
  }
  function sandStats() {
    let atGrains = 0, sheet = 0;
    for (let g = 0; g < GRAINS; ++g) atGrains += sample(grains.x[g], grains.y[g]);
    for (const s of freeCells) sheet += view[s];
    return sheet > 0 ? atGrains / GRAINS / (sheet / freeCells.length) : 0;
  }

  // ---- drawing ----
  const sheet = $("sheet"), overlay = $("overlay");
  const SIDE = 600, PAD = 14;
  const scale = (SIDE - 2 * PAD) / Math.max(SX - 1, SY - 1, 1);
  const W = Math.round((SX - 1) * scale + 2 * PAD), HT = Math.round((SY - 1) * scale + 2 * PAD);
  for (const c of [sheet, overlay]) { c.width = W; c.height = HT; }
  $("stage").style.width = W + "px"; $("stage").style.height = HT + "px";
  const ctx = sheet.getContext("2d"), octx = overlay.getContext("2d");
  const image = ctx.createImageData(W, HT);
  const toPx = (a, b) => [PAD + a * scale, HT - PAD - b * scale];
  const toSample = (x, y) => [(x - PAD) / scale, (HT - PAD - y) / scale];

  // The sample nearest to each pixel (-1 off the sheet), found once.
  const pixelCell = new Int32Array(W * HT).fill(-1);
  for (let y = 0; y < HT; ++y)
    for (let x = 0; x < W; ++x) {
      const [a, b] = toSample(x + 0.5, y + 0.5);
      if (onSheet(a, b)) pixelCell[y * W + x] = Math.round(b) * SX + Math.round(a);
    }
  function fillPixels(colour) {
    const px = image.data;
    for (let p = 0; p < W * HT; ++p) {
      const s = pixelCell[p], o = 4 * p;
      const [r, g, bl] = s < 0 ? [250, 250, 250] : colour(s);
      px[o] = r; px[o + 1] = g; px[o + 2] = bl; px[o + 3] = 255;
    }
  }
  // |x| in the seed's reversed gray, interpolated between samples; drawn once per change.
  const ampImage = ctx.createImageData(W, HT);
  function paintAmplitude() {
    const px = ampImage.data;
    for (let y = 0; y < HT; ++y)
      for (let x = 0; x < W; ++x) {
        const o = 4 * (y * W + x), [a, b] = toSample(x + 0.5, y + 0.5);
        const t = pixelCell[y * W + x] < 0 ? 250 : 255 * (1 - sample(a, b));
        px[o] = t; px[o + 1] = t; px[o + 2] = t; px[o + 3] = 255;
      }
  }
  function drawAmplitude() { ctx.putImageData(ampImage, 0, 0); }
  function drawSand(background) {
    fillPixels(background);
    const px = image.data;
    for (let g = 0; g < GRAINS; ++g) {
      const [x, y] = toPx(grains.x[g], grains.y[g]);
      const o = 4 * ((Math.round(y) | 0) * W + (Math.round(x) | 0));
      if (o < 0 || o >= px.length) continue;
      px[o] = 246; px[o + 1] = 232; px[o + 2] = 190;
    }
    ctx.putImageData(image, 0, 0);
  }
  const PLATE = [43, 47, 56];
  function diverging(t) {  // t in [-1, 1]: blue, white, red
    const u = Math.max(-1, Math.min(1, t));
    return u < 0 ? [255 * (1 + u) + 33 * -u, 255 * (1 + u) + 102 * -u, 255 * (1 + u) + 172 * -u]
                 : [255 * (1 - u) + 178 * u, 255 * (1 - u) + 24 * u, 255 * (1 - u) + 43 * u];
  }
  let modeMax = 1;
  function drawFrame(time) {
    if (state.showAmp && !state.mode) return drawAmplitude();
    if (!state.mode) return drawSand(() => PLATE);
    // x·sin(ωt), slowed to one period per 1.5 s so the eye can follow it.
    const p = phi[state.mode - 1], wave = Math.sin((2 * Math.PI * time) / 1500);
    drawSand((s) => diverging((p[s] / modeMax) * wave * 0.9).map((v) => v * 0.55));
  }

  // ---- the scene: fixed nodes, marked nodes (anchors, wire), drive point, probes ----
  const MARK_STYLE = { spring: ["#e03030", "anchor spring"], wire: ["#f39c12", "wire ring"],
                       tied: ["#3b7dd8", "tied to a fixed edge (or corner tie)"] };
  function drawScene() {
    octx.clearRect(0, 0, W, HT);
    const legend = [];
    let fixed = 0;
    octx.fillStyle = "#3b7dd8";
    for (let s = 0; s < CELLS; ++s)
      if (mask[s] === 2) {
        const [x, y] = toPx(s % SX, Math.floor(s / SX));
        octx.fillRect(x - 1.5, y - 1.5, 3, 3); ++fixed;
      }
    if (fixed) legend.push(["#3b7dd8", `fixed nodes (${fixed} samples)`]);
    for (const [tag, points] of Object.entries(H.marks)) {
      const [colour, name] = MARK_STYLE[tag] || ["#9b59b6", tag];
      octx.strokeStyle = colour; octx.fillStyle = colour; octx.lineWidth = 2;
      for (const [fx, fy] of points) {
        const [x, y] = toPx((fx * (NX - 1)) / STRIDE, (fy * (NY - 1)) / STRIDE);
        octx.beginPath();
        if (tag === "wire" || tag === "tied") octx.fillRect(x - 2, y - 2, 4, 4);
        else { octx.arc(x, y, 5, 0, 2 * Math.PI); octx.stroke(); }
      }
      legend.push([colour, `${name} (${points.length})`]);
    }
    H.probes.forEach(([fx, fy], k) => {
      const s = nearestFree(fx, fy);
      const [x, y] = toPx(s % SX, Math.floor(s / SX));
      octx.fillStyle = "#19c3d4"; octx.beginPath();
      octx.moveTo(x, y - 6); octx.lineTo(x + 6, y); octx.lineTo(x, y + 6); octx.lineTo(x - 6, y);
      octx.fill(); octx.fillText(`probe ${k + 1}`, x + 8, y - 4);
    });
    if (H.probes.length) legend.push(["#19c3d4", "probes"]);
    const [dx, dy] = toPx(state.drive % SX, Math.floor(state.drive / SX));
    octx.strokeStyle = "#ffd400"; octx.lineWidth = 3; octx.beginPath();
    octx.arc(dx, dy, 8, 0, 2 * Math.PI); octx.moveTo(dx - 12, dy); octx.lineTo(dx + 12, dy);
    octx.moveTo(dx, dy - 12); octx.lineTo(dx, dy + 12); octx.stroke();
    legend.push(["#ffd400", "drive point"]);
    $("legend").innerHTML = legend.map(([c, t]) =>
      `<span class="key" style="background:${c}"></span>${t}`).join("");
  }

  // ---- frequency response at the drive point ----
  const frfCanvas = $("frf"), fctx = frfCanvas.getContext("2d");
  let frfCurve = [];
  function computeFrf() {
    const fs = [];
    for (let k = 0; k <= 700; ++k) fs.push(F_MIN + ((F_MAX - F_MIN) * k) / 700);
    for (const m of positive) if (m.frequency_hz <= F_MAX) fs.push(m.frequency_hz);
    fs.sort((a, b) => a - b);
    frfCurve = fs.map((f) => [f, driveResponse(f)]);
  }
  // Round steps for axis ticks: 1, 2 or 5 times a power of ten, about `count` of them.
  function niceTicks(lo, hi, count) {
    const raw = (hi - lo) / Math.max(count, 1), p = 10 ** Math.floor(Math.log10(raw || 1));
    const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) || raw;
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push(v);
    return out;
  }
  const tickText = (v) => Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0)
    ? v.toExponential(0).replace("e+", "e") : Number(v.toPrecision(3)).toString();
  function drawFrf() {
    const w = frfCanvas.width, h = frfCanvas.height, l = 58, b = 30, top = 18;
    const ys = frfCurve.map(([, a]) => Math.log10(Math.max(a, 1e-300)));
    const lo = Math.floor(Math.min(...ys)), hi = Math.ceil(Math.max(...ys) + 0.05);
    const X = (f) => l + ((f - F_MIN) / (F_MAX - F_MIN)) * (w - l - 8);
    const Y = (y) => h - b - ((y - lo) / (hi - lo || 1)) * (h - b - top);
    fctx.clearRect(0, 0, w, h);
    fctx.fillStyle = "#fff"; fctx.fillRect(0, 0, w, h);
    fctx.font = "10px sans-serif"; fctx.fillStyle = "#333"; fctx.strokeStyle = "#e4e4e4";
    // amplitude axis: decades, labelled with their values in metres
    const every = Math.max(1, Math.ceil((hi - lo) / 5));
    fctx.textAlign = "right";
    for (let d = lo; d <= hi; d += every) {
      fctx.beginPath(); fctx.moveTo(l, Y(d)); fctx.lineTo(w - 8, Y(d)); fctx.stroke();
      fctx.fillText(tickText(10 ** d), l - 4, Y(d) + 3);
    }
    // frequency axis: round ticks in Hz
    fctx.textAlign = "center";
    for (const f of niceTicks(F_MIN, F_MAX, 6)) {
      fctx.beginPath(); fctx.moveTo(X(f), h - b); fctx.lineTo(X(f), h - b + 4); fctx.strokeStyle = "#333"; fctx.stroke();
      fctx.fillText(tickText(f), X(f), h - b + 14);
    }
    fctx.strokeStyle = "#f0b0b0";
    for (const m of positive) { fctx.beginPath(); fctx.moveTo(X(m.frequency_hz), top); fctx.lineTo(X(m.frequency_hz), h - b); fctx.stroke(); }
    fctx.strokeStyle = "#1f5fbf"; fctx.lineWidth = 1.5; fctx.beginPath();
    frfCurve.forEach(([f], k) => (k ? fctx.lineTo(X(f), Y(ys[k])) : fctx.moveTo(X(f), Y(ys[k]))));
    fctx.stroke(); fctx.lineWidth = 1;
    fctx.strokeStyle = "#333"; fctx.beginPath(); fctx.moveTo(l, top); fctx.lineTo(l, h - b); fctx.lineTo(w - 8, h - b); fctx.stroke();
    fctx.strokeStyle = "#222"; fctx.beginPath(); fctx.moveTo(X(state.f), top); fctx.lineTo(X(state.f), h - b); fctx.stroke();
    fctx.fillText("frequency [Hz]", (l + w) / 2, h - 3);
    fctx.textAlign = "left";
    fctx.fillText("|x| at the drive point [m], log scale; red: eigenfrequencies", l, 11);
  }

  // ---- controls ----
  // A frequency typed in the field: a positive decimal number with a point. Anything else is
  // refused with a message next to the field, and the last valid frequency stays in force
  // (a browser's number field would read "0,0165" as 165 or "abc" as nothing).
  const TRUNCATION_WARNING = 0.2;
  function parseFrequency(text) {
    const t = String(text).trim();
    if (t === "") return { error: "enter a frequency in Hz" };
    if (/^[+-]?\d+,\d+$/.test(t))
      return { error: `write the decimal separator as a point: ${t.replace(",", ".")}` };
    if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) return { error: `'${t}' is not a number` };
    const hz = Number(t);
    if (!(hz > 0) || !Number.isFinite(hz)) return { error: "the frequency must be above 0 Hz" };
    return { hz };
  }
  function frequencyError(text) {
    $("freqError").textContent = text ? `${text}; still ${fmt(state.f)} Hz` : "";
    $("freqNum").classList.toggle("invalid", !!text);
  }
  const fmt = (v) => Number(v).toPrecision(6).replace(/\.?0+$/, "");
  const sliderOf = (f) => Math.round(((f - F_MIN) / (F_MAX - F_MIN)) * 10000);
  function layoutTicks() {
    $("ticks").innerHTML = "";
    for (const m of positive) {
      if (m.frequency_hz > F_MAX) continue;
      const t = document.createElement("span");
      t.style.left = `${(100 * (m.frequency_hz - F_MIN)) / (F_MAX - F_MIN)}%`;
      t.title = `mode ${m.mode}: ${fmt(m.frequency_hz)} Hz`;
      t.onclick = () => api.setFrequency(m.frequency_hz);
      $("ticks").appendChild(t);
    }
  }
  function describeModes() {
    const rows = MODES.map((m) => {
      const mates = MODES.filter((o) => o.cluster === m.cluster).map((o) => o.mode);
      const pair = mates.length > 1 ? ` · ${mates.length === 2 ? "pair" : "×" + mates.length} ${mates.join("+")}` : "";
      return `<tr data-mode="${m.mode}"><td>${m.mode}</td><td>${fmt(m.frequency_hz)} Hz</td>` +
             `<td>${m.zero_mode ? "zero mode" : ""}${pair}</td></tr>`;
    });
    $("modes").innerHTML = `<table>${rows.join("")}</table>`;
    for (const tr of $("modes").querySelectorAll("tr"))
      tr.onclick = () => api.showMode(Number(tr.dataset.mode));
  }
  function modeNote() {
    if (!state.mode) return "Pick a mode to see its figure and its vibration x·sin(ωt).";
    const m = MODES[state.mode - 1];
    const mates = MODES.filter((o) => o.cluster === m.cluster).map((o) => o.mode);
    let t = `Mode ${m.mode}: ${fmt(m.frequency_hz)} Hz, λ = ${fmt(m.eigenvalue)}; animated as x·sin(ωt).`;
    if (mates.length > 1)
      t += ` It is one of ${mates.length === 2 ? "a pair" : mates.length + " modes"} with one ` +
           `repeated eigenvalue (modes ${mates.join(", ")}): any combination of them is a mode too; ` +
           `shown is the ${H.basis || "canonical"} basis.`;
    return t;
  }
  function describeDrive() {
    const [fx, fy] = fracOf(state.drive % SX, Math.floor(state.drive / SX));
    if (H.lattice.kind === "mesh") {  // a mesh's point in metres: chladni drive --at X,Y
      const [x0, y0] = H.lattice.origin, h = H.lattice.spacing;
      $("atText").textContent = `(${fx.toFixed(4)}, ${fy.toFixed(4)}) = x ${(x0 + fx * (NX - 1) * h).toPrecision(4)} m, ` +
        `y ${(y0 + fy * (NY - 1) * h).toPrecision(4)} m`;
    } else {
      $("atText").textContent = `(${fx.toFixed(4)}, ${fy.toFixed(4)}) = lattice node ` +
        `(${1 + (state.drive % SX) * STRIDE}, ${1 + Math.floor(state.drive / SX) * STRIDE})`;
    }
    const top = MODES[MODES.length - 1];
    $("status").innerHTML = `|x| at the drive point: <b>${driveResponse(state.f).toPrecision(5)}</b> ` +
      `(force ${H.force} N). Superposes all ${MODES.length} computed modes (up to ${fmt(top.frequency_hz)} Hz); ` +
      `modes above them are left out (see below).`;
    truncationText();
    $("sandText").textContent = `${GRAINS} grains; sand ratio ${sandStats().toFixed(3)} ` +
      `(mean amplitude at the grains / over the sheet); ${fps.toFixed(0)} frames/s`;
  }
  // A modal figure superposes the computed modes only. A point force also has a local field
  // (the stiffness of the sheet right at the drive point) that lies in the modes left out: the
  // bound measures it. It matters only where it is a sizeable part of the figure.
  function truncationText() {
    const t = truncation();
    const el = $("truncation");
    if (!t) {
      el.className = ""; el.textContent = "(No truncation bound: the mass matrix is not lumped.)";
      return;
    }
    const pct = (100 * t.relative).toPrecision(2);
    const what = `What the ${MODES.length} modes leave out (a point force's local field, carried by ` +
      `the modes above them): at most ${t.exact_norm ? "" : "about "}${pct} % of the response ` +
      `(‖x_exact − x‖_M ≤ ${t.bound.toPrecision(3)}).`;
    const off = t.relative > TRUNCATION_WARNING;
    el.className = off ? "off" : "";
    el.textContent = off
      ? `Warning: this figure may be off here. ${what} Drive nearer a resonance, or run chladni drive ` +
        `(its residual correction adds the missing part) or ask for more modes (--modes).`
      : `${what} The figure is faithful.`;
  }
  function shareLink() {
    const [fx, fy] = fracOf(state.drive % SX, Math.floor(state.drive / SX));
    const q = state.mode ? `?mode=${state.mode}`
                         : `?f=${fmt(state.f)}&at=${fx.toFixed(4)},${fy.toFixed(4)}&zeta=${fmt(state.zeta)}`;
    $("share").href = q; $("share").textContent = "explore.html" + q;
    try { history.replaceState(null, "", q); } catch (e) { /* some browsers refuse on file:// */ }
  }

  // ---- one change of state: field, sand's driver, plots, text ----
  function refresh(frfToo) {
    computeField();
    if (frfToo) computeFrf();
    if (state.mode) modeMax = phi[state.mode - 1].reduce((m, v) => Math.max(m, Math.abs(v)), 0) || 1;
    updateView();
    paintAmplitude();
    $("freq").value = sliderOf(state.f); $("freqNum").value = fmt(state.f);
    $("zeta").value = Math.log10(state.zeta); $("zetaNum").value = fmt(state.zeta);
    for (const tr of $("modes").querySelectorAll("tr")) tr.classList.toggle("on", Number(tr.dataset.mode) === state.mode);
    $("modeNote").textContent = modeNote();
    $("colorbar").style.display = state.showAmp && !state.mode ? "block" : "none";
    drawColorbar(); drawScene(); drawFrf(); describeDrive(); shareLink();
  }
  function drawColorbar() {
    const c = $("colorbar").getContext("2d"), w = $("colorbar").width;
    for (let x = 0; x < w - 20; ++x) { const t = 255 * (1 - x / (w - 20)); c.fillStyle = `rgb(${t},${t},${t})`; c.fillRect(x, 0, 1, 20); }
    c.fillStyle = "#fafafa"; c.fillRect(0, 20, w, 26); c.fillStyle = "#333"; c.font = "12px sans-serif";
    c.fillText("0 (still)", 0, 36); c.fillText(`|x| = ${field.max.toPrecision(4)} (max)`, w - 170, 36);
  }

  const api = {
    amplitudeAt(x, y) { const s = nearestFree(x, y); return s < 0 ? 0 : field.amp[s]; },
    setDrive(x, y) { const s = nearestFree(x, y); if (s >= 0) state.drive = s; state.mode = 0; refresh(true); },
    setFrequency(hz) {
      const f = Number(hz);
      if (!(Number.isFinite(f) && f > 0)) return false;
      state.f = f; state.mode = 0; frequencyError(""); refresh(false); return true;
    },
    // The field's text as the page reads it: the frequency, or the reason it is refused.
    parseFrequency(text) { return parseFrequency(text); },
    setZeta(z) { state.zeta = Math.max(1e-6, Number(z)); state.mode = 0; refresh(true); },
    showMode(n) { state.mode = Math.max(1, Math.min(MODES.length, n | 0)); refresh(false); },
    showAmplitude(on) { state.showAmp = !!on; $("showAmp").checked = state.showAmp; refresh(false); },
    modes() { return MODES.map((m) => ({ mode: m.mode, frequency_hz: m.frequency_hz, eigenvalue: m.eigenvalue,
                                        cluster: m.cluster, multiplicity: m.multiplicity })); },
    sandStats,
    resetSand() { resetSand(); },
    step(n) { stepSand(n || 1); },
    field() { return Array.from(view); },
    state() { const [fx, fy] = fracOf(state.drive % SX, Math.floor(state.drive / SX));
              return { f: state.f, zeta: state.zeta, at: [fx, fy], mode: state.mode, grains: GRAINS,
                       samples: [SX, SY], stride: STRIDE }; },
    fps() { return fps; },
    truncation,
    massAt(x, y) { const s = nearestFree(x, y); return s < 0 ? 0 : mass[s]; },
  };
  window.chladni = api;

  // ---- wiring ----
  $("freq").oninput = () => api.setFrequency(F_MIN + ((F_MAX - F_MIN) * Number($("freq").value)) / 10000);
  $("freqNum").onchange = () => {
    const p = parseFrequency($("freqNum").value);
    if (p.error) frequencyError(p.error); else api.setFrequency(p.hz);
  };
  $("zeta").oninput = () => api.setZeta(10 ** Number($("zeta").value));
  $("zetaNum").onchange = () => api.setZeta($("zetaNum").value);
  $("showAmp").onchange = () => api.showAmplitude($("showAmp").checked);
  $("resetSand").onclick = resetSand;
  $("driveView").onclick = () => { state.mode = 0; refresh(false); };
  overlay.onclick = (e) => {
    const r = overlay.getBoundingClientRect(), [a, b] = toSample(e.clientX - r.left, e.clientY - r.top);
    api.setDrive(Math.min(1, Math.max(0, (a * STRIDE) / (NX - 1))), Math.min(1, Math.max(0, (b * STRIDE) / (NY - 1))));
  };

  // The first view sits at a resonance the drive point excites well, so that the sand traces
  // that mode's nodal lines at once: among the modes of the middle of the spectrum, the one
  // whose shape is largest at the drive point (relative to its own maximum); a point on a mode's
  // nodal line would excite it hardly at all. Single modes are preferred to repeated ones.
  function firstResonance(drive) {
    if (!positive.length) return MODES[0].frequency_hz || 1;
    const from = Math.floor(positive.length / 4), to = Math.max(from + 1, Math.ceil((3 * positive.length) / 4));
    let best = positive[Math.floor((positive.length - 1) / 2)], score = -1;
    for (const m of positive.slice(from, to)) {
      const p = phi[m.mode - 1];
      let max = 0;
      for (let s = 0; s < CELLS; ++s) max = Math.max(max, Math.abs(p[s]));
      // A single mode draws its own lines; a pair draws whichever combination the point excites.
      const here = (max > 0 ? Math.abs(p[drive]) / max : 0) * (m.multiplicity > 1 ? 0.6 : 1);
      if (here > score + 1e-9) { score = here; best = m; }
    }
    return best.frequency_hz;
  }
  function initialState() {
    const at = (query.get("at") || "").split(",").map(Number);
    const start = H.drive.at || [0.3, 0.7];
    const [fx, fy] = at.length === 2 && at.every(Number.isFinite) ? at : start;
    state.drive = nearestFree(fx, fy);
    state.f = Number(query.get("f")) || H.drive.frequency_hz || firstResonance(state.drive);
    state.zeta = Number(query.get("zeta")) || H.damping.zeta;
    const mode = Number(query.get("mode"));
    state.mode = mode >= 1 && mode <= MODES.length ? mode : 0;
  }
  let fps = 0, frames = 0, since = performance.now();
  function loop(time) {
    stepSand(3); drawFrame(time);
    ++frames;
    if (time - since > 1000) { fps = (frames * 1000) / (time - since); frames = 0; since = time; describeDrive(); }
    requestAnimationFrame(loop);
  }
  const sampling = H.lattice.kind === "mesh"
    ? `${SX} × ${SY} points of the mesh '${H.lattice.name}' (its linear field on each triangle)`
    : STRIDE === 1 ? `every node of the ${NX} × ${NY} lattice '${H.lattice.name}'`
    : `every ${STRIDE}th node of the ${NX} × ${NY} lattice '${H.lattice.name}' (${SX} × ${SY} samples, for display)`;
  $("about").textContent = `${H.kind === "drive" ? "Driven response" : "Modes"} of ${H.scenario}: ` +
    `${MODES.length} modes, mass-normalised, sampled at ${sampling}. Damping: structural, loss factor 2ζ, ` +
    `as chladni drive. ${H.note || ""}`;
  initialState(); describeModes(); layoutTicks(); resetSand(); refresh(true);
  drawFrame(0);
  document.body.dataset.state = "ready";
  requestAnimationFrame(loop);
})();
