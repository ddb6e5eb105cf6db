/** Screen-space picking of src/scene/pick.ts. */
import { describe, expect, it } from 'vitest';
import { nearestScreenPoint } from '../../src/scene/pick.ts';

describe('nearestScreenPoint', () => {
  const handles = [
    { x: 100, y: 100, front: true },
    { x: 110, y: 100, front: true },
    { x: 104, y: 100, front: false },
    { x: NaN, y: NaN, front: true },
  ];

  it('nearestScreenPoint takes the nearest handle in front within the radius', () => {
    expect(nearestScreenPoint(handles, 107, 100, 18)).toBe(1);
    expect(nearestScreenPoint(handles, 101, 101, 18)).toBe(0);
  });

  it('nearestScreenPoint prefers a handle in front to a nearer one behind the sphere', () => {
    expect(nearestScreenPoint(handles, 104, 100, 18)).toBe(0);
  });

  it('nearestScreenPoint falls back to a handle behind when none in front is within reach', () => {
    expect(nearestScreenPoint([{ x: 0, y: 0, front: true }, { x: 50, y: 0, front: false }], 45, 0, 10)).toBe(1);
  });

  it('nearestScreenPoint returns −1 beyond the radius and skips handles without a position', () => {
    expect(nearestScreenPoint(handles, 100, 130, 18)).toBe(-1);
    expect(nearestScreenPoint([{ x: NaN, y: 0, front: true }], 0, 0, 1e9)).toBe(-1);
  });
});
