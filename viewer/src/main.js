// modalmotion viewer: a lattice mesh deformed every frame by modal superposition
// in a vertex shader. The axis-0 mode factors are evaluated in the shader from
// their wave numbers; the axis-1 sums G_g(i1) = sum_m q_m Y_m(i1) (p x n1 work)
// are uploaded as a small float texture each frame. No N x p basis is stored.
import * as THREE from "three";
import { EmbeddedSuperposition, Oscillators, ShapeSuperposition, Superposition, axisTerms, parseScene, recordedAt } from "./modal.js";

// The superposition u(i0, i1) = sum_g X_g(i0) G_g(i1): the axis-0 factors from
// their wave numbers, the axis-1 sums G from a (n1 x groups) float texture.
const SUPERPOSE = `
uniform sampler2D uFactor;   // (n1 x groups) RGBA32F: xyz = G_g(i1)
uniform sampler2D uTerms;    // (groups x 1) RGBA32F: A, B, s of axis 0
uniform int uGroups;
uniform int uChebyshev;      // 1: groups are k = 0..K-1 of an open axis 0
uniform float uN0;
vec3 superpose(vec2 lattice) {
  vec3 u = vec3(0.0);
  int column = int(lattice.y);
  if (uChebyshev == 1) {
    // open axis: X_k(i) = s_k cos(k theta), theta = pi (2i + 1) / (2 n0); the
    // cosines by the Chebyshev recurrence, s_k folded into the factors
    float c1 = cos(3.14159265358979 * (2.0 * lattice.x + 1.0) / (2.0 * uN0));
    float previous = 1.0, current = c1;
    if (uGroups > 0) u += texelFetch(uFactor, ivec2(column, 0), 0).xyz;
    if (uGroups > 1) u += c1 * texelFetch(uFactor, ivec2(column, 1), 0).xyz;
    for (int g = 2; g < uGroups; g++) {
      float next = 2.0 * c1 * current - previous;
      previous = current;
      current = next;
      u += next * texelFetch(uFactor, ivec2(column, g), 0).xyz;
    }
  } else {
    float quarter = 3.14159265358979 / (2.0 * uN0);
    for (int g = 0; g < uGroups; g++) {
      vec4 t = texelFetch(uTerms, ivec2(g, 0), 0);
      float phase = mod(t.x * lattice.x + t.y, 4.0 * uN0);
      u += t.z * cos(quarter * phase) * texelFetch(uFactor, ivec2(column, g), 0).xyz;
    }
  }
  return u;
}`;

