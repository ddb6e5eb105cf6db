/**
 * `<quat-comparison-table>`: the numbers behind report chapter 7's conclusion, computed live: for each
 * preset, the energy (6.23) of each method's curve at the preset's frames, the ratio to the first method,
 * the smallest angular velocity (5.1; zero marks a stop) and Spring's iterations. One row at a time:
 * the closed-form curves in a task of their own, Spring in the Spring worker, like every widget's.
 */
import { computeCurve, type Method } from '../../lib/methods.ts';
import { velocity } from '../../lib/analysis/velocity.ts';
import { getPreset } from '../../lib/presets/index.ts';
import { methodColor, methodLabel } from '../../charts/palette.ts';
import { formatNumber } from '../../charts/format.ts';
import { METHODS } from '../../lib/methods.ts';
import { FigureElement, fixed, h, tableWrap } from './base.ts';
import { parseMethods, parsePresetName } from '../url-state.ts';
import { createSpringClient, type SpringClient } from '../../worker/client.ts';

interface Cell {
  energy: number;
  minV: number;
  iterations: number;
  ms: number;
}

export class QuatComparisonTableElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['presets', 'methods'];
  }

  #presets: string[] = ['semicircle', 'softcurve', 'cusp', 'pendulum', 'perturbed-pendulum', 'global'];
  #methods: Method[] = ['squad', 'spring'];
  #rows = new Map<string, Map<Method, Cell>>();
  #body!: HTMLTableSectionElement;
  #head!: HTMLTableSectionElement;
  #out!: HTMLDivElement;
  #timer = 0;
  #client: SpringClient | undefined;
  /** Bumped by every restart, so a row finishing for an older table is dropped. */
  #generation = 0;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('presets', (t) => t.split(',').map((p) => parsePresetName(p, 'presets')), e, (v) => (this.#presets = v));
    this.attr('methods', (t) => parseMethods(t, METHODS) as Method[], e, (v) => (this.#methods = v));
    return e;
  }

  protected build(): void {
    const panel = h('div', 'fig-panel');
    const wrap = tableWrap('Comparison table');
    const table = h('table', 'fig-table');
    table.setAttribute('aria-label', 'Energy of each method on each chapter 7 example');
    this.#head = h('thead');
    this.#body = h('tbody');
    table.append(this.#head, this.#body);
    wrap.append(table);
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(wrap, this.#out);
    this.frame.append(panel);
    this.restart();
  }

  protected override onAttributes(): void {
    this.restart();
  }

  private restart(): void {
    clearTimeout(this.#timer);
    this.#client?.cancel();
    this.#generation++;
    this.#rows.clear();
    this.render();
    this.next();
  }

  /** Computes the next missing row (closed forms in their own task, Spring in the worker), then the next. */
  private next(): void {
    const todo = this.#presets.find((p) => !this.#rows.has(p));
    if (!todo) return;
    const gen = this.#generation;
    this.#timer = window.setTimeout(() => {
      const p = getPreset(todo);
      const row = new Map<Method, Cell>();
      const cell = (frames: Float64Array, energy: number | null, iterations: number, ms: number): Cell => {
        let minV = Infinity;
        for (const x of velocity(frames)) minV = Math.min(minV, x);
        return { energy: energy ?? NaN, minV, iterations, ms };
      };
      for (const m of this.#methods) {
        if (m === 'spring') continue;
        const r = computeCurve(m, p.keys, p.frames);
        row.set(m, cell(r.curve.frames, r.energy, r.iterations, r.ms));
      }
      const finish = () => {
        if (gen !== this.#generation) return;
        this.#rows.set(todo, row);
        this.render();
        this.next();
      };
      if (!this.#methods.includes('spring')) return finish();
      // The worker's energy is eq. 6.23 with l = 1 and c_k = 1 on the unit frames, as computeCurve's.
      this.#client ??= createSpringClient();
      this.#client.solve(p.keys, p.frames, { ck: p.ck }).then(
        (r) => {
          if (!r) return; // superseded by a restart
          row.set('spring', cell(r.curve.frames, r.energy, r.iterations, r.ms));
          finish();
        },
        (e: unknown) => {
          if (gen !== this.#generation) return;
          this.#out.textContent = `Spring failed on ${todo}: ${e instanceof Error ? e.message : String(e)}`;
        },
      );
    }, 0);
  }

  protected render(): void {
    const ms = this.#methods;
    const hr = h('tr');
    hr.append(h('th', undefined, 'example (frames, c_k)'));
    for (const m of ms) {
      // The method's colour as a bar under its name: several method colours are too light for text.
      const th = h('th', undefined, `${methodLabel(m)} E`);
      th.style.borderBottom = `3px solid ${methodColor(m)}`;
      hr.append(th);
    }
    if (ms.length > 1) hr.append(h('th', undefined, `${methodLabel(ms[ms.length - 1])} / ${methodLabel(ms[0])}`));
    for (const m of ms) hr.append(h('th', undefined, `min V, ${methodLabel(m)}`));
    if (ms.includes('spring')) hr.append(h('th', undefined, 'Spring iterations'));
    this.#head.replaceChildren(hr);
    const rows: HTMLTableRowElement[] = [];
    let wins = 0;
    let done = 0;
    for (const name of this.#presets) {
      const p = getPreset(name);
      const tr = h('tr');
      tr.append(h('th', undefined, `${name} (${p.frames}, ${fixed(p.ck, 1)})`));
      const row = this.#rows.get(name);
      if (!row) {
        const td = h('td', undefined, 'computing…');
        td.colSpan = ms.length * 2 + 2;
        tr.append(td);
        rows.push(tr);
        continue;
      }
      done++;
      const energies = ms.map((m) => row.get(m)!.energy);
      const best = Math.min(...energies);
      ms.forEach((m, i) => tr.append(h('td', energies[i] === best ? 'best' : undefined, formatNumber(energies[i]))));
      if (ms.length > 1) {
        const ratio = energies[energies.length - 1] / energies[0];
        if (ratio < 1) wins++;
        tr.append(h('td', undefined, fixed(ratio, 3)));
      }
      for (const m of ms) tr.append(h('td', undefined, row.get(m)!.minV.toExponential(2)));
      if (ms.includes('spring')) tr.append(h('td', undefined, String(row.get('spring')!.iterations)));
      rows.push(tr);
    }
    this.#body.replaceChildren(...rows);
    if (ms.length > 1 && done === this.#presets.length) {
      this.#out.textContent = `${methodLabel(ms[ms.length - 1])} has the lower energy on ${wins} of ${done} examples (ratio below 1). Energies are eq. 6.23 with l = 1 and every frame weighted 1, so the key weight c_k does not favour Spring in the comparison.`;
    } else this.#out.textContent = `Computing ${done + 1} of ${this.#presets.length}…`;
  }

  override connectedCallback(): void {
    // Moved in the page (disconnected and connected again): go on with the rows still missing.
    const again = this.#body !== undefined;
    super.connectedCallback();
    if (again) this.next();
  }

  override disconnectedCallback(): void {
    clearTimeout(this.#timer);
    this.#generation++;
    this.#client?.dispose();
    this.#client = undefined;
    super.disconnectedCallback();
  }
}
