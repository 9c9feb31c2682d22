// The viewer's controls: the panel (play, speed, time, modes, colour, mode
// sliders, FPS readout) and click-and-drag pushes. They change the shared
// `state` or call back; the loop in main.js reads the state.
import * as THREE from "three";
import { el } from "./renderer.js";

// The panel of a scene; `actions` = { setModes(count), setColor(on) }.
export function createControls(scene, state, actions) {
  const { header } = scene;
  const P = header.modes, N = header.nodes;
  const panel = document.getElementById("controls") ?? el("div", { id: "controls" });
  const row = (label) => { const d = el("div", { className: "row" }, panel); el("label", { textContent: label }, d); return d; };
  const play = el("button", { id: "play", textContent: "pause" }, row("play"));
  const showPlaying = () => { play.textContent = state.playing ? "pause" : "play"; };
  play.onclick = () => { state.playing = !state.playing; showPlaying(); };
  const speed = el("input", { id: "speed", type: "range", min: 0, max: 4, step: 0.05, value: 1 }, row("speed"));
  speed.oninput = () => { state.speed = Number(speed.value); };
  const span = header.frames > 1 ? (scene.times[header.frames - 1] - scene.times[0]) * header.frames / (header.frames - 1) : 1;
  const scrub = el("input", { id: "time", type: "range", min: 0, max: span, step: span / 500, value: 0 }, row("time"));
  scrub.oninput = () => { state.time = Number(scrub.value); };
  const lod = el("input", { id: "modes", type: "range", min: 1, max: P, step: 1, value: state.modes }, row("modes"));
  const lodText = el("span", { id: "modes-count", textContent: String(state.modes) }, lod.parentElement);
  lod.oninput = () => { actions.setModes(Number(lod.value)); lodText.textContent = String(state.modes); };
  const color = el("input", { id: "color", type: "checkbox", checked: true }, row("colour by |U|"));
  color.onchange = () => { actions.setColor(color.checked); };
  const sliders = el("div", { id: "sliders" }, panel);
  (header.dominant ?? []).forEach((m) => {
    const d = el("div", { className: "row" }, sliders);
    const dims = header.embedded ? 3 : 2;
    const index = scene.mode_index ? ` (${Array.from(scene.mode_index.subarray(dims * m, dims * m + dims)).join(",")})` : "";
    el("label", { textContent: `mode ${m}${index}` }, d);
    const s = el("input", { className: "mode-slider", type: "range", min: -1, max: 1, step: 0.01, value: 0 }, d);
    s.dataset.mode = String(m);
    s.oninput = () => { state.sliders[m] = Number(s.value) * state.scale * Math.sqrt(N) * 0.5; };
  });
  const fps = el("div", { id: "fps", textContent: "fps: -" }, panel);
  return {
    span,
    showPlaying,
    showTime() { scrub.value = String(state.time % span); },
    showRate(text) { fps.textContent = text; },
  };
}

// Click-and-drag on the mesh: a push at the nearest vertex, along the drag in
// the screen plane (a click: a push into the surface); `push(node, force)`.
export function attachDrag(view, push) {
  const { renderer, camera, mesh, geometry, sphere } = view;
  const canvas = renderer.domElement;
  const raycaster = new THREE.Raycaster();
  let drag = null;
  const ndc = (ev) => {
    const r = canvas.getBoundingClientRect();
    return new THREE.Vector2(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
  };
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
}
