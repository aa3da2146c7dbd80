// Boot: restore the autosaved document (or show the example), create the editor and its view,
// wire the panels, shortcuts, files and autosave, and expose `window.app` for tests and scripts.
import { Editor } from './editor/editor.js';
import { createView } from './editor/view.js';
import { parseGridSize } from './editor/snap.js';
import { installEditActions } from './editor/actions.js';
import { matchShortcut, SHORTCUTS } from './editor/shortcuts.js';
import { mountToolbar } from './editor/panels/toolbar.js';
import { mountInspector } from './editor/panels/inspector.js';
import { mountCurvesPanel } from './editor/panels/curves.js';
import { mountMathPanel } from './editor/panels/math.js';
import { mountMenu } from './editor/panels/menu.js';
import { mountLayout } from './editor/panels/layout.js';
import { mountToasts, ask, showShortcuts, mountPersistentWarning } from './editor/panels/notices.js';
import { installFiles, download } from './editor/files.js';
import { mountExportDialog } from './editor/panels/exportdialog.js';
import { mountDrawTool } from './editor/panels/draw-options.js';
import { mountArrangePanel } from './editor/panels/arrange.js';
import { mountReferencePanel } from './editor/panels/reference.js';
import { installFontImport } from './editor/panels/fontimport.js';
import { showStartFailure } from './editor/startfailure.js';
import { createAutosave } from './doc/storage.js';
import { restore } from './doc/restore.js';
import { namedIfUnnamed } from './doc/name.js';
import { mountDocName } from './editor/panels/docname.js';
import { createDocument } from './doc/document.js';
import { Store } from './doc/store.js';
import { checkAnimation } from './doc/scene.js';
import { Animator } from './editor/animator/animator.js';
import { installAnimActions } from './editor/animator/actions.js';
import { frameOf } from './anim/frame.js';
import { createTrail } from './editor/animator/trail.js';
import { installFollowPath } from './editor/animator/followpath.js';
import { createOnion } from './editor/animator/onion.js';
import { createStageRenderer, createBackend } from './anim/render/index.js';
import { mountTimeline } from './editor/timeline/timeline.js';
import { mountGraph } from './editor/graph/graph.js';
import { mountNodesPanel } from './editor/timeline/nodes.js';
import { createTransformTool, drawGizmo } from './editor/tools/transform.js';
import { cameraMatrix, MAX_PAN } from './editor/camera.js';
import { installVideoExports } from './editor/export/install.js';
import { installLottieExports } from './editor/export/install-lottie.js';
import { installWebPageExport } from './editor/export/install-webpage.js';
import { installFormatExports } from './editor/export/install-formats.js';
import { installShapeKeys } from './editor/animator/shapekeys.js';
import { installMorph } from './editor/animator/morphing.js';
import { mountShapePanel } from './editor/panels/shapes.js';

const $ = (sel) => document.querySelector(sel);

async function exampleDocument() {
  try {
    const res = await fetch('examples/welcome.json');
    if (res.ok) return restore(await res.text());
  } catch { /* offline or missing: start empty */ }
  return createDocument();
}

function safeStorage() {
  try { const s = window.localStorage; s.getItem('x'); return s; } catch { return null; }
}

