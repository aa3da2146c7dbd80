// A WebGL canvas losing and getting back its context, as two callbacks with the reason to say:
//   watchLoss(canvas, lost(reason), restored(reason)). The loss is prevented, so that the browser
// may restore the context. Only a WebGL2 canvas needs it: the bundle keeps it in the WebGL2 file.
export function watchLoss(canvas, lost, restored) {
  canvas.addEventListener('webglcontextlost', (e) => { e.preventDefault(); lost('WebGL context lost: Canvas2D until it is restored'); });
  canvas.addEventListener('webglcontextrestored', () => restored('WebGL context restored'));
}
