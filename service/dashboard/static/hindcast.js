// The "Hindcast" panel: a measured record's inputs replayed through a model
// (POST /v1/simulations/hindcast), then the record and the run drawn on the same axes:
// bit speed, top speed and torques, measured against simulated, on the run's clock (the
// record's first sample at the run's warm-up). The run's overlay_viewer_url opens both in
// the shipped Lichtblick. Set up by app.js with the page's token and units.
import { node } from "./dom.js";
import { overlayLinkText } from "./overlay.js";
import { stackedPlot } from "./plot.js";

const FORMATS = { csv: "csv", txt: "csv", tsv: "csv", las: "las", parquet: "parquet", mat: "mat", mcap: "mcap" };
const POLL_MS = 500;
// [record channel, run series, label, unit kind, measured colour, simulated colour]
const PAIRS = [
  ["bit_speed_rad_s", "bit_speed_rad_s", "bit speed", "speed", "#9b6cf0", "#d7301f"],
  ["top_speed_rad_s", "drive_speed_rad_s", "top speed", "speed", "#5cd6a9", "#1f5fa8"],
  ["bit_torque_nm", "bit_torque_nm", "torque on bit", "torque", "#9b6cf0", "#6a3d9a"],
  ["surface_torque_nm", "drive_torque_nm", "surface torque", "torque", "#5cd6a9", "#33a02c"],
];
const EXAMPLE_MODEL = {
  string: { lumped: { drive_inertia_kg_m2: 0.03, bit_inertia_kg_m2: 0.00428, stiffness_nm_per_rad: [0.336],
    damping_nms_per_rad: [0.206], drive_damping_nms_per_rad: 0.0, bit_radius_m: 0.05, bit_damping_nms_per_rad: 0.0 } },
  formation: { name: "rig", mu_s: 0.0913, mu_c: 0.0453, curve: { kind: "generalised_stribeck", stribeck_speed_rad_s: 8.91, shape_exponent: 5.18 } },
  drive: { kind: "imposed_speed", speed_rad_s: 8.5 },
  wob_n: 552.0,
};

// the run plot's look (style.css styles #run-plot), kept with the panel that uses it
const STYLE = `
#hindcast-plot svg { width: 100%; height: auto; display: block; }
#hindcast-plot .axis text, #hindcast-plot .legend text { font-size: 11px; fill: var(--fg); }
#hindcast-plot .grid line { stroke: #eceff2; }
#hindcast-plot .frame { fill: none; stroke: #9aa6b2; }
#hindcast-model { display: block; width: 100%; font-family: monospace; }`;

const num = (v, digits = 4) => (v === null || v === undefined ? "-" : Number(v.toPrecision(digits)).toString());

function form() {
  const field = (label, input) => node("label", {}, label, " ", input);
  return node("form", { id: "hindcast-form" },
    field("record (CSV, LAS, Parquet, .mat, MCAP)", node("input", { id: "hindcast-file", type: "file", accept: ".csv,.txt,.tsv,.las,.parquet,.mat,.mcap", required: "" })),
    field("column map", node("input", { id: "hindcast-map", size: "70", required: "", placeholder: "time=t:s,top_speed=top:rpm,bit_speed=bit:rpm,bit_torque=tob:N m,wob=wob:N" })),
    field("window [s]", node("input", { id: "hindcast-window", size: "10", placeholder: "A:B (all)" })),
    field("warm-up [s]", node("input", { id: "hindcast-warmup", type: "number", min: "0", max: "600", step: "any", value: "3" })),
    field("archive rate [Hz]", node("input", { id: "hindcast-sample-hz", type: "number", min: "1", max: "200", step: "any", value: "200" })),
    field("model (JSON, as a calibration returns it; drive imposed_speed replays the top speed)",
      node("textarea", { id: "hindcast-model", rows: "5", cols: "90", spellcheck: "false" }, JSON.stringify(EXAMPLE_MODEL))),
    node("button", { id: "hindcast-submit", type: "submit" }, "Replay the record"),
    node("p", { id: "hindcast-message", class: "message", role: "status" }));
}

async function detail(r) {
  const body = await r.json().catch(() => ({}));
  if (Array.isArray(body.detail)) return body.message || body.detail.map((d) => d.msg).join("; ");
  return body.message || body.detail || r.statusText;
}

