/** When widgets redraw (src/widgets/draw-gate.ts): one draw per frame, held for the solver, spaced. */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { DrawGate, FRAME_BUDGET_MS } from '../../src/widgets/draw-gate.ts';

const FRAME = 16;

beforeEach(() => {
  vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'performance'] });
  // Animation frames every 16 ms of fake time.
  vi.stubGlobal('requestAnimationFrame', (cb: (t: number) => void) => setTimeout(() => cb(performance.now()), FRAME));
  vi.stubGlobal('cancelAnimationFrame', (id: ReturnType<typeof setTimeout>) => clearTimeout(id));
});
afterEach(() => {
  vi.unstubAllGlobals();
  vi.useRealTimers();
});

/**
 * Real frames, run by hand: every callback queued before `frame()` runs in it, with the frame's one
 * timestamp; `pending()` counts the callbacks waiting for the next frame.
 */
function manualFrames(): { frame: () => void; pending: () => number } {
  let queue: ((t: number) => void)[] = [];
  vi.stubGlobal('requestAnimationFrame', (cb: (t: number) => void) => queue.push(cb));
  vi.stubGlobal('cancelAnimationFrame', () => {});
  return {
    frame: () => {
      const t = performance.now();
      const run = queue;
      queue = [];
      for (const cb of run) cb(t);
    },
    pending: () => queue.length,
  };
}

