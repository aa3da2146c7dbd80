// The editor actions of the Animation menu's other formats (issue 18):
//   'export.mp4'       Export MP4: H.264 in MP4 where the browser encodes it, else WebM (VP9/VP8),
//                      and the dialog says which it will write
//   'export.gif'       Export GIF: one palette, optional dithering, at most 50 fps
//   'export.apng'      Export animated PNG: full colour and alpha
//   'export.sprites'   Export sprite sheet: one PNG of every frame in a grid and its JSON atlas
//                      (TexturePacker hash, for Phaser and PixiJS), both in one zip
//   'export.dotlottie' Export dotLottie: the Lottie JSON and its manifest in a .lottie zip
// Each of the first four opens the export dialog (size, frame rate and what else applies, the
// file it will write), then runs with progress and Cancel, then downloads a file named after the
// document. As the video export does, it draws a snapshot of the document taken when it starts,
// pauses playback meanwhile, and never changes the document.
//   installFormatExports(editor, { animator, toasts, renderer? })
import { actionsSince } from '../lifetime.js';
import { sharedExportDialog } from './dialog.js';
import { download } from '../files.js';
import { exportFileName, fileStem } from '../files-plan.js';
import { documentName } from '../../doc/name.js';
import { frameCount, outputSize } from '../../anim/export/frames.js';
import { rateChoices, withFps } from '../../anim/export/rate.js';
import { chooseMp4OrWebm, encodeVideo, recordVideo, hasVideoEncoder, containerOf } from '../../anim/export/video.js';
import { encodeGif, encodeApng, encodeSpriteSheet, spriteSheetPlan } from '../../anim/export/images.js';
import { MAX_SHEET_SIDE } from '../../anim/export/sprites.js';
import { exportDotLottie } from '../../anim/export/dotlottie.js';

const MAX_SIDE = 8192; // of a video or an animated image (the sprite sheet has its own limit)
const TEXTURE_SIDE = 4096; // what many phones' GPUs take as one texture
const seconds = (s) => `${Number(s.toFixed(2))} s`;
const mib = (bytes) => (bytes < 1048576 ? `${Math.max(1, Math.round(bytes / 1024))} KB` : `${(bytes / 1048576).toFixed(1)} MB`);
const px = (n) => n.toLocaleString('en-US');

// What each format offers: sizes (multiples of the scene), the highest rate, its first size.
const FORMATS = {
  mp4: { title: 'Export MP4', action: 'Export MP4', running: 'Exporting MP4', scales: [0.5, 1, 2], scale: 1, even: true },
  gif: { title: 'Export GIF', action: 'Export GIF', running: 'Exporting GIF', scales: [0.25, 0.5, 1], scale: 0.5, maxFps: 50 },
  apng: { title: 'Export animated PNG', action: 'Export animated PNG', running: 'Exporting animated PNG', scales: [0.25, 0.5, 1, 2], scale: 1 },
  sprites: { title: 'Export sprite sheet', action: 'Export sprite sheet', running: 'Drawing the sprite sheet', scales: [0.25, 0.5, 1, 2], scale: 0.25 },
};
const DITHERS = [
  { value: 'none', label: 'None (flat colours)' },
  { value: 'ordered', label: 'Ordered (Bayer)' },
  { value: 'floyd-steinberg', label: 'Floyd–Steinberg' },
];

/** The stem of every file an export writes: the document's name (files-plan.js, as every export is named). */
const stemOf = (doc) => fileStem(documentName(doc));

