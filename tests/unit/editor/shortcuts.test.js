// Keyboard shortcuts as data: matchShortcut(event) by event.key first, then event.code, so that
// Ctrl+Z works on non-Latin layouts and Shift+1 works whatever Shift+1 types; and the actions they
// run (nudge, undo, redo, fit) through installEditActions.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { matchShortcut, SHORTCUTS } from '../../../src/editor/shortcuts.js';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { installAnimActions } from '../../../src/editor/animator/actions.js';
import { Animator } from '../../../src/editor/animator/animator.js';
import { worldToScreen } from '../../../src/editor/camera.js';
import { makeCurve } from '../helpers.js';

/** A keydown event like the browser's: key, code and the modifier flags. */
const key = (k, code, mods = {}) => ({ key: k, code, ctrlKey: false, metaKey: false, shiftKey: false, altKey: false, ...mods });
const actionOf = (e) => { const s = matchShortcut(e); return s && [s.action, ...(s.args ?? [])]; };

describe('matchShortcut', () => {
  const table = [
    ['Ctrl+Z', key('z', 'KeyZ', { ctrlKey: true }), ['undo']],
    ['Cmd+Z', key('z', 'KeyZ', { metaKey: true }), ['undo']],
    ['Ctrl+Shift+Z', key('Z', 'KeyZ', { ctrlKey: true, shiftKey: true }), ['redo']],
    ['Cmd+Shift+Z', key('z', 'KeyZ', { metaKey: true, shiftKey: true }), ['redo']],
    ['Ctrl+Y', key('y', 'KeyY', { ctrlKey: true }), ['redo']],
    ['Shift+1 typing "!" (code Digit1)', key('!', 'Digit1', { shiftKey: true }), ['fit.all']],
    ['Shift+2 typing "@" (code Digit2)', key('@', 'Digit2', { shiftKey: true }), ['fit.selection']],
    ['Shift+2 typing \'"\' on a UK layout', key('"', 'Digit2', { shiftKey: true }), ['fit.selection']],
    ['Russian layout: Ctrl + "я" on KeyZ', key('я', 'KeyZ', { ctrlKey: true }), ['undo']],
    ['Russian layout: Ctrl+Shift + "Я" on KeyZ', key('Я', 'KeyZ', { ctrlKey: true, shiftKey: true }), ['redo']],
    ['Russian layout: Ctrl + "н" on KeyY', key('н', 'KeyY', { ctrlKey: true }), ['redo']],
    ['Russian layout: "м" on KeyV', key('м', 'KeyV'), ['tool.select']],
    ['Greek layout: Ctrl + "ζ" on KeyZ', key('ζ', 'KeyZ', { ctrlKey: true }), ['undo']],
    ['AZERTY: Ctrl + "z" on KeyW (the key wins over the code)', key('z', 'KeyW', { ctrlKey: true }), ['undo']],
    ['QWERTZ: Ctrl + "z" on KeyY (the key wins over the code)', key('z', 'KeyY', { ctrlKey: true }), ['undo']],
    ['v', key('v', 'KeyV'), ['tool.select']],
    ['P', key('P', 'KeyP', { shiftKey: false }), ['tool.pen']],
    ['x', key('x', 'KeyX'), ['tool.delete']],
    ['h', key('h', 'KeyH'), ['tool.hand']],
    ['Delete', key('Delete', 'Delete'), ['delete']],
    ['Backspace', key('Backspace', 'Backspace'), ['delete']],
    ['ArrowLeft', key('ArrowLeft', 'ArrowLeft'), ['nudge', -1, 0]],
    ['ArrowDown', key('ArrowDown', 'ArrowDown'), ['nudge', 0, 1]],
    ['Shift+ArrowRight', key('ArrowRight', 'ArrowRight', { shiftKey: true }), ['nudge', 10, 0]],
    ['Shift+ArrowUp', key('ArrowUp', 'ArrowUp', { shiftKey: true }), ['nudge', 0, -10]],
    ['"+" typed with Shift on Equal', key('+', 'Equal', { shiftKey: true }), ['zoom.in']],
    ['"=" ', key('=', 'Equal'), ['zoom.in']],
    ['numpad +', key('+', 'NumpadAdd'), ['zoom.in']],
    ['"-"', key('-', 'Minus'), ['zoom.out']],
    ['Ctrl+0', key('0', 'Digit0', { ctrlKey: true }), ['zoom.reset']],
    ['Ctrl+O', key('o', 'KeyO', { ctrlKey: true }), ['file.import']],
    ['"?" typed with Shift', key('?', 'Slash', { shiftKey: true }), ['help']],
  ];
  for (const [name, e, expected] of table) {
    test(`${name} -> ${expected.join(' ')}`, () => assert.deepEqual(actionOf(e), expected));
  }

  const none = [
    ['plain z', key('z', 'KeyZ')],
    ['Ctrl+Alt+Z (AltGr on some layouts)', key('z', 'KeyZ', { ctrlKey: true, altKey: true })],
    ['Shift+V', key('V', 'KeyV', { shiftKey: true })],
    ['Ctrl+V (paste is the browser\'s)', key('v', 'KeyV', { ctrlKey: true })],
    ['plain 1', key('1', 'Digit1')],
    ['Shift alone', key('Shift', 'ShiftLeft', { shiftKey: true })],
    ['an event without key or code', {}],
  ];
  for (const [name, e] of none) {
    test(`${name} matches nothing`, () => assert.equal(matchShortcut(e), null));
  }

  test('no two shortcuts share a combo', () => {
    const combos = SHORTCUTS.map((s) => s.combo);
    assert.deepEqual(combos.filter((c, i) => combos.indexOf(c) !== i), []);
  });

  test('every shortcut runs an action the editor defines (file.* and help belong to the app; the animator installs its own beside the editor)', () => {
    const ed = new Editor({});
    installEditActions(ed);
    installAnimActions(ed, new Animator(ed, { clock: () => 0 }));
    for (const s of SHORTCUTS) {
      if (s.action.startsWith('file.') || s.action === 'help') continue;
      assert.ok(ed.actions.has(s.action), `${s.combo} -> ${s.action}`);
    }
  });
});

