// Drives the dashboard in headless Chromium (Debian's, through playwright-core) as a person
// would: enter the token, submit an optimisation, watch its progress, look at its map, open
// a run and see its plot. Prints one JSON object of what it saw; screenshots go to ARTIFACTS.
// Used by tests/e2e/test_dashboard_browser.py, which starts the server and checks the JSON.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { chromium } from "playwright-core";

const base = process.env.BASE_URL;
const token = process.env.TOKEN || "";
const artifacts = process.env.ARTIFACTS;
const duration = process.env.DURATION_S || "100";
const timeoutMs = Number(process.env.TIMEOUT_S || "240") * 1000;
mkdirSync(artifacts, { recursive: true });

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
const out = { consoleErrors: [], pageErrors: [], progressSeen: [], screenshots: [] };
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  page.on("console", (msg) => { if (msg.type() === "error") out.consoleErrors.push(msg.text()); });
  page.on("pageerror", (err) => out.pageErrors.push(String(err)));
  const shot = async (name, target = page) => {
    const path = join(artifacts, name);
    await target.screenshot({ path, fullPage: target === page });
    out.screenshots.push(path);
  };

  await page.goto(`${base}/`);
  await page.waitForSelector("body[data-ready=true]", { timeout: 30000 });
  out.tokenFormShown = await page.isVisible("#token-form");
  if (process.env.CHECK === "plain") { // a server without a token: no token box; a value
    // past its bound is said in the form's units
    await page.selectOption("#opt-formation", "soft");
    await page.selectOption("#opt-control", "torque");
    await page.fill("#opt-values", "3000");
    await page.fill("#opt-wobs", "93");
    await page.click("#opt-submit");
    await page.waitForFunction(() => /limit/.test(document.querySelector("#opt-message").textContent), null, { timeout: 30000 });
    out.limitMessage = await page.textContent("#opt-message");
    await shot("05-plain.png");
    await browser.close();
    console.log(JSON.stringify(out));
    process.exit(0);
  }
  if (out.tokenFormShown) { // without the token the page says so and sends nothing
    let posted = 0;
    page.on("request", (r) => { if (r.method() === "POST") posted += 1; });
    await page.click("#opt-submit");
    out.withoutToken = { message: await page.textContent("#opt-message"), posted };
  }
  if (token) {
    await page.fill("#token", token);
    await page.click("#token-form button[type=submit]");
  }
  await shot("01-dashboard.png");

  await page.selectOption("#opt-formation", "soft");
  await page.selectOption("#opt-control", "torque");
  await page.fill("#opt-values", "3.0, 3.9, 4.5");
  await page.fill("#opt-wobs", "93, 72");
  await page.fill("#opt-duration", duration);
  await page.fill("#opt-sample-hz", "10");
  await page.click("#opt-submit");
  await page.waitForFunction(() => /queued|running/.test(document.querySelector("#opt-message").textContent), null, { timeout: 30000 });
  out.message = await page.textContent("#opt-message");
  out.jobId = out.message.match(/Optimisation (\S+)/)[1];

  // watch the progress text of the job's row until it reads 100 %
  const pct = `#jobs .pct[data-job="${out.jobId}"]`;
  const deadline = Date.now() + timeoutMs;
  let tookMidway = false;
  while (Date.now() < deadline) {
    const text = (await page.textContent(pct).catch(() => null)) || "";
    if (text && out.progressSeen.at(-1) !== text) out.progressSeen.push(text);
    if (!tookMidway && text && text !== "0 %" && text !== "100 %") {
      await shot("02-progress.png");
      tookMidway = true;
    }
    if (text === "100 %") break;
    await page.waitForTimeout(100);
  }
  out.status = await page.textContent(`#jobs tr[data-job="${out.jobId}"] .status`);

  await page.waitForSelector("#map svg g[id^='cell-']", { timeout: 30000 });
  out.mapCells = await page.locator("#map svg g[id^='cell-']").count();
  out.recommendationMarked = (await page.locator("#map svg #recommendation").count()) === 1;
  out.currentMarked = (await page.locator("#map svg #current").count()) === 1;
  out.boundaryDrawn = (await page.locator("#map svg #boundary").count()) === 1;
  // the formations table reloads when the job ends: wait for soft's recommendation
  const softRow = '#formations tr[data-formation="soft"]';
  await page.waitForFunction((sel) => /kN m/.test(document.querySelector(sel)?.textContent ?? ""), softRow, { timeout: 30000 })
    .catch(() => {});
  out.formationRow = await page.textContent(softRow);
  await shot("03-map.png");
  await shot("03-map-only.png", page.locator("#map"));

  // open a stick-slip run when there is one (its plot shows the stick phases)
  await page.waitForSelector("#runs tr[data-run]", { timeout: 30000 });
  const stickSlip = page.locator("#runs tr:has(td.regime-stick_slip)");
  const row = (await stickSlip.count()) ? stickSlip.first() : page.locator("#runs tr[data-run]").first();
  out.runId = await row.getAttribute("data-run");
  out.runRegime = await row.locator("td").nth(2).textContent();
  out.viewerHref = await row.locator("a.viewer-link").getAttribute("href");
  await row.locator("button", { hasText: "plot" }).click();
  await page.waitForSelector("#run-plot path.series", { timeout: 30000 });
  out.series = await page.$$eval("#run-plot path.series", (paths) => paths.map((p) => ({
    name: p.dataset.series, points: Number(p.dataset.points), pathLength: p.getTotalLength(),
  })));
  out.decimation = await page.getAttribute("#run-plot", "data-decimation");
  out.runTitle = await page.textContent("#run-title");
  await page.locator("#run-panel").scrollIntoViewIfNeeded();
  await shot("04-run.png");
  await shot("04-run-plot.png", page.locator("#run-panel"));

  // a click on the map's last cell opens that cell's run
  const last = out.mapCells - 1;
  await page.locator(`#map svg g[id='cell-${last}']`).click();
  await page.waitForFunction((n) => document.querySelector("#runs tr.selected") !== null
    && document.querySelector("#run-title").textContent !== n, out.runTitle ?? "", { timeout: 30000 }).catch(() => {});
  out.clickedCell = last;
  out.clickedRunId = await page.getAttribute("#runs tr.selected", "data-run");
} finally {
  await browser.close();
}
console.log(JSON.stringify(out));
