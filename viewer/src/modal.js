// Pure modal math of the viewer (no three.js, no DOM): scene parsing, mode
// shapes from their wave numbers, separable superposition, damped oscillators.
// The scene format is documented in src/modalmotion/viewer/scene.py.

const MAGIC = "MMSCENE\u0000";
const TYPES = { float32: Float32Array, uint32: Uint32Array, int32: Int32Array };

export function parseScene(buffer) {
  const bytes = new Uint8Array(buffer);
  const magic = String.fromCharCode(...bytes.subarray(0, 8));
  if (magic !== MAGIC) throw new Error("not a modalmotion scene (bad magic)");
  const view = new DataView(buffer);
  const length = view.getUint32(8, true);
  const header = JSON.parse(new TextDecoder().decode(bytes.subarray(12, 12 + length)));
  if (header.version !== 1) {
    throw new Error(`scene version ${header.version}; this viewer reads version 1`);
  }
  const body = 12 + length;
  const arrays = {};
  for (const [name, spec] of Object.entries(header.buffers)) {
    if (body + spec.offset + spec.length > buffer.byteLength) {
      throw new Error(`scene truncated: buffer ${name} ends past the file`);
    }
    const Type = TYPES[spec.dtype];
    const copy = buffer.slice(body + spec.offset, body + spec.offset + spec.length);
    arrays[name] = new Type(copy);
  }
  if (arrays.reference.length !== 3 * header.nodes) {
    throw new Error("scene sizes disagree: nodes and reference");
  }
  if (header.lattice) {
    const [n0, n1] = header.lattice.shape;
    if (n0 * n1 !== header.nodes) throw new Error("scene sizes disagree: nodes and lattice shape");
  } else if (header.embedded) {
    if (arrays.mode_index?.length !== 3 * header.modes) {
      throw new Error("scene sizes disagree: mode_index and modes (embedded: 3 per mode)");
    }
  } else if (arrays.shapes?.length !== header.nodes * header.modes) {
    throw new Error("scene sizes disagree: shapes, nodes and modes");
  }
  if (arrays.amplitudes.length !== header.frames * header.modes * 3) {
    throw new Error("scene sizes disagree: amplitudes, frames and modes");
  }
  const checks = { damping_ratio: [(v) => v >= 0, ">= 0"], frequency_scale: [(v) => v > 0, "> 0"] };
  for (const [key, [ok, words]] of Object.entries(checks)) {
    const value = header[key];
    if (value !== undefined && !(Number.isFinite(value) && ok(value))) {
      throw new Error(`scene header: ${key} ${value} must be a finite number ${words}`);
    }
  }
  return { header, ...arrays };
}

// (A, B, s) of one axis for mode index k: phase = (A i + B) mod 4n,
// value = s cos(pi / (2n) * phase) (the integer-phase closed form).
export function axisTerms(n, k, closed) {
  if (closed) {
    const j = Math.floor((k + 1) / 2);
    const sine = k % 2 === 0 && k > 0 && !(n % 2 === 0 && k === n - 1);
    const single = j === 0 || 2 * j === n;
    return [4 * j, sine ? -n : 0, Math.sqrt((single ? 1 : 2) / n)];
  }
  return [2 * k, k, Math.sqrt((k === 0 ? 1 : 2) / n)];
}

export function axisValue(n, terms, i) {
  const [a, b, s] = terms;
  const m = (((a * i + b) % (4 * n)) + 4 * n) % (4 * n);
  return s * Math.cos((Math.PI / (2 * n)) * m);
}

// Precomputed factors for the separable superposition
//   U(i0, i1) = sum_g X_g(i0) G_g(i1),  G_g(i1) = sum_{m in g} q_m Y_m(i1)
// where the groups g are the distinct axis-0 indices among the first p modes.
export class Superposition {
  constructor(scene) {
    const { header } = scene;
    this.scene = scene;
    [this.n0, this.n1] = header.lattice.shape;
    [this.closed0, this.closed1] = header.lattice.closed;
    this.p = header.modes;
    this.massScale = 1 / Math.sqrt(header.lattice.mass);
    const { n1, p } = this;
    this.y = new Float32Array(p * n1); // Y_m(i1), row per mode
    this.k0 = new Int32Array(p);
    for (let m = 0; m < p; m++) {
      this.k0[m] = scene.mode_index[2 * m];
      const t1 = axisTerms(n1, scene.mode_index[2 * m + 1], this.closed1);
      for (let j = 0; j < n1; j++) this.y[m * n1 + j] = axisValue(n1, t1, j);
    }
    this.setModes(p);
  }

