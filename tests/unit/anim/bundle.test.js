// The player bundle (scripts/build.js, dist/): the committed files are what the sources build
// (each banner names the hash of the modules, the build script and the tools that made it), the
// minified player is under its size target (a fact measured and printed, not a timing), and the
// bundle holds the runtime a player needs and nothing of the studio.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { sourcesHash, bannerHash, FILES, GZIP_TARGET } from '../../../scripts/build.js';

const dist = (f) => readFileSync(new URL(`../../../dist/${f}`, import.meta.url), 'utf8');

test('dist/ is what the sources build: every file names the sources hash (else run npm run build)', async () => {
  const hash = await sourcesHash();
  for (const f of FILES) assert.equal(bannerHash(dist(f)), hash, `dist/${f} is stale: npm run build`);
});

test('the hash follows every bundled module and the build script, and nothing else', async () => {
  const real = (f) => readFileSync(new URL(`../../../${f}`, import.meta.url), 'utf8');
  const edited = (name) => (f) => (f === name ? `${real(f)}\n// edited` : real(f));
  const hash = await sourcesHash({ read: real });
  for (const f of ['src/anim/pose.js', 'src/doc/scene.js', 'src/anim/render/webgl2.js', 'scripts/build.js']) {
    assert.notEqual(await sourcesHash({ read: edited(f) }), hash, `an edit of ${f} makes the files stale`);
  }
  assert.equal(await sourcesHash({ read: edited('src/editor/editor.js') }), hash, 'the studio is not in the bundle');
});

test(`the minified player is under ${GZIP_TARGET / 1024} KB gzipped`, () => {
  const min = dist('spline-player.min.js'), gz = gzipSync(min, { level: 9 }).length;
  const [webgl2, extras, parts] = [FILES[2], FILES[3], FILES[4]].map((f) => gzipSync(dist(f), { level: 9 }).length);
  console.log(`# dist/spline-player.min.js: ${min.length} bytes, ${gz} gzipped (target under ${GZIP_TARGET}); loaded when needed: WebGL2 ${webgl2}, extras ${extras}, parts ${parts} gzipped`);
  assert.ok(gz < GZIP_TARGET, `${gz} bytes gzipped`);
});

test('the bundle registers <spline-player>, loads WebGL2 from its chunk, and holds no studio code', () => {
  const esm = dist('spline-player.js');
  assert.match(esm, /customElements\.define\("spline-player"/);
  assert.match(esm, /spline-player-webgl2\.min\.js/);
  assert.match(esm, /spline-player-extras\.min\.js/);
  const modules = [...esm.matchAll(/^\/\/ (src\/\S+)$/gm)].map((m) => m[1]);
  assert.ok(modules.includes('src/doc/restore.js') && modules.includes('src/anim/pose.js') && modules.includes('src/anim/render/canvas2d.js'), 'restore, pose, Canvas2D');
  for (const m of modules) assert.doesNotMatch(m, /^src\/(editor|fonts)\/|commands\.js$|history\.js$|render\/webgl2\.js$/, `${m} is not for playing`);
  assert.match(dist('spline-player.min.js'), /globalThis\.SplinePlayer=/);
  assert.match(dist(FILES[2]), /SplinePlayerWebGL2/);
  assert.match(dist(FILES[3]), /SplinePlayerExtras/);
  // Shape keys are read and drawn by the parts file; the player's own file holds stand-ins
  // (scripts/build.js), not their code.
  assert.match(dist(FILES[4]), /SplinePlayerParts/);
  assert.match(esm, /spline-player-parts\.min\.js/);
  for (const f of [esm, dist('spline-player.min.js')]) {
    assert.doesNotMatch(f, /shape key's value is its place/, 'no shape key reader in the player itself');
  }
  assert.match(dist(FILES[4]), /shape key's value is its place/);
  // So is a path's arc-length measure (splines/measure.js, whose tolerance only it uses).
  assert.match(esm, /^\/\/ src\/splines\/measure\.js$/m, 'the module is there as a stand-in');
  assert.doesNotMatch(esm, /function uAtLength/, 'no arc-length code in the player itself');

});