export function installFormatExports(editor, { animator, toasts, renderer = null } = {}) {
  const before = new Map(editor.actions);
  const ui = sharedExportDialog(document.body);
  const say = (text, level = 'info', options) => (toasts ? toasts.show(text, level, options) : editor.notify(text, level));
  const remembered = {}; // per format: the last { scale, fps, dither }
  let running = null;

  // Where the dialog's facts come from, per format: the file, the format line, notes, blocked sizes.
  async function settings(kind, doc) {
    const f = FORMATS[kind], scene = doc.scene, anim = doc.animation, name = stemOf(doc);
    const sizeAt = (s) => outputSize(scene, s, { even: !!f.even });
    const scales = f.scales.map((s) => ({ scale: s, ...sizeAt(s) })).filter((s) => Math.max(s.width, s.height) <= MAX_SIDE);
    const rates = rateChoices(anim.fps, { max: f.maxFps ?? Infinity });
    const codecs = new Map(); // MP4: "scale@fps" -> the codec chosen there (H.264, else WebM's)
    if (kind === 'mp4' && hasVideoEncoder()) {
      await Promise.all(scales.flatMap((s) => rates.map(async (r) => codecs.set(`${s.scale}@${r}`, await chooseMp4OrWebm(s.width, s.height, r)))));
    }
    const choices = [{ name: 'fps', label: 'Frame rate', value: remembered[kind]?.fps ?? rates[0], options: rates.map((r) => ({ value: r, label: r === anim.fps ? `${r} fps (the document’s)` : `${r} fps` })) }];
    if (kind === 'gif') choices.push({ name: 'dither', label: 'Dithering', value: remembered.gif?.dither ?? 'none', options: DITHERS });
    const update = ({ scale, fps }) => {
      const { width, height } = sizeAt(scale);
      const count = frameCount(withFps(doc, fps).animation);
      const rows = [['Frames', `${count} (${seconds(count / fps)}${anim.loop !== false ? ', loops' : ', plays once'})`]];
      const notes = [], disabled = [];
      let file = exportFileName(doc, kind);
      if (kind === 'mp4') {
        const c = codecs.get(`${scale}@${fps}`);
        if (c?.container === 'mp4') rows.push(['Format', `MP4 video (H.264, ${c.profile} profile)`]);
        else if (c) {
          rows.push(['Format', `WebM video (${c.name})`]);
          notes.push({ level: 'warn', text: `This browser has no H.264 encoder${hasVideoEncoder() ? ' for this size' : ''}: the video is written as WebM (${c.name}), which browsers play but QuickTime and some phones do not.` });
        } else {
          rows.push(['Format', 'WebM video (recorded)']);
          notes.push({ level: 'warn', text: 'This browser has no WebCodecs encoder: the video is recorded in real time as WebM, so frames may drop and the file may not seek.' });
        }
        file = exportFileName(doc, c?.container === 'mp4' ? 'mp4' : 'video');
        if (scene.background === 'none') notes.push({ text: 'The scene has no background: video has no transparency, so it shows black there. Animated PNG keeps it transparent.' });
      } else if (kind === 'gif') {
        rows.push(['Format', 'GIF, one palette of up to 255 colours']);
        if (scene.background === 'none') notes.push({ text: 'The background is transparent: GIF has no partial transparency, so pixels at least half covered are drawn and the rest left clear.' });
        if (anim.fps > 50) notes.push({ text: 'A GIF plays at most 50 frames a second (browsers slow down shorter delays).' });
      } else if (kind === 'apng') {
        rows.push(['Format', 'Animated PNG, full colour and alpha']);
      } else {
        const plan = spriteSheetPlan(doc, { width, height, fps });
        for (const s of scales) if (spriteSheetPlan(doc, { width: s.width, height: s.height, fps }).problem) disabled.push(s.scale);
        rows.push(['Grid', `${plan.layout.columns} × ${plan.layout.rows} frames of ${width} × ${height}`], ['Sheet', `${px(plan.layout.width)} × ${px(plan.layout.height)} px`]);
        if (disabled.length === scales.length) notes.push({ level: 'warn', text: `Even the smallest size makes a sheet larger than ${px(MAX_SHEET_SIDE)} pixels a side: choose a lower frame rate.` });
        else if (disabled.length) notes.push({ text: `Sizes that would make the sheet larger than ${px(MAX_SHEET_SIDE)} pixels a side are not offered at ${fps} fps.` });
        else if (Math.max(plan.layout.width, plan.layout.height) > TEXTURE_SIDE) notes.push({ text: `A sheet larger than ${px(TEXTURE_SIDE)} pixels a side does not load as one texture on many phones.` });
        rows.push(['Atlas', `${name}.json (TexturePacker hash: Phaser, PixiJS)`]);
      }
      rows.push(['File', kind === 'sprites' ? `${file} (${name}.png and ${name}.json)` : file]);
      return { rows, notes, disabled, file, codec: codecs.get(`${scale}@${fps}`) ?? null, width, height, count };
    };
    const scale = scales.some((s) => s.scale === remembered[kind]?.scale) ? remembered[kind].scale : scales.find((s) => s.scale === f.scale)?.scale ?? scales[0]?.scale;
    return { f, scales, scale, choices, update };
  }

  async function run(kind) {
    if (running) return;
    const doc = editor.doc; // documents are immutable: this snapshot is what is exported
    if (!(doc.scene?.width > 0 && doc.scene?.height > 0)) { say('This document has no scene to export.', 'error'); return; }
    running = { kind, controller: null };
    try {
      const s = await settings(kind, doc);
      if (!s.scales.length) { say(`The scene is too large to export (at most ${MAX_SIDE} pixels a side).`, 'error'); return; }
      const notes = doc.animation.tracks.length ? [] : [{ text: 'Nothing is animated: every frame is the same picture.' }];
      const choice = await ui.ask({ title: s.f.title, action: s.f.action, scales: s.scales, scale: s.scale, choices: s.choices,
        update: (v) => { const u = s.update(v); return { ...u, notes: [...u.notes, ...notes] }; } });
      if (!choice) return;
      remembered[kind] = choice;
      await exportWith(kind, doc, choice, s.update(choice));
    } finally { running = null; }
  }

  async function exportWith(kind, doc, { fps, dither }, { file, codec, width, height, count }) {
    const controller = new AbortController();
    running.controller = controller;
    const wasPlaying = animator?.playing;
    animator?.pause(); // two cores: the playing stage would take time from the export
    const t0 = performance.now();
    const progress = ui.progress({ title: FORMATS[kind].running, count, cancel: () => controller.abort() });
    const onProgress = (done, _n, phase) => progress.update(done, performance.now() - t0, phase === 'palette' ? 'Colours: frame' : null);
    const options = { width, height, fps, backend: renderer?.backend ?? 'canvas2d', signal: controller.signal, onProgress };
    try {
      let result, what;
      if (kind === 'mp4') {
        result = codec ? await encodeVideo(doc, { ...options, choice: codec }) : await recordVideo(doc, options);
        what = `${result.codec} in ${containerOf(result).label}`;
      } else if (kind === 'gif') {
        result = await encodeGif(doc, { ...options, dither });
        what = `${result.colours} colours${result.transparent ? ', transparent background' : ''}`;
      } else if (kind === 'apng') {
        result = await encodeApng(doc, options);
        what = 'animated PNG';
      } else {
        result = await encodeSpriteSheet(doc, { ...options, name: stemOf(doc), scale: width / doc.scene.width });
        what = `a ${result.layout.columns} × ${result.layout.rows} grid on ${px(result.layout.width)} × ${px(result.layout.height)} px with its atlas`;
      }
      if (controller.signal.aborted) throw new DOMException('cancelled', 'AbortError');
      progress.close();
      download(result.blob, file);
      const secs = ((performance.now() - t0) / 1000).toFixed(1);
      const recorded = kind === 'mp4' && !codec;
      say(`Exported ${file}: ${result.frames} frames at ${fps} fps, ${width} × ${height}, ${what}, ${mib(result.blob.size)} (${secs} s).${recorded ? ' Recorded in real time: frames may have dropped.' : ''}`, recorded ? 'warn' : 'info');
    } catch (err) {
      progress.close();
      if (err?.name === 'AbortError' || controller.signal.aborted) say('Export cancelled: no file was written.');
      else {
        console.warn(err);
        say(`The ${FORMATS[kind].title.replace('Export ', '')} could not be exported: ${err?.message ?? err}. The document is unchanged.`, 'error');
      }
    } finally {
      if (wasPlaying) animator.play();
    }
  }

  // dotLottie: nothing to choose (vector), so no dialog; what Lottie cannot hold exactly is listed.
  async function exportLottieZip() {
    const doc = editor.doc, name = stemOf(doc), file = exportFileName(doc, 'dotlottie');
    try {
      const { chunks, notes } = await exportDotLottie(doc, { name });
      download(new Blob(chunks, { type: 'application/zip' }), file);
      if (!notes.length) say(`Exported ${file}: every curve, transform and key exactly as Lottie holds them.`);
      else say(`Exported ${file}. Lottie cannot hold ${notes.length === 1 ? 'one thing' : `${notes.length} things`} as they are:\n${notes.map((n) => `• ${n}`).join('\n')}`, 'warn', { timeout: 20000 });
    } catch (err) {
      say(`The dotLottie export failed: ${err?.message ?? err}. The document is unchanged.`, 'error');
    }
  }

  editor.defineAction('export.mp4', () => run('mp4'));
  editor.defineAction('export.gif', () => run('gif'));
  editor.defineAction('export.apng', () => run('apng'));
  editor.defineAction('export.sprites', () => run('sprites'));
  editor.defineAction('export.dotlottie', () => exportLottieZip());
  const undefine = actionsSince(editor, before);
  return { run, get running() { return running; }, dialog: ui.dialog, dispose() { running?.controller?.abort(); undefine(); } };
}
