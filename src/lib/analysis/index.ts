/** The analysis layer: velocity (report eq. 5.1), angular speed, curvature and energy (eqs. 6.23–6.26), unit-norm deviation, C¹ checks, arc length. */
export * from './velocity.ts';
export * from './speed.ts';
export * from './curvature.ts';
export * from './norm.ts';
export * from './continuity.ts';
