/**
 * The widget store's Spring bookkeeping with the real engine (in Node the Spring client runs its worker
 * handler on this thread): the convergence trace is the solver's own energy F at every point, the last
 * one included, so the chart does not jump at the end; the curve entries carry eq. 6.23 throughout.
 */
import { describe, expect, it } from 'vitest';
import { energy } from '../../src/lib/analysis/curvature.ts';
import { getPreset } from '../../src/lib/presets/index.ts';
import { createSpringSolver } from '../../src/lib/spring/create.ts';
import { createEngine } from '../../src/widgets/engine.ts';
import { WidgetStore, type SolveTrace } from '../../src/widgets/store.ts';
import { defaultState, type SpringSolver, type WidgetState } from '../../src/widgets/url-state.ts';

interface Sample {
  frames: Float64Array;
  keyIndices: Int32Array;
  energy: number;
  iteration: number;
}

interface Outcome {
  trace: SolveTrace;
  final: { frames: Float64Array; keyIndices: Int32Array; energy: number; iterations: number };
  pending: Sample[];
}

function stateFor(preset: string, solver: SpringSolver, ck: number, frames?: number): WidgetState {
  const p = getPreset(preset);
  return { ...defaultState(), keys: p.keys.slice(), preset, frames: frames ?? p.frames, ck, solver, methods: ['squad', 'spring'] };
}

/** Runs one Spring solve through a store and records what the chart and the `curves` property would see. */
function solveInStore(state: WidgetState): Promise<Outcome> {
  const store = new WidgetStore(createEngine(), state);
  const pending: Sample[] = [];
  return new Promise<Outcome>((resolve, reject) => {
    store.on('error', () => reject(new Error(store.errors.join('; '))));
    store.on('curves', () => {
      const c = store.curves.get('spring');
      if (c?.pending) pending.push({ frames: Float64Array.from(c.curve.frames), keyIndices: c.curve.keyIndices, energy: c.energy, iteration: c.iterations });
    });
    store.on('progress', () => {
      const t = store.traces.get('spring');
      if (!t || t.running) return;
      const c = store.curves.get('spring');
      if (!c) return reject(new Error('no Spring curve after the solve'));
      const out: Outcome = { trace: { ...t, iterations: t.iterations.slice(), energies: t.energies.slice() }, final: { frames: c.curve.frames, keyIndices: c.curve.keyIndices, energy: c.energy, iterations: c.iterations }, pending };
      store.dispose();
      resolve(out);
    });
    store.flush();
  });
}

/** The solver run directly, to the end, with the options the store passes: its own final F. */
function directSolve(state: WidgetState): { energy: number; iteration: number } {
  const s = createSpringSolver(state.keys, state.frames, { solver: state.solver, ck: state.ck, distribute: state.distribution }).step();
  return { energy: s.energy, iteration: s.iteration };
}

function unit(frames: Float64Array): Float64Array {
  const u = Float64Array.from(frames);
  for (let i = 0; i < u.length; i += 4) {
    const r = Math.hypot(u[i], u[i + 1], u[i + 2], u[i + 3]);
    for (let c = 0; c < 4; c++) u[i + c] /= r;
  }
  return u;
}

const rel = (a: number, b: number) => Math.abs(a - b) / Math.abs(b);

