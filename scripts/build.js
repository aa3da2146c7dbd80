// npm run build: the player in files a page can use without building (the app itself has no build
// step; esbuild is a dev dependency). From src/anim/player-bundle.js:
//   dist/spline-player.js             an ES module, readable (import { createPlayer } from ...)
//   dist/spline-player.min.js         the same minified as one classic script (an IIFE whose
//                                     exports are the global `SplinePlayer`); it also works as
//                                     <script type="module">. Both register <spline-player>.
//   dist/spline-player-webgl2.min.js  the WebGL2 back end, loaded by either only where it will
//                                     draw (a hardware GPU, or renderer="webgl2"), from next to
//                                     the player script; a page may also include it itself first.
//   dist/spline-player-extras.min.js  the control bar, the error message, watching whether the
//                                     element is seen, the GL question (after the first frame).
//   dist/spline-player-parts.min.js   parts of the format only some documents have: shape keys, paths, trims, animated paint
//                                     (reading and blending them); loaded before such a
//                                     document is read (below).
// The files are committed. Each starts with a banner naming a hash of what made it (every
// source module bundled, this script, the versions of esbuild and terser): sourcesHash() computes
// it again from an esbuild pass without writing (a fraction of a second), and
// tests/unit/anim/bundle.test.js fails when a committed file's hash differs (edit src/, then
// npm run build).
//   buildPlayer({ write }) -> [{ file, text, bytes, gzip, modules }]
//   sourcesHash({ read }) -> the hash the files' banners must name
import { build, version as esbuildVersion } from 'esbuild';
import { minify } from 'terser';
import { gzipSync } from 'node:zlib';
import { createHash } from 'node:crypto';
import { mkdirSync, writeFileSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join, relative } from 'node:path';

const root = fileURLToPath(new URL('..', import.meta.url));
const anim = join(root, 'src/anim');
const { version } = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
export const CHUNK = 'spline-player-webgl2.min.js', EXTRAS = 'spline-player-extras.min.js', PARTS = 'spline-player-parts.min.js';
export const FILES = ['spline-player.js', 'spline-player.min.js', CHUNK, EXTRAS, PARTS];
export const GZIP_TARGET = 20 * 1024; // the minified player, gzipped (issue 18): under half of lottie_light's 46 KB

const banner = (hash) => `/*! Spline Studio player ${version} MIT, sources ${hash} */\n`;
export const bannerHash = (text) => /^\/\*! Spline Studio player \S+ MIT, sources ([0-9a-f]{16}) \*\//.exec(text)?.[1] ?? null;

