/**
 * The report's object: an extruded capital letter "R", drawn from its own outline (no font file), with
 * front, back and side faces in distinct colours so that every orientation reads at a glance.
 */
// No three.js here (the chapter figures draw this outline in SVG before three.js is loaded): the
// extruded geometry is in letter-r-geometry.ts.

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
