// A time-series plot drawn as SVG whose vertical cursor marks a value of x, with the series'
// values there in the legend. Stacked panels share the x axis, each with its own y axis.
//
// spec: {title, x_label, x: [...], panels: [{y_label, min_span, series: [{name, y: [...]}]}]},
// min_span (optional) the least range of a panel's y axis, so that differences too small to
// matter (a solver's tolerance) are drawn flat rather than magnified to the panel's height.

import { interpolate } from './animation_map.js';
import { extent, formatNumber, linearScale, niceTicks, tickLabel } from './plot_scales.js';

const SVG = 'http://www.w3.org/2000/svg';
const WIDTH = 560;
const PANEL_HEIGHT = 150;
const MARGIN = { left: 58, right: 12, top: 26, bottom: 42, gap: 20 };
const COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf'];

function element(name, attributes, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, String(v));
  if (parent) parent.appendChild(e);
  return e;
}

function text(content, attributes, parent) {
  const t = element('text', attributes, parent);
  t.textContent = content;
  return t;
}

export class CursorPlot {
  /** Draws `spec` into `container` (a block element); the cursor starts at the first x. */
  constructor(container, spec) {
    this.spec = spec;
    const panels = spec.panels;
    const plotHeight = panels.length * PANEL_HEIGHT + (panels.length - 1) * MARGIN.gap;
    const height = MARGIN.top + plotHeight + MARGIN.bottom;
    this.svg = element('svg', {
      viewBox: `0 0 ${WIDTH} ${height}`,
      class: 'cursor-plot',
      role: 'img',
      'aria-label': spec.title,
    });
    container.appendChild(this.svg);
    text(spec.title, { x: WIDTH / 2, y: 18, 'text-anchor': 'middle', class: 'title' }, this.svg);

    const [x0, x1] = extent([spec.x]);
    const left = MARGIN.left;
    const right = WIDTH - MARGIN.right;
    this.xScale = linearScale(x0, x1, left, right);
    this.xRange = [x0, x1];
    this.readouts = [];

    panels.forEach((panel, p) => {
      const top = MARGIN.top + p * (PANEL_HEIGHT + MARGIN.gap);
      const bottom = top + PANEL_HEIGHT;
      const [y0, y1] = extent(panel.series.map((s) => s.y), panel.min_span ?? 0);
      const yScale = linearScale(y0, y1, bottom, top);
      const g = element('g', { class: 'panel' }, this.svg);
      element('rect', { x: left, y: top, width: right - left, height: PANEL_HEIGHT, class: 'frame' }, g);
      const yTicks = niceTicks(y0, y1, 4);
      for (const v of yTicks) {
        const y = yScale(v);
        element('line', { x1: left - 4, x2: right, y1: y, y2: y, class: 'grid' }, g);
        text(tickLabel(v, yTicks[1] - yTicks[0]), { x: left - 6, y: y + 4, 'text-anchor': 'end', class: 'tick' }, g);
      }
      const labelY = (top + bottom) / 2;
      text(panel.y_label, {
        x: 14, y: labelY, 'text-anchor': 'middle', class: 'axis-label',
        transform: `rotate(-90 14 ${labelY})`,
      }, g);
      panel.series.forEach((series, k) => {
        const colour = COLOURS[k % COLOURS.length];
        const points = [];
        spec.x.forEach((xv, i) => {
          const yv = series.y[i];
          if (Number.isFinite(xv) && Number.isFinite(yv)) {
            points.push(`${this.xScale(xv).toFixed(1)},${yScale(yv).toFixed(1)}`);
          }
        });
        element('polyline', { points: points.join(' '), fill: 'none', stroke: colour, class: 'series' }, g);
        const readout = text('', { x: left + 8, y: top + 16 + 15 * k, fill: colour, class: 'readout' }, g);
        this.readouts.push({ element: readout, name: series.name, y: series.y });
      });
    });

    const xAxisY = MARGIN.top + plotHeight;
    const xTicks = niceTicks(x0, x1, 6);
    for (const v of xTicks) {
      const x = this.xScale(v);
      element('line', { x1: x, x2: x, y1: xAxisY, y2: xAxisY + 4, class: 'grid' }, this.svg);
      text(tickLabel(v, xTicks[1] - xTicks[0]), { x, y: xAxisY + 18, 'text-anchor': 'middle', class: 'tick' }, this.svg);
    }
    text(spec.x_label, { x: (left + right) / 2, y: height - 6, 'text-anchor': 'middle', class: 'axis-label' }, this.svg);
    this.cursor = element('line', { x1: left, x2: left, y1: MARGIN.top, y2: xAxisY, class: 'cursor' }, this.svg);
    this.setCursor(x0);
  }

  /** Moves the cursor to `x` (clamped to the plotted range) and updates the legend's values. */
  setCursor(x) {
    const clamped = Math.min(this.xRange[1], Math.max(this.xRange[0], x));
    const px = this.xScale(clamped).toFixed(2);
    this.cursor.setAttribute('x1', px);
    this.cursor.setAttribute('x2', px);
    this.cursor.dataset.x = String(clamped);
    for (const r of this.readouts) {
      r.element.textContent = `${r.name}: ${formatNumber(interpolate(this.spec.x, r.y, clamped), 4)}`;
    }
  }
}
