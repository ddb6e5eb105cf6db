/** The small three.js parts of src/scene/parts.ts that need no browser: colour parsing and the graticule. */
import { describe, expect, it } from 'vitest';
import { makeGraticule, parseColor } from '../../src/scene/parts.ts';

describe('parseColor', () => {
  it('parseColor reads hex, rgb() and CSS colour names', () => {
    expect(parseColor('#ff0000', 'test').getHex()).toBe(0xff0000);
    expect(parseColor('#0f0', 'test').getHex()).toBe(0x00ff00);
    expect(parseColor('rgb(0, 0, 255)', 'test').getHex()).toBe(0x0000ff);
    expect(parseColor('rebeccapurple', 'test').getHex()).toBe(0x663399);
  });

  it('parseColor rejects anything else with a message naming the place and the value', () => {
    expect(() => parseColor('#12', 'curve 2 (squad)')).toThrow(/curve 2 \(squad\): colour "#12"/);
    expect(() => parseColor('<script>', 'curve 0')).toThrow(RangeError);
    expect(() => parseColor(undefined as never, 'curve 0')).toThrow(/colour undefined/);
  });
});

describe('makeGraticule', () => {
  it('makeGraticule puts every vertex on the sphere and draws the asked-for circles', () => {
    const g = makeGraticule({ radius: 2, meridians: 6, parallels: [0, 0.5], segments: 40 });
    const pos = g.geometry.getAttribute('position');
    for (let i = 0; i < pos.count; i++) {
      expect(Math.abs(Math.hypot(pos.getX(i), pos.getY(i), pos.getZ(i)) - 2)).toBeLessThan(1e-6);
    }
    // 6 half-circle meridians of 20 segments, 2 full parallels of 40: 200 segments, 400 vertices.
    expect(pos.count).toBe(400);
  });
});
