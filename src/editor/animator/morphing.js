// Morph to... in the studio (issue 17): with a curve selected (or a node, none of its curves), pick
// another on the canvas (the pick tool, as Follow path picks its curve); the first gets shape keys
// at the playhead and a second later going to the other's outline (src/doc/morph.js). Then the
// correspondence shows as numbered markers on both shapes, key for key (the first's at the morph's
// start, the second's at its end), and marker 1 on the second can be dragged along it to start
// the outline elsewhere (one undo step; Esc cancels the drag). The markers go with Done, Esc with
// nothing to cancel, another selection, or an undo past the morph.
//   shape.morphTo [{ targetId }]   start the pick (or morph to targetId at once)
//   shape.morphDone                hide the markers
//   shape.morphStart (i [, curveId]) start the end outline at its key i
import { lifetime, actionsSince } from '../lifetime.js';
import { morphCurve, morphNode } from '../../doc/morph.js';
import { setShapeKey, shapeTrackFor } from '../../doc/shapekeys.js';
import { startAt } from '../../splines/restart.js';
import { invertAffine, multiplyAffine, applyAffine } from '../../splines/affine.js';
import { worldToScreen } from '../camera.js';
import { worldTransform } from '../canvas.js';
import { drawCurve } from '../../splines/path.js';
import { createPickCurve } from '../tools/pickcurve.js';

const I = [1, 0, 0, 1, 0, 0];
const quote = (s) => `“${String(s).slice(0, 60)}”`;
const at = (t) => `${Number(t.toFixed(2))} s`;
const GRAB_PX = 9; // grab radius of marker 1, CSS pixels
const SOURCE = '#2563eb', TARGET = '#ea580c';

