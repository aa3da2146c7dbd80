// OKLab (src/anim/oklab.js) against its definition: Ottosson's published matrices and the
// published OKLab values of the sRGB primaries (CSS Color 4's sample code and culori give these
// digits from the same matrices), round trips to 1e-12, and mixing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { M1, M2, M1_INV, M2_INV, toLinear, fromLinear, linearToOklab, oklabToLinear, srgbToOklab, oklabToSrgb, parseHex, toHex, mixColours } from '../../../src/anim/oklab.js';

const near = (a, b, tol, what = '') => a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${what}[${i}] ${v} vs ${b[i]}`));

test('the sRGB primaries and white in OKLab are the published values to 1e-6', () => {
  near(linearToOklab([1, 0, 0]), [0.6279553606145516, 0.224863061065974, 0.1258462985307351], 1e-6, 'red');
  near(linearToOklab([0, 1, 0]), [0.8664396115356694, -0.2338875741879082, 0.1794984798967299], 1e-6, 'green');
  near(linearToOklab([0, 0, 1]), [0.4520137183853429, -0.032456984168764, -0.3115281476783751], 1e-6, 'blue');
  near(linearToOklab([1, 1, 1]), [1, 0, 0], 1e-6, 'white');
  near(linearToOklab([0, 0, 0]), [0, 0, 0], 0, 'black');
});

test('the inverse matrices are the exact inverses, and Ottosson\'s published ones to 1e-7 (each of his two was rounded on its own)', () => {
  const mul = (A, B) => Array.from({ length: 9 }, (_, k) => { const i = Math.floor(k / 3), j = k % 3; return A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j]; });
  near(mul(M1, M1_INV), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-14, 'M1 M1^-1');
  near(mul(M2, M2_INV), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-14, 'M2 M2^-1');
  // "A perceptual color space for image processing", the oklab_to_linear_srgb function.
  near(M2_INV, [1, 0.3963377774, 0.2158037573, 1, -0.1055613458, -0.0638541728, 1, -0.0894841775, -1.2914855480], 1e-7, 'M2^-1');
  near(M1_INV, [4.0767416621, -3.3077115913, 0.2309699292, -1.2684380046, 2.6097574011, -0.3413193965, -0.0041960863, -0.7034186147, 1.7076147010], 1e-7, 'M1^-1');
});

test('round trips return their colour to 1e-12', () => {
  let seed = 7;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  for (let n = 0; n < 2000; n++) {
    const c = [rnd(), rnd(), rnd()];
    near(oklabToLinear(linearToOklab(c)), c, 1e-12, 'linear');
    near(oklabToSrgb(srgbToOklab(c)), c, 1e-12, 'srgb');
    near([fromLinear(toLinear(c[0]))], [c[0]], 1e-12, 'transfer');
  }
});

test('hex colours parse and print, alpha only below 1', () => {
  assert.deepEqual(parseHex('#ff8000'), [1, 128 / 255, 0, 1]);
  assert.deepEqual(parseHex('#f80c'), [1, 136 / 255, 0, 204 / 255]);
  assert.equal(parseHex('red'), null);
  assert.equal(toHex([1, 0.5, 0, 1]), '#ff8000');
  assert.equal(toHex([0, 0, 0, 0.5]), '#00000080');
  assert.equal(toHex([1.2, -0.1, 0.5]), '#ff0080');
});

test('mixing: the ends exactly, the OKLab midpoint by the math, sRGB\'s own, alpha premultiplied', () => {
  assert.equal(mixColours('#ff0000', '#0000ff', 0), '#ff0000');
  assert.equal(mixColours('#ff0000', '#0000ff', 1), '#0000ff');
  const a = srgbToOklab([1, 0, 0]), b = srgbToOklab([0, 0, 1]);
  const mid = oklabToSrgb(a.map((v, i) => (v + b[i]) / 2));
  assert.equal(mixColours('#ff0000', '#0000ff', 0.5), toHex([...mid, 1]));
  assert.equal(mixColours('#ff0000', '#0000ff', 0.5, 'srgb'), '#800080');
  // Complementary red and cyan: sRGB passes through grey, OKLab keeps the lightness up and a hue.
  assert.equal(mixColours('#ff0000', '#00ffff', 0.5, 'srgb'), '#808080');
  const ok = parseHex(mixColours('#ff0000', '#00ffff', 0.5));
  assert.ok(ok[0] - ok[2] > 0.1, 'not grey');
  // A transparent end takes the other's colour (premultiplied), its alpha mixed linearly.
  assert.equal(mixColours('#ff000000', '#ff0000', 0.5), '#ff000080');
});
