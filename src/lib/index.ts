/**
 * quatlab's library: the public API, the npm package's root export (the package name itself).
 * Solver internals and unchecked kernels are in `./internals.ts` (`quatlab/internals`);
 * tests/unit/public-api.test.ts holds every export of a layer to one of the two lists.
 */
export * from './quat/index.ts';
export * from './presets/index.ts';
export {
  alignHemispheres, bezierControlPoints, curveFromQuats, curveToQuats, deCasteljau, distributeFrames, DISTRIBUTIONS, frameAt, frameCount,
  HERMITE_VARIANTS, INTERP_METHODS, intervalAngle, isInterpMethod, lerp, linEuler, MAX_FRAMES, nlerp, prepareKeys, sampleCurve, sampleLinMat,
  slerp, slerpFlat, SLERP_FORMS, slerpPow64, slerpPow65, slerpPow66, slerpPow67, squad, squadControlPoints, SQUAD_ENDS, squadInnerPoint,
  validateKeys, sampleCurveTimed, sampleCurveInto, createInterpCurve,
  type Curve, type Tcb, type TimedCurve, type TimedCurveSample, type Distribution, type HermiteVariant, type InterpMethod, type LinMatSample, type SampleOptions, type SquadEnds,
} from './interp/index.ts';
export * from './analysis/index.ts';
export {
  createSpringSolver, MAX_FAST_ITERATIONS, MAX_FAST_WORK, MAX_PAPER_WORK, MAX_SPRING_FRAMES, MAX_SPRING_WEIGHT, reportSchedule, SPRING_SOLVER_NAMES,
  type FastOptions, type PaperOptions, type ScheduleStage, type SolverState, type SolverStatus, type SpringEnergyOptions, type SpringOptions,
  type SpringSolver, type SpringSolverName, type SpringSolverOptions,
} from './spring/index.ts';
export * from './methods.ts';
