// The sweep index's point slider (docs/explore.md): one slider per swept parameter for a grid,
// one over the points for a zip. The point's figure and the frequency-versus-parameter plot
// follow it. Data: the JSON in <script id="sweep-data">, written by chladni sweep.
"use strict";
(function () {
  const S = JSON.parse(document.getElementById("sweep-data").textContent);
  const $ = (id) => document.getElementById(id);
  const grid = S.combine === "grid";
  const axes = S.axes;
  const pick = axes.map(() => 0);  // grid: the chosen value index per axis
  let zipIndex = 0, lastAxis = axes.length - 1, mode = 1;
  const same = (a, b) => Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a), Math.abs(b));

  function current() {
    if (!grid) return S.points[zipIndex];
    return S.points.find((p) => p.values.every((v, a) => same(v, axes[a].values[pick[a]])));
  }
  function buildSliders() {
    const box = $("sweep-sliders");
    const make = (label, count, onInput) => {
      const row = document.createElement("div");
      row.innerHTML = `<label>${label} <input type="range" min="0" max="${count - 1}" step="1" value="0"></label> <b></b>`;
      row.querySelector("input").oninput = (e) => onInput(Number(e.target.value));
      box.appendChild(row);
      return row;
    };
    if (grid)
      axes.forEach((axis, a) => make(axis.name, axis.values.length, (k) => { pick[a] = k; lastAxis = a; show(); }));
    else make("point", S.points.length, (k) => { zipIndex = k; show(); });
    const modes = Math.max(...S.points.map((p) => p.modes.length));
    $("sweep-mode").innerHTML = Array.from({ length: modes }, (_, k) => `<option>${k + 1}</option>`).join("");
    $("sweep-mode").onchange = () => { mode = Number($("sweep-mode").value); show(); };
  }
  function labels() {
    const rows = $("sweep-sliders").children;
    if (grid) axes.forEach((axis, a) => (rows[a].querySelector("b").textContent = `${axis.name} = ${axis.values[pick[a]]}`));
    else rows[0].querySelector("b").textContent = axes.map((ax, a) => `${ax.name} = ${S.points[zipIndex].values[a]}`).join(", ");
  }
  // The points along the last axis moved, the other parameters held where the sliders are.
  function slice() {
    if (!grid) return S.points;
    return S.points.filter((p) => p.values.every((v, a) => a === lastAxis || same(v, axes[a].values[pick[a]])));
  }
  function plot(point) {
    const c = $("sweep-plot"), g = c.getContext("2d"), w = c.width, h = c.height, l = 60, b = 34;
    const pts = slice();
    const xs = pts.map((p) => (grid ? p.values[lastAxis] : p.point));
    const logX = grid && axes[lastAxis].values.every((v) => v > 0) &&
                 Math.max(...axes[lastAxis].values) / Math.min(...axes[lastAxis].values) >= 100;
    const tx = (x) => (logX ? Math.log10(x) : x);
    const fs = pts.flatMap((p) => p.modes.map((m) => m[0]));
    const [x0, x1] = [Math.min(...xs.map(tx)), Math.max(...xs.map(tx))];
    const [y0, y1] = [0, Math.max(...fs) * 1.05 || 1];
    const X = (x) => l + ((tx(x) - x0) / (x1 - x0 || 1)) * (w - l - 40);
    const Y = (y) => h - b - ((y - y0) / (y1 - y0)) * (h - b - 10);
    g.fillStyle = "#fff"; g.fillRect(0, 0, w, h);
    const tracks = new Map();
    pts.forEach((p, k) => p.modes.forEach(([f, t]) => {
      if (!tracks.has(t)) tracks.set(t, []);
      tracks.get(t).push([xs[k], f]);
    }));
    for (const [t, line] of tracks) {
      g.strokeStyle = `hsl(${(t * 67) % 360}, 60%, 45%)`; g.beginPath();
      line.forEach(([x, f], k) => (k ? g.lineTo(X(x), Y(f)) : g.moveTo(X(x), Y(f)))); g.stroke();
      g.fillStyle = g.strokeStyle;
      for (const [x, f] of line) g.fillRect(X(x) - 2, Y(f) - 2, 4, 4);
    }
    const px = grid ? point.values[lastAxis] : point.point;
    g.strokeStyle = "#000"; g.setLineDash([4, 3]); g.beginPath(); g.moveTo(X(px), 8); g.lineTo(X(px), h - b); g.stroke(); g.setLineDash([]);
    if (point.modes[mode - 1]) { g.strokeStyle = "#d00"; g.lineWidth = 2; g.beginPath(); g.arc(X(px), Y(point.modes[mode - 1][0]), 6, 0, 7); g.stroke(); g.lineWidth = 1; }
    g.fillStyle = "#333"; g.font = "12px sans-serif";
    g.fillText(grid ? axes[lastAxis].name + (logX ? " (log)" : "") : "point", w / 2, h - 8);
    g.fillText(`${y1.toPrecision(3)} Hz`, 4, 16); g.fillText("0", 40, h - b);
    xs.forEach((x) => g.fillText(String(x), X(x) - 8, h - b + 14));
  }
  function show() {
    const p = current();
    labels();
    if (!p) return;
    const m = p.modes[mode - 1];
    $("sweep-point").innerHTML = `point ${p.point}: mode ${mode}` + (m ? ` at ${m[0].toPrecision(6)} Hz (track ${m[1]})` : " not computed") +
      ` · <a href="${p.dir}/explore.html">explore this point</a> · <a href="${p.dir}/index.html">gallery</a>`;
    const img = $("sweep-figure");
    if (p.figure) { img.dataset.point = p.point; img.src = p.figure.replace("{mode}", String(mode).padStart(3, "0")); }
    else img.removeAttribute("src");
    plot(p);
  }
  window.chladniSweep = {
    points: () => S.points.map((p) => ({ point: p.point, values: p.values })),
    select(indices) {  // grid: one value index per axis; zip: [point index]
      if (grid) indices.forEach((k, a) => { pick[a] = k; $("sweep-sliders").children[a].querySelector("input").value = k; });
      else { zipIndex = indices[0]; $("sweep-sliders").children[0].querySelector("input").value = zipIndex; }
      show();
      return current() ? current().point : 0;
    },
    current: () => (current() ? current().point : 0),
    figureLoaded: () => { const i = $("sweep-figure"); return i.complete && i.naturalWidth > 0 ? Number(i.dataset.point) : 0; },
  };
  buildSliders(); show();
  document.body.dataset.state = "ready";
})();
