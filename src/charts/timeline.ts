/**
 * The timeline of keys: a time axis from the first key's time to the last's, one mark per key (a
 * diamond, orange when selected; "ω" above a key with a prescribed angular velocity, "tcb" above one
 * with tension/continuity/bias), and the playback cursor. Drawing and hit-testing only: the widget
 * turns drags into key times.
 */
import { axisBottom, scaleLinear, select } from 'd3';
import { formatNumber } from './format.ts';

export interface TimelineKey {
  readonly t: number;
  /** Text inside the mark (the key's number, 1-based). */
  readonly label: string;
  readonly omega: boolean;
  readonly tcb: boolean;
}

export interface TimelineData {
  readonly keys: readonly TimelineKey[];
  readonly selected: number;
  /** Time of the playback cursor; absent for none. */
  readonly cursor?: number;
  /** Axis label, e.g. "time t" or "frame (no key times)". */
  readonly axisLabel: string;
}

export interface TimelineChart {
  update(data: TimelineData): void;
  /** Moves only the cursor (cheap; called every played frame). */
  setCursor(t: number | undefined): void;
  /** The time under a client x coordinate (not clamped). */
  timeAt(clientX: number): number;
  /** The key whose mark is within `radiusPx` of the client point (x distance), or −1. */
  keyAt(clientX: number, radiusPx?: number): number;
  /** Client x of time t. */
  clientX(t: number): number;
  /** Client coordinates of key i's mark, or null. */
  clientPointOfKey(i: number): { x: number; y: number } | null;
  readonly svg: SVGSVGElement;
  dispose(): void;
}

const MARGIN = { top: 30, right: 18, bottom: 34, left: 18 };
const HEIGHT = 100;
const SVG_NS = 'http://www.w3.org/2000/svg';

/** Draws the timeline into `target`, following its width. */
export function createTimelineChart(target: HTMLElement): TimelineChart {
  const svgEl = document.createElementNS(SVG_NS, 'svg') as SVGSVGElement;
  target.append(svgEl);
  const svg = select(svgEl).attr('class', 'quat-chart quat-timeline').attr('height', HEIGHT);
  const root = svg.append('g').attr('transform', `translate(${MARGIN.left},${MARGIN.top})`);
  const track = root.append('line').attr('class', 'track').attr('stroke', '#9aa3b1').attr('stroke-width', 2);
  const gx = root.append('g').attr('class', 'axis axis-x');
  const label = root.append('text').attr('class', 'axis-label').attr('text-anchor', 'middle');
  const cursor = root.append('line').attr('class', 'cursor').attr('stroke', '#222').attr('stroke-width', 1.5).attr('stroke-dasharray', '3 2');
  const marks = root.append('g').attr('class', 'keys');
  const x = scaleLinear();
  let data: TimelineData = { keys: [], selected: -1, axisLabel: '' };
  let width = 0;
  const trackY = (HEIGHT - MARGIN.top - MARGIN.bottom) / 2;

  function draw(): void {
    width = Math.max(160, Math.round(target.clientWidth) || 480);
    svg.attr('width', width).attr('viewBox', `0 0 ${width} ${HEIGHT}`);
    const w = width - MARGIN.left - MARGIN.right;
    const ts = data.keys.map((k) => k.t);
    const lo = ts.length > 0 ? ts[0] : 0;
    const hi = ts.length > 1 ? ts[ts.length - 1] : lo + 1;
    x.domain([lo, hi > lo ? hi : lo + 1]).range([0, w]);
    const axisY = HEIGHT - MARGIN.top - MARGIN.bottom;
    gx.attr('transform', `translate(0,${axisY})`).call(axisBottom(x).ticks(Math.max(2, Math.floor(w / 70))).tickFormat((d) => formatNumber(+d)));
    label.attr('x', w / 2).attr('y', axisY + 30).text(data.axisLabel);
    track.attr('x1', 0).attr('x2', w).attr('y1', trackY).attr('y2', trackY);
    const g = marks
      .selectAll<SVGGElement, TimelineKey>('g.key')
      .data(data.keys)
      .join((enter) => {
        const e = enter.append('g').attr('class', 'key');
        e.append('path').attr('d', 'M0,-11L9,0L0,11L-9,0Z').attr('stroke', '#23262d').attr('stroke-width', 1.5);
        e.append('text').attr('class', 'num').attr('text-anchor', 'middle').attr('dy', '0.35em').attr('font-size', 11);
        e.append('text').attr('class', 'omega').attr('text-anchor', 'middle').attr('y', -15).attr('font-size', 12).text('ω');
        e.append('text').attr('class', 'tcb').attr('text-anchor', 'middle').attr('font-size', 11).text('tcb');
        return e;
      });
    g.attr('transform', (k) => `translate(${x(k.t).toFixed(1)},${trackY})`).attr('data-key', (_, i) => i);
    g.select('path').attr('fill', (_, i) => (i === data.selected ? '#ffb000' : '#ffffff'));
    g.select('text.num').text((k) => k.label);
    g.select('text.omega').attr('display', (k) => (k.omega ? null : 'none'));
    g.select('text.tcb').attr('display', (k) => (k.tcb ? null : 'none')).attr('y', (k) => (k.omega ? -28 : -15));
    placeCursor();
  }

  function placeCursor(): void {
    const c = data.cursor;
    if (c === undefined || !Number.isFinite(c) || data.keys.length === 0) {
      cursor.attr('display', 'none');
      return;
    }
    const px = x(c);
    cursor.attr('display', null).attr('x1', px).attr('x2', px).attr('y1', trackY - 16).attr('y2', trackY + 16);
  }

  const ro = typeof ResizeObserver !== 'undefined' ? new ResizeObserver(() => draw()) : undefined;
  ro?.observe(target);
  draw();

  const left = () => svgEl.getBoundingClientRect().left + MARGIN.left;
  return {
    svg: svgEl,
    update(next) {
      data = next;
      draw();
    },
    setCursor(t) {
      data = { ...data, cursor: t };
      placeCursor();
    },
    timeAt: (clientX) => x.invert(clientX - left()),
    clientX: (t) => left() + x(t),
    clientPointOfKey(i) {
      const k = data.keys[i];
      if (!k) return null;
      const r = svgEl.getBoundingClientRect();
      return { x: r.left + MARGIN.left + x(k.t), y: r.top + MARGIN.top + trackY };
    },
    keyAt(clientX, radiusPx = 14) {
      const px = clientX - left();
      let best = -1;
      let bestD = radiusPx;
      data.keys.forEach((k, i) => {
        const d = Math.abs(x(k.t) - px);
        // Ties (keys a pixel apart) go to the selected key, so it can be dragged off its neighbour.
        if (d < bestD || (d === bestD && i === data.selected)) {
          best = i;
          bestD = d;
        }
      });
      return best;
    },
    dispose() {
      ro?.disconnect();
      svgEl.remove();
    },
  };
}
