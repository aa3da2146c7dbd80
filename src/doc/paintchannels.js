// The animated paint channels (docs/format.md, "Animated paint"), names only: what restore(), the
// runtime and the studio share without pulling in a reader. A node's paint channels drive the
// paint of the node's own curves (not its child nodes'), as a shape group's Fill and Stroke do in
// After Effects: while a channel has a track, its value replaces that field of every own curve's
// style; without one each curve keeps its own.
export const COLOUR_CHANNELS = Object.freeze(['fill.color', 'stroke.color']);
export const PAINT_NUMBER_CHANNELS = Object.freeze(['stroke.width', 'fill.opacity', 'stroke.opacity', 'dash.offset']);
export const PAINT_CHANNELS = Object.freeze([...COLOUR_CHANNELS, ...PAINT_NUMBER_CHANNELS]);
/** Channel -> the style field it drives (doc/readstyle.js). */
export const PAINT_FIELD = Object.freeze({
  'fill.color': 'fill', 'stroke.color': 'stroke', 'stroke.width': 'width',
  'fill.opacity': 'fillOpacity', 'stroke.opacity': 'strokeOpacity', 'dash.offset': 'dashOffset',
});
/** How a colour track mixes its keys: OKLab (the default) or gamma-encoded sRGB (Lottie's, SVG's). */
export const COLOUR_SPACES = Object.freeze(['oklab', 'srgb']);
export const isColourChannel = (ch) => ch === 'fill.color' || ch === 'stroke.color';