  setModes(count) {
    this.count = Math.max(1, Math.min(this.p, count | 0));
    // groups: the distinct axis-0 indices, in increasing order
    const keys = [...new Set(Array.from(this.k0.subarray(0, this.count)))].sort((a, b) => a - b);
    const index = new Map(keys.map((k, g) => [k, g]));
    this.groupOf = Int32Array.from(this.k0.subarray(0, this.count), (k) => index.get(k));
    this.keys = keys;
    this.groups = keys.map((k) => axisTerms(this.n0, k, this.closed0));
    // an open axis 0 with k = 0..K-1: the shader runs the Chebyshev recurrence
    // cos(k theta), and the normalisations s_k are folded into the factors
    this.chebyshev = !this.closed0 && keys.every((k, g) => k === g);
    this.groupScale = this.groups.map(([, , s]) => (this.chebyshev ? s : 1));
    this.factor = new Float32Array(this.groups.length * this.n1 * 4);
  }

  // G factors (groups x n1 x RGBA, xyz used) for amplitudes q (p x 3)
  update(q) {
    const { n1, factor, y, groupOf } = this;
    factor.fill(0);
    const w = this.massScale;
    for (let m = 0; m < this.count; m++) {
      const ws = w * this.groupScale[groupOf[m]];
      const qx = q[3 * m] * ws, qy = q[3 * m + 1] * ws, qz = q[3 * m + 2] * ws;
      if (qx === 0 && qy === 0 && qz === 0) continue;
      const base = groupOf[m] * n1 * 4, row = m * n1;
      for (let j = 0; j < n1; j++) {
        const v = y[row + j], o = base + 4 * j;
        factor[o] += qx * v; factor[o + 1] += qy * v; factor[o + 2] += qz * v;
      }
    }
    return factor;
  }

  // Displacement at nodes (CPU evaluation of the same sum, for picking and tests)
  displacementAt(q, nodes) {
    this.update(q);
    const out = new Float64Array(3 * nodes.length);
    nodes.forEach((node, r) => {
      const i0 = Math.floor(node / this.n1), i1 = node % this.n1;
      this.groups.forEach((terms, g) => {
        const x = axisValue(this.n0, terms, i0) / this.groupScale[g];
        const o = (g * this.n1 + i1) * 4;
        for (let c = 0; c < 3; c++) out[3 * r + c] += x * this.factor[o + c];
      });
    });
    return out;
  }

  // Mode shape values of the first `count` modes at one node (for a push)
  shapesAt(node) {
    const i0 = Math.floor(node / this.n1), i1 = node % this.n1;
    const out = new Float64Array(this.count);
    for (let m = 0; m < this.count; m++) {
      const x = axisValue(this.n0, axisTerms(this.n0, this.k0[m], this.closed0), i0);
      out[m] = x * this.y[m * this.n1 + i1] * this.massScale;
    }
    return out;
  }
}

// Uploaded mode shapes (a mesh that is not a lattice): U = sum_m phi_m q_m,
// with phi (N x p) from the scene. Same interface as Superposition.
export class ShapeSuperposition {
  constructor(scene) {
    this.scene = scene;
    this.n = scene.header.nodes;
    this.p = scene.header.modes;
    this.setModes(this.p);
  }

  setModes(count) {
    this.count = Math.max(1, Math.min(this.p, count | 0));
    this.groups = [];
  }

  displacementAt(q, nodes) {
    const { shapes } = this.scene, p = this.p;
    const out = new Float64Array(3 * nodes.length);
    nodes.forEach((node, r) => {
      for (let m = 0; m < this.count; m++) {
        const v = shapes[node * p + m];
        for (let c = 0; c < 3; c++) out[3 * r + c] += v * q[3 * m + c];
      }
    });
    return out;
  }

  shapesAt(node) {
    return Float64Array.from(this.scene.shapes.subarray(node * this.p, node * this.p + this.count));
  }
}

// Modes of a volume lattice evaluated at any point of its box (embedded modes):
// mode m at box coordinate s_a (node i at s = i + 1/2) is
// prod_a s_am cos(pi / (2 n_a) * (A_am (s_a - 1/2) + B_am)), the integer-phase form of
// axisTerms with a continuous index. Nothing of size N x p is stored.
export class EmbeddedSuperposition {
  constructor(scene) {
    this.scene = scene;
    const e = scene.header.embedded;
    this.n = scene.header.nodes;
    this.p = scene.header.modes;
    this.shape = e.shape;
    this.origin = e.origin;
    this.size = e.size;
    this.massScale = 1 / Math.sqrt(e.mass ?? 1);
    this.terms = new Float64Array(9 * this.p); // per mode, per axis: A, B, s
    for (let m = 0; m < this.p; m++) {
      for (let a = 0; a < 3; a++) {
        const [A, B, s] = axisTerms(e.shape[a], scene.mode_index[3 * m + a], e.closed[a]);
        this.terms.set([A, B, a === 0 ? s * this.massScale : s], 9 * m + 3 * a);
      }
    }
    this.setModes(this.p);
  }

  setModes(count) {
    this.count = Math.max(1, Math.min(this.p, count | 0));
    this.groups = [];
  }

