// The animator's pure math: track values, poses of the scene and 2-D affine matrices. No DOM.
export { valueAt, extrapolateTime, bezierParameter } from './tracks.js';
export { poseAt, motionPath, worldMatrix, trackFor, channelValue, keyTimes, pathPoint, CHANNELS } from './pose.js';
export { identity, multiply, invert, apply, translate, rotate, scale, compose, cosSin } from './matrix.js';
