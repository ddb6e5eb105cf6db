/** `quatlab interpolate`: samples one interpolation method over key frames and prints the frames as JSON or CSV. */
import {
  DISTRIBUTIONS,
  EULER_ORDERS,
  HERMITE_VARIANTS,
  InputError,
  PRESET_NAMES,
  SQUAD_ENDS,
  comparisonEnergy,
  computeCurve,
  getPreset,
  isEulerOrder,
  parseKeyFrameTextWithFields,
  readFiniteNumber,
  sampleCurve,
  type Curve,
  type Distribution,
  type HermiteVariant,
  type InterpMethod,
  type KeyFramesWithFields,
  type Quat,
  type SampleOptions,
  type SquadEnds,
  type Vec3,
} from '../lib/index.ts';
import { formatJson, parseOptions, readInputText, requireOption, type CliIO, type Command, type Options, type OptionSpec } from './args.ts';
import { springInterpolator } from './spring-method.ts';

/** What a method hands back to the command: the curve, and its own energy and iteration count if it has them. */
export interface InterpolationResult {
  curve: Curve;
  /** Energy the method measured itself; when absent the command measures eq. 6.23 with l = 1 on the frames. */
  energy?: number;
  /** Iterations an iterative method ran; 0 for closed-form methods. */
  iterations?: number;
  /** The time of each frame when the keys carry times (issue 15). */
  times?: Float64Array;
  /** rotation-spline with --derivatives: spatial angular velocity and acceleration, 3 numbers per frame. */
  angularVelocity?: Float64Array;
  angularAcceleration?: Float64Array;
}

/**
 * One method of the command. `options` lists the method-specific options it accepts (beyond the common
 * ones); `run` gets the validated keys, the frame count, the common sampler options and every parsed option.
 */
export interface Interpolator {
  readonly options: OptionSpec;
  run(keys: readonly Quat[], frames: number, common: SampleOptions, opts: Options): InterpolationResult | Promise<InterpolationResult>;
}

function pick<T extends string>(value: string, allowed: readonly T[], option: string): T {
  if (!(allowed as readonly string[]).includes(value)) {
    throw new InputError(`interpolate: --${option} ${value}: expected one of ${allowed.join(', ')}`);
  }
  return value as T;
}

function parseVec3(s: string, option: string): Vec3 {
  const parts = s.split(',');
  if (parts.length !== 3) throw new InputError(`interpolate: --${option} ${s}: expected three numbers x,y,z`);
  const [x, y, z] = parts.map((p, i) => {
    const t = p.trim();
    const v = t === '' ? NaN : Number(t);
    return readFiniteNumber(v, `--${option} component ${i}`);
  });
  return [x!, y!, z!];
}

/** A closed-form method of the library sampler, with the method-specific options it reads. */
function closedForm(method: InterpMethod, options: OptionSpec): Interpolator {
  return {
    options,
    run: (keys, frames, common, opts) => {
      if (common.times === undefined && common.at === undefined && opts.derivatives === undefined) {
        return { curve: sampleCurve(method, keys, frames, common), iterations: 0 };
      }
      const r = computeCurve(method, keys, frames, { ...common, derivatives: opts.derivatives === true });
      return { curve: r.curve, iterations: 0, times: r.times, angularVelocity: r.angularVelocity, angularAcceleration: r.angularAcceleration };
    },
  };
}

/**
 * Every method of the command, by name. An iterative method (Spring) adds one entry here, with its own
 * options and a `run` that returns its energy and iteration count.
 */
export const INTERPOLATORS: Record<string, Interpolator> = {
  lineuler: closedForm('lineuler', { order: 'value' }),
  linmat: closedForm('linmat', {}),
  lerp: closedForm('lerp', {}),
  nlerp: closedForm('nlerp', {}),
  slerp: closedForm('slerp', {}),
  squad: closedForm('squad', { 'squad-ends': 'value' }),
  bezier: closedForm('bezier', {}),
  hermite: closedForm('hermite', { omega0: 'value', omega1: 'value', hermite: 'value' }),
  'catmull-rom': closedForm('catmull-rom', { alpha: 'value' }),
  'kochanek-bartels': closedForm('kochanek-bartels', { alpha: 'value', tcb: 'value' }),
  'rotation-spline': closedForm('rotation-spline', { derivatives: 'flag' }),
  spring: springInterpolator,
};

