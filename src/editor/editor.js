// The editor's state and its one way of changing the document. No DOM: the view feeds it pointer
// and key events in canvas coordinates and redraws when it emits. Edits are commands doc -> doc
// pushed on the undo history; a drag is a transaction: begin() takes the snapshot, apply() inside
// it shows the document recomputed from that snapshot on every move, commit() adds one undo entry,
// cancel() restores the snapshot (Esc). apply() returns false when it refuses an edit.
// The document and its history live in a Store shared with every other editor (the timeline, the
// graph editor): `history`, `draft` and `tx` below are the store's.
// A *document view* lets an editor edit something derived from the store's document: with
// `docView = { get(doc) -> edited doc, put(doc, edited) -> doc }`, `editor.doc` is get() of the
// store's document (cached by its identity), begin() returns the view of the transaction's base,
// and apply(edited) stores put(base, edited), the base being the transaction's or the present
// document. The graph editor edits animation tracks this way, seen as curves over (time, value).
import { createHistory, push, undo, redo, canUndo, canRedo, undoLabel, redoLabel, keyCount } from '../doc/history.js';
import { createDerivedCache } from '../splines/derivedcache.js';
import { restore, LIMITS, CONTINUITY } from '../doc/restore.js';
import { Store } from '../doc/store.js';
import { nodesByCurve } from '../doc/nodes.js';
import { limitProblem } from '../doc/commands.js';
import { shapeTrackFor } from '../doc/shapekeys.js';
import { bounds, applyAffine, HAS_HANDLES } from '../splines/index.js';
import { unionBox } from '../splines/bounds.js';
import { createCamera, fitBox, zoomAt, panBy } from './camera.js';
import { hitTest, spaceOf } from './hit.js';
import { roundToView } from './snap.js';
import { createMachine } from './tools/machine.js';
import { selectTool } from './tools/select.js';
import { penTool } from './tools/pen.js';
import { deleteTool } from './tools/delete.js';
import { handTool } from './tools/hand.js';
import { drawTool } from './tools/draw.js';

export const TOOLS = { select: selectTool, pen: penTool, delete: deleteTool, hand: handTool, draw: drawTool };
// The tool Space and the middle button lend to any other for as long as they are held.
const PAN_TOOL = 'hand';

/** Ids of the curves of a document that have a single key, but for the one a tool is drawing. */
const stubs = (doc, drawing) => doc.curves.filter((c) => c.keys.length < 2 && c.id !== drawing).map((c) => c.id);

/**
 * What of curve `c` needs checking, given the curve it replaced: the whole curve when it is new or
 * its fields other than the keys changed; else the curve with only its new key objects (restore's
 * checks of a key do not depend on the other keys), or its first key when none is new.
 */
function changedPart(c, was) {
  if (!was || !Array.isArray(c.keys) || !c.keys.length || c.keys.length > LIMITS.maxKeys) return c;
  for (const f of Object.keys(c)) if (f !== 'keys' && c[f] !== was[f]) return c;
  if (Object.keys(was).length !== Object.keys(c).length) return c;
  const fresh = [];
  if (c.keys.length === was.keys.length) {
    for (let i = 0; i < c.keys.length; i++) if (c.keys[i] !== was.keys[i]) fresh.push(c.keys[i]);
  } else {
    const kept = new Set(was.keys);
    for (const k of c.keys) if (!kept.has(k)) fresh.push(k);
  }
  return { ...c, keys: fresh.length ? fresh : [c.keys[0]] };
}

/** Whether a key is one restore() accepts as it is, checked without copying (false: ask restore). */
function plainKeyValid(k, type) {
  if (k === null || typeof k !== 'object' || !CONTINUITY[type]?.includes(k.continuity) || !plainPoint(k.p)) return false;
  return !HAS_HANDLES(type) || (plainPoint(k.in) && plainPoint(k.out));
}
const plainNumber = (x) => typeof x === 'number' && Math.abs(x) <= LIMITS.maxMagnitude; // NaN fails too
const plainPoint = (v) => Array.isArray(v) && v.length === 2 && plainNumber(v[0]) && plainNumber(v[1]);

