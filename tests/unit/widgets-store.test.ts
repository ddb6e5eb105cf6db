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
import { SLICE_FRAME_METHODS, WidgetStore, type SolveTrace } from '../../src/widgets/store.ts';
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

  it('releasing starts only the held solve, in a later task: the closed-form curves are not computed again', async () => {
    const p = getPreset('cusp');
    const store = new WidgetStore(createEngine(), { ...defaultState(), keys: p.keys.slice(), preset: 'cusp', frames: 60, methods: ['squad', 'spring'] });
    store.holdSolves(true);
    store.flush();
    const squad = store.curves.get('squad');
    const n = store.updates;
    store.holdSolves(false);
    expect(store.traces.size).toBe(0);
    await new Promise((r) => setTimeout(r, 0));
    expect(store.traces.get('spring')?.running).toBe(true);
    expect(store.curves.get('squad')).toBe(squad);
    expect(store.updates).toBe(n);
    await store.whenSettled();
    expect(store.curves.get('spring')?.pending).toBe(false);
    expect(store.curves.get('squad')).toBe(squad);
    expect(store.changeDetail().final).toEqual(['squad', 'spring']);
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

describe('WidgetStore: a heavy state is computed in slices (issue 13)', () => {
  /** The real engine, counting the steps of each closed-form curve and the frames asked for in each. */
  function countingEngine(stepMs = 0) {
    const engine = createEngine();
    const calls: { method: string; count: number; keys: unknown }[] = [];
    const counted = {
      ...engine,
      computeSteps(method: string, ...rest: Parameters<typeof engine.computeSteps> extends [string, ...infer R] ? R : never) {
        const steps = engine.computeSteps(method, ...rest);
        return {
          step(count: number) {
            calls.push({ method, count, keys: rest[0] });
            // A slow machine (or cold code): each step takes at least stepMs.
            const until = performance.now() + stepMs;
            while (performance.now() < until);
            return steps.step(count);
          },
        };
      },
    };
    return { engine: counted, calls };
  }

  it('samples SLICE_STEP frames at a time in later tasks and ends with exactly the curves of one computation', async () => {
    const keys = getPreset('table51').keys.slice(0, 5);
    const methods = ['linmat', 'slerp', 'catmull-rom'];
    const { engine, calls } = countingEngine();
    const store = new WidgetStore(engine, { ...defaultState(), keys, preset: undefined, frames: 3000, methods });
    let curvesEvents = 0;
    store.on('curves', () => curvesEvents++);
    store.flush();
    // 3000 frames × 3 methods is over SLICE_FRAME_METHODS: nothing is computed in the flush itself.
    expect(3000 * methods.length).toBeGreaterThan(SLICE_FRAME_METHODS);
    expect(store.curves.size).toBe(0);
    expect(store.changeDetail().pending).toEqual(methods);
    await store.whenSettled();
    const opts = { distribution: 'angle' as const, ck: 1, solver: 'fast' as const };
    for (const m of methods) {
      const ref = createEngine().compute(m, keys, 3000, opts);
      const c = store.curves.get(m)!;
      expect(c.pending).toBe(false);
      expect(c.curve.frames).toEqual(ref.curve.frames);
      expect(c.curve.keyIndices).toEqual(ref.curve.keyIndices);
      expect(c.energy).toBe(ref.energy);
    }
    expect([...store.curves.keys()]).toEqual(methods);
    // LinMat (frame by frame) took 3000 / 64 → 47 steps of 64 frames; Catmull–Rom's range runs are per interval.
    const linmat = calls.filter((c) => c.method === 'linmat');
    expect(linmat.length).toBe(Math.ceil(3000 / 64));
    expect(calls.every((c) => c.count === 64)).toBe(true);
    // One `curves` event at the start (no curves yet), then one per task that finished a curve.
    expect(curvesEvents).toBeGreaterThanOrEqual(2);
    expect(curvesEvents).toBeLessThanOrEqual(1 + methods.length);
    expect(store.changeDetail().final).toEqual(methods);
    store.dispose();
  });

  it('computeSoon: a light state is computed in later tasks, in slices, and ends with the curves a flush computes', async () => {
    const p = getPreset('table51');
    const methods = ['slerp', 'squad'];
    // 1 ms a step of 64 frames: the two curves take more than one slice.
    const { engine, calls } = countingEngine(1);
    const store = new WidgetStore(engine, { ...defaultState(), methods });
    // 550 frames × 2 methods: a flush would compute them at once, in one task.
    expect(p.frames * methods.length).toBeLessThan(SLICE_FRAME_METHODS);
    let curvesEvents = 0;
    store.on('curves', () => curvesEvents++);
    expect(store.computeSoon()).toBe(true);
    expect(calls.length).toBe(0);
    expect(curvesEvents).toBe(0);
    expect(store.computing).toBe(true);
    await new Promise<void>((resolve) => {
      store.on('curves', () => {
        if (!store.computing) resolve();
      });
    });
    const opts = { distribution: 'angle' as const, ck: p.ck, solver: 'fast' as const };
    for (const m of methods) {
      const ref = createEngine().compute(m, p.keys, p.frames, opts);
      expect(store.curves.get(m)!.curve.frames).toEqual(ref.curve.frames);
      expect(store.curves.get(m)!.energy).toBe(ref.energy);
    }
    expect(calls.filter((c) => c.method === 'slerp').length).toBe(Math.ceil(p.frames / 64));
    expect(store.changeDetail().final).toEqual(methods);
    // One `curves` event, with every closed-form curve: the views draw once.
    expect(curvesEvents).toBe(1);
    // Nothing left to compute: a second call computes nothing.
    expect(store.computeSoon()).toBe(false);
    store.dispose();
  });

  it('computeSoon: a reader in between gets every closed-form curve at once (the rest of the slices run in its flush)', async () => {
    const p = getPreset('table51');
    const methods = ['linmat', 'slerp', 'squad'];
    // 2 ms a step of 64 frames: each curve takes several slices of SLICE_MS.
    const { engine, calls } = countingEngine(2);
    const store = new WidgetStore(engine, { ...defaultState(), methods });
    expect(store.computeSoon()).toBe(true);
    // Let the first slice run, then read.
    await new Promise((r) => setTimeout(r, 0));
    await new Promise((r) => setTimeout(r, 0));
    expect(calls.length).toBeGreaterThan(0);
    expect(store.computing).toBe(true);
    const snap = store.curvesSnapshot();
    expect(store.computing).toBe(false);
    expect(Object.keys(snap)).toEqual(methods);
    const opts = { distribution: 'angle' as const, ck: p.ck, solver: 'fast' as const };
    for (const m of methods) {
      const ref = createEngine().compute(m, p.keys, p.frames, opts);
      expect(snap[m].frames.length).toBe(p.frames);
      expect(store.curves.get(m)!.curve.frames).toEqual(ref.curve.frames);
    }
    // The slices still queued do nothing more.
    const after = calls.length;
    await new Promise((r) => setTimeout(r, 20));
    expect(calls.length).toBe(after);
    store.dispose();
  });

  it('computeSoon: a heavy state starts its slices at once, as a flush (the widget is shown with the curves as they come)', () => {
    const keys = getPreset('table51').keys.slice(0, 5);
    const methods = ['linmat', 'slerp', 'catmull-rom'];
    const { engine } = countingEngine();
    const store = new WidgetStore(engine, { ...defaultState(), keys, preset: undefined, frames: 3000, methods });
    let curvesEvents = 0;
    store.on('curves', () => curvesEvents++);
    expect(store.computeSoon()).toBe(false);
    expect(curvesEvents).toBe(1);
    expect(store.computing).toBe(true);
    store.dispose();
  });

  it('abandons a slice of older keys: the curves are those of the newest keys only', async () => {
    const p = getPreset('table51');
    const { engine, calls } = countingEngine();
    const keys1 = p.keys.slice();
    const store = new WidgetStore(engine, { ...defaultState(), keys: keys1, frames: 5000, methods: ['linmat', 'lineuler'] });
    store.flush();
    await new Promise((r) => setTimeout(r, 0));
    expect(calls.length).toBeGreaterThan(0);
    const keys2 = p.keys.slice();
    keys2[2] = [keys2[2][0], keys2[2][2], keys2[2][1], keys2[2][3]];
    store.set({ keys: keys2, preset: undefined });
    await store.whenSettled();
    // Once the new keys' slices began, no step of the old keys ran (the old computation stopped).
    const first = calls.findIndex((c) => c.keys === store.state.keys);
    expect(first).toBeGreaterThan(0);
    expect(calls.slice(first).every((c) => c.keys === store.state.keys)).toBe(true);
    expect(calls.filter((c) => c.keys === keys1).length).toBeLessThan(2 * Math.ceil(5000 / 64));
    const ref = createEngine().compute('linmat', keys2, 5000, { distribution: 'angle', ck: 1, solver: 'fast' });
    expect(store.curves.get('linmat')!.curve.frames).toEqual(ref.curve.frames);
    expect(store.curvesSnapshot().linmat.frames[ref.curve.keyIndices[2]]).toEqual(Array.from(ref.curve.frames.subarray(4 * ref.curve.keyIndices[2], 4 * ref.curve.keyIndices[2] + 4)));
    store.dispose();
  });
});

describe('WidgetStore: Spring during a drag (issue 16)', () => {
  /** The real engine, recording each Spring request and whether it was answered or superseded. */
  function recordingEngine() {
    const engine = createEngine();
    const solves: { keys: unknown; answered?: boolean }[] = [];
    return {
      solves,
      engine: {
        ...engine,
        solve(...a: Parameters<typeof engine.solve>) {
          const rec: { keys: unknown; answered?: boolean } = { keys: a[1] };
          solves.push(rec);
          return engine.solve(...a).then((r) => {
            rec.answered = r !== null;
            return r;
          });
        },
      },
    };
  }

  it('key moves while a solve runs wait for it, then one solve of the newest keys starts warm: never more than one behind', async () => {
    const p = getPreset('table51');
    const { engine, solves } = recordingEngine();
    const store = new WidgetStore(engine, { ...defaultState(), keys: p.keys.slice(), frames: 550, methods: ['slerp', 'spring'] });
    store.flush();
    expect(solves).toHaveLength(1);
    // Three drag steps of key 2 while the first solve runs: no request until it answers.
    const turn = (a: number) => {
      const k = p.keys[2];
      return [k[0], Math.cos(a) * k[1] - Math.sin(a) * k[2], Math.sin(a) * k[1] + Math.cos(a) * k[2], k[3]] as const;
    };
    for (const a of [0.05, 0.1, 0.15]) {
      store.setKey(2, turn(a) as never);
      store.flush();
    }
    expect(solves).toHaveLength(1);
    expect(store.changeDetail().pending).toEqual(['spring']);
    await store.whenSettled();
    // The first answer (the old keys, drawn as pending) and then exactly one solve of the newest keys.
    expect(solves).toHaveLength(2);
    expect(solves.map((s) => s.answered)).toEqual([true, true]);
    expect(solves[1].keys).toBe(store.state.keys);
    const c = store.curves.get('spring')!;
    expect(c.pending).toBe(false);
    // Its key frame 2 is the newest key 2, to rounding.
    const f = c.curve.frames.subarray(4 * c.curve.keyIndices[2], 4 * c.curve.keyIndices[2] + 4);
    const k = store.state.keys[2];
    const dot = f[0] * k[0] + f[1] * k[1] + f[2] * k[2] + f[3] * k[3];
    expect(Math.abs(Math.abs(dot) - 1)).toBeLessThan(1e-12);
    expect(Object.keys(store.curvesSnapshot())).toEqual(['slerp', 'spring']);
    store.dispose();
  });

  it('a change of frame count or of an option supersedes the running solve at once', async () => {
    const p = getPreset('table51');
    for (const patch of [{ frames: 300 }, { ck: 2 }] as const) {
      const { engine, solves } = recordingEngine();
      const store = new WidgetStore(engine, { ...defaultState(), keys: p.keys.slice(), frames: 550, methods: ['spring'] });
      store.flush();
      store.set(patch);
      store.flush();
      expect(solves).toHaveLength(2);
      await store.whenSettled();
      expect(solves.map((s) => s.answered)).toEqual([false, true]);
      expect(store.curves.get('spring')!.curve.frames.length).toBe(4 * store.state.frames);
      store.dispose();
    }
  });
});
