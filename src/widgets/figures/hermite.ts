/**
 * `<quat-hermite>`: a Hermite quaternion curve between two keys (second seed, section 3.5, eq. 8) whose
 * end angular velocities the reader sets: the exact log-space tangents v = (AᵀA)⁻¹Aᵀw against Hanotaux
 * and Peroche's naive v = w q⁻¹, with the velocity the curve really has at each end.
 */
import { hermiteLog, hermitePoints, hermiteTangents, type HermiteVariant } from '../../lib/interp/hermite.ts';
import { angularVelocity, quatDerivative } from '../../lib/quat/calculus.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import type { View3d } from '../../charts/svg3d.ts';
import { FigureElement, fixed, h, parseKeyCount, parseVec3, slider, vecText } from './base.ts';
import { drawSphere, projectQuat, quietestCoordinate } from './curves.ts';
import { fromAxisAngle } from '../../lib/quat/rotation.ts';

const SCALE = 0.5;

export class QuatHermiteElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['keys', 'w0', 'w1'];
  }

  #keys: Quat[] = [fromAxisAngle([1, 0, 0], 0.4), fromAxisAngle([0.3, 1, 0], 2)];
  #w: [number, number, number][] = [[0, 1.5, 0], [1.2, 0, 0]];
  #variant: HermiteVariant = 'exact';
  #view: View3d | undefined;
  #sliders: ReturnType<typeof slider>[] = [];
  #out!: HTMLDivElement;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr(
      'keys',
      parseKeyCount(2, 'keys'),
      e,
      (k) => (this.#keys = k),
    );
    this.attr('w0', parseVec3, e, (v) => (this.#w[0] = [v[0], v[1], v[2]]));
    this.attr('w1', parseVec3, e, (v) => (this.#w[1] = [v[0], v[1], v[2]]));
    return e;
  }

  protected build(): void {
    const { views, view } = this.singleView({ title: 'A Hermite curve on the quaternion sphere with set end angular velocities', extent: 1.2 });
    this.#view = view;
    const panel = h('div', 'fig-panel');
    const seg = h('div', 'seg');
    seg.setAttribute('role', 'group');
    seg.setAttribute('aria-label', 'Log-space tangents');
    (['exact', 'naive'] as const).forEach((v) => {
      const b = h('button', undefined, v === 'exact' ? 'exact: v = (AᵀA)⁻¹Aᵀw' : 'naive: v = w q⁻¹');
      b.type = 'button';
      b.setAttribute('aria-pressed', String(v === this.#variant));
      b.addEventListener('click', () => {
        this.#variant = v;
        seg.querySelectorAll('button').forEach((x, j) => x.setAttribute('aria-pressed', String((j === 0) === (v === 'exact'))));
        this.render();
      });
      seg.append(b);
    });
    this.#sliders = [0, 1].flatMap((k) => [0, 1, 2].map((i) => slider({ label: `ω${'₀₁'[k]}, ${'xyz'[i]}`, min: -4, max: 4, step: 0.01, value: this.#w[k][i], onInput: (x) => ((this.#w[k][i] = x), this.render()) })));
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(seg, ...this.#sliders.map((s) => s.root), this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#sliders.forEach((s, j) => s.set(this.#w[Math.floor(j / 3)][j % 3]));
  }

  protected render(): void {
    const view = this.#view;
    if (!view) return;
    const keys = this.#keys;
    const omegas: Vec3[] = [this.#w[0], this.#w[1]];
    let tangents: Vec3[];
    try {
      tangents = hermiteTangents(keys, omegas, this.#variant);
      this.showErrors([]);
    } catch (e) {
      this.showErrors([(e as Error).message]);
      return;
    }
    const [p0, p1] = hermitePoints(keys);
    const at = (t: number) => hermiteLog(p0, tangents[0], p1, tangents[1], t);
    const frames: number[] = [];
    for (let i = 0; i <= 120; i++) frames.push(...at(i / 120));
    const wanted = keys.map((q, i) => quatDerivative(q, omegas[i], 'space'));
    const eps = 1e-6;
    const actual = [0, 1].map((end) => {
      const a = at(end - eps);
      const b = at(end + eps);
      return a.map((x, r) => (b[r] - x) / (2 * eps)) as unknown as Quat;
    });
    const dropped = quietestCoordinate([frames, ...wanted]);
    const P = (q: ArrayLike<number>, o = 0) => projectQuat(q, dropped, o);
    view.begin();
    drawSphere(view, dropped);
    const pts: Vec3[] = [];
    for (let i = 0; i < frames.length; i += 4) pts.push(P(frames, i));
    view.line(pts, { stroke: '#8C6D31', width: 3 }, { split: 6 });
    keys.forEach((q, i) => {
      const tipW = q.map((x, r) => x + SCALE * wanted[i][r]);
      const tipA = q.map((x, r) => x + SCALE * actual[i][r]);
      view.arrow(P(q), P(tipA), { stroke: '#D55E00', width: 4, opacity: 0.55 });
      view.arrow(P(q), P(tipW), { stroke: '#0072B2', width: 2, dash: '5 3' });
      view.dot(P(q), 6, { fill: i ? '#fff' : '#1d232b', stroke: '#1d232b', width: 1.5 });
      view.label(P(q), `q${'₀₁'[i]}`, { fill: '#1d232b' }, 8, 16);
    });
    view.end();
    const got = keys.map((q, i) => angularVelocity(q, actual[i], 'space'));
    const miss = got.map((g, i) => Math.hypot(g[0] - omegas[i][0], g[1] - omegas[i][1], g[2] - omegas[i][2]));
    this.#out.replaceChildren(
      h('div', undefined, 'Dashed blue: the velocity ½[0, ω]q you set at each key. Thick orange: the velocity the curve has there.'),
      h('div', undefined, `Set ω₀ = ${vecText(omegas[0], 2)}, the curve's ω(0) = ${vecText(got[0], 3)}; set ω₁ = ${vecText(omegas[1], 2)}, the curve's ω(1) = ${vecText(got[1], 3)}.`),
      h('div', Math.max(...miss) < 1e-5 ? 'ok' : 'warn', `Missed by ${miss[0].toExponential(1)} and ${miss[1].toExponential(1)} rad per unit parameter (${this.#variant === 'exact' ? 'exact tangents: only the difference quotient’s error' : 'naive tangents: dexp bends them unless ω is parallel to the key’s axis'}).`),
    );
  }
}
