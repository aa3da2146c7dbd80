// The animator's state beside the document: the playhead, playback, the selected keys, Auto-key.
// DOM-free: the clock is injected (seconds, monotonic) and the app calls tick() once a frame.
// Time is evaluated, never stepped: the clock arithmetic is the player's own (src/anim/clock.js:
// frameCount, quantise, advance), so the studio and an exported page show the same frame at every
// moment. While playing, position = start + (clock - clockStart) * speed, quantised to the frame
// that would play (floor(position * fps) / fps), so scrubbing to a frame and playing through it
// show the same picture. Reaching the end wraps to 0 when the document loops (re-anchored there,
// as the player does), else playback stops on the end.
import { poseAt, trackFor, keyTimes } from '../../anim/index.js';
import { frameCount, quantise, advance } from '../../anim/clock.js';
import { SAME_TIME } from '../../doc/tracks.js';
import { samePose } from '../../anim/pose.js';
import { hasPaintTracks } from '../../anim/paints.js';
import { writeChannelsPlan, keyChannels, CHANNEL_NAMES } from './keying.js';
import { movePivot, describeNotes } from './compensate.js';
import { removeKeys, shiftKeys, copyKeys, pasteKeys, setAnimationProps } from '../../doc/tracks.js';
import { pasteMessage } from '../timeline/pastend.js';

const defaultClock = () => performance.now() / 1000;

export class Animator {
  /** editor: the curve editor (its store is the document; its pose is set from here). */
  constructor(editor, { clock = defaultClock } = {}) {
    this.editor = editor;
    this.clock = clock;
    this.time = 0;
    this.playing = false;
    this.speed = 1;
    this.autoKey = false;
    this.parentKeepsPlace = true; // parenting keeps a node's place on screen (compensate.js)
    this.keySelection = []; // [{ trackId, index }]
    this.clipboard = null;
    this.listeners = new Set();
    this.start = null; // { clock, time } while playing
    this.onion = { on: false, before: 3, after: 3, step: 1 }; // ghost frames around the playhead
    this.lastDoc = null;
    this.offEditor = editor.on((what) => {
      if (what.loaded) { this.pause(); this.time = 0; this.keySelection = []; this.emit({ time: true, keys: true }); }
      if (what.doc) {
        this.fixKeySelection();
        if (this.time > this.duration) this.time = this.duration;
        this.updatePose();
      }
    });
    this.updatePose();
  }

  /** Taken down with the studio: playback stops and the editor no longer reaches the animator. */
  dispose() { this.pause(); this.offEditor(); this.offEditor = () => {}; }

  get doc() { return this.editor.doc; }
  get duration() { return this.doc.animation.duration; }
  get fps() { return this.doc.animation.fps; }
  get loop() { return this.doc.animation.loop !== false; }
  get frame() { return Math.round(this.time * this.fps); }
  get frameCount() { return frameCount(this.duration, this.fps); }

  /** The time of frame i. */
  timeOfFrame(i) { return Math.max(0, Math.min(this.frameCount - 1, i)) / this.fps; }

  setTime(t) {
    if (!Number.isFinite(t)) return;
    const time = Math.max(0, Math.min(this.duration, t));
    if (this.playing) this.start = { clock: this.clock(), time };
    if (time === this.time) return;
    this.time = time;
    this.updatePose();
    this.emit({ time: true });
  }

  /** Scrub to the frame nearest to t (what the Time slider and the ruler do). */
  scrub(t) { this.setTime(this.timeOfFrame(Math.round(t * this.fps))); }
  stepFrames(n) { this.setTime(this.timeOfFrame(Math.round(this.time * this.fps) + n)); }
  home() { this.setTime(0); }
  end() { this.setTime(this.timeOfFrame(this.frameCount - 1)); }

  /** Key times to step between: the selected node's, else every track's. */
  keyTimesNow() {
    const node = this.editor.selectedNode();
    if (node) return keyTimes(this.doc, node.id);
    const all = new Set();
    for (const t of this.doc.animation.tracks) for (const k of t.keys) all.add(k.time);
    return [...all].sort((a, b) => a - b);
  }

  /** The playhead to the previous / next key (on frames: a key between frames goes to its frame). */
  prevKey() {
    const fps = this.fps, now = Math.round(this.time * fps);
    const t = this.keyTimesNow().map((x) => Math.round(x * fps)).filter((f) => f < now).pop();
    if (t !== undefined) this.setTime(this.timeOfFrame(t));
  }

  nextKey() {
    const fps = this.fps, now = Math.round(this.time * fps);
    const t = this.keyTimesNow().map((x) => Math.round(x * fps)).find((f) => f > now);
    if (t !== undefined) this.setTime(this.timeOfFrame(t));
  }

  /** Onion skin: { on, before, after, step } (frames). */
  setOnion(opts) {
    this.onion = { ...this.onion, ...opts };
    this.emit({ onion: true });
  }

