// Which documents need the player's parts file (dist/spline-player-parts.min.js, loaded only for
// them; scripts/build.js): a shape track (shape keys: their reading and blending), a path track
// (Follow path: the arc-length measure of splines/measure.js), trim paths (a node's trim or a
// trim.* track: splines/trim.js cutting the curves by arc length), a paint track (animated
// paint: reading colour keys and mixing them in OKLab, paints.js), or a scale of 1,000 or more,
// set or keyed (render/farpath.js: drawing cut to the view, where Canvas2D would stroke and clip
// seconds of raster). Pure.
const BIG_SCALE = 1000;
const big = (v) => Math.abs(v) >= BIG_SCALE;
export const needsParts = (doc) => doc.animation.tracks.some((t) => t.channel === 'shape' || t.channel === 'path' || /^(trim|fill|stroke|dash)\./.test(t.channel) ||
    (t.channel?.startsWith('scale') && t.keys.some((k) => big(k.value)))) ||
  (doc.scene?.nodes ?? []).some((n) => n.trim || (n.scale && (big(n.scale[0]) || big(n.scale[1]))));
