/**
 * The claims of the page "Beyond the report" (content/beyond.md), held against the numbers it quotes
 * (src/content/values.ts `beyond-*`): if the library stops supporting a sentence, this fails.
 */
import { describe, expect, it } from 'vitest';
import { VALUES } from '../../src/content/values.ts';

const v = (id: string): number => {
  const x = VALUES[id]?.compute();
  if (typeof x !== 'number') throw new Error(`${id} is not a number`);
  return x;
};

describe('Beyond the report: what the prose says of the energies', () => {
  it.each(['cusp', 'softcurve', 'global'])('on %s the rotation spline is below Squad and within 20 % of Spring', (p) => {
    expect(v(`beyond-${p}-rotation-spline`)).toBeLessThan(v(`beyond-${p}-squad`));
    expect(v(`beyond-${p}-rotation-spline`) / v(`beyond-${p}-spring`)).toBeLessThan(1.2);
  });
  it.each(['global', 'softcurve'])('on %s the Catmull–Rom knots matter: uniform > centripetal > chordal energy', (p) => {
    expect(v(`beyond-${p}-catmull-rom`)).toBeGreaterThan(v(`beyond-${p}-catmull-rom-a05`));
    expect(v(`beyond-${p}-catmull-rom-a05`)).toBeGreaterThan(v(`beyond-${p}-catmull-rom-a1`));
  });
  it('on the pendulum (evenly spaced keys) the three knot choices give one curve, as smooth as Spring to 1 %', () => {
    const u = v('beyond-pendulum-catmull-rom');
    expect(Math.abs(v('beyond-pendulum-catmull-rom-a05') - u) / u).toBeLessThan(1e-9);
    expect(Math.abs(v('beyond-pendulum-catmull-rom-a1') - u) / u).toBeLessThan(1e-9);
    expect(Math.abs(v('beyond-pendulum-spring') - u) / u).toBeLessThan(0.01);
  });
});
