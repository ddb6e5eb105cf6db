/** The angular-velocity graph of report section 5.2: V(q_i) of eq. 5.1 against the frame index, one line per method. */
import { axisBottom, axisLeft, max, pointer, scaleLinear, select, symbolAsterisk } from 'd3';
import type { Selection } from 'd3';
import { decimateToPixels, linearMap, pixelLinePath } from './decimate.ts';
import { formatNumber } from './format.ts';
import { watchWidth } from './width.ts';

/** One method's velocity graph. */
export interface VelocitySeries {
  /** Method id, shown in the legend (use `label` for a display name). */
  readonly name: string;
  readonly label?: string;
  readonly color: string;
  /**
   * V(q_i) for i = 1..N−2 (report eq. 5.1: the first and last frames have no centred average and are
   * omitted, section 5.2), so `values[j]` belongs to frame j + 1.
   */
  readonly values: Float64Array | readonly number[];
  /** Frame index of each key frame; the interior keys are marked with asterisks as in the report. */
  readonly keyIndices: ArrayLike<number>;
}

/** A speed the curve is constrained to at a key (a prescribed angular velocity), in the units of V. */
export interface SpeedConstraint {
  readonly frame: number;
  /** The constrained V: |ω| Δt / 2 for a frame step Δt (a unit quaternion moves at half the rotation's speed). */
  readonly v: number;
  readonly label: string;
}

export interface VelocityData {
  readonly series: readonly VelocitySeries[];
  /** Constrained speeds, drawn as rings with a label (absent: none). */
  readonly constraints?: readonly SpeedConstraint[];
  /** Frame index of the playback cursor (0..N−1), or undefined for none. */
  readonly cursor?: number;
}

export interface VelocityChartOptions {
  /** Height in CSS pixels; the width follows the container. Default 240. */
  readonly height?: number;
  /** Accessible title of the figure. */
  readonly title?: string;
  /** The y axis's label (default V(qᵢ)); values may then be negative too, e.g. a difference of two velocities. */
  readonly yLabel?: string;
  /**
   * Called instead of redrawing when the container's width changes; the caller then redraws (`update`)
   * when it suits it (a widget spreads its charts' draws over frames: src/widgets/draw-gate.ts). With it
   * the chart never reads the layout itself, and draws nothing before the first width is reported.
   */
  readonly onResize?: () => void;
}

export interface VelocityChart {
  update(data: VelocityData): void;
  /** Moves only the playback cursor (cheap: called every animation frame). */
  setCursor(frame: number | undefined): void;
  /** Redraws at the container's current size. */
  resize(): void;
  /** The SVG element the chart draws into. */
  readonly svg: SVGSVGElement;
  dispose(): void;
}

const MARGIN = { top: 14, right: 16, bottom: 40, left: 58 };
/** Height of each further legend row (when the legend is wider than the plot). */
const LEGEND_ROW = 16;
const SVG_NS = 'http://www.w3.org/2000/svg';
/** d3's asterisk symbol (area 48) as line segments about the origin, to draw many in one path. */
const ASTERISK: [number, number, number, number][] = (() => {
  const segs: [number, number, number, number][] = [];
  let at: [number, number] = [0, 0];
  symbolAsterisk.draw(
    {
      moveTo: (px: number, py: number) => void (at = [px, py]),
      lineTo: (px: number, py: number) => {
        segs.push([at[0], at[1], px, py]);
        at = [px, py];
      },
      closePath: () => {},
    } as unknown as Parameters<typeof symbolAsterisk.draw>[0],
    48,
  );
  return segs;
})();

/**
 * The asterisk after its first point, in relative commands: the same for every asterisk, so each one
 * writes two numbers instead of twelve (200 keys on twelve lines are 2,376 asterisks to rewrite whenever
 * the scales change).
 */
const ASTERISK_TAIL = (() => {
  let d = '';
  let at = [ASTERISK[0][0], ASTERISK[0][1]];
  const n = (v: number) => String(Math.round(v * 100) / 100);
  ASTERISK.forEach(([x0, y0, x1, y1], k) => {
    if (k > 0) d += `m${n(x0 - at[0])},${n(y0 - at[1])}`;
    d += `l${n(x1 - x0)},${n(y1 - y0)}`;
    at = [x1, y1];
  });
  return d;
})();

