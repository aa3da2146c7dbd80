// Boot: the one module that knows every part and wires them. It restores the autosaved document
// (or shows the example), creates the editor, the animator and the stage, mounts the panels, the
// timeline and the graph editor, installs the actions, files, exports, keyboard, pointer and
// cursor behaviour (each a module of src/editor, src/editor/boot for the page-wide jobs), and
// exposes `window.app` for tests and scripts (editor/boot/facade.js). Every mount* and install* returns a dispose, kept
// in one lifetime: window.app.dispose() takes the whole studio down.
import { Editor } from './editor/editor.js';
import { installEditActions } from './editor/actions.js';
import { SHORTCUTS } from './editor/shortcuts.js';
import { mountToolbar } from './editor/panels/toolbar.js';
import { mountInspector } from './editor/panels/inspector.js';
import { mountCurvesPanel } from './editor/panels/curves.js';
import { mountMathPanel } from './editor/panels/math.js';
import { mountMenu } from './editor/panels/menu.js';
import { mountLayout } from './editor/panels/layout.js';
import { mountToasts, ask, showShortcuts } from './editor/panels/notices.js';
import { installFiles } from './editor/files.js';
import { mountExportDialog } from './editor/panels/exportdialog.js';
import { mountDrawTool } from './editor/panels/draw-options.js';
import { mountArrangePanel } from './editor/panels/arrange.js';
import { mountReferencePanel } from './editor/panels/reference.js';
import { installFontImport } from './editor/panels/fontimport.js';
import { mountDocName } from './editor/panels/docname.js';
import { Store } from './doc/store.js';
import { checkAnimation } from './doc/scene.js';
import { Animator } from './editor/animator/animator.js';
import { installAnimActions } from './editor/animator/actions.js';
import { installWriteOn } from './editor/animator/writeon.js';
import { frameOf } from './anim/frame.js';
import { createTrail } from './editor/animator/trail.js';
import { drawMotionComb } from './editor/animator/trailcomb.js';
import { installConstructionClip } from './editor/animator/clipaction.js';
import { installFollowPath } from './editor/animator/followpath.js';
import { createBackend } from './anim/render/index.js';
import { mountTimeline } from './editor/timeline/timeline.js';
import { mountGraph } from './editor/graph/graph.js';
import { mountNodesPanel } from './editor/timeline/nodes.js';
import { createTransformTool, drawGizmo } from './editor/tools/transform.js';
import { installVideoExports } from './editor/export/install.js';
import { installLottieExports } from './editor/export/install-lottie.js';
import { installWebPageExport } from './editor/export/install-webpage.js';
import { installFormatExports } from './editor/export/install-formats.js';
import { showStartFailure } from './editor/startfailure.js';
import { installShapeKeys } from './editor/animator/shapekeys.js';
import { installMorph } from './editor/animator/morphing.js';
import { mountShapePanel } from './editor/panels/shapes.js';
import { mountTrimPanel } from './editor/panels/trimpanel.js';
import { lifetime } from './editor/lifetime.js';
import { installAutosave } from './editor/boot/autosave.js';
import { mountStatus } from './editor/boot/status.js';
import { mountStage } from './editor/boot/stage.js';
import { installViewMemory } from './editor/boot/viewstate.js';
import { installExamples, exampleDocument } from './editor/boot/examples.js';
import { installKeyboard } from './editor/boot/keyboard.js';
import { installDragRelease } from './editor/boot/pointers.js';
import { installCursors } from './editor/boot/cursors.js';
import { createAppFacade } from './editor/boot/facade.js';

const $ = (sel) => document.querySelector(sel);

function safeStorage() {
  try { const s = window.localStorage; s.getItem('x'); return s; } catch { return null; }
}