export class Editor {
  constructor({ doc, store, width = 800, height = 600, validate = null, docView = null } = {}) {
    this.store = store ?? new Store(doc);
    this.docView = docView;
    this.views = createDerivedCache(); // store document -> docView.get of it (bounded: the history keeps documents)
    this.validateAnimation = validate; // (doc) => throws DocumentError when scene/animation is invalid
    this.pose = null; // { [nodeId]: { matrix, ... } } at the playhead, set by the animator
    this.selectedNodeId = null;
    // With 2+ whole curves selected together (multi.js) it is { curveId: null, keys: [], curves: ids }.
    this.selection = { curveId: null, keys: [] };
    this.camera = createCamera();
    this.viewport = { width, height };
    this.options = { grid: true, snap: false, gridSize: 10, polygons: false, math: false, comb: false, arcDots: false, newType: 'bezier' };
    this.mathT = 0.5; // the t of the "Show math" construction
    this.mathSegment = null; // the segment last clicked, which the math panel explains
    this.hover = null; // what is under the pointer (a hit), and a key to notice when it changes
    this.hoverKey = null;
    this.pointer = null;
    this.listeners = new Set();
    this.actions = new Map();
    this.tools = { ...TOOLS };
    this.machines = Object.fromEntries(Object.entries(TOOLS).map(([id, t]) => [id, createMachine(t, this)]));
    this.overlays = []; // extra overlay drawers fn(ctx, editor, dpr), e.g. the animator's gizmo and motion path
    this.grabbers = []; // machines whose handles take a press before the tool (addGrabber)
    this.tool = 'select';
    this.panHeld = false; // Space held: see holdSpace()
    // Changes made through the store by another editor reach this one's listeners too.
    this.offStore = this.store.on((what, source) => { if (source !== this) { this.fixSelection(); this.emit({ ...what, external: true }); } });
  }

  /** Taken down (the graph editor when its panel goes): the store no longer reaches this editor. */
  dispose() {
    this.offStore();
    this.offStore = () => {};
  }

  get history() { return this.store.history; }
  set history(h) { this.store.history = h; }
  get draft() { return this.store.draft; }
  set draft(d) { this.store.draft = d; }
  get tx() { return this.store.tx; }
  set tx(t) { this.store.tx = t; }

  // --- scene nodes ------------------------------------------------------------------------------
  /** The node that holds a curve, or null. */
  nodeOfCurve(curveId, doc = this.doc) { return nodesByCurve(doc).get(curveId) ?? null; }

  /** The world matrix of a curve (its node's at the playhead), or null for a free curve. */
  matrixOf(curveId) {
    const n = this.nodeOfCurve(curveId);
    return (n && this.pose?.[n.id]?.matrix) || null;
  }

  /** Whether a curve is drawn now: false inside a hidden or fully transparent node. */
  curveShown(curveId) {
    const n = this.nodeOfCurve(curveId), p = n && this.pose?.[n.id];
    return !p || (p.visible && p.alpha > 0);
  }

  /** The pose at the playhead changed: redraw. */
  setPose(pose) { this.pose = pose; this.emit({ pose: true }); }

  selectNode(id) {
    if (id === this.selectedNodeId) return;
    this.selectedNodeId = id;
    this.emit({ selection: true, node: true });
  }

  selectedNode() {
    const id = this.selectedNodeId;
    return id ? this.doc.scene?.nodes?.find((n) => n.id === id) ?? null : null;
  }

  /** What is under a screen point, with every curve in its node's space. */
  hitTest(screen, options = {}) {
    const unseen = (c) => !this.curveShown(c.id);
    return hitTest(this.doc, this.selection, this.camera, screen, { ...options, matrixOf: (c) => this.matrixOf(c.id), unseen });
  }

  /** A screen point in the space of a curve (its node's local coordinates), rounded for reading. */
  localAt(curveId, screen) {
    const sp = spaceOf(this.camera, curveId ? this.matrixOf(curveId) : null);
    return roundToView(sp.toLocal(screen), sp.scale);
  }

  // --- document -----------------------------------------------------------------------------
  get doc() { return this.viewOf(this.draft ?? this.history.present); }

  /** What this editor edits of a store document: the document itself, or its docView projection. */
  viewOf(doc) {
    if (!this.docView) return doc;
    let v = this.views.get(doc);
    if (!v) { v = this.docView.get(doc); this.views.set(doc, v, keyCount(v)); }
    return v;
  }

  /** Show and edit the store's documents through `view` ({ get, put }; null: as they are) from now on. */
  setDocView(view) {
    this.docView = view;
    this.refreshView();
  }

  /** The docView projects differently now (it shows other things): project again and redraw. */
  refreshView() {
    this.views = createDerivedCache();
    this.fixSelection();
    this.emit({ doc: true, selection: true, view: true, external: true });
  }