/** Path data of one asterisk centred at (cx, cy): its first point to a tenth of a pixel, the rest relative. */
function asteriskAt(cx: number, cy: number): string {
  return `M${(cx + ASTERISK[0][0]).toFixed(1)},${(cy + ASTERISK[0][1]).toFixed(1)}${ASTERISK_TAIL}`;
}

let measureCtx: CanvasRenderingContext2D | null | undefined;

/**
 * A text measurer for the font `el` (on the page) is set in: a canvas measures from the computed style, read once
 * (reading it styles the page, and a legend filling in one method at a time would do so per method);
 * without a canvas, each text element's `getComputedTextLength` (which lays the page out first). Widths of
 * 0 mean unknown.
 */
function textMeasurer(el: SVGTextElement): (t: SVGTextElement, text: string) => number {
  try {
    measureCtx ??= document.createElement('canvas').getContext('2d');
    if (measureCtx) {
      const cs = getComputedStyle(el);
      const font = `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
      const ctx = measureCtx;
      return (_, text) => {
        ctx.font = font;
        return ctx.measureText(text).width;
      };
    }
  } catch {
    return () => 0;
  }
  return (t) => {
    try {
      return t.getComputedTextLength();
    } catch {
      return 0;
    }
  };
}

/** Draws the velocity graph into `target` (an `<svg>`, or a container that receives one). */
export function createVelocityChart(target: HTMLElement | SVGSVGElement, opts: VelocityChartOptions = {}): VelocityChart {
  const height = opts.height ?? 240;
  const ownsSvg = !(target instanceof SVGSVGElement);
  const svgEl = ownsSvg ? (document.createElementNS(SVG_NS, 'svg') as SVGSVGElement) : (target as SVGSVGElement);
  if (ownsSvg) target.appendChild(svgEl);
  const svg = select(svgEl).attr('class', 'quat-chart quat-velocity-chart').attr('role', 'img');
  svg.append('title').text(opts.title ?? 'Angular velocity V(qᵢ) against frame index');

  // Hidden until the first draw places the axes, labels and legend (created at the origin; see energy.ts).
  const root = svg.append('g').attr('visibility', 'hidden');
  const gx = root.append('g').attr('class', 'axis axis-x');
  const gy = root.append('g').attr('class', 'axis axis-y');
  const xLabel = root.append('text').attr('class', 'axis-label').attr('text-anchor', 'middle').text('frame i');
  const yLabel = root.append('text').attr('class', 'axis-label').attr('text-anchor', 'middle').text(opts.yLabel ?? 'V(qᵢ)');
  const plot = root.append('g').attr('class', 'plot');
  const linesG = plot.append('g').attr('class', 'lines');
  const marksG = plot.append('g').attr('class', 'key-marks');
  const constraintsG = plot.append('g').attr('class', 'speed-constraints');
  const cursorLine = plot.append('line').attr('class', 'cursor').attr('display', 'none');
  // In a container of its own, the playback cursor is an HTML line moved by a CSS transform: moving it
  // every animation frame then repaints nothing (an SVG line would repaint the whole chart each frame).
  const cursorDiv = ownsSvg ? document.createElement('div') : undefined;
  if (cursorDiv) {
    cursorDiv.className = 'chart-cursor';
    cursorDiv.hidden = true;
    cursorDiv.setAttribute('aria-hidden', 'true');
    (target as HTMLElement).append(cursorDiv);
  }
  /** The plot area's origin inside the container, measured at each draw. */
  let originX = 0;
  let originY = 0;
  const hoverLine = plot.append('line').attr('class', 'hover').attr('display', 'none');
  const legendG = root.append('g').attr('class', 'legend');
  const readout = root.append('text').attr('class', 'readout').attr('text-anchor', 'start');
  const overlay = plot.append('rect').attr('class', 'overlay').attr('fill', 'transparent');

  let data: VelocityData = { series: [] };
  let width = 0;
  const x = scaleLinear();
  const y = scaleLinear();
  let hoverFrame: number | undefined;
  let lastAxes = '';
  let lastLegend = '';
  let legendRows = 1;
  /** Label widths by text, each measured once (in the legend's one font). */
  const labelWidth = new Map<string, number>();
  let measure: ((t: SVGTextElement, text: string) => number) | undefined;

  function frameCount(): number {
    let n = 0;
    for (const s of data.series) n = Math.max(n, s.values.length + 2);
    return n;
  }

  /** The container's width and padding (width.ts); absent when drawing into a given `<svg>`. */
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
    width = Math.max(200, measured || 480);
    svg.attr('width', width).attr('height', height).attr('viewBox', `0 0 ${width} ${height}`);
    const w = width - MARGIN.left - MARGIN.right;
    // The legend first: a legend wider than the plot wraps into rows, and each further row takes
    // LEGEND_ROW of the plot's height (the rows stay above the plot, clear of the y axis's labels).
    const top = MARGIN.top + LEGEND_ROW * (drawLegend(w) - 1);
    root.attr('transform', `translate(${MARGIN.left},${top})`).attr('visibility', null);
    const h = height - top - MARGIN.bottom;
    const n = frameCount();
    let vmax = 0;
    let vmin = 0;
    for (const ser of data.series) {
      const v = ser.values;
      for (let j = 0; j < v.length; j++) {
        if (!Number.isFinite(v[j])) continue;
        if (v[j] > vmax) vmax = v[j];
        if (v[j] < vmin) vmin = v[j];
      }
    }
    for (const c of data.constraints ?? []) if (Number.isFinite(c.v) && c.v > vmax) vmax = c.v;
    x.domain([0, Math.max(1, n - 1)]).range([0, w]);
    y.domain([vmin * 1.08, vmax > 0 || vmin < 0 ? vmax * 1.08 : 1]).range([h, 0]).nice();
    // Axes only when the frame or the scales changed: a drag redraws the lines 30+ times a second.
    const axesKey = `${w},${h},${x.domain().join(',')},${y.domain().join(',')}`;
    if (axesKey !== lastAxes) {
      lastAxes = axesKey;
      const ticksX = Math.max(2, Math.floor(w / 80));
      gx.attr('transform', `translate(0,${h})`).call(axisBottom(x).ticks(ticksX).tickFormat((d) => formatNumber(+d)));
      gy.call(axisLeft(y).ticks(Math.max(2, Math.floor(h / 40))).tickFormat((d) => formatNumber(+d)));
      xLabel.attr('x', w / 2).attr('y', h + 34);
      yLabel.attr('transform', `translate(${-46},${h / 2}) rotate(-90)`);
    }
    overlay.attr('width', w).attr('height', h);

    // Each line at pixel resolution (decimate.ts): a few points per pixel column, however many frames.
    // A line's path is rebuilt only when its values or the scales changed (a Spring iterate changes one).
    // The scales as plain maps (the same numbers), for the 5,000 frames of each line.
    const px = linearMap(x);
    const py = linearMap(y);
    linesG
      .selectAll<SVGPathElement, VelocitySeries>('path')
      .data(data.series, (s) => (s as VelocitySeries).name)
      .join((enter) => enter.append('path').attr('fill', 'none').attr('stroke-width', 1.75))
      .each(function (s) {
        const el = this as SVGPathElement & { __drawn?: { values: unknown; scales: string; color: string } };
        const last = el.__drawn;
        if (last?.color !== s.color) el.setAttribute('stroke', s.color);
        if (el.getAttribute('data-method') !== s.name) el.setAttribute('data-method', s.name);
        if (last && last.values === s.values && last.scales === axesKey) return;
        const v = s.values;
        const toPx = (j: number) => px(j + 1);
        el.setAttribute('d', pixelLinePath(v, decimateToPixels(v, toPx), toPx, py));
        el.__drawn = { values: v, scales: axesKey, color: s.color };
      });

    // Interior key frames get an asterisk on each line (report 5.2); the ends are not in the graph. One
    // path per line holds all its asterisks (200 keys on 12 lines would be 2376 elements to lay out and
    // paint), rebuilt only when its line or the scales changed and rewritten only when a mark moved;
    // `data-marks` says how many it holds.
    marksG
      .selectAll<SVGPathElement, VelocitySeries>('path')
      .data(data.series, (s) => (s as VelocitySeries).name)
      .join((enter) => enter.append('path').attr('fill', 'none').attr('stroke-width', 1.5))
      .each(function (s) {
        const el = this as SVGPathElement & { __marks?: string; __color?: string; __drawn?: { values: VelocitySeries['values']; keys: VelocitySeries['keyIndices']; scales: string } };
        if (el.__color !== s.color) el.setAttribute('stroke', (el.__color = s.color));
        const last = el.__drawn;
        if (last && last.values === s.values && last.keys === s.keyIndices && last.scales === axesKey) return;
        el.__drawn = { values: s.values, keys: s.keyIndices, scales: axesKey };
        let d = '';
        let count = 0;
        for (let k = 1; k < s.keyIndices.length - 1; k++) {
          const f = s.keyIndices[k];
          const v = s.values[f - 1];
          if (!Number.isFinite(v)) continue;
          d += asteriskAt(x(f), y(v));
          count++;
        }
        if (el.__marks !== d) {
          el.__marks = d;
          el.setAttribute('d', d);
          el.setAttribute('data-marks', String(count));
        }
      });

    const rings = constraintsG
      .selectAll<SVGGElement, SpeedConstraint>('g.constraint')
      .data((data.constraints ?? []).filter((c) => Number.isFinite(c.v) && Number.isFinite(c.frame)))
      .join((enter) => {
        const g = enter.append('g').attr('class', 'constraint');
        g.append('circle').attr('r', 6).attr('fill', 'none').attr('stroke', '#d97a00').attr('stroke-width', 2);
        g.append('text').attr('x', 9).attr('y', -7).attr('font-size', 11).attr('fill', '#a05a00');
        return g;
      });
    rings.attr('transform', (c) => `translate(${x(c.frame)},${y(c.v)})`).attr('data-frame', (c) => c.frame).attr('data-v', (c) => c.v);
    rings.select('text').text((c) => c.label);

    if (cursorDiv) {
      // The SVG is the container's first block child: its origin is the container's padding corner.
      // (Padding read with the width: once per resize, not per draw.)
      const padding = size?.padding ?? [0, 0];
      originX = padding[0] + MARGIN.left;
      originY = padding[1] + top;
      cursorDiv.style.top = `${originY}px`;
      cursorDiv.style.height = `${h}px`;
    }
    placeCursor(cursorLine, data.cursor, h);
    placeCursor(hoverLine, hoverFrame, h);
    drawReadout();
  }

  /** Lays the legend out in right-aligned rows no wider than the plot (w); returns the number of rows. */
  function drawLegend(w: number): number {
    const legendKey = `${w}|${data.series.map((s) => `${s.name}:${s.color}:${s.label ?? ''}`).join('|')}`;
    if (legendKey === lastLegend) return legendRows;
    lastLegend = legendKey;
    const items = legendG
      .selectAll<SVGGElement, VelocitySeries>('g.item')
      .data(data.series, (s) => s.name)
      .join((enter) => {
        const g = enter.append('g').attr('class', 'item');
        g.append('line').attr('x1', 0).attr('x2', 18).attr('y1', 0).attr('y2', 0).attr('stroke-width', 2.5);
        g.append('text').attr('x', 23).attr('dy', '0.32em');
        return g;
      });
    items.select('line').attr('stroke', (s) => s.color);
    items.select('text').text((s) => s.label ?? s.name);
    // Lay out right-aligned in rows, measuring each label.
    const widths: number[] = [];
    items.each(function () {
      const t = (this as SVGGElement).querySelector('text') as SVGTextElement;
      const text = t.textContent ?? '';
      let tw = labelWidth.get(text);
      if (tw === undefined || tw === 0) {
        // The first label measured on the page fixes the font (before that, widths are guessed and retried).
        measure ??= t.isConnected ? textMeasurer(t) : undefined;
        tw = measure ? measure(t, text) : 0;
        if (!(tw > 0)) tw = text.length * 7;
        else labelWidth.set(text, tw);
      }
      widths.push(tw + 23 + 14);
    });
    // Greedy rows: an item starts a new row when it would run past the plot's left edge.
    const rowOf: number[] = [];
    const rowWidth: number[] = [0];
    for (const wi of widths) {
      const r = rowWidth.length - 1;
      if (rowWidth[r] > 0 && rowWidth[r] + wi > w) rowWidth.push(0);
      rowOf.push(rowWidth.length - 1);
      rowWidth[rowWidth.length - 1] += wi;
    }
    legendRows = rowWidth.length;
    const cursor = rowWidth.map(() => 0);
    items.attr('transform', (_, i) => {
      const r = rowOf[i]!;
      const xPos = Math.max(0, w - rowWidth[r]!) + cursor[r]!;
      cursor[r] += widths[i]!;
      return `translate(${xPos},${-2 - LEGEND_ROW * (legendRows - 1 - r)})`;
    });
    return legendRows;
  }

  function placeCursor(el: Selection<SVGLineElement, unknown, null, undefined>, frame: number | undefined, h: number): void {
    const none = frame === undefined || !Number.isFinite(frame) || data.series.length === 0;
    if (el === cursorLine && cursorDiv) {
      cursorDiv.hidden = none;
      if (!none) cursorDiv.style.transform = `translate3d(${(originX + x(frame)).toFixed(1)}px, 0, 0)`;
      return;
    }
    if (none) {
      el.attr('display', 'none');
      return;
    }
    const px = x(frame);
    el.attr('display', null).attr('x1', px).attr('x2', px).attr('y1', 0).attr('y2', h);
  }

  function drawReadout(): void {
    readout.selectAll('tspan').remove();
    if (hoverFrame === undefined || data.series.length === 0) return;
    const f = hoverFrame;
    // One value a line, at the left under the legend's row (which is right-aligned above the plot), so
    // the readout never runs into the legend however many methods are shown.
    readout.attr('x', 8).attr('y', 20);
    readout.append('tspan').attr('class', 'readout-frame').attr('x', 8).text(`frame ${f}`);
    for (const s of data.series) {
      const v = f >= 1 && f <= s.values.length ? s.values[f - 1] : NaN;
      readout
        .append('tspan')
        .attr('x', 8)
        .attr('dy', '1.25em')
        .attr('fill', s.color)
        .text(`${s.label ?? s.name} ${formatNumber(v)}`);
    }
  }

  function onMove(ev: PointerEvent): void {
    const n = frameCount();
    if (n < 3) return;
    const [mx] = pointer(ev, overlay.node());
    hoverFrame = Math.min(n - 2, Math.max(1, Math.round(x.invert(mx))));
    placeCursor(hoverLine, hoverFrame, y.range()[0]);
    drawReadout();
  }
  function onLeave(): void {
    hoverFrame = undefined;
    placeCursor(hoverLine, undefined, 0);
    drawReadout();
  }
  overlay.on('pointermove', onMove).on('pointerleave', onLeave);

  // The height at once, so the page's layout does not move when the first draw comes.
  svg.attr('height', height);
  draw();

  return {
    svg: svgEl,
    update(next) {
      data = next;
      draw();
    },
    setCursor(frame) {
      data = { ...data, cursor: frame };
      // Before the first draw the scales are not set: that draw places the cursor.
      if (width > 0) placeCursor(cursorLine, frame, y.range()[0]);
    },
    resize() {
      draw();
    },
    dispose() {
      size?.dispose();
      overlay.on('pointermove', null).on('pointerleave', null);
      cursorDiv?.remove();
      if (ownsSvg) svgEl.remove();
      else svg.selectAll('*').remove();
    },
  };
}
