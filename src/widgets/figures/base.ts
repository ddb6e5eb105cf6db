/**
 * The base of the chapter figures (small widgets for one idea each: a calculator, a gimbal, a planar
 * construction…): a shadow root with the shared widget styles, an error box, attribute parsing that
 * names what is wrong, and the controls they share (sliders, number fields, read-outs). They draw into
 * SVG (src/charts/svg3d.ts and the d3 charts), so they hold no WebGL context.
 */
import { parseKeyFrameText } from '../../lib/quat/keyframes.ts';
import { InputError } from '../../lib/quat/errors.ts';
import { normalize } from '../../lib/quat/algebra.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import { rotate } from '../../lib/quat/rotation.ts';
import { createView3d, type View3d, type View3dOptions } from '../../charts/svg3d.ts';
import { letterROutline } from '../../scene/letter-r.ts';
import css from '../widgets.css?inline';
import figureCss from './figures.css?inline';
import { createErrorBox, h, showErrorList, watchVisibility } from '../dom.ts';
import { createEmbedCodePanel } from '../embed-code.ts';
import { adoptStyles } from '../dom.ts';

export { h };

/** Numbers shown to the reader: fixed decimals, no "-0". */
export function fixed(v: number, digits = 3): string {
  if (!Number.isFinite(v)) return '—';
  const s = v.toFixed(digits);
  return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s;
}

export const deg = (rad: number) => `${fixed((rad * 180) / Math.PI, 1)}°`;

export function quatText(q: readonly number[], digits = 3): string {
  return `[${fixed(q[0], digits)}, (${fixed(q[1], digits)}, ${fixed(q[2], digits)}, ${fixed(q[3], digits)})]`;
}

export function vecText(v: readonly number[], digits = 3): string {
  return `(${v.map((c) => fixed(c, digits)).join(', ')})`;
}

function numbers(text: string, count: number, what: string): number[] {
  const parts = text.split(',').map((s) => s.trim());
  if (parts.length !== count) throw new InputError(`${what}: expected ${count} comma-separated numbers, got "${text}"`);
  return parts.map((p, i) => {
    const v = p === '' ? NaN : Number(p);
    if (!Number.isFinite(v)) throw new InputError(`${what}: entry ${i + 1} "${p}" is not a finite number`);
    return v;
  });
}

export const parseVec3 = (text: string, what: string): Vec3 => numbers(text, 3, what) as unknown as Vec3;

/** A rotation axis: three finite numbers, not all zero (it need not be unit length). */
export function parseAxis(text: string, what: string): Vec3 {
  const v = parseVec3(text, what);
  if (v.every((c) => c === 0)) throw new InputError(`${what}: the zero vector is no axis`);
  return v;
}

/** A parser for a `keys` attribute (key-frame JSON) that must hold exactly `count` keys; `noun` names them in the error. */
export function parseKeyCount(count: number, noun: string): (text: string, what: string) => Quat[] {
  return (text, what) => {
    const k = parseKeyFrameText(text, what);
    if (k.length !== count) throw new InputError(`${what}: give exactly ${count} ${noun}, got ${k.length}`);
    return k;
  };
}

export function parseQuat(text: string, what: string): Quat {
  const q = numbers(text, 4, what) as unknown as Quat;
  if (q.every((c) => c === 0)) throw new InputError(`${what}: the zero quaternion has no inverse and is no rotation`);
  return q;
}

export function parseNumber(text: string, what: string, min: number, max: number): number {
  const v = text.trim() === '' ? NaN : Number(text);
  if (!Number.isFinite(v) || v < min || v > max) throw new InputError(`${what}: "${text}" is not a number in [${min}, ${max}]`);
  return v;
}

export function parseChoice<T extends string>(text: string, values: readonly T[], what: string): T {
  if (!(values as readonly string[]).includes(text)) throw new InputError(`${what}: "${text}" is not one of ${values.join(', ')}`);
  return text as T;
}

/** A row of colour swatches, each with what its colour stands for. */
export function legendRow(items: readonly (readonly [color: string, text: string])[]): HTMLDivElement {
  const legend = h('div', 'legend-row');
  for (const [c, t] of items) {
    const s = h('span');
    const sw = h('span', 'swatch');
    sw.style.background = c;
    sw.style.display = 'inline-block';
    s.append(sw, t);
    legend.append(s);
  }
  return legend;
}

export interface SliderOptions {
  readonly label: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly value: number;
  readonly format?: (v: number) => string;
  readonly onInput: (v: number) => void;
}

/**
 * The box a figure's table scrolls sideways in on a narrow screen: focusable, so that a keyboard can
 * scroll it too (axe's scrollable-region-focusable), and named for what it holds.
 */
