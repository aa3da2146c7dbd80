// The shapes of a restored document, as JSDoc types for TypeScript's --checkJs (`npm run types`,
// jsconfig.json); no code. docs/format.md is the full description (and docs/schema.json the
// schema); these name the fields the public functions read, and allow the rest.

/** @import { Curve, Point } from '../splines/types.js' */

/**
 * @typedef {object} SceneNode a node of the scene (docs/format.md, Nodes)
 * @property {string} id
 * @property {string} name
 * @property {string | null} [parent]
 * @property {string[]} [curves] the ids of the curves it carries
 * @property {Point} [pivot]
 * @property {Point} translate
 * @property {number} rotate degrees
 * @property {Point} scale
 * @property {number} opacity
 * @property {boolean} [hidden]
 */
/**
 * @typedef {object} TrackKey
 * @property {number} time seconds
 * @property {number} value
 */
/**
 * @typedef {object} Track an animation track (docs/format.md, Tracks)
 * @property {string} id
 * @property {string} [node] the node it animates (a curve's channel names `curve` instead)
 * @property {string} channel
 * @property {string} type the interpolation: tracks.js's kinds
 * @property {string} [extrapolate]
 * @property {string} [curve] a path track's curve, or the curve a shape track morphs
 * @property {boolean} [orient] a path track: the node turns with the path
 * @property {Point} [offset] a path track: added to the point on the path
 * @property {TrackKey[]} keys
 */
/**
 * @typedef {object} SplineDocument what restore() returns (docs/format.md)
 * @property {'spline-studio'} format
 * @property {number} version
 * @property {string | null} [name]
 * @property {Curve[]} curves
 * @property {{ width: number, height: number, background: string, nodes: SceneNode[] }} scene
 * @property {{ duration: number, fps: number, loop: boolean, tracks: Track[] }} animation
 * @property {object | null} [reference]
 */

export {};
