import assert from 'node:assert/strict';
import test from 'node:test';

import { compareKeys, sortedOrder } from '../../src/sortable_table.js';

test('numbers sort by value, before text, and text in natural order', () => {
  assert.ok(compareKeys('9', '10') < 0);
  assert.ok(compareKeys('-1e3', '2') < 0);
  assert.ok(compareKeys('5', 'failed') < 0);
  assert.ok(compareKeys('case-2', 'case-10') < 0);
  assert.ok(compareKeys('', '1') > 0);
});

test('sortedOrder is stable and reverses for descending', () => {
  const keys = ['3', '1', 'x', '1', '2'];
  assert.deepEqual(sortedOrder(keys, true), [1, 3, 4, 0, 2]);
  assert.deepEqual(sortedOrder(keys, false), [2, 0, 4, 1, 3]);
});
