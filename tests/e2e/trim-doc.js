// A document of trim paths shared by the export tests (lottie.test.js, svganim.test.js, trim.test.js).
// A document of trims (issue 17): a filled closed star trimmed each curve on its own with start,
// end and a wrapping offset animated; an open wave, a ring and a line trimmed as one path (end
// and offset animated); a node with a stored trim only.
const star = Array.from({ length: 10 }, (_, i) => { const a = (-90 + 36 * i) * Math.PI / 180, r = i % 2 ? 60 : 140; return { p: [300 + r * Math.cos(a), 300 + r * Math.sin(a)], continuity: 'C0' }; });
export const TRIMS = {
  format: 'spline-studio', version: 3,
  curves: [
    { id: 'star', name: 'Star', type: 'bezier', closed: true, keys: star, style: { stroke: '#92400e', fill: '#fbbf24', width: 6 } },
    { id: 'wave', name: 'Wave', type: 'catmull-rom', closed: false, keys: [[560, 200], [640, 120], [720, 220], [800, 120], [880, 200]].map((p) => ({ p, continuity: 'C1' })), style: { stroke: '#1d4ed8', fill: 'none', width: 8 } },
    { id: 'ring', name: 'Ring', type: 'bspline', closed: true, keys: [[600, 320], [700, 280], [820, 330], [780, 440], [640, 450]].map((p) => ({ p, continuity: 'C2' })), style: { stroke: '#047857', fill: 'none', width: 8 } },
    { id: 'bar', name: 'Bar', type: 'hermite', closed: false, keys: [{ p: [560, 560], in: [200, -80], out: [200, -80], continuity: 'C1' }, { p: [900, 560], in: [200, 80], out: [200, 80], continuity: 'C1' }], style: { stroke: '#7c3aed', fill: 'none', width: 10 } },
    { id: 'still', name: 'Still', type: 'bezier', closed: true, keys: [[1000, 200], [1200, 200], [1200, 400], [1000, 400]].map((p) => ({ p, continuity: 'C0' })), style: { stroke: '#be123c', fill: '#fecdd3', width: 6 } },
  ],
  scene: { width: 1280, height: 720, background: '#ffffff', nodes: [
    { id: 'n1', name: 'Star', shape: { curves: ['star'] } },
    { id: 'n2', name: 'Path', shape: { curves: ['wave', 'ring', 'bar'] }, trim: { mode: 'simultaneously' } },
    { id: 'n3', name: 'Stored', shape: { curves: ['still'] }, trim: { start: 0.1, end: 0.7, offset: -0.35 } },
  ] },
  animation: { duration: 2, fps: 30, loop: true, tracks: [
    { node: 'n1', channel: 'trim.start', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 0.3 }] },
    { node: 'n1', channel: 'trim.end', type: 'bezier', keys: [{ time: 0, value: 0.2 }, { time: 1.5, value: 0.9 }] },
    { node: 'n1', channel: 'trim.offset', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 1.5 }] },
    { node: 'n2', channel: 'trim.end', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 1 }] },
    { node: 'n2', channel: 'trim.offset', type: 'linear', keys: [{ time: 1, value: 0 }, { time: 2, value: 0.4 }] },
  ] },
};
