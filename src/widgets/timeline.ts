/**
 * `<quat-timeline>`: the keys along time, and the selected key's fields. Each key is a mark at its
 * time (its `t`, or its frame index while the keys carry no times: one frame is one unit of time);
 * dragging a mark, or ← → on the focused timeline, changes that key's time, which gives every key a
 * time (the methods that take times then sample N equally spaced times; Spring and the frame-based
 * methods place each key at the nearest frame). Interior keys snap to the frame grid, so they stay on
 * a frame. The dashed line is the playback cursor, at the time of the current frame; a click off the
 * marks moves it. Below, the selected key's time, prescribed angular velocity ω (spatial, radians per
 * unit time; Spring and Hermite honour it, the sphere and the object draw it as an arrow) and
 * Kochanek–Bartels tension, continuity and bias can be typed.
 *
 * Keyboard on the timeline: [ and ] select a key, ← and → move its time by one frame (Shift: ten).
 */
import { createTimelineChart, type TimelineChart } from '../charts/timeline.ts';
import { formatNumber } from '../charts/format.ts';
import { InputError } from '../lib/quat/errors.ts';
import { QuatElement, button, h, setText, setValue } from './base.ts';
import { DrawGate } from './draw-gate.ts';
import { compactKeyFields, parseTriple, withKeyField, type KeyFields } from './key-fields.ts';
import { frameStep, frameTime, keyTimes, length3, nearestFrame } from './omega.ts';
import type { WidgetStore } from './store.ts';

export class QuatTimelineElement extends QuatElement {
  #chart: TimelineChart | undefined;
  #host!: HTMLDivElement;
  #title!: HTMLParagraphElement;
  #time!: HTMLInputElement;
  #omega!: HTMLInputElement;
  #omegaNote!: HTMLSpanElement;
  #tcb!: HTMLInputElement;
  #clearTimes!: HTMLButtonElement;
  #drag: { key: number; pointer: number; x0: number; t0: number; pxPerUnit: number; times: number[]; step: number } | undefined;

