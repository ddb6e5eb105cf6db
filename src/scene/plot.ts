/**
 * The common core of the two curve views (the key-frame sphere and the rotation-vector ball): a camera
 * with orbit controls, key frames as spheres, each curve as a thin line with a dot per frame, a
 * playback cursor, picking and screen positions. The two views differ only in where a quaternion is
 * placed, the backdrop, and what counts as "inside"; they pass those in.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  Group,
  HemisphereLight,
  IcosahedronGeometry,
  InstancedMesh,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshPhongMaterial,
  PerspectiveCamera,
  Points,
  PointsMaterial,
  Ray,
  Scene,
  Sphere,
  TOUCH,
  Vector3,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { Quat } from '../lib/quat/types.ts';
import { compileInChunks, createRenderHost, warmTextures, type RenderHostOptions } from './renderer.ts';
import { disposeObject, makeBallSprite, parseColor, releaseGpu } from './parts.ts';
import { beadLineSegments } from './bead-line.ts';
import { nearestScreenPoint } from './pick.ts';

/** One curve to draw: a method's frames (flat wxyz, 4N numbers) and where its keys sit. */
export interface CurveData {
  /** The method's name (for the caller; not drawn). */
  readonly name: string;
  /** CSS colour of the line and dots. */
  readonly color: string;
  /** Not changed in place once drawn: a new curve is a new array (a layer showing this array is not refilled). */
  readonly frames: Float64Array;
  readonly keyIndices: Int32Array;
}

/** Camera position about the view's centre: angles in radians, distance in units of the view's radius. */
export interface CameraState {
  /** Angle about the vertical axis, 0 looking from +z (world), positive turning towards +x. */
  readonly azimuth: number;
  /** Angle above the horizontal plane, in (−π/2, π/2). */
  readonly elevation: number;
  /** Distance from the centre in units of the view's radius (1 for the sphere, π for the ball). */
  readonly distance: number;
}

/** Options shared by the sphere and ball views. */
export interface PlotViewOptions extends RenderHostOptions {
  /** Initial camera (default: a three-quarter view from the front, slightly above). */
  readonly camera?: CameraState;
  /** Called after the person orbits or zooms (for keeping the camera in the URL). */
  readonly onCameraChange?: (camera: CameraState) => void;
  /**
   * An element laid exactly over the canvas (same box). When given, the playback cursor of each curve
   * is an HTML dot in it, moved by a CSS transform: following playback then costs no WebGL frame at
   * all (with software WebGL a frame of the sphere costs tens of milliseconds). A cursor behind the
   * view's centre is drawn fainter.
   */
  readonly cursorOverlay?: HTMLElement;
}

/** What a view adds to the core. */
export interface PlotConfig {
  /** The view's radius in scene units: the dots, keys, camera and labels scale with it. */
  readonly radius: number;
  /** Rotation from the view's own coordinates to three.js world coordinates (y up). */
  readonly basis: Matrix4;
  /**
   * Writes the position of the quaternion at `frames[4i..4i+3]` into `out[3j..3j+2]`, in the view's
   * own coordinates.
   */
  place(frames: ArrayLike<number>, i: number, out: Float32Array, j: number): void;
  /** Whether the line between two consecutive placed points should be broken (a jump of the chart). */
  breakBetween?(p: Float32Array, i: number, j: number): boolean;
  /** For "inside" points: the point on the surface above `p[3i..]`, written to out, or false. */
  surfaceAbove?(p: Float32Array, i: number, out: Vector3): boolean;
}

