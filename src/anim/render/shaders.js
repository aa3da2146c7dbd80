// Shaders of the WebGL2 back end. A vertex is (x, y) in its item's local space, the centre
// (cx, cy) it is offset from (a stroke's centre line; the point itself for fills) and the index
// of its paint; the paint table (an RGBA32F texture, 4 texels a paint, 512 paints a row) holds
//   texel 0: a, b, c, d    texel 1: e, f, depth, widen    texel 2: premultiplied colour · alpha
// where [a..f] = dpr · view · item matrix maps local coordinates to device pixels (y down) and
// widen (1, or more for a hairline: webgl2.js) scales the vertex's offset from its centre.
export const PAINTS_PER_ROW = 512;

const VERTEX = `#version 300 es
layout(location = 0) in vec2 a_pos;
layout(location = 1) in float a_paint;
layout(location = 2) in vec2 a_centre;
uniform highp sampler2D u_paints;
uniform vec2 u_size;
flat out vec4 v_color;
void main() {
  int t = int(a_paint + 0.5) * 4;
  ivec2 at = ivec2(t & 2047, t >> 11);
  vec4 m0 = texelFetch(u_paints, at, 0);
  vec4 m1 = texelFetch(u_paints, at + ivec2(1, 0), 0);
  v_color = texelFetch(u_paints, at + ivec2(2, 0), 0);
  vec2 q = m1.w > 1.0 ? a_centre + m1.w * (a_pos - a_centre) : a_pos;
  vec2 d = vec2(m0.x * q.x + m0.z * q.y + m1.x, m0.y * q.x + m0.w * q.y + m1.y);
  gl_Position = vec4(d.x / u_size.x * 2.0 - 1.0, 1.0 - d.y / u_size.y * 2.0, m1.z, 1.0);
}`;

const FRAGMENT = `#version 300 es
precision mediump float;
flat in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }`;

export function compileProgram(gl) {
  const shader = (type, src) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, src); gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS) && !gl.isContextLost()) throw new Error(`shader: ${gl.getShaderInfoLog(s)}`);
    return s;
  };
  const p = gl.createProgram(), vs = shader(gl.VERTEX_SHADER, VERTEX), fs = shader(gl.FRAGMENT_SHADER, FRAGMENT);
  gl.attachShader(p, vs); gl.attachShader(p, fs); gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS) && !gl.isContextLost()) throw new Error(`program: ${gl.getProgramInfoLog(p)}`);
  gl.deleteShader(vs); gl.deleteShader(fs);
  return { program: p, size: gl.getUniformLocation(p, 'u_size'), paints: gl.getUniformLocation(p, 'u_paints') };
}
