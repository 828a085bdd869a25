// Watches a live stream on the dashboard in headless Chromium (playwright-core): the stream is
// opened through the API, the page opened on it (#stream=<id>), the samples posted in batches
// while it watches, then the stream closed. Prints one JSON object of what the page showed;
// screenshots go to ARTIFACTS. Used by tests/e2e/test_live_dashboard_browser.py, which starts
// the server, writes the model and the batches (SAMPLES: one batch per blank-line block) and
// checks the JSON.
import { mkdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { chromium } from "playwright-core";

const base = process.env.BASE_URL;
const artifacts = process.env.ARTIFACTS;
const model = JSON.parse(readFileSync(process.env.MODEL, "utf8"));
const batches = readFileSync(process.env.SAMPLES, "utf8").split("\n\n").filter((b) => b.trim());
mkdirSync(artifacts, { recursive: true });

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
const out = { consoleErrors: [], pageErrors: [], screenshots: [] };
const api = async (path, init = {}) => {
  const r = await fetch(`${base}${path}`, init);
  if (!r.ok) throw new Error(`${init.method || "GET"} ${path}: ${r.status} ${await r.text()}`);
  return r.json();
};
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  page.on("console", (msg) => { if (msg.type() === "error") out.consoleErrors.push(msg.text()); });
  page.on("pageerror", (err) => out.pageErrors.push(String(err)));
  const shot = async (name, target = page) => {
    const path = join(artifacts, name);
    await target.screenshot({ path });
    out.screenshots.push(path);
  };

  const opened = await api("/v1/streams", { method: "POST", headers: { "content-type": "application/json" },
    body: JSON.stringify({ model, sample_hz: 100, formation: process.env.FORMATION || null }) });
  out.streamId = opened.id;
  await page.goto(`${base}/#stream=${opened.id}`);
  await page.waitForSelector("body[data-ready=true]", { timeout: 30000 });
  await page.waitForFunction(() => /watching/.test(document.querySelector("#live-status").textContent), null, { timeout: 30000 });
  out.listed = await page.locator(`#live-streams tr[data-stream="${opened.id}"]`).count();
  // the samples as a rig would send them: a batch every 0.1 s
  for (const body of batches) {
    await api(`/v1/streams/${opened.id}/samples`, { method: "POST", headers: { "content-type": "application/x-ndjson" }, body });
    await new Promise((r) => setTimeout(r, 100));
  }
  // every sample's estimate drawn (the last batch's may still be on its way when the posts end)
  const total = batches.reduce((n, b) => n + b.split("\n").filter((l) => l.trim()).length, 0);
  await page.waitForFunction((want) => {
    const p = document.querySelector('#live-plot path.series[data-series="bit speed"]');
    return p && Number(p.dataset.points) >= want;
  }, total, { timeout: 60000 });
  out.series = await page.$$eval("#live-plot path.series", (paths) => paths.map((p) => ({
    name: p.dataset.series, points: Number(p.dataset.points), pathLength: p.getTotalLength(),
  })));
  out.draws = Number(await page.getAttribute("#live-plot", "data-draws"));
  out.severity = await page.textContent("#live-severity");
  out.stick = await page.textContent("#live-stick");
  out.advice = await page.textContent("#live-advice");
  await page.locator("#live-panel").scrollIntoViewIfNeeded();
  await shot("live-01-stream.png", page.locator("#live-panel"));
  const closed = await fetch(`${base}/v1/streams/${opened.id}`, { method: "DELETE" }).then((r) => r.json());
  out.runId = closed.run_id;
  await page.waitForFunction(() => /closed/.test(document.querySelector("#live-status").textContent), null, { timeout: 30000 });
  out.status = await page.textContent("#live-status");
  await page.waitForTimeout(1500); // a reconnection attempt (an error) would show by now
  await shot("live-02-closed.png", page.locator("#live-panel"));
} catch (err) { // what the page said before it failed, for the test's message
  out.failed = String(err);
} finally {
  await browser.close();
}
console.log(JSON.stringify(out));