/** The API common to both curve views. */
export interface PlotView {
  /** Client coordinates of key i's centre, or null for no such key or an unlaid-out canvas. */
  screenPositionOfKey(i: number): { x: number; y: number } | null;
  /**
   * The key under the client point: the nearest key whose screen centre lies within `radiusPx`
   * (default 18, enough for a finger), keys in front of the backdrop winning over those behind. −1 if none.
   */
  pickKey(clientX: number, clientY: number, radiusPx?: number): number;
  /** Highlights key i as selected (−1 for none). */
  setSelected(i: number): void;
  /** Highlights key i as hovered (−1 for none). */
  setHover(i: number): void;
  /** While true the camera does not orbit, so a pointer drag moves a key instead. */
  setDragging(dragging: boolean): void;
  /**
   * A key drag (or other animation) in progress: the resolution then follows the frame rate
   * (renderer.ts `setMoving`). Orbiting the camera does this by itself.
   */
  setMoving(moving: boolean): void;
  getCamera(): CameraState;
  setCamera(camera: CameraState): void;
  resetCamera(): void;
  /** The drawing buffer follows the canvas's CSS size: pass it here after every layout change. */
  resize(width: number, height: number): void;
  /** Releases the WebGL context while off screen (see renderer.ts). */
  suspend(): void;
  resume(): void;
  /** The current picture (for tests and exports); null without a live context. */
  capture(): ImageData | null;
  /** Pictures that have reached the page so far (renderer.ts `framesShown`; the browser benchmark reads it). */
  framesShown(): number;
  /** Frees geometries, materials, textures, the renderer and the listeners. */
  dispose(): void;
}

export const DEFAULT_CAMERA: CameraState = { azimuth: 0.3, elevation: 0.24, distance: 5.4 };

/** Most drop lines drawn for one curve (on a stride of its frames). */
const MAX_DROPS = 50;
const KEY_COLOR = new Color('#23262d');
const HOVER_COLOR = new Color('#5d6776');
const SELECTED_COLOR = new Color('#ffb000');
const WHITE = new Color('#ffffff');

interface CurveLayer {
  color: string;
  line: LineSegments;
  dots: Points;
  drops: LineSegments;
  cursor: Mesh;
  /** The cursor's HTML dot when the view has a cursor overlay, and its last transform. */
  cursorDot?: HTMLDivElement;
  cursorTransform?: string;
  /** Frames the layer's points hold. */
  capacity: number;
  /** Segments of the line and dots the GPU buffers hold (a dense curve draws a fraction of its frames). */
  lineCapacity: number;
  dotCapacity: number;
  /** World radius of a frame's dot. */
  dotRadius: number;
  points: Float32Array;
  frameCount: number;
  /** The frames this layer was last filled from, and the placement they were placed with (see `setData`). */
  source?: Float64Array;
  placement: number;
}

