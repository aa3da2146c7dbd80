// Which documents need the player's parts file (dist/spline-player-parts.min.js, loaded only for
// them; scripts/build.js): a shape track (shape keys: their reading and blending) or a path track
// (Follow path: the arc-length measure of splines/measure.js). Pure.
export const needsParts = (doc) => doc.animation.tracks.some((t) => t.channel === 'shape' || t.channel === 'path');
