// Key markers, drawn in batches. A batch is what the editor always drew as one path: markers of
// one kind (selected or not) filled in one colour, then stroked in another, so that where they
// overlap they read as one shape. Drawn as a path that costs Skia's software rasteriser 0.3-1 s
// for 10,000 circles (the stroker outlines every ring), so large batches are stamped instead:
// each marker's fill and stroke coverage is rasterised once by the canvas itself, as a sprite at
// each phase (eighths of a pixel across, quarters down), and copied into one coverage buffer per
// paint of the batch taking the
// maximum (a union: many keys in one screen cell are one marker), then the buffers are composited
// in paint order into one image and drawn with a single drawImage. Each marker lands within 1/16
// of a device pixel of its exact place across and where Skia itself would put it down (its
// scan converter samples four rows a pixel, so a path's edges move down in quarters of a pixel); the coverage at any pixel is the largest of the markers
// there, where the path's union would be a little more where two edges cross within one pixel.
//   batch: { fill: '#rrggbb' | null, stroke: '#rrggbb' | null, lineWidth, r, items: [x, y, shape, ...] }
//   (x, y in CSS pixels; shape one of SHAPE; the canvas is in device pixels = CSS · dpr)

/**
 * Marker shapes: a corner key's square, an aligned key's diamond, a curvature-matching key's
 * hexagon, a smooth key's circle, a dense key's 3 px dot.
 */
export const SHAPE = { square: 0, diamond: 1, circle: 2, dot: 3, hexagon: 4 };
const SHAPES = 5;

/** The shape of a key's marker: the joint's continuity (square C0, diamond G1, hexagon G2, circle otherwise). */
export const shapeOf = (continuity) => (continuity === 'C0' ? SHAPE.square : continuity === 'G1' ? SHAPE.diamond : continuity === 'G2' ? SHAPE.hexagon : SHAPE.circle);

/** One marker as a subpath of the current path. */
export function markerPath(ctx, x, y, shape, r) {
  if (shape === SHAPE.dot) ctx.rect(x - 1.5, y - 1.5, 3, 3);
  else if (shape === SHAPE.square) { ctx.moveTo(x - r, y - r); ctx.rect(x - r, y - r, 2 * r, 2 * r); } else if (shape === SHAPE.diamond) {
    const d = r * 1.35;
    ctx.moveTo(x, y - d); ctx.lineTo(x + d, y); ctx.lineTo(x, y + d); ctx.lineTo(x - d, y); ctx.closePath();
  } else if (shape === SHAPE.hexagon) {
    // Curvature (G2): a hexagon, between the diamond (aligned) and the circle (matching).
    const d = r * 1.2;
    for (let k = 0; k < 6; k++) {
      const a = (Math.PI / 3) * k - Math.PI / 2, px = x + d * Math.cos(a), py = y + d * Math.sin(a);
      if (k) ctx.lineTo(px, py); else ctx.moveTo(px, py);
    }
    ctx.closePath();
  } else { ctx.moveTo(x + r, y); ctx.arc(x, y, r, 0, 2 * Math.PI); }
}

// Below this many markers in a batch the path is cheap, and it is what the canvas draws exactly.
export const STAMP_AT = 200;

/** Draw batches of markers, in order, in CSS pixels scaled by dpr: stamped when there are many. */
export function drawMarkers(ctx, batches, dpr) {
  const total = batches.reduce((n, b) => n + b.items.length / 3, 0);
  if (total >= STAMP_AT && canStamp(ctx, batches)) stampMarkers(ctx, batches, dpr);
  else pathMarkers(ctx, batches, dpr);
}

/** The batches as paths: each one path, filled, then stroked. */
export function pathMarkers(ctx, batches, dpr) {
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  for (const b of batches) drawPath(ctx, b);
}

function drawPath(ctx, { fill, stroke, lineWidth, r, items }) {
  ctx.beginPath();
  for (let i = 0; i < items.length; i += 3) markerPath(ctx, items[i], items[i + 1], items[i + 2], r);
  if (fill) { ctx.fillStyle = fill; ctx.fill(); }
  if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = lineWidth; ctx.stroke(); }
}

