// Axes of the cursor plot: extents, round tick values and their labels.

/**
 * [min, max] of the finite values of all arrays, widened about its middle to at least `minSpan`;
 * [0, 1] when there are none.
 */
export function extent(arrays, minSpan = 0) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const a of arrays) {
    for (const v of a) {
      if (Number.isFinite(v)) {
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
    }
  }
  if (lo > hi) return [0, 1];
  if (hi - lo < minSpan) {
    const middle = 0.5 * (lo + hi);
    return [middle - 0.5 * minSpan, middle + 0.5 * minSpan];
  }
  if (lo === hi) {
    const pad = lo === 0 ? 1 : Math.abs(lo) * 0.05;
    return [lo - pad, hi + pad];
  }
  return [lo, hi];
}

/** About `count` ticks at 1, 2 or 5 times a power of ten that cover [lo, hi]. */
export function niceTicks(lo, hi, count = 5) {
  const raw = (hi - lo) / Math.max(1, count);
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw) ?? 10 * power;
  const first = Math.ceil(lo / step - 1e-9) * step;
  const ticks = [];
  for (let v = first; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return ticks;
}

/** A tick's label: as many decimals as the step between ticks needs, no more. */
export function tickLabel(v, step) {
  const decimals = Math.min(10, Math.max(0, -Math.floor(Math.log10(step) + 1e-9)));
  const text = v.toFixed(decimals);
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}

/** A number rounded for reading: `digits` significant digits, no exponent between 1e-3 and 1e6. */
export function formatNumber(v, digits = 4) {
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  const magnitude = Math.abs(v);
  if (magnitude >= 1e6 || magnitude < 1e-3) return v.toExponential(digits - 1);
  return String(Number(v.toPrecision(digits)));
}

/** The linear map from [d0, d1] onto [r0, r1]. */
export function linearScale(d0, d1, r0, r1) {
  const k = d1 !== d0 ? (r1 - r0) / (d1 - d0) : 0;
  return (v) => r0 + (v - d0) * k;
}
