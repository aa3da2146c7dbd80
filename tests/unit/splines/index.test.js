// The public face of the spline core: the names that the issue fixes and other modules rely on.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as splines from '../../../src/splines/index.js';

test('index re-exports every name of the contract, each a function (BASES a frozen table)', () => {
  const functions = ['pointAt', 'tangentAt', 'sample', 'toBeziers', 'convert', 'length', 'pointAtLength', 'uAtLength',
    'nearest', 'bounds', 'insertKey', 'split', 'setContinuity', 'fromPathData', 'toPathData'];
  for (const name of functions) assert.equal(typeof splines[name], 'function', name);
  assert.ok(Object.isFrozen(splines.BASES));
  assert.deepEqual(Object.keys(splines.BASES), ['hermite', 'bezier', 'bspline', 'catmullRom']);
});
