/**
 * The timeline of keys: a time axis from the first key's time to the last's, one mark per key (a
 * diamond, orange when selected; "ω" above a key with a prescribed angular velocity, "tcb" above one
 * with tension/continuity/bias), and the playback cursor. Drawing and hit-testing only: the widget
 * turns drags into key times.
 */
import { axisBottom, scaleLinear, select } from 'd3';
import { formatNumber } from './format.ts';
import { watchWidth } from './width.ts';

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

/** What a key's mark shows, as last written to it. */
interface MarkState {
  transform: string;
  fill: string;
  label: string;
  omega: boolean;
  tcb: boolean;
}
type MarkElement = SVGGElement & { __mark?: MarkState };

/** A key's mark: the diamond, its number, and the ω and tcb notes above it (hidden until a key has them). */
let markTemplate: SVGGElement | undefined;
function makeMark(): MarkElement {
  if (!markTemplate) {
    const g = document.createElementNS(SVG_NS, 'g');
    g.setAttribute('class', 'key');
    const add = (tag: string, attrs: Record<string, string>, text?: string): void => {
      const e = document.createElementNS(SVG_NS, tag);
      for (const [a, v] of Object.entries(attrs)) e.setAttribute(a, v);
      if (text !== undefined) e.textContent = text;
      g.appendChild(e);
    };
    add('path', { d: 'M0,-11L9,0L0,11L-9,0Z', stroke: '#23262d', 'stroke-width': '1.5' });
    add('text', { class: 'num', 'text-anchor': 'middle', dy: '0.35em', 'font-size': '11' });
    add('text', { class: 'omega', 'text-anchor': 'middle', y: '-15', 'font-size': '12' }, 'ω');
    add('text', { class: 'tcb', 'text-anchor': 'middle', 'font-size': '11' }, 'tcb');
    markTemplate = g;
  }
  // A copy of one built mark: 200 keys are 200 clones, not 1,000 elements and 2,600 attributes built one by one.
  return markTemplate.cloneNode(true) as MarkElement;
}

export interface TimelineChartOptions {
  /**
   * Called instead of redrawing when the container's width changes; the caller redraws (`update`) when it
   * suits it. With it the chart reads no layout until the first width is reported (a hit test before
   * then measures), and draws nothing before.
   */
  readonly onResize?: () => void;
}

/** Draws the timeline into `target`, following its width. */
export function createTimelineChart(target: HTMLElement, opts: TimelineChartOptions = {}): TimelineChart {
  const svgEl = document.createElementNS(SVG_NS, 'svg') as SVGSVGElement;
  target.append(svgEl);
  const svg = select(svgEl).attr('class', 'quat-chart quat-timeline').attr('height', HEIGHT);
  // Hidden until the first draw places the axis and its label (see energy.ts).
  const root = svg.append('g').attr('transform', `translate(${MARGIN.left},${MARGIN.top})`).attr('visibility', 'hidden');
  const track = root.append('line').attr('class', 'track').attr('stroke', '#9aa3b1').attr('stroke-width', 2);
  const gx = root.append('g').attr('class', 'axis axis-x');
  const label = root.append('text').attr('class', 'axis-label').attr('text-anchor', 'middle');
  const cursor = root.append('line').attr('class', 'cursor').attr('stroke', '#222').attr('stroke-width', 1.5).attr('stroke-dasharray', '3 2');
  const marks = root.append('g').attr('class', 'keys');
  const x = scaleLinear();
  let data: TimelineData = { keys: [], selected: -1, axisLabel: '' };
  let width = 0;
  const trackY = (HEIGHT - MARGIN.top - MARGIN.bottom) / 2;

  const size = watchWidth(target, () => (opts.onResize ? opts.onResize() : draw()));
  let lastAxis = '';
  let drawn = false;
  function draw(force = false): void {
    const known = opts.onResize && !force ? size.known : size.read();
    if (known < 0) return;
    drawn = true;
    root.attr('visibility', null);
    width = Math.max(160, known || 480);
    svg.attr('width', width).attr('viewBox', `0 0 ${width} ${HEIGHT}`);
    const w = width - MARGIN.left - MARGIN.right;
    const ts = data.keys.map((k) => k.t);
    const lo = ts.length > 0 ? ts[0] : 0;
    const hi = ts.length > 1 ? ts[ts.length - 1] : lo + 1;
    x.domain([lo, hi > lo ? hi : lo + 1]).range([0, w]);
    const axisY = HEIGHT - MARGIN.top - MARGIN.bottom;
    // The axis only when its scale or label changed: the marks move every frame of a drag, the axis rarely.
    const axisKey = `${w}|${x.domain().join(',')}|${data.axisLabel}`;
    if (axisKey !== lastAxis) {
      lastAxis = axisKey;
      gx.attr('transform', `translate(0,${axisY})`).call(axisBottom(x).ticks(Math.max(2, Math.floor(w / 70))).tickFormat((d) => formatNumber(+d)));
      label.attr('x', w / 2).attr('y', axisY + 30).text(data.axisLabel);
      track.attr('x1', 0).attr('x2', w).attr('y1', trackY).attr('y2', trackY);
    }
    // One mark per key, each attribute written only when it changed: a drag redraws the timeline every
    // frame, and with 200 keys rewriting every mark's six attributes was most of a frame.
    const list = marks.node()!.children as HTMLCollectionOf<MarkElement>;
    if (list.length < data.keys.length) {
      const add = document.createDocumentFragment();
      for (let i = list.length; i < data.keys.length; i++) add.appendChild(makeMark());
      marks.node()!.appendChild(add);
    }
    data.keys.forEach((k, i) => {
      const el = list[i]!;
      const was = el.__mark;
      const now: MarkState = {
        transform: `translate(${x(k.t).toFixed(1)},${trackY})`,
        fill: i === data.selected ? '#ffb000' : '#ffffff',
        label: k.label,
        omega: k.omega,
        tcb: k.tcb,
      };
      const [path, num, omega, tcb] = el.children as unknown as SVGElement[];
      if (was?.transform !== now.transform) el.setAttribute('transform', now.transform);
      if (!was) el.setAttribute('data-key', String(i));
      if (was?.fill !== now.fill) path!.setAttribute('fill', now.fill);
      if (was?.label !== now.label) num!.textContent = now.label;
      if (was?.omega !== now.omega) omega!.setAttribute('display', now.omega ? 'inline' : 'none');
      if (was?.tcb !== now.tcb || was?.omega !== now.omega) {
        tcb!.setAttribute('display', now.tcb ? 'inline' : 'none');
        tcb!.setAttribute('y', now.omega ? '-28' : '-15');
      }
      el.__mark = now;
    });
    while (list.length > data.keys.length) list[list.length - 1]!.remove();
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

  draw();

  /** Before the first reported width a hit test measures and draws now (an interaction may read the layout). */
  const ready = (): void => {
    if (!drawn) draw(true);
  };
  const left = () => {
    ready();
    return svgEl.getBoundingClientRect().left + MARGIN.left;
  };
  return {
    svg: svgEl,
    update(next) {
      data = next;
      draw();
    },
    setCursor(t) {
      data = { ...data, cursor: t };
      if (drawn) placeCursor();
    },
    timeAt: (clientX) => x.invert(clientX - left()),
    clientX: (t) => left() + x(t),
    clientPointOfKey(i) {
      ready();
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
      size.dispose();
      svgEl.remove();
    },
  };
}
