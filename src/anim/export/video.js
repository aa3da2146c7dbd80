// Video export: the frames of frames.js (time = i / fps exactly) encoded in the tab by WebCodecs'
// VideoEncoder, into one of two containers:
//   MP4:  H.264 (High, else Main, else Constrained Baseline, at the level the picture size and
//         rate need; avc format, so the encoder gives an avcC) in our own ISO BMFF writer, mp4.js.
//   WebM: VP9 (profile 0, 8-bit 4:2:0, "vp09.00.LL.08"), or VP8 where VP9 is not supported, in
//         webm.js (H.264 is not valid in WebM). The fallback of MP4 where there is no H.264 encoder.
// A keyframe every 2 seconds, so the file seeks quickly; frame i has timestamp round(i · 10^6 / fps).
//
// The pipeline: the encoder is the slow part (12-45 ms a 720p frame in software against a few ms
// to draw one), so everything else hides under it. A frame is drawn, wrapped in a VideoFrame (the
// read-back) and queued; the next one is drawn while the encoder works, and we wait only while
// `QUEUE` frames are waiting in the encoder (encodeQueueSize), never for each frame to come out.
// The encoded chunks go into a Blob store (blobstore.js), so the page holds a few MiB at a time.
// Without VideoEncoder, MediaRecorder records a canvas stream in real time (requestFrame per
// frame at its time): frames may drop and the file has no duration; the caller warns.
import { createWebmMuxer } from './webm.js';
import { createMp4Muxer } from './mp4.js';
import { createBlobStore } from './blobstore.js';
import { renderFrames, frameCount, abortError, nextTask } from './frames.js';
import { withFps } from './rate.js';

/** Frames that may wait in the encoder's queue while the next one is drawn. */
export const QUEUE = 3;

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

// H.264 levels (ITU-T H.264 Table A-1): level_idc, max frame size and max rate in macroblocks.
const AVC_LEVELS = [
  [10, 99, 1485], [11, 396, 3000], [12, 396, 6000], [13, 396, 11880], [20, 396, 11880],
  [21, 792, 19800], [22, 1620, 20250], [30, 1620, 40500], [31, 3600, 108000], [32, 5120, 216000],
  [40, 8192, 245760], [42, 8704, 522240], [50, 22080, 589824], [51, 36864, 983040],
  [52, 36864, 2073600], [60, 139264, 4177920], [61, 139264, 8355840], [62, 139264, 16711680],
];
// profile_idc and constraint flags: High, Main, Constrained Baseline (constraint_set0 and 1).
const AVC_PROFILES = [['High', '6400'], ['Main', '4d00'], ['Baseline', '42e0']];

/** The H.264 level_idc a size and rate need: frame size in macroblocks, each side at most sqrt(8 MaxFS). */
export function avcLevel(width, height, fps) {
  const mbW = Math.ceil(width / 16), mbH = Math.ceil(height / 16), fs = mbW * mbH;
  return AVC_LEVELS.find(([, maxFs, maxRate]) => fs <= maxFs && fs * fps <= maxRate && Math.max(mbW, mbH) ** 2 <= 8 * maxFs)?.[0] ?? null;
}

/** "avc1.PPCCLL" for a profile (its hex profile_idc and constraint byte) and the level needed. */
export function avcCodec(width, height, fps, profileHex = '6400') {
  const level = avcLevel(width, height, fps);
  return level === null ? null : `avc1.${profileHex}${level.toString(16).padStart(2, '0')}`;
}

/** About 0.1 bit per pixel and frame (flat vector art compresses well), at least 500 kbit/s. */
export const bitrateFor = (width, height, fps) => Math.max(500_000, Math.round(width * height * fps * 0.1));

export const hasVideoEncoder = () => typeof VideoEncoder === 'function' && typeof VideoFrame === 'function';

const CONTAINERS = {
  mp4: { type: 'video/mp4', ext: 'mp4', label: 'MP4' },
  webm: { type: 'video/webm', ext: 'webm', label: 'WebM' },
};

function candidates(container, width, height, fps) {
  if (container === 'mp4') {
    return AVC_PROFILES.map(([profile, hex]) => ({ name: 'H.264', profile, codec: avcCodec(width, height, fps, hex), extra: { avc: { format: 'avc' } } }))
      .filter((c) => c.codec);
  }
  return [{ name: 'VP9', codecId: 'V_VP9', codec: vp9Codec(width, height, fps) }, { name: 'VP8', codecId: 'V_VP8', codec: 'vp8' }];
}

/**
 * The first codec this browser encodes for `container` ('mp4': H.264; 'webm': VP9 then VP8):
 * { name, container, codecId?, profile?, config } or null.
 */
export async function chooseCodec(width, height, fps, container = 'webm') {
  if (!hasVideoEncoder()) return null;
  const base = { width, height, framerate: fps, bitrate: bitrateFor(width, height, fps), latencyMode: 'quality', bitrateMode: 'variable' };
  for (const c of candidates(container, width, height, fps)) {
    const want = { ...base, ...c.extra, codec: c.codec };
    try {
      const { supported, config } = await VideoEncoder.isConfigSupported(want);
      if (supported) return { name: c.name, profile: c.profile, codecId: c.codecId, container, config: { ...want, ...config } };
    } catch { /* a config this browser cannot even parse: try the next */ }
  }
  return null;
}

