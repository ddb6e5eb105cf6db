/** `<quat-euler-theorem>`: two orientations and the one axis and angle that carries the first to the second (report 2.x, Euler's theorem). */
import { conj, mul, sameRotation } from '../../lib/quat/algebra.ts';
import { eulerToQuat, quatToEuler } from '../../lib/quat/euler.ts';
import { fromAxisAngle, toAxisAngle } from '../../lib/quat/rotation.ts';
import type { Quat } from '../../lib/quat/types.ts';
import { drawAxes, type View3d } from '../../charts/svg3d.ts';
import { deg, drawLetter, FigureElement, h, parseKeyCount, quatText, slider, vecText } from './base.ts';

export class QuatEulerTheoremElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['keys'];
  }

  #keys: Quat[] = [fromAxisAngle([1, 0, 0], 0.4), fromAxisAngle([0.3, 1, 0.2], 1.5)];
  #s = 0;
  #view: View3d | undefined;
  #slider!: ReturnType<typeof slider>;
  #play!: HTMLButtonElement;
  #raf = 0;
  #out!: HTMLDivElement;
  #eulerSliders: ReturnType<typeof slider>[] = [];

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr(
      'keys',
      parseKeyCount(2, 'orientations'),
      e,
      (v) => (this.#keys = v),
    );
    return e;
  }

  protected build(): void {
    const { views, view } = this.singleView({ title: 'Orientation O (ghost), O′ (outlined) and the single turn between them', extent: 1.3 });
    this.#view = view;
    const panel = h('div', 'fig-panel');
    const row = h('div', 'fig-row');
    this.#play = h('button', undefined, 'Play the turn');
    this.#play.type = 'button';
    this.#play.addEventListener('click', () => this.toggle());
    row.append(this.#play);
    this.#slider = slider({ label: 'fraction of θ', min: 0, max: 1, step: 0.005, value: 0, onInput: (v) => ((this.#s = v), this.stop(), this.render()) });
    // O′ as Euler angles (order xyz, about fixed axes): moving them moves the axis l.
    const e = quatToEuler(this.#keys[1], 'xyz');
    const setEuler = () => {
      const a = this.#eulerSliders.map((sl) => Number(sl.input.value)) as [number, number, number];
      this.#keys = [this.#keys[0], eulerToQuat(a, 'xyz')];
      this.stop();
      this.render();
    };
    this.#eulerSliders = [0, 1, 2].map((i) => slider({ label: `O′: angle about ${'xyz'[i]}`, min: -Math.PI, max: Math.PI, step: 0.005, value: e[i], format: deg, onInput: setEuler }));
    this.#out = h('div', 'readout');
    panel.append(row, this.#slider.root, ...this.#eulerSliders.map((sl) => sl.root), this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    const e = quatToEuler(this.#keys[1], 'xyz');
    this.#eulerSliders.forEach((sl, i) => sl.set(e[i]));
  }

  private toggle(): void {
    if (this.#raf) return this.stop();
    if (this.#s >= 1) this.#s = 0;
    this.#play.textContent = 'Pause';
    let last = performance.now();
    const tick = (now: number) => {
      this.#s = Math.min(1, this.#s + (now - last) / 2500);
      last = now;
      this.#slider.set(this.#s);
      this.render();
      if (this.#s >= 1) return this.stop();
      this.#raf = requestAnimationFrame(tick);
    };
    this.#raf = requestAnimationFrame(tick);
  }

  private stop(): void {
    cancelAnimationFrame(this.#raf);
    this.#raf = 0;
    if (this.#play) this.#play.textContent = 'Play the turn';
  }

  protected override pause(): void {
    this.stop();
  }

  protected render(): void {
    const v = this.#view;
    if (!v) return;
    const [q0, q1] = this.#keys;
    // The turn r with r q0 = q1 (about the fixed axes): r = q1 q0*.
    const r = mul(q1, conj(q0));
    const { axis, angle } = toAxisAngle(r);
    const now = mul(fromAxisAngle(axis, this.#s * angle), q0);
    v.begin();
    drawAxes(v, 1.2);
    v.line([[-axis[0] * 1.35, -axis[1] * 1.35, -axis[2] * 1.35], [axis[0] * 1.35, axis[1] * 1.35, axis[2] * 1.35]], { stroke: '#1d232b', width: 2, dash: '7 4' });
    v.label([axis[0] * 1.35, axis[1] * 1.35, axis[2] * 1.35], 'l', { fill: '#1d232b', size: 15 });
    drawLetter(v, q0, { opacity: 0.22 });
    if (this.#s < 1) drawLetter(v, q1, { opacity: 0.22 });
    drawLetter(v, now);
    v.end();
    const ok = sameRotation(mul(fromAxisAngle(axis, angle), q0), q1, 1e-12);
    this.#out.replaceChildren(
      h('div', undefined, `O = ${quatText(q0)}, O′ = ${quatText(q1)}`),
      h('div', undefined, `One turn does it: axis l = ${vecText(axis)}, angle θ = ${deg(angle)}; now at ${deg(this.#s * angle)}.`),
      h('div', undefined, 'Turning O by θ about l lands exactly on O′: one rotation about one axis does it (Euler’s theorem).'),
    );
    // The axis and angle come from O⁻¹O′; turning O by them must land on O′.
    if (!ok) this.showErrors(['turning O by θ about l misses O′']);
  }
}