// The view (zoom, the world point at the canvas centre, grid, snap, grid size, polygons) survives a reload:
// kept in this browser, for any document.
const VIEW_KEY = 'spline-studio:view';
function restoreView(editor, storage) {
  if (!storage) return;
  try {
    const v = JSON.parse(storage.getItem(VIEW_KEY) ?? 'null');
    const ok = (n) => typeof n === 'number' && Number.isFinite(n);
    if (v && ok(v.cx) && ok(v.cy) && Math.abs(v.cx) <= MAX_PAN && Math.abs(v.cy) <= MAX_PAN && ok(v.zoom) && v.zoom > 0 && v.zoom <= 1000 && (v.zoomY === undefined || (ok(v.zoomY) && v.zoomY !== 0))) {
      const zy = v.zoomY ?? v.zoom, { width, height } = editor.viewport;
      const cam = { x: v.cx - width / 2 / v.zoom, y: v.cy - height / 2 / zy, zoom: v.zoom };
      if (v.zoomY !== undefined && v.zoomY !== v.zoom) cam.zoomY = v.zoomY;
      editor.setCamera(cam);
    }
    for (const name of ['grid', 'snap', 'polygons']) if (typeof v?.[name] === 'boolean' && editor.options[name] !== v[name]) editor.setOption(name, v[name]);
    if (v?.gridSize !== undefined && !parseGridSize(v.gridSize).error) editor.setOption('gridSize', v.gridSize);
  } catch { /* nothing kept, or unreadable: the fitted view */ }
  let timer = 0;
  const save = () => {
    timer = 0;
    const c = editor.camera, zy = c.zoomY ?? c.zoom, { width, height } = editor.viewport;
    const o = editor.options;
    const v = { cx: c.x + width / 2 / c.zoom, cy: c.y + height / 2 / zy, zoom: c.zoom, grid: !!o.grid, snap: !!o.snap, polygons: !!o.polygons, gridSize: o.gridSize };
    if (zy !== c.zoom) v.zoomY = zy;
    try { storage.setItem(VIEW_KEY, JSON.stringify(v)); } catch { /* full storage: the view lasts this session */ }
  };
  editor.on((what) => { if ((what.camera || what.options) && !timer) timer = setTimeout(save, 150); });
  window.addEventListener('pagehide', () => { if (timer) { clearTimeout(timer); save(); } });
}