// In the bundles player-chunks.js loads the chunk files instead of the source modules. `base` is
// where the player script came from: import.meta.url for the module, the <script>'s src (read
// while it runs) for the classic one, else the page (an inlined player finds the chunks inlined).
// A chunk is a classic script that sets its global (so that it can be inlined or <script>ed too);
// imported as a module it sets it all the same.
function loaderFor(base) {
  return {
    name: 'chunks',
    setup(b) {
      b.onLoad({ filter: /[\\/]src[\\/]anim[\\/]player-chunks\.js$/ }, () => ({
        loader: 'js',
        contents: `const base = ${base};
const chunk = (file, name) => (globalThis[name] ? Promise.resolve() : import(new URL(file, base).href)).then(() => {
  if (!globalThis[name]) throw new Error(file + ' did not load');
  return globalThis[name];
});
export const loadWebGL2 = () => chunk(${JSON.stringify(CHUNK)}, 'SplinePlayerWebGL2');
export const loadExtras = () => chunk(${JSON.stringify(EXTRAS)}, 'SplinePlayerExtras');
export const loadParts = () => chunk(${JSON.stringify(PARTS)}, 'SplinePlayerParts');
export const partsReady = () => !!globalThis.SplinePlayerParts;`,
      }));
      // The modules of the parts file are, in the player's own file, stand-ins that call the parts
      // file once it is loaded (globalThis.SplinePlayerParts). Before that a document that needs
      // them is refused with kind 'parts', and the player reads it again once the file is loaded
      // (player.js); a curve is drawn as it is (no document with shape tracks was read without it).
      // The parts file has its own copy of readers.js: its DocumentError becomes the player's.
      b.onResolve({ filter: /^player-parts-call$/ }, () => ({ path: 'player-parts-call', namespace: 'parts' }));
      b.onLoad({ filter: /^player-parts-call$/, namespace: 'parts' }, () => ({
        loader: 'js', resolveDir: join(root, 'src/doc'),
        contents: `import { DocumentError } from './readers.js';
export const call = (name) => (...args) => {
  const parts = globalThis.SplinePlayerParts;
  if (!parts) throw new DocumentError('needs ${PARTS}', { kind: 'parts' });
  try { return parts[name](...args); } catch (e) { throw e?.name === 'DocumentError' ? new DocumentError(e.reason, { path: e.path, kind: e.kind }) : e; }
};`,
      }));
      const stand = (contents) => () => ({ loader: 'js', contents: `import { call } from 'player-parts-call';\n${contents}` });
      b.onLoad({ filter: /[\\/]src[\\/]doc[\\/]readshapes\.js$/ }, stand("export const readCurveTrack = call('readCurveTrack'), CURVE_CHANNELS = ['shape'];"));
      // The arc-length measure of a path track (Follow path): 1.6 KB gzipped, for the documents
      // that follow a path; the player waits for the parts before it draws one (player.js).
      b.onLoad({ filter: /[\\/]src[\\/]splines[\\/]measure\.js$/ }, stand("export const lengthTable = call('lengthTable'), uAtLength = call('uAtLength');"));
      // Trim paths (the curves cut by arc length): the parts file's; a player without it draws a
      // trimmed node whole, but never does: a document with trims waits for the parts (player.js).
      b.onLoad({ filter: /[\\/]src[\\/]anim[\\/]trims\.js$/ }, () => ({
        loader: 'js',
        contents: `export const trimmedCurves = (curves, trim) => globalThis.SplinePlayerParts?.trimmedCurves(curves, trim) ?? curves;`,
      }));
      // Animated paint (reading colour keys, OKLab mixing): the parts file's, for documents with
      // paint tracks (player-parts.js); reading one without it is refused as needing the parts.
      b.onLoad({ filter: /[\\/]src[\\/]doc[\\/]readpaint\.js$/ }, stand("export const readPaintTrack = call('readPaintTrack'), withPlaces = call('withPlaces');"));
      b.onLoad({ filter: /[\\/]src[\\/]anim[\\/]paints\.js$/ }, () => ({
        loader: 'js',
        contents: 'const P = () => globalThis.SplinePlayerParts;\nexport const nodePaint = (...a) => P()?.nodePaint(...a) ?? null, paintedCurves = (c, p) => P()?.paintedCurves(c, p) ?? c;\n',
      }));
      b.onLoad({ filter: /[\\/]src[\\/]anim[\\/]shapes\.js$/ }, () => ({
        loader: 'js',
        contents: `export const curveAt = (doc, curve, time) => globalThis.SplinePlayerParts?.curveAt(doc, curve, time) ?? curve;`,
      }));
      // Drawing under extreme transforms (render/canvas2d-far.js and farpath.js, ~5 KB gzipped): in
      // the parts file, for documents with large scales (player-parts.js); until it is loaded the
      // back end draws every item as Canvas2D does.
      b.onLoad({ filter: /[\\/]src[\\/]anim[\\/]render[\\/]canvas2d-far\.js$/ }, () => ({
        loader: 'js',
        contents: 'export const farItem = (...a) => globalThis.SplinePlayerParts?.farItem(...a) ?? false;\n',
      }));
      // The reference image is an editor aid, never drawn by an export or a player: the player's
      // restore() reads a document's `reference` as no image (the studio's reads and checks it).
      // 1.5 KB of source, about 0.6 KB gzipped, that the 20 KB budget keeps for playing.
      b.onLoad({ filter: /[\\/]src[\\/]doc[\\/]readreference\.js$/ }, () => ({
        loader: 'js',
        contents: 'export const DEFAULT_REFERENCE = Object.freeze({ x: 0, y: 0, opacity: 0.5, locked: false, hidden: false });\nexport const readReference = () => undefined;\n',
      }));
    },
  };
}
const CLASSIC_BASE = "(typeof document !== 'undefined' && document.currentScript && document.currentScript.src) || (typeof location !== 'undefined' ? location.href : 'file:///')";

// Object.freeze is pure here: a frozen table the player never reads (a label list, a default) may go.
const TERSER = { ecma: 2022, compress: { passes: 2, pure_funcs: ['Object.freeze'] }, mangle: true, format: { comments: false } };
const common = { bundle: true, write: false, metafile: true, charset: 'utf8', legalComments: 'none', target: 'es2022', logLevel: 'silent' };
const terserVersion = JSON.parse(readFileSync(join(root, 'node_modules/terser/package.json'), 'utf8')).version;