describe('DrawGate', () => {
  it('draws once at the next frame, however many requests came before it', () => {
    const draws: number[] = [];
    const gate = new DrawGate(() => draws.push(performance.now()), () => false);
    for (let i = 0; i < 5; i++) gate.request();
    vi.advanceTimersByTime(FRAME);
    expect(draws).toHaveLength(1);
    vi.advanceTimersByTime(10 * FRAME);
    expect(draws).toHaveLength(1);
  });

  it('holds a draw while the solver is busy and draws in the frame after its answer', () => {
    let busy = true;
    const draws: number[] = [];
    const gate = new DrawGate(() => draws.push(performance.now()), () => busy, { maxWaitMs: 40 });
    gate.request();
    vi.advanceTimersByTime(FRAME + 5);
    expect(draws).toHaveLength(0);
    busy = false; // the answer arrives and asks again
    gate.request();
    vi.advanceTimersByTime(FRAME);
    expect(draws).toHaveLength(1);
    expect(draws[0]).toBeLessThan(2 * FRAME + 6);
  });

  it('draws what there is once maxWaitMs is over if the solver is still busy', () => {
    const draws: number[] = [];
    const gate = new DrawGate(() => draws.push(performance.now()), () => true, { maxWaitMs: 40 });
    gate.request();
    vi.advanceTimersByTime(39);
    expect(draws).toHaveLength(0);
    vi.advanceTimersByTime(40);
    expect(draws).toHaveLength(1);
    // first frame at 16, held to 16 + 40, then the next frame: 72
    expect(draws[0]).toBe(FRAME + 40 + FRAME);
  });

  it('spaces a stream of requests to one draw per minIntervalMs, and draws the last state', () => {
    let state = 0;
    const drawn: { t: number; state: number }[] = [];
    const gate = new DrawGate(() => drawn.push({ t: performance.now(), state }), () => false, { minIntervalMs: 50 });
    // A drag: a new state every frame for 500 ms.
    for (let t = 0; t < 500; t += FRAME) {
      state++;
      gate.request();
      vi.advanceTimersByTime(FRAME);
    }
    vi.advanceTimersByTime(200);
    const gaps = drawn.slice(1).map((d, i) => d.t - drawn[i].t);
    expect(Math.min(...gaps)).toBeGreaterThanOrEqual(50);
    // 32 states in 512 ms: every 50–66 ms one draw, 8 to 11 in all, not 32.
    expect(drawn.length).toBeGreaterThanOrEqual(8);
    expect(drawn.length).toBeLessThanOrEqual(11);
    expect(drawn[drawn.length - 1].state).toBe(state);
  });

  it('draws at the next frame after a quiet spell, whatever the interval', () => {
    const draws: number[] = [];
    const gate = new DrawGate(() => draws.push(performance.now()), () => false, { minIntervalMs: () => 50 });
    gate.request();
    vi.advanceTimersByTime(FRAME);
    vi.advanceTimersByTime(300);
    const t = performance.now();
    gate.request();
    vi.advanceTimersByTime(FRAME);
    expect(draws).toEqual([FRAME, t + FRAME]);
  });

  it('gates asking in one frame share its budget: once a draw has spent it, the next gate draws in the next frame', () => {
    const { frame, pending } = manualFrames();
    const drawn: { name: string; t: number }[] = [];
    // Each draw takes `cost` ms of the frame (the fake clock moves while it runs).
    const gate = (name: string, cost: number) =>
      new DrawGate(() => {
        drawn.push({ name, t: performance.now() });
        vi.advanceTimersByTime(cost);
      }, () => false);
    const slow = gate('slow chart', FRAME_BUDGET_MS + 2);
    const quick = gate('quick readout', 1);
    const late = gate('timeline', 1);
    slow.request();
    quick.request();
    late.request();
    frame();
    // The first gate of a frame always draws, even past the budget; the others wait for the next frame.
    expect(drawn.map((d) => d.name)).toEqual(['slow chart']);
    vi.advanceTimersByTime(FRAME);
    frame();
    // Within the budget several gates draw in one frame.
    expect(drawn.map((d) => d.name)).toEqual(['slow chart', 'quick readout', 'timeline']);
    expect(pending()).toBe(0);
  });

  it('a gate held back by the budget waits one frame at most, even behind a view that spends every frame', () => {
    const frames = manualFrames();
    const frame = () => {
      frames.frame();
      vi.advanceTimersByTime(FRAME);
    };
    let playing = 0;
    // A playing view: asks again at every draw, and its draw takes more than the budget.
    const player: DrawGate = new DrawGate(() => {
      playing++;
      vi.advanceTimersByTime(FRAME_BUDGET_MS + 4);
      player.request();
    }, () => false);
    let charts = 0;
    const chart = new DrawGate(() => charts++, () => false);
    player.request();
    frame();
    chart.request();
    frame(); // the player draws first and spends the budget: the chart waits
    expect(charts).toBe(0);
    frame(); // the player is first again, but the chart has waited its frame
    expect(charts).toBe(1);
    expect(playing).toBe(3);
    player.dispose();
  });

  it('a frame draws one gate that has waited past the budget, not every one: k waiting gates, at most k frames', () => {
    const { frame, pending } = manualFrames();
    const drawn: string[][] = [];
    const gate = (name: string) =>
      new DrawGate(() => {
        drawn[drawn.length - 1]!.push(name);
        vi.advanceTimersByTime(FRAME_BUDGET_MS + 5);
      }, () => false);
    // Four heavy views asking in one frame (an edit of the heaviest configuration): each draw overruns the budget.
    const gates = ['velocity', 'energy', 'sphere', 'timeline'].map(gate);
    for (const g of gates) g.request();
    const run = () => {
      drawn.push([]);
      frame();
      vi.advanceTimersByTime(FRAME);
    };
    for (let k = 0; k < 5; k++) run();
    // One heavy draw a frame: the first frame's first gate, then each frame the first that waited.
    expect(drawn).toEqual([['velocity'], ['energy'], ['sphere'], ['timeline'], []]);
    expect(pending()).toBe(0);
  });

  it('flush draws a pending request at once; dispose forgets it', () => {
    const draws: number[] = [];
    const gate = new DrawGate(() => draws.push(performance.now()), () => true);
    gate.request();
    gate.flush();
    expect(draws).toEqual([0]);
    gate.request();
    gate.dispose();
    vi.advanceTimersByTime(200);
    expect(draws).toHaveLength(1);
  });
});
