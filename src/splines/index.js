// The spline core: pure functions over the plain curve objects of the document. No DOM.
export { BASES, CURVE_TYPES, BASIS_OF_TYPE, changeOfBasis, coefficients, weights, invert, multiply } from './bases.js';
export { structure, segmentCount, geometry, compile, locate, segmentsOfKey, segmentBasis, segmentIntervals } from './segments.js';
export { PARAMETERIZATIONS, PARAMETERIZATION_LABELS } from './parameterization.js';
export { pointAt, tangentAt, curvatureVectorAt, segmentAt, sample } from './evaluate.js';
export { toBeziers, segmentBezier, deCasteljau, bezierPart } from './bezier.js';
export { convert, convertSteps } from './convert.js';
export { curvatureAt, curvatureOf, inflections, bezierInflections, combSamples, combOfSamples, combTips, maxCurvature } from './comb.js';
export { length, segmentLength, lengthTable, pointAtLength, uAtLength } from './measure.js';
export { segmentArcLengths, curveArcLengths, equalLengthParameters } from './arclength.js';
export { nearest, boxOf } from './nearest.js';
export { bounds, segmentBounds } from './bounds.js';
export { insertKey, split, setContinuity, reverse, deleteKey, moveKey, moveHandle } from './edit.js';
export { handles, handlePositions, makeKey, enforce, classify, SMOOTH, HAS_HANDLES } from './keys.js';
export { drawCurve, drawSegments, PathRecorder } from './path.js';
export { fromPathData, toPathData, parsePathData, curveToPathData } from './svgpath.js';
export { EXACT, ROUNDING, extentOfCurve, extentOfPoints, toleranceOf, roundingOf } from './tolerance.js';
export { IDENTITY, multiplyAffine, invertAffine, applyAffine, applyLinear, affineScale, isIdentity, transformCurve } from './affine.js';
