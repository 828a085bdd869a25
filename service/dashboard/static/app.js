// The dashboard: reads the API as any client does; mutating requests carry the bearer token
// when the server asks for one (GET routes need none, so every page reads without it).
import { node } from "./dom.js";
import { stackedPlot } from "./plot.js";
import { setupHindcast } from "./hindcast.js";
import { startLive } from "./live.js";
import { overlayLinkText } from "./overlay.js";

const TOKEN_KEY = "stickslip-token";
const state = {
  config: null,
  token: sessionStorage.getItem(TOKEN_KEY) || "",
  selectedJob: null,
  runs: [],
  streams: new Map(),
};

class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

const $ = (sel) => document.querySelector(sel);

async function api(path, { method = "GET", body } = {}) {
  const headers = {};
  if (body !== undefined) headers["Content-Type"] = "application/json";
  if (method !== "GET" && state.token) headers.Authorization = `Bearer ${state.token}`;
  const r = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  if (!r.ok) {
    let detail = r.statusText;
    let fields = null;
    try {
      const j = await r.json();
      detail = j.message || (typeof j.detail === "string" ? j.detail : JSON.stringify(j.detail));
      if (Array.isArray(j.detail)) fields = j.detail;
    } catch { /* not JSON: keep the status text */ }
    const err = new ApiError(r.status, detail);
    err.fields = fields;
    throw err;
  }
  return r;
}
const getJson = async (path) => (await api(path)).json();

// -- units: factors come from the server (simcore.units), the page holds no conversion ----

const unit = (kind) => state.config.units[kind].unit;
const toDisplay = (kind, si) => si * state.config.units[kind].per_si;
const toSI = (kind, shown) => Math.round((shown / state.config.units[kind].per_si) * 1e6) / 1e6;
const num = (v, digits = 4) => (v === null || v === undefined ? "-" : Number(v.toPrecision(digits)).toString());

function control(item) {
  if (item.torque_nm !== null && item.torque_nm !== undefined) return `${num(toDisplay("torque", item.torque_nm))} ${unit("torque")}`;
  return `${num(toDisplay("speed", item.speed_rad_s))} ${unit("speed")}`;
}

// -- token ---------------------------------------------------------------------------------

function showTokenState() {
  $("#token-state").textContent = state.token ? "token set" : "needed to submit";
}

function setupToken() {
  if (!state.config.token_required) return;
  const form = $("#token-form");
  form.hidden = false;
  $("#token").value = state.token;
  showTokenState();
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    state.token = $("#token").value.trim();
    sessionStorage.setItem(TOKEN_KEY, state.token);
    showTokenState();
  });
}

// -- formations ----------------------------------------------------------------------------

function recommendationText(answer) {
  const rec = answer.recommendation;
  if (!rec) return node("span", { class: "muted", title: answer.reason || "" }, "none qualifies yet");
  const r = rec.recommendation || {};
  const pct = (v) => (v === null || v === undefined ? "n/a" : `${v >= 0 ? "+" : ""}${num(v, 1)} %`);
  // both gains: the product's (against the current mean ROP) and the paper's (against its peak)
  const gains = r.rop_gain_vs_current_mean_pct === undefined ? ""
    : ` (${pct(r.rop_gain_vs_current_mean_pct)} vs mean, ${pct(r.rop_gain_vs_current_peak_pct)} vs peak ROP)`;
  return `${control(rec)}, ${num(toDisplay("force", rec.wob_n))} ${unit("force")}: ROP ${num(rec.rop_mean_m_per_h, 3)} m/h${gains}`;
}

