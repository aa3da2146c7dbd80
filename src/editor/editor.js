// The editor's state and its one way of changing the document. No DOM: the view feeds it pointer
// and key events in canvas coordinates and redraws when it emits. Edits are commands doc -> doc
// pushed on the undo history; a drag is a transaction: begin() takes the snapshot, preview()
// shows the document recomputed from that snapshot on every move, commit() adds one undo entry,
// cancel() restores the snapshot (Esc).
import { createHistory, push, undo, redo, canUndo, canRedo, undoLabel, redoLabel } from '../doc/history.js';
import { restore } from '../doc/restore.js';
import { bounds } from '../splines/index.js';
import { createCamera, fitBox, zoomAt, panBy } from './camera.js';
import { createMachine } from './tools/machine.js';
import { selectTool } from './tools/select.js';
import { penTool } from './tools/pen.js';
import { deleteTool } from './tools/delete.js';
import { handTool } from './tools/hand.js';

export const TOOLS = { select: selectTool, pen: penTool, delete: deleteTool, hand: handTool };

/** Ids of the curves of a document that have a single key, but for the one the pen is drawing. */
const stubs = (doc, drawing) => doc.curves.filter((c) => c.keys.length < 2 && c.id !== drawing).map((c) => c.id);

export class Editor {
  constructor({ doc, width = 800, height = 600 } = {}) {
    this.history = createHistory(restore(doc ?? { format: 'spline-studio', version: 1, curves: [] }));
    this.draft = null;
    this.tx = null;
    this.selection = { curveId: null, keys: [] };
    this.camera = createCamera();
    this.viewport = { width, height };
    this.options = { grid: true, snap: false, gridSize: 10, polygons: false, math: false, newType: 'bezier' };
    this.mathT = 0.5; // the t of the "Show math" construction
    this.mathSegment = null; // the segment last clicked, which the math panel explains
    this.hover = null; // what is under the pointer (a hit), and a key to notice when it changes
    this.hoverKey = null;
    this.pointer = null;
    this.listeners = new Set();
    this.actions = new Map();
    this.machines = Object.fromEntries(Object.entries(TOOLS).map(([id, t]) => [id, createMachine(t, this)]));
    this.tool = 'select';
    this.spaceHeld = false;
  }

  // --- document -----------------------------------------------------------------------------
  get doc() { return this.draft ?? this.history.present; }

  /** Apply a new document: previewed inside a transaction, else one undo entry. */
  apply(doc, label = 'edit') {
    if (doc === this.doc) return;
    if (this.tx) { this.draft = doc; this.emit({ doc: true, preview: true }); return; }
    if (!this.valid(doc, this.history.present)) return;
    this.history = push(this.history, doc, label);
    this.fixSelection();
    this.emit({ doc: true });
  }

  /**
   * Whether an edit leaves a document restore() accepts: the changed curves are checked (not the
   * whole document, so a large drawing stays quick to edit). An edit that fails, say a handle
   * pushed past 1e9, is refused with a message and changes nothing.
   */
  valid(doc, before) {
    const old = new Set(before.curves);
    const changed = doc.curves.filter((c) => !old.has(c));
    if (!changed.length) return true;
    try {
      restore({ format: 'spline-studio', version: 1, curves: changed });
      return true;
    } catch (err) {
      this.notify(`That edit was not made: ${err.reason ?? err.message}.`, 'error');
      return false;
    }
  }

  begin(label) {
    if (this.tx) this.commit();
    this.tx = { base: this.history.present, label, selection: this.copySelection() };
    return this.tx.base;
  }

  commit() {
    const tx = this.tx;
    if (!tx) return;
    this.tx = null;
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
    this.draft = null;
    this.selection = tx.selection;
    this.emit({ doc: true, selection: true, cancelled: true });
  }

  get inTransaction() { return !!this.tx; }

  /** End whatever a tool is in the middle of (a drag, a pull): its transaction is cancelled. */
  interrupt() {
    for (const m of Object.values(this.machines)) if (m.state !== m.tool.initial) m.send('cancel', {});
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
    if (stubs(this.history.present, this.machines.pen.memory.drawingId).some(grown) && canUndo(this.history)) this.history = undo(this.history);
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
    if (stubs(this.history.present, this.machines.pen.memory.drawingId).some(fresh) && canRedo(this.history)) this.history = redo(this.history);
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
    this.machines.pen.memory.drawingId = null; // a curve of the old document is not being drawn
    if (resetHistory) this.history = createHistory(doc);
    else this.history = push(this.history, doc, label);
    this.selection = { curveId: null, keys: [] };
    this.emit({ doc: true, selection: true });
    return doc;
  }

