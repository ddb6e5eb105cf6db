/**
 * The report's object: an extruded capital letter "R", drawn from its own outline (no font file), with
 * front, back and side faces in distinct colours so that every orientation reads at a glance.
 */
import { BufferAttribute, Color, ExtrudeGeometry, Path, Shape, Vector2, Vector3 } from 'three';
import type { BufferGeometry } from 'three';

/** A 2-D point of the outline. */
export type Point2 = [number, number];

/** The letter's outline: the outer contour and the bowl's hole, both closed (last point ≠ first). */
export interface LetterOutline {
  readonly outer: readonly Point2[];
  readonly hole: readonly Point2[];
}

function arc(out: Point2[], cx: number, cy: number, r: number, a0: number, a1: number, steps: number): void {
  for (let i = 0; i <= steps; i++) {
    const a = a0 + ((a1 - a0) * i) / steps;
    out.push([cx + r * Math.cos(a), cy + r * Math.sin(a)]);
  }
}

/**
 * The outline of a sans-serif capital R, `height` tall, centred on its bounding box. Design grid (height
 * 1, x right, y up): a stem 0.2 wide, a bowl whose outer edge is a half circle of radius 0.28 about
 * (0.45, 0.72) and whose counter is a half circle of radius 0.12, and a diagonal leg from the bowl's
 * lower right down to the baseline at x 0.56–0.8. The letter has no symmetry, so every rotation but the
 * identity changes how it looks. `arcSteps` points per half circle.
 */
export function letterROutline(height = 2, arcSteps = 24): LetterOutline {
  const outer: Point2[] = [
    [0, 0],
    [0.2, 0],
    [0.2, 0.44],
    [0.34, 0.44],
    [0.56, 0],
    [0.8, 0],
  ];
  // The leg's outer edge meets the bowl's outer arc at −60°; the arc then runs up to the top.
  arc(outer, 0.45, 0.72, 0.28, -Math.PI / 3, Math.PI / 2, arcSteps);
  outer.push([0, 1]);
  const hole: Point2[] = [[0.2, 0.6]];
  arc(hole, 0.45, 0.72, 0.12, -Math.PI / 2, Math.PI / 2, arcSteps);
  hole.push([0.2, 0.84]);

  const xs = outer.map((p) => p[0]);
  const cx = (Math.min(...xs) + Math.max(...xs)) / 2;
  const cy = 0.5;
  const place = (p: Point2): Point2 => [(p[0] - cx) * height, (p[1] - cy) * height];
  return { outer: outer.map(place), hole: hole.map(place) };
}

/** Colours of the letter's faces (CSS colour strings). */
export interface LetterColors {
  /** The face seen at the identity rotation (normal +z). */
  readonly front: string;
  /** The opposite face (normal −z). */
  readonly back: string;
  /** The extruded sides and the bevel. */
  readonly side: string;
}

export const DEFAULT_LETTER_COLORS: LetterColors = { front: '#e8743b', back: '#3b6fb6', side: '#f3ead8' };

/** Options of {@link createLetterRGeometry}. */
export interface LetterGeometryOptions {
  /** Height of the letter in world units (default 2). */
  readonly height?: number;
  /** Thickness of the extrusion, bevel included (default 0.4). */
  readonly depth?: number;
  readonly colors?: LetterColors;
}

/**
 * The extruded R as a non-indexed BufferGeometry centred at the origin (the rotation's pivot), the
 * front face towards +z, with a `color` attribute: each triangle takes the front, back or side colour
 * from the direction of its face normal.
 */
export function createLetterRGeometry(opts: LetterGeometryOptions = {}): BufferGeometry {
  const height = opts.height ?? 2;
  const depth = opts.depth ?? 0.4;
  const colors = opts.colors ?? DEFAULT_LETTER_COLORS;
  const outline = letterROutline(height);
  const shape = new Shape(outline.outer.map(([x, y]) => new Vector2(x, y)));
  shape.holes.push(new Path(outline.hole.map(([x, y]) => new Vector2(x, y))));

  const bevel = Math.min(0.04 * height, depth / 4);
  const geometry = new ExtrudeGeometry(shape, {
    depth: depth - 2 * bevel,
    bevelEnabled: true,
    bevelThickness: bevel,
    bevelSize: bevel * 0.8,
    bevelSegments: 2,
    curveSegments: 1,
    steps: 1,
  });
  geometry.translate(0, 0, -(depth - 2 * bevel) / 2);

  const pos = geometry.getAttribute('position');
  const col = new Float32Array(pos.count * 3);
  const front = new Color(colors.front);
  const back = new Color(colors.back);
  const side = new Color(colors.side);
  const a = new Vector3();
  const b = new Vector3();
  const c = new Vector3();
  for (let t = 0; t < pos.count; t += 3) {
    a.fromBufferAttribute(pos, t);
    b.fromBufferAttribute(pos, t + 1);
    c.fromBufferAttribute(pos, t + 2);
    const nz = b.sub(a).cross(c.sub(a)).normalize().z;
    const color = nz > 0.9 ? front : nz < -0.9 ? back : side;
    for (let k = 0; k < 3; k++) color.toArray(col, 3 * (t + k));
  }
  geometry.setAttribute('color', new BufferAttribute(col, 3));
  geometry.computeBoundingSphere();
  return geometry;
}
