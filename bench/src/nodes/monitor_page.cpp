// The operator page: one file, no outside scripts, so that it opens at a tank without network.
// It polls /state.json five times a second and follows the live view (/frames.mjpg, one answer
// with every next frame), drawing the newest frame it has each time it has drawn the last.
namespace swimbench::bench::monitor {

const char* page_html() {
  return R"HTML(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>swimbench monitor</title>
<style>
body { font: 14px system-ui, sans-serif; margin: 0; background: #f4f4f2; color: #222; }
header { display: flex; align-items: center; gap: 1em; padding: 8px 16px; background: #263238; color: #fff; }
header h1 { font-size: 18px; margin: 0; flex: 1; }
#estop { font-size: 28px; font-weight: bold; padding: 18px 40px; background: #d50000; color: #fff;
         border: 4px solid #7f0000; border-radius: 12px; cursor: pointer; }
#estop:active { background: #7f0000; }
main { display: grid; grid-template-columns: minmax(320px, 640px) 1fr; gap: 16px; padding: 16px; }
section { background: #fff; border-radius: 6px; padding: 10px 14px; box-shadow: 0 1px 2px #0002; }
h2 { font-size: 15px; margin: 0 0 6px; }
table { border-collapse: collapse; width: 100%; }
td, th { text-align: left; padding: 2px 8px 2px 0; vertical-align: top; }
#camera { width: 100%; background: #000; display: block; }
.stale { color: #b00; }
.bad { color: #b00; font-weight: bold; }
</style></head>
<body>
<header><h1>swimbench monitor</h1><span id="link">connecting...</span>
<button id="estop" title="Space or E">E-STOP</button></header>
<main>
<div>
<section><h2>Camera <span id="frameinfo"></span></h2><canvas id="camera" width="640" height="480"></canvas>
<div id="bodyinfo"></div></section>
<section><h2>Curvature along the body (1/m, tail to head)</h2>
<canvas id="curvature" width="620" height="160"></canvas>
<div><span style="color:#1565c0">&#9644; measured</span>
<span style="color:#ef6c00">&#9644; commanded</span> <span id="commandinfo"></span></div></section>
</div>
<div>
<section><h2>Nodes</h2><table id="nodes"><tr><th>node</th><th>state</th><th>detail</th><th>age</th></tr></table></section>
<section><h2>Actuators</h2><div id="actstate"></div>
<table id="actuators"><tr><th>#</th><th>setpoint sent</th><th>measured</th></tr></table>
<div id="clamps"></div></section>
<section><h2>Gait and trials</h2><div id="plan"></div><div id="running"></div><div id="trial"></div>
<div id="lastestop"></div><div id="requests"></div></section>
</div>
</main>
<script>
"use strict";
const $ = (id) => document.getElementById(id);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
window.lastEstopClick = null;
function estop() {
  window.lastEstopClick = Date.now();
  fetch("/estop", { method: "POST" }).then((r) => {
    $("estop").textContent = r.ok ? "E-STOP SENT" : "E-STOP FAILED";
  }).catch(() => { $("estop").textContent = "E-STOP FAILED"; });
}
$("estop").addEventListener("click", estop);
document.addEventListener("keydown", (e) => {
  if (e.code === "Space" || e.key === "e" || e.key === "E") { e.preventDefault(); estop(); }
});
const text = (v) => (v === null || v === undefined ? "-" : String(v));
const fixed = (v) => (typeof v === "number" ? v.toFixed(3) : "-");
const age = (a) => (a < 0 ? "never" : a.toFixed(1) + " s");
function row(cells, cls) {
  const tr = document.createElement("tr");
  for (const c of cells) { const td = document.createElement("td"); td.textContent = c; tr.appendChild(td); }
  if (cls) tr.className = cls;
  return tr;
}
function table(id, rows) {
  const t = $(id);
  while (t.rows.length > 1) t.deleteRow(1);
  for (const r of rows) t.appendChild(r);
}
// Both curves on one scale, each over the body from tail (left) to head (right).
function drawCurvature(measured, commanded) {
  const c = $("curvature"), g = c.getContext("2d");
  g.clearRect(0, 0, c.width, c.height);
  g.strokeStyle = "#999"; g.lineWidth = 1; g.beginPath(); g.moveTo(0, c.height / 2); g.lineTo(c.width, c.height / 2); g.stroke();
  const v = measured.concat(commanded).filter((x) => x !== null);
  if (v.length < 2) return 0;
  const m = Math.max(1, ...v.map(Math.abs));
  let drawn = 0;
  for (const [k, colour] of [[commanded, "#ef6c00"], [measured, "#1565c0"]]) {
    if (k.length < 2) continue;
    g.strokeStyle = colour; g.lineWidth = 2; g.beginPath();
    let pen = false;
    k.forEach((x, i) => {
      if (x === null) { pen = false; return; }
      const px = (i / (k.length - 1)) * c.width, py = c.height / 2 - (x / m) * (c.height / 2 - 4);
      if (pen) g.lineTo(px, py); else g.moveTo(px, py);
      pen = true;
    });
    g.stroke();
    drawn += 1;
  }
  g.fillStyle = "#555"; g.fillText("+/-" + m.toFixed(1), 4, 12);
  return drawn;
}
function show(s) {
  $("link").textContent = "live";
  const cam = s.camera;
  $("frameinfo").textContent = cam.frame < 0 ? "(no frame yet)" :
    "frame " + cam.frame + ", " + age(cam.age_s) + " old, " + cam.lost + " lost";
  const b = s.body;
  $("bodyinfo").textContent = b.frame < 0 ? "no body state yet" :
    (b.valid ? "tracked, frame " + b.frame : "not tracked: " + b.reason) + " (" + age(b.age_s) + ")";
  const commanded = b.commanded_curvature || [];
  $("curvature").dataset.curves = drawCurvature(b.valid ? b.curvature : [], commanded);
  $("commandinfo").textContent = s.actuators_modelled === 0 ? "(commanded: start the monitor with --actuate)" :
    commanded.length ? "" : "(commanded: waiting for actuator status and a tracked body)";
  table("nodes", Object.entries(s.nodes).map(([name, n]) =>
    row([name, n.state, n.detail, age(n.age_s)], n.age_s > 3 ? "stale" : "")));
  const a = s.actuators;
  $("actstate").textContent = a.age_s < 0 ? "no ACTUATOR_STATUS yet" :
    "client " + a.client_state + ", fault " + a.fault + ", node " + a.node_state +
    (a.vent_reason && a.vent_reason !== "none" ? ", vented: " + a.vent_reason : "") +
    ", plan " + a.plan_id + (a.commander ? ", following " + a.commander : "");
  $("actstate").className = a.client_state === "streaming" ? "" : "bad";
  table("actuators", a.sent.map((x, i) => row([String(i), fixed(x), fixed(a.measured[i])])));
  $("clamps").textContent = "clamps: magnitude " + a.magnitude_clamps + ", slew " + a.slew_clamps;
  $("plan").textContent = "gait plan: " + (s.plan || "none seen");
  const r = s.running_trial;
  // TRIAL_PROGRESS comes four times a second while a trial runs: older than 2 s, none runs.
  $("running").textContent = "running: " + (r.line && r.age_s >= 0 && r.age_s < 2 ? r.line : "no trial");
  $("trial").textContent = "last trial: " + (s.last_trial || "none seen");
  $("lastestop").textContent = "last e-stop: " + (s.last_estop || "none");
  $("lastestop").className = s.last_estop ? "bad" : "";
  $("requests").textContent = "requests: " + s.requests.served + " served, " + s.requests.refused + " refused";
}
function poll() {
  fetch("/state.json").then((r) => r.json()).then(show)
    .catch(() => { $("link").textContent = "no connection"; })
    .finally(() => setTimeout(poll, 200));
}
// The live view: one answer carries every next frame (multipart, each part with its length and
// frame number). The reader keeps only the newest complete frame, and each drawing takes the
// newest there is, so a page that draws slowly shows fewer frames, never older ones.
const live = { newest: null, wake: null };
function findHeaderEnd(b) {
  for (let i = 0; i + 3 < b.length; ++i)
    if (b[i] === 13 && b[i + 1] === 10 && b[i + 2] === 13 && b[i + 3] === 10) return i;
  return -1;
}
// The bytes read so far as chunks; joined only as far as a part's headers or its whole length.
function takeBytes(chunks, n) {
  const out = new Uint8Array(n);
  let at = 0;
  while (at < n) {
    const c = chunks[0], k = Math.min(c.length, n - at);
    out.set(k === c.length ? c : c.subarray(0, k), at);
    at += k;
    if (k === c.length) chunks.shift(); else chunks[0] = c.subarray(k);
  }
  return out;
}
async function readLiveView(reader) {
  const chunks = [], ascii = new TextDecoder("latin1");
  let have = 0, length = -1, frame = -1;
  for (;;) {
    const { value, done } = await reader.read();
    if (done) return;
    chunks.push(value); have += value.length;
    for (;;) {
      if (length < 0) {
        if (have === 0) break;
        if (chunks.length > 1) { const all = takeBytes(chunks, have); chunks.push(all); }
        const end = findHeaderEnd(chunks[0].subarray(0, Math.min(chunks[0].length, 512)));
        if (end < 0) { if (have > 512) throw new Error("live view: a part without its headers"); break; }
        const head = ascii.decode(chunks[0].subarray(0, end));
        length = Number((/Content-Length: *(\d+)/i.exec(head) || [])[1]);
        frame = Number((/X-Frame: *(\d+)/i.exec(head) || [])[1]);
        if (!(length > 0)) throw new Error("live view: a part without its length");
        takeBytes(chunks, end + 4); have -= end + 4;
      }
      if (have < length + 2) break;
      const jpeg = takeBytes(chunks, length);
      takeBytes(chunks, 2); have -= length + 2;
      live.newest = { frame, jpeg };
      length = -1;
      if (live.wake) { live.wake(); live.wake = null; }
    }
  }
}
// WebCodecs decodes the bytes as they are (a page on localhost or https has it), and no larger
// than the page shows them: JPEG decodes to a fraction of its size for little of the cost.
// Elsewhere through a Blob, at full size.
async function decodeJpeg(jpeg, shownWidth, natural) {
  if (typeof ImageDecoder === "undefined")
    return createImageBitmap(new Blob([jpeg], { type: "image/jpeg" }));
  const init = { data: jpeg, type: "image/jpeg" };
  if (natural && shownWidth > 0 && shownWidth < natural.width) {
    init.desiredWidth = shownWidth;
    init.desiredHeight = Math.round((shownWidth * natural.height) / natural.width);
  }
  const d = new ImageDecoder(init);
  try { return (await d.decode()).image; } finally { d.close(); }
}
// The image's own size, from its frame header (SOFn), before any decoding.
function jpegSize(b) {
  for (let i = 2; i + 8 < b.length; ) {
    if (b[i] !== 0xff) return null;
    const m = b[i + 1], len = (b[i + 2] << 8) | b[i + 3];
    if (m >= 0xc0 && m <= 0xcf && m !== 0xc4 && m !== 0xc8 && m !== 0xcc)
      return { height: (b[i + 5] << 8) | b[i + 6], width: (b[i + 7] << 8) | b[i + 8] };
    i += 2 + len;
  }
  return null;
}
async function drawLiveView() {
  const img = $("camera"), g = img.getContext("2d");
  window.framesShown = 0;
  for (;;) {
    if (!live.newest) await new Promise((r) => { live.wake = r; });
    const { frame, jpeg } = live.newest;
    live.newest = null;
    try {
      const natural = jpegSize(jpeg);
      const bmp = await decodeJpeg(jpeg, Math.ceil(img.clientWidth * devicePixelRatio), natural);
      const w = bmp.displayWidth || bmp.width, h = bmp.displayHeight || bmp.height;
      if (img.width !== w || img.height !== h) { img.width = w; img.height = h; }
      g.drawImage(bmp, 0, 0);
      bmp.close();
      img.dataset.frame = frame;
      img.dataset.camera = natural ? natural.width + "x" + natural.height : "";
      window.framesShown += 1;
    } catch (e) { /* a frame that does not decode: the next one will */ }
  }
}
async function frames() {
  drawLiveView();
  for (;;) {
    try {
      const r = await fetch("/frames.mjpg", { cache: "no-store" });
      if (r.status === 200) await readLiveView(r.body.getReader()); else await sleep(500);
    } catch (e) {
      await sleep(500);
    }
  }
}
poll();
frames();
</script>
</body></html>
)HTML";
}

}  // namespace swimbench::bench::monitor
