/**
 * The timeline of keys: a time axis from the first key's time to the last's, one mark per key (a
 * diamond, orange when selected; "ω" above a key with a prescribed angular velocity, "tcb" above one
 * with tension/continuity/bias), the keys' numbers over the marks, and the playback cursor. Drawing
 * and hit-testing only: the widget turns drags into key times.
 */
import { axisBottom, scaleLinear, select } from 'd3';
import { formatNumber } from './format.ts';
import { watchWidth } from './width.ts';

export interface TimelineKey {
  readonly t: number;
  /** Text written over the mark where there is room (the key's number, 1-based; see `labelledKeys`). */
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
  omega: boolean;
  tcb: boolean;
}
/** A key's mark: its diamond, and its ω and tcb notes once the key has had them (built then). */
type MarkElement = SVGGElement & { __mark?: MarkState; __omega?: SVGTextElement; __tcb?: SVGTextElement };

/** A key's mark, the diamond alone: 200 keys are 200 clones of one built mark. */
let markTemplate: SVGGElement | undefined;
function makeMark(): MarkElement {
  if (!markTemplate) {
    const g = document.createElementNS(SVG_NS, 'g');
    g.setAttribute('class', 'key');
    const diamond = document.createElementNS(SVG_NS, 'path');
    diamond.setAttribute('d', 'M0,-11L9,0L0,11L-9,0Z');
    diamond.setAttribute('stroke', '#23262d');
    diamond.setAttribute('stroke-width', '1.5');
    g.appendChild(diamond);
    markTemplate = g;
  }
  return markTemplate.cloneNode(true) as MarkElement;
}

/**
 * The ω or tcb note of a mark, built the first time the key has one. A text in each of 200 marks, even
 * hidden, cost most of the layout when the marks move (an edit of 200 keys: 16–25 ms for 200 marks with
 * three texts each, 11–12 ms with one, 6–7 ms with none).
 */
function note(el: MarkElement, kind: 'omega' | 'tcb'): SVGTextElement {
  const have = kind === 'omega' ? el.__omega : el.__tcb;
  if (have) return have;
  const t = document.createElementNS(SVG_NS, 'text');
  t.setAttribute('class', kind);
  t.setAttribute('text-anchor', 'middle');
  t.setAttribute('font-size', kind === 'omega' ? '12' : '11');
  if (kind === 'omega') t.setAttribute('y', '-15');
  t.textContent = kind === 'omega' ? 'ω' : 'tcb';
  el.appendChild(t);
  if (kind === 'omega') el.__omega = t;
  else el.__tcb = t;
  return t;
}

/** Width a key's number takes at the marks' 11 px font, px: about 6.5 per digit (DejaVu Sans), with 3 to spare. */
const labelWidth = (label: string): number => 6.5 * label.length + 3;

/**
 * The keys whose number is written, for marks at x (increasing): the selected key's, then from the left
 * each one clear of the last written and of the selected one. Marks closer than their numbers' width
 * (200 keys on 1,000 px are 5 px apart) would write the numbers over each other.
 */
export function labelledKeys(xs: readonly number[], labels: readonly string[], selected: number): boolean[] {
  const shown = xs.map(() => false);
  const clear = (i: number, j: number) => Math.abs(xs[i]! - xs[j]!) >= (labelWidth(labels[i]!) + labelWidth(labels[j]!)) / 2;
  const sel = selected >= 0 && selected < xs.length ? selected : -1;
  if (sel >= 0) shown[sel] = true;
  let last = -1;
  for (let i = 0; i < xs.length; i++) {
    if (i === sel) {
      last = i;
      continue;
    }
    if ((last < 0 || clear(i, last)) && (sel < 0 || clear(i, sel))) {
      shown[i] = true;
      last = i;
    }
  }
  return shown;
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
  // The numbers over every diamond (a number inside its own mark was covered by the next mark's diamond).
  const numbers = root.append('g').attr('class', 'key-numbers').attr('text-anchor', 'middle').attr('font-size', 11).attr('pointer-events', 'none');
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
    const xs = data.keys.map((k) => Math.round(x(k.t) * 10) / 10);
    data.keys.forEach((k, i) => {
      const el = list[i]!;
      const was = el.__mark;
      const now: MarkState = {
        transform: `translate(${xs[i]!.toFixed(1)},${trackY})`,
        fill: i === data.selected ? '#ffb000' : '#ffffff',
        omega: k.omega,
        tcb: k.tcb,
      };
      if (was?.transform !== now.transform) el.setAttribute('transform', now.transform);
      if (!was) el.setAttribute('data-key', String(i));
      if (was?.fill !== now.fill) el.firstElementChild!.setAttribute('fill', now.fill);
      if (was?.omega !== now.omega && (now.omega || el.__omega)) note(el, 'omega').setAttribute('display', now.omega ? 'inline' : 'none');
      if ((was?.tcb !== now.tcb || was?.omega !== now.omega) && (now.tcb || el.__tcb)) {
        const t = note(el, 'tcb');
        t.setAttribute('display', now.tcb ? 'inline' : 'none');
        t.setAttribute('y', now.omega ? '-28' : '-15');
      }
      el.__mark = now;
    });
    while (list.length > data.keys.length) list[list.length - 1]!.remove();
    drawNumbers(xs);
    placeCursor();
  }

  /**
   * The written numbers ({@link labelledKeys}), one text each over the marks, moved by `x` and rewritten
   * only where they changed: a drag redraws the timeline every frame.
   */
  function drawNumbers(xs: readonly number[]): void {
    const labels = data.keys.map((k) => k.label);
    const shown = labelledKeys(xs, labels, data.selected);
    const texts = numbers.node()!.children as HTMLCollectionOf<SVGTextElement & { __at?: string }>;
    let n = 0;
    for (let i = 0; i < xs.length; i++) {
      if (!shown[i]) continue;
      let t = texts[n];
      if (!t) {
        t = document.createElementNS(SVG_NS, 'text') as SVGTextElement & { __at?: string };
        t.setAttribute('y', String(trackY));
        t.setAttribute('dy', '0.35em');
        numbers.node()!.appendChild(t);
      }
      const at = `${xs[i]}|${labels[i]}`;
      if (t.__at !== at) {
        t.__at = at;
        t.setAttribute('x', String(xs[i]));
        t.textContent = labels[i]!;
      }
      n++;
    }
    while (texts.length > n) texts[texts.length - 1]!.remove();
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
