// A module worker that runs the Lottie or animated-SVG export off the page's thread, for long
// animations (issue 20, defect 4: 3,600 s at 240 fps froze the page for 20-24 s). The studio
// (editor/export/install-lottie.js) posts { kind: 'lottie' | 'svg', doc } and gets back
// { progress: [done, total] } while the frames are baked, then { text, notes } or { error }.
// Cancel is the studio terminating the worker: nothing is written. Pure exporters, no DOM.
import { exportLottie } from './lottie.js';
import { exportAnimatedSvg } from './svganim.js';

self.onmessage = ({ data: { kind, doc } }) => {
  const onProgress = (done, total) => self.postMessage({ progress: [done, total] });
  try {
    if (kind === 'lottie') {
      const { json, notes } = exportLottie(doc, { onProgress });
      self.postMessage({ text: JSON.stringify(json), notes });
    } else {
      const { svg, notes } = exportAnimatedSvg(doc, { onProgress });
      self.postMessage({ text: svg, notes });
    }
  } catch (err) {
    self.postMessage({ error: err?.message ?? String(err) });
  }
};
