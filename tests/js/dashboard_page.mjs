// The set-up every one-panel dashboard check shares: headless Chromium (Debian's, through
// playwright-core) on the page at BASE_URL, console and page errors collected, the page
// ready; then the check drives its panel and fills `out`, printed as one JSON object.
import { chromium } from "playwright-core";

export const base = process.env.BASE_URL;

// drive(page, out): what the check does on the ready page; a throw ends the process non-zero
// (the browser closed first) with nothing printed
export async function checkDashboard(drive) {
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
  });
  const out = { consoleErrors: [], pageErrors: [] };
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    page.on("console", (msg) => { if (msg.type() === "error") out.consoleErrors.push(msg.text()); });
    page.on("pageerror", (err) => out.pageErrors.push(String(err)));
    await page.goto(`${base}/`);
    await page.waitForSelector("body[data-ready=true]", { timeout: 60000 });
    await drive(page, out);
  } finally {
    await browser.close();
  }
  console.log(JSON.stringify(out));
}
