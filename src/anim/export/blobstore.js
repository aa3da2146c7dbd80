// Where a long export keeps its bytes: parts pushed one by one (encoded frames, GIF and PNG
// blocks) are packed into a Blob every few MiB, so the page's heap holds at most one batch and
// the browser keeps the rest (Chromium moves large blobs out of the page, to disk when they are
// big), never one buffer of the whole file. parts() gives the Blobs and the last batch, in order,
// for new Blob(parts). Without Blob (node's tests), the parts are kept as they are.
//   createBlobStore({ batch }) -> { push(part), parts(), size }
export function createBlobStore({ batch = 8 * 1024 * 1024 } = {}) {
  const packed = [];
  let pending = [], pendingBytes = 0, size = 0;
  const canPack = typeof Blob === 'function';
  const pack = () => {
    if (!pending.length) return;
    packed.push(canPack ? new Blob(pending) : pending);
    pending = []; pendingBytes = 0;
  };
  return {
    get size() { return size; },
    push(part) {
      const n = part.byteLength ?? part.size;
      pending.push(part);
      pendingBytes += n; size += n;
      if (pendingBytes >= batch) pack();
    },
    parts() {
      pack();
      return canPack ? packed.slice() : packed.flat();
    },
  };
}