  /**
   * Apply a new document: previewed inside a transaction, else one undo entry. Returns false when
   * the edit was refused (a message says why; nothing changed), true otherwise, so a caller never
   * reports an edit that did not happen.
   */
  apply(doc, label = 'edit') {
    if (doc === this.doc) return true;
    if (this.docView) {
      const base = this.tx ? this.tx.base : this.history.present;
      try { doc = this.docView.put(base, doc); } catch (err) {
        this.notify(`That edit was not made: ${err.reason ?? err.message}.`, 'error');
        return false;
      }
      if (doc === (this.draft ?? this.history.present)) return true;
    }
    if (this.tx) { this.draft = doc; this.emit({ doc: true, preview: true }); return true; }
    if (!this.valid(doc, this.history.present)) return false;
    this.history = push(this.history, doc, label);
    this.fixSelection();
    this.emit({ doc: true });
    return true;
  }

  /**
   * Whether an edit leaves a document restore() accepts: only what changed is checked (not the
   * whole document, so a large drawing stays quick to edit). A curve that keeps its id and its
   * other fields is checked on the keys that are new objects (commands share unchanged keys), so
   * nudging 10 keys of a 200,000-key curve checks 10 keys. An edit that fails, say a handle pushed
   * past 1e9, is refused with a message and changes nothing.
   */
  valid(doc, before) {
    const old = new Set(before.curves);
    const changed = doc.curves.filter((c) => !old.has(c));
    // Nodes and tracks refer to curves by id: check them when they or the set of curves changed.
    // A curve with shape keys is checked against them too (scene.js: the same key count and type).
    const refs = doc.scene !== before.scene || doc.animation !== before.animation || doc.curves.length !== before.curves.length
      || changed.some((c) => shapeTrackFor(doc, c.id));
    if (!changed.length && !refs) return true;
    // Counts first (cheap): a document over restore()'s limits could not be opened again.
    const over = limitProblem(doc, changed);
    if (over) { this.notify(`That edit was not made: ${over}.`, 'error'); return false; }
    try {
      if (changed.length) {
        const prior = new Map(before.curves.map((c) => [c.id, c]));
        const parts = changed.map((c) => changedPart(c, prior.get(c.id)));
        // Keys of a curve whose other fields are unchanged pass a check that copies nothing (a drag
        // of 10,000 keys); restore() runs where that check fails, for its message, and on whole curves.
        const rest = parts.filter((part, i) => part === changed[i] || !part.keys.every((k) => plainKeyValid(k, part.type)));
        if (rest.length) restore({ format: 'spline-studio', version: 1, curves: rest });
      }
      if (refs && this.validateAnimation) this.validateAnimation(doc);
      return true;
    } catch (err) {
      this.notify(`That edit was not made: ${err.reason ?? err.message}.`, 'error');
      return false;
    }
  }

  begin(label) {
    if (this.tx) this.commit();
    this.tx = { base: this.history.present, label, selection: this.copySelection() };
    return this.viewOf(this.tx.base);
  }

  commit() {
    const tx = this.tx;
    if (!tx) return;
    this.tx = null;
    this.snapGuide = null; // snap.js: the drag's guide goes with it
    const doc = this.draft;
    this.draft = null;
    if (doc && doc !== tx.base) {
      if (this.valid(doc, tx.base)) this.history = push(this.history, doc, tx.label);
      else this.selection = tx.selection;
    }
    this.fixSelection();
    this.emit({ doc: true, committed: true });
  }

  cancel() {
    const tx = this.tx;
    if (!tx) return;
    this.tx = null;
    this.snapGuide = null; // snap.js: the drag's guide goes with it
    this.draft = null;
    this.selection = tx.selection;
    this.emit({ doc: true, selection: true, cancelled: true });
  }

  get inTransaction() { return !!this.tx; }

  /** End whatever a tool is in the middle of (a drag, a pull): its transaction is cancelled. */
  interrupt() {
    for (const m of Object.values(this.machines)) if (m.busy) m.send('cancel', {});
    this.cancel();
  }

  /** Undo; during a drag it only cancels the drag (the edit in progress is what Ctrl+Z takes back). */
  undo() {
    if (this.tx) { this.interrupt(); return; }
    this.interrupt();
    if (!canUndo(this.history)) return;
    const from = this.history.present;
    this.history = undo(this.history);
    // A curve's first key alone is not a state worth returning to: undoing its second key undoes
    // the first too, so no undo step leaves a curve of one key behind.
    const grown = (id) => from.curves.some((c) => c.id === id && c.keys.length >= 2);
    if (stubs(this.history.present, this.drawingCurveId()).some(grown) && canUndo(this.history)) this.history = undo(this.history);
    this.fixSelection();
    this.emit({ doc: true });
  }

