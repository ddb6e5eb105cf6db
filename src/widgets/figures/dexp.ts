/**
 * `<quat-dexp>`: the Jacobian of exp (second seed, theorems 2–3) drawn: a point v of R³ with the three
 * coordinate directions, and q = exp v on the sphere with the columns a₁, a₂, a₃ of dexp_v as tangent
 * arrows, checked against central differences of exp.
 */
import { dexp } from '../../lib/quat/calculus.ts';
import { exp, sinc } from '../../lib/quat/explog.ts';
import type { Vec3 } from '../../lib/quat/types.ts';
import { createView3d, drawAxes, type View3d } from '../../charts/svg3d.ts';
import { FigureElement, fixed, h, parseVec3, slider, vecText, quatText } from './base.ts';
import { drawSphere, projectQuat } from './curves.ts';

const COLORS = ['#D55E00', '#009E73', '#0072B2'];
const ARROW = 0.45;

export class QuatDexpElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['v'];
  }

  #v: [number, number, number] = [0.6, 0.3, 0];
  #views: View3d[] = [];
  #sliders: ReturnType<typeof slider>[] = [];
  #out!: HTMLDivElement;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('v', parseVec3, e, (v) => (this.#v = [v[0], v[1], v[2]]));
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views');
    const cells = ['v = log q in R³, with e₁, e₂, e₃', 'q = exp v on the sphere (slice z = 0 drawn), with a₁, a₂, a₃'].map((t) => {
      const c = h('div', 'fig-view');
      c.append(h('p', 'fig-view-title', t));
      views.append(c);
      return c;
    });
    this.#views = cells.map((c, i) => createView3d(c, { title: i ? 'exp v on the quaternion sphere with the columns of dexp' : 'The point v in R³', width: 320, height: 300, extent: i ? 1.25 : 1.7, onOrbit: () => this.render() }));
    const panel = h('div', 'fig-panel');
    this.#sliders = [0, 1, 2].map((i) => slider({ label: `v, ${'xyz'[i]}`, min: -3.1, max: 3.1, step: 0.01, value: this.#v[i], onInput: (x) => ((this.#v[i] = x), this.render()) }));
    this.#out = h('div', 'readout');
    panel.append(...this.#sliders.map((s) => s.root), this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#sliders.forEach((s, i) => s.set(this.#v[i]));
  }

  protected render(): void {
    if (this.#views.length < 2) return;
    const v = this.#v;
    const A = dexp(v);
    const q = exp([0, v[0], v[1], v[2]]);
    const [left, right] = this.#views;
    left.begin();
    drawAxes(left, 2);
    // The ball ‖v‖ < π, on which exp is one-to-one up to the sign of q.
    left.dot(v, 5, { fill: '#1d232b' });
    left.label(v, 'v', { fill: '#1d232b' }, 8, 14);
    for (let i = 0; i < 3; i++) {
      const e: [number, number, number] = [...v];
      e[i] += 0.6;
      left.arrow(v, e, { stroke: COLORS[i], width: 2.5 });
      left.label(e, `e${'₁₂₃'[i]}`, { fill: COLORS[i] });
    }
    left.end();
    right.begin();
    drawSphere(right, 3);
    const p = projectQuat(q, 3);
    right.dot(p, 5, { fill: '#1d232b' });
    right.label(p, 'exp v', { fill: '#1d232b' }, 8, 16);
    const lengths: number[] = [];
    for (let i = 0; i < 3; i++) {
      const col = [A[0][i], A[1][i], A[2][i], A[3][i]];
      lengths.push(Math.hypot(...col));
      const tip: Vec3 = [p[0] + ARROW * col[0], p[1] + ARROW * col[1], p[2] + ARROW * col[2]];
      right.arrow(p, tip, { stroke: COLORS[i], width: 2.5 });
      // A column (nearly) along z leaves the drawn slice: say so below the point instead of at a zero-length tip.
      const flat = Math.hypot(col[0], col[1], col[2]) < 0.15;
      right.label(flat ? p : tip, `a${'₁₂₃'[i]}${Math.abs(col[3]) > 1e-9 ? ` (z part ${fixed(col[3], 2)})` : ''}`, { fill: COLORS[i] }, flat ? -30 : 6, flat ? 34 : -6);
    }
    right.end();
    // Central differences of exp along each coordinate direction against the columns.
    const hStep = 1e-5;
    let worst = 0;
    for (let i = 0; i < 3; i++) {
      const a: [number, number, number] = [...v];
      const b: [number, number, number] = [...v];
      a[i] += hStep;
      b[i] -= hStep;
      const qa = exp([0, ...a]);
      const qb = exp([0, ...b]);
      for (let r = 0; r < 4; r++) worst = Math.max(worst, Math.abs((qa[r] - qb[r]) / (2 * hStep) - A[r][i]));
    }
    const n = Math.hypot(...v);
    this.#out.replaceChildren(
      h('div', undefined, `v = ${vecText(v, 2)}, ‖v‖ = ${fixed(n)}; q = exp v = ${quatText(q)} (a rotation by 2‖v‖ = ${fixed((2 * n * 180) / Math.PI, 1)}°).`),
      h('div', undefined, `Column lengths ‖a₁‖, ‖a₂‖, ‖a₃‖ = ${lengths.map((l) => fixed(l)).join(', ')}: between sin‖v‖/‖v‖ = ${fixed(sinc(n))} (directions across v) and 1 (the direction of v itself).`),
      h('div', worst < 1e-8 ? 'ok' : 'warn', `Central differences of exp agree with dexp_v to ${worst.toExponential(1)} (step 10⁻⁵).`),
    );
  }
}
