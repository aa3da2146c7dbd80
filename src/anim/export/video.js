// Video export: the frames of frames.js (time = i / fps exactly) encoded in the tab by WebCodecs'
// VideoEncoder as VP9 (profile 0, 8-bit 4:2:0, "vp09.00.LL.08" with the level LL that the picture
// size and rate need), or VP8 where VP9 is not supported, and muxed into WebM by webm.js:
// V_VP9 / V_VP8, no CodecPrivate (VP9's is optional and WebCodecs gives none). A keyframe every
// 2 seconds, so the file seeks quickly; frame i has timestamp round(i · 10^6 / fps) µs.
// H.264 is not used: it is not valid in WebM.
// Without VideoEncoder, MediaRecorder records a canvas stream in real time (requestFrame per
// frame at its time): frames may drop and the file has no duration; the caller warns.
import { createWebmMuxer } from './webm.js';
import { renderFrames, frameCount, abortError, nextTask } from './frames.js';

// VP9 levels (Annex A of the VP9 bitstream specification): max luma picture size and sample rate.
const VP9_LEVELS = [
  [10, 36864, 829440], [11, 73728, 2764800], [20, 122880, 4608000], [21, 245760, 9216000],
  [30, 552960, 20736000], [31, 983040, 36864000], [40, 2228224, 83558400], [41, 2228224, 160432128],
  [50, 8912896, 311951360], [51, 8912896, 588251136], [52, 8912896, 1176502272],
  [60, 35651584, 1176502272], [61, 35651584, 2353004544], [62, 35651584, 4706009088],
];

/** The VP9 codec string for a picture size and frame rate. */
export function vp9Codec(width, height, fps) {
  const pixels = width * height, rate = pixels * fps;
  const level = VP9_LEVELS.find(([, p, r]) => pixels <= p && rate <= r)?.[0] ?? 62;
  return `vp09.00.${level}.08`;
}

/** About 0.1 bit per pixel and frame (flat vector art compresses well), at least 500 kbit/s. */
export const bitrateFor = (width, height, fps) => Math.max(500_000, Math.round(width * height * fps * 0.1));

export const hasVideoEncoder = () => typeof VideoEncoder === 'function' && typeof VideoFrame === 'function';

/** The first supported of VP9 and VP8: { name, codecId, config } or null. */
export async function chooseCodec(width, height, fps) {
  if (!hasVideoEncoder()) return null;
  const base = { width, height, framerate: fps, bitrate: bitrateFor(width, height, fps), latencyMode: 'quality', bitrateMode: 'variable' };
  for (const [name, codecId, codec] of [['VP9', 'V_VP9', vp9Codec(width, height, fps)], ['VP8', 'V_VP8', 'vp8']]) {
    try {
      const { supported, config } = await VideoEncoder.isConfigSupported({ ...base, codec });
      if (supported) return { name, codecId, config: config ?? { ...base, codec } };
    } catch { /* a config this browser cannot even parse: try the next */ }
  }
  return null;
}

const whenAborted = (signal) => new Promise((_, reject) => {
  if (!signal) return;
  if (signal.aborted) reject(abortError(signal));
  signal.addEventListener('abort', () => reject(abortError(signal)), { once: true });
});

/**
 * Encode `doc` to WebM: { blob, codec, frames, duration }. onProgress(framesEncoded, count).
 * Throws an AbortError when `signal` aborts (the encoder is closed, nothing is kept).
 */
export async function encodeVideo(doc, { width, height, backend = 'canvas2d', signal = null, onProgress = null } = {}) {
  const fps = doc.animation.fps, count = frameCount(doc.animation);
  const choice = await chooseCodec(width, height, fps);
  if (!choice) throw new Error(`this browser cannot encode ${width} × ${height} video as VP9 or VP8`);
  if (signal?.aborted) throw abortError(signal);
  const mux = createWebmMuxer({ codec: choice.codecId, width, height, fps });
  const aborted = whenAborted(signal);
  aborted.catch(() => {});
  let failure = null, encoded = 0;
  const encoder = new VideoEncoder({
    output(chunk, metadata) {
      const data = new Uint8Array(chunk.byteLength);
      chunk.copyTo(data);
      try { mux.add({ data, timestamp: chunk.timestamp, keyframe: chunk.type === 'key' }, metadata); } catch (err) { failure ??= err; }
      encoded++;
      onProgress?.(encoded, count);
    },
    error(err) { failure ??= err; },
  });
  const fail = () => { if (failure) throw failure instanceof Error ? failure : new Error(String(failure)); };
  try {
    encoder.configure(choice.config);
    const keyEvery = Math.max(1, Math.round(fps * 2));
    for await (const { index, canvas } of renderFrames(doc, { width, height, backend, signal })) {
      const frame = new VideoFrame(canvas, { timestamp: Math.round((index * 1e6) / fps), duration: Math.round(1e6 / fps) });
      try { encoder.encode(frame, { keyFrame: index % keyEvery === 0 }); } finally { frame.close(); }
      // Draw the next frame once the encoder has taken this one (it still encodes while we draw).
      // Queuing more was slower (fish, 720p: 2 queued 58 fps, none 64 to 84 fps).
      while (encoder.encodeQueueSize > 0 && !failure) {
        await Promise.race([new Promise((r) => encoder.addEventListener('dequeue', r, { once: true })), aborted]);
      }
      fail();
      await nextTask();
    }
    await Promise.race([encoder.flush(), aborted]);
    fail();
  } finally {
    if (encoder.state !== 'closed') encoder.close();
  }
  if (mux.count !== count) throw new Error(`the encoder gave ${mux.count} frames for ${count}`);
  return { blob: new Blob(mux.finish(count / fps), { type: 'video/webm' }), codec: choice.name, frames: count, duration: count / fps };
}

/** The MediaRecorder fallback: real-time recording of the frames; { blob, codec, frames }. */
export async function recordVideo(doc, { width, height, backend = 'canvas2d', signal = null, onProgress = null } = {}) {
  if (typeof MediaRecorder !== 'function') throw new Error('this browser has neither VideoEncoder nor MediaRecorder');
  const fps = doc.animation.fps, count = frameCount(doc.animation);
  const canvas = Object.assign(document.createElement('canvas'), { width, height });
  const stream = canvas.captureStream(0), track = stream.getVideoTracks()[0];
  const type = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'].find((t) => MediaRecorder.isTypeSupported(t));
  if (!type) throw new Error('this browser cannot record WebM video');
  const recorder = new MediaRecorder(stream, { mimeType: type, videoBitsPerSecond: bitrateFor(width, height, fps) });
  const parts = [];
  recorder.ondataavailable = (e) => { if (e.data.size) parts.push(e.data); };
  const stopped = new Promise((r) => { recorder.onstop = r; });
  const aborted = whenAborted(signal);
  aborted.catch(() => {});
  recorder.start();
  const t0 = performance.now();
  try {
    for await (const { index } of renderFrames(doc, { width, height, backend, canvas, signal })) {
      track.requestFrame();
      onProgress?.(index + 1, count);
      const wait = t0 + ((index + 1) * 1000) / fps - performance.now();
      await Promise.race([new Promise((r) => setTimeout(r, Math.max(0, wait))), aborted]);
    }
  } finally {
    if (recorder.state !== 'inactive') recorder.stop();
    track.stop();
  }
  await stopped;
  return { blob: new Blob(parts, { type: 'video/webm' }), codec: type.includes('vp9') ? 'VP9' : 'VP8', frames: count, duration: count / fps };
}
