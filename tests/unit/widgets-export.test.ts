/** The explorer's curve exports: CSV rows and JSON shape, keys marked, non-finite numbers refused. */
import { describe, expect, it } from 'vitest';
import { curvesToCsv, curvesToJson, type ExportCurve } from '../../src/widgets/export.ts';

const c: ExportCurve = {
  method: 'slerp',
  curve: { frames: new Float64Array([1, 0, 0, 0, Math.SQRT1_2, Math.SQRT1_2, 0, 0, 0, 1, 0, 0]), keyIndices: new Int32Array([0, 2]) },
  energy: 0.25,
  iterations: 0,
  ms: 0.12345,
};

describe('curve exports', () => {
  it('curvesToCsv writes a header and one row per frame, with the key index at key frames only', () => {
    const lines = curvesToCsv([c]).trimEnd().split('\n');
    expect(lines).toEqual(['method,frame,w,x,y,z,key', 'slerp,0,1,0,0,0,0', `slerp,1,${Math.SQRT1_2},${Math.SQRT1_2},0,0,`, 'slerp,2,0,1,0,0,1']);
  });

  it('curvesToJson gives the CLI shape per curve and rounds ms to microseconds', () => {
    const j = JSON.parse(curvesToJson([c]));
    expect(j.curves[0].frames).toEqual([
      [1, 0, 0, 0],
      [Math.SQRT1_2, Math.SQRT1_2, 0, 0],
      [0, 1, 0, 0],
    ]);
    expect(j.curves[0].keyIndices).toEqual([0, 2]);
    expect(j.curves[0].ms).toBe(0.123);
    expect(j.curves[0].energy).toBe(0.25);
  });

  it('both exports refuse a NaN frame instead of writing it', () => {
    const bad = { ...c, curve: { ...c.curve, frames: new Float64Array([1, 0, 0, 0, NaN, 0, 0, 0]) } };
    expect(() => curvesToCsv([bad])).toThrow(/slerp frame 1 is not a finite number/);
    expect(() => curvesToJson([bad])).toThrow(/slerp frame 1/);
  });
});
