/** The math layer: quaternion algebra, exp/log/pow, rotations, conversions and calculus (report ch. 3, app. B). */
export * from './types.ts';
export * from './algebra.ts';
export * from './explog.ts';
export * from './rotation.ts';
export * from './matrix.ts';
export * from './euler.ts';
export * from './keyframes.ts';
export * from './errors.ts';
export * from './calculus.ts';
export * from './batch.ts';
