// Drives the dashboard's "Hindcast" panel in headless Chromium as a person would: choose a
// record, type its column map and the model, press Replay, wait for the plot. Prints one
// JSON object of what it saw: the plot's series (name, points, path length), the verdict,
// the overlay link and where it redirects. Used by tests/e2e/test_dashboard_hindcast.py.
import { base, checkDashboard } from "./dashboard_page.mjs";

await checkDashboard(async (page, out) => {
  await page.setInputFiles("#hindcast-file", process.env.LOG_FILE);
  await page.fill("#hindcast-map", process.env.LOG_MAP);
  await page.fill("#hindcast-model", process.env.MODEL_JSON);
  await page.fill("#hindcast-warmup", process.env.WARMUP_S);
  await page.click("#hindcast-submit");
  await page.waitForSelector("#hindcast-plot svg path.series", { timeout: 240000 }).catch(async (err) => {
    out.message = await page.textContent("#hindcast-message");
    throw new Error(`${err.message}; the panel said: ${out.message}`);
  });
  out.message = await page.textContent("#hindcast-message");
  out.verdict = await page.textContent("#hindcast-verdict");
  out.series = await page.$$eval("#hindcast-plot svg path.series", (paths) => paths.map((p) => ({
    name: p.dataset.series, points: Number(p.dataset.points), length: p.getTotalLength(),
    x: p.getBBox().x, width: p.getBBox().width,
    panel: p.closest("g.panel").dataset.panel })));
  out.figures = await page.$$eval("#hindcast-figures tbody tr", (rows) => rows.map((r) => r.dataset.figure));
  if (process.env.SCREENSHOT) await page.locator("#hindcast-panel").screenshot({ path: process.env.SCREENSHOT });
  out.overlayHref = await page.getAttribute("#hindcast-links a.overlay-link", "href");
  const opened = await page.request.get(`${base}${out.overlayHref}`, { maxRedirects: 0 });
  out.overlayStatus = opened.status();
  out.overlayLocation = opened.headers().location;
});
