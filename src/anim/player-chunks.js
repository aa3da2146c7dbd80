// The parts of the player that not every page needs, loaded when one does:
//   loadWebGL2() -> Promise of { createWebGL2, chooseBackend, watchLoss } (render/webgl2.js,
//     render/choose.js, player-loss.js), for a player that may draw with WebGL2;
//   loadExtras() -> Promise of { mountControls, showError, watchSight, rendererLater, mayUseGPU }
//     (player-controls.js, player-probe.js): the control bar of <spline-player controls>, its
//     error message, watching whether it is seen, and the question a player asks after its first frame, whether the GL may
//     be a GPU's;
//   loadParts() -> Promise of { readCurveTrack, curveAt, trimmedCurves, lengthTable, uAtLength,
//     readPaintTrack, withPlaces, nodePaint, paintedCurves } (doc/readshapes.js, shapes.js,
//     trims.js, splines/measure.js, doc/readpaint.js, paints.js): the parts of the format only
//     some documents have (shape keys, path tracks, trim paths, animated paint: player-parts.js needsParts), loaded before such a document is read or
//     drawn (player.js); partsReady() says whether they are. In the bundle these modules are
//     stand-ins until it is loaded.
// From the source tree these are the modules themselves. The bundle (scripts/build.js) swaps this
// module for one that loads the separate files dist/spline-player-webgl2.min.js and
// dist/spline-player-extras.min.js (and dist/spline-player-parts.min.js) from next to the player script (or takes them from a page
// that included them already, as an exported web page does), so that a page without a GPU never
// loads the WebGL2 back end and the player's own file holds what playing needs.
export const loadWebGL2 = () => Promise.all([import('./render/webgl2.js'), import('./render/choose.js'), import('./player-loss.js')])
  .then(([gl, choose, loss]) => ({ createWebGL2: gl.createWebGL2, chooseBackend: choose.chooseBackend, watchLoss: loss.watchLoss }));
export const loadExtras = () => Promise.all([import('./player-controls.js'), import('./player-probe.js')])
  .then(([controls, probe]) => ({ ...controls, ...probe }));
export const loadParts = () => Promise.all([import('../doc/readshapes.js'), import('./shapes.js'), import('./trims.js'), import('../splines/measure.js'), import('../doc/readpaint.js'), import('./paints.js')])
  .then(([read, blend, trims, measure, readPaint, paints]) => ({ ...read, ...blend, trimmedCurves: trims.trimmedCurves, lengthTable: measure.lengthTable, uAtLength: measure.uAtLength,
    readPaintTrack: readPaint.readPaintTrack, withPlaces: readPaint.withPlaces, nodePaint: paints.nodePaint, paintedCurves: paints.paintedCurves }));
/** Whether the parts are there (from the source tree they always are). */
export const partsReady = () => true;
