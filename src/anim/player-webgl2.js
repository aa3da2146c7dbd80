// Where the player's WebGL2 back end comes from: loadWebGL2() -> Promise of { createWebGL2,
// chooseBackend } (render/webgl2.js, render/choose.js). From the source tree these are the
// modules themselves, fetched the first time a player may draw with WebGL2. The bundle
// (scripts/build.js) swaps this module for one that loads the separate file
// dist/spline-player-webgl2.min.js next to the player script (or takes it from a page that
// included it already, as an exported web page does), so that pages without a GPU never load it.
export const loadWebGL2 = () => Promise.all([import('./render/webgl2.js'), import('./render/choose.js')])
  .then(([gl, choose]) => ({ createWebGL2: gl.createWebGL2, chooseBackend: choose.chooseBackend }));
