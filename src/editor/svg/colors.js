// CSS colours as the document stores them: "#rrggbb", "#rrggbbaa" (alpha below 1) or "none".
// Every form of CSS Color 4 that SVG files use: the 148 named colours, transparent, #rgb, #rgba,
// #rrggbb, #rrggbbaa, rgb()/rgba() with numbers or percentages, commas or the space syntax
// ("rgb(0 128 0 / 50%)"), hsl()/hsla() (hue in deg, rad, grad or turn), and currentColor (the
// caller passes the `color` in force). Tables are Maps: a value like "constructor" or "__proto__"
// is just an unknown colour, never a property of Object.prototype.

const NAMED_HEX = 'aliceblue f0f8ff antiquewhite faebd7 aqua 00ffff aquamarine 7fffd4 azure f0ffff beige f5f5dc bisque ffe4c4 black 000000 blanchedalmond ffebcd blue 0000ff blueviolet 8a2be2 brown a52a2a burlywood deb887 cadetblue 5f9ea0 chartreuse 7fff00 chocolate d2691e coral ff7f50 cornflowerblue 6495ed cornsilk fff8dc crimson dc143c cyan 00ffff darkblue 00008b darkcyan 008b8b darkgoldenrod b8860b darkgray a9a9a9 darkgreen 006400 darkgrey a9a9a9 darkkhaki bdb76b darkmagenta 8b008b darkolivegreen 556b2f darkorange ff8c00 darkorchid 9932cc darkred 8b0000 darksalmon e9967a darkseagreen 8fbc8f darkslateblue 483d8b darkslategray 2f4f4f darkslategrey 2f4f4f darkturquoise 00ced1 darkviolet 9400d3 deeppink ff1493 deepskyblue 00bfff dimgray 696969 dimgrey 696969 dodgerblue 1e90ff firebrick b22222 floralwhite fffaf0 forestgreen 228b22 fuchsia ff00ff gainsboro dcdcdc ghostwhite f8f8ff gold ffd700 goldenrod daa520 gray 808080 green 008000 greenyellow adff2f grey 808080 honeydew f0fff0 hotpink ff69b4 indianred cd5c5c indigo 4b0082 ivory fffff0 khaki f0e68c lavender e6e6fa lavenderblush fff0f5 lawngreen 7cfc00 lemonchiffon fffacd lightblue add8e6 lightcoral f08080 lightcyan e0ffff lightgoldenrodyellow fafad2 lightgray d3d3d3 lightgreen 90ee90 lightgrey d3d3d3 lightpink ffb6c1 lightsalmon ffa07a lightseagreen 20b2aa lightskyblue 87cefa lightslategray 778899 lightslategrey 778899 lightsteelblue b0c4de lightyellow ffffe0 lime 00ff00 limegreen 32cd32 linen faf0e6 magenta ff00ff maroon 800000 mediumaquamarine 66cdaa mediumblue 0000cd mediumorchid ba55d3 mediumpurple 9370db mediumseagreen 3cb371 mediumslateblue 7b68ee mediumspringgreen 00fa9a mediumturquoise 48d1cc mediumvioletred c71585 midnightblue 191970 mintcream f5fffa mistyrose ffe4e1 moccasin ffe4b5 navajowhite ffdead navy 000080 oldlace fdf5e6 olive 808000 olivedrab 6b8e23 orange ffa500 orangered ff4500 orchid da70d6 palegoldenrod eee8aa palegreen 98fb98 paleturquoise afeeee palevioletred db7093 papayawhip ffefd5 peachpuff ffdab9 peru cd853f pink ffc0cb plum dda0dd powderblue b0e0e6 purple 800080 rebeccapurple 663399 red ff0000 rosybrown bc8f8f royalblue 4169e1 saddlebrown 8b4513 salmon fa8072 sandybrown f4a460 seagreen 2e8b57 seashell fff5ee sienna a0522d silver c0c0c0 skyblue 87ceeb slateblue 6a5acd slategray 708090 slategrey 708090 snow fffafa springgreen 00ff7f steelblue 4682b4 tan d2b48c teal 008080 thistle d8bfd8 tomato ff6347 turquoise 40e0d0 violet ee82ee wheat f5deb3 white ffffff whitesmoke f5f5f5 yellow ffff00 yellowgreen 9acd32';

/** The 148 CSS named colours: name -> "#rrggbb". */
export const NAMED_COLORS = (() => {
  const words = NAMED_HEX.split(' ');
  const m = new Map();
  for (let i = 0; i < words.length; i += 2) m.set(words[i], `#${words[i + 1]}`);
  return m;
})();

const hex2 = (v) => Math.round(Math.min(255, Math.max(0, v))).toString(16).padStart(2, '0');