async function loadFormations() {
  const { formations } = await getJson("/v1/formations");
  const select = $("#opt-formation");
  const chosen = select.value || "soft";
  select.replaceChildren(...formations.map((f) => node("option", { value: f.name }, f.name)));
  select.value = formations.some((f) => f.name === chosen) ? chosen : formations[0].name;
  const rows = await Promise.all(formations.map(async (f) => {
    // only formations with stored cells can have a recommendation: no request bound to 404
    // one request per formation, 200 with each strategy's reason when nothing qualifies (no 404s)
    const [minChange, maxRop, paper] = f.n_cells
      ? (await getJson(`/v1/formations/${encodeURIComponent(f.name)}/recommendations`)).strategies.map(recommendationText)
      : ["no optimisation stored", "", ""];
    return node("tr", { "data-formation": f.name }, node("td", {}, f.name + (f.custom ? " (custom)" : "")),
      node("td", { class: "num" }, f.n_cells), node("td", {}, minChange), node("td", {}, maxRop),
      node("td", {}, paper));
  }));
  $("#formations tbody").replaceChildren(...rows);
}

// -- optimisations ---------------------------------------------------------------------------

function progressCell(job) {
  const pct = Math.floor(job.progress * 100); // 100 % only once it is done
  return node("div", { class: "progress" },
    node("div", { class: "bar" }, node("div", { class: "fill", style: `width:${pct}%` })),
    node("span", { class: "pct", "data-job": job.id }, `${pct} %`));
}

function jobRow(job) {
  const mapCell = job.status === "succeeded"
    ? node("button", { class: "link", type: "button", onclick: () => selectJob(job.id) }, "show map")
    : node("span", { class: "muted" }, job.error || "");
  const row = node("tr", { "data-job": job.id, class: job.id === state.selectedJob ? "selected" : "" },
    node("td", { title: job.id }, job.id.slice(0, 8)), node("td", {}, job.formation),
    node("td", { class: `status status-${job.status}` }, job.status), node("td", {}, progressCell(job)),
    node("td", {}, mapCell));
  return row;
}

async function loadJobs() {
  const { optimisations } = await getJson("/v1/optimisations?limit=20");
  $("#jobs tbody").replaceChildren(...optimisations.map(jobRow));
  for (const job of optimisations) if (job.status === "queued" || job.status === "running") follow(job.id);
  return optimisations;
}

function updateProgress(id, status, progress) {
  const row = document.querySelector(`#jobs tr[data-job="${id}"]`);
  if (!row) return;
  const pct = Math.floor(progress * 100);
  row.querySelector(".pct").textContent = `${pct} %`;
  row.querySelector(".fill").style.width = `${pct}%`;
  const cell = row.querySelector(".status");
  cell.textContent = status;
  cell.className = `status status-${status}`;
}

// Live progress from the job's Server-Sent Events; closed on `end` (else it reconnects).
function follow(id) {
  if (state.streams.has(id)) return;
  const es = new EventSource(`/v1/jobs/${id}/events`);
  state.streams.set(id, es);
  es.addEventListener("progress", (e) => {
    const d = JSON.parse(e.data);
    updateProgress(id, d.status, d.progress);
  });
  es.addEventListener("end", async (e) => {
    es.close();
    state.streams.delete(id);
    const d = JSON.parse(e.data);
    if (d.status === "succeeded") updateProgress(id, d.status, 1);
    await loadJobs();
    if (state.selectedJob === id && d.status === "succeeded") await selectJob(id);
    await loadFormations();
  });
  es.onerror = () => {
    es.close();
    state.streams.delete(id);
  };
}

