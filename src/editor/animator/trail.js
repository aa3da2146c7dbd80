// The motion path of the selected node on the canvas: the path its pivot travels over the whole
// animation, with a dot per frame (their spacing shows the speed), the current frame marked, and
// its position keys as dot-keys (dotkeys.js) that can be dragged, as After Effects' keyframes on
// a layer's motion path: with the Select or Transform tool, a press on a dot-key moves that key's
// position (live, Esc cancels, one undo step), in the parent's space. The dot-key at the playhead,
// and any other lying under the node's pivot now, is the node itself: a press there goes to the
// tool, which moves the node at the playhead.
// A click on a dot-key (no drag) takes the playhead to its time.
//   createTrail(animator) -> { draw: overlay drawer fn(ctx, editor, dpr), tool: the dot-key
//   grabber for editor.addGrabber }
import { motionPath, worldMatrix } from '../../anim/index.js';
import { invertAffine, applyLinear } from '../../splines/index.js';
import { screenToWorld, worldToScreen } from '../camera.js';
import { movedBeyond } from '../snap.js';
import { dotKeys, movePositionKey } from './dotkeys.js';
import { SAME_TIME } from '../../doc/tracks.js';
import { trackKeyCount } from '../../doc/history.js';
import { createDerivedCache } from '../../splines/derivedcache.js';

const VIOLET = '#7c3aed';
const DOT_PX = 7; // grab radius of a dot-key, CSS pixels
const cache = createDerivedCache(); // doc -> Map(nodeId -> points), bounded as dotkeys.js's

function pathOf(doc, nodeId) {
  let m = cache.get(doc);
  if (!m) cache.set(doc, m = new Map(), trackKeyCount(doc));
  let pts = m.get(nodeId);
  if (!pts) m.set(nodeId, pts = motionPath(doc, nodeId));
  return pts;
}

export function createTrail(animator) {
  let hovered = null; // time of the dot-key under the pointer
  let dragged = null; // time of the dot-key being dragged

  /** The dot-key under screen point s (not the playhead's), or null. */
  function dotAt(ed, s) {
    if (ed.tool !== 'select' && ed.tool !== 'transform') return null;
    const node = ed.selectedNode();
    if (!node) return null;
    // Where the node's pivot is now: a dot-key there is under the node, which a press moves.
    const m = ed.pose?.[node.id]?.matrix;
    const now = m ? worldToScreen(ed.camera, [m[0] * node.pivot[0] + m[2] * node.pivot[1] + m[4], m[1] * node.pivot[0] + m[3] * node.pivot[1] + m[5]]) : null;
    let best = null, bestD = DOT_PX;
    for (const k of dotKeys(ed.doc, node.id)) {
      if (Math.abs(k.time - animator.time) <= SAME_TIME) continue;
      const [x, y] = worldToScreen(ed.camera, k.world), d = Math.hypot(x - s[0], y - s[1]);
      if (now && Math.hypot(x - now[0], y - now[1]) <= DOT_PX) continue;
      if (d <= bestD) { bestD = d; best = k; }
    }
    return best;
  }
  const setCursor = (ed, c) => { if ((ed.cursor ?? null) !== c) { ed.cursor = c; ed.emit({ cursor: true }); } };

  function draw(ctx, ed, dpr) {
    const node = ed.selectedNode();
    if (!node || !ed.doc.animation.tracks.some((t) => t.node === node.id)) return;
    const pts = pathOf(ed.doc, node.id);
    if (pts.length < 2) return;
    const cam = ed.camera, zy = cam.zoomY ?? cam.zoom;
    const S = pts.map((p) => [(p[0] - cam.x) * cam.zoom, (p[1] - cam.y) * zy]);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.beginPath();
    S.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.strokeStyle = 'rgba(124, 58, 237, 0.55)'; ctx.lineWidth = 1; ctx.stroke();
    ctx.beginPath();
    for (const [x, y] of S) { ctx.moveTo(x + 1.8, y); ctx.arc(x, y, 1.8, 0, 2 * Math.PI); }
    ctx.fillStyle = 'rgba(124, 58, 237, 0.8)'; ctx.fill();
    // Dot-keys: hollow where they can be dragged, filled while dragged, larger under the pointer.
    for (const k of dotKeys(ed.doc, node.id)) {
      const [x, y] = worldToScreen(cam, k.world);
      const on = k.time === dragged, over = k.time === hovered;
      ctx.beginPath(); ctx.arc(x, y, over || on ? 6 : 4.5, 0, 2 * Math.PI);
      ctx.fillStyle = on ? VIOLET : '#fff'; ctx.fill();
      ctx.strokeStyle = VIOLET; ctx.lineWidth = over ? 2.5 : 1.75; ctx.stroke();
    }
    const i = Math.max(0, Math.min(S.length - 1, animator.frame));
    ctx.beginPath(); ctx.arc(S[i][0], S[i][1], 4, 0, 2 * Math.PI);
    ctx.fillStyle = VIOLET; ctx.fill(); ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.5; ctx.stroke();
  }

  const end = (ed) => { dragged = null; setCursor(ed, hovered === null ? null : 'grab'); ed.emit({ overlay: true }); return 'idle'; };
  const tool = {
    id: 'dotKeys', initial: 'idle',
    grabs: (ed, e) => dotAt(ed, e.screen) !== null,
    states: {
      idle: {
        hover(ed, e) {
          const k = dotAt(ed, e.screen), t = k ? k.time : null;
          if (t !== null) setCursor(ed, 'grab');
          if (t === hovered) return;
          if (t === null && hovered !== null) setCursor(ed, null);
          hovered = t;
          ed.emit({ overlay: true });
        },
        down(ed, e, m) {
          const k = dotAt(ed, e.screen);
          if (!k) return;
          const node = ed.selectedNode();
          m.time = k.time; m.node = node.id; m.start = e.screen; m.world = k.world;
          dragged = k.time;
          setCursor(ed, 'grabbing');
          return 'pointing';
        },
      },
      pointing: {
        move(ed, e, m) { if (movedBeyond(e.screen, m.start)) return 'dragging'; },
        up(ed, e, m) { animator.setTime(m.time); return end(ed); },
        cancel: end, leave: end,
        key: (ed, e) => (e.key === 'Escape' ? end(ed) : false),
      },
      dragging: {
        enter(ed, e, m) {
          m.base = ed.begin('Move position key');
          const node = m.base.scene.nodes.find((n) => n.id === m.node);
          // The key's values live in the parent's space at the key's time.
          m.inv = invertAffine((node?.parent && worldMatrix(m.base, node.parent, m.time)) || [1, 0, 0, 1, 0, 0]);
          this.move(ed, e, m);
        },
        move(ed, e, m) {
          if (!m.inv) return;
          const a = screenToWorld(ed.camera, m.start), b = screenToWorld(ed.camera, e.screen);
          const d = applyLinear(m.inv, [b[0] - a[0], b[1] - a[1]]);
          ed.apply(movePositionKey(m.base, m.node, m.time, d));
        },
        up(ed) { ed.commit(); return end(ed); },
        cancel(ed) { ed.cancel(); return end(ed); },
        leave(ed) { ed.cancel(); return end(ed); },
        key(ed, e) { if (e.key !== 'Escape') return false; ed.cancel(); return end(ed); },
      },
    },
  };
  return { draw, tool };
}

/** The motion path drawer alone (no dot-key dragging). */
export const createTrailDrawer = (animator) => createTrail(animator).draw;