  // the mode values at one node (vertex), (count,)
  shapesAt(node) {
    const ref = this.scene.reference, t = this.terms;
    const s = [0, 1, 2].map((a) => ((ref[3 * node + a] - this.origin[a]) / this.size[a]) * this.shape[a] - 0.5);
    const out = new Float64Array(this.count);
    for (let m = 0; m < this.count; m++) {
      let v = 1;
      for (let a = 0; a < 3; a++) {
        const k = 9 * m + 3 * a;
        v *= t[k + 2] * Math.cos((Math.PI / (2 * this.shape[a])) * (t[k] * s[a] + t[k + 1]));
      }
      out[m] = v;
    }
    return out;
  }

  displacementAt(q, nodes) {
    const out = new Float64Array(3 * nodes.length);
    nodes.forEach((node, r) => {
      const v = this.shapesAt(node);
      for (let m = 0; m < this.count; m++) {
        for (let c = 0; c < 3; c++) out[3 * r + c] += v[m] * q[3 * m + c];
      }
    });
    return out;
  }
}

// Recorded amplitudes at time t (s): linear between frames, looped over the cycle
export function recordedAt(scene, t, out) {
  const { times, amplitudes } = scene;
  const T = times.length, width = scene.header.modes * 3;
  if (T === 1) { out.set(amplitudes.subarray(0, width)); return out; }
  const step = (times[T - 1] - times[0]) / (T - 1);
  const period = times[T - 1] - times[0] + step;
  let u = (((t - times[0]) % period) + period) % period + times[0];
  let k = 0;
  while (k < T - 1 && times[k + 1] <= u) k++;
  const next = (k + 1) % T;
  const span = k + 1 < T ? times[k + 1] - times[k] : step;
  const s = Math.min(1, Math.max(0, (u - times[k]) / span));
  const a = amplitudes.subarray(k * width, (k + 1) * width);
  const b = amplitudes.subarray(next * width, (next + 1) * width);
  for (let i = 0; i < width; i++) out[i] = (1 - s) * a[i] + s * b[i];
  return out;
}

// Damped modal oscillators integrated in closed form (free response after kicks):
// q'' + 2 zeta w q' + w^2 q = 0 per mode and component, state advanced exactly
// in every regime (under-, critically and over-damped), as Python's
// modalmotion.animate.ring_down (the same model: rigid modes get the slowest
// spring, w = frequencyScale sqrt(omega2)).
export class Oscillators {
  constructor(omega2, zeta, frequencyScale = 1) {
    this.w = Float64Array.from(omega2, (v) => Math.sqrt(Math.max(v, 0)) * frequencyScale);
    const positive = this.w.filter((v) => v > 0);
    const floor = positive.length ? Math.min(...positive) : 1;
    this.w = this.w.map((v) => (v > 0 ? v : floor)); // rigid modes: the slowest spring
    this.zeta = Math.max(0, zeta);
    this.q = new Float64Array(3 * omega2.length);
    this.v = new Float64Array(3 * omega2.length);
  }

  kick(shapes, force) {
    // an impulse F at one node: v_m += phi_m(node) F
    for (let m = 0; m < shapes.length; m++) {
      for (let c = 0; c < 3; c++) this.v[3 * m + c] += shapes[m] * force[c];
    }
  }

  step(dt) {
    for (let m = 0; m < this.w.length; m++) {
      // q(t) = (C + mu S) q0 + S v0, v(t) = -w^2 S q0 + (C - mu S) v0, with
      // mu = zeta w and C, S the homogeneous solutions of the regime
      const w = this.w[m], mu = this.zeta * w, d = w * w - mu * mu;
      let big, small;
      if (d > 1e-12 * w * w) {
        const wd = Math.sqrt(d), e = Math.exp(-mu * dt);
        big = e * Math.cos(wd * dt);
        small = (e * Math.sin(wd * dt)) / wd;
      } else if (d < -1e-12 * w * w) {
        // over-damped: cosh / sinh written with decaying exponentials only
        const g = Math.sqrt(-d), slow = Math.exp((g - mu) * dt), fast = Math.exp(-(g + mu) * dt);
        big = 0.5 * (slow + fast);
        small = (0.5 * (slow - fast)) / g;
      } else {
        const e = Math.exp(-mu * dt);
        big = e;
        small = dt * e;
      }
      for (let k = 3 * m; k < 3 * m + 3; k++) {
        const q0 = this.q[k], v0 = this.v[k];
        this.q[k] = (big + mu * small) * q0 + small * v0;
        this.v[k] = -w * w * small * q0 + (big - mu * small) * v0;
      }
    }
  }

  energy() {
    let e = 0;
    for (let m = 0; m < this.w.length; m++) {
      for (let k = 3 * m; k < 3 * m + 3; k++) {
        e += 0.5 * (this.v[k] ** 2 + this.w[m] ** 2 * this.q[k] ** 2);
      }
    }
    return e;
  }
}