const HEX = /^#[0-9a-f]{6}$/i;
const rgbOf = (hex) => [parseInt(hex.slice(1, 3), 16), parseInt(hex.slice(3, 5), 16), parseInt(hex.slice(5, 7), 16)];

// A real 2D canvas (a recording context in the unit tests draws paths) and colours we can composite.
function canStamp(ctx, batches) {
  return typeof ctx.drawImage === 'function' && ctx.canvas?.width > 0 && ctx.canvas?.height > 0 && !!newCanvas(1, 1) &&
    batches.every((b) => (!b.fill || HEX.test(b.fill)) && (!b.stroke || HEX.test(b.stroke)));
}

function newCanvas(w, h) {
  if (typeof OffscreenCanvas === 'function') return new OffscreenCanvas(w, h);
  if (typeof document === 'undefined') return null;
  const c = document.createElement('canvas');
  c.width = w; c.height = h;
  return c;
}

// --- sprites: one marker's coverage at one phase, drawn by the canvas itself ---

/**
 * Sprite phases per pixel: across (a marker is placed to 1/16 of a pixel), and down, where Skia's
 * supersampling scan converter places a path's edges at quarters of a pixel, rounding the same
 * way (measured: a diamond's centroid at y + 0.0625 draws at y, at y + 0.125 at y + 0.25).
 */
export const PHASES_X = 8, PHASES_Y = 4;

const sprites = new Map();

/**
 * The coverage (0-255) of one marker part ('fill', 'stroke' or 'both': the union of fill and
 * stroke, for a batch painted in one colour) with its centre at (half + fx, half + fy) device
 * pixels of a size x size square: { size, half, rows: [dy, dx, length, offset, ...], data }.
 */
export function spriteOf(shape, r, lineWidth, dpr, fx, fy, part) {
  const key = `${shape}|${r}|${lineWidth}|${dpr}|${fx}|${fy}|${part}`;
  let s = sprites.get(key);
  if (s) return s;
  const reach = (shape === SHAPE.dot ? 1.5 * Math.SQRT2 : shape === SHAPE.diamond ? r * 1.35 : shape === SHAPE.hexagon ? r * 1.2 : r * Math.SQRT2) + lineWidth;
  const half = Math.ceil(reach * dpr) + 2, size = 2 * half + 1;
  const c = newCanvas(size, size), g = c.getContext('2d', { willReadFrequently: true });
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.beginPath();
  markerPath(g, (half + fx) / dpr, (half + fy) / dpr, shape, r);
  // A second, empty subpath in the corner: a lone rectangle or circle would take Skia's fast
  // paths, which place edges continuously, where a batch's path of many markers goes through its
  // supersampling scan converter (edges on rows a quarter of a pixel apart).
  g.moveTo(0, 0); g.lineTo(1e-3 / dpr, 0);
  g.fillStyle = g.strokeStyle = '#000';
  g.lineWidth = lineWidth;
  if (part !== 'stroke') g.fill();
  if (part !== 'fill') g.stroke();
  const rgba = g.getImageData(0, 0, size, size).data;
  const rows = [], bytes = [];
  for (let y = 0; y < size; y++) {
    let a = -1, b = -1;
    for (let x = 0; x < size; x++) if (rgba[(y * size + x) * 4 + 3]) { if (a < 0) a = x; b = x + 1; }
    if (a < 0) continue;
    rows.push(y, a, b - a, bytes.length);
    for (let x = a; x < b; x++) bytes.push(rgba[(y * size + x) * 4 + 3]);
  }
  s = { size, half, rows: Int32Array.from(rows), data: Uint8Array.from(bytes) };
  sprites.set(key, s);
  return s;
}

/**
 * Where a marker at device position (X, Y) is stamped: its sprite's phase and the device pixel
 * of the sprite's centre cell. The stamped centre is (ix + fx, iy + fy): within 1/16 pixel of X
 * and 1/8 of Y (where Skia puts the path).
 */
