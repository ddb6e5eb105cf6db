/** `<quat-gimbal>`: three nested rings driven by Euler angles (report figures 4.2–4.3); lock when the inner ring's pivot lines up with the outer one's. */
import { rotate } from '../../lib/quat/rotation.ts';
import { eulerToQuat } from '../../lib/quat/euler.ts';
import { sameRotation } from '../../lib/quat/algebra.ts';
import type { Vec3 } from '../../lib/quat/types.ts';
import { circlePoints, type View3d } from '../../charts/svg3d.ts';
import { FigureElement, deg, drawLetter, fixed, h, parseVec3 } from './base.ts';
import { slider } from './base.ts';
import { AXES, chain, EULER_ORDERS, parseOrder, stages, type EulerOrder } from './euler-chain.ts';

const RING_COLORS = ['#0072B2', '#009E73', '#D55E00'];
const NAMES = ['α', 'β', 'γ'];

export class QuatGimbalElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['angles', 'order'];
  }

  #angles: [number, number, number] = [0.785, 1.571, 0];
  #order: EulerOrder = 'xyz';
  #view: View3d | undefined;
  #sliders: ReturnType<typeof slider>[] = [];
  #select!: HTMLSelectElement;
  #out!: HTMLDivElement;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('angles', parseVec3, e, (v) => (this.#angles = [v[0], v[1], v[2]]));
    this.attr('order', parseOrder, e, (v) => (this.#order = v));
    return e;
  }

  protected build(): void {
    const { views, view } = this.singleView({ title: 'Three nested gimbal rings and the object they carry', extent: 1.25, yaw: 0.7, pitch: 0.3 });
    this.#view = view;
    const panel = h('div', 'fig-panel');
    const row = h('div', 'fig-row');
    const label = h('label', undefined, 'order ');
    this.#select = h('select');
    for (const o of EULER_ORDERS) this.#select.append(new Option(`${o} (${o === o.toLowerCase() ? 'fixed axes' : 'moving axes'})`, o));
    this.#select.value = this.#order;
    this.#select.addEventListener('change', () => ((this.#order = this.#select.value as EulerOrder), this.render()));
    label.append(this.#select);
    const lockBtn = h('button', undefined, 'Set the middle angle to lock');
    lockBtn.type = 'button';
    lockBtn.addEventListener('click', () => {
      const proper = this.#order[0].toLowerCase() === this.#order[2].toLowerCase();
      this.#angles[1] = proper ? 0 : Math.PI / 2;
      this.#sliders[1].set(this.#angles[1]);
      this.render();
    });
    row.append(label, lockBtn);
    this.#sliders = [0, 1, 2].map((i) =>
      slider({ label: `${NAMES[i]} (angle ${i + 1})`, min: -Math.PI, max: Math.PI, step: 0.005, value: this.#angles[i], format: deg, onInput: (v) => ((this.#angles[i] = v), this.render()) }),
    );
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(row, ...this.#sliders.map((s) => s.root), this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#select.value = this.#order;
    this.#sliders.forEach((s, i) => s.set(this.#angles[i]));
  }

  protected render(): void {
    const v = this.#view;
    if (!v) return;
    const links = chain(this.#angles, this.#order);
    const rot = stages(links);
    v.begin();
    // The fixed stand: the outer pivot axis.
    const a0 = AXES[links[0].axis];
    v.line([[-a0[0] * 1.2, -a0[1] * 1.2, -a0[2] * 1.2], [a0[0] * 1.2, a0[1] * 1.2, a0[2] * 1.2]], { stroke: '#1d232b', width: 3 });
    const radii = [1.05, 0.88, 0.71];
    const pivots: Vec3[] = [];
    links.forEach((k, i) => {
      // Ring i turns about its own axis and holds the next ring's pivots, so it contains both axes.
      const own = AXES[k.axis];
      const nextName = i < 2 ? links[i + 1].axis : (['x', 'y', 'z'].find((c) => c !== k.axis && c !== links[1].axis) as 'x');
      const next = AXES[nextName === k.axis ? (['x', 'y', 'z'].find((c) => c !== k.axis) as 'x') : nextName];
      const pts = circlePoints(own, next, radii[i], 72).map((p) => rotate(rot[i], p));
      v.line(pts, { stroke: RING_COLORS[i], width: 6, opacity: 0.9 }, { closed: true, split: 4 });
      const axisW = rotate(rot[i], own);
      pivots.push(axisW);
      const r = radii[i] + 0.08;
      v.line([[-axisW[0] * r, -axisW[1] * r, -axisW[2] * r], [axisW[0] * r, axisW[1] * r, axisW[2] * r]], { stroke: RING_COLORS[i], width: 1.5, dash: '4 3' });
      v.label([axisW[0] * r, axisW[1] * r, axisW[2] * r], `${NAMES[k.index]} about ${k.axis}`, { fill: RING_COLORS[i], size: 12 });
    });
    drawLetter(v, rot[2], { offset: [0, 0, 0] });
    v.end();
    const align = Math.abs(pivots[0][0] * pivots[2][0] + pivots[0][1] * pivots[2][1] + pivots[0][2] * pivots[2][2]);
    const lockAngle = Math.acos(Math.min(1, align));
    const q = rot[2];
    const agrees = sameRotation(q, eulerToQuat(this.#angles, this.#order), 1e-12);
    const parts: (HTMLElement | string)[] = [];
    const proper = this.#order[0].toLowerCase() === this.#order[2].toLowerCase();
    if (lockAngle < 0.02) {
      parts.push(
        h('div', 'warn', `Gimbal lock: the inner and outer rings now turn about the same line (${deg(lockAngle)} apart). ${NAMES[links[0].index]} and ${NAMES[links[2].index]} do the same thing; only their ${proper ? 'sum or difference' : 'sum or difference'} matters, and one degree of freedom is gone.`),
      );
    } else {
      parts.push(h('div', undefined, `Angle between the outer and inner pivot axes: ${deg(lockAngle)} (lock at 0°: move ${NAMES[1]} to ${proper ? '0° or 180°' : '±90°'}).`));
    }
    parts.push(h('div', undefined, `The three rings together turn the object by the quaternion q = [${q.map((c) => fixed(c)).join(', ')}] of these angles in the order ${this.#order}.`));
    // The rings are composed turn by turn; the library's conversion must give the same rotation.
    if (!agrees) this.showErrors([`the rings' rotation differs from eulerToQuat(angles, "${this.#order}")`]);
    this.#out.replaceChildren(...parts);
  }
}
