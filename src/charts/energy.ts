/** Spring's objective F (report eq. 6.23 with c_k, eq. 6.28 with the paper solver's penalty) per solver iteration on a log scale, redrawn as progress arrives. */
import { axisBottom, axisLeft, line, scaleLinear, scaleLog, select } from 'd3';
import type { ScaleLinear, ScaleLogarithmic } from 'd3';
import { formatNumber } from './format.ts';
import { watchWidth } from './width.ts';

/** One solver run: energy after each reported iteration. */
export interface EnergySeries {
  readonly name: string;
  readonly label?: string;
  readonly color: string;
  readonly iterations: ArrayLike<number>;
  readonly energies: ArrayLike<number>;
}

/** A horizontal reference line, e.g. Squad's energy on the same frames. */
export interface EnergyReference {
  readonly label: string;
  readonly color: string;
  readonly value: number;
}

export interface EnergyData {
  readonly series: readonly EnergySeries[];
  readonly references?: readonly EnergyReference[];
  /** The two lines shown while no run has a point (default: a prompt to add Spring). */
  readonly emptyNote?: readonly [string, string];
}

export interface EnergyChartOptions {
  readonly height?: number;
  readonly title?: string;
  /** As the velocity chart's: called instead of redrawing on a new width; the chart then never reads the layout. */
  readonly onResize?: () => void;
}

export interface EnergyChart {
  update(data: EnergyData): void;
  resize(): void;
  readonly svg: SVGSVGElement;
  dispose(): void;
}

const MARGIN = { top: 14, right: 16, bottom: 40, left: 62 };
const SVG_NS = 'http://www.w3.org/2000/svg';

