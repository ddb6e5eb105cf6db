/**
 * `<quat-euler-order>`: the same three turns — an angle about x, one about y, one about z — applied in two
 * different orders (report figure 4.1): the results differ. Orders are the Tait–Bryan ones (three distinct axes).
 */
import { eulerToQuat } from '../../lib/quat/euler.ts';
import { dot } from '../../lib/quat/algebra.ts';
import type { Quat } from '../../lib/quat/types.ts';
import { createView3d, drawAxes, type View3d } from '../../charts/svg3d.ts';
import { FigureElement, deg, drawLetter, h, parseVec3, quatText, slider } from './base.ts';
import { chain, EULER_ORDERS, stages, type EulerOrder } from './euler-chain.ts';

const TAIT_BRYAN = EULER_ORDERS.filter((o) => new Set(o.toLowerCase()).size === 3);
const AXIS_INDEX: Record<string, number> = { x: 0, y: 1, z: 2 };

export class QuatEulerOrderElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['angles', 'orders'];
  }

  #angles: [number, number, number] = [Math.PI / 2, Math.PI / 4, 0];
  #orders: EulerOrder[] = ['xyz', 'yxz'];
  #views: View3d[] = [];
  #titles: HTMLElement[] = [];
  #selects: HTMLSelectElement[] = [];
  #sliders: ReturnType<typeof slider>[] = [];
  #step = 3;
  #stepSlider!: ReturnType<typeof slider>;
  #out!: HTMLDivElement;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('angles', parseVec3, e, (v) => (this.#angles = [v[0], v[1], v[2]]));
    this.attr(
      'orders',
      (t, what) => {
        const list = t.split(',').map((s) => s.trim());
        if (list.length !== 2) throw new Error(`${what}: give two orders, e.g. xyz,yxz`);
        for (const o of list) if (!(TAIT_BRYAN as readonly string[]).includes(o)) throw new Error(`${what}: "${o}" is not an order of three distinct axes (${TAIT_BRYAN.join(', ')})`);
        return list as EulerOrder[];
      },
      e,
      (v) => (this.#orders = v),
    );
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views compact');
    const cells = [0, 1, 2].map(() => h('div', 'fig-view'));
    this.#titles = cells.map((c) => {
      const t = h('p', 'fig-view-title');
      c.append(t);
      return t;
    });
    views.append(...cells);
    this.#views = cells.map((c, i) => createView3d(c, { title: i ? `The object after the rotations in order ${i}` : 'The object before', width: 300, height: 280, extent: 1.15, onOrbit: () => this.render() }));
    const panel = h('div', 'fig-panel');
    const row = h('div', 'fig-row');
    this.#selects = [0, 1].map((i) => {
      const l = h('label', undefined, `order ${i + 1} `);
      const s = h('select');
      for (const o of TAIT_BRYAN) s.append(new Option(`${o} (${o === o.toLowerCase() ? 'fixed' : 'moving'} axes)`, o));
      s.value = this.#orders[i];
      s.addEventListener('change', () => ((this.#orders[i] = s.value as EulerOrder), this.render()));
      l.append(s);
      row.append(l);
      return s;
    });
    this.#sliders = [0, 1, 2].map((i) => slider({ label: `angle about ${'xyz'[i]}`, min: -Math.PI, max: Math.PI, step: 0.005, value: this.#angles[i], format: deg, onInput: (v) => ((this.#angles[i] = v), this.render()) }));
    this.#stepSlider = slider({ label: 'rotations applied', min: 0, max: 3, step: 1, value: 3, format: (v) => `${v} of 3`, onInput: (v) => ((this.#step = v), this.render()) });
    this.#out = h('div', 'readout');
    panel.append(row, ...this.#sliders.map((s) => s.root), this.#stepSlider.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#selects.forEach((s, i) => (s.value = this.#orders[i]));
    this.#sliders.forEach((s, i) => s.set(this.#angles[i]));
  }

  /** The rotation after the first `k` elementary turns, in the order they are applied. */
  /** The order's own angle triple: each axis keeps its angle whatever the order. */
  private anglesFor(order: EulerOrder): [number, number, number] {
    const l = order.toLowerCase();
    return [this.#angles[AXIS_INDEX[l[0]]], this.#angles[AXIS_INDEX[l[1]]], this.#angles[AXIS_INDEX[l[2]]]];
  }

  private partial(order: EulerOrder, k: number): { q: Quat; text: string } {
    const links = chain(this.anglesFor(order), order);
    const moving = order !== order.toLowerCase();
    // About fixed axes the innermost link acts first; about moving axes the outermost does. Either way
    // the partial rotation is the product of the applied links, outermost first.
    const applied = moving ? links.slice(0, k) : [...links].reverse().slice(0, k);
    const q = k === 0 ? ([1, 0, 0, 0] as Quat) : stages(moving ? applied : [...applied].reverse())[k - 1];
    const text = applied.length ? applied.map((l) => `${deg(l.angle)} about ${moving ? 'moving ' : ''}${l.axis}`).join(', then ') : 'nothing yet';
    return { q, text };
  }

  protected render(): void {
    if (this.#views.length < 3) return;
    const results: Quat[] = [];
    this.#titles[0].textContent = 'Before';
    this.#views.forEach((v, i) => {
      v.begin();
      drawAxes(v, 1.05);
      if (i === 0) {
        drawLetter(v, [1, 0, 0, 0]);
      } else {
        const o = this.#orders[i - 1];
        const p = this.partial(o, this.#step);
        results.push(this.#step === 3 ? eulerToQuat(this.anglesFor(o), o) : p.q);
        this.#titles[i].textContent = `Order ${o}: ${p.text}`;
        drawLetter(v, p.q);
      }
      v.end();
    });
    const d = 2 * Math.acos(Math.min(1, Math.abs(dot(results[0], results[1]))));
    this.#out.replaceChildren(
      h('div', undefined, `${this.#orders[0]}: q = ${quatText(results[0])}; ${this.#orders[1]}: q = ${quatText(results[1])}`),
      h('div', d < 1e-9 ? 'ok' : 'warn', d < 1e-9 ? 'The two orders give the same orientation here.' : `The two results differ by a rotation of ${deg(d)}.`),
    );
  }
}
