// Opens stickslip archives in a real Lichtblick web build in headless Chromium (playwright)
// and prints what the viewer showed, as JSON, for tests/service/archive/test_archive_viewer.py.
//
//   node view_in_lichtblick.mjs SPEC.json
//
// SPEC: {chromium, outDir, cases: [{name, url, topics: [...],
//        plots: {panelId: [hex colour of each enabled series]}, scene: [hex colours]}]}
//
// `url` is what a user opens: the service's /v1/runs/{id}/viewer (a redirect to the viewer
// the service serves, with the archive's and the layout's URLs) or the viewer's own URL.
// Every request the page and its workers make is counted by origin (`origins`), so the
// test can tell that nothing was fetched from anywhere but the service.
//
// One browser and one browser context for all the cases (a persistent profile when the spec
// names `profileDir`, so that the test file's runs share it), one page per case; before each
// case the site data of its origins (local storage, IndexedDB, cache storage, service
// workers, cookies) is cleared, so no layout or state is carried over. The HTTP cache and
// V8's code cache are kept: the viewer's 42 MB of hashed, immutable scripts are fetched and
// compiled once rather than in every case, as in a user's browser.
// Per case: open the archive by URL with its layout, wait until every plot has drawn its series (pixels of each series'
// colour across most of the plot's width) or the wait runs out, seek to 60 % of the run,
// wait until the 3D view shows every kind of element, then read the Alerts and Topics tabs
// and keep a screenshot. Every wait is a poll for what it waits for, not a fixed sleep.
// Console errors and page errors are recorded as seen.
import { mkdir } from "node:fs/promises";
import { readFileSync } from "node:fs";
import { join } from "node:path";

import { chromium } from "playwright-core";

// a ceiling, not a wait: the loop ends as soon as every plot is drawn (20-45 s per case on
// a 2-core machine; 72-83 s seen with a dozen other test runs beside it)
const LOAD_TIMEOUT_MS = 120_000;
const SCENE_TIMEOUT_MS = 8_000;
const TAB_TIMEOUT_MS = 3_000;
const POLL_MS = 200;
const VIEWPORT = { width: 1600, height: 1000 };
const ARGS = [
  "--no-sandbox",
  "--use-angle=swiftshader", // the 3D panel needs WebGL
  "--enable-unsafe-swiftshader",
  "--ignore-gpu-blocklist",
  // WebGL (the 3D panel) alone goes through SwiftShader; the page is composited and the plots'
  // 2D canvases drawn by the software rasteriser: SwiftShader emulating a GPU for the whole
  // page took half of the browser's CPU time, the software path a fifth of that
  "--disable-gpu-compositing",
  "--disable-accelerated-2d-canvas",
  // pages side by side: none of them counts as a background tab to be throttled
  "--disable-renderer-backgrounding",
  "--disable-background-timer-throttling",
  "--disable-backgrounding-occluded-windows",
];

// A screenshot of an element's box (no wait for the element to be "stable": a plot redraws).
async function shot(page, locator) {
  const box = await locator.boundingBox();
  return box && box.width > 0 && box.height > 0 ? page.screenshot({ clip: box }) : null;
}

// "http://host:port" of a request's URL; a data: URL (inline bytes, no network) is "data:"
function originOf(url) {
  const u = new URL(url);
  return u.origin === "null" ? u.protocol : u.origin;
}

