// The Style section of the Curves panel: stroke colour (or none), fill colour (or none) and width
// of the selected curve. A colour drag is one transaction (the first `input` opens it, each tick
// previews, `change` commits one undo entry); a bad width is refused and the old one shown.
import { setCurveProps, curveById } from '../../../doc/commands.js';
import { h } from './dom.js';
import { splitColour } from './colour.js';
import { trackFor } from '../../../anim/index.js';

// Animated paint (docs/format.md): a node's fill.color, stroke.color and stroke.width tracks paint
// its curves over their own style; an edit here then shows only where the track is removed, so say so.
const CHANNEL_OF = { fill: ['fill.color', 'fill colour'], stroke: ['stroke.color', 'stroke colour'], width: ['stroke.width', 'stroke width'] };
function sayAnimated(ed, c, prop) {
  const node = ed.nodeOfCurve?.(c.id), [channel, word] = CHANNEL_OF[prop] ?? [];
  if (!node || !channel || !trackFor(ed.doc, node.id, channel)) return;
  ed.notify(`The ${word} of “${c.name}” is animated by its node “${node.name}”, which paints over it: change or key it in the Node section (this curve's own ${word} shows without that track).`, 'info', { key: 'paint-animated' });
}

const MAX_WIDTH = 1000;
const DEFAULT_STROKE = '#1f2937';
const DEFAULT_FILL = '#bfdbfe';