  /** Undo the last edit and forget it (no redo): for an edit that turned out to be void. */
  undoDiscarding() {
    if (!canUndo(this.history)) return;
    const h = undo(this.history);
    this.history = { ...h, future: h.future.slice(1), labels: { ...h.labels, future: h.labels.future.slice(1) } };
    this.fixSelection();
    this.emit({ doc: true });
  }

  redo() {
    this.interrupt();
    if (!canRedo(this.history)) return;
    const from = this.history.present;
    this.history = redo(this.history);
    // The mirror of undo: a redo that brings a curve back with one key goes on to its second.
    const fresh = (id) => !from.curves.some((c) => c.id === id);
    if (stubs(this.history.present, this.drawingCurveId()).some(fresh) && canRedo(this.history)) this.history = redo(this.history);
    this.fixSelection();
    this.emit({ doc: true });
  }
  get canUndo() { return canUndo(this.history); }
  get canRedo() { return canRedo(this.history); }
  get undoLabel() { return undoLabel(this.history); }
  get redoLabel() { return redoLabel(this.history); }

  /** Replace the document (validated by restore); undoable. Throws DocumentError, changing nothing. */
  load(input, label = 'Open document', { resetHistory = false } = {}) {
    const doc = restore(input);
    this.interrupt();
    for (const m of Object.values(this.machines)) m.reset(); // nothing of the old document is being drawn
    if (resetHistory) this.history = createHistory(doc);
    else this.history = push(this.history, doc, label);
    this.selection = { curveId: null, keys: [] };
    this.selectedNodeId = null;
    this.emit({ doc: true, selection: true, loaded: true });
    return doc;
  }

  // --- selection ------------------------------------------------------------------------------
  copySelection() {
    const { curveId, keys, curves, ends } = this.selection;
    const out = { curveId, keys: keys.slice() };
    if (curves) out.curves = curves.slice();
    if (ends) out.ends = ends.map((e) => ({ ...e })); // the two ends chosen for Join (pathactions.js)
    return out;
  }

  select(curveId, keys = []) {
    this.selection = { curveId, keys: [...new Set(keys)].sort((a, b) => a - b) };
    // Selecting a node's curve selects the node too (the Nodes list, the timeline and the gizmo follow).
    const node = curveId ? this.nodeOfCurve(curveId) : null;
    if (node) this.selectedNodeId = node.id;
    this.emit({ selection: true });
  }

  /** Select whole curves together (one id: that curve alone, as select(id)). */
  selectCurves(ids) {
    const want = new Set(ids);
    const list = this.doc.curves.filter((c) => want.has(c.id)).map((c) => c.id); // in document order
    if (list.length < 2) { this.select(list[0] ?? null, []); return; }
    this.selection = { curveId: null, keys: [], curves: list };
    this.emit({ selection: true });
  }

  /** The curves selected: the multi-selection's, else the selected curve alone, else none. */
  selectedCurves() {
    const ids = this.selection.curves ?? [];
    if (ids.length) { const set = new Set(ids); return this.doc.curves.filter((c) => set.has(c.id)); }
    const c = this.selectedCurve();
    return c ? [c] : [];
  }

  selectedCurve() {
    const id = this.selection.curveId;
    return id ? this.doc.curves.find((c) => c.id === id) ?? null : null;
  }

  /** Drop selected keys or curves that no longer exist (after undo, delete, load). */
  fixSelection() {
    if (this.selection.curves?.length) {
      const ids = this.selectedCurves().map((c) => c.id);
      if (ids.length !== this.selection.curves.length) this.selection = ids.length > 1 ? { curveId: null, keys: [], curves: ids } : { curveId: ids[0] ?? null, keys: [] };
      return;
    }
    const c = this.selectedCurve();
    if (!c) { if (this.selection.curveId) this.selection = { curveId: null, keys: [] }; return; }
    const keys = this.selection.keys.filter((i) => i < c.keys.length);
    if (keys.length !== this.selection.keys.length) this.selection = { curveId: c.id, keys };
  }