// "vertex": every vertex evaluates the sum. "grid": one GPU pass evaluates it
// once per lattice node into a float texture (a fragment per node), and each
// vertex fetches its node's displacement: the same sum, no repeated work when
// the renderer shades a vertex more than once. An embedded scene's grid pass
// evaluates LANES nodes a fragment, one render target each (every amplitude
// read once for LANES nodes: on software GL the uniform reads, not the
// arithmetic, are the cost); node (row, col) is target col % LANES, texel
// (col / LANES, row).
const LANES = 4;
const VERTEX_HEAD = `
precision highp float;
precision highp sampler2D;
in vec2 lattice;
uniform sampler2D uDisplacement;  // (n1 x n0) RGBA32F, grid mode
${Array.from({ length: LANES - 1 }, (_, j) => `uniform sampler2D uDisplacement${j + 1};`).join("\n")}  // embedded: lanes 1..
uniform int uMode;                // 0: static, 1: vertex sum, 2: grid fetch, 3: embedded fetch
uniform float uColorScale;
out vec3 vWorld;
out float vMagnitude;
`;
const VERTEX = VERTEX_HEAD + SUPERPOSE + `
void main() {
  vec3 u = vec3(0.0);
  if (uMode == 1) u = superpose(lattice);
  else if (uMode == 2) u = texelFetch(uDisplacement, ivec2(int(lattice.y), int(lattice.x)), 0).xyz;
  else if (uMode == 3) {
    int col = int(lattice.y), lane = col % ${LANES};
    ivec2 at = ivec2(col / ${LANES}, int(lattice.x));
    u = texelFetch(uDisplacement, at, 0).xyz;
${Array.from({ length: LANES - 1 }, (_, j) => `    if (lane == ${j + 1}) u = texelFetch(uDisplacement${j + 1}, at, 0).xyz;`).join("\n")}
  }
  vMagnitude = length(u) * uColorScale;
  vec4 world = modelMatrix * vec4(position + u, 1.0);
  vWorld = world.xyz;
  gl_Position = projectionMatrix * viewMatrix * world;
}`;
const GRID_VERTEX = `
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;
// a mesh with uploaded shapes: node k = row * width + col, shapes texture
// (width x rows*p, R32F), amplitudes (p x 1 RGBA32F)
const SHAPES_FRAGMENT = `
precision highp float;
precision highp sampler2D;
uniform sampler2D uShapes;
uniform sampler2D uQ;
uniform int uCount;
uniform int uRows;
uniform int uNodes;
uniform int uWidth;
out vec4 outValue;
void main() {
  ivec2 at = ivec2(gl_FragCoord.xy);
  vec3 u = vec3(0.0);
  if (at.y * uWidth + at.x < uNodes) {
    for (int m = 0; m < uCount; m++) {
      u += texelFetch(uShapes, ivec2(at.x, m * uRows + at.y), 0).r * texelFetch(uQ, ivec2(m, 0), 0).xyz;
    }
  }
  outValue = vec4(u, 0.0);
}`;

// a mesh in the box of a volume lattice (embedded modes): the modes evaluated
// here from their wave numbers. Per axis one base angle of the vertex's box
// coordinate s (open: pi s / n; closed: 2 pi (s - 1/2) / n), whose cosine and
// sine are computed once in JS (the reference does not move); its harmonics by
// angle addition. The shader is generated for the modes in use (`codes`, sorted
// by harmonic: x, then y, then z): harmonics as named locals, the sum nested
// as sum_x X (sum_y Y (sum_z Z q)), so a mode costs one multiply-add. No loop,
// no indexed arrays (both slow on software GL), no trigonometry per frame,
// nothing of size N x p.
//
// embeddedSum: the embedded modes' sum for nodes 0..lanes-1 of a fragment (GLSL lines):
// per node its harmonics from the base angles c1_j, s1_j, then the nested sum
// with each statement written for every node in turn, so that each
// amplitude's uniform is read once and used at once for all of them.
function embeddedSum(codes, lanes) {
  const top = [0, 1, 2].map((a) => Math.max(0, ...codes.map((c) => c[a] >> 1)));
  const lines = [];
  for (let j = 0; j < lanes; j++) {
    ["x", "y", "z"].forEach((axis, a) => {
      const c = (h) => `c${axis}${h}_${j}`, sn = (h) => `s${axis}${h}_${j}`;
      lines.push(`  float ${c(0)} = 1.0, ${sn(0)} = 0.0;`);
      for (let h = 1; h <= top[a]; h++) {
        lines.push(`  float ${c(h)} = ${c(h - 1)} * c1_${j}.${axis} - ${sn(h - 1)} * s1_${j}.${axis};`);
        lines.push(`  float ${sn(h)} = ${sn(h - 1)} * c1_${j}.${axis} + ${c(h - 1)} * s1_${j}.${axis};`);
      }
    });
  }
  const factor = (axis, code, j) => `${code & 1 ? "s" : "c"}${axis}${code >> 1}_${j}`;
  const each = (f) => { for (let j = 0; j < lanes; j++) lines.push(f(j)); };
  let m = 0;
  while (m < codes.length) {
    const cx = codes[m][0];
    lines.push("  {");
    each((j) => `    vec3 ux_${j} = vec3(0.0);`);
    while (m < codes.length && codes[m][0] === cx) {
      const cy = codes[m][1], first = m;
      while (m < codes.length && codes[m][0] === cx && codes[m][1] === cy) m++;
      const group = codes.slice(first, m).map((c, i) => [c[2], first + i]);
      each((j) => `    ux_${j} += ${factor("y", cy, j)} * (${group.map(([cz, i]) => `${factor("z", cz, j)} * uQ${i}`).join(" + ")});`);
    }
    each((j) => `    u${j} += ${factor("x", cx, j)} * ux_${j};`);
    lines.push("  }");
  }
  return lines.join("\n");
}

// the grid pass of an embedded scene for these (sorted) mode codes, LANES nodes a fragment
function embeddedFragment(codes) {
  const lanes = Array.from({ length: LANES }, (_, j) => j);
  return `
