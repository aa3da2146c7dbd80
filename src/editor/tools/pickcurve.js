// Picking a curve on the canvas for a command that needs one (Follow path: the curve a node
// follows), as Blender's eyedropper for a constraint's target or After Effects' pick whip. A tool
// ("pickCurve") with one state: hovering highlights the curve under the pointer (the accent
// colour when it can be used, red and a not-allowed cursor when not), a press on a usable curve
// hands it to the request, a press on an unusable one or on empty space says why and keeps
// picking; Esc, or choosing another tool, cancels. The request is given by whoever starts the
// pick (createPickCurve().start), so the tool knows nothing of what the curve is for:
//   { accepts(curveId) -> null | reason, onPick(curveId), onCancel(), empty: text for a miss }
import { drawCurve } from '../../splines/index.js';
import { worldTransform, COLORS } from '../canvas.js';

/** `id`: the tool's id (each command that picks has its own pick tool: Follow path, Morph to). */
export function createPickCurve({ id = 'pickCurve' } = {}) {
  let request = null; // the pick in progress, or null
  let back = 'select'; // the tool to return to

  const setCursor = (ed, cursor) => { if ((ed.cursor ?? null) !== cursor) { ed.cursor = cursor; ed.emit({ cursor: true }); } };
  const under = (ed, e) => {
    const hit = ed.hitTest(e.screen, { keys: false });
    return hit?.curveId ? { curveId: hit.curveId, reason: request.accepts(hit.curveId) } : null;
  };
  function end(ed, picked) {
    const r = request;
    request = null;
    ed.hover = null; ed.hoverKey = null;
    if (ed.tool === id) ed.setTool(back);
    setCursor(ed, null);
    ed.emit({ overlay: true, picking: true });
    if (picked) r.onPick(picked); else r.onCancel();
  }

  const tool = {
    id, initial: 'picking',
    overlay(ctx, ed, dpr, m) {
      const c = m.over && request ? ed.doc.curves.find((x) => x.id === m.over.curveId) : null;
      if (!c) return;
      worldTransform(ctx, ed.camera, dpr, ed.matrixOf(c.id));
      ctx.beginPath(); drawCurve(ctx, c);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.strokeStyle = m.over.reason ? COLORS.red : COLORS.accent;
      ctx.lineWidth = 3;
      if (m.over.reason) ctx.setLineDash([6, 4]);
      ctx.stroke();
    },
    states: {
      picking: {
        move(ed, e, m) {
          if (!request) return;
          const over = under(ed, e);
          setCursor(ed, over ? (over.reason ? 'not-allowed' : 'pointer') : 'crosshair');
          const key = over ? `${over.curveId}:${!over.reason}` : null;
          if (key !== (m.key ?? null)) { m.key = key; m.over = over; ed.emit({ overlay: true }); }
        },
        down(ed, e, m) {
          if (!request || e.button !== 0) return;
          const over = under(ed, e);
          m.key = null; m.over = null;
          if (over && !over.reason) { end(ed, over.curveId); return; }
          ed.notify(over ? over.reason : request.empty, 'info', { key: 'pick-curve', sticky: true, actions: [['Cancel', () => tool.cancel(ed)]] });
        },
        key(ed, e) {
          if (e.key !== 'Escape' || !request) return false;
          end(ed, null);
          return undefined;
        },
        leave(ed) { if (request) end(ed, null); },
      },
    },
    reset(ed) { if (request) end(ed, null); },
    /** Cancel the pick in progress (the notice's Cancel button, a second press of the command). */
    cancel(ed) { if (request) end(ed, null); },
  };

  return {
    tool,
    get picking() { return request !== null; },
    /** Start picking with the editor `ed` (its tool changes to pickCurve until the pick ends). */
    start(ed, req) {
      if (request) end(ed, null);
      back = ed.tool === id ? 'select' : ed.tool;
      request = req;
      ed.hover = null; ed.hoverKey = null;
      ed.setTool(id);
      setCursor(ed, 'crosshair');
      ed.emit({ overlay: true, picking: true });
    },
    cancel(ed) { tool.cancel(ed); },
  };
}
