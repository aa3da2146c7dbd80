// Keyboard shortcuts as data. Matching uses event.key first and falls back to event.code, so
// Ctrl+Z works on non-Latin layouts and Shift+1 works whatever Shift+1 types.
export const SHORTCUTS = [
  { combo: 'V', action: 'tool.select', label: 'Select tool' },
  { combo: 'P', action: 'tool.pen', label: 'Add point tool' },
  { combo: 'X', action: 'tool.delete', label: 'Delete point tool' },
  { combo: 'F', action: 'tool.draw', label: 'Draw tool: sketch freehand, fitted to a Bezier curve' },
  { combo: 'H', action: 'tool.hand', label: 'Hand tool (or hold Space and drag, or middle-drag)' },
  { combo: 'T', action: 'tool.transform', label: 'Transform tool: move, rotate, scale the selected node' },
  { combo: 'Mod+G', action: 'node.make', label: 'Make node: the selected curves into one node' },
  { combo: 'K', action: 'anim.addKey', label: 'Add key: key the selected node\'s animated channels, and those away from their rest value, at the playhead' },
  { combo: 'Shift+K', action: 'anim.addKeyAll', label: 'Key every channel of the selected node at the playhead' },
  { combo: 'Home', action: 'anim.home', label: 'Playhead to the start' },
  { combo: '[', action: 'anim.prevKey', label: 'Playhead to the previous key' },
  { combo: ']', action: 'anim.nextKey', label: 'Playhead to the next key' },
  { combo: 'O', action: 'anim.onion', label: 'Onion skin on / off' },
  // N was free (Blender's record button has no key; After Effects keys through Alt+Shift+letter):
  // one letter, as K is for a key.
  { combo: 'N', action: 'anim.autoKey', label: 'Auto-key on / off: changes to a node make keys at the playhead' },
  { combo: 'End', action: 'anim.end', label: 'Playhead to the end' },
  { combo: 'Mod+Z', action: 'undo', label: 'Undo' },
  { combo: 'Mod+Shift+Z', action: 'redo', label: 'Redo' },
  { combo: 'Mod+Y', action: 'redo', label: 'Redo' },
  { combo: 'Delete', action: 'delete', label: 'Delete selected keys (or the selected curves)' },
  { combo: 'Backspace', action: 'delete', label: 'Delete selected keys (or the selected curves)' },
  { combo: 'Mod+Delete', action: 'path.deleteKeepShape', label: 'Delete the selected keys, keeping the shape (refit)' },
  { combo: 'Mod+Backspace', action: 'path.deleteKeepShape', label: 'Delete the selected keys, keeping the shape (refit)' },
  { combo: 'Shift+B', action: 'path.break', label: 'Break the curve at the selected key' },
  { combo: 'Shift+J', action: 'path.join', label: 'Join: both end keys of a curve close it; an end key and a Shift-clicked end key of another curve join there; two curves join at their nearest ends' },
  { combo: '<', action: 'arrange.scale', args: [100 / 1.1], label: 'Shrink the selected curves by 10% about their centre (Inkscape)' },
  { combo: '>', action: 'arrange.scale', args: [110], label: 'Grow the selected curves by 10% about their centre' },
  { combo: 'Alt+[', action: 'arrange.rotate', args: [-15], label: 'Rotate the selected curves 15° anticlockwise ([ alone: previous key)' },
  { combo: 'Alt+]', action: 'arrange.rotate', args: [15], label: 'Rotate the selected curves 15° clockwise' },
  { combo: 'Mod+D', action: 'duplicate', label: 'Duplicate the selected curves' },
  { combo: 'Mod+A', action: 'selectAll', label: 'Select all keys of the selected curve (again, or nothing selected: all curves)' },
  { combo: 'ArrowLeft', action: 'nudge', args: [-1, 0] },
  { combo: 'ArrowRight', action: 'nudge', args: [1, 0] },
  { combo: 'ArrowUp', action: 'nudge', args: [0, -1] },
  { combo: 'ArrowDown', action: 'nudge', args: [0, 1] },
  { combo: 'Shift+ArrowLeft', action: 'nudge', args: [-10, 0] },
  { combo: 'Shift+ArrowRight', action: 'nudge', args: [10, 0] },
  { combo: 'Shift+ArrowUp', action: 'nudge', args: [0, -10] },
  { combo: 'Shift+ArrowDown', action: 'nudge', args: [0, 10] },
  { combo: 'Shift+1', action: 'fit.all', label: 'Fit everything' },
  { combo: 'Shift+2', action: 'fit.selection', label: 'Fit the selection' },
  { combo: '+', action: 'zoom.in', label: 'Zoom in' },
  { combo: '=', action: 'zoom.in' },
  { combo: '-', action: 'zoom.out', label: 'Zoom out' },
  { combo: 'Mod+=', action: 'zoom.in' },
  { combo: 'Mod++', action: 'zoom.in' },
  { combo: 'Mod+-', action: 'zoom.out' },
  { combo: 'Mod+0', action: 'zoom.reset', label: 'Zoom to 100%' },
  { combo: 'Mod+O', action: 'file.import', label: 'Import a JSON or SVG file' },
  { combo: 'Mod+S', action: 'file.exportJson', label: 'Export JSON' },
  { combo: 'M', action: 'toggle.math', label: 'Show math' },
  { combo: 'G', action: 'toggle.grid', label: 'Show grid' },
  { combo: '?', action: 'help', label: 'List shortcuts' },
  // Space: a tap plays or pauses; held while dragging it pans (handled by the app, listed here).
  { combo: 'Space', action: 'anim.toggle', label: 'Play / pause (tap); hold and drag to pan' },
];

const CODE_KEYS = { Equal: '=', Minus: '-', Slash: '/', BracketLeft: '[', BracketRight: ']' };

/** The names a key event can match: from event.key, then from event.code. */
function names(e) {
  const out = [];
  if (e.key) out.push(e.key.length === 1 ? e.key.toUpperCase() : e.key);
  const code = e.code || '';
  if (/^Key[A-Z]$/.test(code)) out.push(code.slice(3));
  else if (/^Digit\d$/.test(code)) out.push(code.slice(5));
  else if (/^Numpad\d$/.test(code)) out.push(code.slice(6));
  else if (code === 'NumpadAdd') out.push('+');
  else if (code === 'NumpadSubtract') out.push('-');
  else if (CODE_KEYS[code]) out.push(CODE_KEYS[code]);
  return out;
}

function parse(combo) {
  const parts = combo.split('+');
  const key = parts.pop() || '+';
  const mods = new Set(parts);
  return { key: key.length === 1 ? key.toUpperCase() : key, mod: mods.has('Mod'), shift: mods.has('Shift'), alt: mods.has('Alt') };
}
const PARSED = SHORTCUTS.map((s) => ({ ...s, ...parse(s.combo) }));

/** The shortcut for a keyboard event, or null. Printable symbols (+, ?, =) ignore Shift. */
export function matchShortcut(e) {
  const mod = !!(e.ctrlKey || e.metaKey);
  for (const name of names(e)) {
    for (const s of PARSED) {
      if (s.key !== name || s.mod !== mod || s.alt !== !!e.altKey) continue;
      const symbol = !/^[A-Z0-9]$/.test(s.key) && s.key.length === 1;
      if (!symbol && s.shift !== !!e.shiftKey) continue;
      return s;
    }
  }
  return null;
}
