/**
 * `<quat-sandwich>`: why a rotation is q p q* and not q p (report 3.3.6, proposition 14 and corollary 4).
 * Take q = [cos θ, sin θ n] and the vector p as the pure quaternion [0, p]. The plain product
 * q p = [−sin θ (n·p), cos θ p + sin θ n×p] has a scalar part (unless p ⟂ n), its vector part is shorter
 * than p, and the part of p across n turns by θ only. The sandwich q p q* has scalar part 0, keeps the
 * length and turns p about n by 2θ: a quaternion of angle θ rotates by twice that, the half angle.
 * Every product shown is the library's `mul` and `conj`; the rotation's angle is `toAxisAngle`.
 */
import type { Vec3 } from '../../lib/quat/types.ts';
import { drawAxes, type View3d } from '../../charts/svg3d.ts';
import { deg, FigureElement, fixed, h, numberRow, parseAxis, parseNumber, parseVec3, quatText, slider, legendRow } from './base.ts';
import { addv, crossv, dotv, lenv, sandwichNumbers, scalev, vec } from './numbers.ts';


export class QuatSandwichElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['axis', 'theta', 'vector'];
  }

  #axis: Vec3 = [0, 0, 1];
  #theta = 0.5;
  #p: Vec3 = [1, 0, 0.5];
  #view: View3d | undefined;
  #out!: HTMLDivElement;
  #thetaSlider!: ReturnType<typeof slider>;
  #axisRow!: ReturnType<typeof numberRow>;
  #pRow!: ReturnType<typeof numberRow>;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('axis', parseAxis, e, (v) => (this.#axis = v));
    this.attr('theta', (t, w) => parseNumber(t, w, -3.2, 3.2), e, (v) => (this.#theta = v));
    this.attr('vector', parseVec3, e, (v) => (this.#p = v));
    return e;
  }

  protected build(): void {
    const { views, view } = this.singleView({ title: 'A vector p, the vector part of q p, and q p q*', extent: 1.3, yaw: -1.0, pitch: 0.45 });
    this.#view = view;
    const panel = h('div', 'fig-panel');
    const legend = legendRow([
      ['#0072B2', 'p'],
      ['#56B4E9', 'vector part of q p (dashed): shorter, turned by θ'],
      ['#D55E00', 'q p q*: same length, turned by 2θ'],
    ] as const);
    this.#thetaSlider = slider({ label: 'angle θ of q', min: -Math.PI, max: Math.PI, step: 0.01, value: this.#theta, format: deg, onInput: (v) => ((this.#theta = v), this.render()) });
    this.#axisRow = numberRow('axis n', ['x', 'y', 'z'], this.#axis, (v) => {
      if (Math.hypot(v[0], v[1], v[2]) === 0) return this.showErrors(['axis n: the zero vector is no axis']);
      this.showErrors([]);
      this.#axis = v as unknown as Vec3;
      this.render();
    });
    this.#pRow = numberRow('vector p', ['x', 'y', 'z'], this.#p, (v) => ((this.#p = v as unknown as Vec3), this.render()));
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(legend, this.#thetaSlider.root, this.#axisRow.root, this.#pRow.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#thetaSlider.set(this.#theta);
    this.#axisRow.set(this.#axis);
    this.#pRow.set(this.#p);
  }

  /** The numbers shown, for scripts and tests. */
  get numbers(): ReturnType<typeof sandwichNumbers> & { axis: Vec3; theta: number; p: Vec3 } {
    const n = scalev(this.#axis, 1 / lenv(this.#axis));
    return { ...sandwichNumbers(n, this.#theta, this.#p), axis: n, theta: this.#theta, p: this.#p };
  }

  protected render(): void {
    const v = this.#view;
    if (!v) return;
    const { axis: n, theta, p, q, qp, qpq, turnPlain, turnSandwich, rotationAngle } = this.numbers;
    const par = scalev(n, dotv(p, n));
    const perp = addv(p, scalev(par, -1));
    const rp = lenv(perp);
    v.begin();
    drawAxes(v);
    v.line([scalev(n, -1.35), scalev(n, 1.35)], { stroke: '#1d232b', width: 1.5, dash: '6 4' });
    v.label(scalev(n, 1.35), 'n', { fill: '#1d232b' });
    if (rp > 1e-9) {
      // The circle p's tip travels on, and the arcs θ (plain product) and 2θ (sandwich).
      const e1 = scalev(perp, 1 / rp);
      const e2 = crossv(n, e1);
      const at = (a: number, r = rp) => addv(par, addv(scalev(e1, r * Math.cos(a)), scalev(e2, r * Math.sin(a))));
      const circle: Vec3[] = [];
      const arc1: Vec3[] = [];
      const arc2: Vec3[] = [];
      for (let i = 0; i <= 72; i++) {
        circle.push(at((2 * Math.PI * i) / 72));
        arc1.push(at((turnPlain * i) / 72, rp * 0.45));
        arc2.push(at((turnSandwich * i) / 72, rp * 0.7));
      }
      v.line(circle, { stroke: '#9aa3ae', width: 1 }, { split: 6 });
      v.line(arc1, { stroke: '#56B4E9', width: 2.5 }, { split: 6 });
      v.label(at(turnPlain / 2, rp * 0.45), 'θ', { fill: '#2a7fb0' });
      v.line(arc2, { stroke: '#D55E00', width: 2.5, opacity: 0.7 }, { split: 6 });
      v.label(at(turnSandwich / 2, rp * 0.7), '2θ', { fill: '#b34d00' });
    }
    v.arrow([0, 0, 0], p, { stroke: '#0072B2', width: 3 });
    v.label(p, 'p', { fill: '#0072B2' });
    v.arrow([0, 0, 0], vec(qp), { stroke: '#56B4E9', width: 2.5, dash: '5 3' });
    v.label(vec(qp), 'vec(q p)', { fill: '#2a7fb0' }, 6, 14);
    v.arrow([0, 0, 0], vec(qpq), { stroke: '#D55E00', width: 3 });
    v.label(vec(qpq), 'q p q*', { fill: '#b34d00' });
    v.end();

    const np = dotv(n, p);
    const zero = (x: number) => (Math.abs(x) < 1e-15 ? '0' : x.toExponential(1));
    this.#out.replaceChildren(
      h('div', undefined, `q = [cos θ, sin θ n] = ${quatText(q)}   (θ = ${deg(theta)})`),
      h('div', undefined, `p as a quaternion: [0, p] = ${quatText([0, p[0], p[1], p[2]])}, length ${fixed(lenv(p))}`),
      h('div', Math.abs(qp[0]) > 1e-9 ? 'warn' : undefined, `q p = ${quatText(qp)}: scalar part −sin θ (n·p) = ${fixed(qp[0])}${Math.abs(qp[0]) > 1e-9 ? ' (not 0: q p is no vector)' : Math.abs(Math.sin(theta)) < 1e-12 ? ' (0 because sin θ = 0: q is the real number ±1)' : ' (0 only because p ⟂ n)'}; vector part of length ${fixed(lenv(vec(qp)))}, turned by ${deg(turnPlain)} about n.`),
      h('div', 'ok', `q p q* = ${quatText(qpq)}: scalar part ${zero(qpq[0])}, length ${fixed(lenv(vec(qpq)))}, turned by ${deg(turnSandwich)} about n = 2θ.`),
      h('div', undefined, `So the rotation of q is 2θ = ${deg(rotationAngle)} (corollary 4${Math.abs(theta) > Math.PI / 2 ? ', taken in [0°, 180°]' : ''}): to rotate by an angle α, a quaternion uses the half angle α/2.${Math.abs(np) < 1e-12 ? '' : ` Here n·p = ${fixed(np)}.`}`),
    );
  }
}