export function tableWrap(label: string): HTMLDivElement {
  const wrap = h('div', 'table-wrap');
  wrap.tabIndex = 0;
  wrap.setAttribute('role', 'group');
  wrap.setAttribute('aria-label', `${label} (scrolls sideways on a narrow screen)`);
  return wrap;
}

/** A labelled range input with its value read out beside it. */
export function slider(o: SliderOptions): { root: HTMLLabelElement; input: HTMLInputElement; set(v: number): void } {
  const root = h('label', 'slider');
  const name = h('span', 'slider-name', o.label);
  const input = h('input');
  input.type = 'range';
  input.min = String(o.min);
  input.max = String(o.max);
  input.step = String(o.step);
  input.value = String(o.value);
  const out = h('output', 'slider-value');
  const fmt = o.format ?? ((v: number) => fixed(v, 2));
  // The read-out shows the state's value (an attribute's 1.5707963 stays 90.0°), not the range's snapped one.
  const show = (v: number) => (out.textContent = fmt(v));
  input.addEventListener('input', () => {
    show(Number(input.value));
    o.onInput(Number(input.value));
  });
  show(o.value);
  root.append(name, input, out);
  return {
    root,
    input,
    set(v: number) {
      input.value = String(v);
      show(v);
    },
  };
}

/** A row of number fields (a quaternion's w,x,y,z or a vector's x,y,z); `onChange` gets every value when all are finite. */
export function numberRow(label: string, names: readonly string[], values: readonly number[], onChange: (v: number[]) => void, step = 0.1): { root: HTMLElement; set(v: readonly number[]): void; inputs: HTMLInputElement[] } {
  const root = h('div', 'numrow');
  root.append(h('span', 'numrow-label', label));
  const inputs = names.map((n, i) => {
    const l = h('label', 'num');
    const inp = h('input');
    inp.type = 'number';
    inp.step = String(step);
    inp.value = fixed(values[i], 3);
    inp.setAttribute('aria-label', `${label} ${n}`);
    inp.addEventListener('input', () => {
      const v = inputs.map((x) => (x.value.trim() === '' ? NaN : Number(x.value)));
      const bad = v.some((x) => !Number.isFinite(x));
      inputs.forEach((x, j) => x.classList.toggle('invalid', !Number.isFinite(v[j])));
      if (!bad) onChange(v);
    });
    l.append(h('span', 'num-name', n), inp);
    root.append(l);
    return inp;
  });
  return {
    root,
    inputs,
    set(v) {
      inputs.forEach((inp, i) => {
        if (inp !== (inp.getRootNode() as ShadowRoot | Document).activeElement) inp.value = fixed(v[i], 3);
        inp.classList.remove('invalid');
      });
    },
  };
}

/**
 * The report's object, the letter R (outline of src/scene/letter-r.ts), extruded: two faces and the side
 * walls as SVG polygons painted back to front. At the identity it stands upright in the y–z plane,
 * facing +x (its front, orange; the back is blue), so the default camera reads it.
 */
const OUTLINE = letterROutline(1.1, 8);
export function drawLetter(view: View3d, q: Quat, opts: { opacity?: number; offset?: Vec3 } = {}): void {
  const o = opts.offset ?? [0, 0, 0];
  const t = 0.1;
  const place = (p: readonly number[], x: number): Vec3 => {
    const v = rotate(q, [x, p[0], p[1]]);
    return [v[0] + o[0], v[1] + o[1], v[2] + o[2]];
  };
  const opacity = opts.opacity ?? 1;
  if (opacity < 1) {
    // A ghost: the two outlines only, dashed, so it never hides the solid letter.
    for (const x of [t, -t]) view.shape([OUTLINE.outer.map((p) => place(p, x)), OUTLINE.hole.map((p) => place(p, x))], { stroke: '#5b6472', width: 1, dash: '4 3', opacity: Math.max(0.5, opacity) });
    return;
  }
  const line = { stroke: '#1d232b', width: 0.7, opacity };
  view.shape([OUTLINE.outer.map((p) => place(p, t)), OUTLINE.hole.map((p) => place(p, t))], { ...line, fill: '#e8743b' });
  view.shape([OUTLINE.outer.map((p) => place(p, -t)), OUTLINE.hole.map((p) => place(p, -t))], { ...line, fill: '#3b6fb6' });
  for (const ring of [OUTLINE.outer, OUTLINE.hole]) {
    for (let i = 0; i < ring.length; i++) {
      const a = ring[i];
      const b = ring[(i + 1) % ring.length];
      view.polygon([place(a, t), place(b, t), place(b, -t), place(a, -t)], { fill: '#f3ead8', stroke: '#1d232b', width: 0.4, opacity });
    }
  }
}

