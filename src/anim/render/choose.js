// Which back end 'auto' means here: WebGL2 only on a hardware GPU. Software GL (SwiftShader,
// llvmpipe, ...) rasterises triangle by triangle on the CPU and is slower than Canvas2D, so it is
// used only when asked for. The renderer string decides when it can (WEBGL_debug_renderer_info,
// or RENDERER, which Chrome now unmasks); otherwise a short probe times a few large triangles.
export const SOFTWARE = /swiftshader|llvmpipe|softpipe|software|basic render|mesa offscreen|lavapipe/i;
const PROBE_MS = 12;

let probed = null;

/** What the WebGL2 of this page is: { available, renderer, software, why }; measured once. */
export function probeWebGL2() {
  if (probed) return probed;
  let canvas = null;
  try {
    canvas = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(256, 256) : document.createElement('canvas');
    canvas.width = 256; canvas.height = 256;
  } catch { return (probed = { available: false, renderer: '', software: false, why: 'no canvas' }); }
  const gl = canvas.getContext('webgl2', { antialias: false, depth: false, stencil: false, failIfMajorPerformanceCaveat: false });
  if (!gl) return (probed = { available: false, renderer: '', software: false, why: 'WebGL2 is not available' });
  probed = describe(gl);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return probed;
}

/** The renderer string of a context and whether it is software. */
export function describe(gl) {
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  const renderer = String((ext && gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)) || gl.getParameter(gl.RENDERER) || '');
  if (SOFTWARE.test(renderer)) return { available: true, renderer, software: true, why: `software GL (${renderer})` };
  const ms = timeProbe(gl);
  if (ms > PROBE_MS) return { available: true, renderer, software: true, why: `slow GL (${ms.toFixed(1)} ms probe, ${renderer})` };
  return { available: true, renderer, software: false, why: `hardware GL (${renderer})` };
}

// 64 triangles over the whole 256 x 256 canvas (4 M fragments) and a 1-pixel read-back: well
// under a millisecond on any GPU, 10 ms and more on a CPU rasteriser.
function timeProbe(gl) {
  try {
    const vs = gl.createShader(gl.VERTEX_SHADER), fs = gl.createShader(gl.FRAGMENT_SHADER);
    gl.shaderSource(vs, '#version 300 es\nvoid main(){vec2 p=vec2(gl_VertexID%3==1?3.0:-1.0,gl_VertexID%3==2?3.0:-1.0);gl_Position=vec4(p,0.0,1.0);}');
    gl.shaderSource(fs, '#version 300 es\nprecision mediump float;out vec4 o;void main(){o=vec4(0.01);}');
    gl.compileShader(vs); gl.compileShader(fs);
    const prog = gl.createProgram();
    gl.attachShader(prog, vs); gl.attachShader(prog, fs); gl.linkProgram(prog);
    gl.useProgram(prog);
    gl.enable(gl.BLEND); gl.blendFunc(gl.ONE, gl.ONE);
    const px = new Uint8Array(4);
    gl.drawArrays(gl.TRIANGLES, 0, 3); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); // warm-up
    const t0 = performance.now();
    gl.drawArrays(gl.TRIANGLES, 0, 3 * 64);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return performance.now() - t0;
  } catch { return Infinity; }
}

/** chooseBackend('auto' | 'webgl2' | 'canvas2d') -> { kind, reason }. */
export function chooseBackend(setting = 'auto') {
  if (setting === 'canvas2d') return { kind: 'canvas2d', reason: 'Canvas2D asked for' };
  const p = probeWebGL2();
  if (!p.available) return { kind: 'canvas2d', reason: `${p.why}: Canvas2D` };
  if (setting === 'webgl2') return { kind: 'webgl2', reason: `WebGL2 asked for: ${p.why}` };
  return p.software ? { kind: 'canvas2d', reason: `${p.why}: Canvas2D is faster` } : { kind: 'webgl2', reason: p.why };
}