export function placement(X, Y) {
  const qx = Math.round(X * PHASES_X), qy = Math.round(Y * PHASES_Y);
  return { ix: Math.floor(qx / PHASES_X) + 0, iy: Math.floor(qy / PHASES_Y) + 0, fx: (qx & (PHASES_X - 1)) / PHASES_X, fy: (qy & (PHASES_Y - 1)) / PHASES_Y };
}

// --- the buffers: one coverage channel per paint, an image, a canvas to draw it from ---
let pool = null;

function buffers(w, h, channels) {
  if (!pool || pool.w !== w || pool.h !== h) {
    const image = new ImageData(w, h);
    pool = { w, h, channels: [], image, pixels: new Uint32Array(image.data.buffer), canvas: newCanvas(w, h) };
  }
  while (pool.channels.length < channels) pool.channels.push(new Uint8Array(w * h));
  return pool;
}

/** The batches stamped (a 2D canvas in device pixels, #rrggbb colours: see canStamp). */
export function stampMarkers(ctx, batches, dpr) {
  const W = ctx.canvas.width, H = ctx.canvas.height;
  // Paints in order: [coverage channel, r, g, b]. One colour for fill and stroke: one channel.
  const paints = [], parts = [];
  for (const b of batches) {
    if (!b.items.length) continue;
    if (b.fill && b.stroke && b.fill.toLowerCase() === b.stroke.toLowerCase()) { parts.push([b, 'both', paints.length]); paints.push(rgbOf(b.fill)); continue; }
    if (b.fill) { parts.push([b, 'fill', paints.length]); paints.push(rgbOf(b.fill)); }
    if (b.stroke) { parts.push([b, 'stroke', paints.length]); paints.push(rgbOf(b.stroke)); }
  }
  const buf = buffers(W, H, paints.length);
  const box = [W, H, 0, 0];
  for (const [b, part, k] of parts) stampAll(buf.channels[k], W, H, b, part, dpr, box);
  const [x0, y0, x1, y1] = box;
  if (x1 <= x0 || y1 <= y0) return;
  composite(buf, paints, box);
  const g = buf.canvas.getContext('2d');
  g.putImageData(buf.image, 0, 0, x0, y0, x1 - x0, y1 - y0);
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(buf.canvas, x0, y0, x1 - x0, y1 - y0, x0, y0, x1 - x0, y1 - y0);
  ctx.restore();
}

// Copy every marker's sprite into channel `ch` (W x H), keeping the larger coverage; grow `box`.
function stampAll(ch, W, H, { r, lineWidth, items }, part, dpr, box) {
  const lw = part === 'fill' ? 0 : lineWidth;
  const PX = PHASES_X, PY = PHASES_Y, table = new Array(SHAPES * PX * PY); // [shape, phase x, phase y]: this batch's sprites
  for (let i = 0; i < items.length; i += 3) {
    const shape = items[i + 2];
    // placement(), inlined: the position in phases, its whole pixel and its phase.
    const qx = Math.round(items[i] * dpr * PX), qy = Math.round(items[i + 1] * dpr * PY);
    const slot = (shape * PX + (qx & (PX - 1))) * PY + (qy & (PY - 1));
    const s = table[slot] ?? (table[slot] = spriteOf(shape, r, lw, dpr, (qx & (PX - 1)) / PX, (qy & (PY - 1)) / PY, part));
    const ox = Math.floor(qx / PX) - s.half, oy = Math.floor(qy / PY) - s.half;
    if (ox >= W || oy >= H || ox + s.size <= 0 || oy + s.size <= 0) continue;
    const { rows, data } = s;
    for (let k = 0; k < rows.length; k += 4) {
      const y = oy + rows[k];
      if (y < 0 || y >= H) continue;
      let x = ox + rows[k + 1], n = rows[k + 2], at = rows[k + 3];
      if (x < 0) { n += x; at -= x; x = 0; }
      if (x + n > W) n = W - x;
      if (n <= 0) continue;
      if (x < box[0]) box[0] = x;
      if (x + n > box[2]) box[2] = x + n;
      if (y < box[1]) box[1] = y;
      if (y + 1 > box[3]) box[3] = y + 1;
      for (let j = y * W + x, e = j + n; j < e; j++, at++) { const v = data[at]; if (v > ch[j]) ch[j] = v; }
    }
  }
}

