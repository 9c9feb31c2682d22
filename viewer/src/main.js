// modalmotion viewer: a mesh deformed every frame by modal superposition on the
// GPU. This module wires the parts: the scene (modal.js: parsing, the modal
// sums on the CPU, the oscillators), the renderer (renderer.js, shaders.js),
// the controls (controls.js) and the loop; window.modalViewer is its API (a
// fixed-clock renderAt(t) for tests). No N x p basis is stored for lattices
// or embedded scenes.
import { attachDrag, createControls } from "./controls.js";
import { EmbeddedSuperposition, Oscillators, ShapeSuperposition, Superposition, axisTerms, parseScene, recordedAt } from "./modal.js";
import { createRenderer } from "./renderer.js";

export async function start(source, options = {}) {
  const buffer = source instanceof ArrayBuffer ? source : await (await fetch(source)).arrayBuffer();
  const scene = parseScene(buffer);
  const { header } = scene;
  const N = header.nodes, P = header.modes;
  const sup = !header.lattice && header.embedded ? new EmbeddedSuperposition(scene)
    : !header.lattice ? new ShapeSuperposition(scene) : new Superposition(scene);
  // the in-page oscillators: the scene's own damping and frequency scale (Python's)
  const osc = new Oscillators(scene.omega2, header.damping_ratio, options.frequencyScale ?? header.frequency_scale ?? 1);
  const view = createRenderer(scene, sup, {
    ...options,
    superposition: options.superposition
      ?? new URLSearchParams(globalThis.location?.search ?? "").get("superposition"),
  });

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
  state.scale = peak > 0 ? peak : view.sphere.radius * 0.02;
  view.uniforms.uColorScale.value = 1 / (header.color_scale > 0 ? header.color_scale : 3 * state.scale);

  function setModes(count) {
    view.setModes(count, state.animate);
    state.modes = sup.count;
  }
  setModes(options.modes ?? P);

  // the amplitudes at state.time: recorded + oscillators + sliders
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
    view.upload(amplitudes());
    state.updateMs.push(performance.now() - t0);
    if (state.updateMs.length > 240) state.updateMs.shift();
  }

  function push(node, force) {
    osc.kick(sup.shapesAt(node), force);
  }
  const controls = createControls(scene, state, {
    setModes,
    setColor(on) { view.uniforms.uColor.value = on ? 1 : 0; },
  });
  attachDrag(view, push);

  // --- loop ------------------------------------------------------------------
  let last = performance.now(), fpsStart = last, fpsFrames = 0;
  function frame(now) {
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    if (state.playing) {
      state.time += dt * state.speed;
      controls.showTime();
    }
    osc.step(dt);
    update();
    view.draw();
    state.frames++;
    fpsFrames++;
    state.frameMs.push(dt * 1000);
    if (state.frameMs.length > 240) state.frameMs.shift();
    if (now - fpsStart > 500) {
      state.fps = (1000 * fpsFrames) / (now - fpsStart);
      controls.showRate(`fps: ${state.fps.toFixed(1)}  modal update: ${median(state.updateMs).toFixed(2)} ms  modes: ${state.modes}`);
      fpsStart = now; fpsFrames = 0;
    }
    requestAnimationFrame(frame);
  }
  update();
  view.draw(); // a first frame at once (screenshots, no-rAF pages)
  requestAnimationFrame(frame);

  const api = {
    header, state, setModes,
    setTime(t) { state.time = t; state.playing = false; controls.showPlaying(); },
    // a fixed clock: pause, set the time, advance the oscillators by `dt`
    // (default 0) and draw now (tests, screenshots, frame-by-frame export)
    renderAt(t, dt = 0) {
      api.setTime(t);
      if (dt > 0) osc.step(dt);
      update();
      view.draw();
    },
    setAnimated(on) {
      state.animate = on;
      view.setAnimated(on);
    },
    superposition: view.superposition,
    // the GPU's superposition (grid pass) read back: (N x 3), node order
    gpuDisplacement() {
      update();
      return view.gpuDisplacement();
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