async function selectJob(id) {
  state.selectedJob = id;
  for (const row of document.querySelectorAll("#jobs tr[data-job]")) row.classList.toggle("selected", row.dataset.job === id);
  $("#map-job").textContent = id;
  try {
    const svg = await (await api(`/v1/optimisations/${id}/map.svg`)).text();
    $("#map").innerHTML = svg; // our own server's SVG
    // a cell is the group cell-<index>: its run is the job's run of that cell index
    for (const g of document.querySelectorAll("#map svg g[id^='cell-']")) {
      g.style.cursor = "pointer";
      g.addEventListener("click", () => {
        const run = state.runs.find((r) => r.job_id === id && r.cell_index === Number(g.id.slice(5)));
        if (run && run.mcap_url) showRun(run);
      });
    }
    $("#map-links").replaceChildren(node("a", { href: `/v1/optimisations/${id}/map.svg`, target: "_blank" }, "SVG"), " ",
      node("a", { href: `/v1/optimisations/${id}/map.png`, target: "_blank" }, "PNG"));
  } catch (err) {
    if (err.status === 409) {
      $("#map").replaceChildren(node("p", { class: "muted" }, `${err.message}; the map appears when it is done.`));
    } else { // one job's map that cannot be drawn leaves the rest of the page working
      document.querySelector(`#jobs tr[data-job="${id}"]`)?.classList.add("broken");
      $("#map").replaceChildren(node("p", { class: "message error", "data-failed-job": id },
        `the map of optimisation ${id.slice(0, 8)} could not be shown: ${err.message}`));
      $("#map-links").replaceChildren();
    }
  }
  try {
    await loadRuns(id);
  } catch (err) {
    $("#runs tbody").replaceChildren(node("tr", {}, node("td", { class: "message error" },
      `the runs of optimisation ${id.slice(0, 8)} could not be listed: ${err.message}`)));
  }
}

async function submitOptimisation(e) {
  e.preventDefault();
  const msg = $("#opt-message");
  msg.className = "message";
  if (state.config.token_required && !state.token) {
    msg.className = "message error";
    msg.textContent = "This server needs an API token to submit: enter it at the top.";
    $("#token").focus();
    return;
  }
  const values = (id, label) => {
    const parts = $(id).value.split(/[\s,;]+/).filter(Boolean);
    const nums = parts.map(Number);
    const bad = parts.find((p, i) => !Number.isFinite(nums[i]));
    if (bad !== undefined || !nums.length) throw new Error(`${label}: ${JSON.stringify(bad ?? "")} is not a number`);
    return nums;
  };
  const control = $("#opt-control").value;
  let body;
  try {
    body = {
      formation: $("#opt-formation").value,
      [control === "torque" ? "torque_nm" : "speed_rad_s"]: values("#opt-values", `${control} values`).map((v) => toSI(control, v)),
      wob_n: values("#opt-wobs", "WOB values").map((v) => toSI("force", v)),
      duration_s: Number($("#opt-duration").value),
      sample_hz: Number($("#opt-sample-hz").value || 0),
      strategy: $("#opt-strategy").value,
    };
  } catch (err) {
    msg.className = "message error";
    msg.textContent = err.message;
    return;
  }
  $("#opt-submit").disabled = true;
  try {
    const job = await (await api("/v1/optimisations", { method: "POST", body })).json();
    msg.textContent = `Optimisation ${job.id} ${job.status}.`;
    state.selectedJob = job.id;
    await loadJobs();
    follow(job.id);
  } catch (err) {
    msg.className = "message error";
    msg.textContent = err.status === 401 ? "The server refused the token (401): enter the right one at the top." : formError(err, body);
  } finally {
    $("#opt-submit").disabled = false;
  }
}

// A 422 on a field the form shows in its own units, said in those units ("3000 kN m is above
// the limit of 1000 kN m"), not in the API's SI.
const FIELD_KINDS = { torque_nm: "torque", speed_rad_s: "speed", wob_n: "force" };

function formError(err, body) {
  const first = err.fields && err.fields[0];
  const loc = first && Array.isArray(first.loc) ? first.loc.filter((p) => p !== "body") : [];
  const kind = FIELD_KINDS[loc[0]];
  const bound = first && /(less|greater) than (?:or equal to )?(-?[\d.]+(?:e[+-]?\d+)?)/.exec(first.msg);
  if (!kind || !bound) return `${err.status}: ${err.message}`;
  const given = Array.isArray(body[loc[0]]) ? body[loc[0]][typeof loc[1] === "number" ? loc[1] : 0] : body[loc[0]];
  const side = bound[1] === "less" ? "above the limit" : "below the limit";
  const u = unit(kind);
  return `${num(toDisplay(kind, given))} ${u} is ${side} of ${num(toDisplay(kind, Number(bound[2])))} ${u}`;
}

