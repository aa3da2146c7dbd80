// Keys past the end (issue 15, defect 11): counted, and said when pasted there or left there by a
// shorter duration; the lanes' fit reaches past the last key (timemap.js fitView { last }).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { lastKeyTime, keysPastEnd, pasteMessage, durationMessage } from '../../../../src/editor/timeline/pastend.js';

const doc = (duration, tracks) => ({ animation: { duration, fps: 30, tracks } });
const tr = (id, times) => ({ id, keys: times.map((time) => ({ time, value: 0 })) });

test('the last key and the keys past the end, over every track', () => {
  const d = doc(4, [tr('a', [0, 1, 4.5]), tr('b', [2, 4, 6]), tr('c', [])]);
  assert.equal(lastKeyTime(d), 6);
  assert.equal(keysPastEnd(d), 2, 'a key at the end itself is not past it');
  assert.equal(keysPastEnd(d, 1.5), 4);
  assert.equal(lastKeyTime(doc(4, [])), 0);
});

test('paste says how many keys it placed, where, and how many lie past the end', () => {
  assert.equal(pasteMessage([2.5, 3, 3.5, 4.25], 2.5, 4), 'Pasted 4 keys at 2.50 s; 1 lies past the end (4 s).');
  assert.equal(pasteMessage([3.9, 4.5, 5], 3.9, 4), 'Pasted 3 keys at 3.90 s; 2 lie past the end (4 s).');
  assert.equal(pasteMessage([1], 1, 4), 'Pasted 1 key at 1.00 s.');
  assert.equal(pasteMessage([4], 4, 4), 'Pasted 1 key at 4.00 s.', 'at the end is not past it');
});

test('a shorter duration says how many keys now lie past it; a longer one, or none past, says nothing', () => {
  const before = doc(4, [tr('a', [0, 1, 3]), tr('b', [2.5, 3.5])]);
  assert.equal(durationMessage(before, doc(2, before.animation.tracks)), '3 keys now lie past the end (2 s): kept, shown past the end marker, played only if the duration grows again.');
  assert.match(durationMessage(before, doc(3.2, before.animation.tracks)), /^1 key now lies past the end \(3\.2 s\)/);
  assert.equal(durationMessage(before, doc(3.6, before.animation.tracks)), null);
  assert.equal(durationMessage(doc(2, before.animation.tracks), doc(5, before.animation.tracks)), null);
});
