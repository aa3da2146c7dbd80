// Draw tool (F): sketch a stroke freehand; on release it becomes one Bezier curve fitted to the
// samples (splines/sketch.js) within the tolerance the person set, in screen pixels
// (editor.options.drawTolerance, default 2), turned into document units by the zoom at the
// press. Samples are taken in document coordinates from every pointer event, the coalesced ones
// too where the browser offers them (view.js passes them as e.coalesced); pressure is not read.
// The raw stroke is drawn live on the overlay (drawStroke, the tool's overlay: machine.js). A
// stroke that ends within 8 pixels of its start closes the curve. The curve is a free one (world
// coordinates, as the pen's new curves are), added as one undo entry and selected; Esc, a
// cancelled pointer or a lost capture drop the stroke and add nothing. A press without a drag
// (one sample) adds nothing either.
//   idle -> drawing -> idle
import { fitStroke } from '../../splines/sketch.js';
import { createCurve } from '../../doc/commands.js';
import { screenToWorld, worldToScreen } from '../camera.js';
import { COLORS } from '../canvas.js';

export const DRAW_TOLERANCE = 2; // screen pixels
const CLOSE_PX = 8;
const CORNER_DEGREES = 60;

/** The tolerance in document units for the editor's zoom now. */
export function drawTolerance(ed) {
  const px = ed.options.drawTolerance ?? DRAW_TOLERANCE;
  return px / ed.camera.zoom;
}

function addSamples(ed, e, m) {
  for (const s of e.coalesced?.length ? e.coalesced : [e.screen]) {
    const last = m.screen[m.screen.length - 1];
    if (last && last[0] === s[0] && last[1] === s[1]) continue;
    m.screen.push(s);
    m.points.push(screenToWorld(ed.camera, s));
  }
}

function stop(ed, m) {
  m.points = null; m.screen = null;
  ed.emit({ overlay: true });
}

/** Fit the stroke and add its curve: true when a curve was added. */
function finish(ed, m) {
  const points = m.points, zoom = m.zoom;
  stop(ed, m);
  if (!points || points.length < 2) return false;
  const tolerance = m.tolerance;
  const fit = fitStroke(points, { tolerance, cornerAngle: CORNER_DEGREES, closeDistance: CLOSE_PX / zoom });
  if (fit.keys.length < 2) return false;
  const { doc, id } = createCurve(ed.doc, { type: 'bezier', keys: fit.keys, closed: fit.closed });
  if (!ed.apply(doc, 'Draw curve')) return false;
  ed.select(id, []);
  return true;
}

export const drawTool = {
  id: 'draw', initial: 'idle',
  overlay: (ctx, ed, dpr, m, state) => drawStroke(ctx, ed, dpr, m, state),
  states: {
    idle: {
      down(ed, e, m) {
        if (e.button !== 0) return;
        m.points = []; m.screen = [];
        m.zoom = ed.camera.zoom;
        m.tolerance = drawTolerance(ed);
        addSamples(ed, e, m);
        return 'drawing';
      },
      key(ed, e) {
        if (e.key === 'Escape' && ed.selection.curveId) { ed.select(null); return; }
        return false;
      },
    },
    drawing: {
      move(ed, e, m) { addSamples(ed, e, m); ed.emit({ overlay: true }); },
      up(ed, e, m) { addSamples(ed, e, m); finish(ed, m); return 'idle'; },
      cancel(ed, e, m) { stop(ed, m); return 'idle'; },
      key(ed, e, m) {
        if (e.key !== 'Escape') return false;
        stop(ed, m);
        return 'idle';
      },
      leave(ed, e, m) { stop(ed, m); return 'idle'; },
    },
  },
};

/**
 * The draw tool's overlay: the stroke being drawn (memory m, in state 'drawing'), as sampled,
 * through the camera should the view move.
 */
function drawStroke(ctx, ed, dpr, m = null, state = null) {
  if (!m?.points?.length || state !== 'drawing') return;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.beginPath();
  for (const p of m.points) { const [x, y] = worldToScreen(ed.camera, p); ctx.lineTo(x, y); }
  ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1.5; ctx.lineJoin = 'round'; ctx.lineCap = 'round';
  ctx.stroke();
}
