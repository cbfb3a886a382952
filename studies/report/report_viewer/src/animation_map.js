// Where the plot's cursor stands for a time of the animation.
//
// A map is {period_s, anim_s, x}: the animation time is first wrapped into [0, period_s) when the
// plotted series covers one cycle of a looping motion (a gait's stride shown for several strides),
// then carried through the piecewise-linear knots anim_s -> x (seconds of animation to the plot's
// x unit: seconds, or kilometres of a march shown gait by gait).

/** Index i of the interval [xs[i], xs[i+1]] that holds v, clamped to the ends; xs ascending. */
export function intervalIndex(xs, v) {
  if (xs.length < 2 || v <= xs[0]) return 0;
  if (v >= xs[xs.length - 1]) return xs.length - 2;
  let lo = 0;
  let hi = xs.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= v) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** ys at v by linear interpolation over ascending xs, held constant beyond the ends. */
export function interpolate(xs, ys, v) {
  if (xs.length === 0) return NaN;
  if (xs.length === 1 || v <= xs[0]) return ys[0];
  if (v >= xs[xs.length - 1]) return ys[ys.length - 1];
  const i = intervalIndex(xs, v);
  const span = xs[i + 1] - xs[i];
  const f = span > 0 ? (v - xs[i]) / span : 0;
  return ys[i] + f * (ys[i + 1] - ys[i]);
}

/** The plot's x for animation time t_s under `map`. */
export function cursorX(map, t_s) {
  let t = t_s;
  if (map.period_s > 0) {
    t = t % map.period_s;
    if (t < 0) t += map.period_s;
  }
  return interpolate(map.anim_s, map.x, t);
}

/** The text of the caption [{start_s, end_s, text}] that holds animation time t_s; "" if none. */
export function captionAt(captions, t_s) {
  const found = captions.find((c) => t_s >= c.start_s && t_s <= c.end_s);
  return found ? found.text : '';
}
