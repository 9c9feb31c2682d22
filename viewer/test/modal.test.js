// The viewer's modal math against the shared fixture written by Python
// (tests/viewer/test_scene.py): the same scene, the same displacement.
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { fileURLToPath } from "node:url";
import { EmbeddedSuperposition, Oscillators, ShapeSuperposition, Superposition, axisTerms, axisValue, parseScene, recordedAt } from "../src/modal.js";

const buffer = readFileSync(new URL("./fixtures/tiny.mmscene", import.meta.url));
const raw = buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength);

test("the fixture parses with the header's sizes", () => {
  const s = parseScene(raw);
  assert.equal(s.header.format, "modalmotion-scene");
  assert.deepEqual(s.header.lattice.shape, [6, 10]);
  assert.equal(s.reference.length, 3 * 60);
  assert.equal(s.amplitudes.length, 5 * 12 * 3);
  assert.equal(s.faces.length, 2 * 5 * 10 * 3);
});

test("the separable superposition reproduces Python's Phi q (check buffer)", () => {
  const s = parseScene(raw);
  const sup = new Superposition(s);
  const last = s.amplitudes.subarray(4 * 36, 5 * 36);
  const nodes = [...Array(60).keys()];
  const u = sup.displacementAt(last, nodes);
  let worst = 0, scale = 0;
  for (let i = 0; i < u.length; i++) {
    worst = Math.max(worst, Math.abs(u[i] - s.check[i]));
    scale = Math.max(scale, Math.abs(s.check[i]));
  }
  assert.ok(scale > 0.1, "the fixture has motion");
  assert.ok(worst < 1e-4 * scale + 1e-5, `max error ${worst} of ${scale}`);
});

test("axis terms are the integer-phase cosines, orthonormal per axis", () => {
  for (const [n, closed] of [[6, false], [10, true], [7, true]]) {
    for (let k = 0; k < n; k++) {
      for (let l = 0; l < n; l++) {
        let dot = 0;
        for (let i = 0; i < n; i++) dot += axisValue(n, axisTerms(n, k, closed), i) * axisValue(n, axisTerms(n, l, closed), i);
        assert.ok(Math.abs(dot - (k === l ? 1 : 0)) < 1e-12, `n=${n} k=${k} l=${l} dot=${dot}`);
      }
    }
  }
});

test("fewer modes: the truncated sum", () => {
  const s = parseScene(raw);
  const sup = new Superposition(s);
  const q = s.amplitudes.subarray(4 * 36, 5 * 36);
  const all = sup.displacementAt(q, [7]);
  sup.setModes(1);
  const one = sup.displacementAt(q, [7]);
  const phi0 = sup.shapesAt(7)[0];
  for (let c = 0; c < 3; c++) assert.ok(Math.abs(one[c] - phi0 * q[c]) < 1e-5);
  assert.notDeepEqual(Array.from(all), Array.from(one));
});

test("recorded amplitudes: keys exact, linear between, looped", () => {
  const s = parseScene(raw);
  const out = new Float64Array(36);
  recordedAt(s, s.times[2], out);
  for (let i = 0; i < 36; i++) assert.ok(Math.abs(out[i] - s.amplitudes[2 * 36 + i]) < 1e-6);
  const period = s.times[4] - s.times[0] + (s.times[1] - s.times[0]);
  recordedAt(s, s.times[1] + period, out);
  for (let i = 0; i < 36; i++) assert.ok(Math.abs(out[i] - s.amplitudes[36 + i]) < 1e-5);
});

test("oscillators: closed-form step equals many small steps, energy decays", () => {
  const a = new Oscillators([0.5, 2.0, 0.0], 0.1);
  const b = new Oscillators([0.5, 2.0, 0.0], 0.1);
  a.kick([1, 0.5, 0.2], [0, 0, 1]);
  b.kick([1, 0.5, 0.2], [0, 0, 1]);
  const e0 = a.energy();
  a.step(1.0);
  for (let i = 0; i < 1000; i++) b.step(0.001);
  for (let i = 0; i < a.q.length; i++) assert.ok(Math.abs(a.q[i] - b.q[i]) < 1e-9);
  assert.ok(a.energy() < e0);
});

