import assert from 'node:assert/strict';
import test from 'node:test';

import { captionAt, cursorX, interpolate, intervalIndex } from '../../src/animation_map.js';

test('intervalIndex finds the interval holding a value and clamps to the ends', () => {
  const xs = [0, 1, 2, 4];
  assert.equal(intervalIndex(xs, -1), 0);
  assert.equal(intervalIndex(xs, 0.5), 0);
  assert.equal(intervalIndex(xs, 1), 1);
  assert.equal(intervalIndex(xs, 3.9), 2);
  assert.equal(intervalIndex(xs, 9), 2);
});

test('interpolate is exact on a straight line and holds the ends', () => {
  const xs = [0, 0.5, 2, 3];
  const ys = xs.map((x) => 3 * x - 1);
  for (const v of [0, 0.1, 0.5, 1.7, 2.9]) assert.ok(Math.abs(interpolate(xs, ys, v) - (3 * v - 1)) < 1e-12);
  assert.equal(interpolate(xs, ys, -5), -1);
  assert.equal(interpolate(xs, ys, 10), 8);
  assert.ok(Number.isNaN(interpolate([], [], 1)));
});

test('a periodic map wraps the animation time onto one cycle of the plotted series', () => {
  const stride = { period_s: 1.2, anim_s: [0, 1.2], x: [0.3, 1.5] };
  assert.ok(Math.abs(cursorX(stride, 0.2) - 0.5) < 1e-12);
  assert.ok(Math.abs(cursorX(stride, 1.4) - 0.5) < 1e-12);
  assert.ok(Math.abs(cursorX(stride, 3 * 1.2 + 0.6) - 0.9) < 1e-9);
  assert.ok(Math.abs(cursorX(stride, -0.2) - 1.3) < 1e-12);
});

test('a march map carries each gait shown onto the stretch of the route it was walked', () => {
  // Two gaits of 2 s each in the animation: the first walked from 0 to 5 km, the second 5 to 12.
  const march = { period_s: 0, anim_s: [0, 2, 2, 4], x: [0, 5, 5, 12] };
  assert.equal(cursorX(march, 0), 0);
  assert.ok(Math.abs(cursorX(march, 1) - 2.5) < 1e-12);
  assert.ok(Math.abs(cursorX(march, 3) - 8.5) < 1e-12);
  assert.equal(cursorX(march, 4), 12);
});

test('the caption is the one of the part of the animation playing, none in a gap', () => {
  const captions = [
    { start_s: 0, end_s: 2, text: 'km 0 to 5, walked with gaits/00' },
    { start_s: 2.001, end_s: 4, text: 'km 5 to 12, walked with gaits/01' },
  ];
  assert.equal(captionAt(captions, 0), captions[0].text);
  assert.equal(captionAt(captions, 1.5), captions[0].text);
  assert.equal(captionAt(captions, 3), captions[1].text);
  assert.equal(captionAt(captions, 2.0005), '');
  assert.equal(captionAt([], 1), '');
});
