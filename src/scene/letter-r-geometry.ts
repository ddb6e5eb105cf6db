/** The report's letter "R" extruded for the 3-D views (the outline is letter-r.ts, free of three.js). */
import { BufferAttribute, Color, ExtrudeGeometry, Path, Shape, Vector2, Vector3 } from 'three';
import type { BufferGeometry } from 'three';
import { DEFAULT_LETTER_COLORS, letterROutline, type LetterColors } from './letter-r.ts';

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
