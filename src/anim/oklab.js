// Colours in OKLab (Björn Ottosson, "A perceptual color space for image processing", 2020), the
// space animated paint interpolates in: equal steps look equal, and the midpoint of two
// complementary colours keeps its chroma where sRGB's would pass through grey. sRGB (the
// document's hex colours) -> linear sRGB (IEC 61966-2-1 transfer) -> LMS (Ottosson's M1 for
// linear sRGB, as CSS Color 4 and culori use it) -> cube root -> OKLab (M2). The way back uses
// the exact float64 inverses of those two matrices (computed once below), so a round trip
// returns its colour to 1e-12; Ottosson's published inverses, rounded to 10 digits, would not.
// Pure, no DOM. (The player's own file leaves this to its parts file: scripts/build.js.)

/** Ottosson's linear sRGB -> LMS, and LMS' (cube roots) -> OKLab. */
export const M1 = Object.freeze([
  0.4122214708, 0.5363325363, 0.0514459929,
  0.2119034982, 0.6806995451, 0.1073969566,
  0.0883024619, 0.2817188376, 0.6299787005,
]);
export const M2 = Object.freeze([
  0.2104542553, 0.7936177850, -0.0040720468,
  1.9779984951, -2.4285922050, 0.4505937099,
  0.0259040371, 0.7827717662, -0.8086757660,
]);

function invert3(m) {
  const [a, b, c, d, e, f, g, h, i] = m;
  const A = e * i - f * h, B = f * g - d * i, C = d * h - e * g, det = a * A + b * B + c * C;
  return [A / det, (c * h - b * i) / det, (b * f - c * e) / det,
    B / det, (a * i - c * g) / det, (c * d - a * f) / det,
    C / det, (b * g - a * h) / det, (a * e - b * d) / det];
}
/** The inverses (Ottosson publishes them rounded: tests/unit/anim/oklab.test.js compares). */
export const M1_INV = Object.freeze(invert3(M1)), M2_INV = Object.freeze(invert3(M2));

const mul = (m, x, y, z) => [m[0] * x + m[1] * y + m[2] * z, m[3] * x + m[4] * y + m[5] * z, m[6] * x + m[7] * y + m[8] * z];

/** sRGB component (0..1) -> linear light; odd, so values outside 0..1 map symmetrically. */
export const toLinear = (v) => (Math.abs(v) <= 0.04045 ? v / 12.92 : Math.sign(v) * ((Math.abs(v) + 0.055) / 1.055) ** 2.4);
/** Linear light -> sRGB component. */
export const fromLinear = (v) => (Math.abs(v) <= 0.0031308 ? v * 12.92 : Math.sign(v) * (1.055 * Math.abs(v) ** (1 / 2.4) - 0.055));

/**
 * Linear sRGB [r, g, b] -> OKLab [L, a, b].
 * @param {number[]} rgb
 * @returns {number[]}
 */
export function linearToOklab([r, g, b]) {
  const [l, m, s] = mul(M1, r, g, b);
  return mul(M2, Math.cbrt(l), Math.cbrt(m), Math.cbrt(s));
}

/**
 * OKLab [L, a, b] -> linear sRGB [r, g, b] (not clamped: may lie outside the gamut).
 * @param {number[]} lab
 * @returns {number[]}
 */
export function oklabToLinear([L, a, b]) {
  const [l, m, s] = mul(M2_INV, L, a, b);
  return mul(M1_INV, l * l * l, m * m * m, s * s * s);
}

/** sRGB [r, g, b] (0..1) -> OKLab. @type {(c: number[]) => number[]} */
export const srgbToOklab = (c) => linearToOklab(c.map(toLinear));
/** OKLab -> sRGB [r, g, b] (not clamped). @type {(c: number[]) => number[]} */
export const oklabToSrgb = (c) => oklabToLinear(c).map(fromLinear);

/** "#rgb", "#rgba", "#rrggbb" or "#rrggbbaa" -> [r, g, b, alpha], each 0..1; null if not one. */
export function parseHex(hex) {
  if (typeof hex !== 'string' || hex[0] !== '#') return null;
  let h = hex.slice(1);
  if (h.length === 3 || h.length === 4) h = [...h].map((x) => x + x).join('');
  if ((h.length !== 6 && h.length !== 8) || !/^[0-9a-f]+$/i.test(h)) return null;
  const n = (i) => parseInt(h.slice(i, i + 2), 16) / 255;
  return [n(0), n(2), n(4), h.length === 8 ? n(6) : 1];
}

const byte = (v) => Math.round((v > 1 ? 1 : v > 0 ? v : 0) * 255).toString(16).padStart(2, '0');
/** [r, g, b, alpha] (0..1, clamped) -> "#rrggbb", or "#rrggbbaa" when alpha is below 1. @type {(c: number[]) => string} */
export const toHex = ([r, g, b, a = 1]) => `#${byte(r)}${byte(g)}${byte(b)}${byte(a) === 'ff' ? '' : byte(a)}`;

/**
 * The colour a fraction w of the way from hex colour `from` to `to`, "#rrggbb[aa]". space
 * 'oklab' (the default) mixes in OKLab, 'srgb' mixes the gamma-encoded components as Lottie and
 * SVG do. Alpha is mixed linearly and the colour premultiplied by it, as CSS Color 4 interpolates
 * (a fully transparent end takes the other end's hue). w outside 0..1 (an overshooting ease)
 * extrapolates; the result is clamped to the sRGB gamut per component.
 */
export function mixColours(from, to, w, space = 'oklab') {
  const p = parseHex(from), q = parseHex(to);
  if (!p || !q) return w < 0.5 ? from : to;
  if (w === 0) return toHex(p);
  if (w === 1) return toHex(q);
  const u = 1 - w, alpha = u * p[3] + w * q[3];
  const put = space === 'srgb' ? (c) => c.slice(0, 3) : (c) => srgbToOklab(c.slice(0, 3));
  const P = put(p), Q = put(q);
  const mixed = [0, 1, 2].map((i) => (alpha > 0 ? (u * P[i] * p[3] + w * Q[i] * q[3]) / alpha : u * P[i] + w * Q[i]));
  const rgb = space === 'srgb' ? mixed : oklabToSrgb(mixed);
  return toHex([...rgb, alpha]);
}