  protected build(): void {
    if (!this.embedded) this.frame.append(h('p', 'frame-title', 'Keys in time'));
    this.#host = h('div', 'chart timeline');
    this.#host.tabIndex = 0;
    this.#host.setAttribute('role', 'slider');
    this.#host.setAttribute('aria-label', 'Timeline of keys: [ and ] select a key, left and right arrows move its time by one frame');
    this.#chart = createTimelineChart(this.#host, { onResize: () => this.#chartGate.request() });
    const panel = h('div', 'key-fields');
    this.#title = h('p', 'key-title');
    this.#title.setAttribute('aria-live', 'polite');
    const field = (label: string, title: string, placeholder: string, onChange: (v: string) => void) => {
      const l = h('label', 'field', label);
      const input = h('input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.spellcheck = false;
      input.title = title;
      input.placeholder = placeholder;
      input.addEventListener('change', () => onChange(input.value));
      l.append(input);
      return { l, input };
    };
    const t = field('t', 'The selected key’s time (strictly between its neighbours’)', 'frame', (v) => this.edit(() => this.setTime(this.store.selected, parseNumber(v, `key ${this.store.selected}.t`))));
    this.#time = t.input;
    const o = field('ω', 'The angular velocity the curve must have at this key: x, y, z in radians per unit time, in the space frame (empty: none)', 'none', (v) => this.edit(() => this.setField('omega', v)));
    this.#omega = o.input;
    this.#omegaNote = h('span', 'note');
    const c = field('TCB', 'Kochanek–Bartels tension, continuity, bias at this key (empty: 0, 0, 0)', '0, 0, 0', (v) => this.edit(() => this.setField('tcb', v)));
    this.#tcb = c.input;
    this.#clearTimes = button('Frame times', 'Forget the key times: keys go back to the frame distribution', () => this.edit(() => this.patch({ times: undefined })));
    panel.append(this.#title, t.l, o.l, this.#omegaNote, c.l, this.#clearTimes);
    this.frame.append(this.#host, panel);
    this.wire();
  }

  protected override subscribe(store: WidgetStore): void {
    this.listen(store, 'state', () => this.draw());
    this.listen(store, 'selection', () => this.draw());
    this.listen(store, 'cursor', () => this.#chart?.setCursor(frameTime(store.state, store.cursor)));
    this.draw();
  }

  protected onCurves(): void {
    // Without times a key sits at its frame index, which the curves give.
    if (!this.store.state.fields?.times) this.draw();
  }

  protected override destroy(): void {
    this.#chartGate.dispose();
    this.#chart?.dispose();
    this.#chart = undefined;
  }

  /** Client coordinates of key i's mark on the timeline (tests and tutorials start a drag there). */
  override screenPositionOfKey(i: number): { x: number; y: number } | null {
    this.store.flush();
    this.draw();
    this.#chartGate.flush();
    return this.#chart?.clientPointOfKey(i) ?? null;
  }

  /** Key indices of the first curve of the current state (undefined before any is computed). */
  private keyIndices(): Int32Array | undefined {
    const c = this.store.curves.values().next().value;
    return c && c.curve.keyIndices.length === this.store.state.keys.length ? c.curve.keyIndices : undefined;
  }

  /**
   * The marks and the axis, at most once per animation frame and within the page's frame budget
   * (draw-gate.ts): with 200 keys a redraw is a few hundred attribute writes, and the state changes
   * several times in a frame of a drag. A hit test flushes it first.
   */
  readonly #chartGate = new DrawGate(() => this.drawChart(), () => false);

  private drawChart(): void {
    const store = this.store;
    const s = store.state;
    const times = keyTimes(s, this.keyIndices());
    const f = s.fields;
    this.#chart?.update({
      keys: times.map((t, k) => ({ t, label: String(k + 1), omega: !!f?.omega?.[k], tcb: !!f?.tcb?.[k] })),
      selected: store.selected,
      cursor: frameTime(s, store.cursor),
      axisLabel: f?.times ? `time t (frame step ${formatNumber(frameStep(s))})` : 'frame (keys carry no times yet: drag one to time them)',
    });
  }

  /** The selected key's readouts now, the chart at the next frame. */
  private draw(): void {
    const store = this.store;
    const s = store.state;
    const times = keyTimes(s, this.keyIndices());
    const f = s.fields;
    this.#chartGate.request();
    const k = store.selected;
    setText(this.#title, `Key ${k + 1} of ${s.keys.length}`);
    // The slider's value is the selected key's time (its frame when the keys carry no times).
    setValue(this.#host, String(times[0]), 'aria-valuemin');
    setValue(this.#host, String(times[times.length - 1]), 'aria-valuemax');
    setValue(this.#host, String(times[k]), 'aria-valuenow');
    setValue(this.#host, `key ${k + 1} of ${s.keys.length} at ${f?.times ? `t = ${formatNumber(times[k]!)}` : `frame ${times[k]}`}`, 'aria-valuetext');
    if (this.shadow.activeElement !== this.#time) setValue(this.#time, f?.times ? formatNumber(f.times[k]) : '');
    this.#time.placeholder = `frame ${times[k]}`;
    const w = f?.omega?.[k] ?? null;
    if (this.shadow.activeElement !== this.#omega) setValue(this.#omega, w ? w.map((v) => formatNumber(v)).join(', ') : '');
    setText(this.#omegaNote, w ? `|ω| = ${formatNumber(length3(w))} rad per ${f?.times ? 'unit time' : 'frame'}` : '');
    const tcb = f?.tcb?.[k] ?? null;
    if (this.shadow.activeElement !== this.#tcb) setValue(this.#tcb, tcb ? tcb.map((v) => formatNumber(v)).join(', ') : '');
    this.#clearTimes.disabled = !f?.times;
  }

  /** Runs an edit of the fields; a rejected one is shown in the error box and the inputs return to the state. */
  private edit(fn: () => void): void {
    if (!this.store.tryEdit(fn)) this.draw();
  }

  private patch(p: Partial<KeyFields>): void {
    const next = compactKeyFields({ ...this.store.state.fields, ...p });
    this.store.setFields(Object.keys(next).length > 0 ? next : undefined);
  }

  private setField(field: 'omega' | 'tcb', text: string): void {
    const s = this.store.state;
    const k = this.store.selected;
    const v = text.trim() === '' ? null : parseTriple(text, `key ${k}.${field}`);
    this.store.setFields(withKeyField(s.fields, field, k, v, s.keys.length));
  }

  /** The keys' times, made explicit from the frames when they have none (frame index = time). */
  private explicitTimes(): number[] {
    return keyTimes(this.store.state, this.keyIndices());
  }

  /** Sets key k's time; the store rejects times that do not increase strictly. */
  setTime(k: number, t: number): void {
    const times = this.explicitTimes();
    times[k] = t;
    this.patch({ times });
  }

  /**
   * Key k's time after a move to `t`, on the frame grid of the drag's start (start time + whole steps)
   * and at least one step from its neighbours, so times stay strictly increasing and interior keys on frames.
   */
  private snapped(times: readonly number[], k: number, t: number, step: number): number {
    const base = times[0];
    let v = base + Math.round((t - base) / step) * step;
    if (k > 0) v = Math.max(v, times[k - 1] + step);
    if (k < times.length - 1) v = Math.min(v, times[k + 1] - step);
    return v;
  }

  private wire(): void {
    const host = this.#host;
    host.addEventListener('pointerdown', (ev) => {
      const chart = this.#chart;
      if (!chart || ev.button > 0) return;
      this.#chartGate.flush();
      const k = chart.keyAt(ev.clientX);
      host.focus({ preventScroll: true });
      if (k < 0) {
        this.store.setCursor(nearestFrame(this.store.state, chart.timeAt(ev.clientX)));
        return;
      }
      ev.preventDefault();
      this.store.select(k);
      const times = this.explicitTimes();
      const span = times[times.length - 1] - times[0];
      const pxPerUnit = (chart.clientX(times[times.length - 1]) - chart.clientX(times[0])) / (span || 1);
      // One frame step of the state the drag starts from: with no times yet, one frame is one unit.
      const step = this.store.state.fields?.times ? frameStep(this.store.state) : 1;
      this.#drag = { key: k, pointer: ev.pointerId, x0: ev.clientX, t0: times[k], pxPerUnit: pxPerUnit || 1, times, step };
      host.setPointerCapture(ev.pointerId);
    });
    host.addEventListener('pointermove', (ev) => {
      const d = this.#drag;
      if (!d || ev.pointerId !== d.pointer) return;
      const t = this.snapped(d.times, d.key, d.t0 + (ev.clientX - d.x0) / d.pxPerUnit, d.step);
      if (t === this.store.state.fields?.times?.[d.key]) return;
      const times = d.times.slice();
      times[d.key] = t;
      this.edit(() => this.patch({ times }));
    });
    const end = (ev: PointerEvent) => {
      if (!this.#drag || ev.pointerId !== this.#drag.pointer) return;
      this.#drag = undefined;
      if (host.hasPointerCapture(ev.pointerId)) host.releasePointerCapture(ev.pointerId);
    };
    host.addEventListener('pointerup', end);
    host.addEventListener('pointercancel', end);
    host.addEventListener('keydown', (ev) => {
      const store = this.store;
      const k = store.selected;
      if (ev.key === '[' || ev.key === ']') store.select(k + (ev.key === '[' ? -1 : 1));
      else if (ev.key === 'ArrowLeft' || ev.key === 'ArrowRight') {
        const times = this.explicitTimes();
        const step = store.state.fields?.times ? frameStep(store.state) : 1;
        const delta = (ev.key === 'ArrowLeft' ? -1 : 1) * (ev.shiftKey ? 10 : 1) * step;
        const t = this.snapped(times, k, times[k] + delta, step);
        if (t !== times[k]) this.edit(() => this.setTime(k, t));
      } else return;
      ev.preventDefault();
      ev.stopPropagation();
    });
  }
}

/** A typed number: finite, or an InputError naming `what`. */
function parseNumber(text: string, what: string): number {
  const s = text.trim();
  const v = /^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$/.test(s) ? Number(s) : NaN;
  if (!Number.isFinite(v)) throw new InputError(`${what}: "${s.slice(0, 20)}" is not a finite number`);
  return v;
}
