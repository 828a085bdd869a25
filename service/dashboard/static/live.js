// The live stream panel: a stream's surface signals, its estimated bit speed with its band,
// the severity over its window and the advice, redrawn as the stream's events (SSE) come.
// Its own module: app.js hands it the page's config (units) and index.html its section.
import { node as h } from "./dom.js";
import { stackedPlot } from "./plot.js";

const WINDOW_S = 30; // the plot shows the stream's last 30 s
const DRAW_EVERY_MS = 200; // at most five redraws a second, however fast the batches come
const LIST_EVERY_MS = 5000;

let config = null;
let live = null; // the stream watched: its events' series and its source

const $ = (sel) => document.querySelector(sel);

const unit = (kind) => config.units[kind].unit;
const shown = (kind, si) => si * config.units[kind].per_si;
const num = (v, digits = 3) => (v === null || v === undefined ? "-" : Number(Number(v).toPrecision(digits)).toString());
const signed = (v, digits = 3) => (v === null || v === undefined ? "-" : `${v > 0 ? "+" : ""}${num(v, digits)}`);

function panel() {
  return h("section", { id: "live-panel-body" },
    h("h2", {}, "Live stream ", h("span", { id: "live-title", class: "muted" })),
    h("form", { id: "live-form", onsubmit: (e) => { e.preventDefault(); watch($("#live-id").value.trim()); } },
      h("label", {}, "stream ", h("input", { id: "live-id", size: "18", placeholder: "id", required: "" })),
      h("button", { id: "live-watch", type: "submit" }, "Watch"),
      h("span", { id: "live-status", class: "muted", role: "status" })),
    h("table", { id: "live-streams" },
      h("thead", {}, h("tr", {}, ...["stream", "string", "rate [Hz]", "samples used", "SSI", ""].map((t) => h("th", {}, t)))),
      h("tbody")),
    h("p", { id: "live-severity", class: "muted" }),
    h("p", { id: "live-stick", class: "muted" }),
    h("p", { id: "live-advice" }),
    h("div", { id: "live-plot" }, h("p", { class: "muted" }, "Watch an open stream to plot it as its samples come.")));
}

async function listStreams() {
  let streams = [];
  try {
    const r = await fetch("/v1/streams");
    if (r.ok) streams = await r.json();
  } catch { return; } // the server away for a moment: the next round lists them
  const body = $("#live-streams tbody");
  body.replaceChildren(...streams.map((s) => h("tr", { "data-stream": s.id },
    h("td", {}, s.id), h("td", {}, s.string_name), h("td", {}, num(s.sample_hz)),
    h("td", {}, s.counts.used), h("td", {}, num(s.severity?.ssi)),
    h("td", {}, h("button", { type: "button", onclick: () => watch(s.id) }, "watch")))));
  if (!streams.length) body.append(h("tr", {}, h("td", { colspan: "6", class: "muted" }, "no open stream")));
}

function status(text) {
  $("#live-status").textContent = text;
}

function stop() {
  if (live?.source) live.source.close();
  clearTimeout(live?.timer);
  live = null;
}

async function watch(id) {
  if (!id) return;
  stop();
  const r = await fetch(`/v1/streams/${encodeURIComponent(id)}`);
  if (!r.ok) {
    status(r.status === 404 ? `no open stream ${id}` : `${r.status}: ${r.statusText}`);
    return;
  }
  const view = await r.json();
  $("#live-id").value = id;
  $("#live-title").textContent = `${id} (${view.string_name}, ${num(view.sample_hz)} Hz)`;
  live = { id, view, band: view.band_sigma ?? 2, t: [], top: [], torque: [], bit: [], lo: [], hi: [], bitTorque: [], timer: null, drawn: 0 };
  showSeverity(view.severity);
  showAdvice(view.advice);
  const source = new EventSource(`/v1/streams/${encodeURIComponent(id)}/events`);
  live.source = source;
  const on = (kind, fn) => source.addEventListener(kind, (e) => { if (live?.source === source) fn(JSON.parse(e.data)); });
  on("stream", () => status("watching: waiting for samples"));
  on("started", (d) => status(`watching: filter started at t = ${num(d.t0_s, 6)} s (provisional design)`));
  on("design", (d) => status(`watching: the filter's full design from t = ${num(d.from_s, 6)} s`));
  on("estimate", addEstimate);
  on("stick_onset", (d) => { $("#live-stick").textContent = `stuck since t = ${num(d.t_s, 6)} s`; });
  on("stick_end", (d) => { $("#live-stick").textContent = `slipping since t = ${num(d.t_s, 6)} s (stuck ${num(d.duration_s)} s)`; });
  on("severity", showSeverity);
  on("advice", showAdvice);
  on("error", (d) => { if (d?.detail) status(d.detail); });
  on("closed", (d) => {
    source.close(); // closed for good: no reconnection to a stream that is gone
    status(d.run_id ? `closed: recorded as run ${d.run_id}` : "closed");
    draw();
  });
}

