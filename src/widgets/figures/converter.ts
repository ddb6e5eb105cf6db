/** `<quat-converter>`: Euler angles (all 12 orders), matrix, axis–angle and quaternion, each editable, the others following (report appendix B). */
import { negate, normalize } from '../../lib/quat/algebra.ts';
import { eulerToQuat, GIMBAL_LOCK_EPS, matrixToEuler, quatToEuler } from '../../lib/quat/euler.ts';
import { eulerToMatrix } from '../../lib/quat/euler.ts';
import { matrixToQuat, quatToMatrix, rotationError } from '../../lib/quat/matrix.ts';
import { fromAxisAngle, toAxisAngle } from '../../lib/quat/rotation.ts';
import type { Mat3, Quat, Vec3 } from '../../lib/quat/types.ts';
import { FigureElement, fixed, h, numberRow, parseChoice, quatText } from './base.ts';
import { EULER_ORDERS, parseOrder, type EulerOrder } from './euler-chain.ts';

const D = 180 / Math.PI;
type Source = 'quat' | 'axis-angle' | 'matrix' | 'euler';

export class QuatConverterElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['from', 'order'];
  }

  #q: Quat = eulerToQuat([0.4, 0.3, 0.2], 'xyz');
  #order: EulerOrder = 'xyz';
  #from: Source = 'euler';
  #flip = false;
  #euler!: ReturnType<typeof numberRow>;
  #axis!: ReturnType<typeof numberRow>;
  #quat!: ReturnType<typeof numberRow>;
  #matrix: ReturnType<typeof numberRow>[] = [];
  #select!: HTMLSelectElement;
  #out!: HTMLDivElement;
  #boxes = new Map<Source, HTMLFieldSetElement>();
  #filled = false;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('from', (t, w) => parseChoice(t, ['quat', 'axis-angle', 'matrix', 'euler'] as const, w), e, (v) => (this.#from = v));
    this.attr('order', parseOrder, e, (v) => (this.#order = v));
    return e;
  }

  private box(src: Source, title: string, ...rows: HTMLElement[]): HTMLFieldSetElement {
    const f = h('fieldset', 'conv-box');
    f.append(h('legend', undefined, title), ...rows);
    this.#boxes.set(src, f);
    return f;
  }

  private edit(src: Source, make: () => Quat): void {
    try {
      this.#q = make();
      this.#from = src;
      this.#flip = false;
      this.showErrors([]);
      this.render();
    } catch (e) {
      this.showErrors([`${src}: ${(e as Error).message}`]);
    }
  }

  protected build(): void {
    const panel = h('div', 'fig-panel conv');
    this.#select = h('select');
    for (const o of EULER_ORDERS) this.#select.append(new Option(`${o} (${o === o.toLowerCase() ? 'about fixed axes' : 'about moving axes'})`, o));
    this.#select.value = this.#order;
    this.#select.addEventListener('change', () => {
      this.#order = this.#select.value as EulerOrder;
      // The rotation stays; its angles in the new order are shown.
      if (this.#from === 'euler') this.#from = 'quat';
      this.render();
    });
    const orderLabel = h('label', undefined, 'order ');
    orderLabel.append(this.#select);
    this.#euler = numberRow('angles (°)', ['a₁', 'a₂', 'a₃'], [0, 0, 0], (v) => this.edit('euler', () => eulerToQuat(v.map((a) => a / D) as unknown as Vec3, this.#order)), 1);
    this.#axis = numberRow('axis, angle', ['x', 'y', 'z', 'θ°'], [1, 0, 0, 0], (v) =>
      this.edit('axis-angle', () => {
        if (Math.hypot(v[0], v[1], v[2]) === 0 && v[3] !== 0) throw new Error('a zero axis with a non-zero angle is no rotation');
        return Math.hypot(v[0], v[1], v[2]) === 0 ? ([1, 0, 0, 0] as Quat) : fromAxisAngle([v[0], v[1], v[2]], v[3] / D);
      }),
    );
    this.#quat = numberRow('q', ['w', 'x', 'y', 'z'], this.#q, (v) =>
      this.edit('quat', () => {
        if (v.every((c) => c === 0)) throw new Error('the zero quaternion is no rotation');
        return normalize(v as unknown as Quat);
      }),
    );
    // Three or four inputs do not fit beside a label in a half-width box: those rows put the label above.
    this.#euler.root.classList.add('stack');
    this.#axis.root.classList.add('stack');
    this.#quat.root.classList.add('stack');
    const readMatrix = () => this.#matrix.map((r) => r.inputs.map((i) => Number(i.value))) as unknown as Mat3;
    this.#matrix = [0, 1, 2].map((i) =>
      numberRow(`row ${i + 1}`, ['', '', ''], [0, 0, 0], () =>
        this.edit('matrix', () => {
          const m = readMatrix();
          const err = rotationError(m);
          if (err.orthonormality > 1e-3 || Math.abs(err.determinant - 1) > 1e-3) {
            throw new Error(`not a rotation: |MᵀM − I| up to ${err.orthonormality.toPrecision(2)}, det ${err.determinant.toPrecision(4)} (finish editing the row, or the nearest rotation is used once it is within 0.001)`);
          }
          return matrixToQuat(m, { orthonormalize: true });
        }),
      ),
    );
    const flip = h('button', undefined, 'Show −q instead');
    flip.type = 'button';
    flip.addEventListener('click', () => {
      this.#flip = !this.#flip;
      flip.textContent = this.#flip ? 'Show q instead' : 'Show −q instead';
      this.render();
    });
    const grid = h('div', 'conv-grid');
    grid.append(
      this.box('euler', 'Euler angles', orderLabel, this.#euler.root),
      this.box('matrix', 'Rotation matrix', ...this.#matrix.map((r) => r.root)),
      this.box('axis-angle', 'Axis and angle', this.#axis.root),
      this.box('quat', 'Unit quaternion', this.#quat.root, flip),
    );
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(grid, this.#out);
    this.frame.append(panel);
  }

  protected override onAttributes(): void {
    this.#select.value = this.#order;
  }

  protected render(): void {
    const q = this.#q;
    const shown = this.#flip ? negate(q) : q;
    const m = quatToMatrix(q);
    const e = quatToEuler(q, this.#order);
    const aa = toAxisAngle(q);
    const all = !this.#filled;
    this.#filled = true;
    if (all || this.#from !== 'euler') this.#euler.set(e.map((a) => a * D));
    if (all || this.#from !== 'axis-angle') this.#axis.set([...aa.axis, aa.angle * D]);
    if (all || this.#from !== 'quat' || this.#flip) this.#quat.set(shown);
    if (all || this.#from !== 'matrix') this.#matrix.forEach((r, i) => r.set(m[i]));
    for (const [src, box] of this.#boxes) box.classList.toggle('source', src === this.#from);
    const proper = this.#order[0].toLowerCase() === this.#order[2].toLowerCase();
    const mid = e[1];
    const lockMeasure = proper ? Math.abs(Math.sin(mid)) : Math.abs(Math.cos(mid));
    const back = eulerToQuat(e, this.#order);
    const same = Math.min(Math.max(...back.map((c, i) => Math.abs(c - q[i]))), Math.max(...back.map((c, i) => Math.abs(c + q[i]))));
    const mE = matrixToEuler(m, this.#order);
    const parts: HTMLElement[] = [];
    if (lockMeasure < 1e-6 || lockMeasure <= GIMBAL_LOCK_EPS) {
      parts.push(h('div', 'warn', `Gimbal lock in order ${this.#order}: a₂ = ${fixed(mid * D, 2)}°, so the first and third axes coincide and only a₁ ${proper ? '±' : '±'} a₃ is determined. The conversion sets a₃ = 0 and puts the whole turn into a₁ (${fixed(mE[0] * D, 2)}°).`));
    } else if (lockMeasure < 0.05) {
      parts.push(h('div', 'warn', `Close to gimbal lock (${proper ? 'sin' : 'cos'} a₂ = ${fixed(lockMeasure, 4)}): small changes of the rotation swing a₁ and a₃ widely.`));
    }
    parts.push(
      h('div', undefined, `q = ${quatText(q, 4)} and −q = ${quatText(negate(q), 4)} are the same rotation; the converter picks w ≥ 0${q[0] === 0 ? ' (here w = 0: the first non-zero component positive)' : ''}. Showing ${this.#flip ? '−q' : 'q'}: the matrix and angles do not change.`),
      h('div', same < 1e-12 ? 'ok' : 'warn', `Round trip angles → quaternion: back to ±q within ${same < 1e-15 ? '1e-15' : same.toExponential(1)}.`),
    );
    this.#out.replaceChildren(...parts);
  }
}