const COMMON: OptionSpec = {
  method: 'value',
  frames: 'value',
  keys: 'value',
  preset: 'value',
  distribute: 'value',
  align: 'value',
  format: 'value',
  at: 'value',
};

/** The common sampler options from the parsed command-line options (method-specific ones included). */
function samplerOptions(opts: Options): SampleOptions {
  const out: SampleOptions = {};
  if (typeof opts.distribute === 'string') out.distribute = pick<Distribution>(opts.distribute, DISTRIBUTIONS, 'distribute');
  if (typeof opts.align === 'string') out.align = pick(opts.align, ['on', 'off'] as const, 'align') === 'on';
  if (typeof opts.order === 'string') {
    if (!isEulerOrder(opts.order)) throw new InputError(`interpolate: --order ${opts.order}: expected one of ${EULER_ORDERS.join(', ')}`);
    out.order = opts.order;
  }
  if (typeof opts['squad-ends'] === 'string') out.squadEnds = pick<SquadEnds>(opts['squad-ends'], SQUAD_ENDS, 'squad-ends');
  if (typeof opts.omega0 === 'string') out.omega0 = parseVec3(opts.omega0, 'omega0');
  if (typeof opts.omega1 === 'string') out.omega1 = parseVec3(opts.omega1, 'omega1');
  if (typeof opts.hermite === 'string') out.hermite = pick<HermiteVariant>(opts.hermite, HERMITE_VARIANTS, 'hermite');
  if (typeof opts.alpha === 'string') out.alpha = numberList(opts.alpha, 1, 'alpha')[0];
  return out;
}

/** A comma-separated list of finite numbers (`count` of them, or any number ≥ 1 when count is 0). */
function numberList(s: string, count: number, option: string): number[] {
  const parts = s.split(',');
  if (count > 0 && parts.length !== count) throw new InputError(`interpolate: --${option} ${s}: expected ${count} comma-separated numbers`);
  return parts.map((p, i) => {
    const t = p.trim();
    return readFiniteNumber(t === '' ? NaN : Number(t), `--${option} entry ${i}`);
  });
}

/**
 * Issue 15: the key file's per-key fields (times, omega, tcb) and the flags that go with them, merged into
 * the sampler options. `--tcb T,C,B` is the default of every key; a key's own "tcb" wins. `--distribute` and
 * `--alpha` with key times, and `--at` without them, are errors.
 */
function keyFieldOptions(fields: KeyFramesWithFields, opts: Options, common: SampleOptions): SampleOptions {
  const out: SampleOptions = { ...common };
  if (fields.times) {
    if (opts.distribute !== undefined) throw new InputError('interpolate: --distribute does not apply when the keys carry times ("t"): frames are equally spaced in time');
    if (opts.alpha !== undefined) throw new InputError('interpolate: --alpha does not apply when the keys carry times ("t"), which fix the parameterization');
    out.times = fields.times;
  }
  if (typeof opts.at === 'string') {
    if (!fields.times) throw new InputError('interpolate: --at needs key times ("t" on every key)');
    out.at = numberList(opts.at, 0, 'at');
  }
  if (fields.omega) out.omega = fields.omega;
  const all = typeof opts.tcb === 'string' ? (numberList(opts.tcb, 3, 'tcb') as [number, number, number]) : null;
  if (fields.tcb || all) out.tcb = fields.keys.map((_, k) => fields.tcb?.[k] ?? all);
  return out;
}

function parseFrames(s: string): number {
  if (!/^\d+$/.test(s)) throw new InputError(`interpolate: --frames ${s}: expected a whole number`);
  return Number(s);
}

