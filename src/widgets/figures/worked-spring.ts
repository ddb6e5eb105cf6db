/**
 * The worked example's Spring run, apart from the other figures' numbers (numbers.ts) so that a figure
 * that only needs vectors or Slerp does not download the Spring solver.
 */
import { createPaperSolver } from '../../lib/spring/paper.ts';
import type { Quat } from '../../lib/quat/types.ts';

/** Frames of the worked example's Spring run (keys included): few, so each iteration shows in the numbers. */
export const WORKED_FRAMES = 31;
/** Iteration cap of that run. */
export const WORKED_MAX_ITERATIONS = 5000;

/**
 * The worked example's Spring run: the report's gradient descent (6.3.7, the `paper` solver) on
 * {@link WORKED_FRAMES} frames in one stage (no multi-step schedule), from the Slerp curve, each `step(1)`
 * one iteration q ← q − e∇F.
 */
export function workedSpringSolver(keys: readonly Quat[]) {
  return createPaperSolver(keys, WORKED_FRAMES, { schedule: [{ frames: WORKED_FRAMES, iterations: WORKED_MAX_ITERATIONS }] });
}
