/**
 * The widgets the chapter pages may name, with the attributes each accepts: the one list the content
 * pipeline validates widget directives against (content refers to code only by widget id).
 *
 * `implemented` says whether the custom element exists in src/widgets (registered by its registry);
 * a pending widget still renders as an inert `<figure>` with its caption, and the content test lists
 * the pending ones so the gap stays visible.
 */
import { PRESET_NAMES } from '../lib/presets/index.ts';

/** Interpolation methods a `methods` attribute may list (DESIGN.md, the CLI's `--method`). */
export const METHOD_NAMES = [
  'lineuler',
  'linmat',
  'lerp',
  'nlerp',
  'slerp',
  'squad',
  'bezier',
  'hermite',
  'spring',
] as const;

/** The 12 Euler orders of DESIGN.md: lower case extrinsic, upper case intrinsic. */
export const EULER_ORDERS: readonly string[] = (() => {
  const base = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
  return [...base, ...base.map((o) => o.toUpperCase())];
})();

/** How an attribute's value is checked. Angles are radians, as everywhere in quatlab. */
export type AttrKind =
  | { kind: 'preset' }
  | { kind: 'presets' }
  | { kind: 'methods' }
  | { kind: 'int'; min: number; max: number }
  | { kind: 'number'; min: number; max: number }
  | { kind: 'enum'; values: readonly string[] }
  | { kind: 'enums'; values: readonly string[] }
  | { kind: 'vec3' }
  | { kind: 'quat' }
  | { kind: 'keys' };

export interface AttrSpec {
  readonly type: AttrKind;
  /** One line on what the attribute does. */
  readonly doc: string;
  /** True while the element exists but does not read this attribute yet. */
  readonly pending?: boolean;
}

export interface WidgetSpec {
  /** Whether the custom element exists in src/widgets. */
  readonly implemented: boolean;
  /** One line on what the reader sees and does. */
  readonly doc: string;
  readonly attrs: Readonly<Record<string, AttrSpec>>;
}

const keys: AttrSpec = { type: { kind: 'keys' }, doc: 'key frames as key-frame JSON (DESIGN.md)' };
const preset: AttrSpec = { type: { kind: 'preset' }, doc: 'one of the shared presets' };
const methods: AttrSpec = { type: { kind: 'methods' }, doc: 'comma-separated interpolation methods' };
const frames: AttrSpec = { type: { kind: 'int', min: 2, max: 5000 }, doc: 'total frames, keys included' };
const curveAttrs = { keys, preset, methods, frames };
const axis: AttrSpec = { type: { kind: 'vec3' }, doc: 'rotation axis x,y,z (need not be unit)' };
const angle: AttrSpec = { type: { kind: 'number', min: -10, max: 10 }, doc: 'rotation angle, radians' };
const eulerAngles: AttrSpec = { type: { kind: 'vec3' }, doc: 'three Euler angles, radians' };
const order: AttrSpec = { type: { kind: 'enum', values: EULER_ORDERS }, doc: 'Euler order' };

