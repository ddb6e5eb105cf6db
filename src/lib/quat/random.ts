/** Seeded random rotations, uniform over SO(3): the library's randomness is always seeded (DESIGN.md). */
import { checkNumber } from './check.ts';
import { InputError } from './errors.ts';
import type { Quat } from './types.ts';

/**
 * mulberry32 (Tommy Ettinger's small 32-bit generator): numbers uniform in [0, 1) from a seed, the same
 * sequence on every engine. The library's only source of randomness (Spring's symmetry break, random
 * rotations); the seed is taken modulo 2³².
 */
export function mulberry32(seed: number): () => number {
  checkNumber(seed, 'mulberry32', 'seed');
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * A rotation drawn uniformly from SO(3) (Shoemake 1992, "Uniform random rotations", Graphics Gems III):
 * from u1, u2, u3 uniform in [0, 1), q = [√u1 cos 2πu3, √(1 − u1) sin 2πu2, √(1 − u1) cos 2πu2,
 * √u1 sin 2πu3], a unit quaternion uniform on S³. `random` is a seed (a number, for a fresh
 * {@link mulberry32}) or a generator from mulberry32, to draw several in sequence.
 */
export function randomRotation(random: number | (() => number)): Quat {
  if (typeof random !== 'function' && typeof random !== 'number') {
    throw new InputError(`randomRotation: pass a seed (a number) or a generator from mulberry32, got ${typeof random}`);
  }
  const next = typeof random === 'function' ? random : mulberry32(random);
  const u = [next(), next(), next()];
  for (const v of u) if (!(v >= 0 && v < 1)) throw new InputError(`randomRotation: the generator returned ${v}, not a number in [0, 1)`);
  const [u1, u2, u3] = u as [number, number, number];
  const a = Math.sqrt(1 - u1);
  const b = Math.sqrt(u1);
  return [b * Math.cos(2 * Math.PI * u3), a * Math.sin(2 * Math.PI * u2), a * Math.cos(2 * Math.PI * u2), b * Math.sin(2 * Math.PI * u3)];
}

/** `count` rotations uniform over SO(3) from one seed (see {@link randomRotation}). */
export function randomRotations(count: number, seed: number): Quat[] {
  if (!Number.isInteger(count) || count < 0 || count > 1e7) throw new InputError(`randomRotations: count is ${count}, not a whole number from 0 to 1e7`);
  const next = mulberry32(seed);
  return Array.from({ length: count }, () => randomRotation(next));
}
