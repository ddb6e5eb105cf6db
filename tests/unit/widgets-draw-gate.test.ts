/** When widgets redraw (src/widgets/draw-gate.ts): one draw per frame, held for the solver, spaced. */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { DrawGate } from '../../src/widgets/draw-gate.ts';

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
