// The web page export (src/anim/export/webpage.js): the document comes back from the page as it
// went in (JSON.parse of the inlined text), nothing in it can end its <script> early, the title is
// the name as text, and a player script that would end its <script> is refused.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { webPage } from '../../../src/anim/export/webpage.js';
import { restore } from '../../../src/doc/restore.js';

const fish = restore(readFileSync(new URL('../../../examples/fish.json', import.meta.url), 'utf8'));
// The ball has neither shape keys nor a path: the player's own file plays it.
const ball = restore(readFileSync(new URL('../../../examples/ball.json', import.meta.url), 'utf8'));
const dist = (f) => readFileSync(new URL(`../../../dist/${f}`, import.meta.url), 'utf8');
const player = dist('spline-player.min.js'), extras = dist('spline-player-extras.min.js');

test('the inlined document reads back equal, even with "</script>" and "<!--" in its names', () => {
  const doc = restore({ ...fish, curves: fish.curves.map((c, i) => (i ? c : { ...c, name: '</script><!-- <b>' })) });
  const html = webPage(doc, { title: 'Koi </title> & "pond"', player, extras, parts: dist('spline-player-parts.min.js') });
  const json = /<script type="application\/json">([^]*?)<\/script>/.exec(html)[1];
  assert.deepEqual(JSON.parse(json), doc);
  assert.equal(html.match(/<\/script/gi).length, 4, 'only the four scripts\' own ends (the fish follows a path: the parts too)');
  assert.doesNotMatch(json, /</);
  assert.match(html, /<title>Koi &#60;\/title&#62; &#38; &#34;pond&#34;<\/title>/);
  assert.match(html, /<spline-player autoplay controls /);
  assert.match(html, /background: #0e7490/, 'the page is the scene\'s colour');
  assert.match(html, /calc\(100vh \* 1280 \/ 720\)/, 'as large as the window allows at the scene\'s aspect');
});

test('the player is inlined as it is, WebGL2 with it when given, and a script that would break the page is refused', () => {
  const html = webPage(ball, { title: 'ball', player, extras, webgl2: 'globalThis.SplinePlayerWebGL2 = {};' });
  assert.ok(html.includes(`<script>${player}</script>`));
  assert.ok(html.indexOf('SplinePlayerWebGL2 = {}') < html.indexOf(player), 'the back end first, so the player finds it');
  assert.ok(html.indexOf(extras) < html.indexOf(player), 'and the extras');
  assert.throws(() => webPage(ball, { title: 'x', extras, player: 'var s = "</script>";' }), /the player holds "<\/script" or "<!--"/);
  assert.throws(() => webPage(ball, { title: 'x', extras }), /the player script/);
  assert.throws(() => webPage(ball, { title: 'x', player }), /the player's extras/);
});

test('a document with shape keys or a path gets the parts file inlined before the player (they are read and drawn with it), others do not', () => {
  const parts = dist('spline-player-parts.min.js');
  const morph = restore(readFileSync(new URL('../../../examples/morph.json', import.meta.url), 'utf8'));
  const html = webPage(morph, { title: 'morph', player, extras, parts });
  assert.ok(html.includes(`<script>${parts}</script>`) && html.indexOf(parts) < html.indexOf(player), 'the parts, before the player');
  assert.throws(() => webPage(morph, { title: 'morph', player, extras }), /the player's parts \(dist\/spline-player-parts\.min\.js\) are needed for shape keys and paths/);
  assert.ok(webPage(fish, { title: 'fish', player, extras, parts }).includes(`<script>${parts}</script>`), 'the fish follows a path: it carries them');
  assert.throws(() => webPage(fish, { title: 'fish', player, extras }), /needed for shape keys and paths/);
  assert.ok(!webPage(ball, { title: 'ball', player, extras, parts }).includes(parts), 'a document with neither does not carry them');
});