  // --- view -----------------------------------------------------------------------------------
  /** A new canvas size; the world point at the centre of the view stays at the centre. */
  setViewport(width, height) {
    const { width: w0, height: h0 } = this.viewport, z = this.camera.zoom, zy = this.camera.zoomY ?? z;
    this.camera = { ...this.camera, x: this.camera.x + (w0 - width) / 2 / z, y: this.camera.y + (h0 - height) / 2 / zy };
    this.viewport = { width, height };
    this.emit({ camera: true });
  }
  setCamera(camera) { this.camera = camera; this.emit({ camera: true }); }
  zoomAt(factor, at = [this.viewport.width / 2, this.viewport.height / 2]) { this.setCamera(zoomAt(this.camera, factor, at)); }
  panBy(delta) { this.setCamera(panBy(this.camera, delta)); }

  /** Bounds of the given curves (default: all visible), or null if there is nothing. */
  boundsOf(curves = this.doc.curves.filter((c) => !c.hidden)) {
    const boxes = [];
    for (const c of curves) {
      if (!c.keys.length) continue;
      let b = bounds(c);
      const m = this.matrixOf(c.id);
      if (m) {
        // The box of the transformed corners holds the transformed curve.
        const pts = [[b.min[0], b.min[1]], [b.max[0], b.min[1]], [b.min[0], b.max[1]], [b.max[0], b.max[1]]].map((p) => applyAffine(m, p));
        b = { min: [Math.min(...pts.map((p) => p[0])), Math.min(...pts.map((p) => p[1]))], max: [Math.max(...pts.map((p) => p[0])), Math.max(...pts.map((p) => p[1]))] };
      }
      boxes.push(b);
    }
    return unionBox(boxes);
  }

  fitAll() {
    let box = this.boundsOf();
    // An animation is framed by its scene (the page it plays on), with whatever lies outside; a
    // drawing with nothing visible yet by its page, so that what is drawn next lands on it (as
    // Figma and Illustrator open a new file on its artboard).
    const sc = this.doc.scene;
    const page = sc?.width && sc?.height ? { min: [0, 0], max: [sc.width, sc.height] } : null;
    if (page && (sc.nodes?.length || !box)) box = box ? unionBox([box, page]) : page;
    this.setCamera(box ? fitBox(box, this.viewport.width, this.viewport.height) : createCamera(-this.viewport.width / 2, -this.viewport.height / 2, 1));
  }

  fitSelection() {
    const c = this.selectedCurve();
    if (!c) return this.fitAll();
    let box;
    if (this.selection.keys.length) {
      // A loop, not Math.min(...keys): spreading 200,000 arguments overflows the stack.
      box = { min: [Infinity, Infinity], max: [-Infinity, -Infinity] };
      const m = this.matrixOf(c.id);
      for (const i of this.selection.keys) {
        const [x, y] = m ? applyAffine(m, c.keys[i].p) : c.keys[i].p;
        box.min = [Math.min(box.min[0], x), Math.min(box.min[1], y)];
        box.max = [Math.max(box.max[0], x), Math.max(box.max[1], y)];
      }
      const pad = 50 / this.camera.zoom;
      box = { min: [box.min[0] - pad, box.min[1] - pad], max: [box.max[0] + pad, box.max[1] + pad] };
    } else box = this.boundsOf([c]);
    this.setCamera(fitBox(box, this.viewport.width, this.viewport.height));
  }

  setOption(name, value) { this.options = { ...this.options, [name]: value }; this.emit({ options: true }); }

  // --- tools and input ------------------------------------------------------------------------
  /** A tool from outside the editor (the animator's transform gizmo). */
  addTool(tool) {
    this.tools[tool.id] = tool;
    this.machines[tool.id] = createMachine(tool, this);
  }

  /**
   * Handles drawn over the scene that any tool lets a person drag (the motion path's dot-keys):
   * a machine like a tool's, whose `grabs(editor, e)` says whether a press at e is on one of its
   * handles. While one is busy it gets the pointer and the keys; it sees every move as 'hover'.
   */
  addGrabber(tool) {
    const m = createMachine(tool, this);
    this.machines[tool.id] = m; // so interrupt() ends its drag too
    this.grabbers.push(m);
  }

  /** Take a tool added with addTool away again (the select tool first if it is the one in use). */
  removeTool(id) {
    if (!this.tools[id] || Object.hasOwn(TOOLS, id)) return;
    if (this.tool === id) this.setTool('select');
    delete this.tools[id];
    delete this.machines[id];
  }

  setTool(id) {
    if (!this.tools[id] || id === this.tool) return;
    this.machines[this.tool].send('leave', {});
    this.tool = id;
    this.emit({ tool: true });
  }

