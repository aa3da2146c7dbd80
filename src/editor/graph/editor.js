// The graph editor's Editor: the curve editor itself (its select tool, transactions, undo and key
// markers) over the tracks seen as curves in (time, value) (project.js, through the Editor's
// docView), with a camera of its own: time on x at `zoom` pixels per second, value on y at
// `zoomY` pixels per unit, negative so that values go up. What differs from the curve editor:
//   - every shown curve's keys can be grabbed (not only the selected curve's), and a curve is hit
//     where its real function is drawn (step, Catmull-Rom and B-spline tracks are not the
//     spline of their keys);
//   - zoom, framing and pointer positions treat the two axes apart;
//   - Shift during a key drag locks it to time or to value, whichever moved more on screen;
//   - messages go to the app's editor (its notices).
import { Editor } from '../editor.js';
import { screenToWorld, worldToScreen } from '../camera.js';
import { CURVE_TOLERANCE } from '../hit.js';
import { trackOfCurve, shownValueAt } from './project.js';

const ZOOM = Object.freeze({ min: 0.2, max: 2e5 }); // pixels per second
const ZOOM_Y = Object.freeze({ min: 1e-7, max: 1e8 }); // pixels per unit of value
/** Room on the canvas taken by the rulers (time at the top, values at the left). */
export const MARGINS = Object.freeze({ left: 52, top: 22, right: 10, bottom: 10 });

const clamp = (v, { min, max }) => Math.min(max, Math.max(min, v));

/** v rounded to a hundredth of a screen pixel at `scale` pixels per unit (a power of ten). */
function roundAt(v, scale) {
  const step = Math.pow(10, Math.floor(Math.log10(0.01 / scale)));
  const digits = Math.max(0, -Math.floor(Math.log10(step)));
  return +(Math.round(v / step) * step).toFixed(Math.min(20, digits));
}

export class GraphEditor extends Editor {
  /** { store, docView, validate, host: the app's Editor (for messages) } */
  constructor({ store, docView, validate = null, host = null, width = 800, height = 300 }) {
    super({ store, docView, validate, width, height });
    this.host = host;
    this.camera = { x: -0.2, y: 1.2, zoom: 150, zoomY: -200 };
    // A plain drag on the selected track's function moves it, as before; bending a span of a
    // function of time is Alt-drag only here (a plain-drag bend would be too easy to do by chance).
    this.plainDragBends = false;
  }

  notify(text, level = 'info', options = {}) {
    if (this.host) this.host.notify(text, level, options);
    else super.notify(text, level, options);
  }

  /** A screen point in (time, value), each rounded for reading at its own scale. */
  worldAt(screen) {
    const [t, v] = screenToWorld(this.camera, screen);
    return [roundAt(t, this.camera.zoom), roundAt(v, Math.abs(this.camera.zoomY ?? this.camera.zoom))];
  }

  localAt(curveId, screen) { return this.worldAt(screen); }

  /** Zoom by factor ([ft, fv] for each axis) about a screen point. */
  zoomAt(factor, at = [this.viewport.width / 2, this.viewport.height / 2]) {
    const [fx, fy] = Array.isArray(factor) ? factor : [factor, factor];
    const cam = this.camera, zy0 = cam.zoomY ?? cam.zoom;
    const zoom = clamp(cam.zoom * fx, ZOOM);
    const zoomY = Math.sign(zy0 || -1) * clamp(Math.abs(zy0) * fy, ZOOM_Y);
    const [wx, wy] = screenToWorld(cam, at);
    this.setCamera({ x: wx - at[0] / zoom, y: wy - at[1] / zoomY, zoom, zoomY });
  }

  /** The camera that shows box { min: [t0, v0], max: [t1, v1] } inside the rulers, values up. */
  frame(box) {
    let [t0, v0] = box.min, [t1, v1] = box.max;
    if (!(t1 - t0 > 1e-6)) { const c = (t0 + t1) / 2; t0 = c - 0.5; t1 = c + 0.5; }
    if (!(v1 - v0 > 1e-9 * Math.max(1, Math.abs(v0)))) { const c = (v0 + v1) / 2, d = Math.max(Math.abs(c) * 0.5, 0.5); v0 = c - d; v1 = c + d; }
    const { width, height } = this.viewport, g = MARGINS, pad = 18;
    const w = Math.max(20, width - g.left - g.right - 2 * pad), h = Math.max(20, height - g.top - g.bottom - 2 * pad);
    const zoom = clamp(w / (t1 - t0), ZOOM), zoomY = -clamp(h / (v1 - v0), ZOOM_Y);
    // Centred in the plot: the time and value midpoints at the plot's middle.
    const cx = g.left + pad + w / 2, cy = g.top + pad + h / 2;
    this.setCamera({ x: (t0 + t1) / 2 - cx / zoom, y: (v0 + v1) / 2 - cy / zoomY, zoom, zoomY });
  }

