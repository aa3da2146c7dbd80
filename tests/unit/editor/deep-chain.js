// A valid document of n nested nodes (issue 20.1), for the unit and browser tests of deep scenes.
/** n nodes, each the child of the one before; every 1,000th holds a curve; moves and quarter turns (exact in 6 decimals). */
export function deepChainJson(n = 10_000) {
  const nodes = [], curves = [];
  for (let i = 0; i < n; i++) {
    const shape = i % 1000 === 999 || i === n - 1 ? [`c${i}`] : [];
    for (const id of shape) curves.push({ id, type: 'bezier', keys: [{ p: [0, 0] }, { p: [40, 10] }], style: { stroke: '#000000', width: 2 } });
    nodes.push({ id: `n${i}`, name: `Level ${i}`, parent: i ? `n${i - 1}` : null, translate: [i ? 0.01 : 100, 0.02], rotate: i % 250 === 0 ? 90 : 0, opacity: i % 500 === 0 ? 0.99 : 1, shape: { curves: shape } });
  }
  return ({ format: 'spline-studio', version: 3, curves, scene: { nodes }, animation: { duration: 1, fps: 30, tracks: [] } });
}

