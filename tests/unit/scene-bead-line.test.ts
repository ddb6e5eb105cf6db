/** The decimated line under a curve's dots (src/scene/bead-line.ts). */
import { describe, expect, it } from 'vitest';
import { beadLineSegments } from '../../src/scene/bead-line.ts';

/** n frames on the unit circle in the xy plane, frame i at angle i·step. */
function circle(n: number, step: number): Float32Array {
  const p = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) p.set([Math.cos(i * step), Math.sin(i * step), 0], 3 * i);
  return p;
}

/** The frame index of each segment end, recovered from the coordinates (angles are distinct). */
function ends(out: Float32Array, segs: number, step: number): [number, number][] {
  const at = (o: number) => Math.round(Math.atan2(out[o + 1], out[o]) / step);
  return Array.from({ length: segs }, (_, s) => [at(6 * s), at(6 * s + 3)]);
}

describe('beadLineSegments', () => {
  it('with stride 1 joins every consecutive pair of frames', () => {
    const n = 7;
    const out = new Float32Array(6 * n);
    const segs = beadLineSegments(circle(n, 0.1), n, 1, new Uint8Array(n), out);
    expect(segs).toBe(n - 1);
    expect(ends(out, segs, 0.1)).toEqual([[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 6]]);
  });

  it('with stride 4 goes through every fourth frame and always reaches the last', () => {
    const n = 11;
    const out = new Float32Array(6 * n);
    const segs = beadLineSegments(circle(n, 0.1), n, 4, new Uint8Array(n), out);
    expect(ends(out, segs, 0.1)).toEqual([[0, 4], [4, 8], [8, 10]]);
  });

  it('never joins the two frames of a jump, and keeps both of them', () => {
    const n = 12;
    const breaks = new Uint8Array(n);
    breaks[5] = 1; // frames 5 and 6 are not joined
    const out = new Float32Array(6 * n);
    const segs = beadLineSegments(circle(n, 0.1), n, 4, breaks, out);
    expect(ends(out, segs, 0.1)).toEqual([[0, 4], [4, 5], [6, 8], [8, 11]]);
  });

  it('keeps the chord within a stride of the curve: at 5000 frames and stride 3 it is within 2.5e-6 of the circle (a dot radius is 4.5e-3)', () => {
    const n = 5000;
    const step = (2 * Math.PI) / n;
    const out = new Float32Array(6 * n);
    const segs = beadLineSegments(circle(n, step), n, 3, new Uint8Array(n), out);
    expect(segs).toBe(Math.ceil((n - 1) / 3));
    // Sagitta of a chord spanning 3 steps of the unit circle: 1 − cos(1.5·step).
    let worst = 0;
    for (let s = 0; s < segs; s++) {
      const mx = (out[6 * s] + out[6 * s + 3]) / 2;
      const my = (out[6 * s + 1] + out[6 * s + 4]) / 2;
      worst = Math.max(worst, 1 - Math.hypot(mx, my));
    }
    expect(worst).toBeLessThan(2.5e-6);
    expect(worst).toBeCloseTo(1 - Math.cos(1.5 * step), 6);
  });

  it('rejects a stride that is not a whole number ≥ 1', () => {
    const out = new Float32Array(12);
    expect(() => beadLineSegments(circle(3, 0.1), 3, 0, new Uint8Array(3), out)).toThrow(/stride/);
    expect(() => beadLineSegments(circle(3, 0.1), 3, 1.5, new Uint8Array(3), out)).toThrow(/stride/);
  });

  it('draws nothing for fewer than two frames', () => {
    const out = new Float32Array(6);
    expect(beadLineSegments(circle(1, 0.1), 1, 2, new Uint8Array(1), out)).toBe(0);
    expect(beadLineSegments(new Float32Array(0), 0, 2, new Uint8Array(0), out)).toBe(0);
  });
});
