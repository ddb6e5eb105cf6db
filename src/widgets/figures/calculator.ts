/** `<quat-calculator>`: edit p and q; pq against qp (their difference is 2[0, v_p × v_q], report 3.3.1), conjugates, inverses and norms. */
import { conj, inverse, mul, norm, sub } from '../../lib/quat/algebra.ts';
import type { Quat } from '../../lib/quat/types.ts';
import { FigureElement, fixed, h, numberRow, parseQuat, quatText, tableWrap } from './base.ts';

const WXYZ = ['w', 'x', 'y', 'z'];

export class QuatCalculatorElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['p', 'q'];
  }

  #p: Quat = [0.5, 0.5, 0.5, 0.5];
  #q: Quat = [0, 1, 0, 0];
  #rows: ReturnType<typeof numberRow>[] = [];
  #table!: HTMLTableSectionElement;
  #check!: HTMLParagraphElement;

  protected readAttributes(): string[] {
    const errors: string[] = [];
    this.attr('p', parseQuat, errors, (v) => (this.#p = v));
    this.attr('q', parseQuat, errors, (v) => (this.#q = v));
    return errors;
  }

  protected build(): void {
    const panel = h('div', 'fig-panel');
    const set = (i: number) => (v: number[]) => {
      if (v.every((c) => c === 0)) {
        this.showErrors([`${i ? 'q' : 'p'} is the zero quaternion: it has no inverse`]);
        return;
      }
      this.showErrors([]);
      if (i === 0) this.#p = v as unknown as Quat;
      else this.#q = v as unknown as Quat;
      this.render();
    };
    this.#rows = [numberRow('p', WXYZ, this.#p, set(0)), numberRow('q', WXYZ, this.#q, set(1))];
    const wrap = tableWrap('Calculator table');
    const table = h('table', 'fig-table');
    const head = h('thead');
    const tr = h('tr');
    // The corner over the row names is an empty cell, not a header without a name.
    tr.append(h('td'));
    for (const t of ['w', 'x', 'y', 'z', 'norm']) tr.append(h('th', undefined, t));
    head.append(tr);
    this.#table = h('tbody');
    table.append(head, this.#table);
    table.setAttribute('aria-label', 'Products, conjugates, inverses and norms of p and q');
    wrap.append(table);
    this.#check = h('p', 'readout');
    this.#check.setAttribute('aria-live', 'polite');
    panel.append(...this.#rows.map((r) => r.root), wrap, this.#check);
    this.frame.append(panel);
  }

  protected override onAttributes(): void {
    this.#rows[0]?.set(this.#p);
    this.#rows[1]?.set(this.#q);
  }

  protected render(): void {
    const p = this.#p;
    const q = this.#q;
    const pq = mul(p, q);
    const qp = mul(q, p);
    const d = sub(pq, qp);
    // Report 3.3.1: pq − qp = [0, 2 v_p × v_q], the only part of the product that depends on the order.
    const cross: Quat = [0, 2 * (p[2] * q[3] - p[3] * q[2]), 2 * (p[3] * q[1] - p[1] * q[3]), 2 * (p[1] * q[2] - p[2] * q[1])];
    const rows: [string, Quat, string?][] = [
      ['p q', pq],
      ['q p', qp],
      ['p q − q p', d, 'diff'],
      ['2 [0, v_p × v_q]', cross],
      ['p*', conj(p)],
      ['q*', conj(q)],
      ['p⁻¹ = p*/‖p‖²', inverse(p)],
      ['q⁻¹ = q*/‖q‖²', inverse(q)],
      ['p p⁻¹', mul(p, inverse(p))],
    ];
    this.#table.replaceChildren(
      ...rows.map(([name, v, cls]) => {
        const tr = h('tr');
        tr.append(h('th', undefined, name));
        v.forEach((c) => {
          const td = h('td', cls && Math.abs(c) > 1e-12 ? cls : undefined, fixed(c, 4));
          tr.append(td);
        });
        tr.append(h('td', undefined, fixed(norm(v), 4)));
        return tr;
      }),
    );
    const np = norm(p);
    const nq = norm(q);
    const npq = norm(pq);
    const commute = Math.max(...d.map(Math.abs)) < 1e-12;
    this.#check.replaceChildren(
      h('b', undefined, '‖pq‖ = ‖p‖‖q‖: '),
      `${fixed(npq, 6)} = ${fixed(np, 4)} × ${fixed(nq, 4)} = ${fixed(np * nq, 6)} (difference ${npq === np * nq ? '0' : Math.abs(npq - np * nq).toExponential(1)}). `,
      h('span', commute ? 'ok' : 'warn', commute ? 'Here pq = qp: the vector parts are parallel (or one is zero).' : `pq ≠ qp: the order matters. p = ${quatText(p, 2)}, q = ${quatText(q, 2)}.`),
    );
  }
}
