// The WebGL2 back end. Shapes are tessellated once per shape change (pack.js); a frame uploads
// only the paint table (matrices, colours · alpha, depths) and draws runs of layers:
//   fills:   stencil-then-cover: the fans add +1 / -1 (front / back faces) to the stencil, so it
//            holds the winding number; the cover box paints where it is nonzero (or odd) and
//            zeroes the stencil as it goes.
//   strokes: triangles at the paint's own depth with depth test LESS, so a stroke's overlapping
//            pieces (joins) paint a pixel once, and later paints (nearer) still paint over it.
// Hairlines: a stroke thinner than a device pixel would be cut into dashes by the rasteriser
// (a triangle paints only the pixels whose sample points it covers). It is drawn 1.25 device
// pixels wide about its centre line instead (each vertex moved out from its centre: stroke.js)
// with its alpha scaled by the coverage, width / 1.25 px, as hairline renderers (Skia, Direct2D)
// do: the same ink, and no gaps, at any zoom. Why 1.25 and not 1: a strip 1.25 px across holds a
// pixel's sample point at least 1/8 px inside its edges in every column (or row), so the
// rasteriser's snapping of vertices to its sub-pixel grid cannot lose it; at exactly 1 px the
// sample can sit on the edge, and a gap opens (seen on SwiftShader).
// A run is consecutive layers whose screen boxes are disjoint: their order cannot matter, so a
// run costs three draw calls whatever its length. Colours are premultiplied (blend ONE,
// ONE_MINUS_SRC_ALPHA), as Canvas2D composites. It draws straight into the canvas's own buffer
// (multisampled when MSAA is on), kept between frames (preserveDrawingBuffer) so that readPixels
// works at any time: on SwiftShader a blit from a framebuffer of our own to the canvas costs
// ~17 ms a 1280 x 720 frame, keeping the buffer ~1 ms.
import { compileProgram, PAINTS_PER_ROW } from './shaders.js';
import { buildPack, VERTEX_FLOATS } from './pack.js';
import { levelFor, levelFits } from './geometry.js';
import { parseColor } from './color.js';
import { probeWebGL2, describe } from './choose.js';
import { Runs } from './runs.js';
import { sizeCanvas } from './size.js';

// Flattening tolerance in device pixels: finer with MSAA (edges show sub-pixel error), coarser
// without (every triangle is paid for on a CPU rasteriser, and aliased edges hide 1/2 px).
const TOL_MSAA = 0.25, TOL_ALIASED = 0.5;
// The thinnest stroke drawn, as a half width in device pixels (see Hairlines above).
const HAIRLINE_HALF = 0.625;

/**
 * @param {HTMLCanvasElement | OffscreenCanvas} canvas
 * @param {{ reason?: string, msaa?: 'auto' | number }} [options]
 */
