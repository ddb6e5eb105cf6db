/** Spring's objective F (report eq. 6.23 with c_k, eq. 6.28 with the paper solver's penalty) per solver iteration on a log scale, redrawn as progress arrives. */
import { axisBottom, axisLeft, line, scaleLinear, scaleLog, select } from 'd3';
import type { ScaleLinear, ScaleLogarithmic } from 'd3';
import { formatNumber } from './format.ts';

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
}

export interface EnergyChartOptions {
  readonly height?: number;
  readonly title?: string;
}

export interface EnergyChart {
  update(data: EnergyData): void;
  resize(): void;
  readonly svg: SVGSVGElement;
  dispose(): void;
}

const MARGIN = { top: 14, right: 16, bottom: 40, left: 62 };
const SVG_NS = 'http://www.w3.org/2000/svg';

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
  const root = svg.append('g');
  const gx = root.append('g').attr('class', 'axis axis-x');
  const gy = root.append('g').attr('class', 'axis axis-y');
  const xLabel = root.append('text').attr('class', 'axis-label').attr('text-anchor', 'middle').text('iteration');
  const yLabel = root.append('text').attr('class', 'axis-label').attr('text-anchor', 'middle').text('energy (log)');
  const refsG = root.append('g').attr('class', 'references');
  const linesG = root.append('g').attr('class', 'lines');
  const empty = root.append('text').attr('class', 'empty-note').attr('text-anchor', 'middle');

  let data: EnergyData = { series: [] };
  let lastAxes = '';

  /**
   * The container's width, read once and then again only when the ResizeObserver reports a change:
   * reading clientWidth on every draw forces a synchronous layout when other widgets have just
   * written to the page, which a drag does every frame.
   */
  let knownWidth = -1;
  function measuredWidth(): number {
    if (knownWidth <= 0 || !ro) knownWidth = Math.round(ownsSvg ? (target as HTMLElement).clientWidth : svgEl.clientWidth);
    return knownWidth;
  }

  function draw(): void {
    const width = Math.max(200, measuredWidth() || 400);
    svg.attr('width', width).attr('height', height).attr('viewBox', `0 0 ${width} ${height}`);
    root.attr('transform', `translate(${MARGIN.left},${MARGIN.top})`);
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
    gx.attr('transform', `translate(0,${h})`).call(axisBottom(x).ticks(Math.max(2, Math.floor(w / 80))).tickFormat((d) => formatNumber(+d)));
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

    const ref = refsG
      .selectAll<SVGGElement, EnergyReference>('g')
      .data(refs, (r) => r.label)
      .join((enter) => {
        const g = enter.append('g');
        g.append('line').attr('stroke-dasharray', '4 3').attr('stroke-width', 1.25);
        g.append('text').attr('text-anchor', 'end').attr('dy', '-0.3em');
        return g;
      });
    ref.select('line').attr('x1', 0).attr('x2', w).attr('y1', (r) => y(r.value)).attr('y2', (r) => y(r.value)).attr('stroke', (r) => r.color);
    ref.select('text').attr('x', w).attr('y', (r) => y(r.value)).attr('fill', (r) => r.color).text((r) => `${r.label} ${formatNumber(r.value)}`);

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
    const anyPoints = pts.some((p) => p.length > 0);
    // Two short lines, so the note fits a narrow chart without running over the axes.
    empty.attr('x', w / 2).attr('y', h / 2).selectAll('tspan')
      .data(anyPoints ? [] : ['Add Spring to the methods', 'to watch its energy fall.'])
      .join('tspan').attr('x', w / 2).attr('dy', (_, i) => (i === 0 ? '-0.2em' : '1.3em')).text((d) => d);
  }

  const ro = ownsSvg && typeof ResizeObserver !== 'undefined' ? new ResizeObserver(() => {
        knownWidth = -1;
        draw();
      }) : undefined;
  ro?.observe(target as HTMLElement);
  draw();

  return {
    svg: svgEl,
    update(next) {
      data = next;
      draw();
    },
    resize() {
      knownWidth = -1;
      draw();
    },
    dispose() {
      ro?.disconnect();
      if (ownsSvg) svgEl.remove();
      else svg.selectAll('*').remove();
    },
  };
}
