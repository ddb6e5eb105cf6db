/**
 * `<quat-worked-example>`: four keys followed with their real numbers (report chapter 6). For the pair
 * q₁, q₂: the relative rotation q₁⁻¹q₂, its logarithm [0, θn] (def. 14) and exp back (def. 15); Slerp at
 * h computed as q₁(q₁⁻¹q₂)^h (eq. 6.4) and by the sine form (eq. 6.13); Squad's control points s₁, s₂
 * (eq. 6.15) drawn in the tangent space at their keys, where log(q_i⁻¹s_i) is minus a quarter of the sum
 * of log(q_i⁻¹q_{i+1}) and log(q_i⁻¹q_{i−1}); and Spring's gradient descent (report 6.3.7, the `paper`
 * solver's step function) run one iteration at a time, its energy F and largest gradient component
 * printed at every step. All numbers come from src/lib (see ./numbers.ts).
 */
import type { PaperState } from '../../lib/spring/paper.ts';
import { squad } from '../../lib/interp/squad.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import { createView3d, drawAxes, type View3d } from '../../charts/svg3d.ts';
import { deg, FigureElement, fixed, h, parseKeyCount, parseNumber, quatText, slider, vecText, legendRow } from './base.ts';
import { addv, scalev, workedNumbers, WORKED_KEYS } from './numbers.ts';
import { WORKED_FRAMES, workedSpringSolver } from './worked-spring.ts';

const parseKeys = parseKeyCount(4, 'key frames');

interface StepRow {
  readonly iteration: number;
  readonly energy: number;
  readonly gradientNorm: number;
  readonly stepLength: number;
}

