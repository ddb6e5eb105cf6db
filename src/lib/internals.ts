/**
 * Everything the library's layers export, the public API and the building blocks under it: solver
 * internals (banded Cholesky, the tangent Newton system, retraction), flat kernels without checks
 * (`slerpArcAt`, `squadFlat`, `matrixToQuatFlat`, …) and parsing helpers. The package's `quatlab/internals`
 * entry, for tests, benchmarks and the curious; unlike `quatlab` it makes no promise of stability.
 */
export * from './quat/index.ts';
export { sinc, vectorLength } from './quat/explog.ts';
export { twoOverNormSq } from './quat/rotation.ts';
export { matrixToQuatFlat, nearestRotationQuat, topEigenvector } from './quat/matrix.ts';
export { leftInverse } from './quat/calculus.ts';
export { readFiniteNumber, readNumbers } from './quat/keyframes.ts';
export { canonicalSign } from './quat/canonical.ts';
export { halfAngleUnit } from './quat/geometry.ts';
export { checkList, checkMat3, checkNumber, checkQuat, checkQuatList, checkRotationQuat, checkTuple, checkVec3, describeValue } from './quat/check.ts';
export * from './presets/index.ts';
export * from './interp/index.ts';
export * from './analysis/index.ts';
export * from './spring/index.ts';
export * from './methods.ts';