// -- runs ------------------------------------------------------------------------------------

// Lichtblick picks its reader by the URL's extension and names an imported layout after
// the URL's last segment: where the archive is served as run-<id>.mcap its layout is
// run-<id>.json beside it (one layout per run), else the run's /layout.
function layoutPath(run) {
  return run.mcap_url.endsWith(".mcap") ? run.mcap_url.replace(/\.mcap$/, ".json") : `/v1/runs/${run.id}/layout`;
}

// The run's viewer_url redirects to the viewer the server names (its own /viewer/ unless
// STICKSLIP_VIEWER_URL says otherwise) with the archive's and layout's absolute URLs.
function viewerLink(run) {
  return run.viewer_url ?? `/v1/runs/${run.id}/viewer`;
}

// A calibration's, a hindcast's or an estimate's run opens with its measurement too
// (overlay_viewer_url, in the run's detail), worded by the kind of job that made it.
async function addOverlayLink(run) {
  const detail = await getJson(`/v1/runs/${run.id}`);
  if (!detail.overlay_viewer_url || $("#run-links").dataset.run !== run.id) return; // another run shown since
  const { kind } = await getJson(`/v1/jobs/${detail.job_id}`);
  if ($("#run-links").dataset.run !== run.id) return;
  $("#run-links").append(" · ", node("a", { href: detail.overlay_viewer_url, target: "_blank", rel: "noopener", class: "overlay-link" },
    overlayLinkText(kind)));
}

function runRow(run) {
  const actions = node("td", {});
  if (run.mcap_url) {
    actions.append(node("button", { class: "link", type: "button", onclick: () => showRun(run) }, "plot"),
      node("a", { href: viewerLink(run), target: "_blank", rel: "noopener", class: "viewer-link" }, "Lichtblick"), " ",
      node("a", { href: run.mcap_url }, "MCAP"));
  } else {
    actions.append(node("span", { class: "muted" }, "no archive"));
  }
  return node("tr", { "data-run": run.id },
    node("td", { title: run.id }, run.id.length > 14 ? `…${run.id.slice(-12)}` : run.id), node("td", {}, run.formation),
    node("td", { class: `regime-${run.regime}` }, run.regime ?? run.status), node("td", {}, control(run)),
    node("td", { class: "num" }, num(toDisplay("force", run.wob_n))),
    node("td", { class: "num" }, num(run.bit_speed_mean_rad_s == null ? null : toDisplay("speed", run.bit_speed_mean_rad_s))),
    node("td", { class: "num" }, num(run.stick_fraction, 2)), node("td", { class: "num" }, num(run.rop_mean_m_per_h, 3)),
    node("td", { class: "num" }, num(run.ssi, 3)), actions);
}

async function loadRuns(jobId = null) {
  const query = jobId ? `?job=${encodeURIComponent(jobId)}&limit=1000` : "?limit=100";
  const { runs } = await getJson(`/v1/runs${query}`);
  $("#runs-scope").textContent = jobId ? `of optimisation ${jobId.slice(0, 8)} (${runs.length})` : `(${runs.length}, oldest first)`;
  state.runs = runs;
  $("#runs tbody").replaceChildren(...runs.map(runRow));
}