export class QuatWorkedExampleElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['keys', 'h'];
  }

  #keys: Quat[] = WORKED_KEYS.slice();
  #h = 0.3;
  #views: View3d[] = [];
  #keysOut!: HTMLDivElement;
  #logOut!: HTMLDivElement;
  #slerpOut!: HTMLDivElement;
  #squadOut!: HTMLDivElement;
  #springOut!: HTMLDivElement;
  #springTable!: HTMLTableSectionElement;
  #hSlider!: ReturnType<typeof slider>;
  #solver: ReturnType<typeof workedSpringSolver> | undefined;
  #rows: StepRow[] = [];
  #stepButtons: HTMLButtonElement[] = [];

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('keys', parseKeys, e, (v) => ((this.#keys = v), this.#resetSpring()));
    this.attr('h', (t, w) => parseNumber(t, w, 0, 1), e, (v) => (this.#h = v));
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views');
    const cells = [1, 2].map((i) => {
      const c = h('div', 'fig-view');
      c.append(h('p', 'fig-view-title', `Tangent space at q${i === 1 ? '₁' : '₂'}: how s${i === 1 ? '₁' : '₂'} is built`));
      return c;
    });
    views.append(...cells);
    this.#views = cells.map((c, k) => createView3d(c, { title: `The tangent space at key ${k + 1}: log of the way to each neighbour and to Squad's control point`, width: 320, height: 280, extent: 0.6, onOrbit: () => this.render() }));

    const panel = h('div', 'fig-panel');
    const legend = legendRow([
      ['#0072B2', 'log(qᵢ⁻¹qᵢ₊₁): towards the next key'],
      ['#56B4E9', 'log(qᵢ⁻¹qᵢ₋₁): towards the previous key'],
      ['#9aa3ae', 'their sum (dashed)'],
      ['#D55E00', 'log(qᵢ⁻¹sᵢ) = −¼ of the sum'],
    ] as const);
    const section = (title: string) => h('p', 'fig-view-title', title);
    this.#keysOut = h('div', 'readout mono');
    this.#logOut = h('div', 'readout mono');
    this.#hSlider = slider({ label: 'h between q₁ and q₂', min: 0, max: 1, step: 0.01, value: this.#h, onInput: (v) => ((this.#h = v), this.render()) });
    this.#slerpOut = h('div', 'readout mono');
    this.#squadOut = h('div', 'readout mono');
    this.#slerpOut.setAttribute('aria-live', 'polite');

    const buttons = h('div', 'fig-row');
    const mk = (label: string, n: number) => {
      const b = h('button', undefined, label);
      b.type = 'button';
      b.addEventListener('click', () => this.step(n));
      return b;
    };
    this.#stepButtons = [mk('Step', 1), mk('10 steps', 10), mk('100 steps', 100)];
    const reset = h('button', undefined, 'Start again');
    reset.type = 'button';
    reset.addEventListener('click', () => (this.#resetSpring(), this.#renderSpring()));
    buttons.append(...this.#stepButtons, reset);
    this.#springOut = h('div', 'readout');
    this.#springOut.setAttribute('aria-live', 'polite');
    const wrap = h('div', 'table-wrap');
    const table = h('table', 'fig-table');
    const head = h('thead');
    const tr = h('tr');
    for (const t of ['iteration', 'energy F', 'largest |∇F|', 'step e']) tr.append(h('th', undefined, t));
    head.append(tr);
    this.#springTable = h('tbody');
    table.append(head, this.#springTable);
    wrap.append(table);

    panel.append(
      section('1 · The keys (aligned into one hemisphere, as the library does)'),
      this.#keysOut,
      section('2 · From q₁ to q₂: the relative rotation, its log and exp'),
      this.#logOut,
      section('3 · Slerp at h, two ways'),
      this.#hSlider.root,
      this.#slerpOut,
      section('4 · Squad’s control points (eq. 6.15), drawn above'),
      legend,
      this.#squadOut,
      section(`5 · Spring by gradient descent (the paper solver, ${WORKED_FRAMES} frames), one iteration at a time`),
      buttons,
      this.#springOut,
      wrap,
    );
    this.frame.append(views, panel);
    this.#resetSpring();
  }

  protected override onAttributes(): void {
    this.#hSlider.set(this.#h);
  }

  #resetSpring(): void {
    this.#solver = undefined;
    this.#rows = [];
  }

  #ensureSolver(): ReturnType<typeof workedSpringSolver> {
    if (!this.#solver) {
      this.#solver = workedSpringSolver(this.#keys);
      this.#rows = [this.#row(this.#solver.state)];
    }
    return this.#solver;
  }

  #row(s: PaperState): StepRow {
    return { iteration: s.iteration, energy: s.energy, gradientNorm: s.gradientNorm, stepLength: s.stepLength };
  }

  /** Runs n more iterations of the paper solver, one at a time, recording each; returns the rows so far. */
  step(n = 1): readonly StepRow[] {
    const solver = this.#ensureSolver();
    for (let k = 0; k < n && !solver.state.done; k++) this.#rows.push(this.#row(solver.step(1) as PaperState));
    this.#renderSpring();
    return this.#rows;
  }

  /** Every Spring iteration so far (iteration 0 is the Slerp start), for scripts and tests. */
  get springRows(): readonly StepRow[] {
    this.#ensureSolver();
    return this.#rows;
  }

  /** The numbers shown, for scripts and tests. */
  get numbers(): ReturnType<typeof workedNumbers> {
    return workedNumbers(this.#keys, this.#h);
  }

  protected render(): void {
    if (!this.#views.length) return;
    const r = this.numbers;
    const sub = ['₀', '₁', '₂', '₃'];
    this.#keysOut.replaceChildren(...r.keys.map((q, i) => h('div', undefined, `q${sub[i]} = ${quatText(q, 4)}`)));
    this.#logOut.replaceChildren(
      h('div', undefined, `q₁⁻¹q₂ = ${quatText(r.rel, 4)}`),
      h('div', undefined, `log(q₁⁻¹q₂) = [0, θn] = ${quatText(r.log, 4)}: θ = ${fixed(r.angle, 4)} rad = ${deg(r.angle)}, so q₁ to q₂ is a turn of 2θ = ${deg(2 * r.angle)}`),
      h('div', undefined, `exp(log(q₁⁻¹q₂)) = ${quatText(r.back, 4)} (back where it started)`),
    );
    const hh = this.#h;
    this.#slerpOut.replaceChildren(
      h('div', undefined, `(q₁⁻¹q₂)^h = exp(h·log(q₁⁻¹q₂)) = ${quatText(r.relPowH, 4)}`),
      h('div', undefined, `q₁(q₁⁻¹q₂)^h (6.4) = ${quatText(r.powForm, 4)}`),
      h('div', undefined, `sin((1−h)θ)/sin θ · q₁ + sin(hθ)/sin θ · q₂ (6.13) = ${quatText(r.sineForm, 4)}`),
      h('div', r.slerpDiff < 1e-12 ? 'ok' : 'warn', `at h = ${fixed(hh, 2)} the two forms differ by ${r.slerpDiff < 1e-16 ? '0' : r.slerpDiff.toExponential(1)}`),
    );
    const [t1, t2] = r.tangent;
    this.#squadOut.replaceChildren(
      ...r.tangent.flatMap((t) => [
        h('div', undefined, `at q${sub[t.i]}: log(q⁻¹q${sub[t.i + 1]}) = ${vecText(t.toNext, 4)}, log(q⁻¹q${sub[t.i - 1]}) = ${vecText(t.toPrev, 4)}`),
        h('div', undefined, `   −¼ of their sum = ${vecText(t.toS, 4)} → s${sub[t.i]} = q${sub[t.i]} exp(…) = ${quatText(t.s, 4)}`),
      ]),
      h('div', undefined, `Squad(q₁, q₂, s₁, s₂; h) (6.14) at h = ${fixed(hh, 2)}: ${quatText(squad(r.keys[1]!, r.keys[2]!, t1!.s, t2!.s, hh), 4)}`),
    );
    r.tangent.forEach((t, k) => {
      const v = this.#views[k]!;
      const sum: Vec3 = addv(t.toNext, t.toPrev);
      v.begin();
      drawAxes(v, 0.45);
      v.arrow([0, 0, 0], t.toNext, { stroke: '#0072B2', width: 2.6 });
      v.label(t.toNext, `to q${sub[t.i + 1]}`, { fill: '#0072B2' });
      v.arrow([0, 0, 0], t.toPrev, { stroke: '#56B4E9', width: 2.6 });
      v.label(t.toPrev, `to q${sub[t.i - 1]}`, { fill: '#2a7fb0' });
      v.line([t.toNext, sum], { stroke: '#9aa3ae', width: 1.2, dash: '4 3' });
      v.line([t.toPrev, sum], { stroke: '#9aa3ae', width: 1.2, dash: '4 3' });
      v.arrow([0, 0, 0], sum, { stroke: '#9aa3ae', width: 1.6, dash: '4 3' });
      v.arrow([0, 0, 0], scalev(sum, -0.25), { stroke: '#D55E00', width: 3 });
      v.label(scalev(sum, -0.25), `s${sub[t.i]}`, { fill: '#b34d00' }, 6, 14);
      v.dot([0, 0, 0], 3.5, { fill: '#1d232b' });
      v.label([0, 0, 0], `q${sub[t.i]}`, { fill: '#1d232b' }, -22, 16);
      v.end();
    });
    this.#renderSpring();
  }

  #renderSpring(): void {
    if (!this.#springTable) return;
    const rows = this.springRows;
    const solver = this.#solver!;
    const first = rows[0]!;
    const last = rows[rows.length - 1]!;
    const shown = rows.slice(-8);
    this.#springTable.replaceChildren(
      ...shown.map((r) => {
        const tr = h('tr');
        tr.append(h('td', undefined, String(r.iteration)), h('td', undefined, r.energy.toExponential(5)), h('td', undefined, r.gradientNorm.toExponential(3)), h('td', undefined, fixed(r.stepLength, 4)));
        return tr;
      }),
    );
    const done = solver.state.done;
    for (const b of this.#stepButtons) b.disabled = done;
    this.#springOut.replaceChildren(
      h('div', undefined, `Iteration 0 is the Slerp curve through the keys, with F = ${first.energy.toExponential(4)}. Each step moves every free frame against the gradient: q ← q − e∇F.`),
      h(
        'div',
        last.iteration > 0 ? 'ok' : undefined,
        last.iteration > 0
          ? `After ${last.iteration} iteration${last.iteration === 1 ? '' : 's'}: F = ${last.energy.toExponential(4)}, ${fixed((100 * last.energy) / first.energy, 1)}% of the start; the largest gradient component is ${last.gradientNorm.toExponential(2)}.${done ? ` The solver stopped (${solver.state.status}).` : ''}`
          : 'Press Step to run one iteration.',
      ),
    );
  }
}
