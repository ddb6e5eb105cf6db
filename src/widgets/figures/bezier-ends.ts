/**
 * `<quat-bezier-ends>`: a cubic Bézier quaternion curve by de Casteljau's algorithm with Slerp (second
 * seed, section 3.2) and its end derivatives, measured by differences, against (n − 1) = 3 times the
 * derivative of the first and last control arcs, 3 log(q₂q₁⁻¹) q₁ and 3 log(q₄q₃⁻¹) q₄.
 */
import { deCasteljau } from '../../lib/interp/bezier.ts';
import { slerp } from '../../lib/interp/slerp.ts';
import { conj, mul } from '../../lib/quat/algebra.ts';
import { log } from '../../lib/quat/explog.ts';
import { fromAxisAngle, toAxisAngle } from '../../lib/quat/rotation.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import type { View3d } from '../../charts/svg3d.ts';
import { deg, FigureElement, h, parseKeyCount, slider } from './base.ts';
import { drawSphere, projectQuat, quietestCoordinate } from './curves.ts';

const SCALE = 0.3;

export class QuatBezierEndsElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['keys'];
  }

  #axes: Vec3[] = [[0, 1, 0], [1, 1, 0], [1, -0.5, 0], [0.2, -1, 0]];
  #angles: number[] = [0.2, 1.2, 1.8, 2.6];
  #t = 0.5;
  #view: View3d | undefined;
  #sliders: ReturnType<typeof slider>[] = [];
  #out!: HTMLDivElement;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr(
      'keys',
      parseKeyCount(4, 'control points of the cubic'),
      e,
      (k) => {
        const aa = k.map(toAxisAngle);
        this.#axes = aa.map((a) => a.axis);
        this.#angles = aa.map((a) => a.angle);
      },
    );
    return e;
  }

  private controls(): Quat[] {
    return this.#axes.map((a, i) => fromAxisAngle(a, this.#angles[i]));
  }

  protected build(): void {
    const { views, view } = this.singleView({ title: 'A cubic Bézier curve on the quaternion sphere with its end velocities', extent: 1.2 });
    this.#view = view;
    const panel = h('div', 'fig-panel');
    this.#sliders = [0, 1, 2, 3].map((i) => slider({ label: `q${'₁₂₃₄'[i]}: angle`, min: 0, max: 2 * Math.PI, step: 0.01, value: this.#angles[i], format: deg, onInput: (v) => ((this.#angles[i] = v), this.render()) }));
    const tSlider = slider({ label: 'de Casteljau at t', min: 0, max: 1, step: 0.005, value: this.#t, onInput: (v) => ((this.#t = v), this.render()) });
    this.#out = h('div', 'readout');
    panel.append(...this.#sliders.map((s) => s.root), tSlider.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#sliders.forEach((s, i) => s.set(this.#angles[i]));
  }

  protected render(): void {
    const v = this.#view;
    if (!v) return;
    const c = this.controls();
    const curve: number[] = [];
    for (let i = 0; i <= 120; i++) curve.push(...deCasteljau(c, i / 120));
    const dropped = quietestCoordinate([curve, c.flat()]);
    const P = (q: ArrayLike<number>, o = 0) => projectQuat(q, dropped, o);
    v.begin();
    drawSphere(v, dropped);
    // Control arcs (Slerp between neighbours) and the construction at t.
    for (let i = 0; i < 3; i++) {
      const arc: Vec3[] = [];
      for (let k = 0; k <= 30; k++) arc.push(P(slerp(c[i], c[i + 1], k / 30)));
      v.line(arc, { stroke: '#9aa3ae', width: 1.5, dash: '5 4' }, { split: 6 });
    }
    let level = c;
    while (level.length > 1) {
      level = level.slice(0, -1).map((q, i) => slerp(q, level[i + 1], this.#t));
      if (level.length > 1) {
        for (let i = 0; i + 1 < level.length; i++) v.line([P(level[i]), P(level[i + 1])], { stroke: '#E69F00', width: 1 });
      }
      level.forEach((q) => v.dot(P(q), 3, { fill: '#E69F00' }));
    }
    const pts: Vec3[] = [];
    for (let i = 0; i < curve.length; i += 4) pts.push(P(curve, i));
    v.line(pts, { stroke: '#1d232b', width: 3 }, { split: 6 });
    c.forEach((q, i) => {
      v.dot(P(q), 5.5, { fill: i === 0 || i === 3 ? '#1d232b' : '#fff', stroke: '#1d232b', width: 1.5 });
      v.label(P(q), `q${'₁₂₃₄'[i]}`, { fill: '#1d232b' });
    });
    // End derivatives: measured (central difference just inside the ends, second order) and by the claim.
    const eps = 1e-5;
    const d0m = deCasteljau(c, 0);
    const d0p = deCasteljau(c, eps);
    const d0pp = deCasteljau(c, 2 * eps);
    const d1m = deCasteljau(c, 1);
    const d1p = deCasteljau(c, 1 - eps);
    const d1pp = deCasteljau(c, 1 - 2 * eps);
    const measured0 = d0m.map((x, r) => (-3 * x + 4 * d0p[r] - d0pp[r]) / (2 * eps));
    const measured1 = d1m.map((x, r) => (3 * x - 4 * d1p[r] + d1pp[r]) / (2 * eps));
    const claim0 = mul(log(mul(c[1], conj(c[0]))), c[0]).map((x) => 3 * x);
    const claim1 = mul(log(mul(c[3], conj(c[2]))), c[3]).map((x) => 3 * x);
    const arrow = (at: Quat, d: number[], color: string, dash?: string) => {
      const tip = d.map((x, r) => at[r] + SCALE * x);
      v.arrow(P(at), P(tip), { stroke: color, width: dash ? 2 : 4, dash, opacity: dash ? 1 : 0.55 });
    };
    arrow(c[0], measured0, '#D55E00');
    arrow(c[0], claim0, '#0072B2', '5 3');
    arrow(c[3], measured1, '#D55E00');
    arrow(c[3], claim1, '#0072B2', '5 3');
    v.end();
    const err = (a: number[], b: number[]) => Math.max(...a.map((x, r) => Math.abs(x - b[r])));
    const e0 = err(measured0, claim0);
    const e1 = err(measured1, claim1);
    const n0 = Math.hypot(...claim0);
    const n1 = Math.hypot(...claim1);
    this.#out.replaceChildren(
      h('div', undefined, 'Thick orange: the curve’s velocity at each end, measured by differences. Dashed blue: 3 times the velocity of the end control arc.'),
      h('div', Math.max(e0, e1) < 1e-6 * Math.max(1, n0, n1) ? 'ok' : 'warn', `At t = 0: ‖q′(0)‖ = ${Math.hypot(...measured0).toFixed(5)}, 3‖log(q₂q₁⁻¹)‖ = ${n0.toFixed(5)}, difference ${e0.toExponential(1)}; at t = 1: ${Math.hypot(...measured1).toFixed(5)} against ${n1.toFixed(5)}, difference ${e1.toExponential(1)}.`),
    );
  }
}
