// The editor action 'export.webpage' (the Animation menu's "Export web page"): one .html file
// that plays the document offline anywhere (src/anim/export/webpage.js), named and titled after
// the document as every export is (files-plan.js exportFileName: "fish.html", else "drawing.html"). The player's files
// are the committed bundle (dist/, npm run build), fetched from where the app is served.
import { webPage, needsParts } from '../../anim/export/webpage.js';
import { download } from '../files.js';
import { exportFileName } from '../files-plan.js';
import { documentName } from '../../doc/name.js';
import { actionsSince } from '../lifetime.js';

const DIST = new URL('../../../dist/', import.meta.url);

async function text(file) {
  const res = await fetch(new URL(file, DIST));
  if (!res.ok) throw new Error(`dist/${file} could not be read (the server answered ${res.status}); run npm run build`);
  return res.text();
}

export function installWebPageExport(editor, { toasts } = {}) {
  const say = (message, level = 'info') => (toasts ? toasts.show(message, level) : editor.notify(message, level));
  const before = new Map(editor.actions);
  editor.defineAction('export.webpage', async () => {
    const doc = editor.doc; // immutable: the snapshot exported
    const file = exportFileName(doc, 'webpage');
    try {
      const files = ['spline-player.min.js', 'spline-player-extras.min.js', 'spline-player-webgl2.min.js', ...(needsParts(doc) ? ['spline-player-parts.min.js'] : [])];
      const [player, extras, webgl2, parts] = await Promise.all(files.map(text));
      const html = webPage(doc, { title: documentName(doc), player, extras, webgl2, parts });
      download(new Blob([html], { type: 'text/html' }), file);
      say(`Exported ${file}: a page that plays the animation by itself, offline (${Math.max(1, Math.round(html.length / 1024))} KB; open it in any browser).`);
    } catch (err) {
      say(`The web page could not be exported: ${err.message}. The document is unchanged.`, 'error');
    }
  });
  return { dispose: actionsSince(editor, before) };
}
