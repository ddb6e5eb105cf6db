/**
 * The numbers the prose quotes, computed at build time by the library: `{{ID}}` in a page (outside
 * `$…$`, in prose or a widget caption) renders `<span class="computed" data-computed="ID">…</span>` with
 * the value of `VALUES[ID]` (src/content/computed.ts). Nothing measured is typed into the Markdown, so a
 * change in the library changes the page, and a claim the library no longer supports fails its test.
 *
 * Each entry computes with the same keys and options the widgets use by default (the preset's keys and
 * frame count, frames spread by angle, the preset's c_k, the `fast` Spring solver), unless its `what`
 * says otherwise. `digits` is the number of significant digits shown (default 3); a string is shown as
 * it is. A non-finite result fails the build.
 *
 * Add new entries at the END of the table.
 */
import { computeCurve, type Method, type MethodOptions } from '../lib/methods.ts';
import { getPreset } from '../lib/presets/index.ts';
import { frameSteps } from '../lib/analysis/velocity.ts';
import type { Curve } from '../lib/interp/curve.ts';
import { velocity } from '../lib/analysis/velocity.ts';
import { angularSpeed, maxRotationBetween } from '../lib/analysis/speed.ts';
import { curvature } from '../lib/analysis/curvature.ts';
import { sampleLinMat } from '../lib/interp/sample.ts';
import { fromAxisAngle } from '../lib/quat/rotation.ts';
import { createPaperSolver, reportSchedule, type ScheduleStage } from '../lib/spring/paper.ts';
import type { Quat } from '../lib/quat/types.ts';
import { conj, mul } from '../lib/quat/algebra.ts';
import { log } from '../lib/quat/explog.ts';
import { prepareKeys } from '../lib/interp/sample.ts';
import { slerp } from '../lib/interp/slerp.ts';
import { squadControlPoints } from '../lib/interp/squad.ts';
import { TABLE51_ANGLE_AXIS } from '../lib/presets/index.ts';
import { longWayNumbers } from '../widgets/figures/numbers.ts';

export interface ComputedValue {
  /** One line on what the number is and how it is computed (shown as the span's tooltip). */
  readonly what: string;
  readonly compute: () => number | string;
  /** Significant digits of a number (default 3). */
  readonly digits?: number;
}

const cache = new Map<string, ReturnType<typeof computeCurve>>();

/**
 * A method's result on a preset exactly as a widget with `preset=NAME` computes it: the preset's keys,
 * its frame count (or `frames`), frames spread by angle, the preset's c_k, the `fast` Spring solver.
 * Memoized: the site renders every page once per build, and several values share a curve.
 */
export function presetResult(preset: string, method: Method, opts: MethodOptions & { frames?: number } = {}) {
  const key = JSON.stringify([preset, method, opts]);
  let r = cache.get(key);
  if (!r) {
    const p = getPreset(preset);
    const { frames, ...rest } = opts;
    r = computeCurve(method, p.keys, frames ?? p.frames, { distribute: 'angle', ck: p.ck, solver: 'fast', ...rest });
    cache.set(key, r);
  }
  return r;
}

/** The per-frame step (report eq. 5.1's chord) just before (`side` −1) or just after (+1) key `k`. */
export function stepAtKey(curve: Curve, k: number, side: -1 | 1): number {
  const at = curve.keyIndices[k]!;
  return frameSteps(curve.frames)[side < 0 ? at - 1 : at]!;
}

const energyOf = (preset: string, method: Method) => () => {
  const e = presetResult(preset, method).energy;
  if (e === null) throw new Error(`${method} on ${preset} has a zero frame and no energy`);
  return e;
};

/** The slowest frame's V (eq. 5.1) over the mean V of the curve: "moves at … of its mean speed". */
export function minSpeedRatio(frames: Float64Array): number {
  const v = velocity(frames);
  let min = Infinity, sum = 0;
  for (const x of v) { min = Math.min(min, x); sum += x; }
  return min / (sum / v.length);
}

/** The largest local curvature ‖κ̃‖ (eq. 6.25, l = 1) of a curve's frames. */
export function maxCurvature(frames: Float64Array): number {
  let m = 0;
  for (const x of curvature(frames, 'one')) m = Math.max(m, x);
  return m;
}