async function boot() {
  const life = lifetime();
  const mount = (m) => { life.add(m?.dispose); return m; };
  const storage = safeStorage();
  const store = new Store();
  const editor = new Editor({ store, validate: checkAnimation });
  life.add(() => editor.dispose());
  const toasts = mount(mountToasts($('#toasts'), editor));
  const dialog = $('#dialog'), stageEl = $('#stage');

  // The autosaved document, or the example; the status line says whether work is saved.
  let status = null, stage = null;
  const saving = mount(installAutosave(editor, { storage, toasts, warningHost: stageEl, dialog, onChange: () => status?.update() }));
  editor.load(saving.initial ?? await exampleDocument(), 'Open', { resetHistory: true });

  // The animator: the playhead and playback beside the document, its gizmo tool and motion path.
  const animator = new Animator(editor);
  life.add(() => animator.dispose());
  editor.addTool(createTransformTool(animator));
  const trail = createTrail(animator); // the motion path, its dot-keys dragged with any tool
  editor.addGrabber(trail.tool);
  editor.overlays.push(trail.draw, drawMotionComb, drawGizmo); // the motion path comb: issue 16

  stage = mount(mountStage(editor, animator, {
    canvases: { host: $('#render-host'), scene: $('#scene'), keys: $('#keys'), overlay: $('#overlay'), container: stageEl },
    picker: $('#renderer'), storage, toasts, onBackend: () => status?.update(),
  }));
  const { renderer, view } = stage;
  status = mount(mountStatus($('#status'), { editor, saving, renderer: () => renderer }));

  mount(installEditActions(editor));
  mount(mountDrawTool(stageEl, editor, storage));
  mount(mountReferencePanel($('#reference-panel'), editor, { stage: stageEl }));
  mount(installAnimActions(editor, animator));
  mount(installWriteOn(editor, animator));
  mount(installFollowPath(editor, animator)); // Follow path and the Path controls' actions (issue 15)
  mount(installConstructionClip(editor, animator)); // the de Casteljau construction as a clip (issue 16)
  // Shape keys (issue 17): the canvas shows and edits curves at the playhead; Key shape, Morph to.
  const shapeKeys = mount(installShapeKeys(editor, animator));
  const morph = mount(installMorph(editor, animator));
  const layout = mount(mountLayout({ workspace: $('.workspace'), timeline: $('#timeline'), stage: stageEl, storage }));
  mount(mountToolbar(document.body, editor));
  mount(mountDocName($('.toolbar'), editor)); // the document's name, editable (issue 15.16)
  mount(mountInspector($('#inspector'), editor));
  mount(mountShapePanel($('.curve-controls'), editor, { morph }));
  mount(mountTrimPanel($('.curve-controls'), editor));
  mount(mountCurvesPanel($('#curves-panel'), editor));
  mount(mountMathPanel($('#math-panel'), editor));
  mount(mountArrangePanel($('#panel-right'), editor, { canvas: $('#overlay') }));
  mount(mountNodesPanel($('#nodes-panel'), { editor, animator, propsRoot: $('#node-inspector') }));
  mount(mountMenu($('#export-menu'), editor));
  // --- exports of the animation (issue 8): each exporter installs its editor actions here ---
  mount(installVideoExports(editor, { animator, toasts, renderer }));
  mount(installLottieExports(editor, { toasts }));
  mount(installWebPageExport(editor, { toasts }));
  mount(installFormatExports(editor, { animator, toasts, renderer })); // MP4, GIF, APNG, sprite sheet, dotLottie (issue 18)
  // --- end of exports ---
  // The graph editor lives in the timeline, which hands it its API.
  const timeline = mount(mountTimeline($('#timeline'), { editor, animator }));
  mount(mountGraph(timeline, { editor, animator }));
  // The splitter keeps the lanes' height and the graph's apart.
  life.add(timeline.onChange((c) => { if ('graph' in c) layout.splitter?.graphToggled(); }));
  // PNG export draws the scene at the playhead through the renderer's Canvas2D back end.
  const renderPng = (canvas, v, doc) => {
    const b = createBackend('canvas2d', canvas);
    b.resize(canvas.width, canvas.height, 1);
    const bg = doc.scene.background === 'none' ? null : doc.scene.background || '#ffffff';
    b.draw(frameOf(doc, editor.pose, v, { background: bg, time: animator.time }));
  };
  const files = mount(installFiles(editor, { fileInput: $('#file-input'), dropTarget: stageEl, ask: (q) => ask(dialog, q), render: renderPng, storage }));
  mount(mountExportDialog(editor, files)); // Export options: page or selection, PNG scale, transparency
  mount(installFontImport(editor, { toasts })); // Import font: text in a font file as glyph nodes (issue 9)
  editor.defineAction('help', () => showShortcuts(dialog, SHORTCUTS));
  mount(installExamples($('#examples'), { editor, animator, files, toasts, stage: stageEl }));
  editor.fitAll();
  mount(installViewMemory(editor, storage));
  saving.watch(); // autosave every committed change from here on

  mount(installKeyboard({ editor, animator, stage: stageEl, dialog }));
  mount(installDragRelease({ editor, stage: stageEl }));
  mount(installCursors({ editor, stage: stageEl, overlay: $('#overlay') }));

  status.update();
  window.app = createAppFacade({
    editor, view, animator, renderer, saving, shapeKeys, morph,
    layers: { scene: $('#scene'), overlay: $('#overlay') }, dispose: life.dispose,
  });
}

// Every module loaded (index.html's guard shows a failure when this line never runs).
document.documentElement.dataset.boot = 'started';
boot().catch((err) => showStartFailure(err, safeStorage()));
