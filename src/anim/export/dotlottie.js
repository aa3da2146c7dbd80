// dotLottie (.lottie, https://dotlottie.io/structure/, version 1): a zip archive of the Lottie
// JSON (lottie.js) as animations/<id>.json and a manifest.json that lists it:
//   { version: "1.0", generator, revision: 1, author, activeAnimationId: id,
//     animations: [{ id, speed: 1, loop, direction: 1, playMode: "normal", autoplay: true }] }
// The spec asks for Deflate: the entries are compressed by the `deflateRaw` given (a browser's
// CompressionStream('deflate-raw'), node's zlib in the tests); without one they are stored.
// The id is the document's name made safe for a file name in any zip tool ([A-Za-z0-9_-]).
// Pure but for the deflate it is given.
import { createZipWriter } from './zip.js';
import { exportLottie } from './lottie.js';

/** An animation id from a name: letters, digits, '-' and '_' only, at most 64; else "animation". */
export function lottieId(name) {
  const id = String(name ?? '').normalize('NFKD').replace(/[\u0300-\u036f]/g, '').replace(/[^A-Za-z0-9_-]+/g, '_').replace(/^_+|_+$/g, '').slice(0, 64);
  return id || 'animation';
}

/** The manifest object of one animation. */
export function dotLottieManifest({ id, loop = true, generator = 'Spline Studio', author = 'Spline Studio' }) {
  return {
    version: '1.0', generator, revision: 1, author, activeAnimationId: id,
    animations: [{ id, speed: 1, loop, direction: 1, playMode: 'normal', autoplay: true }],
  };
}

/** Deflate raw with CompressionStream where the browser has it (else null: stored). */
export async function browserDeflateRaw(bytes) {
  if (typeof CompressionStream !== 'function') return null;
  const stream = new Blob([bytes]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/**
 * The .lottie of `doc`: { chunks, id, notes } (notes: what Lottie could not hold exactly, from
 * exportLottie). deflateRaw(bytes) -> Promise<Uint8Array | null>.
 */
export async function exportDotLottie(doc, { name, deflateRaw = browserDeflateRaw, date = new Date() } = {}) {
  const { json, notes } = exportLottie(doc);
  const id = lottieId(name ?? json.nm);
  const enc = new TextEncoder();
  const zip = createZipWriter({ date });
  const chunks = [];
  const add = async (path, text) => {
    const bytes = enc.encode(text);
    const deflated = await deflateRaw(bytes);
    // Stored when deflate would not make it smaller (a tiny manifest).
    chunks.push(...zip.add(path, bytes, deflated && deflated.length < bytes.length ? { deflated } : {}));
  };
  await add('manifest.json', JSON.stringify(dotLottieManifest({ id, loop: doc.animation.loop !== false }), null, 2));
  await add(`animations/${id}.json`, JSON.stringify(json));
  chunks.push(...zip.finish());
  return { chunks, id, notes };
}
