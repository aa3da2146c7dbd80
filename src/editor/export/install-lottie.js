// The editor actions of the Lottie and animated-SVG exports (the Export animation menu):
//   'export.lottie': download <name>.lottie.json; 'export.svg': download <name>.animated.svg, named
// after the document by the one naming function of every export (files-plan.js exportFileName).
// After the download a message lists what the format could not hold as it is (what was baked into
// keyframes or unrolled), or says that everything was exported exactly.
// A long animation (more than LONG_FRAMES frames) is exported in a worker (anim/export/
// export-worker.js), with the export dialog's progress and Cancel, so the page never freezes (3,600 s
// at 240 fps froze it for 20-24 s); a file over BIG_BYTES is named with its size and saved only
// when the person says so.
import { download } from '../files.js';
import { exportLottie } from '../../anim/export/lottie.js';
import { exportAnimatedSvg } from '../../anim/export/svganim.js';
import { exportFileName } from '../files-plan.js';
import { actionsSince } from '../lifetime.js';
import { frameCount } from '../../anim/export/frames.js';
import { sharedExportDialog } from './dialog.js';

/** Frames above which the export runs in a worker; bytes above which the file is offered with its size. */
export const LONG_FRAMES = 3000, BIG_BYTES = 100 * 1048576;
const mib = (n) => `${(n / 1048576).toFixed(1)} MB`;

// The export in a worker: resolves { text, notes }, or null when cancelled; rejects with the error.
function inWorker(kind, doc, progress) {
  return new Promise((resolve, reject) => {
    const worker = new Worker(new URL('../../anim/export/export-worker.js', import.meta.url), { type: 'module' });
    const t0 = performance.now();
    const end = (fn, v) => { worker.terminate(); fn(v); };
    progress.cancelWith(() => end(resolve, null));
    worker.onmessage = ({ data }) => {
      if (data.progress) progress.update(data.progress[0], performance.now() - t0);
      else if (data.error) end(reject, new Error(data.error));
      else end(resolve, data);
    };
    worker.onerror = (e) => { e.preventDefault(); end(reject, new Error(e.message || 'the export worker failed')); };
    worker.postMessage({ kind, doc });
  });
}

function report(toasts, what, file, notes) {
  if (!notes.length) { toasts.show(`Exported ${file}: every curve, transform and key exactly as ${what} holds them.`); return; }
  const list = notes.map((n) => `• ${n}`).join('\n');
  toasts.show(`Exported ${file}. ${what} cannot hold ${notes.length === 1 ? 'one thing' : `${notes.length} things`} as they are:\n${list}`, 'warn', { timeout: 20000 });
}

export function installLottieExports(editor, { toasts }) {
  const before = new Map(editor.actions);
  let running = false;
  const run = (what, make, kind, type, workerKind) => async () => {
    if (running) return;
    const doc = editor.doc; // documents are immutable: this snapshot is what is exported
    const file = exportFileName(doc, kind);
    const frames = doc.animation ? frameCount(doc.animation) : 1;
    let out;
    running = true;
    try {
      if (frames <= LONG_FRAMES) out = make(doc);
      else {
        const ui = sharedExportDialog(document.body);
        let cancel = null;
        const bar = ui.progress({ title: `Exporting ${what}`, count: frames, unit: 'Frame', cancel: () => cancel?.() });
        const progress = { update: bar.update, cancelWith: (fn) => { cancel = fn; } };
        try { out = await inWorker(workerKind, doc, progress); } finally { bar.close(); }
        if (!out) { toasts.show('Export cancelled: no file was written.'); return; }
      }
    } catch (err) {
      toasts.show(`The ${what} export failed: ${err.message}. The document is unchanged.`, 'error');
      return;
    } finally { running = false; }
    if (out.text.length > BIG_BYTES && !(await confirmBig(file, out.text.length))) {
      toasts.show(`${file} (${mib(out.text.length)}) was not saved.`);
      return;
    }
    download(new Blob([out.text], { type }), file);
    report(toasts, what, file, out.notes);
  };

  // A huge file is named with its size first (Save / Cancel in the export dialog).
  async function confirmBig(file, bytes) {
    const ui = sharedExportDialog(document.body);
    const choice = await ui.ask({
      title: 'Save a large file?', scales: [], scale: 1,
      rows: [['File', file], ['Size', mib(bytes)]],
      notes: [{ level: 'warn', text: `${file} is ${mib(bytes)}. Players and editors may be slow to open a file this large; a shorter animation or a lower frame rate makes it smaller.` }],
      action: 'Save',
    });
    return !!choice;
  }

  editor.defineAction('export.lottie', run('Lottie', (doc) => {
    const { json, notes } = exportLottie(doc);
    return { text: JSON.stringify(json), notes };
  }, 'lottie', 'application/json', 'lottie'));
  editor.defineAction('export.svg', run('Animated SVG', (doc) => {
    const { svg, notes } = exportAnimatedSvg(doc);
    return { text: svg, notes };
  }, 'animated-svg', 'image/svg+xml', 'svg'));
  return { dispose: actionsSince(editor, before) };
}