  /** The times of the ghost frames around the playhead: [{ time, side: -1 | 1, k }] nearest first. */
  onionTimes() {
    const { on, before, after, step } = this.onion;
    if (!on) return [];
    const out = [], f = Math.round(this.time * this.fps), last = this.frameCount - 1;
    for (let k = 1; k <= Math.max(before, after); k++) {
      if (k <= before && f - k * step >= 0) out.push({ time: (f - k * step) / this.fps, side: -1, k });
      if (k <= after && f + k * step <= last) out.push({ time: (f + k * step) / this.fps, side: 1, k });
    }
    return out;
  }

  play() {
    if (this.playing) return;
    // Play from the start again once the end was reached without looping.
    if (!this.loop && this.time >= this.timeOfFrame(this.frameCount - 1)) this.setTime(0);
    this.playing = true;
    this.start = { clock: this.clock(), time: this.time };
    this.emit({ playing: true });
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    this.start = null;
    this.emit({ playing: true });
  }

  toggle() { if (this.playing) this.pause(); else this.play(); }
  isPlaying() { return this.playing; }

  setSpeed(s) {
    if (!(s > 0) || !Number.isFinite(s)) return;
    if (this.playing) this.start = { clock: this.clock(), time: this.time };
    this.speed = s;
    this.emit({ speed: true });
  }

  /** The frame hook: read the clock once and move the playhead. Returns whether time changed. */
  tick(now = this.clock()) {
    if (!this.playing || !this.start) return false;
    const d = this.duration;
    const r = advance(this.start.time, now - this.start.clock, { speed: this.speed, duration: d, loop: this.loop });
    if (r.wraps) this.start = { clock: now, time: r.position };
    if (r.ended) { this.playing = false; this.start = null; this.emit({ playing: true }); }
    const time = quantise(r.position, this.fps, d);
    if (time === this.time) return false;
    this.time = time;
    this.updatePose();
    this.emit({ time: true });
    return true;
  }

  /** The pose of a document at the playhead. */
  poseAt(doc = this.doc) { return poseAt(doc, this.time); }

  updatePose() {
    const next = poseAt(this.doc, this.time);
    // An edit that moves no node (most curve edits, every drag of a key) keeps the pose: the view
    // then keeps its cached drag layers instead of redrawing everything on every frame.
    // Animated paint changes no node's pose but the picture: a document with it takes every pose.
    if (samePose(this.editor.pose, next) && !hasPaintTracks(this.doc)) return;
    this.editor.setPose(next);
  }

  // --- editing at the playhead ------------------------------------------------------------------
  /**
   * Write channel values of a node at the playhead (keying.js: an animated channel is keyed
   * there; Auto-key decides for the others; `offset` moves animated tracks whole instead):
   * { doc, keyed, added, offset, stored }.
   */
  channelsPlan(base, nodeId, values, { offset = false } = {}) {
    // A node riding a path track has its position from the path: translate edits would change
    // nothing on screen (and leave stored values that match nothing), so they are refused.
    if (('translate.x' in values || 'translate.y' in values) && trackFor(base, nodeId, 'path')) {
      const { 'translate.x': _x, 'translate.y': _y, ...rest } = values;
      this.editor.notify('This node follows a path track: its position comes from the path (edit the path curve, or its track in the timeline).', 'info', { key: 'path-driven' });
      values = rest;
    }
    return writeChannelsPlan(base, nodeId, values, { time: this.time, autoKey: this.autoKey, offset });
  }

  /** The document of channelsPlan. */
  channelsDoc(base, nodeId, values, options) { return this.channelsPlan(base, nodeId, values, options).doc; }

  /**
   * Say what an edit did that a person might not expect: keys added to animated channels away
   * from their keys, or whole tracks offset (plan: channelsPlan's result, after its commit).
   */
  sayWrite(plan) {
    if (!plan) return;
    const names = (list) => [...new Set(list.map((c) => CHANNEL_NAMES[c]))].join(', ');
    const at = `${Number(this.time.toFixed(2))} s`;
    if (plan.offset.length) {
      this.editor.notify(`Offset the whole track of ${names(plan.offset)}: every key moved by the same amount (Ctrl or ⌘ held). Without it, a key is added at ${at}.`, 'info', { key: 'keying' });
    } else if (plan.added.length) {
      this.editor.notify(`Key added at ${at} to ${names(plan.added)}: an animated channel is keyed where it is edited, as in After Effects. Hold Ctrl (⌘) while dragging to offset its whole track instead.`, 'info', { key: 'keying' });
    }
  }

  /** A node's pivot moved to `pivot`, its motion kept at every time (compensate.js): { doc, notes }. */
  pivotPlan(base, nodeId, pivot) { return movePivot(base, nodeId, pivot, { time: this.time }); }

  /** Say what a pivot move could not keep exactly (nothing when it kept everything). */
  sayPivot(plan) {
    const said = plan && describeNotes(plan.notes);
    if (said) this.editor.notify(`Pivot moved; the picture stays where it was at ${Number(this.time.toFixed(2))} s. ${said}`, 'warn', { key: 'pivot' });
  }