async function readKeys(opts: Options, io: CliIO): Promise<KeyFramesWithFields> {
  const hasKeys = opts.keys !== undefined;
  const hasPreset = opts.preset !== undefined;
  if (hasKeys === hasPreset) throw new InputError('interpolate: give exactly one of --keys FILE|- and --preset NAME');
  if (hasPreset) {
    const name = opts.preset as string;
    if (!PRESET_NAMES.includes(name)) throw new InputError(`interpolate: unknown preset "${name}" (one of ${PRESET_NAMES.join(', ')})`);
    return { keys: [...getPreset(name).keys] };
  }
  const { text, source } = await readInputText(opts, io, 'keys');
  return parseKeyFrameTextWithFields(text, source);
}

function frameList(curve: Curve): number[][] {
  const out: number[][] = [];
  const f = curve.frames;
  for (let o = 0; o < f.length; o += 4) out.push([f[o]!, f[o + 1]!, f[o + 2]!, f[o + 3]!]);
  return out;
}

/** The JSON document of DESIGN.md, one frame per line. */
export function formatResultJson(method: string, r: InterpolationResult, e: number | null, ms: number): string {
  const frames = frameList(r.curve).map((q) => formatJson(q));
  const vectors = (v: Float64Array) => Array.from({ length: v.length / 3 }, (_, j) => formatJson([v[3 * j], v[3 * j + 1], v[3 * j + 2]])).join(',\n    ');
  // Issue 15: with key times, the sample times, keyIndices[k] null where no sample falls on key k's time, and
  // rotation-spline's derivatives.
  const extra =
    (r.times ? `  "times": ${formatJson(Array.from(r.times))},\n` : '') +
    (r.angularVelocity ? `  "angularVelocity": [\n    ${vectors(r.angularVelocity)}\n  ],\n` : '') +
    (r.angularAcceleration ? `  "angularAcceleration": [\n    ${vectors(r.angularAcceleration)}\n  ],\n` : '');
  return (
    `{ "method": ${formatJson(method)},\n  "frames": [\n    ${frames.join(',\n    ')}\n  ],\n` +
    extra +
    `  "keyIndices": ${formatJson(Array.from(r.curve.keyIndices, (k) => (k < 0 ? null : k)))},\n` +
    `  "energy": ${formatJson(e)},\n  "iterations": ${formatJson(r.iterations ?? 0)},\n  "ms": ${formatJson(Math.round(ms * 1000) / 1000)} }\n`
  );
}

/** CSV: header `frame,w,x,y,z,key`; `key` is the key's index k at frame keyIndices[k] and empty elsewhere. */
export function formatResultCsv(curve: Curve, times?: Float64Array): string {
  const keyAt = new Map<number, number>();
  curve.keyIndices.forEach((f, k) => keyAt.set(f, k));
  // With key times (issue 15) a column t holds each frame's time.
  const lines = [times ? 'frame,t,w,x,y,z,key' : 'frame,w,x,y,z,key'];
  frameList(curve).forEach((q, i) => {
    const k = keyAt.get(i);
    lines.push(`${i},${times ? `${formatJson(times[i])},` : ''}${q.map((c) => formatJson(c)).join(',')},${k === undefined ? '' : k}`);
  });
  return lines.join('\n') + '\n';
}

