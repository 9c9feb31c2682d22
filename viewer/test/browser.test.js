// Browser tests: the viewer in headless Chromium (Debian's, driven by
// playwright-core; launch flags of ../shared/docs/browser.md). The page is
// the self-contained HTML that `modalmotion view FIXTURE --html` writes.
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { existsSync, mkdirSync } from "node:fs";
import { after, before, test } from "node:test";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const here = fileURLToPath(new URL(".", import.meta.url));
const artifacts = `${here}artifacts`;
const cli = process.env.MODALMOTION ?? `${here}../../.venv/bin/modalmotion`;
const executablePath = process.env.CHROMIUM ?? "/usr/bin/chromium";
export const FLAGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
];

let browser, page;
const errors = [];

before(async () => {
  assert.ok(existsSync(executablePath), `no browser at ${executablePath}: apt-get install chromium`);
  mkdirSync(artifacts, { recursive: true });
  execFileSync(cli, ["view", `${here}fixtures/tiny.mmscene`, "--html", `${artifacts}/tiny.html`]);
  browser = await chromium.launch({ executablePath, args: FLAGS });
  page = await browser.newPage({ viewport: { width: 1000, height: 520 } });
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(`file://${artifacts}/tiny.html`);
  await page.waitForFunction(() => window.modalViewer?.state.frames > 3, null, { timeout: 30000 });
});

after(async () => { await browser?.close(); });

async function pixels(name) {
  const png = await page.locator("#view").screenshot({ path: `${artifacts}/${name}.png` });
  return png;
}

async function rendered() {
  // wait two animation frames so that a change reaches the canvas
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

test("loads without console errors", () => {
  assert.deepEqual(errors, []);
});

test("the canvas is not blank", async () => {
  const { covered, colours } = await page.evaluate(() => {
    const c = document.getElementById("view");
    const g = document.createElement("canvas");
    g.width = c.width; g.height = c.height;
    const ctx = g.getContext("2d");
    ctx.drawImage(c, 0, 0);
    const d = ctx.getImageData(0, 0, g.width, g.height).data;
    const set = new Set();
    let hit = 0, n = 0;
    for (let i = 0; i < d.length; i += 4 * 7) {
      n++;
      set.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      // the background is #1d2230: count pixels of the mesh
      if (Math.abs(d[i] - 0x1d) + Math.abs(d[i + 1] - 0x22) + Math.abs(d[i + 2] - 0x30) > 30) hit++;
    }
    return { covered: hit / n, colours: set.size };
  });
  await pixels("loaded");
  assert.ok(covered > 0.1, `the mesh covers ${(100 * covered).toFixed(1)} % of the canvas`);
  assert.ok(colours > 5, `only ${colours} colours: no shading`);
});

test("the GPU superposition equals the CPU sum of the same modes", async () => {
  await page.evaluate(() => window.modalViewer.setTime(0.07));
  const [gpu, cpu] = await page.evaluate(() => {
    const v = window.modalViewer;
    const nodes = [...Array(v.header.nodes).keys()];
    return [v.gpuDisplacement(), v.displacementAt(nodes)];
  });
  let worst = 0, scale = 0;
  for (let i = 0; i < cpu.length; i++) {
    worst = Math.max(worst, Math.abs(gpu[i] - cpu[i]));
    scale = Math.max(scale, Math.abs(cpu[i]));
  }
  assert.ok(scale > 0.5, "the fixture moves at t = 0.07 s");
  assert.ok(worst < 1e-4 * scale, `GPU vs CPU: ${worst} of ${scale}`);
});

test("renderAt: a fixed clock draws the same picture for the same time", async () => {
  const [a, b, c] = await page.evaluate(() => {
    const v = window.modalViewer;
    const view = document.getElementById("view");
    const grab = () => {
      const g = document.createElement("canvas");
      g.width = view.width; g.height = view.height;
      const ctx = g.getContext("2d");
      ctx.drawImage(view, 0, 0);
      return Array.from(ctx.getImageData(0, 0, g.width, g.height).data);
    };
    v.renderAt(0.2);
    const first = grab();
    v.renderAt(0.1);
    const other = grab();
    v.renderAt(0.2);
    return [first, grab(), other];
  });
  const differ = (x, y) => x.reduce((n, value, i) => n + (value !== y[i] ? 1 : 0), 0);
  assert.equal(differ(a, b), 0, "the same time, the same pixels");
  assert.ok(differ(a, c) > 100, "another time, another picture");
  assert.equal(await page.evaluate(() => window.modalViewer.state.playing), false);
  await page.evaluate(() => { window.modalViewer.state.playing = true; });
});

test("the mesh moves between two times", async () => {
  await page.evaluate(() => window.modalViewer.setTime(0.0));
  await rendered();
  const a = await page.evaluate(() => window.modalViewer.displacementAt([0, 17, 33]));
  const shotA = await pixels("time-0");
  await page.evaluate(() => window.modalViewer.setTime(0.12));
  await rendered();
  const b = await page.evaluate(() => window.modalViewer.displacementAt([0, 17, 33]));
  const shotB = await pixels("time-0.12");
  const moved = Math.max(...a.map((v, i) => Math.abs(v - b[i])));
  assert.ok(moved > 0.5, `nodes moved ${moved} mm`);
  assert.notDeepEqual(shotA, shotB);
});

test("a mode slider changes the geometry", async () => {
  await page.evaluate(() => window.modalViewer.setTime(0.0));
  await rendered();
  const before = await page.evaluate(() => window.modalViewer.displacementAt([5, 25, 45]));
  const shot0 = await pixels("slider-0");
  const slider = page.locator(".mode-slider").first();
  await slider.fill("1");
  await rendered();
  const after = await page.evaluate(() => window.modalViewer.displacementAt([5, 25, 45]));
  const shot1 = await pixels("slider-1");
  const change = Math.max(...before.map((v, i) => Math.abs(v - after[i])));
  assert.ok(change > 0.1, `slider moved nodes by ${change} mm`);
  assert.notDeepEqual(shot0, shot1);
  await slider.fill("0");
});

test("a drag on the surface excites motion", async () => {
  assert.equal(await page.evaluate(() => window.modalViewer.energy()), 0);
  const box = await page.locator("#view").boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 60, y - 30, { steps: 4 });
  await page.mouse.up();
  const energy = await page.evaluate(() => window.modalViewer.energy());
  assert.ok(energy > 0, "the push gave the oscillators energy");
  await page.waitForTimeout(200);
  await pixels("after-push");
});

