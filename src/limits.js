// The document's size limits, in one leaf module that imports nothing: restore() checks them
// (src/doc/readers.js re-exports them), every command that adds things checks them, and the
// font reader (src/fonts) bounds its layout by them without depending on the document layer.
export const LIMITS = Object.freeze({
  maxInputBytes: 64 * 1024 * 1024, // UTF-8 bytes of a string input
  maxCurves: 10_000,
  maxKeys: 200_000, // per curve and per track
  maxNodes: 10_000,
  maxTracks: 70_000, // at most one per (node, channel): 7 channels of every node
  maxSceneSize: 16_384, // scene.width and scene.height, integers from 1
  maxMagnitude: 1e9, // of every coordinate, handle and rate
  maxIdLength: 64,
  maxNameLength: 200,
  maxWidth: 1000,
  maxDuration: 3600, // seconds; also the largest magnitude of a key time
  minFps: 1,
  maxFps: 240,
  maxDashes: 64, // entries of style.dash
  maxReferenceChars: 3 * 1024 * 1024, // the reference image's data URL
});
