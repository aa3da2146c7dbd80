// The editor actions of the Lottie and animated-SVG exports (the Export animation menu):
//   'export.lottie': download <name>.lottie.json; 'export.svg': download <name>.animated.svg, named
// after the document by the one naming function of every export (files-plan.js exportFileName).
// After the download a message lists what the format could not hold as it is (what was baked into
// keyframes or unrolled), or says that everything was exported exactly.
import { download } from '../files.js';
import { exportLottie } from '../../anim/export/lottie.js';
import { exportAnimatedSvg } from '../../anim/export/svganim.js';
import { exportFileName } from '../files-plan.js';
import { actionsSince } from '../lifetime.js';

function report(toasts, what, file, notes) {
  if (!notes.length) { toasts.show(`Exported ${file}: every curve, transform and key exactly as ${what} holds them.`); return; }
  const list = notes.map((n) => `• ${n}`).join('\n');
  toasts.show(`Exported ${file}. ${what} cannot hold ${notes.length === 1 ? 'one thing' : `${notes.length} things`} as they are:\n${list}`, 'warn', { timeout: 20000 });
}

export function installLottieExports(editor, { toasts }) {
  const before = new Map(editor.actions);
  const run = (what, make, kind, type) => () => {
    const file = exportFileName(editor.doc, kind);
    let out;
    try { out = make(editor.doc); } catch (err) {
      toasts.show(`The ${what} export failed: ${err.message}`, 'error');
      return;
    }
    download(new Blob([out.text], { type }), file);
    report(toasts, what, file, out.notes);
  };
  editor.defineAction('export.lottie', run('Lottie', (doc) => {
    const { json, notes } = exportLottie(doc);
    return { text: JSON.stringify(json), notes };
  }, 'lottie', 'application/json'));
  editor.defineAction('export.svg', run('Animated SVG', (doc) => {
    const { svg, notes } = exportAnimatedSvg(doc);
    return { text: svg, notes };
  }, 'animated-svg', 'image/svg+xml'));
  return { dispose: actionsSince(editor, before) };
}