function usage(): string {
  const specific = Object.entries(INTERPOLATORS)
    .filter(([, m]) => Object.keys(m.options).length > 0)
    .map(([name, m]) => `${name}: ${Object.keys(m.options).map((o) => `--${o}`).join(', ')}`)
    .join('; ');
  return `usage: quatlab interpolate --method M (--frames N | --at t1,t2,...) (--keys FILE|- | --preset NAME)
                           [--distribute angle|uniform] [--align on|off] [--format json|csv] [method options]

Samples method M over the key frames into N frames in total, key frames included (key k at frame
keyIndices[k]). Methods: ${Object.keys(INTERPOLATORS).join(', ')}.
  --keys FILE|-      key-frame JSON file (DESIGN.md), - for stdin; or --preset ${PRESET_NAMES.join('|')}
  --distribute       frames per interval in proportion to its angle (default) or uniform (report 6.2)
  --align            flip a key when its dot product with the previous one is negative (default on)
  --format           json (default): { "method", "frames": [[w,x,y,z], ...], "keyIndices", "energy",
                     "iterations", "ms" } with energy = report eq. 6.23 with l = 1 on the frames (null if a
                     frame is zero); csv: header frame,w,x,y,z,key (key index on key frames, else empty)
  --order ORDER      Euler order for lineuler (default xyz; ${EULER_ORDERS.join(', ')})
  --squad-ends       clamp (s_0 = q_0, s_n = q_n, default) or phantom
  --omega0 x,y,z     hermite: angular velocity at the first key (space frame, rad per unit h); --omega1 at the last
  --hermite          hermite: exact (seed 3.5, default) or naive (Hanotaux-Peroche)
  --alpha A          catmull-rom, kochanek-bartels without key times: knot spacing (rotation angle)^A,
                     0 uniform (default), 0.5 centripetal, 1 chordal (the splines package's alpha)
  --tcb T,C,B        kochanek-bartels: tension, continuity, bias of every key without its own "tcb"
                     (default 0,0,0, which is catmull-rom)
  --derivatives      rotation-spline: JSON adds "angularVelocity" and "angularAcceleration", one [x,y,z]
                     per frame, space frame, radians per unit time (one frame is one unit without times)
  --at t1,t2,...     with key times: sample at these times (within the key times) instead of --frames
Key fields (key-frame file): "t" time of the key (on every key or none, strictly increasing): then --frames
N samples N equally spaced times from the first to the last key time, JSON adds "times", keyIndices[k] is
the frame at key k's time or null, CSV adds a column t; Spring puts each key at its nearest frame, and
--distribute is an error. "omega": [x,y,z] angular velocity at the key (space frame, radians per unit
time) for hermite and spring (Spring: exact discrete constraint). "tcb": [T,C,B] for kochanek-bartels.
A method ignores the key fields it does not read.
Method options by method: ${specific}.
N must be at least the number of keys and at most the library's MAX_FRAMES. Exit code 2 and one line
on stderr for bad input.
`;
}

/** The `interpolate` command. */
export const interpolate: Command = {
  summary: 'sample an interpolation method over key frames (JSON or CSV frames)',
  get usage() {
    return usage();
  },
  async run(argv: readonly string[], io: CliIO): Promise<number> {
    if (argv.includes('--help') || argv.includes('-h')) {
      io.stdout(usage());
      return 0;
    }
    const spec: Record<string, 'value' | 'flag'> = { ...COMMON };
    for (const m of Object.values(INTERPOLATORS)) Object.assign(spec, m.options);
    const opts = parseOptions(argv, spec, 'interpolate');
    const method = requireOption(opts, 'method', 'interpolate');
    const interp = Object.hasOwn(INTERPOLATORS, method) ? INTERPOLATORS[method] : undefined;
    if (interp === undefined) {
      throw new InputError(`interpolate: unknown method "${method}" (one of ${Object.keys(INTERPOLATORS).join(', ')})`);
    }
    for (const name of Object.keys(opts)) {
      if (!Object.hasOwn(COMMON, name) && !Object.hasOwn(interp.options, name)) {
        throw new InputError(`interpolate: option --${name} does not apply to --method ${method}`);
      }
    }
    const format = pick(typeof opts.format === 'string' ? opts.format : 'json', ['json', 'csv'] as const, 'format');
    if (opts.at !== undefined && opts.frames !== undefined) throw new InputError('interpolate: give --frames N or --at t1,t2,…, not both');
    const frames = opts.at !== undefined ? 0 : parseFrames(requireOption(opts, 'frames', 'interpolate'));
    const fields = await readKeys(opts, io);
    const common = keyFieldOptions(fields, opts, samplerOptions(opts));
    const keys = fields.keys;
    const t0 = performance.now();
    const result = await interp.run(keys, frames, common, opts);
    const ms = performance.now() - t0;
    if (format === 'csv') io.stdout(formatResultCsv(result.curve, result.times));
    else io.stdout(formatResultJson(method, result, result.energy ?? comparisonEnergy(result.curve.frames), ms));
    return 0;
  },
};
