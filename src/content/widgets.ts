/**
 * The widgets the chapter pages may name, with the attributes each accepts: the one list the content
 * pipeline validates widget directives against (content refers to code only by widget id).
 *
 * `implemented` says whether the custom element exists in src/widgets (registered by its registry);
 * a pending widget still renders as an inert `<figure>` with its caption, and the content test lists
 * the pending ones so the gap stays visible.
 */
import { METHODS } from '../lib/methods.ts';
import { InputError } from '../lib/quat/errors.ts';
import { parseKeyFrameText, parseKeyFrameTextWithFields } from '../lib/quat/keyframes.ts';
import {
  decodeKeys,
  parseCk,
  parseDistribution,
  parseDropped,
  parseFrames,
  parseMethods,
  parsePresetName,
  parseSolver,
  parseAlpha,
} from '../widgets/url-state.ts';

/** The 12 Euler orders of DESIGN.md: lower case extrinsic, upper case intrinsic. */
export const EULER_ORDERS: readonly string[] = (() => {
  const base = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
  return [...base, ...base.map((o) => o.toUpperCase())];
})();

/** How an attribute's value is checked. Angles are radians, as everywhere in quatlab. */
export type AttrKind =
  /** Checked by the parser the element itself uses (src/widgets, src/lib), which throws on bad text. */
  | { kind: 'parse'; parse: (text: string) => unknown }
  | { kind: 'presets' }
  | { kind: 'int'; min: number; max: number }
  | { kind: 'number'; min: number; max: number }
  | { kind: 'enum'; values: readonly string[] }
  | { kind: 'enums'; values: readonly string[] }
  | { kind: 'vec3' }
  | { kind: 'quat' };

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
  /** A full control panel that needs more width than the text column: its figure spans the page. */
  readonly wide?: boolean;
  /**
   * WebGL contexts the element may hold at once (default 0: SVG only). The page script keeps the sum over
   * live figures under the browser's limit of about 16 by unmounting the farthest off-screen ones.
   */
  readonly contexts?: number;
}

