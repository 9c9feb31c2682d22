// In-page benchmark of the viewer (headless Chromium, software WebGL here):
// for p modes, the median per-frame modal update (amplitudes + the p x n1
// factor sums + texture upload, timed in the page) and the frame rate of the
// animated mesh beside the same mesh held static (the same shader with no
// modal terms), alternated in the same page and run, the median of three
// pairs; for a lattice, the default grid pass (the sum once per node into a
// float texture) and the sum in the vertex shader; a mesh has the grid pass only.
// Usage: node bench.mjs SCENE.mmscene [p ...]   (a markdown table, then JSON)
import { execFileSync } from "node:child_process";
import { mkdirSync } from "node:fs";
import { chromium } from "playwright-core";

const FLAGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
];
const [scene, ...ps] = process.argv.slice(2);
const counts = ps.length ? ps.map(Number) : [20, 100, 400];
const cli = process.env.MODALMOTION ?? "../.venv/bin/modalmotion";
mkdirSync("test/artifacts", { recursive: true });
execFileSync(cli, ["view", scene, "--html", "test/artifacts/bench.html"]);
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium", args: FLAGS });
const page = await browser.newPage({ viewport: { width: 1000, height: 520 } });

async function run(seconds) {
  return page.evaluate(async (s) => {
    const v = window.modalViewer;
    v.state.updateMs.length = 0;
    const f0 = v.state.frames, t0 = performance.now();
    await new Promise((r) => setTimeout(r, s * 1000));
    return { fps: (v.state.frames - f0) / ((performance.now() - t0) / 1000), update: v.medianUpdateMs() };
  }, seconds);
}

const rows = [];
const median = (x) => [...x].sort((a, b) => a - b)[Math.floor(x.length / 2)];
let modes = ["grid", "vertex"];
for (let i = 0; i < modes.length; i++) {
const mode = modes[i];
await page.goto(`file://${process.cwd()}/test/artifacts/bench.html?superposition=${mode}`);
await page.waitForFunction(() => window.modalViewer?.state.frames > 3, null, { timeout: 60000 });
if (!(await page.evaluate(() => !!window.modalViewer.header.lattice))) modes = ["grid"];
for (const p of counts) {
  await page.evaluate((n) => { window.modalViewer.setModes(n); window.modalViewer.state.playing = true; }, p);
  const stat = [], anim = [], upd = [];
  for (let k = 0; k < 3; k++) {
    await page.evaluate(() => window.modalViewer.setAnimated(false));
    stat.push((await run(4)).fps);
    await page.evaluate(() => window.modalViewer.setAnimated(true));
    const a = await run(4);
    anim.push(a.fps);
    upd.push(a.update);
  }
  const r = { p, static_fps: median(stat), animated_fps: median(anim), update_ms: median(upd) };
  r.ratio = median(anim.map((a, k) => a / stat[k]));
  r.mode = mode;
  rows.push(r);
}
}
const header = await page.evaluate(() => window.modalViewer.header);
await browser.close();
const what = header.lattice ? `lattice ${header.lattice.shape.join("x")}`
  : header.embedded ? `embedded in ${header.embedded.shape.join("x")}` : "mesh";
console.log(`| ${what} (${header.nodes} nodes) | superposition | modal update ms (in page) | animated fps | static fps | animated / static |`);
console.log("|---|---|---:|---:|---:|---:|");
for (const r of rows) {
  const how = r.mode === "grid" ? "grid pass (default)" : "in the vertex shader";
  console.log(`| p = ${r.p} | ${how} | ${r.update_ms.toFixed(2)} | ${r.animated_fps.toFixed(1)} | ${r.static_fps.toFixed(1)} | ${r.ratio.toFixed(2)} |`);
}
console.log(JSON.stringify(rows));
