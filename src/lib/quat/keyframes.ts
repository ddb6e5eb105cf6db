/** The key-frame file of DESIGN.md: parsing untrusted JSON into unit quaternions, and writing it back. */
import { fromAxisAngle } from './rotation.ts';
import { eulerToQuat, isEulerOrder, EULER_ORDERS, type EulerOrder } from './euler.ts';
import { InputError } from './errors.ts';
import type { Quat, Vec3 } from './types.ts';

function describe(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return `an array of length ${v.length}`;
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v);
  if (typeof v === 'object') return 'an object';
  return String(v);
}

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** `v` as a finite number, or an InputError saying that `what` is not one (strings like "NaN" included). */
export function readFiniteNumber(v: unknown, what: string): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new InputError(`${what} is ${describe(v)}, not a finite number`);
  return v;
}

/** `v` as an array of exactly `n` finite numbers, or an InputError naming `what` and the offending element. */
export function readNumbers(v: unknown, n: number, what: string): number[] {
  if (!Array.isArray(v) || v.length !== n) throw new InputError(`${what} must be an array of ${n} numbers, got ${describe(v)}`);
  return v.map((x, i) => readFiniteNumber(x, `${what}[${i}]`));
}

/** Normalizes [w, x, y, z] (report def. 12), rejecting the zero quaternion, which is no rotation. */
function unitQuat(c: readonly number[], what: string): Quat {
  const n = Math.hypot(c[0], c[1], c[2], c[3]);
  if (n === 0) throw new InputError(`${what} is the zero quaternion, which is no rotation`);
  if (!Number.isFinite(n)) throw new InputError(`${what} is too large to normalize (norm ${n})`);
  return [c[0] / n, c[1] / n, c[2] / n, c[3] / n];
}

/**
 * A quaternion given as `[w, x, y, z]` or `{ "w", "x", "y", "z" }`, normalized to unit length; its sign is
 * kept as given (q and −q rotate alike, report prop. 18, but interpolation sees the difference).
 */
export function parseQuatEntry(v: unknown, what: string): Quat {
  if (Array.isArray(v)) return unitQuat(readNumbers(v, 4, what), what);
  if (!isRecord(v)) throw new InputError(`${what} must be [w, x, y, z] or { "w", "x", "y", "z" }, got ${describe(v)}`);
  const c = (['w', 'x', 'y', 'z'] as const).map((k) => {
    if (!(k in v)) throw new InputError(`${what} lacks "${k}" (a quaternion needs w, x, y and z)`);
    return readFiniteNumber(v[k], `${what}.${k}`);
  });
  return unitQuat(c, what);
}

/**
 * `{ "angle": θ, "axis": [x, y, z] }` as the unit quaternion [cos(θ/2), sin(θ/2) n] (report cor. 4).
 * The axis need not be unit length; a zero axis is accepted only with angle 0 (the identity).
 */
export function parseAxisAngleEntry(v: unknown, what: string): Quat {
  if (!isRecord(v)) throw new InputError(`${what} must be { "angle": a, "axis": [x, y, z] }, got ${describe(v)}`);
  if (!('angle' in v)) throw new InputError(`${what} lacks "angle"`);
  if (!('axis' in v)) throw new InputError(`${what} lacks "axis"`);
  const angle = readFiniteNumber(v.angle, `${what}.angle`);
  const axis = readNumbers(v.axis, 3, `${what}.axis`);
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  if (n === 0 && angle !== 0) throw new InputError(`${what} has a zero axis with the non-zero angle ${angle}`);
  if (!Number.isFinite(n)) throw new InputError(`${what}.axis is too large (length ${n})`);
  return fromAxisAngle([axis[0], axis[1], axis[2]], angle);
}

/** An Euler order string, or an InputError naming `what` and listing the 24 valid ones. */
export function readEulerOrder(v: unknown, what: string): EulerOrder {
  if (typeof v !== 'string' || !isEulerOrder(v)) {
    throw new InputError(`${what} is ${describe(v)}, not an Euler order (one of ${EULER_ORDERS.join(', ')})`);
  }
  return v;
}

/** Euler angles [a1, a2, a3] (radians) in `order` as a quaternion (report B.5; see `eulerToQuat`). */
export function parseEulerAngles(v: unknown, order: EulerOrder, what: string): Quat {
  const a = readNumbers(v, 3, what);
  return eulerToQuat([a[0], a[1], a[2]], order);
}

const QUAT_KEYS = ['w', 'x', 'y', 'z'];
const AXIS_ANGLE_KEYS = ['angle', 'axis'];
const EULER_KEYS = ['euler', 'order'];

