/** The three.js views layer: what widgets import to draw the sphere, the ball and the letter R. */
export { createRenderHost, type RenderHost, type RenderHostHooks, type RenderHostOptions } from './renderer.ts';
export { hasWebGL, isSoftwareWebGL } from './webgl.ts';
export { toThree, fromThree, project, projectFrames, liftFromSphere, keptCoords, findHyperplane, COORDS, type Coord, type Hyperplane } from './convert.ts';
export { createSphereView, type SphereData, type SphereView } from './sphere.ts';
export { createBallView, type BallData, type BallView } from './ball.ts';
export { createObjectView, type ObjectData, type ObjectView, type ObjectViewOptions, type ObjectArcball } from './object.ts';
export { DEFAULT_CAMERA, type CameraState, type CurveData, type PlotView, type PlotViewOptions } from './plot.ts';
export { arcballPoint, arcRotation, arcballDrag, clientToArcball, viewToWorld, type ClientRect } from './arcball.ts';
export { letterROutline, DEFAULT_LETTER_COLORS, type LetterColors } from './letter-r.ts';
export { createLetterRGeometry } from './letter-r-geometry.ts';
