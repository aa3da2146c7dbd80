// Letters from fonts (issue 9): a pure module, no DOM. parseFont(buffer) reads TrueType, OpenType
// CFF and WOFF 1 files (a Promise for WOFF, see font.js); textToGlyphs / textToCurves lay out text
// as document curves.
export { parseFont, loadFont, FontError } from './font.js';
export { textToGlyphs, textToCurves } from './layout.js';
export { contoursToCurves } from './outline.js';