test("the FPS readout works", async () => {
  await page.waitForTimeout(1200);
  const text = await page.locator("#fps").textContent();
  const fps = Number(/fps: ([\d.]+)/.exec(text)?.[1]);
  assert.ok(fps > 0, `readout: ${text}`);
  assert.match(text, /modal update: [\d.]+ ms/);
});

test("level of detail: fewer modes, fewer shader groups", async () => {
  await page.locator("#modes").fill("3");
  const count = await page.locator("#modes-count").textContent();
  assert.equal(count, "3");
  assert.equal(await page.evaluate(() => window.modalViewer.state.modes), 3);
});

test("a mesh with uploaded shapes: the GPU pass equals the CPU sum", async () => {
  execFileSync(cli, ["view", `${here}fixtures/mesh.mmscene`, "--html", `${artifacts}/mesh.html`]);
  const other = await browser.newPage({ viewport: { width: 1000, height: 520 } });
  const problems = [];
  other.on("pageerror", (e) => problems.push(String(e)));
  other.on("console", (m) => { if (m.type() === "error") problems.push(m.text()); });
  await other.goto(`file://${artifacts}/mesh.html`);
  await other.waitForFunction(() => window.modalViewer?.state.frames > 3, null, { timeout: 30000 });
  await other.evaluate(() => window.modalViewer.setTime(0.1));
  const [gpu, cpu] = await other.evaluate(() => {
    const v = window.modalViewer;
    return [v.gpuDisplacement(), v.displacementAt([...Array(v.header.nodes).keys()])];
  });
  let worst = 0, scale = 0;
  for (let i = 0; i < cpu.length; i++) {
    worst = Math.max(worst, Math.abs(gpu[i] - cpu[i]));
    scale = Math.max(scale, Math.abs(cpu[i]));
  }
  await other.locator("#view").screenshot({ path: `${artifacts}/mesh.png` });
  await other.close();
  assert.deepEqual(problems, []);
  assert.ok(scale > 0.1, "the mesh fixture moves at t = 0.1 s");
  assert.ok(worst < 1e-4 * scale, `GPU vs CPU: ${worst} of ${scale}`);
});

