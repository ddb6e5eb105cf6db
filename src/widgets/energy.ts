/** `<quat-energy>`: Spring's own energy F per iteration on a log scale, live, against eq. 6.23 of each closed-form curve. */
import { createEnergyChart, type EnergyChart } from '../charts/energy.ts';
import { formatNumber } from '../charts/format.ts';
import { methodColor, methodLabel } from '../charts/palette.ts';
import { QuatElement, h } from './base.ts';
import { DrawGate, StatsLine, followerIntervalMs, solving } from './draw-gate.ts';
import type { WidgetStore } from './store.ts';

export class QuatEnergyElement extends QuatElement {
  #chart: EnergyChart | undefined;
  #host!: HTMLDivElement;
  #stats!: HTMLDivElement;
  #statsLine: StatsLine | undefined;
  readonly #gate = new DrawGate(
    () => this.draw(),
    () => solving(this.store),
    { minIntervalMs: followerIntervalMs },
  );

  protected build(): void {
    if (!this.embedded) this.frame.append(h('p', 'frame-title', 'Energy'));
    this.#host = h('div', 'chart');
    this.#stats = h('div', 'stats');
    this.#stats.setAttribute('aria-live', 'polite');
    this.#statsLine = new StatsLine(this.#stats);
    this.frame.append(
      this.#host,
      h('p', 'chart-caption', 'Line: the energy F that Spring’s solver minimizes, per iteration (eq. 6.23, l = 1, with the key weight cₖ; for paper also its penalty off the sphere); the dot is the last iteration. Dashed: Σ‖κ̃(qᵢ)‖² (eq. 6.23) of the other methods. The figures below give eq. 6.23 for every method.'),
      this.#stats,
    );
    // A new width redraws through the gate (see velocity.ts).
    this.#chart = createEnergyChart(this.#host, { height: this.embedded ? 200 : 220, onResize: () => this.#gate.request() });
  }

  protected override subscribe(store: WidgetStore): void {
    this.listen(store, 'progress', () => this.#gate.request());
  }

  get svg(): SVGSVGElement | undefined {
    return this.#chart?.svg;
  }

  /** Curves can change several times per animation frame (closed form, then Spring's progress): draw once. */
  protected onCurves(): void {
    // The figures under the chart at once, the chart at its gate's turn (see velocity.ts).
    if (!this.settled) this.drawStats();
    this.#gate.request();
  }

  private draw(): void {
    const store = this.store;
    const iterative = store.engine.iterative;
    const series = [...store.traces.values()].map((t) => ({ name: t.method, label: methodLabel(t.method), color: methodColor(t.method), iterations: t.iterations, energies: t.energies }));
    const references = [...store.curves.values()].filter((c) => !iterative.includes(c.method)).map((c) => ({ label: c.label, color: c.color, value: c.energy }));
    const springShown = store.state.methods.some((m) => iterative.includes(m));
    this.#chart?.update({ series, references, emptyNote: springShown ? ['Spring’s energy appears here', 'as its solver runs.'] : undefined });
    this.drawStats();
  }

  /** Each curve's energy (eq. 6.23) and Spring's progress, under the chart. */
  private drawStats(): void {
    const store = this.store;
    const items: { color: string; text: string }[] = [];
    for (const c of store.curves.values()) {
      const t = store.traces.get(c.method);
      const extra = t ? ` · ${t.running ? 'solving, ' : ''}${t.iterations.length > 0 ? t.iterations[t.iterations.length - 1] : 0} iterations, ${formatNumber(t.ms)} ms` : '';
      items.push({ color: c.color, text: `${c.label}: energy ${formatNumber(c.energy)}${extra}` });
    }
    this.#statsLine?.set(items);
  }

  protected override destroy(): void {
    this.#gate.dispose();
    this.#statsLine?.clear();
    this.#chart?.dispose();
    this.#chart = undefined;
  }
}
