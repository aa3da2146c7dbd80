// window.app: the studio's functions for scripts and tests (README, "Scripting and tests:
// window.app", lists them). Documents and selections come out as copies, so a caller cannot
// change the model behind the editor's back; edits go through the editor as a person's would
// (one undo step each). The browser tests use these and the DOM rather than the Editor's fields:
// what is here is kept as the code changes, the internals are not. The `editor`, `view`,
// `animator`, `renderer`, `shapeKeys` and `morph` objects are exposed too, for what no function
// here covers (their fields are internals).

/**
 * @param {object} parts the booted studio: editor, view, animator, renderer, saving (autosave),
 *   shapeKeys, morph, layers ({ scene, overlay }: canvases), dispose (takes the studio down)
 */
export function createAppFacade({ editor, view, animator, renderer, saving, shapeKeys, morph, layers, dispose }) {
  const app = {
    ready: true,
    editor, view, animator, renderer, shapeKeys, morph,

    // --- the document
    getDocument: () => structuredClone(editor.draft ?? editor.history.present),
    getShownDocument: () => structuredClone(editor.doc),
    loadDocument: (doc) => { const d = editor.load(doc, 'Load document'); editor.fitAll(); return structuredClone(d); },
    undoLabel: () => editor.undoLabel,
    undoDepth: () => editor.history.past.length,
    inTransaction: () => editor.inTransaction,
    flushAutosave: () => saving.flush(),

    // --- selection, tools and actions
    getSelection: () => editor.copySelection(),
    select: (curveId, keys = []) => { editor.select(curveId, keys); return editor.copySelection(); },
    selectCurves: (ids) => { editor.selectCurves(ids); return editor.copySelection(); },
    selectNode: (id) => { editor.selectNode(id); return editor.selectedNodeId; },
    getSelectedNode: () => editor.selectedNodeId,
    setTool: (id) => { editor.setTool(id); return editor.tool; },
    getTool: () => editor.tool,
    toolPath: () => editor.toolPath(),
    run: (name, ...args) => editor.run(name, ...args),
    setOption: (name, value) => { editor.setOption(name, value); return { ...editor.options }; },
    getOptions: () => ({ ...editor.options }),

    // --- the view
    worldToScreen: (p) => view.worldToPage(p),
    screenToWorld: (p) => view.pageToWorld(p),
    getViewport: () => ({ width: editor.viewport.width, height: editor.viewport.height }),
    getCamera: () => ({ ...editor.camera }),
    setCamera: (camera) => { editor.setCamera({ ...editor.camera, ...camera }); return { ...editor.camera }; },
    fitAll: () => { editor.fitAll(); return { ...editor.camera }; },

    // --- time and playback
    getTime: () => animator.time,
    setTime: (seconds) => { animator.setTime(seconds); view.renderNow(); return animator.time; },
    play: () => animator.play(),
    pause: () => animator.pause(),
    isPlaying: () => animator.isPlaying(),
    getPose: () => structuredClone(editor.pose),

    // --- pixels
    rendererBackend: () => renderer.backend,
    /** RGBA of the stage as seen (the grid layer under the scene), device pixels of the canvas. */
    stagePixels: (x, y, w = 1, h = 1) => {
      view.renderNow();
      const c = document.createElement('canvas');
      c.width = w; c.height = h;
      const ctx = c.getContext('2d');
      for (const layer of [layers.scene, renderer.canvas]) ctx.drawImage(layer, x, y, w, h, 0, 0, w, h);
      return ctx.getImageData(0, 0, w, h).data;
    },
    /** RGBA of the overlay layer (handles, the math construction, the comb, the dots), device pixels. */
    overlayPixels: (x, y, w = 1, h = 1) => {
      view.renderNow();
      return layers.overlay.getContext('2d').getImageData(x, y, w, h).data;
    },

    /** Take the studio down: every panel, listener and subscription goes (the page stays as it is). */
    dispose: () => { dispose(); app.ready = false; },
  };
  return app;
}
