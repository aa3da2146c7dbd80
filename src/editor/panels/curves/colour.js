// Colours as the document spells them ('#rgb', '#rgba', '#rrggbb', '#rrggbbaa' or 'none'), split
// into what an <input type="color"> can show (#rrggbb) and the alpha it cannot.

/** '#rgb' | '#rgba' | '#rrggbb' | '#rrggbbaa' -> { hex: '#rrggbb', alpha: '' | 'aa' }; 'none' -> null. */
export function splitColour(value) {
  const s = String(value ?? '').trim().toLowerCase();
  if (s === 'none' || s === '') return null;
  let m = /^#([0-9a-f])([0-9a-f])([0-9a-f])([0-9a-f])?$/.exec(s);
  if (m) return { hex: `#${m[1]}${m[1]}${m[2]}${m[2]}${m[3]}${m[3]}`, alpha: m[4] ? m[4] + m[4] : '' };
  m = /^#([0-9a-f]{6})([0-9a-f]{2})?$/.exec(s);
  if (m) return { hex: `#${m[1]}`, alpha: m[2] ?? '' };
  return { hex: '#000000', alpha: '' };
}
