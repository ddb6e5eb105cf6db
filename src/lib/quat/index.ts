/**
 * The math layer's public surface: quaternion algebra, exp/log/pow, rotations, conversions, calculus
 * (report ch. 3, app. B), and the interoperability helpers. Kernels and helpers without checks are
 * exported from `../internals.ts` (the package's `quatlab/internals`) instead.
 */
export { EPSILON, type Mat3, type Quat, type Vec3 } from './types.ts';
export {
  add, approxEqual, conj, dot, identity, IDENTITY, inverse, isFiniteQuat, maxAbsDiff, mul, negate, norm, normalize, normSq, quat,
  rotationDistance, sameRotation, scale, sub,
} from './algebra.ts';
export { canonical } from './canonical.ts';
export { exp, log, pow, rotationPower } from './explog.ts';
export { compose, fromAxisAngle, fromRotationVector, rotate, toAxisAngle, toRotationVector, type AxisAngle } from './rotation.ts';
export {
  checkRotation, determinant, elementaryRotation, matMul, matrixToQuat, matVec, nearestRotation, quatToMatrix, rotationError, transpose,
} from './matrix.ts';
export {
  EULER_ORDERS, eulerToMatrix, eulerToQuat, eulerToQuatBatch, GIMBAL_LOCK_EPS, isEulerOrder, matrixToEuler, quatToEuler, quatToEulerBatch, type EulerOrder, type EulerSequence,
} from './euler.ts';
export {
  keyFramesToJson, parseAxisAngleEntry, parseEulerAngles, parseJsonText, parseKeyFrame, parseKeyFrames, parseKeyFrameText, parseQuatEntry,
  parseKeyFramesWithFields, parseKeyFrameTextWithFields, readEulerOrder, type KeyFramesWithFields,
} from './keyframes.ts';
export { InputError } from './errors.ts';
export {
  angularVelocity, angularVelocityToTangent, applyDexp, dexp, quatDerivative, tangentToAngularVelocity, type AngularVelocityFrame, type LogTangent,
} from './calculus.ts';
export { expBatch, logBatch, matrixToQuatBatch, mulBatch, rotateBatch } from './batch.ts';
export {
  alignVectors, angleBetween, angleTo, approxEqualRotation, fromUnitVectors, meanRotation, rotateTowards, rotateX, rotateY, rotateZ, rotationTo,
  type AlignResult,
} from './geometry.ts';
export { mulberry32, randomRotation, randomRotations } from './random.ts';
export {
  framesFromXYZW, framesToXYZW, fromThreeEuler, fromXYZW, matrixFromColumnMajor, matrixToColumnMajor, quatToMatrix3ColumnMajor, quatToMatrix4,
  toThreeEuler, toXYZW, type ThreeEuler, type ThreeEulerOrder,
} from './interop.ts';