/** Height of a label's box (12 px text and its descent), and its width per character (a 12 px UI font's average). */
const LABEL_H = 14;
const textWidth = (t: string) => 6.6 * t.length;
/** A box [x0, y0, x1, y1] and a segment [x0, y0, x1, y1] in the plot's coordinates. */
type Box = readonly [number, number, number, number];
type Seg = readonly [number, number, number, number];
const overlaps = (a: Box, b: Box) => a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
/** Whether a segment passes through a box (Liang–Barsky clipping of the segment against the box). */
function crosses(b: Box, s: Seg): boolean {
  let t0 = 0;
  let t1 = 1;
  const dx = s[2] - s[0];
  const dy = s[3] - s[1];
  for (const [p, q] of [[-dx, s[0] - b[0]], [dx, b[2] - s[0]], [-dy, s[1] - b[1]], [dy, b[3] - s[1]]] as const) {
    if (p === 0) {
      if (q < 0) return false;
      continue;
    }
    const r = q / p;
    if (p < 0) t0 = Math.max(t0, r);
    else t1 = Math.min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

/** Keeps only points a log axis can show: finite, positive energies at finite iterations. */
function positivePoints(s: EnergySeries): [number, number][] {
  const out: [number, number][] = [];
  const n = Math.min(s.iterations.length, s.energies.length);
  for (let i = 0; i < n; i++) {
    const it = s.iterations[i];
    const e = s.energies[i];
    if (Number.isFinite(it) && Number.isFinite(e) && e > 0) out.push([it, e]);
  }
  return out;
}

/** Draws the energy chart into `target` (an `<svg>`, or a container that receives one). */
export function createEnergyChart(target: HTMLElement | SVGSVGElement, opts: EnergyChartOptions = {}): EnergyChart {
  const height = opts.height ?? 200;
  const ownsSvg = !(target instanceof SVGSVGElement);
  const svgEl = ownsSvg ? (document.createElementNS(SVG_NS, 'svg') as SVGSVGElement) : (target as SVGSVGElement);
  if (ownsSvg) target.appendChild(svgEl);
  const svg = select(svgEl).attr('class', 'quat-chart quat-energy-chart').attr('role', 'img');
  svg.append('title').text(opts.title ?? 'Spring energy per iteration, log scale');
  // Hidden until the first draw places the axes and labels (they are created at the origin, on top of
  // each other; a widget's first draw can come some frames after it is shown, draw-gate.ts).
  const root = svg.append('g').attr('visibility', 'hidden');
  const gx = root.append('g').attr('class', 'axis axis-x');
  const gy = root.append('g').attr('class', 'axis axis-y');
  const xLabel = root.append('text').attr('class', 'axis-label').attr('text-anchor', 'middle').text('iteration');
  const yLabel = root.append('text').attr('class', 'axis-label').attr('text-anchor', 'middle').text('energy (log)');
  const refsG = root.append('g').attr('class', 'references');
  const linesG = root.append('g').attr('class', 'lines');
  const empty = root.append('text').attr('class', 'empty-note').attr('text-anchor', 'middle');

  let data: EnergyData = { series: [] };
  let lastAxes = '';

  /** The container's width (width.ts); absent when drawing into a given `<svg>`. */
  const size = ownsSvg ? watchWidth(target as HTMLElement, () => (opts.onResize ? opts.onResize() : draw())) : undefined;
  /** The width to draw at, or −1 while a caller-scheduled chart waits for its first width. */
  function measuredWidth(): number {
    if (!size) return Math.round(svgEl.clientWidth);
    if (opts.onResize) return size.known;
    return size.read();
  }

  function draw(): void {
    const measured = measuredWidth();
    if (measured < 0) return;
    const width = Math.max(200, measured || 400);
    svg.attr('width', width).attr('height', height).attr('viewBox', `0 0 ${width} ${height}`);
    root.attr('transform', `translate(${MARGIN.left},${MARGIN.top})`).attr('visibility', null);
    const w = width - MARGIN.left - MARGIN.right;
    const h = height - MARGIN.top - MARGIN.bottom;
    const pts = data.series.map(positivePoints);
    const refs = (data.references ?? []).filter((r) => Number.isFinite(r.value) && r.value > 0);
    let lo = Infinity;
    let hi = -Infinity;
    let itMax = 1;
    for (const p of pts) {
      for (const [it, e] of p) {
        if (e < lo) lo = e;
        if (e > hi) hi = e;
        if (it > itMax) itMax = it;
      }
    }
    for (const r of refs) {
      if (r.value < lo) lo = r.value;
      if (r.value > hi) hi = r.value;
    }
    if (!(lo <= hi)) {
      lo = 1e-3;
      hi = 1;
    }
    if (hi / lo < 10) {
      // A log axis with less than a decade reads poorly: widen it symmetrically.
      const mid = Math.sqrt(lo * hi);
      lo = mid / Math.sqrt(10);
      hi = mid * Math.sqrt(10);
    }
    const x = scaleLinear().domain([0, itMax]).range([0, w]).nice();
    const y = scaleLog().domain([lo, hi]).range([h, 0]).nice();
    const axesKey = `${w},${h},${x.domain().join(',')},${y.domain().join(',')}`;
    if (axesKey !== lastAxes) {
      lastAxes = axesKey;
      drawAxes(x, y, w, h);
    }
    drawData(x, y, w, pts, refs);
  }

  function drawAxes(x: ScaleLinear<number, number>, y: ScaleLogarithmic<number, number>, w: number, h: number): void {
    // Iterations are whole numbers: only integer ticks (a two-iteration solve gets 0, 1, 2).
    const xTicks = x.ticks(Math.max(2, Math.floor(w / 80))).filter((t) => Number.isInteger(t));
    gx.attr('transform', `translate(0,${h})`).call(axisBottom(x).tickValues(xTicks).tickFormat((d) => formatNumber(+d)));
    const decades = Math.log10(y.domain()[1] / y.domain()[0]);
    gy.call(
      axisLeft(y)
        .ticks(Math.max(2, Math.min(6, Math.floor(h / 32))))
        .tickFormat((d) => {
          const v = +d;
          // Label only decades (and 2, 5 within a short axis) so the log axis stays legible.
          const m = v / 10 ** Math.floor(Math.log10(v) + 1e-9);
          return Math.abs(m - 1) < 1e-6 || (decades < 2.5 && (Math.abs(m - 2) < 1e-6 || Math.abs(m - 5) < 1e-6)) ? formatNumber(v) : '';
        }),
    );
    xLabel.attr('x', w / 2).attr('y', h + 34);
    yLabel.attr('transform', `translate(${-50},${h / 2}) rotate(-90)`);
  }

  function drawData(x: ScaleLinear<number, number>, y: ScaleLogarithmic<number, number>, w: number, pts: [number, number][][], refs: EnergyReference[]): void {
    const h = y.range()[0];

    const path = line<[number, number]>()
      .digits(1)
      .x((p) => x(p[0]))
      .y((p) => y(p[1]));
    linesG
      .selectAll('path')
      .data(data.series.map((s, i) => ({ s, p: pts[i] })))
      .join('path')
      .attr('fill', 'none')
      .attr('stroke', (d) => d.s.color)
      .attr('stroke-width', 1.75)
      .attr('data-method', (d) => d.s.name)
      .attr('d', (d) => (d.p.length > 0 ? path(d.p) ?? '' : ''));
    // Each run ends in a dot, so a warm re-solve of one or two iterations (a line too short to see) is
    // still on the chart; such a short run also gets its value written beside the dot.
    const ends = data.series
      .map((s, i) => ({ s, p: pts[i] }))
      .filter((d) => d.p.length > 0)
      .map((d) => ({ s: d.s, last: d.p[d.p.length - 1], short: d.p.length <= 2 }));
    linesG
      .selectAll('circle')
      .data(ends)
      .join('circle')
      .attr('class', 'end')
      .attr('r', 3.5)
      .attr('fill', (d) => d.s.color)
      .attr('data-method', (d) => d.s.name)
      .attr('cx', (d) => x(d.last[0]))
      .attr('cy', (d) => y(d.last[1]));

    // The labels (the short runs' values and the dashed lines' names) go where they cover neither each
    // other nor any run's line: the first free place of a few, beside the dot or at either end of its line.
    const segments = pts.flatMap((p) => p.slice(1).map((q, k): Seg => [x(p[k][0]), y(p[k][1]), x(q[0]), y(q[1])]));
    for (const e of ends) segments.push([x(e.last[0]) - 4, y(e.last[1]), x(e.last[0]) + 4, y(e.last[1])]);
    const anyPoints = pts.some((p) => p.length > 0);
    const note = anyPoints ? [] : data.emptyNote ?? ['Add Spring to the methods', 'to watch its energy fall.'];
    // The note is placed first, at the height (middle, upper or lower quarter) farthest from every dashed
    // line, since each line's label goes just above or below it; the labels keep clear of the note.
    const noteW = Math.min(w, Math.max(0, ...note.map(textWidth)));
    const refYs = refs.map((r) => y(r.value));
    const noteY = [h / 2, h / 4, (3 * h) / 4].reduce(
      (best, c) => {
        const d = Math.min(Infinity, ...refYs.map((ry) => Math.abs(ry - c)));
        return d > best.d + 0.5 ? { c, d } : best;
      },
      { c: h / 2, d: -1 },
    ).c;
    const placed: Box[] = note.length > 0 ? [[(w - noteW) / 2, noteY - 16, (w + noteW) / 2, noteY + 20]] : [];
    const labels: { text: string; color: string; cls: string; at: Box }[] = [];
    const place = (text: string, color: string, cls: string, candidates: [number, number, 'start' | 'end'][]) => {
      const tw = textWidth(text);
      const boxes = candidates.map(([cx, cy, anchor]): Box => {
        const x0 = Math.max(0, Math.min(w - tw, anchor === 'end' ? cx - tw : cx));
        const y0 = Math.max(-MARGIN.top + 1, Math.min(h - LABEL_H, cy));
        return [x0, y0, x0 + tw, y0 + LABEL_H];
      });
      const free =
        boxes.find((b) => !placed.some((o) => overlaps(b, o)) && !segments.some((sg) => crosses(b, sg))) ??
        boxes.find((b) => !placed.some((o) => overlaps(b, o))) ??
        boxes[0];
      placed.push(free);
      labels.push({ text, color, cls, at: free });
    };
    for (const e of ends) {
      if (!e.short) continue;
      const [ex, ey] = [x(e.last[0]), y(e.last[1])];
      const text = `${e.s.label ?? e.s.name} ${formatNumber(e.last[1])}`;
      place(text, e.s.color, 'end-label', [[ex - 7, ey - LABEL_H - 2, 'end'], [ex - 7, ey + 3, 'end'], [ex + 7, ey - LABEL_H - 2, 'start'], [ex + 7, ey + 3, 'start']]);
    }
    for (const r of refs) {
      const ry = y(r.value);
      const above = ry - LABEL_H - 1;
      const below = ry + 2;
      place(`${r.label} ${formatNumber(r.value)}`, r.color, 'ref-label', [
        [w, above, 'end'], [w, below, 'end'], [0, above, 'start'], [0, below, 'start'], [w / 2, above, 'start'], [w / 2, below, 'start'],
        // A crowded level: one row further off.
        [w, above - LABEL_H, 'end'], [w, below + LABEL_H, 'end'], [0, above - LABEL_H, 'start'], [0, below + LABEL_H, 'start'],
      ]);
    }

    refsG
      .selectAll<SVGLineElement, EnergyReference>('line')
      .data(refs, (r) => r.label)
      .join('line')
      .attr('stroke-dasharray', '4 3')
      .attr('stroke-width', 1.25)
      .attr('x1', 0)
      .attr('x2', w)
      .attr('y1', (r) => y(r.value))
      .attr('y2', (r) => y(r.value))
      .attr('stroke', (r) => r.color);
    refsG
      .selectAll('text')
      .data(labels)
      .join('text')
      .attr('class', (d) => d.cls)
      .attr('x', (d) => d.at[0])
      .attr('y', (d) => d.at[3] - 3)
      .attr('fill', (d) => d.color)
      .text((d) => d.text);
    // Two short lines, so the note fits a narrow chart without running over the axes.
    empty.attr('x', w / 2).attr('y', noteY).selectAll('tspan')
      .data(note)
      .join('tspan').attr('x', w / 2).attr('dy', (_, i) => (i === 0 ? '-0.2em' : '1.3em')).text((d) => d);
  }

  // The height at once, so the page's layout does not move when the first draw comes.
  svg.attr('height', height);
  draw();

  return {
    svg: svgEl,
    update(next) {
      data = next;
      draw();
    },
    resize() {
      draw();
    },
    dispose() {
      size?.dispose();
      if (ownsSvg) svgEl.remove();
      else svg.selectAll('*').remove();
    },
  };
}
