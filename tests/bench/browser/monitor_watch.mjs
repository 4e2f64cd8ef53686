// One browser watching the operator page for SECONDS (scripts/bench-monitor.sh runs two): prints
// how many distinct camera frames the page showed per second.
// Usage: node monitor_watch.mjs URL SECONDS
import puppeteer from "puppeteer-core";

const [url, seconds] = process.argv.slice(2);
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check"],
});
const page = await browser.newPage();
await page.goto(url, { waitUntil: "load", timeout: 20000 });
// The page counts each frame it has drawn (window.framesShown).
const count = () => page.evaluate(() => window.framesShown || 0);
const start = await count();
await new Promise((r) => setTimeout(r, Number(seconds) * 1000));
const end = await count();
console.log(((end - start) / Number(seconds)).toFixed(1));
await browser.close();
