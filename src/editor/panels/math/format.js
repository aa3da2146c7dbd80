// How the Math panel writes numbers: short decimals with a real minus sign, matrices exactly
// (terminating decimals, or 1/L times integers), and the cubic a t³ + b t² + c t + d term by term.
// Pure: strings from numbers, no DOM.

export const MINUS = '\u2212';

/** At most 4 decimals, trailing zeros dropped, a real minus sign, never "-0". */
export function fmt(v) {
  if (!Number.isFinite(v)) return String(v);
  const r = Math.round(v * 1e4) / 1e4;
  if (r === 0) return '0';
  let s = r.toFixed(4);
  s = s.replace(/0+$/, '').replace(/\.$/, '');
  return s.replace('-', MINUS);
}
/** Exactly 4 decimals (weights in a steady column). */
export const fixed4 = (v) => { const s = (Math.round(v * 1e4) / 1e4 || 0).toFixed(4); return s.replace('-', MINUS); };
/** A point as "(x, y)". */
export const pair = (p) => `(${fmt(p[0])}, ${fmt(p[1])})`;

function rational(v) {
  for (let q = 1; q <= 720; q++) {
    const p = Math.round(v * q);
    if (Math.abs(v * q - p) < 1e-9) return [p, q];
  }
  return null;
}
const gcd = (a, b) => (b ? gcd(b, a % b) : a);

/**
 * How to print a matrix exactly: as terminating decimals when every entry is one (Hermite,
 * Bezier: integers; Catmull-Rom: halves, as in the notes), otherwise as 1/L times integers
 * (B-spline: 1/6 ×, as in the notes). { factor: '1/6' | null, entries: [strings] }.
 */
export function matrixForm(matrix) {
  const rs = matrix.map(rational);
  if (rs.some((r) => !r)) return { factor: null, entries: matrix.map(fmt) };
  const L = rs.reduce((l, [, q]) => (l / gcd(l, q)) * q, 1);
  let k = L;
  while (k % 2 === 0) k /= 2;
  while (k % 5 === 0) k /= 5;
  const decimalsExact = k === 1 && matrix.every((v) => Math.abs(Math.round(v * 1e4) / 1e4 - v) < 1e-12);
  if (decimalsExact) return { factor: null, entries: matrix.map(fmt) };
  return { factor: `1/${L}`, entries: rs.map(([p, q]) => fmt(p * (L / q))) };
}

/** The terms of a t³ + b t² + c t + d with numbers: ['7.7 t³', '− 11.7 t²', '+ 5 t', '− 0.6']. */
export function polynomial(c) {
  const pw = ['t³', 't²', 't', ''];
  return c.map((v, k) => {
    const f = fmt(v), neg = f.startsWith(MINUS), mag = neg ? f.slice(1) : f;
    const term = pw[k] ? `${mag} ${pw[k]}` : mag;
    return k === 0 ? (neg ? MINUS : '') + term : `${neg ? MINUS : '+'} ${term}`;
  });
}
