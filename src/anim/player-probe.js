// Whether this machine may have a hardware GPU, asked without blocking the page:
// rendererLater() -> Promise of the WebGL2 renderer string ('' when WebGL2 is missing, null when
// it could not be asked), once per page; mayUseGPU(renderer) -> not a software GL by its name.
//
// Creating a WebGL context costs 35-200 ms on a software GL (SwiftShader, measured here), which a
// player must not spend before its first frame nor in the middle of playback, and a page without
// a GPU should not even fetch the WebGL2 back end. So a worker with an OffscreenCanvas reads the
// renderer string, and the page draws with Canvas2D meanwhile. Only where that name is not a
// software rasteriser does the player load the back end, whose chooseBackend() then decides as
// the app's does (its timing probe included). Where no worker can ask (no OffscreenCanvas WebGL2
// in workers, a policy that refuses blob: workers), 'auto' stays on Canvas2D, which is right
// everywhere.
import { SOFTWARE } from './render/choose.js';

let asked = null;

export const mayUseGPU = (renderer) => !!renderer && !SOFTWARE.test(renderer);

// The worker, written small (it is a string: no minifier sees it). The context goes with the worker.
const SOURCE = "onmessage=()=>{let n=null;try{const g=new OffscreenCanvas(1,1).getContext('webgl2'),x=g&&g.getExtension('WEBGL_debug_renderer_info');" +
  "n=g?String(x&&g.getParameter(x.UNMASKED_RENDERER_WEBGL)||g.getParameter(g.RENDERER)||''):''}catch{}postMessage(n)}";

export function rendererLater() {
  return (asked ??= new Promise((ok) => {
    if (typeof Worker !== 'function' || typeof OffscreenCanvas !== 'function') { ok(null); return; }
    const url = URL.createObjectURL(new Blob([SOURCE], { type: 'text/javascript' }));
    let worker;
    const done = (name) => { worker?.terminate(); URL.revokeObjectURL(url); ok(name); };
    try { worker = new Worker(url); } catch { done(null); return; }
    worker.onmessage = (e) => done(typeof e.data === 'string' ? e.data : null);
    worker.onerror = (e) => { e.preventDefault(); done(null); };
    worker.postMessage(0);
  }));
}