/** "#rrggbb" for alpha 1, "#rrggbbaa" below, "none" for alpha 0 (nothing is painted). */
export function rgbaToColor(r, g, b, a = 1) {
  if (!(a > 0)) return 'none';
  const base = `#${hex2(r)}${hex2(g)}${hex2(b)}`;
  return a >= 1 ? base : base + hex2(a * 255);
}

// A number, or a percentage of `full`; NaN when neither.
function channel(s, full) {
  const m = /^([+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)(%?)$/.exec(s);
  if (!m) return NaN;
  return m[2] ? (parseFloat(m[1]) / 100) * full : parseFloat(m[1]);
}

function alphaOf(s) {
  if (s === undefined) return 1;
  const a = channel(s, 1);
  return Number.isFinite(a) ? Math.min(1, Math.max(0, a)) : NaN;
}

// The arguments of rgb()/hsl(): "a, b, c[, d]" or "a b c[ / d]".
function args(inner) {
  const t = inner.trim();
  if (t.includes(',')) {
    const p = t.split(',').map((x) => x.trim());
    return p.length === 3 || p.length === 4 ? p : null;
  }
  const [main, alpha, extra] = t.split('/').map((x) => x.trim());
  if (extra !== undefined) return null;
  const p = main.split(/\s+/).filter(Boolean);
  if (p.length !== 3) return null;
  if (alpha !== undefined) { if (!alpha) return null; p.push(alpha); }
  return p;
}

function hue(s) {
  const m = /^([+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)(deg|rad|grad|turn)?$/.exec(s);
  if (!m) return NaN;
  const v = parseFloat(m[1]);
  const deg = m[2] === 'rad' ? (v * 180) / Math.PI : m[2] === 'grad' ? v * 0.9 : m[2] === 'turn' ? v * 360 : v;
  return ((deg % 360) + 360) % 360;
}

function hslToRgb(h, s, l) {
  // CSS Color 4, section 7.1.
  const f = (n) => {
    const k = (n + h / 30) % 12;
    const a = s * Math.min(l, 1 - l);
    return l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1));
  };
  return [f(0) * 255, f(8) * 255, f(4) * 255];
}

/**
 * A CSS colour -> "#rrggbb" | "#rrggbbaa" | "none", or undefined when it is not a colour.
 * `current` is the colour currentColor stands for (the `color` property in force).
 */
export function parseColor(text, current = '#000000') {
  const t = String(text).trim().toLowerCase();
  if (t === 'currentcolor') return current;
  // Files repeat their colours: remember the last few thousand.
  let v = memo.get(t);
  if (v === undefined && !memo.has(t)) {
    v = readColor(t);
    if (memo.size > 4096) memo.clear();
    memo.set(t, v);
  }
  return v;
}
const memo = new Map();

function readColor(t) {
  if (t === 'none' || t === 'transparent') return 'none';
  if (t[0] === '#') {
    const h = t.slice(1);
    if (!/^[0-9a-f]+$/.test(h)) return undefined;
    if (h.length === 3 || h.length === 4) {
      const [r, g, b, a] = [...h].map((c) => parseInt(c + c, 16));
      return rgbaToColor(r, g, b, h.length === 4 ? a / 255 : 1);
    }
    if (h.length === 6 || h.length === 8) {
      const v = (i) => parseInt(h.slice(i, i + 2), 16);
      return rgbaToColor(v(0), v(2), v(4), h.length === 8 ? v(6) / 255 : 1);
    }
    return undefined;
  }
  const named = NAMED_COLORS.get(t);
  if (named) return named;
  const fn = /^(rgba?|hsla?)\((.*)\)$/.exec(t);
  if (!fn) return undefined;
  const p = args(fn[2]);
  if (!p) return undefined;
  const a = alphaOf(p[3]);
  if (fn[1].startsWith('rgb')) {
    const c = p.slice(0, 3).map((x) => channel(x, 255));
    if (![...c, a].every(Number.isFinite)) return undefined;
    return rgbaToColor(c[0], c[1], c[2], a);
  }
  const h = hue(p[0]), s = channel(p[1], 1), l = channel(p[2], 1);
  // The percent sign is required on s and l (CSS Color 3); CSS Color 4 also allows bare numbers 0-100.
  const sat = p[1].endsWith('%') ? s : s / 100, lig = p[2].endsWith('%') ? l : l / 100;
  if (![h, sat, lig, a].every(Number.isFinite)) return undefined;
  const [r, g, b] = hslToRgb(h, Math.min(1, Math.max(0, sat)), Math.min(1, Math.max(0, lig)));
  return rgbaToColor(r, g, b, a);
}
