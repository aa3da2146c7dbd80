// The web page export: one self-contained .html file that plays a document offline anywhere,
// with nothing to fetch: the player (dist/spline-player.min.js), its extras (the control bar),
// its WebGL2 back end and, for a document with shape keys, its parts file
// inlined as scripts, the document inlined as the <spline-player>'s JSON child, the document's name as
// the page's title. The animation fills the window at the scene's aspect, on the scene's
// background, with the player's control bar; it autoplays (paused under reduced motion) and
// loops as the document says.
//   webPage(doc, { title, player, extras, webgl2, parts }) -> html (a string)
//     doc: a restored document; title: the page's title (the document's name); player, extras,
//     webgl2, parts: the text of dist/spline-player.min.js, dist/spline-player-extras.min.js,
//     dist/spline-player-webgl2.min.js (may be omitted: the page then draws with Canvas2D) and
//     dist/spline-player-parts.min.js (needed by, and inlined for, a document that needsParts).
// Pure: the caller reads the files (editor/export/install-webpage.js fetches them).

const escapeHtml = (s) => String(s).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);

/** Script text inlined as it is: it must not end its <script> early (nor open an HTML comment). */
function inlineScript(code, what) {
  if (/<\/script|<!--/i.test(code)) throw new Error(`${what} holds "</script" or "<!--", which cannot be inlined in a page`);
  return `<script>${code}</script>`;
}

/** Whether the player reads `doc` with its parts file (scripts/build.js): shape keys. */
import { needsParts } from '../player-parts.js';

export { needsParts };

export function webPage(doc, { title, player, extras, webgl2, parts } = {}) {
  if (typeof player !== 'string' || !player) throw new TypeError('webPage: the player script (dist/spline-player.min.js) is needed');
  if (typeof extras !== 'string' || !extras) throw new TypeError('webPage: the player\'s extras (dist/spline-player-extras.min.js) are needed');
  const withParts = needsParts(doc);
  if (withParts && (typeof parts !== 'string' || !parts)) throw new TypeError('webPage: the player\'s parts (dist/spline-player-parts.min.js) are needed for shape keys and paths');
  const { width, height, background } = doc.scene;
  const page = /^#[0-9a-f]{6}$/i.test(background) ? background : /^#[0-9a-f]{3}$/i.test(background) ? background : '#ffffff';
  // JSON in a <script> element: every "<" as \u003c, so no "</script>" or "<!--" can appear (the
  // JSON means the same: JSON.parse reads the escape back).
  const json = JSON.stringify(doc).replace(/</g, '\\u003c');
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>${escapeHtml(title || 'Animation')}</title>
<link rel="icon" href="data:,">
<meta name="generator" content="Spline Studio">
<style>
  html, body { margin: 0; height: 100%; background: ${page}; }
  body { display: grid; place-items: center; overflow: hidden; }
  spline-player { width: min(100vw, calc(100vh * ${width} / ${height})); }
</style>
${inlineScript(extras, 'the player\'s extras')}
${webgl2 ? inlineScript(webgl2, 'the WebGL2 back end') : ''}
${withParts ? inlineScript(parts, 'the player\'s parts') : ''}
${inlineScript(player, 'the player')}
</head>
<body>
<spline-player autoplay controls aria-label="${escapeHtml(title || 'Animation')}"><script type="application/json">${json}</script></spline-player>
</body>
</html>
`;
}