async function boot() {
  const storage = safeStorage();
  let autosave = null, saveState = 'saved', renderer = null;
  const store = new Store();
  const editor = new Editor({ store, validate: checkAnimation });
  const toasts = mountToasts($('#toasts'), editor);
  const status = $('#status');
  const setStatus = () => {
    const cam = editor.camera;
    const state = !autosave ? 'Not saved: browser storage is unavailable' : saveState === 'saved' ? 'Saved in this browser' : saveState === 'pending' ? 'Saving…' : saveState === 'conflict' ? (autosave.unsaved ? 'Not saved: changed in another tab' : 'Saving paused: changed in another tab') : 'Not saved: export now';
    status.dataset.state = !autosave || saveState === 'error' || saveState === 'conflict' ? 'unsaved' : saveState;
    const backend = renderer ? `  ·  ${renderer.backend === 'webgl2' ? 'WebGL2' : 'Canvas2D'}` : '';
    status.textContent = `${Math.round(cam.zoom * 100)}%  ·  ${state}${backend}`;
  };

  // Autosave faults (issue 10): a persistent warning while work is not saved, a notice with a
  // download for every saved state that could not be read, a conflict offer for another tab's work.
  const saveWarning = mountPersistentWarning($('#stage'));
  const exportNow = ['Export JSON', () => editor.run('file.exportJson')];
  let tooLarge = null; // { chars, room } while the document is too large for browser storage
  let saveFault = null; // an error of the autosave listener itself, until the next save
  const showUnsaved = () => {
    if (saveState === 'error') saveWarning.show(autosave.lastError && /slot/.test(autosave.lastError.message)
      ? 'Not saved: browser storage holds only drawings this version cannot read — Export now'
      : tooLarge ? `Not saved: this drawing is too large for browser storage (${mb(tooLarge.chars)} characters, ${mb(tooLarge.room)} free) — Export now`
      : saveFault ? `Not saved: ${saveFault.message} — Export now`
      : 'Not saved: storage is full — Export now', [exportNow]);
    else if (saveState === 'conflict') saveWarning.show(`${autosave.unsaved ? 'Not saved: this' : 'This'} drawing was changed in another tab${autosave.unsaved ? '' : ' (this tab shows an older version)'}. Saving here is paused so that neither tab overwrites the other.`, [['Reload the newer version', () => adoptTheirs()], ['Keep mine', () => autosave.resolve('mine')]]);
    else saveWarning.hide();
  };
  const mb = (n) => `${(n / 1e6).toFixed(1)} M`;
  const adoptTheirs = () => {
    const doc = autosave.resolve('theirs');
    if (doc) { editor.load(doc, 'Load from other tab'); lastSaved = editor.history.present; }
    saveState = 'saved'; setStatus(); showUnsaved();
  };
  let initial = null;
  if (storage) {
    autosave = createAutosave(storage, {
      hooks: {
        onSaved: () => { saveState = 'saved'; tooLarge = null; saveFault = null; setStatus(); showUnsaved(); },
        // The persistent warning says it (a toast could be dismissed or pushed out by others).
        onError: () => { saveState = 'error'; setStatus(); showUnsaved(); },
        onConflict: () => { saveState = 'conflict'; setStatus(); showUnsaved(); },
      },
    });
    const saved = autosave.load();
    if (saved.doc) initial = saved.doc;
    // Every saved state that could not be read in full: what is true about it, and its raw text.
    saved.kept.forEach((k, i) => {
      const reason = k.error?.message ?? 'unknown error';
      const where = k.backedUp ? 'A copy of it is kept in this browser' : 'It is kept and will not be overwritten';
      const text = k.earlier
        ? (k.status === 'ok' ? 'A saved drawing kept aside in this browser earlier can be opened now: Open it, Download it, or delete it.'
          : k.status === 'partial' ? `A saved drawing is kept aside in this browser: ${reason}. Open what can be read, Download it, or delete it.`
            : `A saved drawing that could not be read (${reason}) is kept in this browser: Download it, or delete it to free its room.`)
        : k.status === 'partial'
          ? `Your saved drawing was opened, but ${reason}. The original is kept and will not be overwritten: Download it.`
          : `Your saved drawing could not be read (${reason}). ${where}: Download it.${saved.doc ? '' : ' The example is shown instead.'}`;
      const open = k.earlier && k.status !== 'bad' ? [['Open it', () => {
        try { editor.load(JSON.parse(k.raw).doc, 'Open the kept drawing'); editor.fitAll(); } catch (err) { toasts.show(`The kept drawing could not be opened: ${err.message}`, 'error'); }
      }]] : [];
      toasts.show(text, k.earlier ? 'warn' : 'error', {
        sticky: true, key: `autosave-kept-${i}`,
        actions: [
          ...open,
          ['Download it', () => download(new Blob([k.raw], { type: 'application/json' }), `spline-studio-saved-drawing${i ? `-${i + 1}` : ''}.json`)],
          // Deleting it frees its room in storage; asked first, as it cannot be undone.
          ['Delete it…', async () => {
            const yes = await ask($('#dialog'), { title: 'Delete the saved drawing?', text: `It is removed from this browser's storage for good (${mb(k.raw.length)} characters). Download it first to keep a copy.`, buttons: [{ label: 'Cancel', value: false }, { label: 'Delete it', value: true, kind: 'danger' }] });
            if (yes) { try { storage.removeItem(k.key); } catch { /* already gone */ } toasts.show('The saved drawing was deleted from this browser.', 'info'); }
          }],
        ],
      });
    });
  }
  editor.load(initial ?? await exampleDocument(), 'Open', { resetHistory: true });

  // The animator: the playhead and playback beside the document, its gizmo tool and motion path.
  const animator = new Animator(editor);
  editor.addTool(createTransformTool(animator));
  const trail = createTrail(animator); // the motion path, its dot-keys dragged with any tool
  editor.addGrabber(trail.tool);
  editor.overlays.push(trail.draw, drawGizmo);

  // The scene is drawn by the animator's renderer (WebGL2 on a hardware GPU, else Canvas2D; the
  // setting `?renderer=webgl2|canvas2d|auto` or localStorage 'spline-studio:renderer' overrides).
  const setting = new URLSearchParams(location.search).get('renderer') ?? storage?.getItem('spline-studio:renderer') ?? 'auto';
  renderer = createStageRenderer($('#render-host'), { backend: ['webgl2', 'canvas2d'].includes(setting) ? setting : 'auto' });
  const withGhosts = createOnion(animator, editor); // the onion skin's ghosts, under each node's current frame
  const sceneRenderer = {
    resize: (w, h, dpr) => renderer.resize(w, h, dpr),
    draw(doc, { dynamic }) {
      // During a drag the moving segments are drawn by the overlay; a filled curve moves whole.
      const c = dynamic?.curve;
      const skip = dynamic?.curveId ? { curveId: dynamic.curveId, segments: c && c.closed && c.style.fill !== 'none' ? null : dynamic.segments } : null;
      renderer.draw(withGhosts(frameOf(doc, editor.pose, cameraMatrix(editor.camera), { skip, time: animator.time }), doc));
    },
  };
  let view = null;
  const onFrame = () => {
    const moved = animator.tick();
    if (animator.playing) view?.keepRunning();
    return moved;
  };
  view = createView(editor, { scene: $('#scene'), keys: $('#keys'), overlay: $('#overlay'), container: $('#stage'), sceneRenderer, onFrame });
  // The renderer setting: Auto, or a back end forced; kept in this browser.
  const pick = $('#renderer');
  pick.value = ['webgl2', 'canvas2d'].includes(setting) ? setting : 'auto';
  pick.addEventListener('change', () => {
    renderer.setBackend(pick.value);
    try { storage?.setItem('spline-studio:renderer', pick.value); } catch { /* full storage: the choice lasts this session */ }
    setStatus();
    view.request(true);
    $('#stage').focus({ preventScroll: true });
  });
  renderer.on((e) => {
    view.request(true);
    setStatus();
    if (e.reason) toasts.show(`Drawing with ${e.backend === 'webgl2' ? 'WebGL2' : 'Canvas2D'}: ${e.reason}.`, 'info', { key: 'renderer' });
  });
  animator.on((what) => {
    if (what.playing && animator.playing) view.keepRunning();
    if (what.onion) view.request(true);
  });
  // The ghosts follow the selected node (only its hierarchy is ghosted).
  editor.on((what) => { if (what.selection && animator.onion.on) view.request(true); });
  installEditActions(editor);
  mountDrawTool($('#stage'), editor, storage);
  mountReferencePanel($('#reference-panel'), editor, { stage: $('#stage') });
  installAnimActions(editor, animator);
  installFollowPath(editor, animator); // Follow path and the Path controls' actions (issue 15)
  // Shape keys (issue 17): the canvas shows and edits curves at the playhead; Key shape, Morph to.
  const shapeKeys = installShapeKeys(editor, animator);
  const morph = installMorph(editor, animator);
  mountLayout({ workspace: $('.workspace'), timeline: $('#timeline'), stage: $('#stage'), storage });
  mountToolbar(document.body, editor);
  mountDocName($('.toolbar'), editor); // the document's name, editable (issue 15.16)
  mountInspector($('#inspector'), editor);
  mountShapePanel($('.curve-controls'), editor, { morph });
  mountCurvesPanel($('#curves-panel'), editor);
  mountMathPanel($('#math-panel'), editor);
  mountArrangePanel($('#panel-right'), editor, { canvas: $('#overlay') });
  mountNodesPanel($('#nodes-panel'), { editor, animator, propsRoot: $('#node-inspector') });
  mountMenu($('#export-menu'), editor);
  // --- exports of the animation (issue 8): each exporter installs its editor actions here ---
  installVideoExports(editor, { animator, toasts, renderer });
  installLottieExports(editor, { toasts });
  installWebPageExport(editor, { toasts });
  installFormatExports(editor, { animator, toasts, renderer }); // MP4, GIF, APNG, sprite sheet, dotLottie (issue 18)
  // --- end of exports ---
  mountTimeline($('#timeline'), { editor, animator });
  mountGraph($('#timeline'), { editor, animator });
  const dialog = $('#dialog');
  // PNG export draws the scene at the playhead through the renderer's Canvas2D back end.
  const renderPng = (canvas, view, doc) => {
    const b = createBackend('canvas2d', canvas);
    b.resize(canvas.width, canvas.height, 1);
    const bg = doc.scene.background === 'none' ? null : doc.scene.background || '#ffffff';
    b.draw(frameOf(doc, editor.pose, view, { background: bg, time: animator.time }));
  };
  const files = installFiles(editor, { fileInput: $('#file-input'), dropTarget: $('#stage'), ask: (q) => ask(dialog, q), render: renderPng, storage });
  mountExportDialog(editor, files); // Export options: page or selection, PNG scale, transparency
  installFontImport(editor, { toasts }); // Import font: text in a font file as glyph nodes (issue 9)
  editor.defineAction('help', () => showShortcuts(dialog, SHORTCUTS));
  // Examples open like a file: undoable, the current drawing one Ctrl+Z away.
  // The last example chosen wins: choosing another aborts the fetch of the one before, and a
  // reply that arrives after a newer choice is dropped.
  const examples = $('#examples');
  let exampleFetch = null, exampleSeq = 0;
  examples.addEventListener('change', async () => {
    const name = examples.value;
    examples.value = '';
    $('#stage').focus({ preventScroll: true });
    exampleFetch?.abort();
    const seq = ++exampleSeq, controller = exampleFetch = new AbortController();
    try {
      const res = await fetch(`examples/${name}.json`, { signal: controller.signal });
      if (!res.ok) throw new Error(`the server answered ${res.status}`);
      const text = await res.text();
      if (seq !== exampleSeq) return;
      // An example without a name of its own is named after itself, and so are its exports.
      const doc = editor.load(namedIfUnnamed(restore(text), name), `Open example "${name}"`);
      editor.fitAll();
      // An animation is shown moving: it plays at once (Space pauses).
      const moving = doc.animation.tracks.length > 0;
      if (moving) animator.play();
      toasts.show(`Example opened${moving ? ' and playing (Space pauses)' : ''}. Undo (Ctrl+Z) returns to your drawing.`);
    } catch (err) {
      if (seq !== exampleSeq) return; // a newer choice aborted this one
      toasts.show(`The example could not be opened: ${err.message}`, 'error');
    }
  });
  editor.fitAll();
  restoreView(editor, storage);

  // Autosave every committed change; flush when the page is hidden, closed or loses focus.
  // A document too large for browser storage is said to be at once, when it is opened or imported.
  const checkFits = () => {
    if (!autosave) return;
    const f = autosave.fits(editor.doc);
    tooLarge = f.ok ? null : f;
    if (!f.ok) toasts.show(`This drawing is too large to be saved in this browser (${mb(f.chars)} characters; browser storage has room for about ${mb(f.room)}). Export JSON to keep it.`, 'warn', { sticky: true, key: 'autosave-too-large', actions: [['Export JSON', () => editor.run('file.exportJson')]] });
  };
  editor.on((what) => {
    if (what.camera) setStatus();
    // The document itself (the store's), not the editor's view of it at the playhead.
    if (!autosave || !what.doc || what.preview) return;
    const doc = editor.history.present;
    if (doc === lastSaved) return;
    lastSaved = doc;
    // The status leaves "Saved" before anything that could fail: it never says so falsely.
    if (saveState !== 'error') saveState = autosave.conflict ? 'conflict' : 'pending';
    setStatus();
    try {
      if (what.loaded) checkFits();
      autosave.schedule(doc);
      setStatus(); // again: a conflict's text depends on whether this edit is now unsaved
    } catch (err) {
      saveFault = err; saveState = 'error'; setStatus(); showUnsaved();
      throw err; // Editor.emit reports it once
    }
    if (saveState === 'conflict') showUnsaved();
  });
  let lastSaved = editor.history.present;
  checkFits();
  const flush = () => autosave?.flush();
  document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });
  window.addEventListener('pagehide', flush);
  window.addEventListener('blur', flush);
  window.addEventListener('storage', (e) => { if (e.key && e.key.startsWith('spline-studio:autosave')) autosave?.externalChange(e.key); });
  window.addEventListener('beforeunload', (e) => {
    if (autosave && !autosave.flush()) { e.preventDefault(); e.returnValue = ''; }
  });
  navigator.storage?.persist?.().catch(() => {});

  // Keyboard: tools first (Esc, Enter), then the shortcut table. Typing in a field is left alone.
  // Typing in a field keeps its keys; a focused dropdown keeps plain keys (they choose options) but
  // lets Ctrl/Cmd shortcuts through, so Ctrl+Z works right after choosing a curve type.
  const typing = (t, e) => t instanceof HTMLElement && (t.isContentEditable || t.tagName === 'TEXTAREA'
    || (t.tagName === 'INPUT' && !['checkbox', 'radio', 'button', 'range', 'color'].includes(t.type))
    || (t.tagName === 'SELECT' && !(e.ctrlKey || e.metaKey)));
  window.addEventListener('keydown', (e) => {
    // A field that shows the document as it is (nothing typed since): Ctrl+Z / Ctrl+Y undo and
    // redo the document, as in Figma. The field is left first, so it shows the result.
    const t = e.target;
    if (!dialog.open && t instanceof HTMLInputElement && t.dataset.clean === 'true' && (e.ctrlKey || e.metaKey) && !e.altKey) {
      // The letter, else the key's place (Ctrl+Z on a Cyrillic or Greek layout types no z).
      let k = e.key.toLowerCase();
      if (!/^[a-z]$/.test(k) && /^Key[ZY]$/.test(e.code)) k = e.code.slice(3).toLowerCase();
      if (k === 'z' || k === 'y') {
        e.preventDefault();
        t.blur();
        editor.run(k === 'y' || e.shiftKey ? 'redo' : 'undo');
        return;
      }
    }
    if (dialog.open || typing(e.target, e)) return;
    if (e.key === ' ' || e.code === 'Space') {
      // A tap of Space plays or pauses (as in Blender and After Effects); held while dragging, it pans.
      if (e.target instanceof HTMLElement && e.target.matches('button, [role="button"], input[type="checkbox"], summary')) return;
      if (!editor.spaceHeld) { editor.spaceHeld = true; spacePanned = false; $('#stage').classList.add('panning'); }
      e.preventDefault();
      return;
    }
    // Tab / Shift+Tab with the canvas focused step through the keys of the selected curve
    // (Inkscape); past the last (or first) key, Tab leaves the canvas as usual.
    if (e.key === 'Tab' && e.target === $('#stage') && !e.ctrlKey && !e.metaKey && !e.altKey && editor.tool === 'select') {
      const c = editor.selectedCurve(), keys = editor.selection.keys;
      // With no curve selected, Tab selects the first visible one (its keys come next).
      const first = !c && !e.shiftKey ? editor.doc.curves.find((x) => !x.hidden && x.keys.length) : null;
      if (first) { e.preventDefault(); editor.select(first.id, []); return; }
      if (c && c.keys.length) {
        const step = e.shiftKey ? -1 : 1, n = c.keys.length;
        const next = keys.length ? keys[keys.length - 1] + step : (e.shiftKey ? n - 1 : 0);
        if (next >= 0 && next < n) { e.preventDefault(); editor.select(c.id, [next]); return; }
      }
    }
    // Enter on a focused control is that control's (a button presses even while a curve is drawn).
    if (e.key === 'Enter' && e.target instanceof HTMLElement && e.target !== $('#stage')
      && e.target.matches('button, [role="button"], [role="menuitem"], [role="tab"], a[href], summary, input[type="checkbox"], input[type="radio"]')) return;
    if (editor.toolKey(e)) { e.preventDefault(); return; }
    const s = matchShortcut(e);
    if (s) { e.preventDefault(); editor.run(s.action, ...(s.args ?? [])); }
  });
  let spacePanned = false;
  editor.on((what) => { if (what.camera && editor.spaceHeld) spacePanned = true; });
  window.addEventListener('keyup', (e) => {
    if (e.key === ' ' || e.code === 'Space') {
      const tap = editor.spaceHeld && !spacePanned;
      editor.spaceHeld = false; $('#stage').classList.remove('panning');
      if (tap && !dialog.open && !typing(e.target, e)) animator.toggle();
    }
  });
  window.addEventListener('blur', () => { editor.spaceHeld = false; $('#stage').classList.remove('panning'); });

  // A drag that loses the pointer without a pointerup (the window loses focus, the tab is hidden)
  // ends as a pointercancel does: cancelled, the document exactly as before the drag (committing
  // half a gesture the person did not finish would be worse; they can drag again). Every element
  // holding a capture releases it, so its own lostpointercapture handler ends its drag: the canvas
  // tools, the timeline's key lanes and the graph editor alike.
  const captured = new Map(); // pointerId -> the element holding its capture
  document.addEventListener('gotpointercapture', (e) => captured.set(e.pointerId, e.target), true);
  document.addEventListener('lostpointercapture', (e) => { if (captured.get(e.pointerId) === e.target) captured.delete(e.pointerId); }, true);
  const abandonDrags = () => {
    for (const [id, el] of [...captured]) {
      try { if (el.hasPointerCapture(id)) el.releasePointerCapture(id); } catch { /* already gone */ }
      // The release is reported to the element at once (as lostpointercapture would be).
      el.dispatchEvent(new PointerEvent('lostpointercapture', { pointerId: id, bubbles: true }));
    }
    captured.clear();
    editor.interrupt(); // a drag without a capture (none was taken) ends too
    delete $('#stage').dataset.pressing;
  };
  window.addEventListener('blur', abandonDrags);
  document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') abandonDrags(); });

  // Cursors: what is under the pointer (#stage[data-hover]) and whether a button is down
  // (#stage[data-pressing]); the stylesheet turns them into move, pen, delete, grab and grabbing.
  const stageEl = $('#stage'), overlayEl = $('#overlay');
  let hoverAt = null, hoverFrame = 0;
  const setHover = () => {
    hoverFrame = 0;
    if (!hoverAt || stageEl.dataset.pressing) return;
    const tool = editor.tool;
    let kind = '';
    if (tool === 'select' || tool === 'transform') kind = editor.hover?.kind ?? '';
    else if (tool === 'pen' || tool === 'delete') kind = editor.hitTest(hoverAt)?.kind ?? '';
    if (tool === 'transform' && !editor.hover) kind = '';
    if (kind) stageEl.dataset.hover = kind; else delete stageEl.dataset.hover;
  };
  overlayEl.addEventListener('pointermove', (e) => {
    if (e.pointerType === 'touch') return;
    const r = overlayEl.getBoundingClientRect();
    hoverAt = [e.clientX - r.left, e.clientY - r.top];
    if (!hoverFrame) hoverFrame = requestAnimationFrame(setHover);
  });
  overlayEl.addEventListener('pointerleave', () => { hoverAt = null; delete stageEl.dataset.hover; });
  overlayEl.addEventListener('pointerdown', (e) => { stageEl.dataset.pressing = e.button === 1 ? 'middle' : 'true'; });
  const released = () => { delete stageEl.dataset.pressing; };
  window.addEventListener('pointerup', released);
  window.addEventListener('pointercancel', released);
  overlayEl.addEventListener('lostpointercapture', released);

  setStatus();
  window.app = {
    ready: true,
    editor, view,
    getDocument: () => structuredClone(editor.draft ?? editor.history.present),
    /** The document as the editor shows it at the playhead (curves with shape keys at their shape there). */
    getShownDocument: () => structuredClone(editor.doc),
    shapeKeys, morph,
    loadDocument: (doc) => { const d = editor.load(doc, 'Load document'); editor.fitAll(); return structuredClone(d); },
    worldToScreen: (p) => view.worldToPage(p),
    screenToWorld: (p) => view.pageToWorld(p),
    getSelection: () => editor.copySelection(),
    toolPath: () => editor.toolPath(),
    flushAutosave: () => autosave?.flush() ?? false,
    animator, renderer,
    getTime: () => animator.time,
    setTime: (seconds) => { animator.setTime(seconds); view.renderNow(); return animator.time; },
    play: () => animator.play(),
    pause: () => animator.pause(),
    isPlaying: () => animator.isPlaying(),
    getPose: () => structuredClone(editor.pose),
    rendererBackend: () => renderer.backend,
    /** RGBA of the stage as seen (the grid layer under the scene), device pixels of the canvas. */
    stagePixels: (x, y, w = 1, h = 1) => {
      view.renderNow();
      const c = document.createElement('canvas');
      c.width = w; c.height = h;
      const ctx = c.getContext('2d');
      for (const layer of [$('#scene'), renderer.canvas]) ctx.drawImage(layer, x, y, w, h, 0, 0, w, h);
      return ctx.getImageData(0, 0, w, h).data;
    },
  };
}

// Every module loaded (index.html's guard shows a failure when this line never runs).
document.documentElement.dataset.boot = 'started';
boot().catch((err) => showStartFailure(err, safeStorage()));