/** What "Export MP4" will write here: H.264 in MP4, else the WebM fallback, else null (no encoder). */
export async function chooseMp4OrWebm(width, height, fps) {
  return (await chooseCodec(width, height, fps, 'mp4')) ?? (await chooseCodec(width, height, fps, 'webm'));
}

export const containerOf = (choice) => CONTAINERS[choice?.container ?? 'webm'];

const whenAborted = (signal) => new Promise((_, reject) => {
  if (!signal) return;
  if (signal.aborted) reject(abortError(signal));
  signal.addEventListener('abort', () => reject(abortError(signal)), { once: true });
});

const timestampOf = (index, fps) => Math.round((index * 1e6) / fps);

/**
 * Encode the VideoFrames that `source` yields (an async iterable of { index, frame }; each frame is
 * closed here once queued) with `choice`, into its container: { blob, codec, container, frames }.
 * The encoder alone on pre-drawn frames (the benchmark's floor) and the whole export both run here.
 */
export async function encodeFrameSource(source, choice, { fps, count, signal = null, onProgress = null, queue = QUEUE } = {}) {
  const { width, height } = choice.config;
  const mp4 = choice.container === 'mp4';
  const store = createBlobStore();
  const mux = mp4 ? createMp4Muxer({ width, height, fps, store }) : createWebmMuxer({ codec: choice.codecId, width, height, fps });
  const aborted = whenAborted(signal);
  aborted.catch(() => {});
  let failure = null, encoded = 0;
  const encoder = new VideoEncoder({
    output(chunk, metadata) {
      const data = new Uint8Array(chunk.byteLength);
      chunk.copyTo(data);
      try { mux.add({ data, timestamp: chunk.timestamp, keyframe: chunk.type === 'key' }, metadata); } catch (err) { failure ??= err; }
      onProgress?.(++encoded, count);
    },
    error(err) { failure ??= err; },
  });
  const fail = () => { if (failure) throw failure instanceof Error ? failure : new Error(String(failure)); };
  const dequeued = () => new Promise((r) => encoder.addEventListener('dequeue', r, { once: true }));
  try {
    encoder.configure(choice.config);
    const keyEvery = Math.max(1, Math.round(fps * 2));
    for await (const { index, frame } of source) {
      try { encoder.encode(frame, { keyFrame: index % keyEvery === 0 }); } finally { frame.close(); }
      // Draw the next frame while this one encodes; wait only when the encoder has a queue.
      while (encoder.encodeQueueSize >= queue && !failure) await Promise.race([dequeued(), aborted]);
      fail();
    }
    await Promise.race([encoder.flush(), aborted]);
    fail();
  } finally {
    if (encoder.state !== 'closed') encoder.close();
  }
  if (mux.count !== count) throw new Error(`the encoder gave ${mux.count} frames for ${count}`);
  const parts = mp4 ? mux.finish() : mux.finish(count / fps);
  return { blob: new Blob(parts, { type: containerOf(choice).type }), codec: choice.name, container: choice.container, frames: count, duration: count / fps };
}

/** The document's frames as VideoFrames, drawn one at a time as the encoder asks for them. */
async function* videoFramesOf(doc, { width, height, backend, signal }) {
  const fps = doc.animation.fps;
  for await (const { index, canvas } of renderFrames(doc, { width, height, backend, signal })) {
    yield { index, frame: new VideoFrame(canvas, { timestamp: timestampOf(index, fps), duration: Math.round(1e6 / fps) }) };
    await nextTask(); // the page paints the progress and takes a click on Cancel
  }
}

/**
 * Encode `doc` to video: { blob, codec, container, frames, duration }. `container` 'webm' (VP9 or
 * VP8) or 'mp4' (H.264), or a `choice` from chooseCodec; `fps` the export's rate (the document's
 * by default). onProgress(framesEncoded, count). Throws an AbortError when `signal` aborts (the
 * encoder is closed, nothing is kept).
 */
export async function encodeVideo(doc, { width, height, fps = doc.animation.fps, container = 'webm', choice = null, backend = 'canvas2d', signal = null, onProgress = null, queue = QUEUE } = {}) {
  const d = withFps(doc, fps), count = frameCount(d.animation);
  choice ??= await chooseCodec(width, height, fps, container);
  if (!choice) throw new Error(`this browser cannot encode ${width} × ${height} video as ${container === 'mp4' ? 'H.264' : 'VP9 or VP8'}`);
  if (signal?.aborted) throw abortError(signal);
  return encodeFrameSource(videoFramesOf(d, { width, height, backend, signal }), choice, { fps, count, signal, onProgress, queue });
}

/** The MediaRecorder fallback: real-time recording of the frames; { blob, codec, frames }. */
export async function recordVideo(doc, { width, height, fps = doc.animation.fps, backend = 'canvas2d', signal = null, onProgress = null } = {}) {
  if (typeof MediaRecorder !== 'function') throw new Error('this browser has neither VideoEncoder nor MediaRecorder');
  const d = withFps(doc, fps), count = frameCount(d.animation);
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
    for await (const { index } of renderFrames(d, { width, height, backend, canvas, signal })) {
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
  return { blob: new Blob(parts, { type: 'video/webm' }), codec: type.includes('vp9') ? 'VP9' : 'VP8', container: 'webm', frames: count, duration: count / fps };
}