/** Builds the core; the caller adds its backdrop to `content` and extends the returned API. */
export function createPlot(canvas: HTMLCanvasElement, config: PlotConfig, opts: PlotViewOptions = {}) {
  const R = config.radius;
  const scene = new Scene();
  const content = new Group();
  content.quaternion.setFromRotationMatrix(config.basis);
  content.updateMatrixWorld(true);
  scene.add(content);

  const camera = new PerspectiveCamera(32, 1, 0.05 * R, 40 * R);
  scene.add(camera);
  scene.add(new HemisphereLight('#ffffff', '#8a8f99', 2.2));
  const headlight = new DirectionalLight('#ffffff', 1.6);
  headlight.position.set(-1, 1.5, 2);
  camera.add(headlight);

  const keyGeometry = new IcosahedronGeometry(1, 2);
  // Frames are drawn as point sprites shaded like small balls: hundreds of them cost one vertex each,
  // which keeps dragging fluid even with software WebGL.
  const dotTexture = makeBallSprite();

  const keyMaterial = new MeshPhongMaterial({ color: '#ffffff', shininess: 60 });
  let keyMesh = new InstancedMesh(keyGeometry, keyMaterial, 1);
  keyMesh.count = 0;
  keyMesh.frustumCulled = false;
  keyMesh.renderOrder = 3;
  content.add(keyMesh);

  let keys: readonly Quat[] = [];
  let keyPoints = new Float32Array(0);
  let selected = -1;
  let hover = -1;
  const layers: CurveLayer[] = [];
  let cursorFrame: number | undefined;

  const overlay = opts.cursorOverlay;
  /** The canvas's CSS size, as last passed to resize (read by the overlay without forcing a layout). */
  let cssWidth = 0;
  let cssHeight = 0;
  const host = createRenderHost(
    canvas,
    { draw, compile: (r) => compileInChunks(r, scene, camera), warm: (r, later) => warmTextures(scene, r, later), release: () => releaseGpu(scene) },
    opts,
  );
  const controls = new OrbitControls(camera, canvas);
  controls.enablePan = false;
  controls.enableDamping = true;
  controls.dampingFactor = 0.15;
  controls.rotateSpeed = 0.7;
  controls.minDistance = 1.6 * R;
  controls.maxDistance = 12 * R;
  // Touch: one finger orbits sideways while a vertical swipe scrolls the page (OrbitControls sets
  // touch-action none); two fingers orbit and pinch-zoom. The widget keeps a swipe that starts on a key.
  controls.touches = { ONE: TOUCH.ROTATE, TWO: TOUCH.DOLLY_ROTATE };
  canvas.style.touchAction = 'pan-y';
  let notifyCamera = false;
  const onChange = (): void => {
    notifyCamera = true;
    host.invalidate();
  };
  controls.addEventListener('change', onChange);
  const onOrbitStart = (): void => host.setMoving(true);
  const onOrbitEnd = (): void => host.setMoving(false);
  controls.addEventListener('start', onOrbitStart);
  controls.addEventListener('end', onOrbitEnd);

  function draw(renderer: import('three').WebGLRenderer): boolean {
    const moving = controls.enableDamping && controls.enabled ? controls.update() : false;
    // three.js attenuates point sizes by 1/depth only; the projection's 1/tan(fov/2) and the zoom are
    // ours to apply, so that a dot is as wide on screen as a ball of its radius would be.
    const k = (2 * camera.zoom) / Math.tan((camera.fov * Math.PI) / 360);
    for (const l of layers) (l.dots.material as PointsMaterial).size = k * l.dotRadius;
    renderer.render(scene, camera);
    // The overlay dots follow the camera (orbit, zoom, resize).
    if (overlay) for (const l of layers) placeCursor(l);
    if (notifyCamera && !moving) {
      notifyCamera = false;
      opts.onCameraChange?.(getCamera());
    }
    return moving;
  }

  // --- camera -----------------------------------------------------------------------------------
  let aspect = 1;
  function setCamera(c: CameraState): void {
    const el = Math.max(-1.5, Math.min(1.5, c.elevation));
    const d = Math.max(1.6, Math.min(12, c.distance)) * R;
    if (![c.azimuth, el, d].every(Number.isFinite)) throw new RangeError(`setCamera: ${JSON.stringify(c)} is not finite`);
    camera.position.set(d * Math.cos(el) * Math.sin(c.azimuth), d * Math.sin(el), d * Math.cos(el) * Math.cos(c.azimuth));
    controls.target.set(0, 0, 0);
    camera.lookAt(0, 0, 0);
    controls.update();
    host.invalidate();
  }
  function getCamera(): CameraState {
    const p = camera.position;
    const d = p.length();
    return { azimuth: Math.atan2(p.x, p.z), elevation: Math.asin(Math.max(-1, Math.min(1, p.y / d))), distance: d / R };
  }
  function applyAspect(): void {
    camera.aspect = aspect;
    // Fit the width as well as the height in a tall canvas.
    camera.zoom = Math.min(1, aspect);
    camera.updateProjectionMatrix();
  }

  // --- keys -------------------------------------------------------------------------------------
  const keyRadius = 0.042 * R;
  function keyScale(i: number): number {
    const base = i === 0 ? 1.45 : 1;
    return keyRadius * base * (i === selected ? 1.3 : i === hover ? 1.15 : 1);
  }
  function writeInstance(mesh: InstancedMesh, i: number, x: number, y: number, z: number, s: number): void {
    const a = mesh.instanceMatrix.array as Float32Array;
    const o = 16 * i;
    a[o] = s; a[o + 1] = 0; a[o + 2] = 0; a[o + 3] = 0;
    a[o + 4] = 0; a[o + 5] = s; a[o + 6] = 0; a[o + 7] = 0;
    a[o + 8] = 0; a[o + 9] = 0; a[o + 10] = s; a[o + 11] = 0;
    a[o + 12] = x; a[o + 13] = y; a[o + 14] = z; a[o + 15] = 1;
  }
  function refreshKeys(): void {
    const n = keys.length;
    if (n > keyMesh.instanceMatrix.count) {
      content.remove(keyMesh);
      keyMesh.dispose();
      keyMesh = new InstancedMesh(keyGeometry, keyMaterial, Math.max(8, 2 * n));
      keyMesh.frustumCulled = false;
      keyMesh.renderOrder = 3;
      content.add(keyMesh);
    }
    for (let i = 0; i < n; i++) {
      writeInstance(keyMesh, i, keyPoints[3 * i], keyPoints[3 * i + 1], keyPoints[3 * i + 2], keyScale(i));
      keyMesh.setColorAt(i, i === selected ? SELECTED_COLOR : i === hover ? HOVER_COLOR : KEY_COLOR);
    }
    keyMesh.count = n;
    keyMesh.instanceMatrix.needsUpdate = true;
    if (keyMesh.instanceColor) keyMesh.instanceColor.needsUpdate = true;
  }

  // --- curves -----------------------------------------------------------------------------------
  function makeLayer(color: string, capacity: number, lineCapacity: number, dotCapacity: number): CurveLayer {
    const c = parseColor(color, 'curve');
    // Plain 1-pixel GL lines: the dots carry the curve's weight, and wide lines (Line2) cost several
    // times the whole rest of the scene under software WebGL.
    const lineGeometry = new BufferGeometry();
    // Buffers sized for what is drawn, not for every frame: three.js uploads a buffer whole on first use.
    lineGeometry.setAttribute('position', new BufferAttribute(new Float32Array(6 * lineCapacity), 3));
    const line = new LineSegments(lineGeometry, new LineBasicMaterial({ color: c, transparent: true, opacity: 0.9 }));
    line.frustumCulled = false;
    line.renderOrder = 1;
    const dotGeometry = new BufferGeometry();
    dotGeometry.setAttribute('position', new BufferAttribute(new Float32Array(3 * dotCapacity), 3));
    dotGeometry.setAttribute('color', new BufferAttribute(new Float32Array(3 * dotCapacity), 3));
    const dots = new Points(
      dotGeometry,
      new PointsMaterial({ map: dotTexture, vertexColors: true, sizeAttenuation: true, alphaTest: 0.5, size: 0.02 * R }),
    );
    dots.frustumCulled = false;
    dots.renderOrder = 2;
    const dropGeometry = new BufferGeometry();
    // At most MAX_DROPS drop lines a curve (see fillLayer): the buffer is uploaded whole on first use.
    dropGeometry.setAttribute('position', new BufferAttribute(new Float32Array(6 * MAX_DROPS), 3));
    const drops = new LineSegments(dropGeometry, new LineBasicMaterial({ color: c, transparent: true, opacity: 0.4 }));
    drops.frustumCulled = false;
    // three.js sorts transparent objects by their geometry's bounding sphere, computing it on first use
    // over every vertex (about 20 ms in a frame for twelve new layers of 5,000 frames); the layers are
    // never culled and their order is fixed by renderOrder, so the scene's own sphere serves.
    for (const g of [lineGeometry, dotGeometry, dropGeometry]) g.boundingSphere = new Sphere(new Vector3(), R);
    const cursor = new Mesh(keyGeometry, new MeshPhongMaterial({ color: c, emissive: c.clone().multiplyScalar(0.35), shininess: 80 }));
    cursor.visible = false;
    cursor.renderOrder = 4;
    const layer: CurveLayer = { color, line, dots, drops, cursor, capacity, lineCapacity, dotCapacity, dotRadius: 0, points: new Float32Array(3 * capacity), frameCount: 0, placement: -1 };
    if (overlay) {
      const dot = document.createElement('div');
      dot.className = 'cursor-dot';
      dot.style.background = `#${c.getHexString()}`;
      dot.hidden = true;
      overlay.append(dot);
      layer.cursorDot = dot;
    }
    content.add(line, dots, drops, cursor);
    return layer;
  }
  function disposeLayer(l: CurveLayer): void {
    for (const o of [l.line, l.drops]) disposeObject(o);
    l.dots.geometry.dispose();
    (l.dots.material as PointsMaterial).dispose();
    l.dots.removeFromParent();
    (l.cursor.material as MeshPhongMaterial).dispose();
    l.cursor.removeFromParent();
    l.cursorDot?.remove();
  }

  /** Sends only the first `count` numbers of a layer's buffer to the GPU (the rest is past its draw range). */
  function uploadRange(a: BufferAttribute, count: number): void {
    if (count === 0) return; // nothing of it is drawn
    a.clearUpdateRanges();
    a.addUpdateRange(0, count);
    a.needsUpdate = true;
  }
  const surface = new Vector3();
  const segScratch: { buf: Float32Array } = { buf: new Float32Array(0) };
  /** breaks[i]: the line does not join frames i and i + 1 (a jump of the chart). */
  let breaks = new Uint8Array(0);
  /** A curve placed and thinned for drawing (`placeCurve`), in the shared scratch arrays, before a layer is chosen for it. */
  interface PlacedCurve {
    n: number;
    /** Segments of the line (in segScratch) and dots it draws, and every how many frames a dot sits. */
    segs: number;
    dots: number;
    dotStride: number;
    /** World radius of its dots. */
    r: number;
  }
  const placedScratch: { buf: Float32Array } = { buf: new Float32Array(0) };
  function placeCurve(frames: Float64Array): PlacedCurve {
    const n = frames.length / 4;
    if (placedScratch.buf.length < 3 * n) placedScratch.buf = new Float32Array(3 * n);
    const p = placedScratch.buf;
    for (let i = 0; i < n; i++) config.place(frames, i, p, i);

    // The mean spacing of consecutive frames (not across a chart's jump) sizes the dots.
    if (breaks.length < n) breaks = new Uint8Array(n);
    let k = 0;
    let spacing = 0;
    for (let i = 0; i + 1 < n; i++) {
      breaks[i] = config.breakBetween?.(p, i, i + 1) ? 1 : 0;
      if (breaks[i]) continue;
      // sqrt of the sum, not Math.hypot (several times slower): this runs for every frame of every new curve.
      const dx = p[3 * i + 3] - p[3 * i], dy = p[3 * i + 4] - p[3 * i + 1], dz = p[3 * i + 5] - p[3 * i + 2];
      spacing += Math.sqrt(dx * dx + dy * dy + dz * dz);
      k++;
    }
    if (n > 0) breaks[n - 1] = 0;
    // Dots: sized from the mean spacing so that dense curves read as beads, sparse ones as points.
    const mean = k > 0 ? spacing / k : 0.05 * R;
    const r = Math.max(0.0045 * R, Math.min(0.014 * R, 0.36 * mean));
    // Where the frames are closer than a dot's radius (thousands of them) the dots overlap into a bead
    // line; every `dotStride`-th dot, still at most a radius apart, draws the same line with fewer points,
    // which software WebGL rasterizes one by one. The last frame always gets its dot.
    const dotStride = Math.max(1, Math.floor(r / Math.max(mean, 1e-12)));

    // Line: through the same frames as the dots (the chord between two dots a radius apart lies under
    // them), and through both ends of each jump of the chart, which it does not cross.
    if (segScratch.buf.length < 6 * n) segScratch.buf = new Float32Array(6 * n);
    const seg = segScratch.buf;
    const segs = beadLineSegments(p, n, dotStride, breaks, seg);
    // Frames 0, s, 2s, … and the last get a dot.
    const dots = n === 0 ? 0 : Math.ceil(n / dotStride) + ((n - 1) % dotStride === 0 ? 0 : 1);
    return { n, segs, dots, dotStride, r };
  }

  /** Writes a curve placed by `placeCurve` (its scratch arrays still hold it) into layer `l`, which is large enough. */
  function fillLayer(l: CurveLayer, curve: CurveData, index: number, pc: PlacedCurve): void {
    const { n, segs, dotStride, r } = pc;
    l.source = curve.frames;
    l.placement = placement;
    const p = l.points;
    p.set(placedScratch.buf.subarray(0, 3 * n));
    l.frameCount = n;
    const seg = segScratch.buf;
    const linePos = l.line.geometry.getAttribute('position') as BufferAttribute;
    (linePos.array as Float32Array).set(seg.subarray(0, 6 * segs));
    uploadRange(linePos, 6 * segs);
    l.line.geometry.setDrawRange(0, 2 * segs);

    const base = parseColor(curve.color, `curve ${index} (${curve.name})`);
    const pale = base.clone().lerp(WHITE, 0.55);
    const dropPos = l.drops.geometry.getAttribute('position') as BufferAttribute;
    const drop = dropPos.array as Float32Array;
    const dotPos = l.dots.geometry.getAttribute('position').array as Float32Array;
    const dotCol = l.dots.geometry.getAttribute('color').array as Float32Array;
    let d = 0;
    // ⌈n / ⌈n / MAX_DROPS⌉⌉ ≤ MAX_DROPS frames are multiples of the stride.
    const dropStride = Math.max(1, Math.ceil(n / MAX_DROPS));
    let dots = 0;
    for (let i = 0; i < n; i++) {
      const x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
      const dotted = i % dotStride === 0 || i === n - 1;
      const dropped = i % dropStride === 0;
      if (!dotted && !dropped) continue;
      const inside = config.surfaceAbove?.(p, i, surface) ?? false;
      if (dotted) {
        dotPos[3 * dots] = x; dotPos[3 * dots + 1] = y; dotPos[3 * dots + 2] = z;
        (inside ? pale : base).toArray(dotCol, 3 * dots);
        dots++;
      }
      // Drop lines on a stride, so a dense curve reads as hanging below the surface, not as a sheet.
      if (inside && dropped) {
        drop[6 * d] = x; drop[6 * d + 1] = y; drop[6 * d + 2] = z;
        drop[6 * d + 3] = surface.x; drop[6 * d + 4] = surface.y; drop[6 * d + 5] = surface.z;
        d++;
      }
    }
    l.dots.geometry.setDrawRange(0, dots);
    uploadRange(l.dots.geometry.getAttribute('position') as BufferAttribute, 3 * dots);
    uploadRange(l.dots.geometry.getAttribute('color') as BufferAttribute, 3 * dots);
    l.dotRadius = r;
    uploadRange(dropPos, 6 * d);
    l.drops.geometry.setDrawRange(0, 2 * d);
    placeCursor(l);
  }
  const cursorWorld = new Vector3();
  const cursorNdc = new Vector3();
  const cursorToCam = new Vector3();
  function placeCursor(l: CurveLayer): void {
    const f = cursorFrame;
    if (f === undefined || !(f >= 0) || l.frameCount === 0) {
      l.cursor.visible = false;
      if (l.cursorDot && !l.cursorDot.hidden) l.cursorDot.hidden = true;
      return;
    }
    const i = Math.min(l.frameCount - 1, Math.round(f));
    if (l.cursorDot) {
      l.cursor.visible = false;
      const w = cursorWorld.set(l.points[3 * i], l.points[3 * i + 1], l.points[3 * i + 2]).applyQuaternion(content.quaternion);
      cursorNdc.copy(w).project(camera);
      if (!(cssWidth > 0) || !Number.isFinite(cursorNdc.x) || !Number.isFinite(cursorNdc.y)) {
        l.cursorDot.hidden = true;
        return;
      }
      const x = ((cursorNdc.x + 1) / 2) * cssWidth;
      const y = ((1 - cursorNdc.y) / 2) * cssHeight;
      cursorToCam.copy(camera.position).sub(w);
      // Write only what changed: this runs for every curve on every frame of the view.
      const dot = l.cursorDot;
      if (dot.hidden) dot.hidden = false;
      const t = `translate3d(${x.toFixed(1)}px, ${y.toFixed(1)}px, 0)`;
      if (t !== l.cursorTransform) {
        l.cursorTransform = t;
        dot.style.transform = t;
      }
      const behind = w.dot(cursorToCam) < 0;
      if (behind !== dot.classList.contains('behind')) dot.classList.toggle('behind', behind);
      return;
    }
    l.cursor.position.set(l.points[3 * i], l.points[3 * i + 1], l.points[3 * i + 2]);
    l.cursor.scale.setScalar(keyRadius * 0.8);
    l.cursor.visible = true;
  }

  /** Checks everything before anything is drawn, so bad data leaves the last good picture in place. */
  function validate(data: { keys: readonly Quat[]; curves: readonly CurveData[] }): void {
    if (!data || !Array.isArray(data.keys) || !Array.isArray(data.curves)) {
      throw new RangeError('view data must have arrays `keys` and `curves`');
    }
    data.keys.forEach((q, i) => {
      if (!q || q.length !== 4 || !q.every(Number.isFinite)) throw new RangeError(`key ${i} must be four finite numbers [w, x, y, z]`);
    });
    data.curves.forEach((curve, index) => {
      const where = `curve ${index} (${String(curve?.name)})`;
      const frames = curve?.frames as Float64Array | undefined;
      if (!(frames instanceof Float64Array) || frames.length % 4 !== 0) {
        throw new RangeError(`${where}: frames must be a Float64Array of 4 numbers per frame, not ${frames?.length ?? typeof frames}`);
      }
      for (let i = 0; i < frames.length; i++) {
        if (!Number.isFinite(frames[i])) throw new RangeError(`${where}: frame ${(i / 4) | 0} is not finite`);
      }
      parseColor(curve.color, where);
    });
  }

  /** Bumped when `config.place` changes its mapping (the sphere's dropped coordinate): every layer is placed again. */
  let placement = 0;

  /** Redraws keys and curves from new data. Throws RangeError naming a bad curve or key. */
  function setData(data: { keys: readonly Quat[]; curves: readonly CurveData[]; cursorFrame?: number }): void {
    validate(data);
    const kp = new Float32Array(3 * data.keys.length);
    const flat = new Float64Array(4 * data.keys.length);
    const ref = data.curves[0];
    data.keys.forEach((q, i) => {
      flat.set(q, 4 * i);
      // q and −q are one rotation; a sampler may have flipped a key to align hemispheres, so draw the
      // key on the side the first curve passes through it.
      const f = ref && i < ref.keyIndices.length ? ref.keyIndices[i] : -1;
      if (f >= 0 && 4 * f + 3 < ref.frames.length) {
        const dot = q[0] * ref.frames[4 * f] + q[1] * ref.frames[4 * f + 1] + q[2] * ref.frames[4 * f + 2] + q[3] * ref.frames[4 * f + 3];
        if (dot < 0) for (let c = 0; c < 4; c++) flat[4 * i + c] = -q[c];
      }
    });
    for (let i = 0; i < data.keys.length; i++) config.place(flat, i, kp, i);
    // What changes the picture: only then is a frame drawn (a drag step often hands over the same
    // curves again, marked pending while Spring works, and each frame costs tens of milliseconds of
    // software WebGL).
    let changed = kp.length !== keyPoints.length || kp.some((x, i) => x !== keyPoints[i]);
    if (!overlay && data.cursorFrame !== cursorFrame) changed = true;
    keys = data.keys;
    keyPoints = kp;
    if (selected >= keys.length) selected = -1;
    if (hover >= keys.length) hover = -1;
    cursorFrame = data.cursorFrame;
    if (changed) refreshKeys();

    // Keep layers whose colour is unchanged and that are large enough; rebuild the rest. A layer already
    // showing these very frames, placed the same way, is left as it is (curves are never changed in place:
    // a new curve is a new array), so a Spring iterate redraws Spring's layer, not all twelve.
    // Before the view's first frame the layers are built in short tasks (renderer.ts `defer`; a view
    // mounting with a dozen curves was one long task); afterwards at once, or in tasks of their own
    // where they take more than a slice (twelve curves of 5,000 frames), so a step asks for the frame
    // itself. Steps run in order, so a newer setData's layers overwrite an older one's.
    const placed = placement;
    data.curves.forEach((curve, index) =>
      host.defer(() => {
        let l = layers[index];
        if (l && l.color === curve.color && l.source === curve.frames && l.placement === placed) {
          placeCursor(l);
          return;
        }
        const pc = placeCurve(curve.frames);
        if (!l || l.color !== curve.color || l.capacity < pc.n || l.lineCapacity < pc.segs || l.dotCapacity < pc.dots) {
          if (l) disposeLayer(l);
          // Room for a quarter more frames, and for twice the line and dots (up to one per frame), so that
          // a drag that changes the dots' spacing a little does not rebuild the layer.
          const capacity = Math.max(16, Math.ceil(pc.n * 1.25));
          const room = (k: number) => Math.min(capacity, Math.max(64, 2 * k));
          l = makeLayer(curve.color, capacity, room(pc.segs), room(pc.dots));
          layers[index] = l;
        }
        fillLayer(l, curve, index, pc);
        changed = true;
        host.invalidate();
      }, `layer ${index}`),
    );
    const count = data.curves.length;
    host.defer(() => {
      for (const l of layers.splice(count)) {
        disposeLayer(l);
        changed = true;
        host.invalidate();
      }
    }, 'layers');
    // Before the first frame the steps wait and invalidating does nothing; the first frame draws all.
    if (changed) host.invalidate();
  }

  function setCursor(frame: number | undefined): void {
    cursorFrame = frame;
    if (overlay) camera.updateMatrixWorld();
    for (const l of layers) placeCursor(l);
    if (!overlay) host.invalidate();
  }

  // --- picking ----------------------------------------------------------------------------------
  const v = new Vector3();
  const toCam = new Vector3();
  function keyWorld(i: number, out: Vector3): Vector3 {
    return out.set(keyPoints[3 * i], keyPoints[3 * i + 1], keyPoints[3 * i + 2]).applyQuaternion(content.quaternion);
  }
  function toClient(world: Vector3): { x: number; y: number } | null {
    const rect = canvas.getBoundingClientRect();
    if (!(rect.width > 0 && rect.height > 0)) return null;
    v.copy(world).project(camera);
    if (!Number.isFinite(v.x) || !Number.isFinite(v.y)) return null;
    return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height };
  }
  const world = new Vector3();
  const view: PlotView = {
    screenPositionOfKey(i) {
      if (!Number.isInteger(i) || i < 0 || i >= keys.length) return null;
      camera.updateMatrixWorld();
      return toClient(keyWorld(i, world));
    },
    pickKey(clientX, clientY, radiusPx = 18) {
      camera.updateMatrixWorld();
      const pts: { x: number; y: number; front: boolean }[] = [];
      for (let i = 0; i < keys.length; i++) {
        const w = keyWorld(i, world);
        const s = toClient(w);
        // In front of the backdrop when the key faces the camera (its outward normal points at it).
        toCam.copy(camera.position).sub(w);
        pts.push(s ? { x: s.x, y: s.y, front: w.dot(toCam) >= 0 } : { x: NaN, y: NaN, front: false });
      }
      return nearestScreenPoint(pts, clientX, clientY, radiusPx);
    },
    setSelected(i) {
      const sel = Number.isInteger(i) && i >= 0 && i < keys.length ? i : -1;
      // Called on every step of a drag: an unchanged selection needs no frame.
      if (sel === selected) return;
      selected = sel;
      refreshKeys();
      host.invalidate();
    },
    setHover(i) {
      const h = Number.isInteger(i) && i >= 0 && i < keys.length ? i : -1;
      if (h === hover) return;
      hover = h;
      refreshKeys();
      host.invalidate();
    },
    setDragging(dragging) {
      controls.enabled = !dragging;
    },
    setMoving(moving) {
      host.setMoving(moving);
    },
    getCamera,
    setCamera,
    resetCamera() {
      setCamera(opts.camera ?? DEFAULT_CAMERA);
    },
    resize(width, height) {
      if (!(width > 0 && height > 0)) return;
      aspect = width / height;
      cssWidth = width;
      cssHeight = height;
      applyAspect();
      host.resize(width, height);
    },
    suspend: () => host.suspend(),
    resume: () => host.resume(),
    capture: () => host.capture(),
    framesShown: () => host.framesShown,
    dispose() {
      controls.removeEventListener('change', onChange);
      controls.removeEventListener('start', onOrbitStart);
      controls.removeEventListener('end', onOrbitEnd);
      controls.dispose();
      for (const l of layers.splice(0)) disposeLayer(l);
      keyMesh.dispose();
      keyMaterial.dispose();
      keyGeometry.dispose();
      dotTexture.dispose();
      disposeObject(content);
      host.dispose();
    },
  };

  const rect = canvas.getBoundingClientRect();
  aspect = rect.width > 0 && rect.height > 0 ? rect.width / rect.height : 1;
  cssWidth = rect.width;
  cssHeight = rect.height;
  applyAspect();
  setCamera(opts.camera ?? DEFAULT_CAMERA);

  /** Ray through a client point, in the view's own coordinates; null before layout. */
  function rayAt(clientX: number, clientY: number): Ray | null {
    const r = canvas.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) return null;
    camera.updateMatrixWorld();
    const ndc = new Vector3(((clientX - r.left) / r.width) * 2 - 1, 1 - ((clientY - r.top) / r.height) * 2, 0.5);
    const origin = camera.position.clone();
    const dir = ndc.unproject(camera).sub(origin).normalize();
    const inv = content.quaternion.clone().invert();
    return new Ray(origin.applyQuaternion(inv), dir.applyQuaternion(inv));
  }

  /** Client coordinates of a point given in the view's own coordinates (null before layout). */
  function clientOf(x: number, y: number, z: number): { x: number; y: number } | null {
    camera.updateMatrixWorld();
    return toClient(world.set(x, y, z).applyQuaternion(content.quaternion));
  }

  return { view, content, setData, setCursor, rayAt, clientOf, invalidate: () => host.invalidate(), replace: () => void placement++, host };
}