/** Body axes of a rotation q (rotated x, y, z) as coloured arrows. */
export function drawFrame(view: View3d, q: Quat, length = 1, opts: { opacity?: number; dash?: string } = {}): void {
  const colors = ['#D55E00', '#009E73', '#0072B2'];
  for (let i = 0; i < 3; i++) {
    const e: [number, number, number] = [0, 0, 0];
    e[i] = length;
    view.arrow([0, 0, 0], rotate(q, e), { stroke: colors[i], width: 2.2, opacity: opts.opacity, dash: opts.dash });
  }
}

export const unit = (q: Quat) => normalize(q);

/**
 * Keeps a picture's labels inside it and from covering one another: a label sticking out of the view
 * box moves in; then, in drawing order, a label whose box meets one
 * already placed moves by a line (down, up, two lines down, two up; the first place that is free and
 * inside the picture), else it stays. Its point (a vector's tip, a key) is still beside it, a line away.
 * Each pass starts again from the positions the figure drew (kept in `data-x0`, `data-y0`), so a pass
 * made before the picture had its final size (or at another width) leaves nothing behind.
 */
export function declutterLabels(svg: SVGSVGElement): void {
  // In screen pixels: the labels may sit in groups with transforms of their own.
  const frame = svg.getBoundingClientRect();
  if (!(frame.width > 0) || !(frame.height > 0)) return;
  const placed: DOMRect[] = [];
  const meets = (a: DOMRect, b: DOMRect) => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
  const free = (b: DOMRect) => !placed.some((p) => meets(p, b));
  for (const t of svg.querySelectorAll<SVGTextElement>('text')) {
    if (!(t.textContent ?? '').trim() || !t.hasAttribute('x') || !t.hasAttribute('y')) continue;
    // Each pass starts from where the figure drew the label: the layout may have changed since the last.
    t.dataset.x0 ??= t.getAttribute('x') ?? '';
    t.dataset.y0 ??= t.getAttribute('y') ?? '';
    t.setAttribute('x', t.dataset.x0);
    t.setAttribute('y', t.dataset.y0);
    const x0 = Number(t.dataset.x0);
    const y0 = Number(t.dataset.y0);
    const m = t.getScreenCTM();
    let box = t.getBoundingClientRect();
    if (!m || !(m.a > 0) || !(m.d > 0) || m.b || m.c || !Number.isFinite(x0) || !Number.isFinite(y0) || !(box.width > 0)) continue;
    /** Moves the label by (dx, dy) screen pixels. */
    const shift = (dx: number, dy: number) => {
      t.setAttribute('x', String(Math.round((Number(t.getAttribute('x')) + dx / m.a) * 100) / 100));
      t.setAttribute('y', String(Math.round((Number(t.getAttribute('y')) + dy / m.d) * 100) / 100));
      box = new DOMRect(box.x + dx, box.y + dy, box.width, box.height);
    };
    // A label sticking out of the picture (an axis label at its edge) is cut off there: move it in.
    const dx = Math.max(0, frame.x - box.x) + Math.min(0, frame.right - box.right);
    const dy = Math.max(0, frame.y - box.y) + Math.min(0, frame.bottom - box.bottom);
    if (dx || dy) shift(dx, dy);
    if (!free(box)) {
      const line = box.height + 1;
      for (const k of [1, -1, 2, -2]) {
        const moved = new DOMRect(box.x, box.y + k * line, box.width, box.height);
        if (moved.y >= frame.y && moved.bottom <= frame.bottom && free(moved)) {
          shift(0, k * line);
          break;
        }
      }
    }
    placed.push(box);
  }
}

/** Common frame of a chapter figure; subclasses set `attrs` and implement `build` and `render`. */
export abstract class FigureElement extends HTMLElement {
  protected readonly shadow: ShadowRoot;
  protected readonly frame: HTMLDivElement;
  protected readonly errorBox: HTMLDivElement;
  #built = false;
  #unwatch: (() => void) | undefined;
  #visible = false;
  /** The attributes' rejections: kept in the box beside whatever the figure's own computation reports. */
  #attributeErrors: readonly string[] = [];
  #textScale: ResizeObserver | undefined;
  #redraws: MutationObserver | undefined;
  #declutterPending = false;

  constructor() {
    super();
    this.shadow = this.attachShadow({ mode: 'open' });
    adoptStyles(this.shadow, css);
    adoptStyles(this.shadow, figureCss);
    this.frame = h('div', 'frame figure-frame');
    this.errorBox = createErrorBox();
    this.shadow.append(this.frame);
  }

