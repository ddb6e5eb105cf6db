/** `<quat-velocity>`: the angular-velocity graph (report eq. 5.1) of every shown method, with the playback cursor. */
import { createVelocityChart, type VelocityChart } from '../charts/velocity.ts';
import { formatNumber } from '../charts/format.ts';
import { QuatElement, h } from './base.ts';
import { DrawGate, StatsLine, followerIntervalMs, solving } from './draw-gate.ts';
import type { WidgetStore } from './store.ts';
import { frameStep, length3, nearestFrame } from './omega.ts';

export class QuatVelocityElement extends QuatElement {
  #chart: VelocityChart | undefined;
  #host!: HTMLDivElement;
  #stats!: HTMLDivElement;
  #statsLine: StatsLine | undefined;

  protected build(): void {
    if (!this.embedded) this.frame.append(h('p', 'frame-title', 'Angular velocity'));
    this.#host = h('div', 'chart');
    this.#stats = h('div', 'stats');
    this.#statsLine = new StatsLine(this.#stats);
    this.frame.append(this.#host, h('p', 'chart-caption', 'V(qᵢ) = (‖qᵢ − qᵢ₋₁‖ + ‖qᵢ − qᵢ₊₁‖) / 2 (report eq. 5.1), how far the rotation moves per frame, against frame i; ✳ marks a key frame; a ring marks the speed |ω|Δt/2 a key’s prescribed ω asks for.'), this.#stats);
    // A new width redraws through the gate, so the first draw never lays the page out in the set-up.
    this.#chart = createVelocityChart(this.#host, { height: this.embedded ? 230 : 250, onResize: () => this.#gate.request() });
  }

  protected override subscribe(store: WidgetStore): void {
    this.listen(store, 'cursor', () => this.#chart?.setCursor(store.cursor));
  }

  /** The chart's SVG (tests and tutorials read its paths). */
  get svg(): SVGSVGElement | undefined {
    return this.#chart?.svg;
  }

  /** Curves can change several times per animation frame (closed form, then Spring's progress): draw once. */
  protected onCurves(): void {
    // The line of figures under the chart is text that sets the card's height: the first one is written
    // at once, so that the page does not move when the chart itself is drawn a frame or two later.
    if (!this.settled) this.drawStats();
    this.#gate.request();
  }

  readonly #gate = new DrawGate(
    () => this.draw(),
    () => solving(this.store),
    { minIntervalMs: followerIntervalMs },
  );

  private draw(): void {
    const store = this.store;
    const series = [...store.curves.values()].map((c) => ({ name: c.method, label: c.label, color: c.color, values: c.velocity, keyIndices: c.curve.keyIndices }));
    this.#chart?.update({ series, cursor: store.cursor, constraints: this.constraints() });
    this.drawStats();
  }

  /** Each curve's range of V, under the chart. */
  private drawStats(): void {
    const store = this.store;
    this.#statsLine?.set(
      [...store.curves.values()].map((c) => {
        let lo = Infinity;
        let hi = -Infinity;
        for (const v of c.velocity) {
          if (v < lo) lo = v;
          if (v > hi) hi = v;
        }
        return { color: c.color, text: `${c.label}: V from ${formatNumber(lo)} to ${formatNumber(hi)}` };
      }),
    );
  }

  /**
   * The speed each prescribed ω asks for at its key, in the units of V (eq. 5.1 is a chord per frame):
   * |ω| Δt / 2, the quaternion's speed |q̇| = |ω| / 2 times the frame step Δt; at the key's frame.
   */
  private constraints(): { frame: number; v: number; label: string }[] {
    const s = this.store.state;
    const omega = s.fields?.omega;
    if (!omega) return [];
    const first = this.store.curves.values().next().value;
    const dt = frameStep(s);
    const out: { frame: number; v: number; label: string }[] = [];
    omega.forEach((w, k) => {
      if (!w) return;
      const frame = s.fields?.times ? nearestFrame(s, s.fields.times[k]) : first?.curve.keyIndices[k];
      if (frame === undefined || frame < 0) return;
      out.push({ frame, v: (length3(w) * dt) / 2, label: `|ω${k + 1}|Δt/2` });
    });
    return out;
  }

  protected override destroy(): void {
    this.#gate.dispose();
    this.#statsLine?.clear();
    this.#chart?.dispose();
    this.#chart = undefined;
  }
}