  /** Bounds in (time, value) of curves (keys, Bezier handles and the function between). */
  boundsOf(curves = this.doc.curves) {
    let box = null;
    const add = (t, v) => {
      if (!Number.isFinite(t) || !Number.isFinite(v)) return;
      if (!box) box = { min: [t, v], max: [t, v] };
      else { box.min = [Math.min(box.min[0], t), Math.min(box.min[1], v)]; box.max = [Math.max(box.max[0], t), Math.max(box.max[1], v)]; }
    };
    for (const c of curves) {
      const track = trackOfCurve(c);
      for (const k of c.keys) add(k.p[0], k.p[1]);
      if (c.type === 'bezier') for (const k of c.keys) { add(k.p[0], k.in[1]); add(k.p[0], k.out[1]); }
      if (track && c.keys.length > 1) {
        const a = c.keys[0].p[0], b = c.keys[c.keys.length - 1].p[0], n = 400;
        for (let i = 1; i < n; i++) add(a + ((b - a) * i) / n, shownValueAt(c, a + ((b - a) * i) / n));
      }
    }
    return box;
  }

  fitAll() {
    const box = this.boundsOf();
    if (box) this.frame(box);
    else this.frame({ min: [0, 0], max: [this.store.doc.animation?.duration ?? 5, 1] });
  }

  fitSelection() {
    const c = this.selectedCurve();
    if (!c) return this.fitAll();
    if (!this.selection.keys.length) { this.frame(this.boundsOf([c])); return; }
    let box = null;
    for (const i of this.selection.keys) {
      const k = c.keys[i];
      const pts = [k.p];
      if (c.type === 'bezier') pts.push(k.in, k.out);
      for (const [t, v] of pts) box = box ? { min: [Math.min(box.min[0], t), Math.min(box.min[1], v)], max: [Math.max(box.max[0], t), Math.max(box.max[1], v)] } : { min: [t, v], max: [t, v] };
    }
    this.frame(box);
  }

  /** Keys of every shown curve are grabbed directly; curves are hit where their function is drawn. */
  hitTest(screen, options = {}) {
    const hit = super.hitTest(screen, { ...options, anyKeys: true });
    if (hit && (hit.kind === 'key' || hit.kind === 'handle')) return hit;
    return this.curveAt(screen);
  }

  /** The curve whose drawn function passes within CURVE_TOLERANCE pixels of a screen point. */
  curveAt([sx, sy]) {
    const cam = this.camera, r = CURVE_TOLERANCE;
    const curves = this.doc.curves;
    let best = null, bestD = r * r;
    for (let ci = curves.length - 1; ci >= 0; ci--) {
      const c = curves[ci], track = trackOfCurve(c);
      if (!track) continue;
      let prev = null;
      for (let x = sx - r - 1; x <= sx + r + 1; x++) {
        const t = screenToWorld(cam, [x, 0])[0];
        const q = worldToScreen(cam, [t, shownValueAt(c, t)]);
        if (prev) {
          const d = segDist2([sx, sy], prev, q);
          if (d <= bestD) { bestD = d; best = c; }
        }
        prev = q;
      }
    }
    if (!best) return null;
    const t = screenToWorld(cam, [sx, sy])[0], keys = best.keys, m = keys.length - 1;
    let i = 0;
    while (i < m - 1 && keys[i + 1].p[0] <= t) i++;
    const span = m > 0 ? keys[i + 1].p[0] - keys[i].p[0] : 1;
    const s = m > 0 ? Math.min(1, Math.max(0, (t - keys[i].p[0]) / span)) : 0;
    return { kind: 'segment', curveId: best.id, u: m > 0 ? (i + s) / m : 0, point: [t, shownValueAt(best, t)] };
  }

  pointerEvent(type, e) {
    // Asked of the editor, not of the select tool's memory: which machine takes this event and in
    // which state (toolPath), and where the press was (kept here).
    const path = this.activeMachine({ ...e, type }) === this.machines[this.tool] ? this.toolPath() : 'pan';
    // A key of another curve: that curve is selected first, so the click picks that key alone.
    if (type === 'down' && e.button === 0 && path === 'select.idle') {
      this.press = { screen: e.screen, world: e.world };
      const hit = this.hitTest(e.screen);
      if (hit?.kind === 'key' && hit.curveId !== this.selection.curveId) this.select(hit.curveId, []);
    }
    // Shift locks a key drag to one axis (the select tool's 15-degree steps mean nothing when
    // the axes have different units).
    if (type === 'move' && e.shiftKey && path === 'select.dragging' && this.press?.world) {
      const s = this.press, dx = Math.abs(e.screen[0] - s.screen[0]), dy = Math.abs(e.screen[1] - s.screen[1]);
      const w = e.world.slice();
      if (dx >= dy) w[1] = s.world[1]; else w[0] = s.world[0];
      e = { ...e, world: w, shiftKey: false };
    } else if (type === 'move' && path === 'select.draggingHandle') e = { ...e, shiftKey: false };
    super.pointerEvent(type, e);
  }
}

function segDist2(p, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1], L = dx * dx + dy * dy;
  let t = L > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L : 0;
  if (!(t >= 0)) t = 0; else if (t > 1) t = 1;
  const x = a[0] + t * dx - p[0], y = a[1] + t * dy - p[1];
  return x * x + y * y;
}