test("oscillators equal Python's ring_down in every regime (under-, critically, over-damped)", () => {
  // the same model: w = scale sqrt(omega2), rigid modes at the slowest spring
  const python = process.env.MODALMOTION_PYTHON
    ?? `${fileURLToPath(new URL(".", import.meta.url))}../../.venv/bin/python`;
  const omega2 = [0.0, 0.5, 2.0, 7.0], values = [0.3, 1.0, 0.5, -0.2], impulse = [0.2, -1.0, 0.5];
  const times = [0.0, 0.37, 1.0, 2.5, 6.0];
  for (const zeta of [0.0, 0.1, 1.0, 2.5]) {
    const script = `
import json, numpy as np
from modalmotion.animate import ring_down
q = ring_down(${JSON.stringify(omega2)}, ${JSON.stringify(values)}, ${JSON.stringify(impulse)},
              ${JSON.stringify(times)}, damping_ratio=${zeta}, frequency_scale=1.5)
print(json.dumps(q.tolist()))`;
    const expected = JSON.parse(execFileSync(python, ["-c", script], { encoding: "utf8" }));
    const osc = new Oscillators(omega2, zeta, 1.5);
    osc.kick(values, impulse);
    let now = 0, worst = 0, scale = 0;
    times.forEach((t, i) => {
      osc.step(t - now);
      now = t;
      expected[i].flat().forEach((v, k) => {
        worst = Math.max(worst, Math.abs(osc.q[k] - v));
        scale = Math.max(scale, Math.abs(v));
      });
    });
    assert.ok(scale > 0.05, `zeta ${zeta}: the oscillators move`);
    assert.ok(worst < 1e-9 * scale, `zeta ${zeta}: JS vs Python ${worst} of ${scale}`);
  }
});

test("bad scenes are refused with a reason", () => {
  const bad = new Uint8Array(raw.slice(0));
  bad[0] = 0x58;
  assert.throws(() => parseScene(bad.buffer), /bad magic/);
  assert.throws(() => parseScene(raw.slice(0, raw.byteLength - 64)), /truncated/);
});

test("the bundle in the Python package is built from these sources", async () => {
  const { build } = await import("esbuild");
  const result = await build({
    entryPoints: [new URL("../src/main.js", import.meta.url).pathname],
    bundle: true, minify: true, format: "iife", target: "es2020", write: false, legalComments: "eof",
  });
  const fresh = new TextDecoder().decode(result.outputFiles[0].contents);
  const shipped = readFileSync(new URL("../../src/modalmotion/viewer/static/viewer.js", import.meta.url), "utf-8");
  assert.ok(fresh === shipped, "src/modalmotion/viewer/static/viewer.js is stale: run 'make viewer'");
});

test("uploaded mode shapes (a mesh scene) reproduce Python's Phi q", () => {
  const file = readFileSync(new URL("./fixtures/mesh.mmscene", import.meta.url));
  const s = parseScene(file.buffer.slice(file.byteOffset, file.byteOffset + file.byteLength));
  assert.equal(s.header.kind, "mesh");
  assert.equal(s.shapes.length, 60 * 10);
  const sup = new ShapeSuperposition(s);
  const last = s.amplitudes.subarray(3 * 30, 4 * 30);
  const u = sup.displacementAt(last, [...Array(60).keys()]);
  let worst = 0, scale = 0;
  for (let i = 0; i < u.length; i++) {
    worst = Math.max(worst, Math.abs(u[i] - s.check[i]));
    scale = Math.max(scale, Math.abs(s.check[i]));
  }
  assert.ok(scale > 0.1 && worst < 1e-4 * scale, `max error ${worst} of ${scale}`);
});

test("embedded modes (a mesh in a volume lattice's box) reproduce Python's Phi q", () => {
  const file = readFileSync(new URL("./fixtures/embedded.mmscene", import.meta.url));
  const s = parseScene(file.buffer.slice(file.byteOffset, file.byteOffset + file.byteLength));
  assert.equal(s.header.kind, "embedded");
  assert.equal(s.shapes, undefined);  // nothing of size N x p in the file
  assert.equal(s.mode_index.length, 3 * 18);
  const sup = new EmbeddedSuperposition(s);
  const P = s.header.modes, T = s.header.frames;
  const last = s.amplitudes.subarray(3 * P * (T - 1), 3 * P * T);
  const u = sup.displacementAt(last, [...Array(s.header.nodes).keys()]);
  let worst = 0, scale = 0;
  for (let i = 0; i < u.length; i++) {
    worst = Math.max(worst, Math.abs(u[i] - s.check[i]));
    scale = Math.max(scale, Math.abs(s.check[i]));
  }
  assert.ok(scale > 0.1 && worst < 1e-4 * scale, `max error ${worst} of ${scale}`);
});