// What "plot" draws, by the kind of the run's archive (GET /v1/runs/{id}/series `kind`):
// per panel its quantity (display units) and lines [series, label, colour, width].
const BAND = "#9ec5ee";
const RUN_PLOTS = {
  simulation: [
    ["speed", [["drive_speed_rad_s", "drive speed", "#1f5fa8"], ["bit_speed_rad_s", "bit speed", "#d7301f"]]],
    ["torque", [["bit_torque_nm", "bit torque", "#6a3d9a"], ["drive_torque_nm", "motor torque", "#33a02c"]]],
  ],
  estimate: [
    ["speed", [["top_speed_rad_s", "top speed", "#a0a0a0"], ["bit_speed_lo_rad_s", "band, low", BAND, 0.8],
      ["bit_speed_hi_rad_s", "band, high", BAND, 0.8], ["measured_bit_speed_rad_s", "bit speed, measured", "#f5774d"],
      ["bit_speed_rad_s", "bit speed, estimated", "#1f5fa8", 2]]],
    ["torque", [["surface_torque_nm", "surface torque", "#a0a0a0"], ["bit_torque_lo_nm", "band, low", BAND, 0.8],
      ["bit_torque_hi_nm", "band, high", BAND, 0.8], ["measured_bit_torque_nm", "torque on bit, measured", "#f5774d"],
      ["bit_torque_nm", "torque on bit, estimated", "#1f5fa8", 2]]],
  ],
  stream: [
    ["speed", [["top_speed_rad_s", "top speed", "#a0a0a0"], ["bit_speed_rad_s", "bit speed (estimate)", "#1f5fa8"]]],
    ["torque", [["surface_torque_nm", "surface torque", "#a0a0a0"], ["bit_torque_nm", "torque on bit (estimate)", "#6a3d9a"]]],
  ],
};

async function showRun(run) {
  for (const row of document.querySelectorAll("#runs tr[data-run]")) row.classList.toggle("selected", row.dataset.run === run.id);
  $("#run-title").textContent = `${run.id}: ${run.formation}, ${control(run)}, ${num(toDisplay("force", run.wob_n))} ${unit("force")}, ${run.regime}`;
  $("#run-links").replaceChildren(node("a", { href: viewerLink(run), target: "_blank", rel: "noopener" }, "open in Lichtblick (with its layout)"),
    " · ", node("a", { href: run.mcap_url }, "MCAP"), " · ", node("a", { href: layoutPath(run) }, "layout"));
  $("#run-links").dataset.run = run.id;
  addOverlayLink(run).catch((err) => console.warn(`no overlay link for ${run.id}: ${err.message}`));
  const data = await getJson(`/v1/runs/${run.id}/series?max_points=2000`);
  const s = data.series;
  const panels = RUN_PLOTS[data.kind] ?? RUN_PLOTS.simulation;
  stackedPlot($("#run-plot"), panels.map(([quantity, lines]) => ({
    label: `${quantity} [${unit(quantity)}]`,
    // a series the archive does not hold (no measured torque, no ROP model) is left out
    lines: lines.filter(([name]) => s[name]).map(([name, label, colour, width]) => ({
      name: label, colour, width, t: s[name].t_s, v: s[name].values.map((v) => (v === null ? null : toDisplay(quantity, v))),
    })),
  })));
  Object.assign($("#run-plot").dataset, { kind: data.kind, run: run.id });
  $("#run-plot").dataset.decimation = data.decimation;
}

// -- a measured log: its quality, what the rig was doing, figures per drilling interval -----

const MEASURED_FORMATS = { csv: "csv", txt: "csv", tsv: "csv", las: "las", parquet: "parquet", mat: "mat", mcap: "mcap" };

function qualityText(q) {
  const missing = Object.entries(q.missing).filter(([, n]) => n).map(([k, n]) => `${k} ${n}`).join(", ") || "none";
  const gaps = q.gaps ? `${q.gaps} (longest ${num(q.longest_gap_s)} s)` : "none";
  return `${q.rows_read} rows at ${num(q.sample_hz)} Hz; missing: ${missing}; repeated times ${q.repeated_timestamps} (first kept); ` +
    `out of order ${q.out_of_order} (sorted); gaps ${gaps}`;
}

