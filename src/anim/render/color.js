// Document colours ('#rgb', '#rgba', '#rrggbb', '#rrggbbaa', 'none') as straight RGBA in [0, 1],
// cached by string. Canvas2D takes the strings as they are; WebGL needs the numbers (it
// premultiplies them itself). A frame item's tint ({ color, amount }: the editor's onion skin
// ghosts) mixes its paints' colours toward the tint's, keeping their alpha.

const cache = new Map();

/** [r, g, b, a] in [0, 1], or null for 'none' and anything unreadable. */
export function parseColor(s) {
  if (typeof s !== 'string') return null;
  let c = cache.get(s);
  if (c !== undefined) return c;
  c = null;
  const m = /^#([0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/i.exec(s.trim());
  if (m) {
    let h = m[1];
    if (h.length <= 4) h = [...h].map((x) => x + x).join('');
    if (h.length === 6) h += 'ff';
    c = Object.freeze([0, 2, 4, 6].map((i) => parseInt(h.slice(i, i + 2), 16) / 255));
  }
  if (cache.size > 4096) cache.clear();
  cache.set(s, c);
  return c;
}

/** True when the paint draws something: a readable colour with some opacity. */
export const paints = (s) => s !== 'none' && (parseColor(s)?.[3] ?? 0) > 0;

/** [r, g, b, a] of colour c (numbers) mixed toward tint { color, amount } (amount in [0, 1]); c when there is no tint. */
export function tintColor(c, tint) {
  const t = tint && parseColor(tint.color), k = tint ? Math.max(0, Math.min(1, tint.amount)) : 0;
  if (!c || !t || !(k > 0)) return c;
  return [c[0] + (t[0] - c[0]) * k, c[1] + (t[1] - c[1]) * k, c[2] + (t[2] - c[2]) * k, c[3]];
}

const tinted = new Map();
/** A colour string mixed toward a tint, as a '#rrggbbaa' string (cached); s itself without a tint. */
export function tintString(s, tint) {
  if (!tint) return s;
  const key = `${s}|${tint.color}|${tint.amount}`;
  let out = tinted.get(key);
  if (out === undefined) {
    const c = tintColor(parseColor(s), tint);
    out = c ? `#${c.map((v) => Math.round(v * 255).toString(16).padStart(2, '0')).join('')}` : s;
    if (tinted.size > 4096) tinted.clear();
    tinted.set(key, out);
  }
  return out;
}