// Little-endian RGBA as one 32-bit word (every platform a browser runs on; checked once).
const LITTLE = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;
const word = (r, g, b, a) => (LITTLE ? ((a << 24) | (b << 16) | (g << 8) | r) >>> 0 : ((r << 24) | (g << 16) | (b << 8) | a) >>> 0);

/**
 * Source-over of the paints, in order, at every pixel of the box, into buf.image (RGBA, not
 * premultiplied, as ImageData is); the channels are cleared on the way, ready for the next call.
 * Four pixels at a time are skipped where no paint covers them (most of a spiral's box).
 */
export function composite(buf, paints, [x0, y0, x1, y1]) {
  const { w: W, channels, pixels } = buf, n = paints.length;
  const words = paints.map(([r, g, b]) => word(r, g, b, 0));
  // All paints of one colour (the selected markers alone, or with the dense keys' dots): the
  // alpha of each over the others, 1 - (1 - a)(1 - b), in that colour.
  if (n <= 2 && words.every((w) => w === words[0])) { oneColour(channels[0], n === 2 ? channels[1] : null, words[0], pixels, W, x0, y0, x1, y1); return; }
  const c0 = channels[0], c1 = n > 1 ? channels[1] : c0, c2 = n > 2 ? channels[2] : c0;
  const quads = (c) => new Uint32Array(c.buffer, 0, c.length >> 2); // channels start on their buffer
  const q0 = quads(c0), q1 = quads(c1), q2 = quads(c2);
  const wide = n <= 3; // the quick skip reads up to three channels (the editor uses at most three)
  for (let y = y0; y < y1; y++) {
    let j = y * W + x0;
    const e = y * W + x1;
    while (j < e) {
      if (wide && (j & 3) === 0 && j + 4 <= e && (q0[j >> 2] | q1[j >> 2] | q2[j >> 2]) === 0) {
        pixels[j] = pixels[j + 1] = pixels[j + 2] = pixels[j + 3] = 0;
        j += 4;
        continue;
      }
      pixels[j] = pixel(channels, words, paints, n, j);
      j++;
    }
  }
}

function oneColour(a, b, colour, pixels, W, x0, y0, x1, y1) {
  const shift = LITTLE ? 24 : 0;
  for (let y = y0; y < y1; y++) {
    const e = y * W + x1;
    if (b) {
      for (let j = y * W + x0; j < e; j++) {
        const u = a[j], v = b[j];
        if (!(u | v)) { pixels[j] = 0; continue; }
        a[j] = 0; b[j] = 0;
        pixels[j] = (colour | ((u + v - ((u * v + 127) / 255 | 0)) << shift)) >>> 0;
      }
    } else {
      for (let j = y * W + x0; j < e; j++) {
        const u = a[j];
        if (!u) { pixels[j] = 0; continue; }
        a[j] = 0;
        pixels[j] = (colour | (u << shift)) >>> 0;
      }
    }
  }
}

// One pixel: the paints over one another; the covering channels are cleared.
function pixel(channels, words, paints, n, j) {
  let only = -1, count = 0;
  for (let k = 0; k < n; k++) if (channels[k][j]) { only = k; count++; }
  if (count === 0) return 0;
  if (count === 1) {
    const a = channels[only][j];
    channels[only][j] = 0;
    return (words[only] | (LITTLE ? a << 24 : a)) >>> 0;
  }
  let pr = 0, pg = 0, pb = 0, pa = 0;
  for (let k = 0; k < n; k++) {
    const a = channels[k][j] / 255;
    if (!a) continue;
    const p = paints[k];
    pr = p[0] * a + pr * (1 - a); pg = p[1] * a + pg * (1 - a); pb = p[2] * a + pb * (1 - a); pa = a + pa * (1 - a);
    channels[k][j] = 0;
  }
  return word(Math.round(pr / pa), Math.round(pg / pa), Math.round(pb / pa), Math.round(pa * 255));
}