function showMeasurement(m) {
  $("#measure-quality").textContent = qualityText(m.quality);
  $("#measure-totals tbody").replaceChildren(...Object.entries(m.activity_totals).map(([kind, t]) =>
    node("tr", { "data-kind": kind }, node("td", {}, kind), node("td", {}, t.intervals), node("td", {}, num(t.duration_s / 60)),
      node("td", {}, `${num(100 * t.share, 3)} %`))));
  const listed = m.activities.filter((a) => a.figures !== null);
  $("#measure-intervals tbody").replaceChildren(...listed.map((a) => {
    const bit = a.figures.bit;
    const speed = a.top_speed_mean_rad_s === null ? null : toDisplay("speed", a.top_speed_mean_rad_s);
    return node("tr", { "data-kind": a.kind }, node("td", {}, num(a.start_s, 6)), node("td", {}, num(a.end_s, 6)), node("td", {}, a.kind),
      node("td", {}, num(speed)), node("td", {}, `${num(a.torque_index_mean, 3)} / ${num(a.torque_index_max, 3)}`),
      node("td", {}, bit ? bit.regime : "-"), node("td", {}, bit ? num(bit.stick_fraction, 3) : "-"), node("td", {}, bit ? num(bit.ssi, 3) : "-"));
  }));
}

async function submitMeasurement(e) {
  e.preventDefault();
  const msg = $("#measure-message");
  msg.className = "message";
  const file = $("#measure-file").files[0];
  const format = file ? MEASURED_FORMATS[file.name.split(".").pop().toLowerCase()] : undefined;
  if (!format) {
    msg.className = "message error";
    msg.textContent = `Choose a file of one of the types ${Object.keys(MEASURED_FORMATS).join(", ")}.`;
    return;
  }
  if (state.config.token_required && !state.token) {
    msg.className = "message error";
    msg.textContent = "This server needs an API token to measure a file: enter it at the top.";
    return;
  }
  const params = new URLSearchParams({ format, map: $("#measure-map").value.trim() });
  if ($("#measure-no-header").checked) params.set("header", "false");
  const headers = { "Content-Type": "application/octet-stream" };
  if (state.token) headers.Authorization = `Bearer ${state.token}`;
  $("#measure-submit").disabled = true;
  msg.textContent = `Measuring ${file.name} ...`;
  try {
    const r = await fetch(`/v1/measurements/figures?${params}`, { method: "POST", headers, body: await file.arrayBuffer() });
    const body = await r.json().catch(() => ({}));
    if (!r.ok) {
      const detail = Array.isArray(body.detail) ? body.detail.map((d) => d.msg).join("; ") : body.message || body.detail || r.statusText;
      throw new ApiError(r.status, detail);
    }
    showMeasurement(body);
    msg.textContent = `${file.name}: ${body.activities.length} activities.`;
  } catch (err) {
    msg.className = "message error";
    msg.textContent = `${err.status ?? ""}: ${err.message}`;
  } finally {
    $("#measure-submit").disabled = false;
  }
}

// -- start -----------------------------------------------------------------------------------

async function start() {
  state.config = await getJson("/dashboard/config.json");
  $("#model-version").textContent = state.config.model_version;
  for (const span of document.querySelectorAll("[data-unit]")) span.textContent = unit(span.dataset.unit);
  setupToken();
  $("#opt-control").addEventListener("change", (e) => {
    const speed = e.target.value === "speed";
    $("#opt-values-name").textContent = speed ? "set speed" : "drive torque";
    $("#opt-values-unit").textContent = unit(e.target.value);
    $("#opt-values").value = speed ? "60, 90, 120" : "3.0, 3.6, 4.2, 4.5";
  });
  $("#optimise-form").addEventListener("submit", submitOptimisation);
  $("#measure-form").addEventListener("submit", submitMeasurement);
  setupHindcast({ token: () => state.token, tokenRequired: state.config.token_required, unit, toDisplay });
  await loadFormations();
  const jobs = await loadJobs();
  const done = jobs.find((j) => j.status === "succeeded");
  if (done) await selectJob(done.id);
  else await loadRuns();
  await startLive(state.config);
  document.body.dataset.ready = "true";
}

start().catch((err) => {
  document.body.prepend(node("p", { class: "message error" }, `dashboard failed to load: ${err.message}`));
  throw err;
});
