// Issue 20.1: a valid chain of 10,000 nested nodes (the format allows 10,000 nodes) is walked
// without recursion everywhere the studio walks the hierarchy: the Nodes panel's tree, the
// subtree of a node (onion skin, gizmo box, the Parent menu), a parent change, and the SVG export,
// whose groups nest at most 128 levels and still put every curve where the pose does.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../src/doc/restore.js';
import { nodeTree, canParent, indentOf, MAX_INDENT } from '../../../src/editor/timeline/model.js';
import { subtreeIds, setParent } from '../../../src/doc/nodes.js';
import { writeSvg } from '../../../src/editor/svg/write.js';
import { poseAt } from '../../../src/anim/pose.js';
import { approx } from '../helpers.js';
import { deepChainJson } from './deep-chain.js';

const deepChain = (n) => restore(deepChainJson(n));

const doc = deepChain();

test('nodeTree walks a 10,000-level chain in order with its depths (recursion overflowed at ~7,560)', () => {
  const tree = nodeTree(doc);
  assert.equal(tree.length, 10_000);
  tree.forEach(({ node, depth }, i) => { assert.equal(node.id, `n${i}`); assert.equal(depth, i); });
  assert.equal(indentOf(9_999), MAX_INDENT, 'the indent stops growing');
  assert.equal(indentOf(3), 3);
});

test('subtreeIds: a node and every descendant, parents first, in one pass on the chain', () => {
  const ids = [...subtreeIds(doc, 'n9000')];
  assert.equal(ids.length, 1000);
  assert.deepEqual(ids.slice(0, 3), ['n9000', 'n9001', 'n9002']);
  assert.equal(subtreeIds(doc, 'n0').size, 10_000);
  assert.equal(subtreeIds(doc, 'nope').size, 0);
});

test('setParent and canParent on the chain: the root cannot go inside its deepest descendant', () => {
  assert.throws(() => setParent(doc, 'n0', 'n9999'), /which is inside it/);
  assert.equal(canParent(doc, 'n0', 'n9999'), false);
  assert.equal(canParent(doc, 'n9999', 'n0'), true);
  const moved = setParent(doc, 'n5000', null);
  assert.equal(moved.scene.nodes[5000].parent, null);
  assert.equal(nodeTree(moved).find((r) => r.node.id === 'n9999').depth, 4999);
});

// The groups and paths of an SVG text with the matrix and opacity each path is drawn with.
function drawnPaths(svg) {
  const stack = [{ m: [1, 0, 0, 1, 0, 0], a: 1 }], out = [];
  let deepest = 0;
  const mul = ([a1, b1, c1, d1, e1, f1], [a2, b2, c2, d2, e2, f2]) =>
    [a1 * a2 + c1 * b2, b1 * a2 + d1 * b2, a1 * c2 + c1 * d2, b1 * c2 + d1 * d2, a1 * e2 + c1 * f2 + e1, b1 * e2 + d1 * f2 + f1];
  for (const [tag] of svg.matchAll(/<\/g>|<g [^>]*>|<path [^>]*>/g)) {
    const top = stack[stack.length - 1];
    if (tag === '</g>') { stack.pop(); continue; }
    const t = /transform="matrix\(([^)]*)\)"/.exec(tag), o = /opacity="([^"]*)"/.exec(tag);
    if (tag.startsWith('<g')) {
      stack.push({ m: t ? mul(top.m, t[1].split(' ').map(Number)) : top.m, a: top.a * (o ? Number(o[1]) : 1) });
      deepest = Math.max(deepest, stack.length - 1);
    } else out.push({ id: /id="([^"]*)"/.exec(tag)[1], m: top.m, a: top.a });
  }
  assert.equal(stack.length, 1, 'every <g> is closed');
  return { paths: out, deepest };
}

