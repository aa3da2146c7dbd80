// The shapes of the curve math's values, as JSDoc types for TypeScript's --checkJs (`npm run
// types`, jsconfig.json); no code. Referenced as import('./types.js').Curve. docs/format.md is the
// full description of a curve and its keys.

/** @typedef {number[]} Point [x, y] (a handle vector or a Hermite rate is one too). */
/** @typedef {string} CurveType 'bezier', 'hermite', 'bspline' or 'catmull-rom' (kinds.js) */
/** @typedef {string} Continuity 'C0', 'G1', 'C1', 'G2' or 'C2': which a type allows is in kinds.js */
/**
 * @typedef {object} Key
 * @property {Point} p the key's point
 * @property {Point} [in] Bezier: the handle before p (a position); Hermite: the rate arriving
 * @property {Point} [out] Bezier: the handle after p (a position); Hermite: the rate leaving
 * @property {Continuity} [continuity]
 */
/**
 * @typedef {object} Curve
 * @property {string} [id]
 * @property {string} [name]
 * @property {CurveType} type
 * @property {boolean} [closed]
 * @property {Key[]} keys
 * @property {'uniform' | 'centripetal' | 'chordal'} [parameterization] Catmull-Rom only
 * @property {object} [style]
 */
/** @typedef {[Point, Point, Point, Point]} Bezier a cubic Bezier segment's control points [p0, p1, p2, p3] */
/** @typedef {number[]} Affine a 2D affine matrix [a, b, c, d, e, f]: x' = a x + c y + e, y' = b x + d y + f */
/** @typedef {{ min: Point, max: Point }} Box */
/** @typedef {{ size: number, magnitude: number }} Extent */
/**
 * @typedef {object} Basis one of bases.js's BASES (or a Catmull-Rom segment's own)
 * @property {string} id
 * @property {readonly number[]} matrix the 4x4 characteristic matrix M, row-major
 * @property {readonly string[]} roles
 * @property {string} type the curve type that uses it
 * @property {string} label
 * @property {number} degree
 * @property {number} size degree + 1
 * @property {readonly number[]} inverse M^-1
 * @property {boolean} interpolating
 * @property {string} continuity the type's default key continuity
 * @property {readonly string[]} keyContinuity the continuities a key may have
 */
/**
 * @typedef {object} Comb combSamples' record (Float64Arrays)
 * @property {number} count
 * @property {Float64Array} x
 * @property {Float64Array} y
 * @property {Float64Array} nx
 * @property {Float64Array} ny
 * @property {Float64Array} k signed curvature (NaN where the speed is 0)
 * @property {Int32Array} segmentStart the first sample of each segment
 */
/**
 * @typedef {object} Compiled compile()'s packed coefficients
 * @property {number} count the number of segments
 * @property {Float64Array<ArrayBuffer>} coef per segment [ax bx cx dx ay by cy dy], highest power first
 * @property {Point} first the first key's point (a one-key curve is that point)
 */
/** @typedef {{ moveTo(x: number, y: number): void, lineTo(x: number, y: number): void, bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void, closePath(): void }} PathSink a CanvasRenderingContext2D or a Path2D or a PathRecorder */

export {};
