// A small SVG line plot: stacked panels sharing the time axis, each with its own y axis.
// Written here (no library): a few thousand points per series, drawn once per run.

const SVG_NS = "http://www.w3.org/2000/svg";

function el(name, attrs = {}, parent = null) {
  const node = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  if (parent) parent.appendChild(node);
  return node;
}

// About `count` round tick values (1, 2 or 5 times a power of ten) covering [lo, hi].
export function niceTicks(lo, hi, count = 5) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw);
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) {
    ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  }
  return ticks;
}

function extent(values) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of values) {
    if (v === null || !Number.isFinite(v)) continue;
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  if (lo === Infinity) return [0, 1];
  if (lo === hi) return [lo - 1, hi + 1];
  const pad = (hi - lo) * 0.05;
  return [lo - pad, hi + pad];
}

// A polyline path, broken where a value is null (not finite in the archive).
function pathData(ts, vs, x, y) {
  let d = "";
  let pen = false;
  for (let i = 0; i < ts.length; i++) {
    const v = vs[i];
    if (v === null || !Number.isFinite(v)) { pen = false; continue; }
    d += `${pen ? "L" : "M"}${x(ts[i]).toFixed(1)},${y(v).toFixed(1)}`;
    pen = true;
  }
  return d;
}

const fmt = (v) => Number(v.toPrecision(6)).toString();

/**
 * Draw `panels` into `container` (its content is replaced).
 * panels: [{ label: "speed [r/min]", lines: [{ name, colour, width?, t: [...], v: [...] }] }]
 * Returns the SVG element; each line is a <path class="series" data-series=name data-points=n>.
 */
export function stackedPlot(container, panels, { width = 1000, panelHeight = 200, xLabel = "time [s]" } = {}) {
  const margin = { left: 70, right: 170, top: 10, bottom: 40 };
  const gap = 20;
  const height = margin.top + panels.length * panelHeight + (panels.length - 1) * gap + margin.bottom;
  const svg = el("svg", { viewBox: `0 0 ${width} ${height}`, role: "img" });
  const allT = panels.flatMap((p) => p.lines.flatMap((l) => l.t));
  const [t0, t1] = allT.length ? [Math.min(...allT), Math.max(...allT)] : [0, 1];
  const plotW = width - margin.left - margin.right;
  const x = (t) => margin.left + ((t - t0) / (t1 - t0 || 1)) * plotW;
  panels.forEach((panel, k) => {
    const top = margin.top + k * (panelHeight + gap);
    const [lo, hi] = extent(panel.lines.flatMap((l) => l.v));
    const y = (v) => top + panelHeight - ((v - lo) / (hi - lo)) * panelHeight;
    const g = el("g", { class: "panel", "data-panel": panel.label }, svg);
    const grid = el("g", { class: "grid" }, g);
    const axis = el("g", { class: "axis" }, g);
    for (const v of niceTicks(lo, hi, 6)) {
      el("line", { x1: margin.left, x2: margin.left + plotW, y1: y(v), y2: y(v) }, grid);
      el("text", { x: margin.left - 6, y: y(v) + 4, "text-anchor": "end" }, axis).textContent = fmt(v);
    }
    for (const t of niceTicks(t0, t1, 8)) {
      el("line", { x1: x(t), x2: x(t), y1: top, y2: top + panelHeight }, grid);
      if (k === panels.length - 1) {
        el("text", { x: x(t), y: top + panelHeight + 16, "text-anchor": "middle" }, axis).textContent = fmt(t);
      }
    }
    const label = el("text", { transform: `translate(16 ${top + panelHeight / 2}) rotate(-90)`, "text-anchor": "middle" }, axis);
    label.textContent = panel.label;
    el("rect", { class: "frame", x: margin.left, y: top, width: plotW, height: panelHeight }, g);
    const legend = el("g", { class: "legend" }, g);
    panel.lines.forEach((line, j) => {
      el("path", {
        class: "series", d: pathData(line.t, line.v, x, y), fill: "none", stroke: line.colour,
        "stroke-width": line.width ?? 1.3, "data-series": line.name, "data-points": line.t.length,
      }, g);
      const ly = top + 14 + j * 18;
      el("line", { x1: margin.left + plotW + 12, x2: margin.left + plotW + 34, y1: ly - 4, y2: ly - 4, stroke: line.colour, "stroke-width": 2 }, legend);
      el("text", { x: margin.left + plotW + 40, y: ly }, legend).textContent = line.name;
    });
    if (k === panels.length - 1) {
      el("text", { x: margin.left + plotW / 2, y: top + panelHeight + 34, "text-anchor": "middle" }, axis).textContent = xLabel;
    }
  });
  container.replaceChildren(svg);
  return svg;
}
