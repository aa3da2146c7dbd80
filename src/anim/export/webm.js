// A WebM file (Matroska subset, https://www.webmproject.org/docs/container/) holding one video
// track of VP9 ("V_VP9") or VP8 ("V_VP8") frames from WebCodecs. Pure: encoded chunks in, byte
// chunks out. The whole file is laid out at finish(), so every size is known (no "unknown size"
// elements) and the file seeks at once:
//   EBML header (DocType "webm")
//   Segment
//     SeekHead   where Info, Tracks and Cues are (8-byte positions, so its size never changes)
//     Info       TimecodeScale 1,000,000 ns (timecodes are milliseconds), Duration, apps
//     Tracks     TrackEntry 1: video, CodecID, DefaultDuration = 1/fps, PixelWidth / Height,
//                Colour (matrix, range, transfer, primaries) when the encoder says which: Chrome's
//                encoder turns canvas RGB into *full-range* BT.709 YUV and the VP9 bitstream does
//                not say so, so without Colour players read it as limited range (dark reds clip)
//     Cluster*   Timecode + SimpleBlocks (track 1, 16-bit timecode relative to the cluster,
//                flags 0x80 on keyframes); a cluster starts at every keyframe (and before the
//                relative timecode would overflow), so each one decodes by itself
//     Cues       one CuePoint per cluster: its time and position in the Segment
// Positions in SeekHead and Cues count from the first byte of the Segment's data.
//   createWebmMuxer({ codec, width, height, fps, codecPrivate, colorSpace })
//     -> { add(chunk, metadata?), finish(duration) }   (chunk and metadata as WebCodecs gives them)
import { master, uint, float, string, binary, parts, idBytes, sizeOf, encodeChunks } from './ebml.js';

export const ID = Object.freeze({
  EBML: 0x1A45DFA3, EBMLVersion: 0x4286, EBMLReadVersion: 0x42F7, EBMLMaxIDLength: 0x42F2,
  EBMLMaxSizeLength: 0x42F3, DocType: 0x4282, DocTypeVersion: 0x4287, DocTypeReadVersion: 0x4285,
  Segment: 0x18538067,
  SeekHead: 0x114D9B74, Seek: 0x4DBB, SeekID: 0x53AB, SeekPosition: 0x53AC,
  Info: 0x1549A966, TimecodeScale: 0x2AD7B1, Duration: 0x4489, MuxingApp: 0x4D80, WritingApp: 0x5741,
  Tracks: 0x1654AE6B, TrackEntry: 0xAE, TrackNumber: 0xD7, TrackUID: 0x73C5, TrackType: 0x83,
  FlagLacing: 0x9C, CodecID: 0x86, CodecPrivate: 0x63A2, DefaultDuration: 0x23E383,
  Video: 0xE0, PixelWidth: 0xB0, PixelHeight: 0xBA,
  Colour: 0x55B0, MatrixCoefficients: 0x55B1, Range: 0x55B9, TransferCharacteristics: 0x55BA, Primaries: 0x55BB,
  Cluster: 0x1F43B675, Timecode: 0xE7, SimpleBlock: 0xA3,
  Cues: 0x1C53BB6B, CuePoint: 0xBB, CueTime: 0xB3, CueTrackPositions: 0xB7, CueTrack: 0xF7,
  CueClusterPosition: 0xF1,
});

// WebCodecs' VideoColorSpace names -> the code points of ITU-T H.273, which Matroska's Colour uses.
const MATRIX = { rgb: 0, bt709: 1, bt470bg: 5, smpte170m: 6, 'bt2020-ncl': 9 };
const PRIMARIES = { bt709: 1, bt470bg: 5, smpte170m: 6, bt2020: 9, smpte432: 12 };
const TRANSFER = { bt709: 1, smpte170m: 6, linear: 8, 'iec61966-2-1': 13, pq: 16, hlg: 18 };

/** The Colour element of a VideoColorSpaceInit, or null when it says nothing. */
export function colourElement(cs) {
  if (!cs) return null;
  const kids = [];
  if (cs.matrix in MATRIX) kids.push(uint(ID.MatrixCoefficients, MATRIX[cs.matrix]));
  if (cs.fullRange === true || cs.fullRange === false) kids.push(uint(ID.Range, cs.fullRange ? 2 : 1));
  if (cs.transfer in TRANSFER) kids.push(uint(ID.TransferCharacteristics, TRANSFER[cs.transfer]));
  if (cs.primaries in PRIMARIES) kids.push(uint(ID.Primaries, PRIMARIES[cs.primaries]));
  return kids.length ? master(ID.Colour, kids) : null;
}

const CODEC_IDS = Object.freeze({ vp9: 'V_VP9', vp8: 'V_VP8' });
const APP = 'Spline Studio';
const MAX_RELATIVE_MS = 32767; // a SimpleBlock's timecode is a signed 16-bit offset from its cluster

