import assert from 'node:assert/strict';
import test from 'node:test';

import { extent, formatNumber, linearScale, niceTicks, tickLabel } from '../../src/plot_scales.js';

test('extent skips values that are not finite and widens a single value', () => {
  assert.deepEqual(extent([[3, NaN, -2], [Infinity, 7]]), [-2, 7]);
  assert.deepEqual(extent([[]]), [0, 1]);
  const [lo, hi] = extent([[10, 10]]);
  assert.ok(lo < 10 && hi > 10);
});

test('niceTicks covers the range with steps of 1, 2 or 5 times a power of ten', () => {
  for (const [lo, hi] of [[0, 1], [-3.7, 812], [36.9, 38.4], [0.001, 0.0047], [-1e5, 3e5]]) {
    const ticks = niceTicks(lo, hi, 5);
    assert.ok(ticks.length >= 2 && ticks.length <= 11, `${lo}..${hi}: ${ticks}`);
    assert.ok(ticks[0] >= lo - 1e-9 * Math.abs(hi - lo) && ticks.at(-1) <= hi + 1e-9 * Math.abs(hi - lo));
    const step = ticks[1] - ticks[0];
    const mantissa = step / Math.pow(10, Math.floor(Math.log10(step)));
    assert.ok([1, 2, 5, 10].some((m) => Math.abs(mantissa - m) < 1e-6), `step ${step}`);
    assert.ok(ticks[0] - lo < step * (1 + 1e-9) && hi - ticks.at(-1) < step * (1 + 1e-9));
  }
});

test('formatNumber rounds to significant digits and keeps small and large numbers readable', () => {
  assert.equal(formatNumber(37.123456), '37.12');
  assert.equal(formatNumber(0.000123456), '1.235e-4');
  assert.equal(formatNumber(1234567), '1.235e+6');
  assert.equal(formatNumber(-0.5), '-0.5');
  assert.equal(formatNumber(0), '0');
  assert.equal(formatNumber(NaN), 'NaN');
});

test('linearScale maps the ends of the domain onto the ends of the range', () => {
  const s = linearScale(2, 6, 100, 0);
  assert.equal(s(2), 100);
  assert.equal(s(6), 0);
  assert.equal(s(4), 50);
});

test('a least span widens a flat range about its middle and leaves a wider one alone', () => {
  const [lo, hi] = extent([[0.10001, 0.09999]], 0.04);
  assert.ok(Math.abs(lo - 0.08) < 1e-12 && Math.abs(hi - 0.12) < 1e-12, `${lo}, ${hi}`);
  assert.deepEqual(extent([[1, 3]], 0.04), [1, 3]);
});

test('tick labels carry the decimals their step needs', () => {
  assert.equal(tickLabel(0.25, 0.05), '0.25');
  assert.equal(tickLabel(0.2, 0.05), '0.20');
  assert.equal(tickLabel(37.1, 0.1), '37.1');
  assert.equal(tickLabel(1500, 500), '1500');
  assert.equal(tickLabel(-1e-17, 0.2), '0.0');
  const ticks = niceTicks(0.0999, 0.1001, 4);
  const labels = ticks.map((v) => tickLabel(v, ticks[1] - ticks[0]));
  assert.equal(new Set(labels).size, labels.length, `labels ${labels} repeat`);
});