/** The two keys of figures 6.1–6.6 (the first two rows of Table 5.1), as the chapter-6 widgets give them. */
export const TWO_KEYS: readonly Quat[] = [fromAxisAngle([1, 3, 0], 1), fromAxisAngle([-1, 0, 0], 1.9)];

const stepRuns = new Map<string, { energy: number; iterations: number }>();
/**
 * The report's `paper` solver on the Table 5.1 keys at 550 frames with a schedule, run to its end exactly
 * as `<quat-spring-steps>` runs it (one step: 550 frames × 500 iterations; multi-step: reportSchedule).
 */
export function stepsRun(which: 'one' | 'multi'): { energy: number; iterations: number } {
  let r = stepRuns.get(which);
  if (!r) {
    const keys = getPreset('table51').keys;
    const schedule: ScheduleStage[] = which === 'one' ? [{ frames: 550, iterations: 500 }] : reportSchedule(550, keys.length);
    const s = createPaperSolver(keys, 550, { schedule }).step();
    r = { energy: s.energy, iterations: s.iteration };
    stepRuns.set(which, r);
  }
  return r;
}

/** The four keys of chapter 6's worked example (the first four of Table 5.1), as its widget's `keys` attribute gives them. */
export const WORKED_KEYS: readonly Quat[] = TABLE51_ANGLE_AXIS.slice(0, 4).map((k) => fromAxisAngle(k.axis, k.angle));
/** The worked example's keys as the methods use them: validated, normalized, aligned (quatlab flips later keys). */
const workedAligned = (): Quat[] => prepareKeys(WORKED_KEYS);
/** A quaternion as the pages print it, [w, (x, y, z)], four decimals (−0 printed as 0). */
export function formatQuat(q: Quat): string {
  const f = (x: number) => (Math.abs(x) < 5e-5 ? 0 : x).toFixed(4).replace('-', '\u2212');
  return `[${f(q[0])}, (${f(q[1])}, ${f(q[2])}, ${f(q[3])})]`;
}

/** The chapter-7 presets whose keys leave Spring little freedom (the conclusion's "modest gain" group). */
export const TIGHT_PRESETS = ['semicircle', 'cusp', 'pendulum', 'perturbed-pendulum'] as const;