test("embedded modes: the shader's evaluation equals the CPU's and Python's", async () => {
  execFileSync(cli, ["view", `${here}fixtures/embedded.mmscene`, "--html", `${artifacts}/embedded.html`]);
  const other = await browser.newPage({ viewport: { width: 1000, height: 520 } });
  const problems = [];
  other.on("pageerror", (e) => problems.push(String(e)));
  other.on("console", (m) => { if (m.type() === "error") problems.push(m.text()); });
  await other.goto(`file://${artifacts}/embedded.html`);
  await other.waitForFunction(() => window.modalViewer?.state.frames > 3, null, { timeout: 30000 });
  // the last recorded frame: Python wrote its displacement in the check buffer
  const [gpu, cpu, check, fewer] = await other.evaluate(() => {
    const v = window.modalViewer;
    v.setTime(0.4);
    const all = [...Array(v.header.nodes).keys()];
    const full = [v.gpuDisplacement(), v.displacementAt(all), v.check()];
    v.setModes(7);  // the shader is generated again for the first 7 modes
    return [...full, [v.gpuDisplacement(), v.displacementAt(all)]];
  });
  let worst = 0, worstPython = 0, scale = 0;
  for (let i = 0; i < cpu.length; i++) {
    worst = Math.max(worst, Math.abs(gpu[i] - cpu[i]));
    worstPython = Math.max(worstPython, Math.abs(gpu[i] - check[i]));
    scale = Math.max(scale, Math.abs(cpu[i]));
  }
  await other.locator("#view").screenshot({ path: `${artifacts}/embedded.png` });
  await other.close();
  assert.deepEqual(problems, []);
  assert.ok(scale > 0.1, "the embedded fixture moves at its last frame");
  // float32 throughout (the base angles' cos / sin from JS; software GL's own
  // cos is good to about 1e-4 only): measured 2.5e-7 of 1.98 mm
  assert.ok(worst < 1e-5 * scale, `GPU vs CPU: ${worst} of ${scale}`);
  assert.ok(worstPython < 1e-5 * scale, `GPU vs Python: ${worstPython} of ${scale}`);
  const [gpu7, cpu7] = fewer;
  let worst7 = 0, change = 0;
  for (let i = 0; i < cpu7.length; i++) {
    worst7 = Math.max(worst7, Math.abs(gpu7[i] - cpu7[i]));
    change = Math.max(change, Math.abs(cpu7[i] - cpu[i]));
  }
  assert.ok(change > 0.01 * scale, "7 modes of 18 move the mesh otherwise");
  assert.ok(worst7 < 1e-5 * scale, `GPU vs CPU with 7 modes: ${worst7} of ${scale}`);
});

test("embedded modes: the rendered mesh equals the same modes uploaded as shapes", async () => {
  // two code paths to one picture: the generated four-nodes-a-texel pass and
  // its per-vertex fetch, against the uploaded-shapes pass (checked above)
  const pictures = [];
  for (const name of ["embedded", "embedded_shapes"]) {
    execFileSync(cli, ["view", `${here}fixtures/${name}.mmscene`, "--html", `${artifacts}/${name}.html`]);
    const other = await browser.newPage({ viewport: { width: 1000, height: 520 } });
    await other.goto(`file://${artifacts}/${name}.html`);
    await other.waitForFunction(() => window.modalViewer?.state.frames > 3, null, { timeout: 30000 });
    pictures.push(await other.evaluate(async () => {
      window.modalViewer.setTime(0.3);
      await new Promise((r) => setTimeout(r, 300));
      const view = document.getElementById("view");
      const copy = document.createElement("canvas");
      copy.width = view.width; copy.height = view.height;
      const ctx = copy.getContext("2d");
      ctx.drawImage(view, 0, 0);
      return Array.from(ctx.getImageData(0, 0, copy.width, copy.height).data);
    }));
    await other.close();
  }
  const [a, b] = pictures;
  assert.equal(a.length, b.length);
  let differ = 0, background = 0;
  for (let i = 0; i < a.length; i += 4) {
    const d = Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]);
    if (d > 12) differ++;
    if (a[i] === a[0] && a[i + 1] === a[1] && a[i + 2] === a[2]) background++;
  }
  const pixels = a.length / 4;
  assert.ok(background < 0.97 * pixels, "the mesh covers part of the picture");
  assert.ok(differ < 0.002 * pixels, `${differ} of ${pixels} pixels differ`);
});

test("the served viewer (modalmotion view, 127.0.0.1) loads its scene", async () => {
  const { spawn } = await import("node:child_process");
  const server = spawn(cli, ["view", `${here}fixtures/tiny.mmscene`, "--seconds", "30"]);
  try {
    const url = await new Promise((resolve, reject) => {
      let text = "";
      server.stdout.on("data", (chunk) => {
        text += chunk;
        const m = /http:\/\/127\.0\.0\.1:\d+\//.exec(text);
        if (m) resolve(m[0]);
      });
      server.on("exit", () => reject(new Error(`the server stopped: ${text}`)));
      setTimeout(() => reject(new Error("no URL printed")), 20000);
    });
    const served = await browser.newPage();
    const problems = [];
    served.on("pageerror", (e) => problems.push(String(e)));
    await served.goto(url);
    await served.waitForFunction(() => window.modalViewer?.state.frames > 3, null, { timeout: 30000 });
    assert.equal(await served.evaluate(() => window.modalViewer.header.title), "tiny");
    assert.deepEqual(problems, []);
    await served.close();
  } finally {
    server.kill();
  }
});