  connectedCallback(): void {
    if (!this.#built) {
      this.#built = true;
      this.#attributeErrors = this.readAttributes();
      this.build();
      this.frame.prepend(this.errorBox);
      // "Embed code" (src/widgets/embed-code.ts) from `embedAttribute`; `no-embed-code` leaves it out.
      if (!this.hasAttribute('no-embed-code')) {
        this.frame.append(createEmbedCodePanel({ element: this, state: () => undefined, stateAttributes: [], current: (n) => this.embedAttribute(n) }));
      }
      this.showErrors([]);
      this.render();
    }
    this.#unwatch = watchVisibility(this, '200px', (v) => this.setVisible(v));
    this.#textScale ??= new ResizeObserver(() => {
      this.updateTextScale();
      this.declutterSoon();
    });
    this.#textScale.observe(this.frame);
    // Every redraw puts new labels in: they are kept apart once the redraw's task is over.
    this.#redraws ??= new MutationObserver(() => this.declutterSoon());
    this.#redraws.observe(this.shadow, { childList: true, subtree: true });
  }

  disconnectedCallback(): void {
    this.#unwatch?.();
    this.#unwatch = undefined;
    this.#textScale?.disconnect();
    this.#redraws?.disconnect();
    this.setVisible(false);
  }

  attributeChangedCallback(_n: string, old: string | null, value: string | null): void {
    if (old === value || !this.#built) return;
    this.#attributeErrors = this.readAttributes();
    this.showErrors([]);
    this.onAttributes();
    this.render();
  }

  /**
   * Sets `--u` on each picture (SVG user units per CSS px, as drawn) so that figures.css keeps its text
   * at least 11.5 CSS px however small the picture is drawn (two or three side by side on a phone).
   */
  private updateTextScale(): void {
    for (const svg of this.shadow.querySelectorAll<SVGSVGElement>('svg.view3d, svg.plane')) {
      const vb = svg.viewBox.baseVal;
      const r = svg.getBoundingClientRect();
      if (!vb || !(vb.width > 0) || !(vb.height > 0) || !(r.width > 0) || !(r.height > 0)) continue;
      // The drawing fits the box keeping its aspect ratio: the scale of the tighter side.
      const u = Math.max(vb.width / r.width, vb.height / r.height);
      svg.style.setProperty('--u', u.toFixed(3));
    }
  }

  private declutterSoon(): void {
    if (this.#declutterPending) return;
    this.#declutterPending = true;
    queueMicrotask(() => {
      this.#declutterPending = false;
      for (const svg of this.shadow.querySelectorAll<SVGSVGElement>('svg.view3d, svg.plane')) declutterLabels(svg);
    });
  }

  private setVisible(v: boolean): void {
    if (v === this.#visible) return;
    this.#visible = v;
    if (v) this.start();
    else this.pause();
  }

  /**
   * The value of attribute `name` that reproduces what the figure shows now, for its "Embed code"; null
   * leaves it out. By default the attribute as set: a figure whose controls change it overrides this.
   */
  protected embedAttribute(name: string): string | null {
    return this.getAttribute(name);
  }

  protected get visible(): boolean {
    return this.#visible;
  }

  /**
   * Reads one attribute with `parse`; a missing attribute keeps the current value, a rejected one is
   * reported in `errors` and keeps it too.
   */
  protected attr<T>(name: string, parse: (text: string, what: string) => T, errors: string[], apply: (v: T) => void): void {
    const text = this.getAttribute(name);
    if (text === null) return;
    try {
      apply(parse(text, `attribute ${name}`));
    } catch (e) {
      errors.push(e instanceof Error ? e.message : String(e));
    }
  }

  /**
   * Shows the figure's own problems (`errors`, e.g. a computation that failed; [] when it succeeded)
   * after every standing attribute error, so a successful redraw never hides a rejected attribute.
   */
  protected showErrors(errors: readonly string[]): void {
    showErrorList(this.errorBox, [...this.#attributeErrors, ...errors]);
  }

  /** Reads the attributes into the figure's state; returns the problems found. */
  protected abstract readAttributes(): string[];
  /** Creates the DOM once. */
  /**
   * The figure's one 3-D view: a `fig-views` row holding a single cell with an SVG view that redraws
   * the figure when the reader orbits it. Returns the row (for the frame), the cell (for anything drawn
   * under the view) and the view.
   */
  protected singleView(opts: Omit<View3dOptions, 'onOrbit'>): { views: HTMLDivElement; cell: HTMLDivElement; view: View3d } {
    const views = h('div', 'fig-views');
    const cell = h('div', 'fig-view');
    views.append(cell);
    return { views, cell, view: createView3d(cell, { ...opts, onOrbit: () => this.render() }) };
  }

  protected abstract build(): void;
  /** Redraws from the current state. */
  protected abstract render(): void;
  /** After attributes changed: sync the controls with the state. */
  protected onAttributes(): void {}
  protected start(): void {}
  protected pause(): void {}
}
