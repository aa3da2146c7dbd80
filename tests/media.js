// Tools the export tests check files with: ffprobe and ffmpeg (Debian/Ubuntu package `ffmpeg`) and
// unzip (package `unzip`). A test that needs one and does not find it fails with how to get it
// (.ci/run installs ffmpeg beside Chromium), never passes without looking. Imports nothing of src/.
import { execFileSync, spawnSync } from 'node:child_process';

const HOW = {
  ffprobe: 'ffprobe (part of ffmpeg) is needed to check exported video and images: `sudo apt-get install -y ffmpeg` on Debian or Ubuntu (.ci/run installs it), or put ffprobe on the PATH.',
  ffmpeg: 'ffmpeg is needed to decode exported video and images: `sudo apt-get install -y ffmpeg` on Debian or Ubuntu (.ci/run installs it), or put ffmpeg on the PATH.',
  unzip: 'unzip is needed to test exported archives: `sudo apt-get install -y unzip` on Debian or Ubuntu.',
};

/** Throws the way to get `tool` when it is not on the PATH. */
export function requireTool(tool) {
  const r = spawnSync(tool, tool === 'unzip' ? ['-v'] : ['-version'], { stdio: 'ignore' });
  if (r.error || r.status !== 0) throw new Error(HOW[tool] ?? `${tool} is needed for this test`);
}

/** ffprobe's JSON for `file` (-count_frames: every frame is decoded to be counted). */
export function probe(file, { countFrames = true, packets = false } = {}) {
  requireTool('ffprobe');
  const args = ['-v', 'error', '-print_format', 'json', '-show_format', '-show_streams'];
  if (countFrames) args.push('-count_frames');
  if (packets) args.push('-show_packets');
  return JSON.parse(execFileSync('ffprobe', [...args, file], { encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 }));
}

/** ffmpeg decoding every frame of `file` to nothing: what it printed as errors ('' when clean). */
export function decodeErrors(file) {
  requireTool('ffmpeg');
  const r = spawnSync('ffmpeg', ['-v', 'error', '-i', file, '-f', 'null', '-'], { encoding: 'utf8' });
  return `${r.stderr}${r.status === 0 ? '' : `\nffmpeg exited with ${r.status}`}`.trim();
}

/** Frame `n` of `file` decoded by ffmpeg as w x h RGBA bytes (composited, as a player shows it). */
export function ffmpegFrame(file, n, width, height) {
  requireTool('ffmpeg');
  const out = execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-vf', `select=eq(n\\,${n})`, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgba', '-'], { maxBuffer: 256 * 1024 * 1024 });
  if (out.length !== width * height * 4) throw new Error(`ffmpeg gave ${out.length} bytes for frame ${n}, not ${width * height * 4}`);
  return new Uint8Array(out.buffer, out.byteOffset, out.length);
}

/** `unzip -t`'s verdict: { ok, text }. */
export function unzipTest(file) {
  requireTool('unzip');
  const r = spawnSync('unzip', ['-t', file], { encoding: 'utf8' });
  return { ok: r.status === 0 && /No errors detected/.test(r.stdout), text: `${r.stdout}${r.stderr}` };
}