describe('the Spring trace is the solver’s own energy F throughout', () => {
  it('fast, c_k = 20 (global preset, 1500 frames): the trace ends on F, never rises, and eq. 6.23 stays in the curve entry', async () => {
    const state = stateFor('global', 'fast', 20, 1500);
    const { trace, final, pending } = await solveInStore(state);
    const direct = directSolve(state);
    const n = trace.energies.length;
    expect(n).toBeGreaterThanOrEqual(2);
    // The last point is the solver's final F, at its final iteration (the solve is deterministic).
    expect(trace.iterations[n - 1]).toBe(direct.iteration);
    expect(rel(trace.energies[n - 1], direct.energy)).toBeLessThan(1e-12);
    // fast keeps its frames unit, so its F is eq. 6.23 with the c_k weights: checked by the analysis layer.
    expect(rel(trace.energies[n - 1], energy(final.frames, { l: 'one', ck: 20, keyIndices: final.keyIndices }))).toBeLessThan(1e-9);
    // Newton with a line search: F never rises from one reported point to the next, the last included.
    for (let i = 1; i < n; i++) expect(trace.energies[i]).toBeLessThanOrEqual(trace.energies[i - 1] * (1 + 1e-12));
    // The curve entry is plain eq. 6.23, 2.2e-4 below F here: an end point of eq. 6.23 would be that much off the line.
    expect(rel(final.energy, energy(final.frames, { l: 'one' }))).toBeLessThan(1e-12);
    expect(rel(trace.energies[n - 1], final.energy)).toBeGreaterThan(1e-4);
    // Live iterates, if any were sent, carry eq. 6.23 of their own frames too (the `curves` contract).
    for (const p of pending) expect(rel(p.energy, energy(unit(p.frames), { l: 'one' }))).toBeLessThan(1e-12);
  });

  it('paper, cusp (c_k = 1.3): the trace ends on the paper solver’s own F, eq. 6.23 of the unit result stays in the entry', async () => {
    const state = stateFor('cusp', 'paper', 1.3);
    const { trace, final, pending } = await solveInStore(state);
    const direct = directSolve(state);
    const n = trace.energies.length;
    expect(n).toBeGreaterThanOrEqual(1);
    expect(trace.iterations[n - 1]).toBe(direct.iteration);
    expect(rel(trace.energies[n - 1], direct.energy)).toBeLessThan(1e-12);
    for (let i = 1; i < n; i++) expect(trace.energies[i]).toBeLessThanOrEqual(trace.energies[i - 1] * (1 + 1e-9));
    expect(rel(final.energy, energy(unit(final.frames), { l: 'one' }))).toBeLessThan(1e-12);
    // Here F (weighted, with the penalty) is 1.0 % above eq. 6.23: the size of the old jump at the end.
    expect(rel(trace.energies[n - 1], final.energy)).toBeGreaterThan(5e-3);
    for (const p of pending) {
      expect(Number.isFinite(p.energy)).toBe(true);
      expect(rel(p.energy, energy(unit(p.frames), { l: 'one' }))).toBeLessThan(1e-12);
    }
  });

  it('fast, c_k = 1: F and eq. 6.23 coincide, so the trace ends on the entry’s energy', async () => {
    const state = stateFor('table51', 'fast', 1);
    const { trace, final } = await solveInStore(state);
    const n = trace.energies.length;
    expect(rel(trace.energies[n - 1], final.energy)).toBeLessThan(1e-12);
  });
});

describe('WidgetStore.holdSolves', () => {
  it('computes the closed-form curves while Spring is held, and starts Spring when released', async () => {
    const p = getPreset('cusp');
    const store = new WidgetStore(createEngine(), { ...defaultState(), keys: p.keys.slice(), preset: 'cusp', frames: 60, methods: ['squad', 'spring'] });
    store.holdSolves(true);
    store.flush();
    expect([...store.curves.keys()]).toEqual(['squad']);
    expect(store.traces.size).toBe(0);
    const done = new Promise<void>((resolve) => {
      store.on('progress', () => {
        const t = store.traces.get('spring');
        if (t && !t.running) resolve();
      });
    });
    store.holdSolves(false);
    store.flush();
    expect(store.traces.get('spring')?.running).toBe(true);
    await done;
    expect(store.curves.get('spring')?.pending).toBe(false);
    expect(store.curves.get('spring')?.curve.frames.length).toBe(4 * 60);
    store.dispose();
  });

  it('releasing without a held solve changes nothing', () => {
    const store = new WidgetStore(createEngine(), { ...defaultState(), methods: ['slerp'] });
    store.holdSolves(true);
    store.flush();
    const n = store.updates;
    store.holdSolves(false);
    store.flush();
    expect(store.updates).toBe(n);
    store.dispose();
  });
});
