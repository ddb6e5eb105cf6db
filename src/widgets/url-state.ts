/**
 * The widgets' state as text: parsing and validating attribute values, and the URL codec
 * (`encodeState`/`decodeState`) that lets a link reproduce the explorer's view.
 *
 * Every value here is untrusted (an attribute written by a stranger's page, a URL typed by a person):
 * it is parsed, checked and turned into numbers and known names, never evaluated or inserted as HTML.
 * A bad value raises an `InputError` that names the parameter and what is wrong with it.
 */
import { normalize } from '../lib/quat/algebra.ts';
import { InputError } from '../lib/quat/errors.ts';
import type { Quat } from '../lib/quat/types.ts';
import { PRESET_NAMES, getPreset } from '../lib/presets/index.ts';
import { keyFramesWithFieldsJson, type KeyFields } from './key-fields.ts';

/** Which quaternion coordinate the sphere view drops to show the other three (report section 5.3). */
export type Dropped = 'w' | 'x' | 'y' | 'z';
export const DROPPED: readonly Dropped[] = ['w', 'x', 'y', 'z'];

/** How the frames are spread over the key intervals (report section 6.2). */
export type Distribution = 'angle' | 'uniform';
export const DISTRIBUTIONS: readonly Distribution[] = ['angle', 'uniform'];

export type SpringSolver = 'fast' | 'paper';
export const SPRING_SOLVERS: readonly SpringSolver[] = ['fast', 'paper'];

/** Everything that determines what a widget shows. */
export interface WidgetState {
  /** Unit key frames `[w, x, y, z]`. */
  readonly keys: readonly Quat[];
  /** The preset the keys came from, while they are unchanged; undefined once edited. */
  readonly preset?: string;
  readonly methods: readonly string[];
  /** Total frame count N, keys included. */
  readonly frames: number;
  readonly distribution: Distribution;
  readonly dropped: Dropped;
  readonly solver: SpringSolver;
  /** Spring's key-frame weight c_k (report section 6.3.7). */
  readonly ck: number;
  /** The keys' times, prescribed angular velocities and TCB (key-fields.ts); absent: none. */
  readonly fields?: KeyFields;
  /** Catmull–Rom and Kochanek–Bartels knots without key times: spacing (rotation angle)^α; absent: 0. */
  readonly alpha?: number;
}

/** Frame counts the widgets accept: the interpolators' own cap is checked again when sampling. */
export const MIN_FRAMES = 2;
export const MAX_FRAMES = 5000;
export const MAX_KEYS = 200;

/** Parses a frame count N: a whole number in [MIN_FRAMES, MAX_FRAMES]. */
export function parseFrames(text: string, where = 'frames'): number {
  const t = text.trim();
  if (!/^\d+$/.test(t)) throw new InputError(`${where}: "${clip(text)}" is not a whole number of frames`);
  const n = Number(t);
  if (n < MIN_FRAMES || n > MAX_FRAMES) throw new InputError(`${where}: ${n} frames is outside ${MIN_FRAMES}..${MAX_FRAMES}`);
  return n;
}

/**
 * Parses a comma-separated method list against the known method names: lower-cased, trimmed,
 * duplicates dropped, order kept. An empty list or an unknown name is an error naming it.
 */
export function parseMethods(text: string, known: readonly string[], where = 'methods'): string[] {
  const out: string[] = [];
  for (const raw of text.split(',')) {
    const m = raw.trim().toLowerCase();
    if (m === '') continue;
    if (!known.includes(m)) throw new InputError(`${where}: unknown method "${clip(raw.trim())}" (expected one of: ${known.join(', ')})`);
    if (!out.includes(m)) out.push(m);
  }
  if (out.length === 0) throw new InputError(`${where}: no method given (expected one of: ${known.join(', ')})`);
  return out;
}

/** Parses a preset name; an unknown one is an InputError listing the valid names. */
export function parsePresetName(text: string, where = 'preset'): string {
  const t = text.trim();
  if (!PRESET_NAMES.includes(t)) throw new InputError(`${where}: unknown preset "${clip(t)}" (expected one of: ${PRESET_NAMES.join(', ')})`);
  return t;
}

function parseChoice<T extends string>(text: string, choices: readonly T[], where: string): T {
  const t = text.trim().toLowerCase() as T;
  if (!choices.includes(t)) throw new InputError(`${where}: "${clip(text)}" is not one of ${choices.join(', ')}`);
  return t;
}

export const parseDistribution = (t: string, where = 'distribution'): Distribution => parseChoice(t, DISTRIBUTIONS, where);
export const parseDropped = (t: string, where = 'dropped'): Dropped => parseChoice(t, DROPPED, where);
export const parseSolver = (t: string, where = 'solver'): SpringSolver => parseChoice(t, SPRING_SOLVERS, where);

