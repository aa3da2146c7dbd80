// Files: the toolbar's file actions (New, Import, the JSON / SVG / PNG exports), the file picker,
// drag-and-drop onto the canvas and the clipboard, wired to an editor. The work is done by job:
//   files-plan.js       what an export draws, its box, PNG size and file name (pure)
//   files-export.js     SVG / PNG / JSON export and the download; the remembered export choices
//   files-import.js     reading and opening files; importing SVG or path data
//   files-clipboard.js  copy, cut and paste
// Every name these modules had here is still exported from here.
import { createExporter } from './files-export.js';
import { createImporter } from './files-import.js';
import { installClipboard } from './files-clipboard.js';
import { documentName } from '../doc/name.js';
import { lifetime, actionsSince } from './lifetime.js';

export { AREAS, MAX_PNG_SIDE, EXPORT_DEFAULTS, sceneBox, curvesBox, exportPlan, pngSize, baseName, exportFileName, EXPORT_KINDS } from './files-plan.js';
export { MIME, documentToSvg, documentToCanvas, download } from './files-export.js';
export { parseImport } from './files-import.js';

export function installFiles(ed, { fileInput, dropTarget, ask, render = null, storage = null }) {
  // Exports are named after the document's own name (doc.name, files-plan.js exportFileName),
  // which opening a file or an example sets when the document has none.
  const life = lifetime(), before = new Map(ed.actions);
  const exporter = createExporter(ed, { render, storage });
  const importer = createImporter(ed, { ask });
  const { importFile } = importer;

  ed.defineAction('file.import', () => { fileInput.value = ''; fileInput.click(); });
  life.listen(fileInput, 'change', () => { const f = fileInput.files?.[0]; if (f) importFile(f); });
  ed.defineAction('file.exportJson', exporter.exportJson);
  // The SVG and PNG buttons export at once with the last choices of the options dialog.
  ed.defineAction('file.exportSvg', () => exporter.exportAs('svg', exporter.readChoices()));
  ed.defineAction('file.exportPng', () => exporter.exportAs('png', exporter.readChoices()));
  ed.defineAction('file.new', async () => {
    const hasWork = ed.doc.curves.length > 0;
    if (hasWork) {
      const choice = await ask({ title: 'Start a new document?', text: 'The current drawing will be cleared. Undo (Ctrl+Z) can still bring it back in this tab; export it first to keep a file.', buttons: [{ label: 'Cancel', value: false }, { label: 'Discard and start new', value: true, kind: 'danger' }] });
      if (!choice) return;
    }
    ed.load({ format: 'spline-studio', version: 1, curves: [] }, 'New document');
    ed.fitAll();
  });

  // Drag and drop onto the canvas.
  let depth = 0;
  life.listen(dropTarget, 'dragenter', (e) => { if (e.dataTransfer?.types.includes('Files')) { depth++; dropTarget.classList.add('dropping'); e.preventDefault(); } });
  life.listen(dropTarget, 'dragover', (e) => { if (e.dataTransfer?.types.includes('Files')) { e.preventDefault(); e.dataTransfer.dropEffect = 'copy'; } });
  life.listen(dropTarget, 'dragleave', () => { depth = Math.max(0, depth - 1); if (!depth) dropTarget.classList.remove('dropping'); });
  life.listen(dropTarget, 'drop', (e) => {
    e.preventDefault();
    depth = 0; dropTarget.classList.remove('dropping');
    const f = e.dataTransfer?.files?.[0];
    if (f) importFile(f);
  });

  life.add(installClipboard(ed, { importSvgText: importer.importSvgText }).dispose);
  life.add(actionsSince(ed, before));

  return {
    importText: importer.importText, importFile, exportAs: exporter.exportAs, readChoices: exporter.readChoices, saveChoices: exporter.saveChoices,
    /** The document's name, which exports are named after, e.g. "cat" ("drawing" when it has none). */
    get name() { return documentName(ed.doc); },
    dispose: life.dispose,
  };
}
