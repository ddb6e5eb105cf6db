/** The letter R of src/scene/letter-r.ts: a simple, asymmetric outline with its hole, and its coloured extrusion. */
import { describe, expect, it } from 'vitest';
import { Color } from 'three';
import { createLetterRGeometry } from '../../src/scene/letter-r-geometry.ts';
import { DEFAULT_LETTER_COLORS, letterROutline, type Point2 } from '../../src/scene/letter-r.ts';

/** Signed area (shoelace) and area centroid of a closed polygon. */
function areaCentroid(poly: readonly Point2[]): { area: number; cx: number; cy: number } {
  let a = 0;
  let cx = 0;
  let cy = 0;
  for (let i = 0; i < poly.length; i++) {
    const [x0, y0] = poly[i];
    const [x1, y1] = poly[(i + 1) % poly.length];
    const c = x0 * y1 - x1 * y0;
    a += c;
    cx += (x0 + x1) * c;
    cy += (y0 + y1) * c;
  }
  return { area: a / 2, cx: cx / (3 * a), cy: cy / (3 * a) };
}

function segmentsCross(a: Point2, b: Point2, c: Point2, d: Point2): boolean {
  const o = (p: Point2, q: Point2, r: Point2) => Math.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
  return o(a, b, c) * o(a, b, d) < 0 && o(c, d, a) * o(c, d, b) < 0;
}

function inside(p: Point2, poly: readonly Point2[]): boolean {
  let odd = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i];
    const [xj, yj] = poly[j];
    if (yi > p[1] !== yj > p[1] && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) odd = !odd;
  }
  return odd;
}

function edges(poly: readonly Point2[]): [Point2, Point2][] {
  return poly.map((p, i) => [p, poly[(i + 1) % poly.length]]);
}

describe('letterROutline', () => {
  const { outer, hole } = letterROutline(2);

  it('letterROutline is `height` tall and centred on its bounding box', () => {
    const ys = outer.map((p) => p[1]);
    const xs = outer.map((p) => p[0]);
    expect(Math.max(...ys) - Math.min(...ys)).toBeCloseTo(2, 12);
    expect(Math.max(...ys) + Math.min(...ys)).toBeCloseTo(0, 12);
    expect(Math.max(...xs) + Math.min(...xs)).toBeCloseTo(0, 12);
  });

  it('letterROutline has no self-crossing edge, and the hole lies inside the outer contour without touching it', () => {
    const all = [...edges(outer), ...edges(hole)];
    for (let i = 0; i < all.length; i++) {
      for (let j = i + 1; j < all.length; j++) {
        expect(segmentsCross(all[i][0], all[i][1], all[j][0], all[j][1]), `edges ${i} and ${j}`).toBe(false);
      }
    }
    for (const p of hole) expect(inside(p, outer)).toBe(true);
  });

  it('letterROutline has no mirror or point symmetry: its ink centroid is off the bounding-box centre in x and y', () => {
    const o = areaCentroid(outer);
    const h = areaCentroid(hole);
    const ink = Math.abs(o.area) - Math.abs(h.area);
    expect(ink).toBeGreaterThan(0.3 * Math.abs(o.area));
    const cx = (Math.abs(o.area) * o.cx - Math.abs(h.area) * h.cx) / ink;
    const cy = (Math.abs(o.area) * o.cy - Math.abs(h.area) * h.cy) / ink;
    // The stem pulls the ink left; the bowl's mass sits a little above the middle.
    expect(cx).toBeLessThan(-0.05);
    expect(Math.abs(cy)).toBeGreaterThan(0.02);
  });
});

describe('createLetterRGeometry', () => {
  const depth = 0.4;
  const g = createLetterRGeometry({ depth });
  const pos = g.getAttribute('position');
  const col = g.getAttribute('color');
  const front = new Color(DEFAULT_LETTER_COLORS.front);
  const back = new Color(DEFAULT_LETTER_COLORS.back);
  const side = new Color(DEFAULT_LETTER_COLORS.side);

  it('createLetterRGeometry is `depth` thick about z = 0', () => {
    g.computeBoundingBox();
    expect(g.boundingBox!.max.z).toBeCloseTo(depth / 2, 6);
    expect(g.boundingBox!.min.z).toBeCloseTo(-depth / 2, 6);
  });

  /** Colours are stored as float32: compare within 1e-6 per channel. */
  const same = (a: Color, b: Color) => Math.max(Math.abs(a.r - b.r), Math.abs(a.g - b.g), Math.abs(a.b - b.b)) < 1e-6;

  it('createLetterRGeometry colours the face at +z front, the face at −z back, and all else side', () => {
    const counts = { front: 0, back: 0, side: 0 };
    for (let t = 0; t < pos.count; t += 3) {
      const c = new Color(col.getX(t), col.getY(t), col.getZ(t));
      const zs = [pos.getZ(t), pos.getZ(t + 1), pos.getZ(t + 2)];
      if (same(c, front)) {
        counts.front++;
        for (const z of zs) expect(z).toBeCloseTo(depth / 2, 5);
      } else if (same(c, back)) {
        counts.back++;
        for (const z of zs) expect(z).toBeCloseTo(-depth / 2, 5);
      } else {
        expect(same(c, side)).toBe(true);
        counts.side++;
      }
    }
    expect(counts.front).toBeGreaterThan(10);
    expect(counts.back).toBe(counts.front);
    expect(counts.side).toBeGreaterThan(counts.front);
  });
});
