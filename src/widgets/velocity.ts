/** `<quat-velocity>`: the angular-velocity graph (report eq. 5.1) of every shown method, with the playback cursor. */
import { createVelocityChart, type VelocityChart } from '../charts/velocity.ts';
import { formatNumber } from '../charts/format.ts';
import { QuatElement, h } from './base.ts';
import type { WidgetStore } from './store.ts';

export class QuatVelocityElement extends QuatElement {
  #chart: VelocityChart | undefined;
  #host!: HTMLDivElement;
  #stats!: HTMLDivElement;

  protected build(): void {
    if (!this.embedded) this.frame.append(h('p', 'frame-title', 'Angular velocity'));
    this.#host = h('div', 'chart');
    this.#stats = h('div', 'stats');
    this.frame.append(this.#host, h('p', 'chart-caption', 'V(q_i) = (‖q_i − q_{i−1}‖ + ‖q_i − q_{i+1}‖) / 2 (report eq. 5.1) against frame i; ✳ marks a key frame.'), this.#stats);
    this.#chart = createVelocityChart(this.#host, { height: this.embedded ? 230 : 250 });
  }

  #pending = false;

  private redrawSoon(): void {
    if (this.#pending) return;
    this.#pending = true;
    requestAnimationFrame(() => {
      this.#pending = false;
      this.draw();
    });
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
    this.redrawSoon();
  }

  private draw(): void {
    const store = this.store;
    const series = [...store.curves.values()].map((c) => ({ name: c.method, label: c.label, color: c.color, values: c.velocity, keyIndices: c.curve.keyIndices }));
    this.#chart?.update({ series, cursor: store.cursor });
    this.setStats(
      ...[...store.curves.values()].map((c) => {
        const s = h('span');
        const sw = h('span', 'swatch');
        sw.style.background = c.color;
        let lo = Infinity;
        let hi = -Infinity;
        for (const v of c.velocity) {
          if (v < lo) lo = v;
          if (v > hi) hi = v;
        }
        s.append(sw, `${c.label}: V from ${formatNumber(lo)} to ${formatNumber(hi)}`);
        return s;
      }),
    );
  }

  #statsKey = '';

  /** Replaces the stats line only when its text changed (a drag redraws 30+ times a second). */
  private setStats(...items: HTMLElement[]): void {
    const key = items.map((i) => `${i.textContent}|${(i.firstElementChild as HTMLElement | null)?.style.background ?? ''}`).join('\n');
    if (key === this.#statsKey) return;
    this.#statsKey = key;
    this.#stats.replaceChildren(...items);
  }

  protected override destroy(): void {
    this.#statsKey = '';
    this.#chart?.dispose();
    this.#chart = undefined;
  }
}