/**
 * One key-frame entry, in any of the forms of the key-frame file:
 * `{ "w", "x", "y", "z" }` or `[w, x, y, z]` (normalized), `{ "angle", "axis" }`, or
 * `{ "euler": [a1, a2, a3], "order"?: ORDER }` (order defaults to the report's `xyz`).
 * Other fields are ignored, but an entry with fields of two forms is an error rather than a guess.
 */
export function parseKeyFrame(entry: unknown, index: number): Quat {
  const what = `key ${index}`;
  if (Array.isArray(entry)) {
    if (entry.length !== 4) throw new InputError(`${what}: an array entry must be [w, x, y, z], got ${describe(entry)}`);
    return parseQuatEntry(entry, what);
  }
  if (!isRecord(entry)) throw new InputError(`${what} is ${describe(entry)}, not an object`);
  const forms = [
    { keys: QUAT_KEYS, parse: () => parseQuatEntry(entry, what) },
    { keys: AXIS_ANGLE_KEYS, parse: () => parseAxisAngleEntry(entry, what) },
    {
      keys: EULER_KEYS,
      parse: () => {
        if (!('euler' in entry)) throw new InputError(`${what} has "order" but lacks "euler"`);
        const order = 'order' in entry ? readEulerOrder(entry.order, `${what}.order`) : 'xyz';
        return parseEulerAngles(entry.euler, order, `${what}.euler`);
      },
    },
  ].filter((f) => f.keys.some((k) => k in entry));
  if (forms.length === 0) {
    throw new InputError(
      `${what} is none of the forms { "w", "x", "y", "z" }, { "angle", "axis" }, { "euler", "order" } ` +
        `(fields: ${Object.keys(entry).join(', ') || 'none'})`,
    );
  }
  if (forms.length > 1) {
    throw new InputError(`${what} mixes fields of several forms (${forms.map((f) => f.keys.join('/')).join(' and ')})`);
  }
  return forms[0].parse();
}

/**
 * Key frames from parsed JSON: `{ "keys": [entry, …] }` or a bare array of entries (see
 * {@link parseKeyFrame}). Returns unit quaternions, signs as given. Every error is an InputError
 * naming the entry's index; an empty list is an error too, since there is nothing to animate.
 */
export function parseKeyFrames(data: unknown): Quat[] {
  let entries: unknown;
  if (Array.isArray(data)) entries = data;
  else if (isRecord(data) && 'keys' in data) entries = data.keys;
  else throw new InputError(`key frames must be { "keys": [...] } or an array, got ${describe(data)}`);
  if (!Array.isArray(entries)) throw new InputError(`"keys" must be an array, got ${describe(entries)}`);
  if (entries.length === 0) throw new InputError('the key-frame list is empty');
  return entries.map((e, i) => parseKeyFrame(e, i));
}

/**
 * Parses JSON text, turning a syntax error into an InputError that names `source` and the line and
 * column of the error (when the engine reports a position).
 */
export function parseJsonText(text: string, source = 'input'): unknown {
  try {
    return JSON.parse(text);
  } catch (err) {
    const msg = err instanceof Error ? err.message : String(err);
    const pos = /position (\d+)/.exec(msg);
    let where = '';
    if (pos) {
      const before = text.slice(0, Number(pos[1]));
      const line = before.split('\n').length;
      const col = before.length - before.lastIndexOf('\n');
      where = ` at line ${line}, column ${col}`;
    } else if (text.trim() === '') {
      where = ' (it is empty)';
    }
    throw new InputError(`${source}: malformed JSON${where}: ${msg.split('\n')[0]}`);
  }
}

/** Key frames from the text of a key-frame file; errors are InputErrors prefixed with `source`. */
export function parseKeyFrameText(text: string, source = 'input'): Quat[] {
  const data = parseJsonText(text, source);
  try {
    return parseKeyFrames(data);
  } catch (err) {
    if (err instanceof InputError) throw new InputError(`${source}: ${err.message}`);
    throw err;
  }
}

/** The key-frame file for `keys`: `{ "keys": [{ "w", "x", "y", "z" }, …] }`, one key per line, full precision. */
export function keyFramesToJson(keys: readonly Quat[]): string {
  const lines = keys.map((q, i) => {
    if (!q.every(Number.isFinite)) throw new RangeError(`keyFramesToJson: key ${i} has a non-finite component`);
    // JSON.stringify prints the shortest string that reads back as the same double, and −0 as 0.
    return `  { "w": ${JSON.stringify(q[0])}, "x": ${JSON.stringify(q[1])}, "y": ${JSON.stringify(q[2])}, "z": ${JSON.stringify(q[3])} }`;
  });
  return `{ "keys": [\n${lines.join(',\n')}\n] }\n`;
}

