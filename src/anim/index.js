// The runtime's pure evaluation: track values and poses of the scene. No DOM. (The 2-D affine
// matrices are matrix.js's own; import them from there.)
export { valueAt, extrapolateTime } from './tracks.js';
export { poseAt, motionPath, worldMatrix, trackFor, channelValue, keyTimes, pathPoint, CHANNELS } from './pose.js';