/** Key-frame JSON (DESIGN.md) as the library reads it, or the widgets' compact `w,x,y,z;…` form. */
function parseKeysAttr(text: string): unknown {
  return /^\s*[[{]/.test(text) ? parseKeyFrameTextWithFields(text, 'keys') : decodeKeys(text);
}

/** Exactly four keys (the worked example follows keys 1 and 2 and needs their neighbours for Squad). */
function parseFourKeys(text: string): unknown {
  const k = parseKeyFrameText(text, 'keys');
  if (k.length !== 4) throw new InputError(`keys: give exactly 4 key frames, got ${k.length}`);
  return k;
}

const parsed = (parse: (text: string) => unknown): AttrKind => ({ kind: 'parse', parse });
const keys: AttrSpec = { type: parsed(parseKeysAttr), doc: 'key frames: key-frame JSON (DESIGN.md) or w,x,y,z;w,x,y,z;…' };
const preset: AttrSpec = { type: parsed(parsePresetName), doc: 'one of the shared presets' };
const methods: AttrSpec = { type: parsed((t) => parseMethods(t, METHODS)), doc: 'comma-separated interpolation methods' };
const frames: AttrSpec = { type: parsed(parseFrames), doc: 'total frames, keys included' };
/** The attributes every element of src/widgets reads (COMMON_ATTRIBUTES in src/widgets/base.ts). */
const curveAttrs: Record<string, AttrSpec> = {
  keys,
  preset,
  methods,
  frames,
  distribute: { type: parsed(parseDistribution), doc: 'frames per interval: by angle between keys, or uniform' },
  dropped: { type: parsed(parseDropped), doc: 'the quaternion coordinate the sphere view leaves out' },
  solver: { type: parsed(parseSolver), doc: 'Spring solver: fast or paper' },
  ck: { type: parsed(parseCk), doc: 'Spring key-frame weight c_k (report 6.3.7)' },
  alpha: { type: parsed(parseAlpha), doc: 'Catmull–Rom and Kochanek–Bartels knots without key times: 0 uniform, 0.5 centripetal, 1 chordal' },
};
const axis: AttrSpec = { type: { kind: 'vec3' }, doc: 'rotation axis x,y,z (need not be unit)' };
const angle: AttrSpec = { type: { kind: 'number', min: -10, max: 10 }, doc: 'rotation angle, radians' };
const eulerAngles: AttrSpec = { type: { kind: 'vec3' }, doc: 'three Euler angles, radians' };
const order: AttrSpec = { type: { kind: 'enum', values: EULER_ORDERS }, doc: 'Euler order' };

export const WIDGETS: Readonly<Record<string, WidgetSpec>> = {
  'quat-explorer': {
    implemented: true,
    doc: 'sphere, animated object and velocity graph of one or more methods over the same keys',
    attrs: curveAttrs,
    wide: true,
    // Sphere and object views, plus the sphere's small object view in ball mode.
    contexts: 3,
  },
  'quat-sphere': { implemented: true, doc: 'the curves on the unit sphere, keys draggable', attrs: curveAttrs, contexts: 2 },
  'quat-object': { implemented: true, doc: 'the letter R rotated along the curve, with playback', attrs: curveAttrs, contexts: 1 },
  'quat-velocity': { implemented: true, doc: 'the angular-velocity graph of report eq. 5.1', attrs: curveAttrs },
  'quat-energy': {
    implemented: true,
    doc: 'Spring energy per iteration, and the energy of each curve printed',
    attrs: curveAttrs,
  },
  'quat-euler-theorem': {
    implemented: true,
    doc: 'two orientations of an object and the single axis and angle that takes one to the other',
    attrs: { keys },
  },
  'quat-calculator': {
    implemented: true,
    doc: 'edit p and q; see pq, qp, conjugates, inverses and norms side by side',
    attrs: {
      p: { type: { kind: 'quat' }, doc: 'first operand w,x,y,z' },
      q: { type: { kind: 'quat' }, doc: 'second operand w,x,y,z' },
    },
  },
  'quat-rotate-vector': {
    implemented: true,
    doc: 'a vector r and its image q[0,r]q* for a draggable axis and angle',
    attrs: { axis, angle, vector: { type: { kind: 'vec3' }, doc: 'the vector r' } },
  },
  'quat-double-cover': {
    implemented: true,
    doc: 'q and -q on the sphere, rotating the object identically',
    attrs: { axis, angle },
  },
  'quat-power': {
    implemented: true,
    doc: 'log q in the tangent space, exp(t log q) = q^t walking the great circle as t varies',
    attrs: { axis, angle, t: { type: { kind: 'number', min: -3, max: 3 }, doc: 'exponent t' } },
  },
  'quat-gimbal': {
    implemented: true,
    doc: 'three nested rings driven by Euler angles; lock appears when the middle angle is ±π/2',
    attrs: { angles: eulerAngles, order },
  },
  'quat-euler-order': {
    implemented: true,
    doc: 'the same turns about x, y and z applied in two different orders, side by side',
    attrs: {
      angles: { type: { kind: 'vec3' }, doc: 'the angles about x, y and z, radians' },
      orders: { type: { kind: 'enums', values: EULER_ORDERS.filter((o) => new Set(o.toLowerCase()).size === 3) }, doc: 'two orders of three distinct axes to compare' },
    },
  },
  'quat-plane-curves': {
    implemented: true,
    doc: 'planar interpolation through points: polyline, Bézier with handles, C0/C1/C2, spline',
    attrs: {
      kind: {
        type: { kind: 'enum', values: ['polyline', 'bezier', 'continuity', 'spline'] },
        doc: 'which planar construction to show',
      },
    },
  },
  'quat-lerp-slerp': {
    implemented: true,
    doc: 'the planar construction of Lerp (equal chords) against Slerp (equal angles)',
    attrs: {
      angle: { type: { kind: 'number', min: 0, max: 3.2 }, doc: 'angle spanned, radians' },
      steps: { type: { kind: 'int', min: 2, max: 32 }, doc: 'number of steps' },
    },
  },
  'quat-curvature': {
    implemented: true,
    doc: 'a curve on the sphere with γ″ split into its tangential and normal parts (definition 20)',
    attrs: { keys, preset, methods },
  },
  'quat-spring-steps': {
    implemented: true,
    doc: 'Spring one-step and multi-step side by side, iterating live',
    attrs: { preset, keys, frames },
    wide: true,
  },
  'quat-key-weight': {
    implemented: true,
    doc: 'Spring on a sharp curve with and without key-frame weighting c_k',
    attrs: { preset, keys, frames, ck: { type: { kind: 'number', min: 1, max: 10 }, doc: 'weight c_k' } },
  },
  'quat-comparison-table': {
    implemented: true,
    doc: 'energy and smoothness figures of several methods over several presets, computed live',
    attrs: {
      presets: { type: { kind: 'presets' }, doc: 'comma-separated presets (rows)' },
      methods,
    },
    wide: true,
  },
  'quat-converter': {
    implemented: true,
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
    implemented: true,
    doc: 'a point v of R³ and the three columns of dexp_v drawn as tangent vectors at exp v',
    attrs: { v: { type: { kind: 'vec3' }, doc: 'the point v = log q' } },
  },
  'quat-bezier-ends': {
    implemented: true,
    doc: 'a spherical Bézier curve with its end derivatives against (n−1) times the end arcs',
    attrs: { keys },
  },
  'quat-hermite': {
    implemented: true,
    doc: 'a Hermite curve between two keys whose end angular velocities the reader sets',
    attrs: {
      keys,
      w0: { type: { kind: 'vec3' }, doc: 'angular velocity at the first key' },
      w1: { type: { kind: 'vec3' }, doc: 'angular velocity at the last key' },
    },
  },
  'quat-complex-plane': {
    implemented: true,
    doc: 'a unit complex number z = e^{iφ} turning a small figure of points of the plane: each p goes to z·p',
    attrs: {
      angle: { type: { kind: 'number', min: -10, max: 10 }, doc: 'the angle φ of z = e^{iφ}, radians' },
      second: { type: { kind: 'number', min: -10, max: 10 }, doc: 'the angle ψ of a second number w = e^{iψ}: shows that w·(z·p) = (wz)·p turns by φ + ψ' },
    },
  },
  'quat-sandwich': {
    implemented: true,
    doc: 'the plain product q p (a scalar part appears) against the sandwich q p q* (a vector, turned by twice the angle of q)',
    attrs: {
      axis,
      theta: { type: { kind: 'number', min: -3.2, max: 3.2 }, doc: 'the angle θ of q = [cos θ, sin θ n], radians; the sandwich turns by 2θ' },
      vector: { type: { kind: 'vec3' }, doc: 'the vector p' },
    },
  },
  'quat-long-way': {
    implemented: true,
    doc: 'three keys a small angle apart; flip the middle key q → −q and Slerp and Squad turn the long way round',
    attrs: {
      angle: { type: { kind: 'number', min: 0.05, max: 1.5 }, doc: 'the rotation angle between consecutive keys, radians (default 20°)' },
      flip: { type: { kind: 'enum', values: ['on', 'off'] }, doc: 'start with the middle key negated (q → −q)' },
      align: { type: { kind: 'enum', values: ['on', 'off'] }, doc: 'the library’s alignment of the keys into one hemisphere (default off)' },
    },
  },
  'quat-worked-example': {
    implemented: true,
    doc: 'four keys followed with real numbers: log/exp, Slerp both ways, Squad’s control points in the tangent space, Spring step by step',
    attrs: {
      keys: { type: parsed(parseFourKeys), doc: 'exactly four key frames (key-frame JSON); the pair followed is keys 1 and 2' },
      h: { type: { kind: 'number', min: 0, max: 1 }, doc: 'the interpolation parameter h between keys 1 and 2' },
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

/** Why `value` is not acceptable for an attribute of this kind, or null when it is. */
export function attrProblem(type: AttrKind, value: string): string | null {
  const list = () => value.split(',').map((s) => s.trim());
  switch (type.kind) {
    case 'parse':
      try {
        type.parse(value);
        return null;
      } catch (e) {
        return `is rejected: ${(e as Error).message}`;
      }
    case 'presets': {
      for (const p of list()) {
        try {
          parsePresetName(p);
        } catch (e) {
          return `is rejected: ${(e as Error).message}`;
        }
      }
      return null;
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
