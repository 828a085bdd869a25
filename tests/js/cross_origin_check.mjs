// A page on another origin tries to act for the user (create, cancel, delete), as any web
// page the user opens could; then the dashboard, on the service's own origin, does the same,
// and finally it loads with one job's map failing (500). Prints one JSON object of what it
// saw. Used by tests/e2e/test_cross_origin_browser.py, which serves both pages and checks
// the server's state itself.
import { chromium } from "playwright-core";

const base = process.env.BASE_URL; // the service: http://127.0.0.1:PORT
const foreign = process.env.FOREIGN_URL; // another origin: http://localhost:PORT2
const jobId = process.env.JOB_ID; // a queued job (to cancel)
const runId = process.env.RUN_ID; // a stored run (to delete)
const brokenJob = process.env.BROKEN_JOB; // an optimisation whose map the page will see fail
const mode = process.env.MODE; // foreign | own | broken: the test checks the server between
const body = JSON.stringify({ torque_nm: 10000, wob_n: 97347, duration_s: 5 });

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
const out = { mode, pageErrors: [] };

// what a page's script tries: each fetch's outcome (a status, or the error the browser gave)
const attempts = async (page, url, job, run, payload) => page.evaluate(async ([url, job, run, payload]) => {
  const tryFetch = async (path, init) => {
    try {
      const r = await fetch(url + path, init);
      return r.type === "opaque" ? "opaque" : r.status;
    } catch (err) {
      return `blocked: ${err.name}`;
    }
  };
  const json = { "content-type": "application/json" };
  return {
    create: await tryFetch("/v1/simulations", { method: "POST", headers: json, body: payload }),
    // a "simple" request: no preflight, the browser sends it and hides the answer
    createNoCors: await tryFetch("/v1/simulations", {
      method: "POST", mode: "no-cors", headers: { "content-type": "text/plain" }, body: payload,
    }),
    cancel: await tryFetch(`/v1/jobs/${job}`, { method: "DELETE" }),
    remove: await tryFetch(`/v1/runs/${run}`, { method: "DELETE" }),
    read: await tryFetch(`/v1/runs/${run}/layout`, {}),
  };
}, [url, job, run, payload]);

try {
  if (mode === "foreign") {
  const page = await browser.newPage();
  page.on("pageerror", (err) => out.pageErrors.push(String(err)));
  await page.goto(`${foreign}/`);
  out.foreign = await attempts(page, base, jobId, runId, body);
  // a plain HTML form posted to the service (no script, no preflight either)
  await page.setContent(`<form id="f" method="POST" action="${base}/v1/simulations"
    enctype="text/plain"><input name='{"torque_nm": 10000, "wob_n": 97347, "duration_s": 5, "x": "' value='"}'></form>`);
  const [response] = await Promise.all([
    page.waitForResponse((r) => r.url().includes("/v1/simulations"), { timeout: 15000 }).catch(() => null),
    page.evaluate(() => document.getElementById("f").submit()),
  ]);
  out.foreign.form = response ? response.status() : "no response";
  }

  // the dashboard's own origin: its page may create, cancel and delete
  if (mode === "own") {
  const own = await browser.newPage();
  own.on("pageerror", (err) => out.pageErrors.push(String(err)));
  await own.goto(`${base}/`);
  await own.waitForSelector("body[data-ready=true]", { timeout: 30000 });
  out.own = await attempts(own, "", jobId, runId, body);
  }

  // one job's map failing (as a map once failed for good) leaves the dashboard working
  if (mode === "broken") {
  const dash = await browser.newPage();
  dash.on("pageerror", (err) => out.pageErrors.push(String(err)));
  await dash.route(`**/v1/optimisations/${brokenJob}/map.svg`,
    (route) => route.fulfill({ status: 500, contentType: "text/plain", body: "Internal Server Error" }));
  await dash.goto(`${base}/`);
  await dash.waitForSelector("body[data-ready=true]", { timeout: 30000 });
  out.broken = {
    failedMessage: await dash.textContent("body > p.message.error").catch(() => null),
    mapMessage: await dash.textContent("#map").catch(() => null),
    failedJob: await dash.getAttribute("#map [data-failed-job]", "data-failed-job").catch(() => null),
    jobRows: await dash.locator("#jobs tr[data-job]").count(),
    formations: await dash.locator("#formations tbody tr").count().catch(() => -1),
  };
  }
} finally {
  await browser.close();
}
console.log(JSON.stringify(out));