/**
 * A key-frame file with its per-key fields (issue 15): the unit quaternions of {@link parseKeyFrames} and,
 * when the entries carry them, `"t"` (the key's time), `"omega"` (the spatial angular velocity the curve
 * must have at the key, [x, y, z] in radians per unit time) and `"tcb"` (Kochanek–Bartels tension,
 * continuity, bias). `times` is present only when every key has `"t"`; `omega` and `tcb` only when some
 * key has them, with null for the keys that do not.
 */
export interface KeyFramesWithFields {
  keys: Quat[];
  times?: number[];
  omega?: (Vec3 | null)[];
  tcb?: ([number, number, number] | null)[];
}

/**
 * Key times t_0 < t_1 < … as given (issue 15): one per key, every entry finite and strictly above the one
 * before. Throws an InputError naming the key and the field, e.g. "key 3.t is 0.5, not above key 2.t = 0.5".
 */
export function validateKeyTimes(times: readonly number[], keyCount: number): number[] {
  if (!Array.isArray(times)) throw new InputError('times: expected an array of numbers, one per key');
  if (times.length !== keyCount) throw new InputError(`times: ${times.length} times for ${keyCount} keys (one per key)`);
  return times.map((t, i) => {
    const v = readFiniteNumber(t, `key ${i}.t`);
    if (i > 0 && !(v > (times[i - 1] as number))) {
      throw new InputError(`key ${i}.t is ${v}, not above key ${i - 1}.t = ${times[i - 1]} (times must increase strictly)`);
    }
    return v;
  });
}

/**
 * {@link parseKeyFrames} with the per-key fields `"t"`, `"omega"` and `"tcb"` of {@link KeyFramesWithFields}.
 * Bare `[w, x, y, z]` entries carry no fields. Errors are InputErrors naming the key index and the field:
 * a time on some keys only, a time that is not finite or not above the previous one, an `omega` or `tcb`
 * that is not three finite numbers.
 */
export function parseKeyFramesWithFields(data: unknown): KeyFramesWithFields {
  const keys = parseKeyFrames(data);
  const entries = (Array.isArray(data) ? data : (data as { keys: unknown[] }).keys) as unknown[];
  const field = (e: unknown, name: string): unknown => (isRecord(e) && name in e ? e[name] : undefined);
  const out: KeyFramesWithFields = { keys };
  const withT = entries.map((e) => field(e, 't') !== undefined);
  if (withT.some(Boolean)) {
    const missing = withT.indexOf(false);
    if (missing >= 0) throw new InputError(`key ${missing} lacks "t" (give a time on every key or on none)`);
    out.times = validateKeyTimes(entries.map((e) => field(e, 't') as number), keys.length);
  }
  const omega = entries.map((e, i): Vec3 | null => {
    const v = field(e, 'omega');
    if (v === undefined) return null;
    const c = readNumbers(v, 3, `key ${i}.omega`);
    return [c[0], c[1], c[2]];
  });
  if (omega.some((v) => v !== null)) out.omega = omega;
  const tcb = entries.map((e, i): [number, number, number] | null => {
    const v = field(e, 'tcb');
    if (v === undefined) return null;
    const c = readNumbers(v, 3, `key ${i}.tcb`);
    return [c[0], c[1], c[2]];
  });
  if (tcb.some((v) => v !== null)) out.tcb = tcb;
  return out;
}

/**
 * A per-key list of optional triples (issue 15's `omega` and `tcb` options): one entry per key, each null,
 * undefined or three finite numbers. InputError naming the key and field (`key 2.omega must be …`).
 */
export function validatePerKeyTriples(
  list: readonly (readonly number[] | null | undefined)[],
  keyCount: number,
  field: string,
  shape: string,
): ([number, number, number] | null)[] {
  if (!Array.isArray(list) || list.length !== keyCount) throw new InputError(`${field}: expected one entry (or null) per key, ${keyCount} in all`);
  return list.map((v, i) => {
    if (v === null || v === undefined) return null;
    if (!Array.isArray(v) || v.length !== 3 || !v.every((c) => typeof c === 'number' && Number.isFinite(c))) {
      throw new InputError(`key ${i}.${field} must be three finite numbers ${shape}`);
    }
    return [v[0]!, v[1]!, v[2]!];
  });
}

/** {@link parseKeyFramesWithFields} from the text of a key-frame file; errors are InputErrors prefixed with `source`. */
export function parseKeyFrameTextWithFields(text: string, source = 'input'): KeyFramesWithFields {
  const data = parseJsonText(text, source);
  try {
    return parseKeyFramesWithFields(data);
  } catch (err) {
    if (err instanceof InputError) throw new InputError(`${source}: ${err.message}`);
    throw err;
  }
}
