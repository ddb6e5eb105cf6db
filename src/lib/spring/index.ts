/** The Spring layer (report 6.3.7): the energy and its gradient, the `paper` and `fast` solvers as step functions. */
export { createSpringProblem, curvatureWeights, type SpringEnergyOptions, type SpringProblem } from './problem.ts';
export { springEnergy, springGradient } from './energy.ts';
export { bandCholesky, bandCholeskySolve, bandMultiply, createBandMatrix, type BandMatrix } from './banded.ts';
export { retract, TANGENT_BANDWIDTH, tangentNewtonSystem } from './tangent.ts';
export { breakSymmetry, springFrameTimes, type SolverState, type SolverStatus, type SpringSolver, type SpringSolverOptions } from './solver.ts';
export { resampleCurve } from './resample.ts';
export { createPaperSolver, reportSchedule, type PaperOptions, type PaperState, type ScheduleStage } from './paper.ts';
export { createFastSolver, solveFast, type FastOptions } from './fast.ts';
export { createSpringSolver, SPRING_SOLVER_NAMES, type SpringOptions, type SpringSolverName } from './create.ts';