export const WIDGETS: Readonly<Record<string, WidgetSpec>> = {
  'quat-explorer': {
    implemented: true,
    doc: 'sphere, animated object and velocity graph of one or more methods over the same keys',
    attrs: {
      ...curveAttrs,
      distribute: {
        type: { kind: 'enum', values: ['angle', 'uniform'] },
        doc: 'frames per interval: by angle between keys or equal counts',
        pending: true,
      },
      ck: { type: { kind: 'number', min: 1, max: 10 }, doc: 'Spring key-frame weight c_k', pending: true },
    },
  },
  'quat-sphere': { implemented: true, doc: 'the curves on the unit sphere, keys draggable', attrs: curveAttrs },
  'quat-object': { implemented: true, doc: 'the letter R rotated along the curve, with playback', attrs: curveAttrs },
  'quat-velocity': { implemented: true, doc: 'the angular-velocity graph of report eq. 5.1', attrs: curveAttrs },
  'quat-energy': {
    implemented: true,
    doc: 'Spring energy per iteration, and the energy of each curve printed',
    attrs: curveAttrs,
  },
  'quat-euler-theorem': {
    implemented: false,
    doc: 'two orientations of an object and the single axis and angle that takes one to the other',
    attrs: { keys },
  },
  'quat-calculator': {
    implemented: false,
    doc: 'edit p and q; see pq, qp, conjugates, inverses and norms side by side',
    attrs: {
      p: { type: { kind: 'quat' }, doc: 'first operand w,x,y,z' },
      q: { type: { kind: 'quat' }, doc: 'second operand w,x,y,z' },
    },
  },
  'quat-rotate-vector': {
    implemented: false,
    doc: 'a vector r and its image q[0,r]q* for a draggable axis and angle',
    attrs: { axis, angle, vector: { type: { kind: 'vec3' }, doc: 'the vector r' } },
  },
  'quat-double-cover': {
    implemented: false,
    doc: 'q and -q on the sphere, rotating the object identically',
    attrs: { axis, angle },
  },
  'quat-power': {
    implemented: false,
    doc: 'log q in the tangent space, exp(t log q) = q^t walking the great circle as t varies',
    attrs: { axis, angle, t: { type: { kind: 'number', min: -3, max: 3 }, doc: 'exponent t' } },
  },
  'quat-gimbal': {
    implemented: false,
    doc: 'three nested rings driven by Euler angles; lock appears when the middle angle is ±π/2',
    attrs: { angles: eulerAngles, order },
  },
  'quat-euler-order': {
    implemented: false,
    doc: 'the same three angles applied in two different orders, side by side',
    attrs: {
      angles: eulerAngles,
      orders: { type: { kind: 'enums', values: EULER_ORDERS }, doc: 'orders to compare' },
    },
  },
  'quat-plane-curves': {
    implemented: false,
    doc: 'planar interpolation through points: polyline, Bézier with handles, C0/C1/C2, spline',
    attrs: {
      kind: {
        type: { kind: 'enum', values: ['polyline', 'bezier', 'continuity', 'spline'] },
        doc: 'which planar construction to show',
      },
    },
  },
  'quat-lerp-slerp': {
    implemented: false,
    doc: 'the planar construction of Lerp (equal chords) against Slerp (equal angles)',
    attrs: {
      angle: { type: { kind: 'number', min: 0, max: 3.2 }, doc: 'angle spanned, radians' },
      steps: { type: { kind: 'int', min: 2, max: 32 }, doc: 'number of steps' },
    },
  },
  'quat-curvature': {
    implemented: false,
    doc: 'a curve on the sphere with γ″ split into its tangential and normal parts (definition 20)',
    attrs: { keys, preset, methods },
  },
  'quat-spring-steps': {
    implemented: false,
    doc: 'Spring one-step and multi-step side by side, iterating live',
    attrs: { preset, keys, frames },
  },
  'quat-key-weight': {
    implemented: false,
    doc: 'Spring on a sharp curve with and without key-frame weighting c_k',
    attrs: { preset, keys, frames, ck: { type: { kind: 'number', min: 1, max: 10 }, doc: 'weight c_k' } },
  },
  'quat-comparison-table': {
    implemented: false,
    doc: 'energy and smoothness figures of several methods over several presets, computed live',
    attrs: {
      presets: { type: { kind: 'presets' }, doc: 'comma-separated presets (rows)' },
      methods,
    },
  },
  'quat-converter': {
    implemented: false,
    doc: 'Euler angles (all orders), matrix, axis-angle and quaternion, edited in any and converted',
    attrs: {
      from: {
        type: { kind: 'enum', values: ['quat', 'axis-angle', 'matrix', 'euler'] },
        doc: 'the representation that starts selected',
      },
      order,
    },
  },
  'quat-dexp': {
    implemented: false,
    doc: 'a point v of R³ and the three columns of dexp_v drawn as tangent vectors at exp v',
    attrs: { v: { type: { kind: 'vec3' }, doc: 'the point v = log q' } },
  },
  'quat-bezier-ends': {
    implemented: false,
    doc: 'a spherical Bézier curve with its end derivatives against (n−1) times the end arcs',
    attrs: { keys },
  },
  'quat-hermite': {
    implemented: false,
    doc: 'a Hermite curve between two keys whose end angular velocities the reader sets',
    attrs: {
      keys,
      w0: { type: { kind: 'vec3' }, doc: 'angular velocity at the first key' },
      w1: { type: { kind: 'vec3' }, doc: 'angular velocity at the last key' },
    },
  },
};

/** Ids of widgets the pages may name but whose elements do not exist yet. */
export function pendingWidgets(): string[] {
  return Object.keys(WIDGETS).filter((id) => !WIDGETS[id].implemented);
}

function numbers(value: string, count: number): number[] | null {
  const parts = value.split(',').map((s) => s.trim());
  if (parts.length !== count) return null;
  const out = parts.map(Number);
  return out.every((n, i) => parts[i] !== '' && Number.isFinite(n)) ? out : null;
}

function isFiniteNumber(x: unknown): x is number {
  return typeof x === 'number' && Number.isFinite(x);
}