  setChannels(nodeId, values, label = 'Transform node') {
    let plan;
    try { plan = this.channelsPlan(this.doc, nodeId, values); } catch (err) {
      this.editor.notify(`That change was not made: ${err.message}.`, 'error');
      return;
    }
    if (this.editor.apply(plan.doc, label)) this.sayWrite(plan);
  }

  /**
   * K: key the selected node's animated channels and those away from their rest value at the
   * playhead; all (Shift+K): every channel. Returns whether a key was made.
   */
  addKey({ all = false } = {}) {
    const node = this.editor.selectedNode();
    if (!node) { this.editor.notify('Select a node to key (Make node with Ctrl+G turns selected curves into one).'); return false; }
    let doc, channels;
    // A full track refuses the key (doc/tracks.js, LIMITS.maxKeys): said with the count.
    try { ({ doc, channels } = keyChannels(this.doc, node.id, this.time, { all })); } catch (err) {
      if (!(err instanceof RangeError)) throw err;
      this.editor.notify(`No key was added: ${err.message}.`, 'error', { key: 'keying' });
      return false;
    }
    if (!channels.length) {
      this.editor.notify(`Nothing to key: “${node.name}” is at rest (position 0, 0, rotation 0, scale 1, opacity 1) and has no animated channel. Shift+K keys every channel; each field’s key button in the inspector keys one.`, 'info', { key: 'keying' });
      return false;
    }
    if (doc !== this.doc) this.editor.apply(doc, all ? 'Key all channels' : 'Add key');
    this.editor.notify(`Keyed ${channels.map((c) => CHANNEL_NAMES[c]).join(', ')} at ${Number(this.time.toFixed(2))} s.`, 'info', { key: 'keying' });
    return true;
  }

  setAutoKey(on) { this.autoKey = !!on; this.emit({ autoKey: true }); }

  setLoop(on) { this.editor.apply(setAnimationProps(this.doc, { loop: !!on }), on ? 'Loop on' : 'Loop off'); }

  // --- keys -------------------------------------------------------------------------------------
  selectKeys(refs) {
    const seen = new Set();
    this.keySelection = refs.filter((r) => { const k = `${r.trackId}#${r.index}`; if (seen.has(k)) return false; seen.add(k); return true; });
    this.emit({ keys: true });
  }

  fixKeySelection() {
    const tracks = new Map(this.doc.animation.tracks.map((t) => [t.id, t]));
    const ok = this.keySelection.filter((r) => tracks.get(r.trackId)?.keys.length > r.index);
    if (ok.length !== this.keySelection.length) { this.keySelection = ok; this.emit({ keys: true }); }
  }

  deleteKeys() {
    if (!this.keySelection.length) return false;
    const n = this.keySelection.length;
    this.editor.apply(removeKeys(this.doc, this.keySelection), n > 1 ? 'Delete keys' : 'Delete key');
    this.selectKeys([]);
    return true;
  }

  /** Move the selected keys by dt seconds from `base` (a drag previews from its snapshot). */
  shiftedDoc(base, refs, dt) { return shiftKeys(base, refs, dt); }

  copyKeys() {
    if (!this.keySelection.length) return false;
    this.clipboard = copyKeys(this.doc, this.keySelection);
    this.editor.notify(`${this.keySelection.length} key${this.keySelection.length > 1 ? 's' : ''} copied.`);
    return true;
  }

  pasteKeys() {
    if (!this.clipboard) return false;
    const node = this.editor.selectedNode();
    let doc;
    try { doc = pasteKeys(this.doc, this.clipboard, this.time, node ? { node: node.id } : {}); } catch (err) {
      this.editor.notify(`The keys were not pasted: ${err.message}.`, 'error');
      return false;
    }
    this.editor.apply(doc, 'Paste keys');
    // The pasted keys become the selection, as in Blender and After Effects.
    const refs = [];
    for (const e of this.clipboard.keys) {
      const t = trackFor(this.doc, node?.id ?? e.node, e.channel);
      const i = t ? t.keys.findIndex((k) => Math.abs(k.time - (this.time + e.dt)) <= SAME_TIME) : -1;
      if (i >= 0) refs.push({ trackId: t.id, index: i });
    }
    this.selectKeys(refs);
    // Where they went, and how many lie past the end (kept, drawn past the end marker): issue 15.11.
    const times = this.clipboard.keys.map((e) => this.time + e.dt);
    const past = times.some((t) => t > this.duration + 1e-9);
    this.editor.notify(pasteMessage(times, this.time, this.duration), past ? 'warn' : 'info', { key: 'paste-keys' });
    return true;
  }

  trackFor(nodeId, channel) { return trackFor(this.doc, nodeId, channel); }

  on(fn) { this.listeners.add(fn); return () => this.listeners.delete(fn); }
  emit(what) { for (const fn of this.listeners) fn(what, this); }
}
