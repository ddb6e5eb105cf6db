/**
 * `<quat-long-way>`: the long way round (report footnote 7, propositions 18 and 29). Three keys, each a
 * small rotation (default 20°) from the one before. Negating the middle key, q₁ → −q₁, changes no
 * rotation (prop. 18), but q₀·q₁ turns negative, and Slerp and Squad, which follow the arc of S³ between
 * the quaternions they are given, now take the long arc: the object turns 360° − 20° = 340° per interval
 * instead of 20°. The library's alignment (`alignHemispheres`, on by default in quatlab) negates a key
 * whose dot product with the previous one is negative, before Squad's control points are computed too;
 * here it is off unless the reader switches it on.
 *
 * The curves are the library's `sampleCurve` with `align` as chosen; the angle turned is the sum of
 * `angularSpeed` (report cor. 4, per frame) and the arc on S³ is `arcLength`.
 */
import { rotate } from '../../lib/quat/rotation.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import { createView3d, drawAxes, type View3d } from '../../charts/svg3d.ts';
import { deg, drawLetter, FigureElement, fixed, h, parseChoice, parseNumber, quatText, slider } from './base.ts';
import { LONG_WAY_FRAMES, LONG_WAY_METHODS as METHODS, longWayNumbers } from './numbers.ts';

const COLORS = { slerp: '#0072B2', squad: '#D55E00' } as const;
/** The body axis whose tip the views trace. */
const TIP: Vec3 = [0, 1.1, 0];


export class QuatLongWayElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['angle', 'flip', 'align'];
  }

  #angle = (20 * Math.PI) / 180;
  #flip = false;
  #align = false;
  #frame = 15;
  #views: View3d[] = [];
  #out!: HTMLDivElement;
  #flipBox!: HTMLInputElement;
  #alignBox!: HTMLInputElement;
  #frameSlider!: ReturnType<typeof slider>;
  #angleSlider!: ReturnType<typeof slider>;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('angle', (t, w) => parseNumber(t, w, 0.05, 1.5), e, (v) => (this.#angle = v));
    this.attr('flip', (t, w) => parseChoice(t, ['on', 'off'], w), e, (v) => (this.#flip = v === 'on'));
    this.attr('align', (t, w) => parseChoice(t, ['on', 'off'], w), e, (v) => (this.#align = v === 'on'));
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views compact');
    const cells = METHODS.map((m) => {
      const c = h('div', 'fig-view');
      c.append(h('p', 'fig-view-title', `${m === 'slerp' ? 'Slerp' : 'Squad'}: the R and the path of its tip`));
      return c;
    });
    views.append(...cells);
    this.#views = cells.map((c, i) => createView3d(c, { title: `The letter R along the ${METHODS[i]} curve, with the path its tip travels`, width: 320, height: 280, extent: 1.35, onOrbit: () => this.render() }));
    const panel = h('div', 'fig-panel');
    const box = (label: string, checked: boolean, on: (v: boolean) => void) => {
      const l = h('label', 'fig-row');
      const b = h('input');
      b.type = 'checkbox';
      b.checked = checked;
      b.addEventListener('change', () => on(b.checked));
      l.append(b, label);
      return { l, b };
    };
    const f = box('negate the middle key, q₁ → −q₁', this.#flip, (v) => ((this.#flip = v), this.render()));
    const a = box('align the keys first (the library’s default)', this.#align, (v) => ((this.#align = v), this.render()));
    this.#flipBox = f.b;
    this.#alignBox = a.b;
    this.#angleSlider = slider({ label: 'angle between keys', min: 0.05, max: 1.5, step: 0.01, value: this.#angle, format: deg, onInput: (v) => ((this.#angle = v), this.render()) });
    this.#frameSlider = slider({ label: 'frame', min: 0, max: LONG_WAY_FRAMES - 1, step: 1, value: this.#frame, format: (v) => `${v} / ${LONG_WAY_FRAMES - 1}`, onInput: (v) => ((this.#frame = v), this.render()) });
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(f.l, a.l, this.#angleSlider.root, this.#frameSlider.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#flipBox.checked = this.#flip;
    this.#alignBox.checked = this.#align;
    this.#angleSlider.set(this.#angle);
  }

  /** The numbers shown, for scripts and tests. */
  get numbers(): ReturnType<typeof longWayNumbers> {
    return longWayNumbers(this.#angle, this.#flip, this.#align);
  }

  protected render(): void {
    if (!this.#views.length) return;
    const r = this.numbers;
    METHODS.forEach((m, i) => {
      const v = this.#views[i]!;
      const { frames, keyIndices } = r.curves[m].curve;
      const at = (f: number): Quat => [frames[4 * f]!, frames[4 * f + 1]!, frames[4 * f + 2]!, frames[4 * f + 3]!];
      const path: Vec3[] = [];
      for (let f = 0; f < LONG_WAY_FRAMES; f++) path.push(rotate(at(f), TIP));
      v.begin();
      drawAxes(v, 0.9);
      v.line(path, { stroke: COLORS[m], width: 2.5 }, { split: 30 });
      for (const k of keyIndices) v.dot(rotate(at(k), TIP), 4.5, { fill: '#1d232b', stroke: '#fff', width: 1 });
      drawLetter(v, at(this.#frame));
      v.dot(rotate(at(this.#frame), TIP), 5.5, { fill: COLORS[m], stroke: '#fff', width: 1.2 });
      v.end();
    });
    const [d01, d12] = r.dots;
    const lines = [
      ...(this.#flip ? [h('div', undefined, 'q₁ is negated: −q₁ is the same rotation as q₁ (proposition 18), but the opposite point of S³.')] : []),
      h('div', undefined, `keys: q₀ = ${quatText(r.keys[0]!)}, q₁ = ${quatText(r.keys[1]!)}, q₂ = ${quatText(r.keys[2]!)}`),
      h('div', d01 < 0 || d12 < 0 ? 'warn' : undefined, `dot products: q₀·q₁ = ${fixed(d01)}, q₁·q₂ = ${fixed(d12)}${d01 < 0 || d12 < 0 ? ' (negative: the short arc to −q₁ is the one not taken)' : ''}`),
    ];
    if (this.#align) {
      const flipped = r.used.some((q, k) => q[0] !== r.keys[k]![0]);
      lines.push(
        h(
          'div',
          'ok',
          `aligned first: a key whose dot product with the previous key is negative is negated${flipped ? `; here q₁ was, so Slerp and Squad get dot products ${fixed(r.usedDots[0]!)} and ${fixed(r.usedDots[1]!)}` : '; here none is'}.`,
        ),
      );
    }
    for (const m of METHODS) {
      const c = r.curves[m];
      const long = c.turned > Math.PI;
      lines.push(
        h('div', long ? 'warn' : undefined, `${m === 'slerp' ? 'Slerp' : 'Squad'}: the R turns ${deg(c.turnedFirst)} + ${deg(c.turnedSecond)} = ${deg(c.turned)} in all, for keys ${deg(this.#angle)} apart; its path on S³ is ${fixed(c.arc)} long.`),
      );
    }
    this.#out.replaceChildren(...lines);
  }
}
