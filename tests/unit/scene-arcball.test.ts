/** The arcball of src/scene/arcball.ts: the lift onto the ball and the rotation between lifted points. */
import { describe, expect, it } from 'vitest';
import { mul, rotationDistance } from '../../src/lib/quat/algebra.ts';
import { fromAxisAngle, rotate, toAxisAngle } from '../../src/lib/quat/rotation.ts';
import type { Vec3 } from '../../src/lib/quat/types.ts';
import { arcballDrag, arcballPoint, arcRotation, clientToArcball, viewToWorld } from '../../src/scene/arcball.ts';
import { mulberry32 as rng } from '../../src/lib/spring/solver.ts';

const TOL = 1e-12;


function dist3(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

const rect = { left: 100, top: 50, width: 400, height: 300 };

describe('arcballPoint', () => {
  it('arcballPoint lifts the centre to the pole facing the viewer and the outside onto the rim', () => {
    expect(arcballPoint(0, 0)).toEqual([0, 0, 1]);
    expect(arcballPoint(3, 4)).toEqual([0.6, 0.8, 0]);
  });

  it('arcballPoint always gives a unit vector on the front hemisphere', () => {
    const r = rng(7);
    for (let n = 0; n < 200; n++) {
      const p = arcballPoint(4 * r() - 2, 4 * r() - 2);
      expect(Math.abs(Math.hypot(...p) - 1)).toBeLessThan(TOL);
      expect(p[2]).toBeGreaterThanOrEqual(0);
    }
  });
});

describe('clientToArcball', () => {
  it('clientToArcball centres on the rectangle, points y up and measures in ball radii', () => {
    // Centre (300, 200); radius 0.9 · 150 = 135.
    expect(clientToArcball(300, 200, rect)).toEqual([0, 0]);
    const [x, y] = clientToArcball(300 + 135, 200 - 135, rect);
    expect(x).toBeCloseTo(1, 14);
    expect(y).toBeCloseTo(1, 14);
  });

  it('clientToArcball rejects a rectangle without area', () => {
    expect(() => clientToArcball(0, 0, { left: 0, top: 0, width: 0, height: 10 })).toThrow(/no area/);
  });
});

describe('arcRotation', () => {
  it('a drag from the centre to the rim turns by 90° about the axis perpendicular to the drag', () => {
    const q = arcRotation(arcballPoint(0, 0), arcballPoint(1, 0));
    const { axis, angle } = toAxisAngle(q);
    expect(angle).toBeCloseTo(Math.PI / 2, 12);
    // Dragging right turns the front of the ball to the right: about +y (z × x = y).
    expect(dist3(axis, [0, 1, 0])).toBeLessThan(TOL);
  });

  it('arcRotation carries the first point onto the second (the grabbed point follows the pointer)', () => {
    const r = rng(42);
    for (let n = 0; n < 200; n++) {
      const p0 = arcballPoint(2.4 * r() - 1.2, 2.4 * r() - 1.2);
      const p1 = arcballPoint(2.4 * r() - 1.2, 2.4 * r() - 1.2);
      const q = arcRotation(p0, p1);
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(TOL);
      expect(dist3(rotate(q, p0), p1)).toBeLessThan(1e-12);
      // Its angle is the arc between the points, half of Shoemake's original doubled rotation.
      const arc = Math.acos(Math.max(-1, Math.min(1, p0[0] * p1[0] + p0[1] * p1[1] + p0[2] * p1[2])));
      expect(Math.abs(toAxisAngle(q).angle - arc)).toBeLessThan(1e-7);
    }
  });

  it('arcRotation makes a half turn between opposite rim points', () => {
    const q = arcRotation([1, 0, 0], [-1, 0, 0]);
    expect(dist3(rotate(q, [1, 0, 0]), [-1, 0, 0])).toBeLessThan(TOL);
    expect(toAxisAngle(q).angle).toBeCloseTo(Math.PI, 12);
  });

  it('many small drags along one line through the centre add up to the single drag (same rotation, sign-insensitive)', () => {
    const from: [number, number] = [300 - 60, 200 + 20];
    const to: [number, number] = [300 + 90, 200 - 30];
    const whole = arcballDrag(from, to, rect);
    let acc = fromAxisAngle([1, 0, 0], 0);
    let last = from;
    for (let k = 1; k <= 25; k++) {
      const t = k / 25;
      const next: [number, number] = [from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1])];
      acc = mul(arcballDrag(last, next, rect), acc);
      last = next;
    }
    expect(rotationDistance(acc, whole)).toBeLessThan(1e-12);
  });
});

describe('viewToWorld', () => {
  it('viewToWorld turns a rotation about the view x axis into one about the camera\'s x axis in the world', () => {
    // A camera turned 90° about world y: its x axis (right) points along world −z.
    const camera = fromAxisAngle([0, 1, 0], Math.PI / 2);
    const w = viewToWorld(fromAxisAngle([1, 0, 0], 0.7), camera);
    const { axis, angle } = toAxisAngle(w);
    expect(angle).toBeCloseTo(0.7, 12);
    expect(dist3(axis, [0, 0, -1])).toBeLessThan(TOL);
  });
});
