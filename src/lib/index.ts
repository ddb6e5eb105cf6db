/** quatlab's library: the only public surface (the npm package's export). */
export * from './quat/index.ts';
export * from './presets/index.ts';
export * from './interp/index.ts';
export * from './analysis/index.ts';
export * from './spring/index.ts';
export * from './methods.ts';
