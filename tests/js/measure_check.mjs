// Drives the dashboard's "Measured log" panel in headless Chromium as a person would: choose
// a file, type the column map, press Measure, read the tables. Prints one JSON object of
// what it saw. Used by tests/e2e/test_dashboard_measure.py (which writes the file).
import { checkDashboard } from "./dashboard_page.mjs";

const file = process.env.LOG_FILE;
const map = process.env.LOG_MAP;

await checkDashboard(async (page, out) => {
  await page.setInputFiles("#measure-file", file);
  await page.fill("#measure-map", "time=#1,top_speed=#2:nonsense");
  await page.check("#measure-no-header");
  await page.click("#measure-submit");
  await page.waitForSelector("#measure-message.error", { timeout: 60000 });
  out.badMapMessage = await page.textContent("#measure-message");
  await page.fill("#measure-map", map);
  await page.click("#measure-submit");
  await page.waitForSelector("#measure-totals tbody tr", { timeout: 120000 });
  out.message = await page.textContent("#measure-message");
  out.quality = await page.textContent("#measure-quality");
  out.totals = await page.$$eval("#measure-totals tbody tr", (rows) => rows.map((r) => [...r.cells].map((c) => c.textContent)));
  out.intervals = await page.$$eval("#measure-intervals tbody tr", (rows) => rows.map((r) => [...r.cells].map((c) => c.textContent)));
});
