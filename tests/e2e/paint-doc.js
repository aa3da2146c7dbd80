// A document of animated paint on trimmed nodes, shared by the export tests (lottie.test.js,
// svganim.test.js): the trims document (trim-doc.js) with the star's fill colour, the one-path
// node's stroke colour (sRGB) and stroke width, and the stored trim's fill opacity animated.
import { TRIMS } from './trim-doc.js';

export const PAINTED_TRIMS = {
  ...TRIMS,
  animation: { ...TRIMS.animation, tracks: [...TRIMS.animation.tracks,
    { node: 'n1', channel: 'fill.color', type: 'linear', keys: [{ time: 0, color: '#fbbf24' }, { time: 2, color: '#2563eb' }] },
    { node: 'n2', channel: 'stroke.color', type: 'bezier', interpolation: 'srgb', keys: [{ time: 0, color: '#1d4ed8' }, { time: 2, color: '#dc2626' }] },
    { node: 'n2', channel: 'stroke.width', type: 'linear', keys: [{ time: 0, value: 4 }, { time: 2, value: 14 }] },
    { node: 'n3', channel: 'fill.opacity', type: 'linear', keys: [{ time: 0, value: 1 }, { time: 2, value: 0.2 }] },
  ] },
};
