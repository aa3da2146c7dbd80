// A dragged key or handle stays in view (issue 15, defect 10): while a drag in the graph holds
// the pointer past the plot's edge, the view pans that way, faster the further out the pointer
// is, and the dragged thing stays at the edge (its place is the pointer clamped to the plot), so
// it goes on moving in (time, value) with the view instead of leaving it. As Figma and Blender's
// node editor scroll at the edge during a drag; the rate is per second, not per frame.
//   createAutoPan({ bounds() -> { x0, y0, x1, y1 } (the plot, screen px), panBy([dx, dy]), move(screen),
//                   active() -> whether a drag still goes on (else the panning stops) })
//   -> { track(screen) -> the screen point the drag should use, stop() }
const EDGE = 2;          // px inside the plot where the clamp stops
const BASE = 120;        // px per second as soon as the pointer is out
const PER_PX = 10;       // more px per second for each px further out
const MAX = 2400;        // px per second at most

const clamp = (v, a, b) => Math.min(b, Math.max(a, v));

export function createAutoPan({ bounds, panBy, move, active = () => true, frame = (f) => requestAnimationFrame(f), cancel = (id) => cancelAnimationFrame(id) }) {
  let pointer = null, raf = 0, last = 0;

  const clamped = (p) => {
    const b = bounds();
    return [clamp(p[0], b.x0 + EDGE, b.x1 - EDGE), clamp(p[1], b.y0 + EDGE, b.y1 - EDGE)];
  };
  const speed = (d) => (d === 0 ? 0 : -Math.sign(d) * Math.min(MAX, BASE + PER_PX * Math.abs(d)));

  function step(now) {
    raf = 0;
    if (!pointer) return;
    if (!active()) { pointer = null; return; }
    const c = clamped(pointer), dx = pointer[0] - c[0], dy = pointer[1] - c[1];
    if (!dx && !dy) return;
    const dt = last ? Math.min(0.05, Math.max(0, (now - last) / 1000)) : 1 / 60;
    last = now;
    panBy([speed(dx) * dt, speed(dy) * dt]);
    move(c);
    raf = frame(step);
  }

  return {
    /** The pointer moved during a drag: the point the drag should use (inside the plot). */
    track(p) {
      pointer = p;
      const c = clamped(p);
      if ((c[0] !== p[0] || c[1] !== p[1]) && !raf) { last = 0; raf = frame(step); }
      return c;
    },
    stop() { pointer = null; if (raf) cancel(raf); raf = 0; },
    get running() { return !!raf; },
  };
}