test('writeSvg of the chain: at most 128 nested groups, every curve drawn with its node\'s world matrix and alpha (firstOf overflowed)', () => {
  const pose = poseAt(doc, 0);
  const svg = writeSvg(doc, { x: 0, y: 0, w: 1280, h: 720 }, pose, { metadata: false });
  const { paths, deepest } = drawnPaths(svg);
  assert.ok(deepest <= 128, `groups nest ${deepest} levels`);
  assert.equal(paths.length, 10, 'the 10 curves');
  for (const p of paths) {
    const node = doc.scene.nodes.find((k) => k.shape.curves.includes(p.id));
    approx(p.m, pose[node.id].matrix, { abs: 1e-5, rel: 0 }, `${p.id}'s matrix`); // each <g> matrix is written to 6 decimals
    approx(p.a, pose[node.id].alpha, 1e-6, `${p.id}'s alpha`); // opacities are written to 6 decimals
  }
  assert.ok(svg.length < 3_000_000, `${svg.length} characters (indentation does not grow with depth)`);
  // Without a pose the stored channels give the same picture.
  const still = drawnPaths(writeSvg(doc, { x: 0, y: 0, w: 1280, h: 720 }, null, { metadata: false }));
  still.paths.forEach((p, i) => approx(p.m, paths[i].m, { abs: 1e-5, rel: 0 }));
});

test('writeSvg of a shallow tree is as before: nested groups, a hidden node drops its subtree', () => {
  const d = restore({
    format: 'spline-studio', version: 3,
    curves: [{ id: 'a', type: 'bezier', keys: [{ p: [0, 0] }, { p: [1, 1] }] }, { id: 'b', type: 'bezier', keys: [{ p: [0, 0] }, { p: [1, 1] }] }, { id: 'c', type: 'bezier', keys: [{ p: [0, 0] }, { p: [1, 1] }] }],
    scene: { nodes: [
      { id: 'p', name: 'P', translate: [10, 0], shape: { curves: ['a'] } },
      { id: 'q', name: 'Q', parent: 'p', translate: [5, 0], shape: { curves: ['b'] } },
      { id: 'h', name: 'H', parent: 'p', hidden: true, shape: { curves: [] } },
      { id: 'r', name: 'R', parent: 'h', shape: { curves: ['c'] } },
    ] },
  });
  const svg = writeSvg(d, { x: 0, y: 0, w: 10, h: 10 }, null, { metadata: false });
  assert.match(svg, /<g data-node="p" transform="matrix\(1 0 0 1 10 0\)"><title>P<\/title><path id="a"[^]*<g data-node="q" transform="matrix\(1 0 0 1 5 0\)">/);
  assert.doesNotMatch(svg, /data-node="h"|id="c"/);
  assert.deepEqual(drawnPaths(svg).paths.map((p) => [p.id, p.m[4]]), [['a', 10], ['b', 15]]);
});

test('Lottie and animated SVG of the chain: every node a layer parented as in the chain; every group closed', async () => {
  const { exportLottie } = await import('../../../src/anim/export/lottie.js');
  const { exportAnimatedSvg } = await import('../../../src/anim/export/svganim.js');
  const lottie = exportLottie(doc);
  const json = typeof lottie === 'string' ? JSON.parse(lottie) : lottie;
  const layers = (json.layers ?? json.json?.layers);
  const byName = new Map(layers.map((l) => [l.nm, l]));
  assert.equal(layers.filter((l) => /^Level /.test(l.nm)).length, 10_000);
  for (const i of [1, 999, 5000, 9999]) assert.equal(byName.get(`Level ${i}`).parent, byName.get(`Level ${i - 1}`).ind, `Level ${i}'s parent`);
  assert.equal(byName.get('Level 0').parent, undefined);
  const out = exportAnimatedSvg(doc);
  const svg = typeof out === 'string' ? out : out.svg ?? out.text;
  assert.equal((svg.match(/<g[ >]/g) ?? []).length, (svg.match(/<\/g>/g) ?? []).length);
  assert.equal((svg.match(/<path /g) ?? []).length, 10);
});
