/**
 * The package's two entries (issue 14): the root export is the public API, and every other export of the
 * library's layers is a named internal on `quatlab/internals`. A new export of a layer fails this test
 * until it is put in one of the two lists (src/lib/index.ts, or INTERNAL below).
 */
import { describe, expect, it } from 'vitest';
import * as root from '../../src/lib/index.ts';
import * as internals from '../../src/lib/internals.ts';

/** Exports of internals.ts that the root export leaves out: solver internals, unchecked kernels, check helpers. */
const INTERNAL = [
  // Spring solver internals (report 6.3.7): the banded Cholesky, the tangent Newton system, the problem set-up.
  'TANGENT_BANDWIDTH', 'bandCholesky', 'bandCholeskySolve', 'bandMultiply', 'breakSymmetry', 'createBandMatrix', 'createFastSolver',
  'createPaperSolver', 'createSpringProblem', 'curvatureWeights', 'resampleCurve', 'retract', 'solveFast', 'springEnergy', 'springGradient',
  'tangentNewtonSystem',
  // Unchecked flat kernels and per-frame building blocks of the samplers.
  'deCasteljauFlat', 'forEachFrame', 'hermiteAngularVelocities', 'hermiteLog', 'hermitePoints', 'hermiteTangents', 'keysToEuler', 'linEulerQuat',
  'linMatDefect', 'linMatQuat', 'linMatRaw', 'matrixToQuatFlat', 'signNearChord', 'slerpArc', 'slerpArcAt', 'squadArcs', 'squadArcsAt', 'squadFlat',
  'apportion', 'validateFrameCount',
  // Numerical helpers.
  'canonicalSign', 'halfAngleUnit', 'leftInverse', 'nearestRotationQuat', 'sinc', 'topEigenvector', 'twoOverNormSq', 'vectorLength',
  // Input checks and parsing helpers.
  'checkList', 'checkMat3', 'checkNumber', 'checkQuat', 'checkQuatList', 'checkRotationQuat', 'checkTuple', 'checkVec3', 'describeValue',
  'readFiniteNumber', 'readNumbers',
  // Building blocks of the key-time samplers and the beyond-the-report splines (issue 15).
  'CUBIC_RANGE_WORK', 'alphaGrid', 'cubicSlerpRange', 'equallySpacedTimes', 'fitRotationSpline', 'hermiteKeyTangents', 'intervalOf',
  'kbControlPoints', 'kbControlQuaternions', 'knotGrid', 'matchKeyTimes', 'rotationSplineAt', 'rotationSplineDerivatives', 'rotationSplineRates',
  'sampleCurveAtKeyIndices', 'springFrameTimes',
  // The stepwise sampler under computeCurveInSteps (issue 13: the widgets sample heavy curves in slices).
  'createCurveSampler', 'timeTolerance', 'validateOmega', 'validateTcb',
];

describe('the root export and quatlab/internals', () => {
  it('every export of the layers is either public (root) or a listed internal, and internals re-exports the whole root', () => {
    const pub = new Set(Object.keys(root));
    const rest = Object.keys(internals).filter((k) => !pub.has(k)).sort();
    expect(rest).toEqual([...INTERNAL].sort());
    for (const k of pub) expect(internals, k).toHaveProperty(k);
  });

  it('the root export holds none of the solver internals the issue names, and the new interoperability calls', () => {
    for (const k of ['bandCholesky', 'retract', 'slerpArcAt', 'tangentNewtonSystem', 'createFastSolver']) expect(root).not.toHaveProperty(k);
    for (const k of ['toXYZW', 'fromXYZW', 'framesToXYZW', 'quatToMatrix4', 'fromUnitVectors', 'rotationTo', 'angleTo', 'angleBetween', 'rotateTowards',
      'rotateX', 'meanRotation', 'alignVectors', 'randomRotation', 'canonical', 'rotationPower', 'approxEqualRotation', 'InputError']) {
      expect(root, k).toHaveProperty(k);
    }
  });
});
