/**
 * `<quat-key-weight>`: Spring on keys with a sharp turn, without key weighting (c_k = 1, report figure
 * 6.18) and with the neighbours of each key weighted by c_k (figure 6.19, report 6.3.7), side by side on
 * the sphere and in one velocity graph, with each curve's energy (6.23).
 */
import { computeCurve } from '../../lib/methods.ts';
import { velocity } from '../../lib/analysis/velocity.ts';
import { maxRotationBetween } from '../../lib/analysis/speed.ts';
import { getPreset } from '../../lib/presets/index.ts';
import { createView3d, type View3d } from '../../charts/svg3d.ts';
import { createVelocityChart, type VelocityChart } from '../../charts/velocity.ts';
import { formatNumber } from '../../charts/format.ts';
import { FigureElement, fixed, h, parseNumber, slider } from './base.ts';
import { drawCurve, drawSphere, quietestCoordinate, readCurveAttributes, type CurveInput } from './curves.ts';

const COLORS = ['#7A7A7A', '#009E73'];

export class QuatKeyWeightElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['preset', 'keys', 'frames', 'ck'];
  }

  #input: CurveInput = { keys: getPreset('cusp').keys.slice(), frames: 200, ck: 1.3 };
  #views: View3d[] = [];
  #titles: HTMLElement[] = [];
  #chart: VelocityChart | undefined;
  /** The weighting's effect alone: V with c_k minus V without, on its own scale (the two V lines nearly coincide). */
  #diffChart: VelocityChart | undefined;
  #slider!: ReturnType<typeof slider>;
  #out!: HTMLDivElement;
  #results: ReturnType<typeof computeCurve>[] = [];
  #pending = 0;

  protected readAttributes(): string[] {
    const e: string[] = [];
    readCurveAttributes(this, this.#input, e);
    this.attr('ck', (t, w) => parseNumber(t, w, 1, 10), e, (v) => (this.#input.ck = v));
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views compact');
    const cells = [0, 1].map(() => {
      const c = h('div', 'fig-view');
      const t = h('p', 'fig-view-title');
      c.append(t);
      views.append(c);
      this.#titles.push(t);
      return c;
    });
    this.#views = cells.map((c, i) => createView3d(c, { title: i ? 'Spring with key weighting' : 'Spring without key weighting', width: 320, height: 300, extent: 1.15, onOrbit: () => this.draw() }));
    const chartCell = h('div', 'fig-view');
    chartCell.append(h('p', 'fig-view-title', 'Angular velocity V(qᵢ) (5.1)'));
    const host = h('div', 'chart');
    chartCell.append(host);
    this.#chart = createVelocityChart(host, { height: 200, title: 'Angular velocity of Spring with and without key weighting' });
    const diffCell = h('div', 'fig-view');
    diffCell.append(h('p', 'fig-view-title', 'What the weight changes: V(qᵢ) with cₖ minus V(qᵢ) without'));
    const diffHost = h('div', 'chart');
    diffCell.append(diffHost);
    this.#diffChart = createVelocityChart(diffHost, { height: 160, yLabel: 'ΔV(qᵢ)', title: 'Angular velocity with key weighting minus without' });
    const panel = h('div', 'fig-panel');
    this.#slider = slider({ label: 'weight cₖ', min: 1, max: 10, step: 0.05, value: this.#input.ck, onInput: (v) => ((this.#input.ck = v), this.compute()) });
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(this.#slider.root, this.#out);
    this.frame.append(views, chartCell, diffCell, panel);
    this.compute();
  }

  protected override onAttributes(): void {
    this.#slider.set(this.#input.ck);
    this.compute();
  }

  /** Recomputes at most once per animation frame while the slider moves (the fast solver takes a few ms). */
  private compute(): void {
    if (this.#pending) return;
    this.#pending = requestAnimationFrame(() => {
      this.#pending = 0;
      const { keys, frames, ck } = this.#input;
      try {
        this.#results = [computeCurve('spring', keys, frames, { ck: 1 }), computeCurve('spring', keys, frames, { ck })];
      } catch (e) {
        this.showErrors([(e as Error).message]);
        return;
      }
      this.draw();
    });
  }

  protected render(): void {
    this.draw();
  }

  private draw(): void {
    if (this.#results.length < 2) return;
    const dropped = quietestCoordinate(this.#results.map((r) => r.curve.frames));
    this.#results.forEach((r, i) => {
      const v = this.#views[i];
      v.begin();
      drawSphere(v, dropped);
      drawCurve(v, r.curve.frames, r.curve.keyIndices, dropped, COLORS[i]);
      v.end();
      this.#titles[i].textContent = i ? `cₖ = ${fixed(this.#input.ck, 2)} (figure 6.19)` : 'cₖ = 1, no key weighting (figure 6.18)';
    });
    this.#chart?.update({
      series: this.#results.map((r, i) => ({ name: `ck${i}`, label: i ? `cₖ = ${fixed(this.#input.ck, 2)}` : 'cₖ = 1', color: COLORS[i], values: velocity(r.curve.frames), keyIndices: r.curve.keyIndices })),
    });
    const [v0, v1] = this.#results.map((r) => velocity(r.curve.frames));
    this.#diffChart?.update({
      series: [{ name: 'diff', label: `cₖ = ${fixed(this.#input.ck, 2)} minus cₖ = 1`, color: COLORS[1], values: v1.map((v, j) => v - v0[j]), keyIndices: this.#results[1].curve.keyIndices }],
    });
    const [a, b] = this.#results;
    const apart = maxRotationBetween(a.curve.frames, b.curve.frames);
    this.#out.replaceChildren(
      h('div', undefined, `The two curves are at most ${fixed((apart * 180) / Math.PI, 2)}° of rotation apart; the weight multiplies the curvature term of each inner key by cₖ, so its effect grows with cₖ.`),
      h('div', undefined, `Energy (6.23, every frame weighted 1): cₖ = 1: ${formatNumber(a.energy ?? NaN)} · cₖ = ${fixed(this.#input.ck, 2)}: ${formatNumber(b.energy ?? NaN)}.`),
      h('div', undefined, `The weight trades a little of the unweighted energy for a rounder turn at the keys; solved in ${fixed(a.ms + b.ms, 1)} ms (${a.iterations} and ${b.iterations} iterations of the fast solver).`),
    );
  }
}