export function installMorph(editor, animator, { duration = 1 } = {}) {
  const life = lifetime(), before = new Map(editor.actions);
  const pick = createPickCurve({ id: 'pickMorph' });
  editor.addTool(pick.tool);
  let session = null; // { curves: [{ id, t0, t1, cut }], target: name } while markers show
  const listeners = new Set();
  const changed = () => { for (const fn of listeners) fn(session); editor.emit({ overlay: true }); };
  const say = (text, level = 'info', extra = {}) => editor.notify(text, level, { key: 'morph', ...extra });
  const matrix = (curveId) => editor.matrixOf(curveId) ?? I;

  /** What the first of a morph is now: { kind: 'curve', curve } | { kind: 'node', node } | null. */
  function source() {
    const c = editor.selectedCurve();
    if (c) return { kind: 'curve', curve: c };
    const n = editor.selectedNode();
    return n ? { kind: 'node', node: n } : null;
  }

  function refusal(src, id) {
    const c = editor.doc.curves.find((x) => x.id === id);
    if (!c) return 'That curve is gone.';
    if (c.keys.length < 2) return `${quote(c.name)} has a single key: a morph goes to an outline. Click another curve (Esc cancels).`;
    if (src.kind === 'curve' && c.id === src.curve.id) return `That is ${quote(c.name)} itself: click the curve it should become (Esc cancels).`;
    if (src.kind === 'node' && src.node.shape.curves.includes(id)) return `${quote(c.name)} is part of ${quote(src.node.name)}: click a curve of the node it should become (Esc cancels).`;
    return null;
  }

  function morph(src, targetId) {
    const doc = editor.doc, time = animator.time, target = doc.curves.find((c) => c.id === targetId);
    let r, label;
    try {
      if (src.kind === 'curve') {
        const map = multiplyAffine(invertAffine(matrix(src.curve.id)), matrix(targetId));
        r = morphCurve(doc, src.curve.id, target, { time, duration, map, hide: targetId, names: [quote(src.curve.name), quote(target.name)] });
        label = `Morph ${quote(src.curve.name)} to ${quote(target.name)}`;
        r.curves = [{ id: src.curve.id, cut: r.info.cut }];
      } else {
        const holder = editor.nodeOfCurve(targetId);
        const targets = holder ? holder.shape.curves.map((id) => doc.curves.find((c) => c.id === id)).filter((c) => c && !c.hidden) : [target];
        const nodeMatrix = editor.pose?.[src.node.id]?.matrix ?? I;
        const map = multiplyAffine(invertAffine(nodeMatrix), matrix(targetId));
        r = morphNode(doc, src.node.id, targets, { time, duration, map, hide: targets.map((c) => c.id), names: [quote(src.node.name), quote(holder?.name ?? target.name)] });
        label = `Morph ${quote(src.node.name)} to ${quote(holder?.name ?? target.name)}`;
        r.curves = [...r.info.curves, ...r.info.grown.map((id) => ({ id, cut: false }))];
      }
    } catch (err) {
      say(`No morph was made: ${err.message}.`, 'error');
      return false;
    }
    if (!editor.apply(r.doc, label)) return false;
    session = { curves: r.curves.map((c) => ({ ...c, t0: time, t1: time + duration })), target: target.name };
    const count = src.kind === 'curve' ? `${r.info.count} keys each` : `${r.curves.length} contours`;
    const notes = r.info.notes.length ? ` ${r.info.notes.map((n) => n[0].toUpperCase() + n.slice(1)).join('. ')}.` : '';
    say(`${label.replace('Morph', 'Morphs')}: from ${at(time)} to ${at(time + duration)}, ${count}, started where the keys travel least.${notes} The numbered markers show which key goes where: drag marker 1 on the target to start it elsewhere. Ease the morph in the timeline; Done hides the markers.`, 'info', { sticky: true, actions: [['Done', () => done()]] });
    changed();
    return true;
  }

  function done() {
    if (!session) return;
    session = null;
    changed();
  }

  // The morph's two shape keys of a curve, or null when they are gone (an undo, a deletion).
  function ends(entry, doc = editor.doc) {
    const track = shapeTrackFor(doc, entry.id), curve = doc.curves.find((c) => c.id === entry.id);
    const k0 = track?.keys.find((k) => Math.abs(k.time - entry.t0) <= 1e-9), k1 = track?.keys.find((k) => Math.abs(k.time - entry.t1) <= 1e-9);
    return curve && k0 && k1 ? { curve, from: k0.shape, to: k1.shape } : null;
  }

  /** The end outline of curve `curveId` of the session started at its key i: a new document. */
  function restarted(doc, entry, i) {
    const e = ends(entry, doc);
    if (!e) return doc;
    const moved = startAt({ ...e.curve, keys: e.to }, i, { cut: entry.cut });
    return setShapeKey(doc, entry.id, entry.t1, moved.keys);
  }

  editor.defineAction('shape.morphTo', (opts = {}) => {
    const src = source();
    if (!src) { say('Select a curve (or a node) first: Morph to... gives it shape keys going to the outline of another you click.'); return; }
    if (src.kind === 'curve' && src.curve.keys.length < 2) { say(`${quote(src.curve.name)} has one key: a morph goes between outlines.`); return; }
    if (opts.targetId) {
      const why = refusal(src, opts.targetId);
      if (why) { say(why.replace(/ Click .*\(Esc cancels\)\./, ''), 'error'); return; }
      morph(src, opts.targetId);
      return;
    }
    if (pick.picking) { pick.cancel(editor); return; }
    const name = src.kind === 'curve' ? src.curve.name : src.node.name;
    pick.start(editor, {
      accepts: (id) => refusal(src, id),
      empty: `Click the curve ${quote(name)} should become: that was empty space. Esc cancels.`,
      onPick: (id) => morph(src, id),
      onCancel: () => say('Morph to cancelled: nothing changed.'),
    });
    say(`Click the curve ${quote(name)} should become${src.kind === 'node' ? ' (any curve of the other node)' : ''}: it gets shape keys at ${at(animator.time)} and ${at(animator.time + duration)}. Esc cancels.`, 'info', { sticky: true, actions: [['Cancel', () => pick.cancel(editor)]] });
  });
  editor.defineAction('shape.morphDone', () => done());
  editor.defineAction('shape.morphStart', (i, curveId) => {
    const entry = session?.curves.find((c) => c.id === (curveId ?? session.curves[0].id));
    if (!entry) return;
    editor.apply(restarted(editor.doc, entry, i), 'Move morph start');
  });
  life.add(editor.on((what) => {
    if (what.loaded) { if (pick.picking) pick.cancel(editor); done(); return; }
    if (session && what.doc && !what.preview && session.curves.every((c) => !ends(c))) done();
  }));

  // --- the markers and the drag of marker 1 -----------------------------------------------------
  const screenOf = (curveId, p) => worldToScreen(editor.camera, applyAffine(matrix(curveId), p));
  const labelEvery = (n) => (n <= 24 ? 1 : Math.ceil(n / 12));
  let hovered = null, dragging = null; // { id } of the marker 1 under the pointer / being dragged

  function draw(ctx, ed, dpr) {
    if (!session) return;
    ctx.save();
    // Both ends of the morph as dashed outlines (the target is hidden; the curve shows the in-between).
    for (const entry of session.curves) {
      const e = ends(entry);
      if (!e) continue;
      for (const [keys, colour] of [[e.from, SOURCE], [e.to, TARGET]]) {
        worldTransform(ctx, ed.camera, dpr, matrix(entry.id));
        ctx.beginPath(); drawCurve(ctx, { ...e.curve, keys });
        ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
        ctx.setLineDash([5, 4]); ctx.lineWidth = 1.5; ctx.strokeStyle = colour; ctx.globalAlpha = 0.8; ctx.stroke();
      }
    }
    ctx.setLineDash([]); ctx.globalAlpha = 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.font = '600 10px system-ui, sans-serif'; ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
    for (const entry of session.curves) {
      const e = ends(entry);
      if (!e) continue;
      const every = labelEvery(e.to.length);
      for (const [keys, colour, big] of [[e.from, SOURCE, false], [e.to, TARGET, true]]) {
        keys.forEach((k, i) => {
          if (entry.cut && big && i === keys.length - 1) return; // the doubled start
          const [x, y] = screenOf(entry.id, k.p), first = i === 0, label = i % every === 0;
          const r = first ? (big && (hovered === entry.id || dragging === entry.id) ? 10 : 8) : label ? 7 : 3;
          ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI);
          ctx.fillStyle = first || label ? colour : '#fff'; ctx.fill();
          ctx.lineWidth = 1.5; ctx.strokeStyle = first || label ? '#fff' : colour; ctx.stroke();
          if (first || label) { ctx.fillStyle = '#fff'; ctx.fillText(String(i + 1), x, y + 0.5); }
        });
      }
    }
    ctx.restore();
  }

  // Marker 1 of a target outline under screen point s: { entry, e } or null.
  function markerAt(s) {
    if (!session) return null;
    for (const entry of session.curves) {
      const e = ends(entry);
      if (!e) continue;
      const [x, y] = screenOf(entry.id, e.to[0].p);
      if (Math.hypot(x - s[0], y - s[1]) <= GRAB_PX) return { entry, e };
    }
    return null;
  }
  // The key of a target outline nearest to screen point s.
  function nearestKey(entry, e, s) {
    let best = 0, d = Infinity;
    const n = entry.cut ? e.to.length - 1 : e.to.length;
    for (let i = 0; i < n; i++) {
      const [x, y] = screenOf(entry.id, e.to[i].p), q = Math.hypot(x - s[0], y - s[1]);
      if (q < d) { d = q; best = i; }
    }
    return best;
  }
  const setCursor = (ed, cursor) => { if ((ed.cursor ?? null) !== cursor) { ed.cursor = cursor; ed.emit({ cursor: true }); } };
  const grabber = {
    id: 'morphStart', initial: 'idle',
    grabs: (ed, e) => markerAt(e.screen) !== null,
    states: {
      idle: {
        hover(ed, e) {
          const m = markerAt(e.screen), id = m ? m.entry.id : null;
          setCursor(ed, m ? 'grab' : ed.cursor === 'grab' ? null : ed.cursor ?? null);
          if (id !== hovered) { hovered = id; ed.emit({ overlay: true }); }
        },
        down(ed, e, mem) {
          const m = markerAt(e.screen);
          if (!m) return;
          mem.entry = m.entry;
          mem.base = ed.begin('Move morph start');
          dragging = m.entry.id;
          setCursor(ed, 'grabbing');
          return 'dragging';
        },
      },
      dragging: {
        move(ed, e, mem) {
          const base = ends(mem.entry, mem.base);
          if (!base) return;
          const i = nearestKey(mem.entry, base, e.screen);
          ed.apply(i ? restarted(mem.base, mem.entry, i) : mem.base);
        },
        up(ed) { ed.commit(); return finish(ed); },
        cancel(ed) { ed.cancel(); return finish(ed); },
        leave(ed) { ed.cancel(); return finish(ed); },
        key(ed, e) { if (e.key !== 'Escape') return false; ed.cancel(); return finish(ed); },
      },
    },
  };
  function finish(ed) { dragging = null; setCursor(ed, null); ed.emit({ overlay: true }); return 'idle'; }
  editor.addGrabber(grabber);
  editor.overlays.push(draw);
  life.add(() => { const i = editor.overlays.indexOf(draw); if (i >= 0) editor.overlays.splice(i, 1); });
  life.add(actionsSince(editor, before));

  return {
    dispose: life.dispose,
    get session() { return session; },
    get picking() { return pick.picking; },
    on(fn) { listeners.add(fn); return () => listeners.delete(fn); },
    /** World points of the markers (tests, scripts): { source: [[x, y]], target: [[x, y]] } of a curve of the session (default its first). */
    markers(curveId) {
      const entry = session?.curves.find((c) => c.id === (curveId ?? session.curves[0]?.id));
      const e = entry && ends(entry), m = entry && matrix(entry.id);
      return e ? { source: e.from.map((k) => applyAffine(m, k.p)), target: e.to.map((k) => applyAffine(m, k.p)) } : null;
    },
  };
}

