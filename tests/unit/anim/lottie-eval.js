// An independent evaluator of the Lottie features the exporter writes, by the format's documented
// semantics (lottie-web's): keyframes with per-dimension cubic-bezier easing of normalised time and
// value, hold keyframes, separate position dimensions, and a layer's matrix
// parent · T(p) · R(r) · S(s / 100) · T(-a). Used by the unit tests only.
const bez = (a, b, c, d, u) => { const m = 1 - u; return m * m * m * a + 3 * m * m * u * b + 3 * m * u * u * c + u * u * u * d; };

/** y of the easing cubic-bezier(x1, y1, x2, y2) at normalised time x (bisection to an ulp). */
export function ease(x1, y1, x2, y2, x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  let lo = 0, hi = 1;
  for (let k = 0; k < 200 && hi - lo > 1e-17; k++) {
    const u = 0.5 * (lo + hi);
    if (bez(0, x1, x2, 1, u) < x) lo = u; else hi = u;
  }
  return bez(0, y1, y2, 1, 0.5 * (lo + hi));
}

/** A property's value at a frame: a number or an array. */
export function valueOf(prop, frame) {
  if (!prop.a) return prop.k;
  const k = prop.k;
  const arr = (v) => (Array.isArray(v) ? v : [v]);
  let i = 0;
  if (frame < k[0].t) return unwrapOne(k[0].s);
  while (i + 1 < k.length && k[i + 1].t <= frame) i++;
  if (i === k.length - 1) return unwrapOne(k[i].s);
  const a = k[i], b = k[i + 1];
  if (a.h) return unwrapOne(a.s);
  const x = (frame - a.t) / (b.t - a.t), s = arr(a.s), e = arr(b.s);
  const at = (v, d) => (Array.isArray(v) ? (v[d] ?? v[0]) : v);
  return unwrapOne(s.map((v, d) => v + (e[d] - v) * ease(at(a.o.x, d), at(a.o.y, d), at(a.i.x, d), at(a.i.y, d), x)));
}
const unwrapOne = (v) => v;

const mul = (A, B) => [A[0] * B[0] + A[2] * B[1], A[1] * B[0] + A[3] * B[1], A[0] * B[2] + A[2] * B[3],
  A[1] * B[2] + A[3] * B[3], A[0] * B[4] + A[2] * B[5] + A[4], A[1] * B[4] + A[3] * B[5] + A[5]];
const T = (x, y) => [1, 0, 0, 1, x, y];
const S = (x, y) => [x, 0, 0, y, 0, 0];
const R = (deg) => { const a = (deg * Math.PI) / 180; return [Math.cos(a), Math.sin(a), -Math.sin(a), Math.cos(a), 0, 0]; };
const first = (v) => (Array.isArray(v) ? v[0] : v);

/** The layer's own matrix at a frame. */
export function layerLocal(layer, frame) {
  const ks = layer.ks;
  const a = valueOf(ks.a, frame), s = valueOf(ks.s, frame), r = first(valueOf(ks.r, frame));
  const p = ks.p.s ? [first(valueOf(ks.p.x, frame)), first(valueOf(ks.p.y, frame))] : valueOf(ks.p, frame);
  return [T(p[0], p[1]), R(r), S(s[0] / 100, s[1] / 100), T(-a[0], -a[1])].reduce(mul);
}

/** The layer's matrix with its parents'. */
export function layerMatrix(json, layer, frame) {
  let m = layerLocal(layer, frame);
  for (let l = layer; l.parent != null;) {
    l = json.layers.find((x) => x.ind === l.parent);
    m = mul(layerLocal(l, frame), m);
  }
  return m;
}

export const layerOpacity = (layer, frame) => first(valueOf(layer.ks.o, frame)) / 100;

/** Every fill and stroke of a layer: { ty, colourAlpha?, opacity at the frame (0..1, layer's included) }. */
export function paintOpacities(layer, frame) {
  const out = [];
  const walk = (items) => { for (const it of items) { if (it.ty === 'gr') walk(it.it); else if (it.ty === 'fl' || it.ty === 'st') out.push({ ty: it.ty, o: layerOpacity(layer, frame) * first(valueOf(it.o, frame)) / 100 }); } };
  walk(layer.shapes ?? []);
  return out;
}
