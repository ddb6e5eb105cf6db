/** `<quat-rotate-vector>`: a vector r and its image q[0, r]q* (report eq. 3.x, prop. 14) about a unit axis n, with r split into r∥ and r⊥ (figures 3.1–3.2). */
import { conj, mul } from '../../lib/quat/algebra.ts';
import { matVec, quatToMatrix } from '../../lib/quat/matrix.ts';
import { fromAxisAngle } from '../../lib/quat/rotation.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import { drawAxes, type View3d } from '../../charts/svg3d.ts';
import { deg, FigureElement, fixed, h, numberRow, parseAxis, parseNumber, parseVec3, quatText, slider, vecText } from './base.ts';

import { addv, crossv, dotv, scalev } from './numbers.ts';

export class QuatRotateVectorElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['axis', 'angle', 'vector'];
  }

  #axis: Vec3 = [0, 0, 1];
  #angle = Math.PI / 2;
  #r: Vec3 = [1, 0, 0];
  #view: View3d | undefined;
  #out!: HTMLDivElement;
  #angleSlider!: ReturnType<typeof slider>;
  #axisRow!: ReturnType<typeof numberRow>;
  #rRow!: ReturnType<typeof numberRow>;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('axis', parseAxis, e, (v) => (this.#axis = v));
    this.attr('angle', (t, w) => parseNumber(t, w, -10, 10), e, (v) => (this.#angle = v));
    this.attr('vector', parseVec3, e, (v) => (this.#r = v));
    return e;
  }

  protected build(): void {
    const { views, view } = this.singleView({ title: 'A vector r rotated about the axis n', extent: 1.45 });
    this.#view = view;
    const panel = h('div', 'fig-panel');
    this.#angleSlider = slider({ label: 'angle φ', min: -2 * Math.PI, max: 2 * Math.PI, step: 0.01, value: this.#angle, format: deg, onInput: (v) => ((this.#angle = v), this.render()) });
    this.#axisRow = numberRow('axis n', ['x', 'y', 'z'], this.#axis, (v) => {
      if (Math.hypot(v[0], v[1], v[2]) === 0) return this.showErrors(['axis n: the zero vector is no axis']);
      this.showErrors([]);
      this.#axis = v as unknown as Vec3;
      this.render();
    });
    this.#rRow = numberRow('vector r', ['x', 'y', 'z'], this.#r, (v) => ((this.#r = v as unknown as Vec3), this.render()));
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(this.#angleSlider.root, this.#axisRow.root, this.#rRow.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#angleSlider.set(this.#angle);
    this.#axisRow.set(this.#axis);
    this.#rRow.set(this.#r);
  }

  protected render(): void {
    const v = this.#view;
    if (!v) return;
    const len = Math.hypot(...this.#axis);
    const n: Vec3 = scalev(this.#axis, 1 / len);
    const r = this.#r;
    const q: Quat = fromAxisAngle(n, this.#angle);
    // Report section 3.4: the image of r is the vector part of q [0, r] q*.
    const image = mul(mul(q, [0, r[0], r[1], r[2]]), conj(q));
    const rr: Vec3 = [image[1], image[2], image[3]];
    // Rodrigues' formula (3.4) for the rotation angle φ, computed with vectors only.
    const c = Math.cos(this.#angle);
    const sn = Math.sin(this.#angle);
    const rn = dotv(r, n);
    const nr = crossv(n, r);
    const viaRodrigues: Vec3 = [0, 1, 2].map((k) => (1 - c) * rn * n[k] + c * r[k] + sn * nr[k]) as unknown as Vec3;
    const viaMatrix = matVec(quatToMatrix(q), r);
    const par = scalev(n, dotv(r, n));
    const perp: Vec3 = addv(r, scalev(par, -1));
    const nxr = crossv(n, r);
    v.begin();
    drawAxes(v);
    v.line([scalev(n, -1.35), scalev(n, 1.35)], { stroke: '#1d232b', width: 1.5, dash: '6 4' });
    v.label(scalev(n, 1.35), 'n', { fill: '#1d232b' });
    // The circle the tip of r travels on: centre r∥, radius ‖r⊥‖, in the plane across n.
    const rp = Math.hypot(...perp);
    if (rp > 1e-9) {
      const e1 = scalev(perp, 1 / rp);
      const e2 = crossv(n, e1);
      const circle: Vec3[] = [];
      const arc: Vec3[] = [];
      for (let i = 0; i <= 72; i++) {
        const t = (2 * Math.PI * i) / 72;
        circle.push(addv(par, addv(scalev(e1, rp * Math.cos(t)), scalev(e2, rp * Math.sin(t)))));
        const a = (this.#angle * i) / 72;
        arc.push(addv(par, addv(scalev(e1, rp * Math.cos(a)), scalev(e2, rp * Math.sin(a)))));
      }
      v.line(circle, { stroke: '#9aa3ae', width: 1 }, { split: 6 });
      v.line(arc, { stroke: '#D55E00', width: 2.5, opacity: 0.6 }, { split: 6 });
      v.arrow(par, addv(par, perp), { stroke: '#56B4E9', width: 1.8 });
      v.label(addv(par, scalev(perp, 0.55)), 'r⊥', { fill: '#2a7fb0' });
      v.arrow(par, addv(par, nxr), { stroke: '#009E73', width: 1.8, dash: '4 3' });
      v.label(addv(par, nxr), 'n×r', { fill: '#00734f' });
    }
    v.arrow([0, 0, 0], par, { stroke: '#7a7a7a', width: 2.5 });
    // r∥ vanishes when r is perpendicular to n; its label would then sit on top of r⊥'s at the origin.
    if (Math.hypot(...par) > 0.08) v.label(par, 'r∥', { fill: '#5b6472' }, 6, 14);
    v.arrow([0, 0, 0], r, { stroke: '#0072B2', width: 3 });
    v.label(r, 'r', { fill: '#0072B2' });
    v.arrow([0, 0, 0], rr, { stroke: '#D55E00', width: 3 });
    v.label(rr, 'q r q*', { fill: '#b34d00' });
    v.end();
    const dev = Math.max(...rr.map((x, i) => Math.abs(x - viaRodrigues[i])));
    const devM = Math.max(...rr.map((x, i) => Math.abs(x - viaMatrix[i])));
    this.#out.replaceChildren(
      h('div', undefined, `q = [cos φ/2, sin φ/2 n] = ${quatText(q)}`),
      h('div', undefined, `q [0, r] q* = ${quatText(image)} → rotated r = ${vecText(rr)}`),
      h('div', undefined, `r∥ = (r·n) n = ${vecText(par)}, ‖r⊥‖ = ${fixed(rp)}; the length stays ${fixed(Math.hypot(...r))} → ${fixed(Math.hypot(...rr))}`),
      h('div', dev < 1e-12 ? 'ok' : 'warn', `Rodrigues' formula (3.4) gives the same vector (largest difference ${dev < 1e-16 ? '0' : dev.toExponential(1)}), and so does the rotation matrix of q (difference ${devM < 1e-16 ? '0' : devM.toExponential(1)}).`),
    );
  }

}
