// The three.js side of the viewer: the mesh, its material, the grid pass that
// evaluates the modal sum once per node into a float target, the camera.
// No DOM beyond the canvas, no clock: main.js drives it.
import * as THREE from "three";
import { FRAGMENT, GRID_FRAGMENT, GRID_VERTEX, LANES, SHAPES_FRAGMENT, VERTEX, embeddedFragment } from "./shaders.js";

export function el(tag, attrs = {}, parent = document.body) {
  const e = document.createElement(tag);
  Object.assign(e, attrs);
  parent.appendChild(e);
  return e;
}

// The renderer of a parsed scene whose superposition is `sup`; options:
// width, height (pixels), eye (camera direction), superposition ("grid" or
// "vertex", lattices only).
export function createRenderer(scene, sup, options = {}) {
  const { header } = scene;
  const N = header.nodes, P = header.modes;
  const meshMode = !header.lattice;
  const embeddedMode = meshMode && !!header.embedded;
  // a lattice: the (n0 x n1) grid; a mesh: nodes laid out in rows of `width`
  const width = embeddedMode ? LANES * Math.ceil(Math.min(N, 2048) / LANES) : meshMode ? Math.min(N, 2048) : header.lattice.shape[1];
  const rows = meshMode ? Math.ceil(N / width) : header.lattice.shape[0];
  const [n0, n1] = [rows, width];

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
  const superposition = meshMode ? "grid" : options.superposition ?? "grid";
  const camera = new THREE.PerspectiveCamera(35, viewWidth / viewHeight, sphere.radius / 50, sphere.radius * 20);
  const eye = new THREE.Vector3(...(options.eye ?? header.eye ?? [0.4, -1.0, 0.5])).normalize();
  camera.position.copy(sphere.center).addScaledVector(eye, sphere.radius * 3.2);
  camera.up.set(0, 0, 1);
  camera.lookAt(sphere.center);
  uniforms.uLight.value.copy(eye).add(new THREE.Vector3(0, 0, 0.5)).normalize(); // a headlight

  function setModes(count, animate) {
    sup.setModes(count);
    if (meshMode) {
      // embedded: the shader is generated for the count; shapes: a loop bound
      if (embedded) sortEmbedded(sup.count);
      else uniforms.uCount.value = sup.count;
      uniforms.uMode.value = animate ? fetchMode : 0;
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
    uniforms.uMode.value = animate ? (superposition === "vertex" ? 1 : 2) : 0;
  }

  // this frame's amplitudes (3 p, mode-major) into the GPU's inputs
  function upload(q) {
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
  }

  function draw() {
    if (uniforms.uMode.value >= 2) {
      renderer.setRenderTarget(grid);
      renderer.render(gridScene, gridCamera);
      renderer.setRenderTarget(null);
    }
    renderer.render(world, camera);
  }

function gpuDisplacement() {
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
  }

  return {
    renderer, camera, mesh, geometry, sphere, uniforms, superposition, meshMode, embeddedMode,
    setModes, upload, draw, gpuDisplacement,
    setAnimated(on) { uniforms.uMode.value = on ? (superposition === "vertex" ? 1 : fetchMode) : 0; },
  };
}