const ENTRY = join(anim, 'player-bundle.js');
// The three builds (esbuild options, without the banner); the minified player goes through terser after.
const BUILDS = [
  { ...common, entryPoints: [ENTRY], format: 'esm', plugins: [loaderFor('import.meta.url')], outfile: 'dist/spline-player.js' },
  // The global is set by the entry itself (not esbuild's globalName), so that it is set when the
  // file is loaded as a module too.
  { ...common, format: 'iife', plugins: [loaderFor(CLASSIC_BASE)], outfile: 'dist/spline-player.min.js',
    stdin: { resolveDir: anim, sourcefile: 'player-global.js', loader: 'js',
      contents: "import { SplinePlayerElement } from './player-bundle.js';\nglobalThis.SplinePlayer = { SplinePlayerElement };\n" } },
  { ...common, format: 'iife', minify: true, outfile: `dist/${CHUNK}`,
    stdin: { resolveDir: anim, sourcefile: 'webgl2-chunk.js', loader: 'js',
      contents: "import { createWebGL2 } from './render/webgl2.js';\nimport { chooseBackend } from './render/choose.js';\nimport { watchLoss } from './player-loss.js';\nglobalThis.SplinePlayerWebGL2 = { createWebGL2, chooseBackend, watchLoss };\n" } },
  { ...common, format: 'iife', minify: true, outfile: `dist/${EXTRAS}`,
    stdin: { resolveDir: anim, sourcefile: 'extras-chunk.js', loader: 'js',
      contents: "import { mountControls, showError, watchSight } from './player-controls.js';\nimport { rendererLater, mayUseGPU } from './player-probe.js';\nglobalThis.SplinePlayerExtras = { mountControls, showError, watchSight, rendererLater, mayUseGPU };\n" } },
  { ...common, format: 'iife', minify: true, outfile: `dist/${PARTS}`,
    stdin: { resolveDir: anim, sourcefile: 'parts-chunk.js', loader: 'js',
      contents: "import { readCurveTrack } from '../doc/readshapes.js';\nimport { curveAt } from './shapes.js';\nimport { trimmedCurves } from './trims.js';\nimport { lengthTable, uAtLength } from '../splines/measure.js';\nimport { farItem } from './render/canvas2d-far.js';\nimport { readPaintTrack, withPlaces } from '../doc/readpaint.js';\nimport { nodePaint, paintedCurves } from './paints.js';\nglobalThis.SplinePlayerParts = { readCurveTrack, curveAt, trimmedCurves, lengthTable, uAtLength, farItem, readPaintTrack, withPlaces, nodePaint, paintedCurves };\n" } },
];

const inputsOf = (r) => Object.keys(r.metafile.inputs).filter((k) => k.startsWith('src/') && !/^src\/anim\/(player-global|webgl2-chunk|extras-chunk|parts-chunk)\.js$/.test(k));

function hashOf(results, read = (f) => readFileSync(join(root, f))) {
  const files = [...new Set(results.flatMap(inputsOf))].sort();
  const h = createHash('sha256');
  h.update(`esbuild ${esbuildVersion}\nterser ${terserVersion}\nversion ${version}\n`);
  for (const f of ['scripts/build.js', ...files]) h.update(`${f}\0${read(f)}\0`);
  return h.digest('hex').slice(0, 16);
}

/** read(path relative to the checkout) -> its text, for a test to see the hash follow a file. */
export async function sourcesHash({ read } = {}) {
  return hashOf(await Promise.all(BUILDS.map((o) => build(o))), read);
}

export async function buildPlayer({ write = false } = {}) {
  const results = await Promise.all(BUILDS.map((o) => build(o)));
  const hash = hashOf(results);
  const out = await Promise.all(results.map(async (r, i) => {
    let text = r.outputFiles[0].text;
    // esbuild bundles; terser minifies the classic script (2-3% smaller gzipped than esbuild's own).
    if (FILES[i] === 'spline-player.min.js') text = (await minify(text, TERSER)).code;
    text = banner(hash) + text;
    return { file: FILES[i], text, bytes: Buffer.byteLength(text), gzip: gzipSync(text, { level: 9 }).length, modules: inputsOf(r).length };
  }));
  if (write) {
    mkdirSync(join(root, 'dist'), { recursive: true });
    for (const f of out) writeFileSync(join(root, 'dist', f.file), f.text);
  }
  return out;
}

const kb = (n) => `${(n / 1024).toFixed(1)} KB`;

export function sizeTable(files) {
  const lines = ['| file | modules | bytes | gzipped |', '|---|---|---|---|'];
  for (const f of files) lines.push(`| dist/${f.file} | ${f.modules} | ${f.bytes.toLocaleString('en')} (${kb(f.bytes)}) | ${f.gzip.toLocaleString('en')} (${kb(f.gzip)}) |`);
  return lines.join('\n');
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const t0 = Date.now();
  const files = await buildPlayer({ write: true });
  console.log(`Built ${files.map((f) => relative(root, join(root, 'dist', f.file))).join(', ')} in ${Date.now() - t0} ms:\n`);
  console.log(sizeTable(files));
  const min = files.find((f) => f.file === 'spline-player.min.js');
  console.log(`\nThe minified player gzipped: ${min.gzip.toLocaleString("en")} bytes (target: under ${GZIP_TARGET.toLocaleString("en")}; lottie_light 5.13: 46 KB) - ${min.gzip < GZIP_TARGET ? 'met' : 'MISSED'}.`);
}

