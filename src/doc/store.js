// One document and one undo history for every editor of it (the curve editor, the timeline, the
// graph editor). Each editor keeps its own selection and camera; they all read `store.doc` and
// change it through the store, so an undo in one is an undo in all. A drag is a transaction:
// begin() takes the snapshot, apply() inside it previews (a draft), commit() pushes one undo
// entry, cancel() drops the draft. The store is DOM-free; listeners hear every change with the
// editor that made it (`source`), so the others redraw.
import { createHistory, push, undo, redo, canUndo, canRedo, undoLabel, redoLabel } from './history.js';
import { restore } from './restore.js';

export class Store {
  constructor(doc) {
    this.history = createHistory(restore(doc ?? { format: 'spline-studio', version: 1, curves: [] }));
    this.draft = null;
    this.tx = null;
    this.listeners = new Set();
  }

  /** The document to show: the draft of a transaction in progress, else the present. */
  get doc() { return this.draft ?? this.history.present; }
  get present() { return this.history.present; }

  get canUndo() { return canUndo(this.history); }
  get canRedo() { return canRedo(this.history); }
  get undoLabel() { return undoLabel(this.history); }
  get redoLabel() { return redoLabel(this.history); }

  /** Push `doc` as one undo entry (callers validate first). */
  push(doc, label = 'edit') { this.history = push(this.history, doc, label); }
  undo() { this.history = undo(this.history); }
  redo() { this.history = redo(this.history); }
  reset(doc) { this.history = createHistory(doc); this.draft = null; this.tx = null; }

  /**
   * Tell every listener that the document (or the transaction) changed. A listener's error does
   * not stop the others: the errors are returned (added to `failed`), for the caller to report.
   */
  changed(what, source = null, failed = null) {
    for (const fn of this.listeners) {
      try { fn(what, source); } catch (err) { (failed ??= []).push(err); }
    }
    if (failed && !source) for (const err of failed) console.error(err);
    return failed;
  }
  on(fn) { this.listeners.add(fn); return () => this.listeners.delete(fn); }
}

