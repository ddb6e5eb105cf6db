/**
 * The Spring worker's handler, driven in Node with a fake clock and a hand-cranked scheduler: the newest
 * request wins, errors come back as messages, progress is throttled, done carries a unit curve; and the
 * client drops superseded ids.
 */
import { describe, expect, it } from 'vitest';
import { energy } from '../../src/lib/analysis/index.ts';
import { getPreset } from '../../src/lib/presets/index.ts';
import { createSpringClient, type WorkerLike } from '../../src/worker/client.ts';
import { createSpringHandler } from '../../src/worker/handler.ts';
import type { DoneMessage, WorkerResponse } from '../../src/worker/protocol.ts';

/** A handler with a fake clock that advances `tick` ms per reading, and a queue of scheduled callbacks. */
function harness(tick = 1, chunkMs = 4) {
  let t = 0;
  const queue: (() => void)[] = [];
  const out: { msg: WorkerResponse; transfer?: unknown[] }[] = [];
  const handle = createSpringHandler((msg, transfer) => out.push({ msg, transfer }), {
    clock: () => (t += tick),
    schedule: (fn) => queue.push(fn),
    chunkMs,
    progressMs: 16,
    framesMs: 50,
  });
  const runAll = (max = 100000) => {
    for (let k = 0; k < max && queue.length > 0; k++) queue.shift()!();
  };
  return { handle, out, queue, runAll, now: () => t };
}

const table51 = getPreset('table51');

describe('createSpringHandler', () => {
  it('answers a solve with a done message whose unit curve has the report energy eq. 6.23 (l = 1, c_k = 1)', () => {
    const h = harness();
    h.handle({ type: 'solve', id: 7, keys: table51.keys, frames: 110, options: { solver: 'fast' } });
    h.runAll();
    const done = h.out.map((o) => o.msg).filter((m): m is DoneMessage => m.type === 'done');
    expect(done).toHaveLength(1);
    expect(done[0].id).toBe(7);
    const f = done[0].curve.frames;
    expect(f.length).toBe(4 * 110);
    for (let i = 0; i < 110; i++) expect(Math.abs(Math.hypot(f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]) - 1)).toBeLessThan(1e-12);
    expect(done[0].energy).toBeCloseTo(energy(f, { l: 'one' }), 15);
    expect(done[0].status).toBe('converged');
    expect(done[0].iterations).toBeGreaterThan(0);
    // The curve's buffers are handed over as transferables.
    const last = h.out[h.out.length - 1];
    expect(last.transfer).toContain(f.buffer);
  });

  it('lets a newer solve supersede an older one: the older id gets no further message', () => {
    const h = harness();
    h.handle({ type: 'solve', id: 1, keys: table51.keys, frames: 550, options: { solver: 'paper' } });
    h.queue.shift()!(); // one chunk of request 1
    const before = h.out.length;
    h.handle({ type: 'solve', id: 2, keys: table51.keys, frames: 60, options: { solver: 'fast' } });
    h.runAll();
    const after = h.out.slice(before).map((o) => o.msg);
    expect(after.some((m) => m.id === 1)).toBe(false);
    expect(after.filter((m) => m.type === 'done').map((m) => m.id)).toEqual([2]);
  });

  it('reports bad keys, bad options and unknown messages as error messages naming the problem', () => {
    const h = harness();
    h.handle({ type: 'solve', id: 3, keys: [[1, 0, 0, 0]], frames: 10 });
    h.handle({ type: 'solve', id: 4, keys: table51.keys, frames: 50, options: { solver: 'slow' } });
    h.handle({ type: 'solve', id: 5, keys: table51.keys, frames: 50, options: { ck: -1 } });
    h.handle({ type: 'frobnicate', id: 6 });
    h.runAll();
    const errors = h.out.map((o) => o.msg).filter((m) => m.type === 'error');
    expect(errors.map((m) => m.id)).toEqual([3, 4, 5, 6]);
    const text = errors.map((m) => (m.type === 'error' ? m.message : ''));
    expect(text[0]).toMatch(/two key frames/);
    expect(text[1]).toMatch(/solver/);
    expect(text[2]).toMatch(/ck/);
    expect(text[3]).toMatch(/unknown message type frobnicate/);
  });

  it('sends progress at most every 16 ms and frames at most every 50 ms (fake clock)', () => {
    const h = harness(0.5, 4);
    const stamps: { t: number; frames: boolean; iteration: number }[] = [];
    const push = h.out.push.bind(h.out);
    h.out.push = (...items) => {
      for (const it of items) {
        if (it.msg.type === 'progress') stamps.push({ t: h.now(), frames: it.msg.frames !== undefined, iteration: it.msg.iteration });
      }
      return push(...items);
    };
    h.handle({ type: 'solve', id: 9, keys: table51.keys, frames: 550, options: { solver: 'paper' } });
    h.runAll();
    expect(stamps.length).toBeGreaterThan(3);
    for (let k = 1; k < stamps.length; k++) {
      expect(stamps[k].t - stamps[k - 1].t).toBeGreaterThanOrEqual(16);
      expect(stamps[k].iteration).toBeGreaterThanOrEqual(stamps[k - 1].iteration);
    }
    const withFrames = stamps.filter((s) => s.frames);
    expect(withFrames.length).toBeGreaterThan(0);
    expect(withFrames.length).toBeLessThan(stamps.length);
    for (let k = 1; k < withFrames.length; k++) expect(withFrames[k].t - withFrames[k - 1].t).toBeGreaterThanOrEqual(50);
    expect(h.out[h.out.length - 1].msg.type).toBe('done');
  });

  it('stops a cancelled request without any further message', () => {
    const h = harness();
    h.handle({ type: 'solve', id: 11, keys: table51.keys, frames: 550, options: { solver: 'paper' } });
    h.queue.shift()!();
    const before = h.out.length;
    h.handle({ type: 'cancel', id: 11 });
    h.runAll();
    expect(h.out.length).toBe(before);
  });
});

describe('createSpringClient', () => {
  it('resolves a superseded solve to null and the newest to its result (main-thread fallback)', async () => {
    const client = createSpringClient(() => null);
    expect(client.inWorker).toBe(false);
    const first = client.solve(table51.keys, 550, { solver: 'paper' });
    const second = client.solve(table51.keys, 80, { solver: 'fast' });
    const [a, b] = await Promise.all([first, second]);
    expect(a).toBeNull();
    expect(b?.curve.frames.length).toBe(4 * 80);
    expect(b?.status).toBe('converged');
    client.dispose();
  });

  it('drops messages of superseded ids from a worker and rejects with the worker error message', async () => {
    let w!: WorkerLike;
    const posted: { id: number }[] = [];
    const client = createSpringClient(() => {
      w = { onmessage: null, onerror: null, postMessage: (m) => posted.push(m), terminate: () => {} };
      return w;
    });
    expect(client.inWorker).toBe(true);
    const seen: number[] = [];
    const p1 = client.solve(table51.keys, 50, {}, (p) => seen.push(p.id));
    const p2 = client.solve(table51.keys, 50, {}, (p) => seen.push(p.id));
    w.onmessage!({ data: { type: 'progress', id: posted[0].id, iteration: 1, energy: 1, stage: 0 } });
    w.onmessage!({ data: { type: 'progress', id: posted[1].id, iteration: 1, energy: 1, stage: 0 } });
    w.onmessage!({ data: { type: 'error', id: posted[1].id, message: 'keys[2]: bad' } });
    expect(await p1).toBeNull();
    await expect(p2).rejects.toThrow('keys[2]: bad');
    expect(seen).toEqual([posted[1].id]);
  });
});
