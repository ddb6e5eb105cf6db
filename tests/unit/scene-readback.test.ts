import { describe, expect, it } from 'vitest';
import { flipToStraight } from '../../src/scene/readback.ts';

describe('flipToStraight (WebGL read-back to ImageData order)', () => {
  // 3 × 2 pixels, GL order: the first row in memory is the bottom row of the picture.
  const bottom = [
    [10, 20, 30, 255], // opaque: copied
    [0, 0, 0, 0], // transparent: copied
    [65, 32, 0, 128], // half transparent, premultiplied
  ];
  const top = [
    [1, 2, 3, 255],
    [101, 50, 25, 200],
    [255, 255, 255, 255],
  ];
  const src = new Uint8Array([...bottom.flat(), ...top.flat()]);

  it('puts the last GL row first and copies opaque and transparent pixels unchanged', () => {
    const out = new Uint8ClampedArray(src.length);
    flipToStraight(src, out, 3, 2);
    expect([...out.slice(0, 4)]).toEqual(top[0]);
    expect([...out.slice(8, 12)]).toEqual(top[2]);
    expect([...out.slice(12, 16)]).toEqual(bottom[0]);
    expect([...out.slice(16, 20)]).toEqual(bottom[1]);
  });

  it('divides premultiplied colour by alpha (to within rounding), keeping alpha', () => {
    const out = new Uint8ClampedArray(src.length);
    flipToStraight(src, out, 3, 2);
    // 101 · 255/200 = 128.8, 50 · 255/200 = 63.75, 25 · 255/200 = 31.9
    expect([...out.slice(4, 8)]).toEqual([129, 64, 32, 200]);
    // 65 · 255/128 = 129.5 (just below), 32 · 255/128 = 63.75
    expect([...out.slice(20, 24)]).toEqual([129, 64, 0, 128]);
  });

  it('never overflows a channel when colour exceeds alpha (not valid premultiplied data)', () => {
    const bad = new Uint8Array([200, 10, 10, 100]);
    const out = new Uint8Array(4);
    flipToStraight(bad, out, 1, 1);
    expect([...out]).toEqual([255, 26, 26, 100]);
  });
});