// Colour statistics of a PNG, decoded by the browser itself: for each target colour, the
// number of pixels of its hue (within `hueTol` degrees, saturated: antialiasing and
// lighting change a colour's brightness, not its hue) and the fraction of image columns
// holding one. A grey target (no hue) matches pixels within `greyTol` of it per channel.
async function colourStats(page, png, colours, hueTol = 12, greyTol = 24) {
  return page.evaluate(
    async ({ b64, colours, hueTol, greyTol }) => {
      const hsv = ([r, g, b]) => {
        const max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
        let h = 0;
        if (d > 0) {
          if (max === r) h = ((g - b) / d) % 6;
          else if (max === g) h = (b - r) / d + 2;
          else h = (r - g) / d + 4;
        }
        return [(h * 60 + 360) % 360, max === 0 ? 0 : d / max, max / 255];
      };
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: "image/png" }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext("2d");
      ctx.drawImage(bitmap, 0, 0);
      const { data, width, height } = ctx.getImageData(0, 0, bitmap.width, bitmap.height);
      const targets = colours.map((h) => {
        const rgb = [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
        return { rgb, hsv: hsv(rgb), pixels: 0, columns: new Set() };
      });
      for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
          const k = 4 * (y * width + x);
          const px = [data[k], data[k + 1], data[k + 2]];
          const [h, s, v] = hsv(px);
          for (const t of targets) {
            const grey = t.hsv[1] < 0.15;
            const hit = grey
              ? px.every((c, i) => Math.abs(c - t.rgb[i]) <= greyTol)
              : s > 0.35 && v > 0.2 && Math.min(Math.abs(h - t.hsv[0]), 360 - Math.abs(h - t.hsv[0])) <= hueTol;
            if (hit) {
              t.pixels += 1;
              t.columns.add(x);
            }
          }
        }
      }
      return Object.fromEntries(
        colours.map((h, j) => [h, { pixels: targets[j].pixels, columnFraction: targets[j].columns.size / width }]),
      );
    },
    { b64: png.toString("base64"), colours, hueTol, greyTol },
  );
}

async function plotStats(page, plots) {
  const stats = {};
  for (const [panelId, colours] of Object.entries(plots)) {
    const canvas = page.locator(`[data-testid="panel-mouseenter-container ${panelId}"] canvas`).first();
    if ((await canvas.count()) === 0) {
      stats[panelId] = null;
      continue;
    }
    const png = await shot(page, canvas);
    stats[panelId] = png && (await colourStats(page, png, colours));
  }
  return stats;
}

const drawn = (stats) =>
  Object.values(stats).every((s) => s && Object.values(s).every((c) => c.columnFraction >= 0.5));

// A sidebar tab's label and its text once shown: polled until the tab is selected and its
// text has settled (two equal reads in a row).
async function tabText(page, name) {
  const tab = page.getByRole("tab", { name: new RegExp(`^${name}`) });
  const label = (await tab.innerText()).trim();
  await tab.click();
  const sidebar = page.locator('[data-testid="sidebar-left"]');
  const t0 = Date.now();
  let body = null;
  for (;;) {
    await page.waitForTimeout(POLL_MS);
    const selected = (await tab.getAttribute("aria-selected")) === "true";
    const text = await sidebar.innerText();
    if ((selected && text === body) || Date.now() - t0 > TAB_TIMEOUT_MS) return { label, body: text };
    body = text;
  }
}

// The site data of every origin the case reads from, cleared: each case starts as a first
// visit but for the HTTP and code caches.
const SITE_DATA = "cookies,local_storage,indexeddb,websql,service_workers,cache_storage,file_systems";