precision highp float;
precision highp sampler2D;
uniform sampler2D uCos;      // (width x rows) RGBA32F: cos of each axis's base angle
uniform sampler2D uSin;      // (width x rows) RGBA32F: its sine (both computed once, in JS)
${codes.map((_, m) => `uniform vec3 uQ${m};`).join("\n")}  // per sorted mode: amplitudes (xyz) times its scale
${lanes.map((j) => `layout(location = ${j}) out vec4 out${j};`).join("\n")}
void main() {
  ivec2 at = ivec2(gl_FragCoord.xy);
${lanes.map((j) => `  ivec2 node_${j} = ivec2(${LANES} * at.x + ${j}, at.y);
  vec3 c1_${j} = texelFetch(uCos, node_${j}, 0).xyz, s1_${j} = texelFetch(uSin, node_${j}, 0).xyz;
  vec3 u${j} = vec3(0.0);`).join("\n")}
${embeddedSum(codes, LANES)}
${lanes.map((j) => `  out${j} = vec4(u${j}, 0.0);`).join("\n")}
}`;
}

const GRID_FRAGMENT = `
precision highp float;
precision highp sampler2D;
` + SUPERPOSE + `
out vec4 outValue;
void main() {
  // texel (x, y) = node (i1, i0)
  outValue = vec4(superpose(vec2(floor(gl_FragCoord.y), floor(gl_FragCoord.x))), 0.0);
}`;

const FRAGMENT = `
precision highp float;
in vec3 vWorld;
in float vMagnitude;
uniform int uColor;
uniform vec3 uLight;
out vec4 outColor;
vec3 ramp(float x) {  // a viridis-like ramp
  x = clamp(x, 0.0, 1.0);
  return mix(mix(vec3(0.55, 0.45, 0.7), vec3(0.13, 0.62, 0.6), smoothstep(0.0, 0.5, x)),
             vec3(0.99, 0.91, 0.14), smoothstep(0.5, 1.0, x));
}
void main() {
  vec3 n = normalize(cross(dFdx(vWorld), dFdy(vWorld)));
  float shade = 0.3 + 0.7 * abs(dot(n, normalize(uLight)));
  vec3 base = uColor == 1 ? ramp(vMagnitude) : vec3(0.85, 0.62, 0.55);
  outColor = vec4(base * shade, 1.0);
}`;

function el(tag, attrs = {}, parent = document.body) {
  const e = document.createElement(tag);
  Object.assign(e, attrs);
  parent.appendChild(e);
  return e;
}

export async function start(source, options = {}) {
  const buffer = source instanceof ArrayBuffer ? source : await (await fetch(source)).arrayBuffer();
  const scene = parseScene(buffer);
  const { header } = scene;
  const N = header.nodes, P = header.modes;
  const meshMode = !header.lattice;
  const embeddedMode = meshMode && !!header.embedded;
  // a lattice: the (n0 x n1) grid; a mesh: nodes laid out in rows of `width`
  const width = embeddedMode ? LANES * Math.ceil(Math.min(N, 2048) / LANES) : meshMode ? Math.min(N, 2048) : header.lattice.shape[1];
  const rows = meshMode ? Math.ceil(N / width) : header.lattice.shape[0];
  const [n0, n1] = [rows, width];
  const sup = embeddedMode ? new EmbeddedSuperposition(scene)
    : meshMode ? new ShapeSuperposition(scene) : new Superposition(scene);
  // the in-page oscillators: the scene's own damping and frequency scale (Python's)
  const osc = new Oscillators(scene.omega2, header.damping_ratio, options.frequencyScale ?? header.frequency_scale ?? 1);

  // --- three.js scene ------------------------------------------------------
  const canvas = document.getElementById("view") ?? el("canvas", { id: "view" });
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  const viewWidth = options.width ?? 640, viewHeight = options.height ?? 480;
  renderer.setSize(viewWidth, viewHeight, false);
  const world = new THREE.Scene();
  world.background = new THREE.Color(0x1d2230);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(scene.reference, 3));
  const lattice = new Float32Array(2 * N);
  for (let k = 0; k < N; k++) { lattice[2 * k] = Math.floor(k / n1); lattice[2 * k + 1] = k % n1; }
  geometry.setAttribute("lattice", new THREE.BufferAttribute(lattice, 2));
  geometry.setIndex(new THREE.BufferAttribute(scene.faces, 1));
  geometry.computeBoundingSphere();
  const sphere = geometry.boundingSphere;

  const makeTexture = (data, w, h) => {
    const tex = new THREE.DataTexture(data, w, h, THREE.RGBAFormat, THREE.FloatType);
    tex.minFilter = tex.magFilter = THREE.NearestFilter;
    tex.needsUpdate = true;
    return tex;
  };
  const uniforms = {
    uFactor: { value: null }, uTerms: { value: null }, uGroups: { value: 0 }, uChebyshev: { value: 0 },
    uDisplacement: { value: null }, uMode: { value: 0 },
    uN0: { value: n0 }, uColor: { value: 1 }, uColorScale: { value: 1 },
    uLight: { value: new THREE.Vector3(0.3, -0.6, 0.8) },
  };
  const material = new THREE.ShaderMaterial({
    vertexShader: VERTEX, fragmentShader: FRAGMENT, uniforms,
    glslVersion: THREE.GLSL3, side: THREE.DoubleSide,
  });
  const mesh = new THREE.Mesh(geometry, material);
  world.add(mesh);
  // the grid pass: a full-screen triangle pair into an n1 x n0 float target
  const lanes = embeddedMode ? LANES : 1;  // nodes a texel of the grid pass (one target each)
  const grid = new THREE.WebGLRenderTarget(n1 / lanes, n0, {
    count: lanes,
    type: THREE.FloatType, format: THREE.RGBAFormat, depthBuffer: false,
    minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter,
  });
  uniforms.uDisplacement.value = grid.textures[0];
  if (embeddedMode) {
    for (let j = 1; j < LANES; j++) uniforms[`uDisplacement${j}`] = { value: grid.textures[j] };
  }
  const fetchMode = embeddedMode ? 3 : 2;
  const gridScene = new THREE.Scene();
  const gridMaterial = new THREE.ShaderMaterial({
    vertexShader: GRID_VERTEX,
    fragmentShader: embeddedMode ? embeddedFragment([]) : meshMode ? SHAPES_FRAGMENT : GRID_FRAGMENT,
    uniforms, glslVersion: THREE.GLSL3,
  });
  gridScene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), gridMaterial));
  const qData = new Float32Array(4 * P);
  let embedded = null;  // an embedded scene's mode codes, their order and the uniforms
  // the first `count` modes sorted by their harmonic codes (x, then y, then z)
  function sortEmbedded(count) {
    const { codes } = embedded;
    embedded.order = Array.from({ length: count }, (_, m) => m).sort((i, j) =>
      codes[i][0] - codes[j][0] || codes[i][1] - codes[j][1] || codes[i][2] - codes[j][2] || i - j);
    embedded.q = Array.from({ length: count }, () => new THREE.Vector3());
    embedded.q.forEach((value, m) => { uniforms[`uQ${m}`] = { value }; });
    const sorted = embedded.order.map((m) => codes[m]);
    gridMaterial.fragmentShader = embeddedFragment(sorted);
    gridMaterial.needsUpdate = true;
  }
  if (embeddedMode) {
    // each vertex's base angles (cos, sin), one texel per node
    const e = header.embedded;
    const cosines = new Float32Array(4 * width * rows), sines = new Float32Array(4 * width * rows);
    for (let k = 0; k < N; k++) {
      for (let a = 0; a < 3; a++) {
        const sa = ((scene.reference[3 * k + a] - e.origin[a]) / e.size[a]) * e.shape[a];
        const beta = e.closed[a] ? (2 * Math.PI * (sa - 0.5)) / e.shape[a] : (Math.PI * sa) / e.shape[a];
        cosines[4 * k + a] = Math.cos(beta);
        sines[4 * k + a] = Math.sin(beta);
      }
    }
    // per mode: 2 h + sine on each axis (open: h = k; closed: h = (k + 1) / 2),
    // and the product of the three scales; the shader takes them as uniform
    // arrays, sorted by these codes (`sortEmbedded`, at every change of count)
    const codes = [], scales = new Float64Array(P);
    for (let m = 0; m < P; m++) {
      let scale = 1;
      const code = [0, 0, 0];
      for (let a = 0; a < 3; a++) {
        const k = scene.mode_index[3 * m + a], n = e.shape[a];
        const closed = e.closed[a];
        const h = closed ? Math.floor((k + 1) / 2) : k;
        const sine = closed && k % 2 === 0 && k > 0 && !(n % 2 === 0 && k === n - 1);
        scale *= sup.terms[9 * m + 3 * a + 2];
        code[a] = 2 * h + (sine ? 1 : 0);
      }
      codes.push(code);
      scales[m] = scale;
    }
    embedded = { codes, scales, order: [], q: [] };
    Object.assign(uniforms, {
      uCos: { value: makeTexture(cosines, width, rows) }, uSin: { value: makeTexture(sines, width, rows) },
      uCount: { value: P },
    });
  } else if (meshMode) {
    // shapes (N x p, node-major) into a (width x rows*p) single-channel texture
    const tex = new Float32Array(width * rows * P);
    for (let k = 0; k < N; k++) {
      const r = Math.floor(k / width), c = k % width;
      for (let m = 0; m < P; m++) tex[(m * rows + r) * width + c] = scene.shapes[k * P + m];
    }
    const shapes = new THREE.DataTexture(tex, width, rows * P, THREE.RedFormat, THREE.FloatType);
    shapes.minFilter = shapes.magFilter = THREE.NearestFilter;
    shapes.needsUpdate = true;
    Object.assign(uniforms, {
      uShapes: { value: shapes }, uQ: { value: makeTexture(qData, P, 1) },
      uCount: { value: P }, uRows: { value: rows }, uNodes: { value: N }, uWidth: { value: width },
    });
  }
  const gridCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  const superposition = meshMode ? "grid" : options.superposition
    ?? new URLSearchParams(globalThis.location?.search ?? "").get("superposition") ?? "grid";
  const camera = new THREE.PerspectiveCamera(35, viewWidth / viewHeight, sphere.radius / 50, sphere.radius * 20);
  const eye = new THREE.Vector3(...(options.eye ?? header.eye ?? [0.4, -1.0, 0.5])).normalize();
  camera.position.copy(sphere.center).addScaledVector(eye, sphere.radius * 3.2);
  camera.up.set(0, 0, 1);
  camera.lookAt(sphere.center);
  uniforms.uLight.value.copy(eye).add(new THREE.Vector3(0, 0, 0.5)).normalize(); // a headlight

  // --- state -----------------------------------------------------------------
  const state = {
    time: 0, playing: true, speed: 1, modes: P, animate: true,
    sliders: new Float64Array(P), recorded: new Float64Array(3 * P),
    q: new Float64Array(3 * P), updateMs: [], frameMs: [], fps: 0, frames: 0,
  };
  // amplitude scale for colouring and sliders: the largest recorded displacement
  let peak = 0;
  for (let t = 0; t < header.frames; t++) {
    let s = 0;
    for (let i = 0; i < 3 * P; i++) s += scene.amplitudes[t * 3 * P + i] ** 2;
    peak = Math.max(peak, Math.sqrt(s / N));
  }
  state.scale = peak > 0 ? peak : sphere.radius * 0.02;
  uniforms.uColorScale.value = 1 / (header.color_scale > 0 ? header.color_scale : 3 * state.scale);

  function setModes(count) {
    sup.setModes(count);
    state.modes = sup.count;
    if (meshMode) {
      if (embedded) sortEmbedded(sup.count);
      uniforms.uCount.value = sup.count;
      uniforms.uMode.value = state.animate ? fetchMode : 0;
      return;
    }
    const terms = new Float32Array(4 * sup.groups.length);
    sup.groups.forEach(([a, b, s], g) => terms.set([a, b, s, 0], 4 * g));
    uniforms.uTerms.value?.dispose();
    uniforms.uTerms.value = makeTexture(terms, Math.max(1, sup.groups.length), 1);
    uniforms.uFactor.value?.dispose();
    uniforms.uFactor.value = makeTexture(sup.factor, n1, Math.max(1, sup.groups.length));
    uniforms.uGroups.value = sup.groups.length;
    uniforms.uChebyshev.value = sup.chebyshev ? 1 : 0;
    uniforms.uMode.value = state.animate ? (superposition === "vertex" ? 1 : 2) : 0;
  }
  setModes(options.modes ?? P);

  function amplitudes() {
    recordedAt(scene, state.time, state.recorded);
    const q = state.q;
    for (let m = 0; m < P; m++) {
      for (let c = 0; c < 3; c++) {
        const k = 3 * m + c;
        q[k] = state.recorded[k] + osc.q[k] + (c === 2 ? state.sliders[m] : 0);
      }
    }
    return q;
  }

  function update() {
    const t0 = performance.now();
    const q = amplitudes();
    if (embedded) {
      embedded.order.forEach((m, s) => {
        const w = embedded.scales[m];
        embedded.q[s].set(w * q[3 * m], w * q[3 * m + 1], w * q[3 * m + 2]);
      });
    } else if (meshMode) {
      for (let m = 0; m < P; m++) qData.set([q[3 * m], q[3 * m + 1], q[3 * m + 2], 0], 4 * m);
      uniforms.uQ.value.needsUpdate = true;
    } else {
      sup.update(q);
      uniforms.uFactor.value.needsUpdate = true;
    }
    state.updateMs.push(performance.now() - t0);
    if (state.updateMs.length > 240) state.updateMs.shift();
  }

  // --- controls --------------------------------------------------------------
  const panel = document.getElementById("controls") ?? el("div", { id: "controls" });
  const row = (label) => { const d = el("div", { className: "row" }, panel); el("label", { textContent: label }, d); return d; };
  const play = el("button", { id: "play", textContent: "pause" }, row("play"));
  play.onclick = () => { state.playing = !state.playing; play.textContent = state.playing ? "pause" : "play"; };
  const speed = el("input", { id: "speed", type: "range", min: 0, max: 4, step: 0.05, value: 1 }, row("speed"));
  speed.oninput = () => { state.speed = Number(speed.value); };
  const span = header.frames > 1 ? (scene.times[header.frames - 1] - scene.times[0]) * header.frames / (header.frames - 1) : 1;
  const scrub = el("input", { id: "time", type: "range", min: 0, max: span, step: span / 500, value: 0 }, row("time"));
  scrub.oninput = () => { state.time = Number(scrub.value); };
  const lod = el("input", { id: "modes", type: "range", min: 1, max: P, step: 1, value: state.modes }, row("modes"));
  const lodText = el("span", { id: "modes-count", textContent: String(state.modes) }, lod.parentElement);
  lod.oninput = () => { setModes(Number(lod.value)); lodText.textContent = String(state.modes); };
  const color = el("input", { id: "color", type: "checkbox", checked: true }, row("colour by |U|"));
  color.onchange = () => { uniforms.uColor.value = color.checked ? 1 : 0; };
  const sliders = el("div", { id: "sliders" }, panel);
  (header.dominant ?? []).forEach((m) => {
    const d = el("div", { className: "row" }, sliders);
    const dims = embeddedMode ? 3 : 2;
    const index = scene.mode_index ? ` (${Array.from(scene.mode_index.subarray(dims * m, dims * m + dims)).join(",")})` : "";
    el("label", { textContent: `mode ${m}${index}` }, d);
    const s = el("input", { className: "mode-slider", type: "range", min: -1, max: 1, step: 0.01, value: 0 }, d);
    s.dataset.mode = String(m);
    s.oninput = () => { state.sliders[m] = Number(s.value) * state.scale * Math.sqrt(N) * 0.5; };
  });
  const fps = el("div", { id: "fps", textContent: "fps: -" }, panel);

  // click-and-drag: a push at the nearest node, along the drag (screen plane)
  const raycaster = new THREE.Raycaster();
  let drag = null;
  const ndc = (ev) => {
    const r = canvas.getBoundingClientRect();
    return new THREE.Vector2(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
  };
  function push(node, force) {
    osc.kick(sup.shapesAt(node), force);
  }
  canvas.addEventListener("pointerdown", (ev) => {
    raycaster.setFromCamera(ndc(ev), camera);
    const hit = raycaster.intersectObject(mesh)[0];
    if (!hit) return;
    const face = [hit.face.a, hit.face.b, hit.face.c];
    const pos = geometry.attributes.position;
    let best = face[0], bestD = Infinity;
    for (const v of face) {
      const d = hit.point.distanceToSquared(new THREE.Vector3().fromBufferAttribute(pos, v));
      if (d < bestD) { bestD = d; best = v; }
    }
    drag = { node: best, start: ndc(ev) };
  });
  window.addEventListener("pointerup", (ev) => {
    if (!drag) return;
    const end = ndc(ev);
    const dx = end.x - drag.start.x, dy = end.y - drag.start.y;
    const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
    const f = right.multiplyScalar(dx).addScaledVector(up, dy).multiplyScalar(sphere.radius * 2);
    if (f.lengthSq() === 0) f.copy(new THREE.Vector3().subVectors(camera.position, sphere.center).normalize().multiplyScalar(-sphere.radius * 0.2));
    push(drag.node, [f.x, f.y, f.z]);
    drag = null;
  });

  function draw() {
    if (uniforms.uMode.value >= 2) {
      renderer.setRenderTarget(grid);
      renderer.render(gridScene, gridCamera);
      renderer.setRenderTarget(null);
    }
    renderer.render(world, camera);
  }

  // --- loop ------------------------------------------------------------------
  let last = performance.now(), fpsStart = last, fpsFrames = 0;
  function frame(now) {
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    if (state.playing) {
      state.time += dt * state.speed;
      scrub.value = String(state.time % span);
    }
    osc.step(dt);
    update();
    draw();
    state.frames++;
    fpsFrames++;
    state.frameMs.push(dt * 1000);
    if (state.frameMs.length > 240) state.frameMs.shift();
    if (now - fpsStart > 500) {
      state.fps = (1000 * fpsFrames) / (now - fpsStart);
      fps.textContent = `fps: ${state.fps.toFixed(1)}  modal update: ${median(state.updateMs).toFixed(2)} ms  modes: ${state.modes}`;
      fpsStart = now; fpsFrames = 0;
    }
    requestAnimationFrame(frame);
  }
  update();
  draw(); // a first frame at once (screenshots, no-rAF pages)
  requestAnimationFrame(frame);

  const api = {
    header, state, setModes,
    setTime(t) { state.time = t; state.playing = false; play.textContent = "play"; },
    setAnimated(on) {
      state.animate = on;
      uniforms.uMode.value = on ? (superposition === "vertex" ? 1 : fetchMode) : 0;
    },
    superposition,
    // the GPU's superposition (grid pass) read back: (N x 3), node order
    gpuDisplacement() {
      update();
      renderer.setRenderTarget(grid);
      renderer.render(gridScene, gridCamera);
      // node (row, col) is lane col % lanes of texel (col / lanes, row)
      const texels = (n1 / lanes) * n0;
      const px = Array.from({ length: lanes }, (_, j) => {
        const buffer = new Float32Array(4 * texels);
        renderer.readRenderTargetPixels(grid, 0, 0, n1 / lanes, n0, buffer, undefined, j);
        return buffer;
      });
      renderer.setRenderTarget(null);
      const out = new Array(3 * N);
      for (let k = 0; k < N; k++) {
        const row = Math.floor(k / n1), col = k % n1;
        const at = 4 * (row * (n1 / lanes) + Math.floor(col / lanes));
        for (let c = 0; c < 3; c++) out[3 * k + c] = px[col % lanes][at + c];
      }
      return out;
    },
    push,
    // CPU evaluation of the current displacement at nodes (the shader's sum)
    displacementAt(nodes) { return Array.from(sup.displacementAt(amplitudes(), nodes)); },
    // Python's displacement of the last recorded frame (the scene's check buffer)
    check: () => Array.from(scene.check ?? []),
    energy: () => osc.energy(),
    axisTerms,
    medianUpdateMs: () => median(state.updateMs),
  };
  window.modalViewer = api;
  return api;
}

function median(values) {
  if (!values.length) return 0;
  const s = [...values].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

window.modalmotionStart = start;
