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
  // Beyond the report (content/beyond.md): `beyond-PRESET-METHOD` for the splines beyond the report and
  // the two of the report on the same keys, and `beyond-PRESET-catmull-rom-aALPHA` for its knot variants.
  ...beyondEnergies(),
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
