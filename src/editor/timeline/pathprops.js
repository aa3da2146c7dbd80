// The Path part of the node inspector (nodeprops.js): Follow path with Keep offset, and for a node
// on a path, Orient to path, Reverse direction, Remove path; Position to path / Path to position
// convert between position keys and a path (After Effects' spatial path). The buttons run the
// editor actions of src/editor/animator/followpath.js, so scripts and shortcuts reach the same
// commands. A status line says what the node follows, or what a pick is waiting for.
import { h } from './dom.js';
import { trackOf } from '../../doc/tracks.js';

const fmt = (v) => String(Math.round(v * 100) / 100);

function button(text, title, act) {
  const b = h('button', { type: 'button', className: 'small np-path-btn', textContent: text, title });
  b.addEventListener('click', act);
  return b;
}

function checkbox(text, title) {
  const input = h('input', { type: 'checkbox' });
  const label = h('label', { className: 'np-check', title }, input, h('span', { textContent: text }));
  return { input, label };
}

export function buildPathProps({ editor }) {
  const status = h('p', { className: 'hint np-path-status' });
  status.setAttribute('aria-live', 'polite');
  const keep = checkbox('Keep offset', 'When you pick the path: keep the node where it is now, the path moved to start at it (Blender\'s Follow Path keeps the object\'s location as an offset). Off: the node\'s pivot goes onto the curve (After Effects\' paste of a path into Position)');
  const follow = button('Follow path', 'Follow path: then click a curve on the canvas; the node travels along it at constant speed over the whole animation (Esc cancels)', () => {
    editor.run('node.followPath', { keepOffset: keep.input.checked });
    // In a small window the inspector is a drawer over the canvas: out of the way of the pick.
    if (editor.tool === 'pickCurve' && matchMedia('(max-width: 900px)').matches) el.closest('.panel')?.querySelector('[data-drawer-close]')?.click();
  });
  follow.setAttribute('aria-pressed', 'false');
  const orient = checkbox('Orient to path', 'Turn the node along the path\'s direction (added to its rotation)');
  orient.input.addEventListener('change', () => editor.run('node.orientToPath', orient.input.checked));
  const reverse = button('Reverse direction', 'Travel the path the other way, with the same timing', () => editor.run('node.reversePath'));
  const remove = button('Remove path', 'Stop following the path: the node is back on its own position (the curve stays)', () => editor.run('node.removePath'));
  const toPath = button('Position to path', 'Turn the position keys into a curve the node follows (its motion path, editable as a curve) and a Path track keyed at the same times', () => editor.run('node.positionToPath'));
  const toKeys = button('Path to position', 'Turn the path into position keys: at the path\'s keys when that keeps the motion, else at every frame', () => editor.run('node.pathToPosition'));

  const onPath = h('div', { className: 'np-path-row' }, orient.label);
  const pathEdits = h('div', { className: 'np-path-row' }, reverse, remove);
  const el = h('div', { className: 'np-path' },
    h('span', { className: 'np-label', textContent: 'Path' }),
    h('div', { className: 'np-path-body' },
      status,
      h('div', { className: 'np-path-row' }, follow, keep.label),
      onPath, pathEdits,
      h('div', { className: 'np-path-row' }, toPath, toKeys)));
  el.setAttribute('role', 'group');
  el.setAttribute('aria-label', 'Path');

  function sync(node) {
    if (!node) return;
    const doc = editor.doc, path = trackOf(doc, node.id, 'path');
    const picking = editor.tool === 'pickCurve';
    follow.setAttribute('aria-pressed', String(picking));
    follow.classList.toggle('on', picking);
    onPath.hidden = pathEdits.hidden = toKeys.hidden = !path;
    toPath.hidden = !!path;
    if (path) orient.input.checked = !!path.orient;
    const curve = path ? doc.curves.find((c) => c.id === path.curve) : null;
    let text;
    if (picking) text = `Click a curve on the canvas for "${node.name}" to follow. Esc cancels.`;
    else if (path) {
      const a = path.keys[0].time, b = path.keys[path.keys.length - 1].time;
      const off = path.offset ?? [0, 0];
      text = `Follows "${curve?.name ?? path.curve}" from ${fmt(a)} s to ${fmt(b)} s${off[0] || off[1] ? `, offset ${fmt(off[0])}, ${fmt(off[1])}` : ''}. Its Path track eases like any other.`;
    } else text = 'Follow path, then click a curve: the node travels along it over the whole animation.';
    if (status.textContent !== text) status.textContent = text;
  }

  return { el, sync };
}