/** The SimpleBlock data of one frame: track number 1 (vint 0x81), int16 timecode, flags, frame. */
function simpleBlockHeader(relativeMs, keyframe) {
  const h = new Uint8Array(4);
  h[0] = 0x81;
  new DataView(h.buffer).setInt16(1, relativeMs);
  h[3] = keyframe ? 0x80 : 0x00;
  return h;
}

export function createWebmMuxer({ codec = 'V_VP9', width, height, fps, codecPrivate = null, colorSpace = null }) {
  if (!Object.values(CODEC_IDS).includes(codec)) throw new Error(`WebM holds VP8 or VP9 here, not "${codec}"`);
  if (!(width > 0 && height > 0 && Number.isInteger(width) && Number.isInteger(height))) throw new Error(`bad video size ${width} x ${height}`);
  if (!(fps > 0)) throw new Error(`bad frame rate ${fps}`);
  const frames = []; // { ms, keyframe, data }
  let lastMs = -Infinity;

  return {
    get count() { return frames.length; },
    /** One encoded frame: timestamp in microseconds (as WebCodecs gives it). */
    add({ data, timestamp, keyframe }, metadata = null) {
      // The encoder's first output describes the stream (colour space, codec description).
      const config = metadata?.decoderConfig;
      if (config?.colorSpace) colorSpace = config.colorSpace;
      const d = config?.description;
      if (d) codecPrivate = ArrayBuffer.isView(d) ? new Uint8Array(d.buffer, d.byteOffset, d.byteLength).slice() : new Uint8Array(d).slice();
      const ms = Math.round(timestamp / 1000);
      if (!frames.length && !keyframe) throw new Error('the first frame of a WebM file must be a keyframe');
      if (!(ms > lastMs)) throw new Error(`frame timestamps must increase (${ms} ms after ${lastMs} ms)`);
      lastMs = ms;
      frames.push({ ms, keyframe: !!keyframe, data });
    },
    /** The file's bytes, as chunks; `duration` in seconds (the end of the last frame). */
    finish(duration = frames.length / fps) {
      if (!frames.length) throw new Error('no frames to write');
      const header = master(ID.EBML, [
        uint(ID.EBMLVersion, 1), uint(ID.EBMLReadVersion, 1), uint(ID.EBMLMaxIDLength, 4),
        uint(ID.EBMLMaxSizeLength, 8), string(ID.DocType, 'webm'), uint(ID.DocTypeVersion, 4),
        uint(ID.DocTypeReadVersion, 2),
      ]);
      const info = master(ID.Info, [
        uint(ID.TimecodeScale, 1_000_000), float(ID.Duration, duration * 1000),
        string(ID.MuxingApp, APP), string(ID.WritingApp, APP),
      ]);
      const track = [
        uint(ID.TrackNumber, 1), uint(ID.TrackUID, 1), uint(ID.TrackType, 1), uint(ID.FlagLacing, 0),
        string(ID.CodecID, codec), uint(ID.DefaultDuration, Math.round(1e9 / fps)),
      ];
      if (codecPrivate?.length) track.push(binary(ID.CodecPrivate, codecPrivate));
      const colour = colourElement(colorSpace);
      track.push(master(ID.Video, [uint(ID.PixelWidth, width), uint(ID.PixelHeight, height), ...(colour ? [colour] : [])]));
      const tracks = master(ID.Tracks, [master(ID.TrackEntry, track)]);

      const clusters = [];
      for (const f of frames) {
        const cur = clusters[clusters.length - 1];
        if (!cur || f.keyframe || f.ms - cur.ms > MAX_RELATIVE_MS) {
          clusters.push({ ms: f.ms, children: [uint(ID.Timecode, f.ms)] });
        }
        const c = clusters[clusters.length - 1];
        c.children.push(parts(ID.SimpleBlock, [simpleBlockHeader(f.ms - c.ms, f.keyframe), f.data]));
      }
      const clusterEls = clusters.map((c) => master(ID.Cluster, c.children));

      const seekHead = (pos) => master(ID.SeekHead, [ID.Info, ID.Tracks, ID.Cues].map((id, i) => master(ID.Seek, [
        binary(ID.SeekID, idBytes(id)),
        uint(ID.SeekPosition, pos[i], 8),
      ])));
      const seekSize = sizeOf(seekHead([0, 0, 0])); // fixed: positions are 8-byte integers
      const infoAt = seekSize, tracksAt = infoAt + sizeOf(info);
      let p = tracksAt + sizeOf(tracks);
      const cuePoints = [];
      for (let i = 0; i < clusters.length; i++) {
        cuePoints.push(master(ID.CuePoint, [uint(ID.CueTime, clusters[i].ms),
          master(ID.CueTrackPositions, [uint(ID.CueTrack, 1), uint(ID.CueClusterPosition, p)])]));
        p += sizeOf(clusterEls[i]);
      }
      const cues = master(ID.Cues, cuePoints);
      const body = [seekHead([infoAt, tracksAt, p]), info, tracks, ...clusterEls, cues];
      const segment = { ...master(ID.Segment, body), sizeWidth: 8 };
      return [...encodeChunks(header), ...encodeChunks(segment)];
    },
  };
}
