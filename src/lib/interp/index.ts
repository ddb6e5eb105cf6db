/** The interpolation layer: every method of report chapter 6 and the second seed, frame distribution, the Curve type. */
export * from './curve.ts';
export * from './align.ts';
export * from './distribute.ts';
export * from './keys.ts';
export * from './slerp.ts';
export * from './lerp.ts';
export * from './squad.ts';
export * from './bezier.ts';
export * from './sample.ts';
export * from './lineuler.ts';
export * from './linmat.ts';
export * from './hermite.ts';
export * from './kochanek-bartels.ts';
export * from './rotation-spline.ts';