/**
 * Structural check of key-frame JSON (DESIGN.md "Key-frame file"): entries of the three forms, finite
 * numbers, no zero quaternion. The numeric conversion itself belongs to the library's parser.
 */
function keyProblem(value: string): string | null {
  let data: unknown;
  try {
    data = JSON.parse(value);
  } catch {
    return 'is not valid JSON';
  }
  const list = Array.isArray(data) ? data : (data as { keys?: unknown } | null)?.keys;
  if (!Array.isArray(list) || list.length < 2) return 'needs at least two key frames';
  for (let i = 0; i < list.length; i++) {
    const e = list[i] as Record<string, unknown>;
    if (e === null || typeof e !== 'object') return `entry ${i} is not an object`;
    if ('w' in e) {
      const q = [e.w, e.x, e.y, e.z];
      if (!q.every(isFiniteNumber)) return `entry ${i} needs finite w, x, y, z`;
      if ((q as number[]).every((c) => c === 0)) return `entry ${i} is the zero quaternion`;
    } else if ('angle' in e) {
      const a = e.axis;
      if (!isFiniteNumber(e.angle)) return `entry ${i} needs a finite angle`;
      if (!Array.isArray(a) || a.length !== 3 || !a.every(isFiniteNumber)) return `entry ${i} needs axis [x, y, z]`;
      if (e.angle !== 0 && a.every((c) => c === 0)) return `entry ${i} has a zero axis`;
    } else if ('euler' in e) {
      const a = e.euler;
      if (!Array.isArray(a) || a.length !== 3 || !a.every(isFiniteNumber)) return `entry ${i} needs euler [a1, a2, a3]`;
      if (typeof e.order !== 'string' || !EULER_ORDERS.includes(e.order)) return `entry ${i} has an unknown order`;
    } else {
      return `entry ${i} is neither {w,x,y,z}, {angle,axis} nor {euler,order}`;
    }
  }
  return null;
}

/** Why `value` is not acceptable for an attribute of this kind, or null when it is. */
export function attrProblem(type: AttrKind, value: string): string | null {
  const list = () => value.split(',').map((s) => s.trim());
  switch (type.kind) {
    case 'preset':
      return PRESET_NAMES.includes(value) ? null : `unknown preset "${value}"`;
    case 'presets': {
      const bad = list().filter((p) => !PRESET_NAMES.includes(p));
      return bad.length ? `unknown preset(s) ${bad.join(', ')}` : null;
    }
    case 'methods': {
      const bad = list().filter((m) => !(METHOD_NAMES as readonly string[]).includes(m));
      return bad.length ? `unknown method(s) ${bad.join(', ')}` : null;
    }
    case 'int': {
      const n = Number(value);
      return Number.isInteger(n) && n >= type.min && n <= type.max ? null : `needs an integer in [${type.min}, ${type.max}]`;
    }
    case 'number': {
      const n = Number(value);
      return value.trim() !== '' && Number.isFinite(n) && n >= type.min && n <= type.max
        ? null
        : `needs a number in [${type.min}, ${type.max}]`;
    }
    case 'enum':
      return type.values.includes(value) ? null : `must be one of ${type.values.join(', ')}`;
    case 'enums': {
      const bad = list().filter((v) => !type.values.includes(v));
      return bad.length ? `has unknown value(s) ${bad.join(', ')}` : null;
    }
    case 'vec3':
      return numbers(value, 3) ? null : 'needs three finite numbers x,y,z';
    case 'quat': {
      const q = numbers(value, 4);
      if (!q) return 'needs four finite numbers w,x,y,z';
      return q.every((c) => c === 0) ? 'is the zero quaternion' : null;
    }
    case 'keys':
      return keyProblem(value);
  }
}

/** Every problem with a directive naming widget `id` with these attributes; empty when it is valid. */
export function directiveProblems(id: string, attrs: Readonly<Record<string, string>>): string[] {
  const spec = WIDGETS[id];
  if (!spec) return [`unknown widget "${id}" (known: ${Object.keys(WIDGETS).join(', ')})`];
  const out: string[] = [];
  for (const [name, value] of Object.entries(attrs)) {
    const a = spec.attrs[name];
    if (!a) {
      out.push(`${id} has no attribute "${name}" (allowed: ${Object.keys(spec.attrs).join(', ')})`);
      continue;
    }
    const p = attrProblem(a.type, value);
    if (p) out.push(`${id} ${name}="${value}" ${p}`);
  }
  if ('keys' in attrs && 'preset' in attrs) out.push(`${id} names both keys and preset; give one`);
  return out;
}