export function createWebGL2(canvas, { reason = 'WebGL2', msaa = 'auto' } = {}) {
  const probed = probeWebGL2();
  const antialias = msaa === 'auto' ? !probed.software : msaa > 0;
  const gl = canvas.getContext('webgl2', { alpha: true, premultipliedAlpha: true, antialias, depth: true, stencil: true, preserveDrawingBuffer: true });
  if (!gl || gl.isContextLost()) throw new Error('WebGL2 is not available');
  const probe = probed.available ? probed : describe(gl);
  const samples = gl.getContextAttributes().antialias ? gl.getParameter(gl.SAMPLES) : 0;
  if (!gl.getContextAttributes().stencil) throw new Error('WebGL2 without a stencil buffer');
  const tolPx = samples ? TOL_MSAA : TOL_ALIASED;
  const prog = compileProgram(gl);
  const vao = gl.createVertexArray(), vbo = gl.createBuffer(), tex = gl.createTexture();
  gl.bindVertexArray(vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
  const stride = 4 * VERTEX_FLOATS; // x, y, cx, cy, paint (pack.js)
  gl.enableVertexAttribArray(0); gl.vertexAttribPointer(0, 2, gl.FLOAT, false, stride, 0);
  gl.enableVertexAttribArray(2); gl.vertexAttribPointer(2, 2, gl.FLOAT, false, stride, 8);
  gl.enableVertexAttribArray(1); gl.vertexAttribPointer(1, 1, gl.FLOAT, false, stride, 16);
  gl.bindTexture(gl.TEXTURE_2D, tex);
  for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER]) gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
  let dpr = 1, W = canvas.width, H = canvas.height, pack = null, sig = null, levels = [], table = null, rows = 0;
  const runs = new Runs();

  // Same shapes as the packed ones (curve identities, rules, skips) and levels that still fit?
  function packFits(items, scales) {
    if (!pack || !sig || sig.length !== items.length) return false;
    for (let i = 0; i < items.length; i++) {
      const it = items[i], s = sig[i];
      if (it.fillRule !== s.rule || (it.skip ?? null) !== s.skip || !levelFits(levels[i], scales[i])) return false;
      if (it.curves !== s.ref) {
        const c = it.curves;
        if (c.length !== s.list.length) return false;
        for (let k = 0; k < c.length; k++) if (c[k] !== s.list[k]) return false;
        s.ref = c;
      }
    }
    return true;
  }

  function repack(items, scales) {
    levels = items.map((it, i) => (sig && sig[i] && levelFits(levels[i], scales[i]) ? levels[i] : levelFor(scales[i])));
    pack = buildPack(items, levels, tolPx);
    sig = items.map((it) => ({ ref: it.curves, list: it.curves.slice(), rule: it.fillRule, skip: it.skip ?? null }));
    gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
    gl.bufferData(gl.ARRAY_BUFFER, pack.verts, gl.STATIC_DRAW);
    rows = Math.max(1, Math.ceil(pack.paints.length / PAINTS_PER_ROW));
    table = new Float32Array(rows * PAINTS_PER_ROW * 16);
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, PAINTS_PER_ROW * 4, rows, 0, gl.RGBA, gl.FLOAT, null);
  }

  const backend = {
    backend: 'webgl2', canvas, samples,
    info: { renderer: probe.renderer, software: probe.software, reason, msaa: samples },
    resize(widthCss, heightCss, ratio = 1) {
      dpr = ratio;
      const [w, h] = sizeCanvas(canvas, widthCss, heightCss, ratio);
      W = w; H = h;
    },
    draw(frame) {
      if (gl.isContextLost()) return;
      const items = frame.items, n = items.length, v = frame.view ?? [1, 0, 0, 1, 0, 0];
      // dpr · view · matrix per item, its largest stretch (for the level of detail) and its
      // smallest (how thin a stroke gets across, for hairlines).
      const mats = new Float64Array(6 * n), scales = new Float64Array(n), least = new Float64Array(n);
      const V0 = dpr * v[0], V1 = dpr * v[1], V2 = dpr * v[2], V3 = dpr * v[3], V4 = dpr * v[4], V5 = dpr * v[5];
      for (let i = 0; i < n; i++) {
        const m = items[i].matrix ?? [1, 0, 0, 1, 0, 0], k = 6 * i;
        const a = V0 * m[0] + V2 * m[1], b = V1 * m[0] + V3 * m[1], c = V0 * m[2] + V2 * m[3], d = V1 * m[2] + V3 * m[3];
        mats[k] = a; mats[k + 1] = b; mats[k + 2] = c; mats[k + 3] = d;
        mats[k + 4] = V0 * m[4] + V2 * m[5] + V4; mats[k + 5] = V1 * m[4] + V3 * m[5] + V5;
        const T = a * a + b * b + c * c + d * d, D = a * d - b * c;
        scales[i] = Math.sqrt((T + Math.sqrt(Math.max(0, T * T - 4 * D * D))) / 2);
        least[i] = scales[i] > 0 ? Math.abs(D) / scales[i] : 0;
      }
      if (!packFits(items, scales)) repack(items, scales);
      // The paint table.
      const P = pack.paints.length, depthStep = 1 / 2 ** 21;
      for (let p = 0; p < P; p++) {
        const { item, color, half } = pack.paints[p], k = 6 * item, o = 16 * p;
        // A hairline is widened by `widen` about its centre line and fades by as much.
        const across = half * least[item], widen = across > 0 && across < HAIRLINE_HALF ? Math.min(1e6, HAIRLINE_HALF / across) : 1;
        const al = items[item].alpha ?? 1, a = color ? (color[3] * Math.max(0, Math.min(1, al))) / widen : 0;
        table[o] = mats[k]; table[o + 1] = mats[k + 1]; table[o + 2] = mats[k + 2]; table[o + 3] = mats[k + 3];
        table[o + 4] = mats[k + 4]; table[o + 5] = mats[k + 5]; table[o + 6] = 2 * (1 - (p + 1) * depthStep) - 1; table[o + 7] = widen;
        table[o + 8] = color ? color[0] * a : 0; table[o + 9] = color ? color[1] * a : 0; table[o + 10] = color ? color[2] * a : 0; table[o + 11] = a;
      }
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, PAINTS_PER_ROW * 4, rows, gl.RGBA, gl.FLOAT, table);

      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      W = canvas.width; H = canvas.height;
      gl.viewport(0, 0, W, H);
      const bg = frame.background ? parseColor(frame.background) : null;
      gl.colorMask(true, true, true, true); gl.depthMask(true); gl.stencilMask(0xff);
      gl.clearColor(bg ? bg[0] : 0, bg ? bg[1] : 0, bg ? bg[2] : 0, bg ? 1 : 0);
      gl.clearDepth(1); gl.clearStencil(0);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
      gl.useProgram(prog.program);
      gl.uniform2f(prog.size, W, H);
      gl.uniform1i(prog.paints, 0);
      gl.activeTexture(gl.TEXTURE0); gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.bindVertexArray(vao);
      gl.enable(gl.BLEND); gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.disable(gl.CULL_FACE); gl.disable(gl.SCISSOR_TEST);
      gl.depthFunc(gl.LESS);
      const { layers, regions } = pack;
      for (const [i, j] of runs.split(layers, mats, W, H)) drawRun(layers, regions, i, j);
      gl.disable(gl.STENCIL_TEST); gl.disable(gl.DEPTH_TEST);
    },
    readPixels(x, y, w, h) {
      const out = new Uint8ClampedArray(4 * w * h);
      if (gl.isContextLost()) return out;
      const raw = new Uint8Array(4 * w * h);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.readPixels(x, canvas.height - y - h, w, h, gl.RGBA, gl.UNSIGNED_BYTE, raw);
      // Bottom-up rows to top-down; premultiplied to straight (as getImageData gives).
      for (let r = 0; r < h; r++) {
        const src = 4 * w * (h - 1 - r), dst = 4 * w * r;
        for (let k = 0; k < 4 * w; k += 4) {
          const a = raw[src + k + 3];
          if (a === 255 || a === 0) { out[dst + k] = raw[src + k]; out[dst + k + 1] = raw[src + k + 1]; out[dst + k + 2] = raw[src + k + 2]; }
          else for (let c = 0; c < 3; c++) out[dst + k + c] = Math.round((raw[src + k + c] * 255) / a);
          out[dst + k + 3] = a;
        }
      }
      return out;
    },
    dispose() {
      if (gl.isContextLost()) return;
      gl.deleteBuffer(vbo); gl.deleteTexture(tex); gl.deleteVertexArray(vao); gl.deleteProgram(prog.program);
      pack = null;
    },
  };

  function drawRun(layers, regions, i, j) {
    const a = layers[i], b = layers[j - 1];
    const fanFirst = a.fan[0], fanCount = b.fan[0] + b.fan[1] - fanFirst;
    if (fanCount > 0) {
      gl.disable(gl.DEPTH_TEST);
      gl.enable(gl.STENCIL_TEST);
      gl.colorMask(false, false, false, false);
      gl.stencilFunc(gl.ALWAYS, 0, 0xff);
      gl.stencilOpSeparate(gl.FRONT, gl.KEEP, gl.KEEP, gl.INCR_WRAP);
      gl.stencilOpSeparate(gl.BACK, gl.KEEP, gl.KEEP, gl.DECR_WRAP);
      gl.drawArrays(gl.TRIANGLES, regions.fan + fanFirst, fanCount);
      gl.colorMask(true, true, true, true);
      let k = i;
      while (layers[k].fan[1] === 0) k++; // the run's fill rule is its stencil-filled layers' (runs.js keeps it one)
      gl.stencilFunc(gl.NOTEQUAL, 0, layers[k].rule === 'evenodd' ? 1 : 0xff);
      gl.stencilOp(gl.ZERO, gl.ZERO, gl.ZERO);
      gl.drawArrays(gl.TRIANGLES, regions.cover + a.cover[0], b.cover[0] + b.cover[1] - a.cover[0]);
      gl.disable(gl.STENCIL_TEST);
    }
    const sFirst = a.stroke[0], sCount = b.stroke[0] + b.stroke[1] - sFirst;
    if (sCount > 0) {
      gl.enable(gl.DEPTH_TEST);
      gl.drawArrays(gl.TRIANGLES, regions.stroke + sFirst, sCount);
    }
  }

  return backend;
}