export function setupHindcast(page) {
  const panel = document.querySelector("#hindcast-panel");
  if (!panel) return;
  document.head.append(node("style", {}, STYLE));
  panel.replaceChildren(node("h2", {}, "Hindcast: a record's inputs replayed"), form(),
    node("p", { id: "hindcast-verdict" }), node("p", { id: "hindcast-links" }),
    node("div", { id: "hindcast-plot" }, node("p", { class: "muted" }, "Replay a record to draw it against the run.")),
    node("table", { id: "hindcast-figures" }, node("thead", {}, node("tr", {}, ...["figure", "measured", "spread", "simulated", "error / spread"].map((h) => node("th", {}, h)))), node("tbody")));
  const $ = (sel) => panel.querySelector(sel);
  const headers = (extra = {}) => (page.token() ? { ...extra, Authorization: `Bearer ${page.token()}` } : extra);
  const say = (text, error = false) => { $("#hindcast-message").className = error ? "message error" : "message"; $("#hindcast-message").textContent = text; };

  async function waitFor(id) {
    for (;;) {
      const r = await fetch(`/v1/jobs/${id}`);
      if (!r.ok) throw new Error(`${r.status}: ${await detail(r)}`);
      const job = await r.json();
      if (job.status === "succeeded") return job;
      if (job.status === "failed" || job.status === "cancelled") throw new Error(`the job ${job.status}: ${job.error}`);
      say(`Replaying: ${job.status} ${Math.floor(job.progress * 100)} %`);
      await new Promise((done) => setTimeout(done, POLL_MS));
    }
  }

  async function show(job) {
    const hind = job.result.hindcast;
    const runId = job.result.run_id;
    $("#hindcast-verdict").textContent = `${hind.verdict} (replayed ${hind.replayed.join(", ")}, the record's ${num(hind.window_s[0])} to ${num(hind.window_s[1])} s from the run's ${num(hind.warmup_s)} s)`;
    $("#hindcast-figures tbody").replaceChildren(...Object.entries(hind.figures).map(([name, f]) =>
      node("tr", { "data-figure": name }, node("td", {}, name), node("td", {}, num(f.measured)), node("td", {}, num(f.spread)),
        node("td", {}, num(f.simulated)), node("td", {}, num(f.error_in_spread, 3)))));
    const [data, run] = await Promise.all([
      fetch(`/v1/runs/${runId}/series?max_points=2000`).then((r) => r.json()),
      fetch(`/v1/runs/${runId}`).then((r) => r.json()),
    ]);
    const m = hind.measured_series;
    const t0 = hind.warmup_s - 1e-9; // the replayed part: where the record is
    const shown = (kind, values) => values.map((v) => (v === null ? null : page.toDisplay(kind, v)));
    const panels = new Map();
    for (const [rec, sim, label, kind, mColour, sColour] of PAIRS) {
      if (!m[rec] || !data.series[sim]) continue;
      const s = data.series[sim];
      const keep = s.t_s.map((t) => t >= t0);
      const key = `${kind}`;
      if (!panels.has(key)) panels.set(key, { label: `${kind} [${page.unit(kind)}]`, lines: [] });
      panels.get(key).lines.push(
        { name: `${label}, measured`, colour: mColour, t: m.t_s, v: shown(kind, m[rec]) },
        { name: `${label}, simulated`, colour: sColour, t: s.t_s.filter((_, i) => keep[i]), v: shown(kind, s.values.filter((_, i) => keep[i])) });
    }
    stackedPlot($("#hindcast-plot"), [...panels.values()], { xLabel: "run time [s] (the record from the warm-up on)" });
    $("#hindcast-plot").dataset.run = runId;
    const links = [node("a", { href: run.mcap_url }, "run MCAP")];
    if (run.measured_mcap_url) links.push(" · ", node("a", { href: run.measured_mcap_url }, "record MCAP"));
    if (run.overlay_viewer_url) {
      links.push(" · ", node("a", { href: run.overlay_viewer_url, target: "_blank", rel: "noopener", class: "overlay-link" },
        overlayLinkText("simulation")));
    }
    $("#hindcast-links").replaceChildren(...links);
  }

  $("#hindcast-form").addEventListener("submit", async (e) => {
    e.preventDefault();
    const file = $("#hindcast-file").files[0];
    const format = file ? FORMATS[file.name.split(".").pop().toLowerCase()] : undefined;
    if (!format) return say(`Choose a file of one of the types ${Object.keys(FORMATS).join(", ")}.`, true);
    if (page.tokenRequired && !page.token()) return say("This server needs an API token to submit: enter it at the top.", true);
    let model;
    try {
      model = JSON.stringify(JSON.parse($("#hindcast-model").value));
    } catch (err) {
      return say(`model: not valid JSON (${err.message})`, true);
    }
    const params = new URLSearchParams({ format, model, warmup_s: $("#hindcast-warmup").value || "3",
      sample_hz: $("#hindcast-sample-hz").value || "200" });
    for (const entry of $("#hindcast-map").value.split(",").map((s) => s.trim()).filter(Boolean)) params.append("map", entry);
    if ($("#hindcast-window").value.trim()) params.set("window", $("#hindcast-window").value.trim());
    $("#hindcast-submit").disabled = true;
    say(`Uploading ${file.name} ...`);
    try {
      const r = await fetch(`/v1/simulations/hindcast?${params}`, { method: "POST",
        headers: headers({ "Content-Type": "application/octet-stream" }), body: await file.arrayBuffer() });
      if (!r.ok) throw new Error(`${r.status}: ${await detail(r)}`);
      const accepted = await r.json();
      const job = await waitFor(accepted.id);
      await show(job);
      say(`Hindcast ${accepted.id.slice(0, 8)} done.`);
    } catch (err) {
      say(err.message, true);
    } finally {
      $("#hindcast-submit").disabled = false;
    }
  });
}