export const VALUES: Readonly<Record<string, ComputedValue>> = {
  // Table 5.1, 550 frames: Squad's speed jumps at key 4 when frames are spread by angle (the widgets'
  // default), and Slerp's does not; with frames spread uniformly it is the other way round.
  't51-squad-step-before-key4': {
    what: 'Table 5.1, Squad, 550 frames spread by angle: the per-frame step ‖q_{i+1} − q_i‖ just before key 4',
    compute: () => stepAtKey(presetResult('table51', 'squad').curve, 4, -1),
  },
  't51-squad-step-after-key4': {
    what: 'Table 5.1, Squad, 550 frames spread by angle: the per-frame step ‖q_{i+1} − q_i‖ just after key 4',
    compute: () => stepAtKey(presetResult('table51', 'squad').curve, 4, 1),
  },
  't51-slerp-step-before-key4': {
    what: 'Table 5.1, Slerp, 550 frames spread by angle: the per-frame step just before key 4',
    compute: () => stepAtKey(presetResult('table51', 'slerp').curve, 4, -1),
  },
  't51-slerp-step-after-key4': {
    what: 'Table 5.1, Slerp, 550 frames spread by angle: the per-frame step just after key 4',
    compute: () => stepAtKey(presetResult('table51', 'slerp').curve, 4, 1),
  },
  't51-squad-uniform-step-before-key4': {
    what: 'Table 5.1, Squad, 550 frames spread uniformly (110 per interval): the per-frame step just before key 4',
    compute: () => stepAtKey(presetResult('table51', 'squad', { distribute: 'uniform' }).curve, 4, -1),
  },
  't51-squad-uniform-step-after-key4': {
    what: 'Table 5.1, Squad, 550 frames spread uniformly: the per-frame step just after key 4',
    compute: () => stepAtKey(presetResult('table51', 'squad', { distribute: 'uniform' }).curve, 4, 1),
  },
  't51-slerp-uniform-step-before-key3': {
    what: 'Table 5.1, Slerp, 550 frames spread uniformly: the per-frame step just before key 3',
    compute: () => stepAtKey(presetResult('table51', 'slerp', { distribute: 'uniform' }).curve, 3, -1),
  },
  't51-slerp-uniform-step-after-key3': {
    what: 'Table 5.1, Slerp, 550 frames spread uniformly: the per-frame step just after key 3',
    compute: () => stepAtKey(presetResult('table51', 'slerp', { distribute: 'uniform' }).curve, 3, 1),
  },
  'cusp-squad-energy': {
    what: 'cusp preset (200 frames): the energy of eq. 6.23 (l = 1, c_k = 1) of the Squad curve',
    compute: energyOf('cusp', 'squad'),
  },
  'cusp-spring-energy': {
    what: 'cusp preset (200 frames, c_k = 1.3, fast solver): the energy of eq. 6.23 (l = 1, c_k = 1) of the Spring curve',
    compute: energyOf('cusp', 'spring'),
  },
  'cusp-spring-over-squad': {
    what: 'cusp preset: Spring energy divided by Squad energy',
    compute: () => energyOf('cusp', 'spring')() / energyOf('cusp', 'squad')(),
  },
  'cusp-slerp-energy': {
    what: 'cusp preset (200 frames): the energy of eq. 6.23 of the Slerp curve',
    compute: energyOf('cusp', 'slerp'),
  },

  // --- issue 11, the prose (i11-prose): chapters 5, 6 and 7 ---
  'lineuler-speed-change-pct': {
    what: 'figure 6.1 (the two keys, 302 frames): LinEuler\u2019s rotation per frame at the end of the interval over that at its start, minus 1, in per cent',
    compute: () => {
      const s = angularSpeed(computeCurve('lineuler', TWO_KEYS, 302).curve.frames);
      return (100 * (s[s.length - 1]! / s[0]! - 1));
    },
    digits: 2,
  },
  'linmat-min-det': {
    what: 'figure 6.2 (the two keys, 302 frames): the smallest determinant of the raw blended LinMat matrix (eq. 6.2) over the interval',
    compute: () => Math.min(...sampleLinMat(TWO_KEYS, 302).determinant),
    digits: 2,
  },
  'steps-slerp-energy': {
    what: 'figure 6.15: the energy (6.23, l = 1) of the Slerp curve through the Table 5.1 keys at 550 frames, the start of both runs',
    compute: energyOf('table51', 'slerp'),
  },
  'steps-one-energy': {
    what: 'figure 6.15: energy (6.28 with l = 1, c = 1; projected at the end) of the paper solver after one step of 500 iterations on 550 frames',
    compute: () => stepsRun('one').energy,
  },
  'steps-multi-energy': {
    what: 'figures 6.16\u20136.17: energy of the paper solver after the report\u2019s multi-step schedule (22, 110, 550 frames; 200, 150, 100 iterations)',
    compute: () => stepsRun('multi').energy,
  },
  'steps-ratio': {
    what: 'figures 6.15\u20136.17: the one-step run\u2019s final energy divided by the multi-step run\u2019s',
    compute: () => stepsRun('one').energy / stepsRun('multi').energy,
    digits: 2,
  },
  'cusp-ck12-apart-deg': {
    what: 'figures 6.18\u20136.19: the largest rotation angle, in degrees, between Spring\u2019s curves with c_k = 1 and c_k = 1.2 on the cusp keys, 200 frames',
    compute: () => (maxRotationBetween(presetResult('cusp', 'spring', { ck: 1 }).curve.frames, presetResult('cusp', 'spring', { ck: 1.2 }).curve.frames) * 180) / Math.PI,
    digits: 2,
  },
  'c7-semicircle-slerp-over-squad': {
    what: 'semicircle preset: the Slerp curve\u2019s energy divided by Squad\u2019s',
    compute: () => energyOf('semicircle', 'slerp')() / energyOf('semicircle', 'squad')(),
  },
  ...Object.fromEntries(
    (['semicircle', 'softcurve', 'cusp', 'pendulum'] as const).flatMap((preset) =>
      (['squad', 'spring'] as const).map((m) => [
        `c7-${preset}-${m}-minv`,
        {
          what: `${preset} preset, ${m}: the slowest frame\u2019s V (eq. 5.1) over the curve\u2019s mean V`,
          compute: () => minSpeedRatio(presetResult(preset, m).curve.frames),
          digits: 2,
        },
      ]),
    ),
  ),
  ...Object.fromEntries(
    (['semicircle', 'softcurve', 'global'] as const).map((preset) => [
      `c7-${preset}-ratio`,
      { what: `${preset} preset: Spring\u2019s energy (6.23) divided by Squad\u2019s`, compute: () => energyOf(preset, 'spring')() / energyOf(preset, 'squad')(), digits: 2 },
    ]),
  ),
  'c7-softcurve-kappa-ratio': {
    what: 'soft-curve preset: Spring\u2019s largest local curvature (6.25, l = 1) divided by Squad\u2019s',
    compute: () => maxCurvature(presetResult('softcurve', 'spring').curve.frames) / maxCurvature(presetResult('softcurve', 'squad').curve.frames),
    digits: 2,
  },
  'c7-global-kappa-over': {
    what: 'global preset: Squad\u2019s largest local curvature (6.25, l = 1) divided by Spring\u2019s',
    compute: () => maxCurvature(presetResult('global', 'squad').curve.frames) / maxCurvature(presetResult('global', 'spring').curve.frames),
    digits: 2,
  },
  'c7-pendulum-spring-energy': {
    what: 'pendulum preset (200 frames, c_k = 1.5): the energy (6.23) of Spring\u2019s curve',
    compute: energyOf('pendulum', 'spring'),
    digits: 4,
  },
  'c7-perturbed-spring-energy': {
    what: 'perturbed-pendulum preset (200 frames, c_k = 1.5): the energy (6.23) of Spring\u2019s curve',
    compute: energyOf('perturbed-pendulum', 'spring'),
    digits: 4,
  },
  'c7-tight-ratio-lo': {
    what: 'semicircle, cusp, pendulum and perturbed pendulum: the smallest Spring/Squad energy ratio',
    compute: () => Math.min(...TIGHT_PRESETS.map((p) => energyOf(p, 'spring')() / energyOf(p, 'squad')())),
    digits: 2,
  },
  'c7-tight-ratio-hi': {
    what: 'semicircle, cusp, pendulum and perturbed pendulum: the largest Spring/Squad energy ratio',
    compute: () => Math.max(...TIGHT_PRESETS.map((p) => energyOf(p, 'spring')() / energyOf(p, 'squad')())),
    digits: 2,
  },
  'worked-q1': { what: 'worked example: key q_1 (Table 5.1, row 2: 1.9 rad about (−1, 0, 0)), aligned', compute: () => formatQuat(workedAligned()[1]!) },
  'worked-q2': { what: 'worked example: key q_2 (Table 5.1, row 3: the identity), aligned', compute: () => formatQuat(workedAligned()[2]!) },
  'worked-log12': { what: 'worked example: log(q_1* q_2), the direction and half angle from q_1 to q_2', compute: () => formatQuat(log(mul(conj(workedAligned()[1]!), workedAligned()[2]!))) },
  'worked-theta12': {
    what: 'worked example: the half angle θ between q_1 and q_2 (the length of log(q_1* q_2)), radians',
    compute: () => { const l = log(mul(conj(workedAligned()[1]!), workedAligned()[2]!)); return Math.hypot(l[1], l[2], l[3]); },
    digits: 4,
  },
  'worked-slerp-half': { what: 'worked example: Slerp(q_1, q_2, 1/2) = q_1 (q_1* q_2)^(1/2)', compute: () => formatQuat(slerp(workedAligned()[1]!, workedAligned()[2]!, 0.5)) },
  'worked-s1': { what: 'worked example: Squad’s control point s_1 (eq. 6.15) from q_0, q_1, q_2', compute: () => formatQuat(squadControlPoints(workedAligned())[1]!) },
  'worked-s2': { what: 'worked example: Squad’s control point s_2 (eq. 6.15) from q_1, q_2, q_3', compute: () => formatQuat(squadControlPoints(workedAligned())[2]!) },
  // The long-way-round figure (<quat-long-way>, its default keys 20° apart), in degrees.
  'long-way-slerp-turn': {
    what: 'quat-long-way, middle key negated, alignment off: degrees the R turns under Slerp from q₀ to −q₁',
    compute: () => (longWayNumbers((20 * Math.PI) / 180, true, false).curves.slerp.turnedFirst * 180) / Math.PI,
  },
  'long-way-squad-turn': {
    what: 'quat-long-way, middle key negated, alignment off: degrees the R turns under Squad from q₀ to −q₁',
    compute: () => (longWayNumbers((20 * Math.PI) / 180, true, false).curves.squad.turnedFirst * 180) / Math.PI,
  },
  'long-way-slerp-turn-aligned': {
    what: 'quat-long-way, middle key negated, alignment on: degrees the R turns under Slerp from q₀ to q₁',
    compute: () => (longWayNumbers((20 * Math.PI) / 180, true, true).curves.slerp.turnedFirst * 180) / Math.PI,
  },
  't51-ck13-apart-deg': {
    what: 'figure 6.20: the largest rotation angle, in degrees, between Spring\u2019s curves with c_k = 1 and c_k = 1.3 on the Table 5.1 keys, 550 frames',
    compute: () => (maxRotationBetween(presetResult('table51', 'spring', { ck: 1 }).curve.frames, presetResult('table51', 'spring', { ck: 1.3 }).curve.frames) * 180) / Math.PI,
    digits: 2,
  },
  // Beyond the report (content/beyond.md): `beyond-PRESET-METHOD` for the splines beyond the report and
  // the two of the report on the same keys, and `beyond-PRESET-catmull-rom-aALPHA` for its knot variants.
  ...beyondEnergies(),
  // Chapter 7 read again (i11-review-rest): how much of Squad's energy on the soft curve and the global
  // bend is its frame distribution (frames spread by angle make its per-frame step jump at some keys, and
  // eq. 6.25 with l = 1 counts that as curvature), measured against Squad with frames spread uniformly.
  ...Object.fromEntries(
    (['softcurve', 'global'] as const).flatMap((preset) => [
      [
        `c7-${preset}-ratio-uniform`,
        {
          what: `${preset} preset: Spring\u2019s energy (6.23) divided by that of Squad with frames spread uniformly`,
          compute: () => energyOf(preset, 'spring')() / presetResult(preset, 'squad', { distribute: 'uniform' }).energy!,
        },
      ],
      [
        `c7-${preset}-kappa-uniform`,
        {
          what: `${preset} preset: Spring\u2019s largest local curvature (6.25, l = 1) divided by that of Squad with frames spread uniformly`,
          compute: () => maxCurvature(presetResult(preset, 'spring').curve.frames) / maxCurvature(presetResult(preset, 'squad', { distribute: 'uniform' }).curve.frames),
          digits: 2,
        },
      ],
      [
        `c7-${preset}-squad-step-before-key1`,
        {
          what: `${preset} preset, Squad, frames spread by angle: the per-frame step \u2016q_{i+1} \u2212 q_i\u2016 just before key 1 (the second key)`,
          compute: () => stepAtKey(presetResult(preset, 'squad').curve, 1, -1),
        },
      ],
      [
        `c7-${preset}-squad-step-after-key1`,
        {
          what: `${preset} preset, Squad, frames spread by angle: the per-frame step just after key 1 (the second key)`,
          compute: () => stepAtKey(presetResult(preset, 'squad').curve, 1, 1),
        },
      ],
    ]),
  ),
};

