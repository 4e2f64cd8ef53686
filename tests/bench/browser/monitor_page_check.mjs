// The operator page in headless Chromium (Debian's, through puppeteer-core): the camera image
// must load and change, every node of the simulated set must be listed with a fresh status, the
// commanded curvature must be drawn beside the measured one and be of its size, with EXPECT_RUN
// the running trial (TRIAL_PROGRESS) and the last finished one (TRIAL_RESULT) must show, and
// a click on the e-stop must publish (the page then says so). Prints one JSON line with what it
// saw and the click's wall-clock time in microseconds, for the shell test to line up with
// PLANT_TRUTH. Usage: [SCREENSHOT=page.png] node monitor_page_check.mjs URL NODE...
import puppeteer from "puppeteer-core";

const [url, ...nodes] = process.argv.slice(2);
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check"],
});
const result = { ok: false };
try {
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url, { waitUntil: "load", timeout: 20000 });
  // Every line the running trial's field shows, from the page's load on: a trial's phases pass
  // while the checks below run, and on a loaded machine the next trial may come late, so what
  // the page showed counts, not only what it shows when asked.
  await page.evaluate(() => {
    const el = document.getElementById("running");
    window.runningSeen = [el.textContent];
    new MutationObserver(() => window.runningSeen.push(el.textContent))
      .observe(el, { childList: true, characterData: true, subtree: true });
  });
  // Frames that change: three different frame numbers drawn, each with the camera's size (the
  // page decodes at the size it shows, here smaller).
  const frames = new Set();
  const until = Date.now() + 15000;
  while (frames.size < 3 && Date.now() < until) {
    const shown = await page.$eval("#camera", (c) =>
      c.dataset.frame !== undefined ? [c.dataset.frame, c.dataset.camera, c.width + "x" + c.height] : null);
    if (shown) frames.add(shown.join("x"));
    await new Promise((r) => setTimeout(r, 150));
  }
  result.frames = [...frames];
  await page.waitForFunction(
    (want) => {
      const rows = [...document.querySelectorAll("#nodes tr")].slice(1);
      const fresh = rows.filter((r) => r.className !== "stale").map((r) => r.cells[0].textContent);
      return want.every((n) => fresh.includes(n));
    },
    { timeout: 15000 }, nodes);
  result.nodes = await page.$$eval("#nodes tr", (rows) =>
    rows.slice(1).map((r) => [...r.cells].map((c) => c.textContent).join(" | ")));
  result.actuators = await page.$eval("#actstate", (e) => e.textContent);
  // Commanded against measured curvature: both drawn, and of like size along the body (the
  // simulated actuators follow the setpoints with gains near one and a lag, and the lab's model
  // has the plant's shapes), the commanded one from the setpoints sent, not the body.
  await page.waitForFunction(() => document.getElementById("curvature").dataset.curves === "2",
    { timeout: 10000 });
  const rms = (k) => { const v = k.filter((x) => x !== null); return Math.sqrt(v.reduce((a, x) => a + x * x, 0) / v.length); };
  result.commanded_over_measured = [];
  // Only while the body bends (between trials both are near zero).
  for (let i = 0; i < 100 && result.commanded_over_measured.length < 10; ++i) {
    const s = await page.evaluate(() => fetch("/state.json").then((r) => r.json()));
    if (s.body.valid && s.body.commanded_curvature && rms(s.body.curvature) > 2)
      result.commanded_over_measured.push(rms(s.body.commanded_curvature) / rms(s.body.curvature));
    await new Promise((r) => setTimeout(r, 100));
  }
  // The running experiment: the trial in progress (TRIAL_PROGRESS), then a finished one
  // (TRIAL_RESULT), as `swimbench run` sends them.
  if (process.env.EXPECT_RUN) {
    // Up to 35 s (PAGE_WAIT_S): a trial whose commands came too late on a loaded machine is
    // aborted, or one whose tracker fell behind is invalid, and the measure phase is then the
    // next trial's (the set runs for 90 s).
    const wait = 1000 * Number(process.env.PAGE_WAIT_S || 35);
    const shown = async (pattern) => {
      await page.waitForFunction((p) => window.runningSeen.some((t) => new RegExp(p).test(t)),
        { timeout: wait }, pattern);
      return page.evaluate((p) => window.runningSeen.find((t) => new RegExp(p).test(t)), pattern);
    };
    result.running = await shown(
      "^running: trial [1-9] of 3 \\((open-loop|refine)\\): (ramp-in|settle|measure|ramp-out), cycle");
    result.running_measured = await shown(
      "^running: trial [1-9] of 3 .*measured cycles? so far: [-0-9.e]+ L/cycle");
    await page.waitForFunction(() => /^last trial: trial [1-9] of 3 \(/
      .test(document.getElementById("trial").textContent), { timeout: 20000 });
    result.last_trial = await page.$eval("#trial", (e) => e.textContent);
  }
  const ratios = [...result.commanded_over_measured].sort((a, b) => a - b);
  const median = ratios.length ? ratios[Math.floor(ratios.length / 2)] : NaN;
  if (process.env.SCREENSHOT) {
    await page.setViewport({ width: 1280, height: 900 });
    await new Promise((r) => setTimeout(r, 500));
    await page.screenshot({ path: process.env.SCREENSHOT });
  }
  await page.click("#estop");
  result.click_utime = (await page.evaluate(() => window.lastEstopClick)) * 1000;
  await page.waitForFunction(() => document.getElementById("estop").textContent === "E-STOP SENT",
    { timeout: 5000 });
  // The monitor's ESTOP, or the running experiment's echo of it (the run vents with an e-stop
  // of its own that names the monitor's), whichever the page polled last.
  await page.waitForFunction(() => /^last e-stop: from (monitor|swimbench run: e-stop \(LCM ESTOP from monitor)/
    .test(document.getElementById("lastestop").textContent), { timeout: 5000 });
  result.errors = errors;
  result.ok = frames.size >= 3 && errors.length === 0 && ratios.length >= 5 &&
    median > 0.6 && median < 1.6;
} catch (e) {
  result.error = String(e);
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));
process.exit(result.ok ? 0 : 1);
