// How the studio shows numbers in its fields: to a precision that means something for what the
// number is (0.01 for positions and pivots in document units (px), 0.1 for degrees, 0.001 for
// scale, 0.01 for opacity, 0.001 for a path's progress), with no trailing zeros and no -0, as
// Figma and After Effects show them. Only the text is rounded: the document keeps the full value,
// and a field committed with the text it showed writes nothing (the callers compare the text).
export const POSITION_DIGITS = 2;

/** Decimals shown for each animated channel. */
export const CHANNEL_DIGITS = Object.freeze({
  'translate.x': 2, 'translate.y': 2, rotate: 1, 'scale.x': 3, 'scale.y': 3, opacity: 2, path: 3,
  'trim.start': 3, 'trim.end': 3, 'trim.offset': 3,
  'stroke.width': 2, 'fill.opacity': 2, 'stroke.opacity': 2, 'dash.offset': 2,
});

/** The decimals of a channel's field (positions' for anything else). */
export const digitsFor = (channel) => CHANNEL_DIGITS[channel] ?? POSITION_DIGITS;

/** v to `digits` decimals, without trailing zeros or -0; '' for a number that is not finite. */
export function formatFixed(v, digits = POSITION_DIGITS) {
  if (!Number.isFinite(v)) return '';
  const r = Number(v.toFixed(digits));
  return String(r === 0 ? 0 : r);
}
