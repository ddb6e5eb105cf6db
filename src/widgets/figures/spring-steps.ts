/**
 * `<quat-spring-steps>`: Spring's `paper` solver (report 6.3.7) run two ways side by side, live: one step
 * on all frames from the Slerp start (figure 6.15), and the multi-step schedule that solves on few
 * frames first and refines (figures 6.16–6.17). Iterations run in small slices per animation frame.
 */
import { createPaperSolver, reportSchedule, type ScheduleStage } from '../../lib/spring/paper.ts';
import type { SpringSolver } from '../../lib/spring/solver.ts';
import { velocity } from '../../lib/analysis/velocity.ts';
import { comparisonEnergy } from '../../lib/methods.ts';
import { createVelocityChart, type VelocityChart } from '../../charts/velocity.ts';
import { createEnergyChart, type EnergyChart } from '../../charts/energy.ts';
import { formatNumber } from '../../charts/format.ts';
import { FigureElement, h } from './base.ts';
import { readCurveAttributes, type CurveInput } from './curves.ts';
import { getPreset } from '../../lib/presets/index.ts';

const ONE_STEP_ITERATIONS = 500;
const COLORS = ['#CC79A7', '#009E73'];

interface Run {
  readonly name: string;
  readonly schedule: ScheduleStage[];
  solver: SpringSolver;
  iterations: number[];
  energies: number[];
  chart?: VelocityChart;
  status?: HTMLElement;
}

export class QuatSpringStepsElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['preset', 'keys', 'frames'];
  }

  #input: CurveInput = { keys: getPreset('table51').keys.slice(), frames: 550, ck: 1 };
  #runs: Run[] = [];
  #energy: EnergyChart | undefined;
  #raf = 0;
  #restart!: HTMLButtonElement;

  protected readAttributes(): string[] {
    const e: string[] = [];
    readCurveAttributes(this, this.#input, e);
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views');
    const titles = [`One step: ${this.#input.frames} frames, ${ONE_STEP_ITERATIONS} iterations`, 'Multi-step: ' + reportSchedule(this.#input.frames, this.#input.keys.length).map((s) => `${s.frames} frames × ${s.iterations}`).join(', then ')];
    const cells = titles.map((t) => {
      const c = h('div', 'fig-view');
      c.append(h('p', 'fig-view-title', t));
      const host = h('div', 'chart');
      const status = h('p', 'chart-caption');
      status.setAttribute('aria-live', 'off');
      c.append(host, status);
      views.append(c);
      return { host, status };
    });
    const eCell = h('div', 'fig-view');
    eCell.append(h('p', 'fig-view-title', 'Energy per iteration (each run on its current frames)'));
    const eHost = h('div', 'chart');
    eCell.append(eHost);
    const panel = h('div', 'fig-panel');
    const row = h('div', 'fig-row');
    this.#restart = h('button', undefined, 'Restart both');
    this.#restart.type = 'button';
    this.#restart.addEventListener('click', () => this.reset());
    row.append(this.#restart, h('span', 'readout', 'The velocity graphs redraw as the solvers iterate; the multi-step run changes its number of frames between stages.'));
    panel.append(row);
    this.frame.append(views, eCell, panel);
    this.reset(cells);
    this.#energy = createEnergyChart(eHost, { height: 200, title: 'Spring energy per iteration, one-step and multi-step' });
  }

  private reset(cells?: { host: HTMLElement; status: HTMLElement }[]): void {
    const { keys, frames } = this.#input;
    const schedules = [[{ frames, iterations: ONE_STEP_ITERATIONS }], reportSchedule(frames, keys.length)];
    const old = this.#runs;
    this.#runs = schedules.map((schedule, i) => ({
      name: i ? 'multi-step' : 'one step',
      schedule,
      solver: createPaperSolver(keys, frames, { schedule }),
      iterations: [],
      energies: [],
      chart: old[i]?.chart ?? (cells ? createVelocityChart(cells[i].host, { height: 190, title: `Angular velocity of the ${i ? 'multi-step' : 'one-step'} run` }) : undefined),
      status: old[i]?.status ?? cells?.[i].status,
    }));
    this.render();
    if (this.visible) this.start();
  }

  protected override onAttributes(): void {
    this.reset();
  }

  protected override start(): void {
    if (this.#raf) return;
    const tick = () => {
      this.#raf = 0;
      const t0 = performance.now();
      let busy = false;
      // About 8 ms of iterations per animation frame, shared by the two runs.
      while (performance.now() - t0 < 8) {
        busy = false;
        for (const r of this.#runs) {
          if (r.solver.state.done) continue;
          busy = true;
          const s = r.solver.step(5);
          r.iterations.push(s.iteration);
          r.energies.push(s.energy);
        }
        if (!busy) break;
      }
      this.render();
      if (busy && this.visible) this.#raf = requestAnimationFrame(tick);
    };
    this.#raf = requestAnimationFrame(tick);
  }

  protected override pause(): void {
    cancelAnimationFrame(this.#raf);
    this.#raf = 0;
  }

  protected render(): void {
    this.#runs.forEach((r, i) => {
      const s = r.solver.state;
      const v = velocity(s.frames);
      r.chart?.update({ series: [{ name: r.name, label: r.name, color: COLORS[i], values: v, keyIndices: s.keyIndices }] });
      if (r.status) {
        const n = s.frames.length / 4;
        const e = s.done ? ` · energy (6.23) of the final curve ${formatNumber(comparisonEnergy(Float64Array.from(s.frames)) ?? NaN)}` : '';
        r.status.textContent = `${s.done ? 'done' : 'iterating'}: stage ${s.stage + 1} of ${s.stages}, ${n} frames, iteration ${s.iteration}${e}`;
      }
    });
    this.#energy?.update({ series: this.#runs.map((r, i) => ({ name: r.name, label: r.name, color: COLORS[i], iterations: r.iterations, energies: r.energies })) });
  }
}
