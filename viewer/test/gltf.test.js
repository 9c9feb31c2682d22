// The .glb export checked by the Khronos glTF validator (npm gltf-validator).
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync } from "node:fs";
import { test } from "node:test";
import { fileURLToPath } from "node:url";
import validator from "gltf-validator";

const here = fileURLToPath(new URL(".", import.meta.url));
const python = process.env.MODALMOTION_PYTHON ?? `${here}../../.venv/bin/python`;

test("an animated .glb passes the Khronos validator without errors or warnings", async () => {
  mkdirSync(`${here}artifacts`, { recursive: true });
  const path = `${here}artifacts/heart.glb`;
  const script = `
import numpy as np
from modalmotion.imaging import cylinder_faces
from modalmotion.io.gltf import save_glb
psi = 2 * np.pi * np.arange(16) / 16
z = np.linspace(-20, 20, 8)
base = np.stack(np.broadcast_arrays(20 * np.cos(psi)[None], 20 * np.sin(psi)[None], z[:, None]), -1).reshape(-1, 3)
s = 1 + 0.2 * np.sin(np.linspace(0, 2 * np.pi, 6, endpoint=False))
save_glb(${JSON.stringify(path)}, base[None] * s[:, None, None], cylinder_faces(8, 16), np.arange(6) * 0.1)
`;
  execFileSync(python, ["-c", script]);
  const report = await validator.validateBytes(new Uint8Array(readFileSync(path)));
  const { numErrors, numWarnings } = report.issues;
  assert.equal(numErrors, 0, JSON.stringify(report.issues.messages, null, 1));
  assert.equal(numWarnings, 0, JSON.stringify(report.issues.messages, null, 1));
  assert.equal(report.info.animationCount, 1);
  assert.equal(report.info.morphedPrimitivesCount ?? 1, 1);
});
