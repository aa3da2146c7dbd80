// Document colours ('#rgb', '#rgba', '#rrggbb', '#rrggbbaa', 'none') as straight RGBA in [0, 1],
// cached by string. Canvas2D takes the strings as they are; WebGL needs the numbers (it
// premultiplies them itself).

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
