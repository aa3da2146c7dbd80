// The editor actions 'export.video' (WebM, VP9 or VP8, encoded in the tab) and 'export.frames'
// (PNG frames in one zip): the settings dialog, then the export with its progress and Cancel,
// then a download named after the document by the one naming function of every export
// (files-plan.js exportFileName: "fish.webm", "fish.zip"; "drawing.webm" when it has no name). The export draws a snapshot of the document taken when it starts, so edits,
// undo and errors never meet it, and an export never changes the document.
//   installVideoExports(editor, { animator, toasts, renderer? })
// renderer (optional): the stage renderer, whose back end the export uses, so frame k is drawn as
// the stage draws it after scrubbing to k / fps; without it, Canvas2D.
import { sharedExportDialog } from './dialog.js';
import { download } from '../files.js';
import { frameCount, outputSize } from '../../anim/export/frames.js';
import { exportFileName } from '../files-plan.js';
import { encodeVideo, recordVideo, hasVideoEncoder } from '../../anim/export/video.js';
import { encodeFrames } from '../../anim/export/sequence.js';
import { lifetime, actionsSince } from '../lifetime.js';

const SCALES = [0.5, 1, 2];
const MAX_SIDE = 8192;

const seconds = (s) => `${Number(s.toFixed(2))} s`;
const mib = (bytes) => (bytes < 1048576 ? `${Math.max(1, Math.round(bytes / 1024))} KB` : `${(bytes / 1048576).toFixed(1)} MB`);

export function installVideoExports(editor, { animator, toasts, renderer = null } = {}) {
  let scale = 1, running = null;
  const life = lifetime(), before = new Map(editor.actions);
  const ui = sharedExportDialog(document.body); // one per page, shared with the other exports: it stays
  life.add(() => running?.controller?.abort());
  const say = (text, level = 'info') => (toasts ? toasts.show(text, level) : editor.notify(text, level));

  async function run(kind) {
    if (running) return;
    const doc = editor.doc; // documents are immutable: this snapshot is what is exported
    const scene = doc.scene, anim = doc.animation;
    if (!(scene?.width > 0 && scene?.height > 0)) { say('This document has no scene to export.', 'error'); return; }
    const video = kind === 'video';
    const encoderOk = hasVideoEncoder();
    const count = frameCount(anim), fps = anim.fps;
    const file = exportFileName(doc, video ? 'video' : 'frames');
    const sizeAt = (s) => outputSize(scene, s, { even: video });
    const scales = SCALES.map((s) => ({ scale: s, ...sizeAt(s) })).filter((s) => Math.max(s.width, s.height) <= MAX_SIDE);
    if (!scales.length) { say(`The scene is too large to export (at most ${MAX_SIDE} pixels a side).`, 'error'); return; }
    const notes = [];
    if (video && !encoderOk) notes.push({ level: 'warn', text: 'This browser has no WebCodecs encoder: the video is recorded in real time, so frames may drop and the file may not seek.' });
    if (video && scene.background === 'none') notes.push({ level: 'info', text: 'The scene has no background: video has no transparency, so it shows black there. PNG frames keep it transparent.' });
    if (!anim.tracks.length) notes.push({ level: 'info', text: 'Nothing is animated: every frame is the same picture.' });
    running = { kind, controller: null }; // one export (or its settings) at a time
    const choice = await ui.ask({
      title: video ? 'Export video' : 'Export frames',
      scales, scale: scales.some((s) => s.scale === scale) ? scale : scales[0].scale,
      rows: [
        ['Frame rate', `${fps} fps (the document’s)`],
        ['Frames', `${count} (${seconds(count / fps)}${anim.loop !== false ? ', loops' : ''})`],
        ['Format', video ? (encoderOk ? 'WebM video (VP9)' : 'WebM video (recorded)') : 'PNG images in one zip'],
        ['File', file],
      ],
      notes,
      action: video ? 'Export video' : 'Export frames',
    });
    if (!choice) { running = null; return; }
    scale = choice.scale;
    const { width, height } = sizeAt(scale);
    const controller = new AbortController();
    const wasPlaying = animator?.playing;
    animator?.pause(); // two cores: the playing stage would take time from the export
    const t0 = performance.now();
    const progress = ui.progress({ title: video ? 'Exporting video' : 'Exporting frames', count, cancel: () => controller.abort() });
    const onProgress = (done) => progress.update(done, performance.now() - t0);
    running = { kind, controller };
    const options = { width, height, backend: renderer?.backend ?? 'canvas2d', signal: controller.signal, onProgress };
    try {
      const result = video ? await (encoderOk ? encodeVideo : recordVideo)(doc, options) : await encodeFrames(doc, options);
      if (controller.signal.aborted) throw new DOMException('cancelled', 'AbortError');
      progress.close();
      download(result.blob, file);
      const secs = ((performance.now() - t0) / 1000).toFixed(1);
      say(video
        ? `Exported ${file}: ${result.frames} frames, ${width} × ${height}, ${result.codec} in WebM, ${mib(result.blob.size)} (${secs} s).${encoderOk ? '' : ' Recorded in real time: frames may have dropped.'}`
        : `Exported ${file}: ${result.frames} PNG frames, ${width} × ${height}, ${mib(result.blob.size)} (${secs} s).`, encoderOk || !video ? 'info' : 'warn');
    } catch (err) {
      progress.close();
      if (err?.name === 'AbortError' || controller.signal.aborted) say('Export cancelled: no file was written.');
      else {
        console.warn(err);
        say(`The ${video ? 'video' : 'frames'} could not be exported: ${err?.message ?? err}. The document is unchanged.`, 'error');
      }
    } finally {
      running = null;
      if (wasPlaying) animator.play();
    }
  }

  editor.defineAction('export.video', () => run('video'));
  editor.defineAction('export.frames', () => run('frames'));
  life.add(actionsSince(editor, before));
  return { run, get running() { return running; }, dialog: ui.dialog, dispose: life.dispose };
}
