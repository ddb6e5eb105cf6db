/**
 * The optional per-key fields of DESIGN.md's key-frame file as the widgets hold them: a key's time `t`,
 * its prescribed spatial angular velocity `omega` (radians per unit time) and its Kochanek–Bartels
 * `tcb`. This file checks them against the keys and keeps them in step when keys are added, deleted
 * or reordered; the methods themselves read them in the library.
 */
import { InputError } from '../lib/quat/errors.ts';
import { readNumbers, validateKeyTimes } from '../lib/quat/keyframes.ts';
import type { Quat, Vec3 } from '../lib/quat/types.ts';

/** Tension, continuity and bias of one key (Kochanek & Bartels 1984). */
export type Tcb = readonly [number, number, number];

/** The per-key fields; each array, when present, has one entry per key (`null`: this key has none). */
export interface KeyFields {
  /** Key times, all keys or none, strictly increasing. */
  readonly times?: readonly number[];
  readonly omega?: readonly (Vec3 | null)[];
  readonly tcb?: readonly (Tcb | null)[];
}

/**
 * Throws InputError naming the key and field when `f` does not fit `count` keys (see {@link KeyFields}),
 * with the library's own checks of the key-frame file's fields.
 */
export function checkKeyFields(f: KeyFields, count: number): void {
  if (f.times) validateKeyTimes(f.times, count);
  for (const name of ['omega', 'tcb'] as const) {
    const list = f[name];
    if (!list) continue;
    if (list.length !== count) throw new InputError(`${name}: ${list.length} entries for ${count} keys`);
    list.forEach((v, k) => v !== null && readNumbers(v, 3, `key ${k}.${name}`));
  }
}

/** Only the fields that carry something: an all-null `omega` or `tcb` list is left out. */
export function compactKeyFields(f: KeyFields): KeyFields {
  const out: { -readonly [K in keyof KeyFields]: KeyFields[K] } = {};
  if (f.times) out.times = f.times;
  if (f.omega?.some((v) => v !== null)) out.omega = f.omega;
  if (f.tcb?.some((v) => v !== null)) out.tcb = f.tcb;
  return out;
}

/**
 * The fields after inserting a key at index `at` among `count` keys (count before the insertion): no ω
 * or TCB for it, and a time halfway between its neighbours, or one mean interval past the last key.
 */
export function insertKeyFields(f: KeyFields, at: number, count: number): KeyFields {
  const out: { -readonly [K in keyof KeyFields]: KeyFields[K] } = {};
  if (f.times) {
    const t = f.times.slice();
    const mean = (t[count - 1] - t[0]) / Math.max(1, count - 1);
    const nt = at >= count ? t[count - 1] + mean : at === 0 ? t[0] - mean : (t[at - 1] + t[at]) / 2;
    t.splice(at, 0, nt);
    out.times = t;
  }
  if (f.omega) out.omega = [...f.omega.slice(0, at), null, ...f.omega.slice(at)];
  if (f.tcb) out.tcb = [...f.tcb.slice(0, at), null, ...f.tcb.slice(at)];
  return out;
}

/**
 * The fields after deleting key `at`. Deleting an end key drops its time, so the span shrinks to the
 * remaining keys.
 */
export function deleteKeyFields(f: KeyFields, at: number): KeyFields {
  const drop = <T>(a: readonly T[] | undefined) => (a ? [...a.slice(0, at), ...a.slice(at + 1)] : undefined);
  return compactKeyFields({ times: drop(f.times), omega: drop(f.omega), tcb: drop(f.tcb) });
}

/** The fields after swapping keys i and j: ω and TCB travel with their keys, the times stay in place. */
export function swapKeyFields(f: KeyFields, i: number, j: number): KeyFields {
  const swap = <T>(a: readonly T[] | undefined) => {
    if (!a) return undefined;
    const b = a.slice();
    [b[i], b[j]] = [b[j], b[i]];
    return b;
  };
  return compactKeyFields({ times: f.times, omega: swap(f.omega), tcb: swap(f.tcb) });
}

/** Parses "x, y, z" (commas or spaces) typed into a field as three finite numbers; `what` names it in the error. */
export function parseTriple(text: string, what: string): [number, number, number] {
  const parts = text.trim().split(/[\s,;]+/).filter((s) => s !== '');
  const nums = parts.map((s) => (/^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$/.test(s) ? Number(s) : NaN));
  if (nums.length !== 3) throw new InputError(`${what}: expected three numbers, got ${parts.length}`);
  const bad = nums.findIndex((v) => !Number.isFinite(v));
  if (bad >= 0) throw new InputError(`${what}: "${parts[bad].slice(0, 20)}" is not a finite number`);
  return [nums[0], nums[1], nums[2]];
}

/** The fields with key k's entry of `field` ('omega' or 'tcb') set to `value` (null: none), among `count` keys. */
export function withKeyField(f: KeyFields | undefined, field: 'omega' | 'tcb', k: number, value: Vec3 | Tcb | null, count: number): KeyFields | undefined {
  const list: (Vec3 | Tcb | null)[] = f?.[field] ? f[field]!.slice() : new Array<Vec3 | null>(count).fill(null);
  list[k] = value;
  const next = compactKeyFields({ ...f, [field]: list });
  return Object.keys(next).length > 0 ? next : undefined;
}

/**
 * Key-frame JSON (DESIGN.md's file) for keys with their fields: `{ "w", "x", "y", "z" }` per key plus
 * `"t"`, `"omega"`, `"tcb"` where set. `format` writes each number (default: full precision, as
 * `keyFramesToJson`; the URL rounds). Reads back through the library's `parseKeyFramesWithFields`.
 */
export function keyFramesWithFieldsJson(keys: readonly Quat[], f: KeyFields, format: (v: number) => string = (v) => JSON.stringify(v)): string {
  const entries = keys.map((q, k) => {
    const parts = (['w', 'x', 'y', 'z'] as const).map((c, j) => `"${c}":${format(q[j])}`);
    if (f.times) parts.push(`"t":${format(f.times[k])}`);
    const w = f.omega?.[k];
    if (w) parts.push(`"omega":[${w.map(format).join(',')}]`);
    const tcb = f.tcb?.[k];
    if (tcb) parts.push(`"tcb":[${tcb.map(format).join(',')}]`);
    return `{${parts.join(',')}}`;
  });
  return `[${entries.join(',')}]`;
}
