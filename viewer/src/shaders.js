// The viewer's GLSL: the vertex shader (static, the sum per vertex, or a
// fetch of the grid pass), the grid passes (lattice factors, uploaded shapes,
// embedded modes generated for the modes in use) and the shading.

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
export const LANES = 4;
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
export const VERTEX = VERTEX_HEAD + SUPERPOSE + `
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
export const GRID_VERTEX = `
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;
// a mesh with uploaded shapes: node k = row * width + col, shapes texture
// (width x rows*p, R32F), amplitudes (p x 1 RGBA32F)
export const SHAPES_FRAGMENT = `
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
export function embeddedFragment(codes) {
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

export const GRID_FRAGMENT = `
precision highp float;
precision highp sampler2D;
` + SUPERPOSE + `
out vec4 outValue;
void main() {
  // texel (x, y) = node (i1, i0)
  outValue = vec4(superpose(vec2(floor(gl_FragCoord.y), floor(gl_FragCoord.x))), 0.0);
}`;

export const FRAGMENT = `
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