async function openCase(context, spec, c, counter) {
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  for (const origin of new Set([new URL(c.url).origin, ...c.origins])) {
    await cdp.send("Storage.clearDataForOrigin", { origin, storageTypes: SITE_DATA });
  }
  await cdp.detach();
  // a screenshot or a click waits for the page's next frame: on a loaded 2-core machine
  // (other test runs beside this one) that took over playwright's default 30 s
  page.setDefaultTimeout(LOAD_TIMEOUT_MS);
  const consoleErrors = [];
  const pageErrors = [];
  page.on("console", (m) => {
    if (m.type() === "error") consoleErrors.push(m.text().slice(0, 500));
  });
  page.on("pageerror", (e) => pageErrors.push(String(e?.message ?? e).slice(0, 500)));
  const origins = {};
  counter.origins = origins; // the context's requests (the page's and its workers') from now on
  const t0 = Date.now();
  // "commit": the redirect followed and the page begun; what the case waits for is polled
  // below (on a loaded machine the app's scripts alone took 17 s to reach "load")
  await page.goto(c.url, { waitUntil: "commit", timeout: LOAD_TIMEOUT_MS });
  let plots = {};
  while (Date.now() - t0 < LOAD_TIMEOUT_MS) {
    await page.waitForTimeout(POLL_MS);
    plots = await plotStats(page, c.plots);
    if (drawn(plots)) break;
  }
  const loadSeconds = (Date.now() - t0) / 1000;
  console.error(`${c.name}: plots ${drawn(plots) ? "drawn" : "NOT drawn"} after ${loadSeconds} s`);
  if (!drawn(plots)) console.error(`${c.name}: ${JSON.stringify(plots)}`);
  // Seek into the run, so that the 3D view shows a twisted string and the log has events;
  // the seek is done once the 3D view has changed and then holds still.
  const scenePanel = page.locator('[data-testid="panel-mouseenter-container 3D!string"] canvas').first();
  const sceneShot = async () => ((await scenePanel.count()) ? await shot(page, scenePanel) : null);
  const before = await sceneShot();
  const slider = page.locator('[data-testid="playback-slider"]');
  const box = await slider.boundingBox();
  if (box) await page.mouse.click(box.x + 0.6 * box.width, box.y + box.height / 2);
  await page.mouse.move(5, 500); // away from the slider: its hover tooltip covers a plot
  const t1 = Date.now();
  let last = before;
  for (;;) {
    await page.waitForTimeout(POLL_MS);
    const now = await sceneShot();
    const settled = now && last && now.equals(last) && !(before && now.equals(before));
    last = now;
    // a layout without a 3D view (an estimate's: plots only) has no scene to wait for
    if (settled || c.scene.length === 0 || Date.now() - t1 > SCENE_TIMEOUT_MS) break;
  }
  const scene = last && (await colourStats(page, last, c.scene));
  console.error(`${c.name}: seek settled after ${(Date.now() - t1) / 1000} s`);
  const panelTitles = await page.locator('[data-testid^="panel-mouseenter-container "]').evaluateAll((els) =>
    els.map((e) => [e.getAttribute("data-testid").split(" ")[1], e.innerText.split("\n")[0]]),
  );
  await page.screenshot({ path: join(spec.outDir, `${c.name}.png`) });
  const alerts = await tabText(page, "Alerts");
  const topics = await tabText(page, "Topics");
  await page.screenshot({ path: join(spec.outDir, `${c.name}-topics.png`) });
  await page.close();
  return {
    name: c.name,
    loadSeconds,
    consoleErrors,
    pageErrors,
    alertsTab: alerts.label,
    alertsText: alerts.body,
    topicsText: topics.body,
    panelTitles: Object.fromEntries(panelTitles),
    plots,
    scene,
    origins,
  };
}

async function main() {
  const spec = JSON.parse(readFileSync(process.argv[2], "utf8"));
  await mkdir(spec.outDir, { recursive: true });
  const options = { executablePath: spec.chromium, args: ARGS, viewport: VIEWPORT };
  let browser = null;
  const context = spec.profileDir
    ? await chromium.launchPersistentContext(spec.profileDir, options)
    : await (browser = await chromium.launch(options)).newContext({ viewport: VIEWPORT });
  try {
    for (const p of context.pages()) await p.close(); // a persistent context opens a blank one
    const counter = { origins: {} };
    context.on("request", (r) => {
      const o = originOf(r.url());
      counter.origins[o] = (counter.origins[o] ?? 0) + 1;
    });
    // Cases one after another (pages side by side only share the CPU: measured slower on 2
    // cores), so the context's requests are the current case's.
    const results = [];
    for (const c of spec.cases) results.push(await openCase(context, spec, c, counter));
    console.log(JSON.stringify({ results }));
  } finally {
    await context.close();
    if (browser) await browser.close();
  }
}

main().catch((err) => {
  console.error(String(err?.stack ?? err));
  process.exit(1);
});