  /** The active tool's state path, e.g. "select.dragging". */
  toolPath() { return `${this.tool}.${this.machines[this.tool].state}`; }

  /**
   * Space held down lends the hand tool to every press until it is released (Figma, Photoshop);
   * the page's keyboard policy says when (editor/boot/keyboard.js).
   */
  holdSpace(held) { this.panHeld = !!held; }
  get spaceHeld() { return this.panHeld; }

  /** The tool that receives pointer input: Space or the middle button borrow the hand. */
  activeMachine(e) {
    const hand = this.machines[PAN_TOOL];
    if (hand.busy) return hand;
    for (const g of this.grabbers) if (g.busy) return g;
    if (e && (e.button === 1 || (this.panHeld && e.type === 'down'))) return hand;
    if (e?.type === 'down' && e.button === 0) for (const g of this.grabbers) if (g.tool.grabs?.(this, e)) return g;
    return this.machines[this.tool];
  }

  /** Pointer input: type 'down' | 'move' | 'up' | 'cancel', e = { screen, world, button, shiftKey, altKey, ... }. */
  pointerEvent(type, e) {
    const ev = { ...e, type };
    // Tools read e.world in the space of the selected curve: its node's own coordinates.
    const id = this.selection.curveId;
    if (id && this.matrixOf(id) && e.screen) ev.world = this.localAt(id, e.screen);
    this.pointer = ev;
    const m = this.activeMachine(ev);
    m.send(type, ev);
    if (type === 'move' && !m.busy) for (const g of this.grabbers) if (g !== m) g.send('hover', ev);
  }

  /** The curve the editor's tool is in the middle of drawing (the pen's), or null. */
  drawingCurveId() { return this.machines[this.tool]?.drawingCurveId() ?? null; }

  /** Draw what the editor's tool shows over the scene (the pen's rubber band, the select box). */
  toolOverlay(ctx, dpr) { this.machines[this.tool]?.overlay(ctx, dpr); }

  /** Key input for the tools (Escape, Enter); shortcuts are handled by shortcuts.js. */
  toolKey(e) { return this.activeMachine(null).send('key', e); }

  // --- actions and events ---------------------------------------------------------------------
  defineAction(name, fn) { this.actions.set(name, fn); }
  run(name, ...args) {
    const fn = this.actions.get(name);
    if (!fn) return false;
    // An edit in the middle of a drag would be lost when the drag recomputes from its start: the
    // drag is cancelled first. Looking around (zoom, fit, toggles, help) leaves it alone.
    if (this.tx && !/^(zoom\.|fit\.|toggle\.|help$)/.test(name)) this.interrupt();
    // A command's refusal (a RangeError: over a limit, a bad value) is said, never left uncaught.
    const refused = (err) => {
      if (!(err instanceof RangeError)) throw err;
      this.notify(`That edit was not made: ${err.message.replace(/\.$/, '')}.`, 'error', { key: 'refused' });
    };
    try {
      const r = fn(...args);
      if (r && typeof r.then === 'function') r.then(null, refused);
    } catch (err) { refused(err); }
    return true;
  }

  /** A message for the person; options.key replaces an earlier message with the same key. */
  notify(text, level = 'info', options = {}) { this.emit({ message: { text, level, options } }); }

  on(fn) { this.listeners.add(fn); return () => this.listeners.delete(fn); }

  /**
   * Tell every listener. One listener's error never stops the others (the autosave listener must
   * hear every edit even when a panel fails to draw it): each error is logged, and said once in a
   * notice per distinct message; the failing listener is called again next time.
   */
  emit(what) {
    let failed = null;
    for (const fn of this.listeners) {
      try { fn(what, this); } catch (err) { (failed ??= []).push(err); }
    }
    if (what.doc && !what.external) failed = this.store.changed(what, this, failed);
    if (failed) this.listenerFailed(failed);
  }

  listenerFailed(errors) {
    this.failures ??= new Set();
    for (const err of errors) {
      const text = String(err?.message ?? err);
      if (this.failures.has(text)) continue;
      this.failures.add(text);
      console.error('A part of the studio failed to update:', err);
      // Said through the listeners too; a failure while saying it is only logged (no loop).
      if (this.reporting) continue;
      this.reporting = true;
      try {
        this.notify(`A part of the studio could not update (${text}). The status bar says whether the drawing is saved; Export JSON to keep a copy, then reload.`, 'error', { key: 'listener-failed', sticky: true });
      } finally { this.reporting = false; }
    }
  }
}