  // --- selection ------------------------------------------------------------------------------
  copySelection() { return { curveId: this.selection.curveId, keys: this.selection.keys.slice() }; }

  select(curveId, keys = []) {
    this.selection = { curveId, keys: [...new Set(keys)].sort((a, b) => a - b) };
    this.emit({ selection: true });
  }

  selectedCurve() {
    const id = this.selection.curveId;
    return id ? this.doc.curves.find((c) => c.id === id) ?? null : null;
  }

  /** Drop selected keys or curves that no longer exist (after undo, delete, load). */
  fixSelection() {
    const c = this.selectedCurve();
    if (!c) { if (this.selection.curveId) this.selection = { curveId: null, keys: [] }; return; }
    const keys = this.selection.keys.filter((i) => i < c.keys.length);
    if (keys.length !== this.selection.keys.length) this.selection = { curveId: c.id, keys };
  }

  // --- view -----------------------------------------------------------------------------------
  /** A new canvas size; the world point at the centre of the view stays at the centre. */
  setViewport(width, height) {
    const { width: w0, height: h0 } = this.viewport, z = this.camera.zoom;
    this.camera = { ...this.camera, x: this.camera.x + (w0 - width) / 2 / z, y: this.camera.y + (h0 - height) / 2 / z };
    this.viewport = { width, height };
    this.emit({ camera: true });
  }
  setCamera(camera) { this.camera = camera; this.emit({ camera: true }); }
  zoomAt(factor, at = [this.viewport.width / 2, this.viewport.height / 2]) { this.setCamera(zoomAt(this.camera, factor, at)); }
  panBy(delta) { this.setCamera(panBy(this.camera, delta)); }

  /** Bounds of the given curves (default: all visible), or null if there is nothing. */
  boundsOf(curves = this.doc.curves.filter((c) => !c.hidden)) {
    let box = null;
    for (const c of curves) {
      if (!c.keys.length) continue;
      const b = bounds(c);
      box = box ? { min: [Math.min(box.min[0], b.min[0]), Math.min(box.min[1], b.min[1])], max: [Math.max(box.max[0], b.max[0]), Math.max(box.max[1], b.max[1])] } : b;
    }
    return box;
  }

  fitAll() {
    const box = this.boundsOf();
    this.setCamera(box ? fitBox(box, this.viewport.width, this.viewport.height) : createCamera(-this.viewport.width / 2, -this.viewport.height / 2, 1));
  }

  fitSelection() {
    const c = this.selectedCurve();
    if (!c) return this.fitAll();
    let box;
    if (this.selection.keys.length) {
      // A loop, not Math.min(...keys): spreading 200,000 arguments overflows the stack.
      box = { min: [Infinity, Infinity], max: [-Infinity, -Infinity] };
      for (const i of this.selection.keys) {
        const [x, y] = c.keys[i].p;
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
  setTool(id) {
    if (!TOOLS[id] || id === this.tool) return;
    this.machines[this.tool].send('leave', {});
    this.tool = id;
    this.emit({ tool: true });
  }

  /** The active tool's state path, e.g. "select.dragging". */
  toolPath() { return `${this.tool}.${this.machines[this.tool].state}`; }

  /** The tool that receives pointer input: Space or the middle button borrow the hand. */
  activeMachine(e) {
    const hand = this.machines.hand;
    if (hand.state !== 'idle') return hand;
    if (e && (e.button === 1 || (this.spaceHeld && e.type === 'down'))) return hand;
    return this.machines[this.tool];
  }

  /** Pointer input: type 'down' | 'move' | 'up' | 'cancel', e = { screen, world, button, shiftKey, altKey, ... }. */
  pointerEvent(type, e) {
    const ev = { ...e, type };
    this.pointer = ev;
    this.activeMachine(ev).send(type, ev);
  }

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
    fn(...args);
    return true;
  }

  /** A message for the person; options.key replaces an earlier message with the same key. */
  notify(text, level = 'info', options = {}) { this.emit({ message: { text, level, options } }); }

  on(fn) { this.listeners.add(fn); return () => this.listeners.delete(fn); }
  emit(what) { for (const fn of this.listeners) fn(what, this); }
}