/** Energies (eq. 6.23, l = 1, c_k = 1) of the page "Beyond the report", as the widgets with `preset=…` (and `alpha=…`) compute them. */
function beyondEnergies(): Record<string, ComputedValue> {
  const out: Record<string, ComputedValue> = {};
  const e = (preset: string, method: Method, opts: MethodOptions = {}) => () => {
    const v = presetResult(preset, method, opts).energy;
    if (v === null) throw new Error(`${method} on ${preset} has a zero frame and no energy`);
    return v;
  };
  for (const preset of ['cusp', 'softcurve', 'global', 'pendulum']) {
    for (const method of ['squad', 'spring', 'catmull-rom', 'rotation-spline'] as const) {
      out[`beyond-${preset}-${method}`] = { what: `${preset} preset (its frames, spread by angle): the energy of eq. 6.23 (l = 1, c_k = 1) of the ${method} curve`, compute: e(preset, method) };
    }
    for (const [name, alpha] of [['a05', 0.5], ['a1', 1]] as const) {
      out[`beyond-${preset}-catmull-rom-${name}`] = { what: `${preset} preset: the energy of eq. 6.23 of the Catmull–Rom curve with knots spaced by (rotation angle)^${alpha}`, compute: e(preset, 'catmull-rom', { alpha }) };
    }
  }
  return out;
}
