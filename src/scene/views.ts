/**
 * The three.js views, as one module the widgets load on demand (`import('../scene/views.ts')`): the
 * page becomes interactive (controls, charts, numbers) before three.js has been fetched and compiled.
 */
export { createBallView } from './ball.ts';
export { createObjectView } from './object.ts';
export { createSphereView } from './sphere.ts';