describe('shortcut actions on the editor', () => {
  const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });
  const doc = () => docOf(makeCurve('bezier', [
    { p: [100, 100], in: [80, 100], out: [120, 100], continuity: 'C1' },
    { p: [200, 100], in: [180, 90], out: [220, 110], continuity: 'C1' },
    { p: [300, 100], in: [280, 100], out: [320, 100], continuity: 'C1' },
  ]));
  function setup() {
    const ed = new Editor({ doc: doc(), width: 800, height: 600 });
    installEditActions(ed);
    const press = (e) => {
      if (ed.toolKey(e)) return;
      const s = matchShortcut(e);
      if (s) ed.run(s.action, ...(s.args ?? []));
    };
    return { ed, press };
  }

  test('ArrowRight nudges the selected keys by 1, Shift+ArrowDown by 10, each one undo entry', () => {
    const { ed, press } = setup();
    ed.select('c1', [1]);
    const before = ed.doc.curves[0];
    press(key('ArrowRight', 'ArrowRight'));
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [201, 100]);
    press(key('ArrowDown', 'ArrowDown', { shiftKey: true }));
    const k = ed.doc.curves[0].keys[1];
    assert.deepEqual(k.p, [201, 110]);
    assert.deepEqual(k.in, [181, 100], 'handles travel with the key');
    assert.deepEqual(k.out, [221, 120]);
    assert.equal(ed.doc.curves[0].keys[0], before.keys[0], 'other keys are untouched');
    assert.equal(ed.history.past.length, 2);
    assert.equal(ed.undoLabel, 'Nudge');
  });

  test('with no key selected, a nudge moves the whole selected curve', () => {
    const { ed, press } = setup();
    ed.select('c1', []);
    press(key('ArrowLeft', 'ArrowLeft', { shiftKey: true }));
    assert.deepEqual(ed.doc.curves[0].keys.map((k) => k.p), [[90, 100], [190, 100], [290, 100]]);
  });

  test('with nothing selected, a nudge changes nothing', () => {
    const { ed, press } = setup();
    const before = ed.doc;
    press(key('ArrowUp', 'ArrowUp'));
    assert.equal(ed.doc, before);
  });

  test('Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y walk the undo chain', () => {
    const { ed, press } = setup();
    ed.select('c1', [0]);
    const d0 = ed.doc;
    press(key('ArrowRight', 'ArrowRight'));
    const d1 = ed.doc;
    press(key('ArrowRight', 'ArrowRight'));
    const d2 = ed.doc;
    press(key('z', 'KeyZ', { ctrlKey: true }));
    assert.equal(ed.doc, d1);
    press(key('я', 'KeyZ', { ctrlKey: true }));
    assert.equal(ed.doc, d0);
    press(key('Z', 'KeyZ', { ctrlKey: true, shiftKey: true }));
    assert.equal(ed.doc, d1);
    press(key('y', 'KeyY', { ctrlKey: true }));
    assert.equal(ed.doc, d2);
    press(key('y', 'KeyY', { ctrlKey: true }));
    assert.equal(ed.doc, d2, 'nothing more to redo');
  });

  test('Delete removes the selected key', () => {
    const { ed, press } = setup();
    ed.select('c1', [1]);
    press(key('Delete', 'Delete'));
    assert.deepEqual(ed.doc.curves[0].keys.map((k) => k.p), [[100, 100], [300, 100]]);
  });

  test('Escape reaches the tool before the shortcut table: it ends a drag', () => {
    const { ed, press } = setup();
    ed.select('c1', []);
    const before = ed.doc;
    const ev = (w) => ({ screen: worldToScreen(ed.camera, w), world: w, button: 0 });
    ed.pointerEvent('down', ev([200, 100]));
    ed.pointerEvent('move', ev([250, 150]));
    press(key('Escape', 'Escape'));
    assert.equal(ed.doc, before);
    assert.equal(ed.toolPath(), 'select.idle');
  });

  test('Shift+1 (typing "!") fits everything', () => {
    const { ed, press } = setup();
    ed.setCamera({ x: 5000, y: 5000, zoom: 0.5 });
    press(key('!', 'Digit1', { shiftKey: true }));
    for (const k of ed.doc.curves[0].keys) {
      const [x, y] = worldToScreen(ed.camera, k.p);
      assert.ok(x >= 0 && x <= 800 && y >= 0 && y <= 600, `key ${k.p} on screen at ${[x, y]}`);
    }
  });

  test('P then V switch tools', () => {
    const { ed, press } = setup();
    press(key('p', 'KeyP'));
    assert.equal(ed.toolPath(), 'pen.idle');
    press(key('м', 'KeyV'));
    assert.equal(ed.toolPath(), 'select.idle');
  });
});