function addEstimate(d) {
  const L = live;
  const band = L.band * d.bit_speed_std_rad_s;
  for (let i = 0; i < d.t_s.length; i++) {
    L.t.push(d.t_s[i]);
    L.top.push(shown("speed", d.top_speed_rad_s[i]));
    L.torque.push(shown("torque", d.surface_torque_nm[i]));
    L.bit.push(shown("speed", d.bit_speed_rad_s[i]));
    L.lo.push(shown("speed", d.bit_speed_rad_s[i] - band));
    L.hi.push(shown("speed", d.bit_speed_rad_s[i] + band));
    L.bitTorque.push(shown("torque", d.bit_torque_nm[i]));
  }
  const start = L.t.length ? L.t[L.t.length - 1] - WINDOW_S : 0;
  let cut = 0;
  while (cut < L.t.length && L.t[cut] < start) cut++;
  if (cut) for (const k of ["t", "top", "torque", "bit", "lo", "hi", "bitTorque"]) L[k].splice(0, cut);
  if (L.timer === null) L.timer = setTimeout(draw, DRAW_EVERY_MS);
}

function draw() {
  if (!live) return;
  live.timer = null;
  const L = live;
  if (!L.t.length) return;
  const t = L.t;
  stackedPlot($("#live-plot"), [
    { label: `speed [${unit("speed")}]`, lines: [
      { name: "top speed", colour: "#1f77b4", t, v: L.top },
      { name: "bit speed", colour: "#d62728", t, v: L.bit },
      { name: `band -${L.band}σ`, colour: "#f4a6a6", t, v: L.lo },
      { name: `band +${L.band}σ`, colour: "#f4a6a6", t, v: L.hi },
    ] },
    { label: `torque [${unit("torque")}]`, lines: [
      { name: "surface torque", colour: "#2ca02c", t, v: L.torque },
      { name: "bit torque", colour: "#9467bd", t, v: L.bitTorque },
    ] },
  ], { panelHeight: 180, xLabel: "stream time [s]" });
  L.drawn += 1;
  $("#live-plot").dataset.draws = String(L.drawn);
}

function showSeverity(s) {
  if (!s) return;
  const text = `severity over the last ${num(s.window_s)} s: SSI ${num(s.ssi)}, stick fraction ${num(s.stick_fraction)}`;
  const el = $("#live-severity");
  el.textContent = text;
  el.className = s.ssi !== null && s.ssi >= 1 ? "message error" : "muted";
}

function showAdvice(a) {
  const el = $("#live-advice");
  if (!a) { el.textContent = ""; return; }
  if (a.speed_rpm === null || a.speed_rpm === undefined) {
    el.textContent = `advice (${a.strategy}, ${a.formation}): WOB ${num(a.wob_kn)} kN (${signed(a.change_wob_kn)})`;
    return;
  }
  el.textContent = `advice (${a.strategy}, ${a.formation}): surface speed ${num(a.speed_rpm)} r/min`
    + ` (${signed(a.change_speed_rpm)} from ${num(a.current_speed_rpm)}),`
    + ` WOB ${num(a.wob_kn)} kN (${signed(a.change_wob_kn)} from ${num(a.current_wob_kn)})`;
}

/** Fill #live-panel and watch the stream the page's address names (#stream=<id>), if any:
 * a fragment, which the server never sees (its routes refuse query keys they do not know). */
export async function startLive(pageConfig) {
  config = pageConfig;
  const section = $("#live-panel");
  if (!section) return;
  section.replaceChildren(...panel().childNodes);
  await listStreams();
  setInterval(listStreams, LIST_EVERY_MS);
  const id = new URLSearchParams(location.hash.slice(1)).get("stream");
  if (id) await watch(id);
}