/** onPreview(id): show the previewed colour elsewhere (the list swatch); true if it did. */
export function styleSection(ed, onPreview) {
  const section = h('section', { className: 'curve-style' }, h('h2', { textContent: 'Style' }));
  const none = h('p', { className: 'hint', textContent: 'Select a curve to set its stroke, fill and width.' });
  const strokeColour = h('input', { type: 'color', className: 'colour' });
  strokeColour.setAttribute('aria-label', 'Stroke colour');
  const noStroke = h('input', { type: 'checkbox' });
  const fillColour = h('input', { type: 'color', className: 'colour' });
  fillColour.setAttribute('aria-label', 'Fill colour');
  const fillOn = h('input', { type: 'checkbox' });
  const width = h('input', { type: 'number', className: 'width', min: '0', max: String(MAX_WIDTH), step: '0.5' });
  width.setAttribute('aria-label', 'Width');
  const strokeHex = h('span', { className: 'hex' });
  const fillHex = h('span', { className: 'hex' });
  const openHint = h('p', { className: 'hint open-hint', textContent: 'An open curve is filled as if closed; its stroke stays open.' });

  const row = (label, ...rest) => h('div', { className: 'style-row' }, h('span', { className: 'label', textContent: label }), ...rest);
  const check = (input, text) => h('label', { className: 'check' }, input, text);
  const fields = h('div', { className: 'style-fields' },
    row('Stroke', strokeColour, strokeHex),
    h('div', { className: 'style-row sub' }, h('span'), check(noStroke, 'No stroke')),
    row('Fill', fillColour, fillHex),
    h('div', { className: 'style-row sub' }, h('span'), check(fillOn, 'Fill')),
    openHint,
    row('Width', width));
  section.append(none, fields);

  // Colours the person chose before switching stroke or fill off, so switching it back on
  // restores them (this session only).
  const remembered = { stroke: new Map(), fill: new Map() };
  let sig = null;

  function sync() {
    const c = ed.selectedCurve();
    const next = c ? JSON.stringify([c.id, c.closed, c.style.stroke, c.style.fill, c.style.width]) : '';
    if (next === sig) return;
    sig = next;
    none.hidden = !!c;
    fields.hidden = !c;
    if (!c) return;
    const st = splitColour(c.style.stroke), fi = splitColour(c.style.fill);
    if (st) remembered.stroke.set(c.id, c.style.stroke);
    if (fi) remembered.fill.set(c.id, c.style.fill);
    strokeColour.value = (st ?? splitColour(remembered.stroke.get(c.id) ?? DEFAULT_STROKE)).hex;
    fillColour.value = (fi ?? splitColour(remembered.fill.get(c.id) ?? DEFAULT_FILL)).hex;
    strokeHex.textContent = st ? c.style.stroke : 'none';
    fillHex.textContent = fi ? c.style.fill : 'none';
    strokeColour.classList.toggle('off', !st);
    fillColour.classList.toggle('off', !fi);
    noStroke.checked = !st;
    fillOn.checked = !!fi;
    openHint.hidden = c.closed;
    if (Number(width.value) !== c.style.width || width.value === '') width.value = String(c.style.width);
  }

  // Live colour: the first `input` opens a transaction, each tick previews, `change` commits
  // one undo entry (or nothing, if the colour ended where it started).
  function colourControl(input, hexText, prop, label) {
    let tx = null; // { id, start, handle: ed.tx } while our own transaction is open
    // The document's form of the picked colour: unchanged if the picker shows the current one
    // (so '#abc' or an alpha channel survive), else '#rrggbb' plus the alpha the colour had.
    const value = (c) => {
      const cur = splitColour(c.style[prop]);
      const hex = input.value.toLowerCase();
      if (cur && cur.hex === hex) return c.style[prop];
      const before = cur ?? splitColour(remembered[prop].get(c.id));
      return hex + (before?.alpha ?? '');
    };
    const ours = () => tx && ed.inTransaction && ed.tx === tx.handle;
    input.addEventListener('input', () => {
      const c = ed.selectedCurve();
      if (!c) return;
      if (!ours() || tx.id !== c.id) {
        ed.begin(label);
        tx = { id: c.id, start: c.style[prop], handle: ed.tx };
      }
      const v = value(c);
      if (v !== c.style[prop]) ed.apply(setCurveProps(ed.doc, c.id, { style: { [prop]: v } }));
      hexText.textContent = v;
      input.classList.remove('off');
      // Preview events re-render nothing, so the swatch is redrawn here; forgetting our own
      // signature makes the next real change (commit or cancel) sync the fields again.
      if (onPreview(c.id)) sig = null;
    });
    input.addEventListener('change', () => {
      if (ours()) {
        const c = curveById(ed.doc, tx.id);
        const unchanged = !c || c.style[prop] === tx.start;
        tx = null;
        if (unchanged) ed.cancel(); else ed.commit();
        if (c) sayAnimated(ed, c, prop);
        return;
      }
      tx = null;
      const c = ed.selectedCurve();
      if (!c) return;
      const v = value(c);
      if (v !== c.style[prop]) ed.apply(setCurveProps(ed.doc, c.id, { style: { [prop]: v } }), label);
      sayAnimated(ed, c, prop);
    });
  }
  colourControl(strokeColour, strokeHex, 'stroke', 'Change stroke');
  colourControl(fillColour, fillHex, 'fill', 'Change fill');

  noStroke.addEventListener('change', () => {
    const c = ed.selectedCurve();
    if (!c) return;
    const v = noStroke.checked ? 'none' : remembered.stroke.get(c.id) ?? strokeColour.value;
    if (v !== c.style.stroke) ed.apply(setCurveProps(ed.doc, c.id, { style: { stroke: v } }), noStroke.checked ? 'Remove stroke' : 'Add stroke');
  });
  fillOn.addEventListener('change', () => {
    const c = ed.selectedCurve();
    if (!c) return;
    const v = fillOn.checked ? remembered.fill.get(c.id) ?? fillColour.value : 'none';
    if (v !== c.style.fill) ed.apply(setCurveProps(ed.doc, c.id, { style: { fill: v } }), fillOn.checked ? 'Fill curve' : 'Remove fill');
  });
  width.addEventListener('change', () => {
    const c = ed.selectedCurve();
    if (!c) return;
    const v = Number(width.value);
    if (width.value.trim() === '' || !Number.isFinite(v) || v < 0 || v > MAX_WIDTH) {
      width.value = String(c.style.width);
      width.setAttribute('aria-invalid', 'true');
      setTimeout(() => width.removeAttribute('aria-invalid'), 1200);
      return;
    }
    const w = v === 0 ? 0 : v; // no -0 in documents
    if (w !== c.style.width) ed.apply(setCurveProps(ed.doc, c.id, { style: { width: w } }), 'Change width');
    sayAnimated(ed, c, 'width');
  });

  return { section, sync };
}
