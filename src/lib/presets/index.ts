/**
 * The key-frame presets shared by the app, the tests and the benchmarks: the report's Table 5.1 and
 * quatlab's own key frames for the six examples of report chapter 7.
 *
 * The chapter-7 sets are drawn in the gnomonic chart around the identity: the point (u, v) is the unit
 * quaternion normalize([1, u, v, 0]). That chart maps great circles of S³ (Slerp's arcs) to straight
 * lines, so "three keys on an arc" is "three points on a line". Every key has z = 0, the explorer's
 * default hyperplane, as the report arranges its figures.
 */
import { InputError } from '../quat/errors.ts';
import { normalize } from '../quat/algebra.ts';
import { fromAxisAngle } from '../quat/rotation.ts';
import type { Quat, Vec3 } from '../quat/types.ts';

export interface Preset {
  /** Identifier used by the CLI (`--preset`), widget attributes and URLs. */
  readonly name: string;
  /** Human-readable title, with the report's section. */
  readonly title: string;
  /** One sentence on what the example shows. */
  readonly description: string;
  /** Unit key frames, [w, x, y, z]. */
  readonly keys: readonly Quat[];
  /** Frames the report used for this figure (total, keys included). */
  readonly frames: number;
  /** Key-frame weight c_k the report used for Spring on this example (1 = none). */
  readonly ck: number;
}

function chart(u: number, v: number): Quat {
  return normalize([1, u, v, 0]);
}

function fromTable(angle: number, axis: Vec3): Quat {
  return fromAxisAngle(axis, angle);
}

/** Report Table 5.1: six key frames given as rotation angle and axis, all axes in the z = 0 plane. */
export const TABLE51_ANGLE_AXIS: readonly { angle: number; axis: Vec3 }[] = [
  { angle: 1, axis: [1, 3, 0] },
  { angle: 1.9, axis: [-1, 0, 0] },
  { angle: 0, axis: [-2, 1, 0] },
  { angle: -2, axis: [3, 4, 0] },
  { angle: -1, axis: [-1, 4, 0] },
  { angle: 1, axis: [1, 3, 0] },
];

const list: Preset[] = [
  {
    name: 'table51',
    title: 'Table 5.1 key frames (report 5.4)',
    description: 'The six general rotations of the report\u2019s Table 5.1, the first and last equal.',
    keys: TABLE51_ANGLE_AXIS.map((k) => fromTable(k.angle, k.axis)),
    frames: 550,
    ck: 1,
  },
  {
    name: 'semicircle',
    title: 'A semicircle (report 7.1)',
    description: 'Four keys at the corners of a spherical square: around the middle keys the curve should turn in a half circle.',
    keys: [chart(-0.6, -0.6), chart(0.6, -0.6), chart(0.6, 0.6), chart(-0.6, 0.6)],
    frames: 430,
    ck: 1,
  },
  {
    name: 'softcurve',
    title: 'A soft curve (report 7.2)',
    description: 'A gently rounded loop that crosses itself once: no sharp corner for either method.',
    keys: [chart(-0.9, -0.3), chart(0.3, 0.45), chart(0.75, -0.05), chart(0.25, -0.5), chart(-0.25, 0.45)],
    frames: 550,
    ck: 1,
  },
  {
    name: 'cusp',
    title: 'A curve with a cusp (report 7.3)',
    description: 'The path turns sharply at the third key: both Squad and Spring slow down there, and Spring\u2019s energy is the lower.',
    keys: [chart(-0.8, 0), chart(0, 0.05), chart(0.8, 0), chart(0, 0.3), chart(-0.8, 0.35)],
    frames: 200,
    ck: 1.3,
  },
  {
    name: 'pendulum',
    title: 'A pendulum (report 7.4)',
    description: 'Three keys on one arc, the first and last equal: the motion swings out and back.',
    keys: [chart(-0.6, 0), chart(0.6, 0), chart(-0.6, 0)],
    frames: 200,
    ck: 1.5,
  },
  {
    name: 'perturbed-pendulum',
    title: 'A perturbed pendulum (report 7.5)',
    description: 'The pendulum with its end keys nudged off the arc, in opposite directions: does the nudge let Spring leave the arc?',
    keys: [chart(-0.6, 0.03), chart(0.6, 0), chart(-0.6, -0.03)],
    frames: 200,
    ck: 1.5,
  },
  {
    name: 'global',
    title: 'Global properties (report 7.6)',
    description: 'Five keys, the first three and the last three almost on arcs, meeting in a sharp corner at the middle key.',
    keys: [chart(-0.9, -0.6), chart(-0.45, -0.28), chart(0, 0.05), chart(0.45, -0.28), chart(0.9, -0.6)],
    frames: 430,
    ck: 4,
  },
];

/** All presets, in the order of the report. */
export const PRESETS: readonly Preset[] = Object.freeze(list);

/** The names of all presets. */
export const PRESET_NAMES: readonly string[] = PRESETS.map((p) => p.name);

/** The chapter-7 presets (all but `table51`). */
export const CHAPTER7_PRESETS: readonly string[] = PRESET_NAMES.filter((n) => n !== 'table51');

/** Looks up a preset by name; throws an InputError that lists the valid names if there is none. */
export function getPreset(name: string): Preset {
  const p = PRESETS.find((q) => q.name === name);
  if (!p) throw new InputError(`unknown preset "${name}" (expected one of: ${PRESET_NAMES.join(', ')})`);
  return p;
}