/** Parses Spring's key weight c_k: a finite number in [1, 100] (1 = no extra weight at keys). */
export function parseCk(text: string, where = 'ck'): number {
  const t = text.trim();
  const v = /^[+]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$/.test(t) ? Number(t) : NaN;
  if (!Number.isFinite(v) || v < 1 || v > 100) throw new InputError(`${where}: "${clip(text)}" is not a number in 1..100`);
  return v;
}

/** Parses the Catmull–Rom parameterization α: a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal). */
export function parseAlpha(text: string, where = 'alpha'): number {
  const t = text.trim();
  const v = /^[+]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$/.test(t) ? Number(t) : NaN;
  if (!Number.isFinite(v) || v < 0 || v > 1) throw new InputError(`${where}: "${clip(text)}" is not a number in 0..1 (0 uniform, 0.5 centripetal, 1 chordal)`);
  return v;
}

/** Decimal places of a key component in a URL: 1e-7 is far below what a drag or a screen resolves. */
const KEY_DIGITS = 7;

function compactNumber(v: number): string {
  const s = v.toFixed(KEY_DIGITS).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/** Writes keys compactly for a URL: `w,x,y,z;w,x,y,z;…`, each component rounded to 7 decimals. */
export function encodeKeys(keys: readonly Quat[]): string {
  return keys.map((q) => q.map(compactNumber).join(',')).join(';');
}

/**
 * Reads keys written by `encodeKeys`. Each key must have four finite components and not be zero;
 * keys are normalized (rounding leaves them a hair off unit length). At least two keys are needed.
 */
export function decodeKeys(text: string, where = 'keys'): Quat[] {
  const parts = text.trim().split(';').filter((p) => p.trim() !== '');
  if (parts.length < 2) throw new InputError(`${where}: need at least two key frames, got ${parts.length}`);
  if (parts.length > MAX_KEYS) throw new InputError(`${where}: ${parts.length} key frames is more than ${MAX_KEYS}`);
  return parts.map((p, i) => {
    const c = p.split(',').map((s) => s.trim());
    if (c.length !== 4) throw new InputError(`${where}: key ${i} has ${c.length} components, expected 4 (w,x,y,z)`);
    const v = c.map((s) => (/^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$/.test(s) ? Number(s) : NaN));
    const bad = v.findIndex((x) => !Number.isFinite(x));
    if (bad >= 0) throw new InputError(`${where}: key ${i} component ${'wxyz'[bad]} "${clip(c[bad])}" is not a finite number`);
    const q = v as unknown as Quat;
    if (q[0] === 0 && q[1] === 0 && q[2] === 0 && q[3] === 0) throw new InputError(`${where}: key ${i} is the zero quaternion, which is no rotation`);
    return normalize(q);
  });
}

/** The state a widget starts from when nothing says otherwise: the report's Table 5.1 with Slerp and Squad. */
export function defaultState(): WidgetState {
  const p = getPreset('table51');
  return { keys: p.keys.slice(), preset: p.name, methods: ['slerp', 'squad'], frames: p.frames, distribution: 'angle', dropped: 'z', solver: 'fast', ck: p.ck };
}

/** URL-encodes a parameter value, keeping `,` and `;` readable (both are legal in a query or fragment). */
function encodeValue(v: string): string {
  return encodeURIComponent(v).replace(/%2C/gi, ',').replace(/%3B/gi, ';');
}

/**
 * Writes the state as URL parameters (`preset=cusp&methods=squad,spring&frames=200`), leaving out what
 * equals `defaults`. Unedited preset keys are written as the preset's name; edited keys as `keys=`.
 */
export function encodeState(state: WidgetState, defaults: WidgetState = defaultState()): string {
  const out: [string, string][] = [];
  if (state.preset !== undefined) out.push(['preset', state.preset]);
  // Keys with times, ω or TCB go as key-frame JSON, which carries the fields (same rounding as the compact form).
  else if (state.fields) out.push(['keys', keyFramesWithFieldsJson(state.keys, state.fields, compactNumber)]);
  else out.push(['keys', encodeKeys(state.keys)]);
  const same = (a: readonly string[], b: readonly string[]) => a.length === b.length && a.every((x, i) => x === b[i]);
  if (!same(state.methods, defaults.methods)) out.push(['methods', state.methods.join(',')]);
  const presetFrames = state.preset !== undefined ? getPreset(state.preset).frames : defaults.frames;
  if (state.frames !== presetFrames) out.push(['frames', String(state.frames)]);
  if (state.distribution !== defaults.distribution) out.push(['distribute', state.distribution]);
  if (state.dropped !== defaults.dropped) out.push(['dropped', state.dropped]);
  if (state.solver !== defaults.solver) out.push(['solver', state.solver]);
  const presetCk = state.preset !== undefined ? getPreset(state.preset).ck : defaults.ck;
  if (state.ck !== presetCk) out.push(['ck', compactNumber(state.ck)]);
  if (state.alpha !== undefined && state.alpha !== 0) out.push(['alpha', compactNumber(state.alpha)]);
  return out.map(([k, v]) => `${k}=${encodeValue(v)}`).join('&');
}

/** The outcome of reading a URL: the state to show and one message per parameter that was rejected. */
export interface DecodedState {
  readonly state: WidgetState;
  readonly errors: readonly string[];
}

/** Parameters `decodeState` reads; any other name is reported, so a typo does not pass silently. */
const KNOWN_PARAMS = ['preset', 'keys', 'methods', 'frames', 'distribute', 'dropped', 'solver', 'ck', 'alpha', 'widget'];

/**
 * Reads URL parameters (a query `?…`, a fragment `#…`, or the bare `a=b&c=d`) onto `base`.
 * A rejected parameter leaves `base`'s value in place and adds an error naming it, so the last good
 * state survives a malformed link. `preset` sets keys, frames and c_k unless `keys`/`frames`/`ck` are given.
 * `keys` accepts the compact form of `encodeKeys` or, if it starts with `[` or `{`, key-frame JSON parsed
 * by `parseJsonKeys`.
 */
export function decodeState(
  text: string,
  known: { methods: readonly string[]; parseJsonKeys?: (json: string) => Quat[] | { keys: Quat[]; fields?: KeyFields } },
  base: WidgetState = defaultState(),
): DecodedState {
  const params = new URLSearchParams(text.replace(/^[?#]/, ''));
  const errors: string[] = [];
  const s: { -readonly [K in keyof WidgetState]: WidgetState[K] } = { ...base };
  const attempt = (fn: () => void) => {
    try {
      fn();
    } catch (e) {
      errors.push(e instanceof Error ? e.message : String(e));
    }
  };
  for (const name of new Set(params.keys())) {
    if (!KNOWN_PARAMS.includes(name)) errors.push(`unknown URL parameter "${clip(name)}" (expected: ${KNOWN_PARAMS.join(', ')})`);
  }
  const get = (k: string) => params.get(k) ?? undefined;
  const preset = get('preset');
  if (preset !== undefined) {
    attempt(() => {
      const p = getPreset(parsePresetName(preset));
      Object.assign(s, { keys: p.keys.slice(), preset: p.name, frames: p.frames, ck: p.ck, fields: undefined });
    });
  }
  const keys = get('keys');
  if (keys !== undefined) {
    attempt(() => {
      const t = keys.trim();
      let q: Quat[];
      // Key-frame JSON may carry per-key fields (times, ω, TCB); the compact form carries none.
      let fields: KeyFields | undefined;
      if (t.startsWith('[') || t.startsWith('{')) {
        if (!known.parseJsonKeys) throw new InputError('keys: key-frame JSON is not accepted here');
        const r = known.parseJsonKeys(t);
        q = Array.isArray(r) ? r : r.keys;
        fields = Array.isArray(r) ? undefined : r.fields;
        if (q.length < 2) throw new InputError(`keys: need at least two key frames, got ${q.length}`);
      } else {
        q = decodeKeys(t);
      }
      s.keys = q;
      s.fields = fields;
      s.preset = undefined;
    });
  }
  const methods = get('methods');
  if (methods !== undefined) attempt(() => (s.methods = parseMethods(methods, known.methods)));
  const frames = get('frames');
  if (frames !== undefined) attempt(() => (s.frames = parseFrames(frames)));
  const dist = get('distribute');
  if (dist !== undefined) attempt(() => (s.distribution = parseDistribution(dist, 'distribute')));
  const dropped = get('dropped');
  if (dropped !== undefined) attempt(() => (s.dropped = parseDropped(dropped)));
  const solver = get('solver');
  if (solver !== undefined) attempt(() => (s.solver = parseSolver(solver)));
  const ck = get('ck');
  if (ck !== undefined) attempt(() => (s.ck = parseCk(ck)));
  const alpha = get('alpha');
  if (alpha !== undefined) attempt(() => (s.alpha = parseAlpha(alpha)));
  if (s.frames < s.keys.length) {
    errors.push(`frames: ${s.frames} frames cannot hold ${s.keys.length} key frames; using ${Math.max(s.keys.length, base.frames)}`);
    s.frames = Math.max(s.keys.length, base.frames);
  }
  return { state: s, errors };
}

/** Shortens an echoed input so a pasted novel does not fill the error box. */
function clip(s: string, n = 40): string {
  return s.length > n ? `${s.slice(0, n)}…` : s;
}
