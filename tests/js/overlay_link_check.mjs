// Opens the dashboard in headless Chromium, shows each run named in RUN_IDS (comma-separated)
// from the runs table as a person would ("plot"), and prints, as one JSON object, the words
// and the target of the overlay link each run's detail line shows, and the series its plot
// drew (each line's name, points and stroke, and the archive's kind). Used by
// tests/e2e/test_dashboard_overlay_link.py.
import { chromium } from "playwright-core";

const base = process.env.BASE_URL;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
const out = { consoleErrors: [], pageErrors: [], failed: [], links: {}, plots: {} };
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  page.on("console", (msg) => { if (msg.type() === "error") out.consoleErrors.push(msg.text()); });
  page.on("pageerror", (err) => out.pageErrors.push(String(err)));
  page.on("response", (r) => { if (r.status() >= 500) out.failed.push(`${r.status()} ${new URL(r.url()).pathname}`); });
  await page.goto(`${base}/`);
  await page.waitForSelector("body[data-ready=true]", { timeout: 60000 });
  for (const id of process.env.RUN_IDS.split(",")) {
    await page.click(`#runs tr[data-run="${id}"] button`, { timeout: 60000 });
    const link = page.locator(`#run-links[data-run="${id}"] a.overlay-link`);
    await link.waitFor({ timeout: 60000 });
    out.links[id] = { text: (await link.textContent()).trim(), href: await link.getAttribute("href") };
    await page.waitForSelector(`#run-plot[data-run="${id}"] path.series`, { timeout: 60000 });
    out.plots[id] = {
      kind: await page.getAttribute("#run-plot", "data-kind"),
      series: await page.$$eval("#run-plot path.series", (paths) => paths.map((p) => ({
        name: p.dataset.series, points: Number(p.dataset.points), width: Number(p.getAttribute("stroke-width")),
        drawn: (p.getAttribute("d") || "").split(/[ML]/).length - 1,
      }))),
    };
  }
} finally {
  await browser.close();
}
console.log(JSON.stringify(out));
