/**
 * The report's direct visualization (section 5.1): the letter "R" turned by one rotation, with its own
 * x, y, z axes, optional translucent ghosts at the key frames, and an arcball for turning it by hand.
 */
import {
  AmbientLight,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  Group,
  HemisphereLight,
  Mesh,
  MeshPhongMaterial,
  MeshStandardMaterial,
  PerspectiveCamera,
  Raycaster,
  Scene,
  Vector2,
  Vector3,
} from 'three';
import { createArrowLayer, type ArrowData } from './arrow.ts';
import type { Vec3 } from '../lib/quat/types.ts';

import { IDENTITY } from '../lib/quat/algebra.ts';
import type { Quat } from '../lib/quat/types.ts';
import { arcballDrag, viewToWorld, type ClientRect } from './arcball.ts';
import { fromThree, toThree } from './convert.ts';
import { createLetterRGeometry } from './letter-r-geometry.ts';
import type { LetterColors } from './letter-r.ts';
import { disposeObject, makeLabel, releaseGpu } from './parts.ts';
import { compileInChunks, createRenderHost, warmTextures, type RenderHostOptions } from './renderer.ts';

/** Options of {@link createObjectView}. */
export interface ObjectViewOptions extends RenderHostOptions {
  /** Face colours of the letter. */
  readonly colors?: LetterColors;
  /** Show the letter's x, y, z axes (default true). */
  readonly axes?: boolean;
  /** The arcball's radius as a fraction of half the canvas's shorter side (default 0.9). */
  readonly arcballRadius?: number;
}

/** What the object view draws. */
export interface ObjectData {
  /** The rotation applied to the letter, [w, x, y, z] (normalized here; q and −q look the same). */
  readonly rotation: Quat;
  /** Rotations of translucent ghosts (e.g. the key frames); absent keeps the current ones. */
  readonly ghosts?: readonly Quat[];
}

/** Arcball dragging in client coordinates (see arcball.ts for the convention). */
export interface ObjectArcball {
  /** Starts a drag at a client point. */
  begin(clientX: number, clientY: number): void;
  /**
   * The incremental rotation, in world coordinates, since the previous begin or move: compose it as
   * `mul(increment, current)` (apply after the current rotation, report prop. 22) and pass the result
   * to setRotation. The identity when no drag is in progress.
   */
  move(clientX: number, clientY: number): Quat;
  /** Ends the drag. */
  end(): void;
}

/** The object view's API. */
export interface ObjectView {
  update(data: ObjectData): void;
  setRotation(q: Quat): void;
  setGhosts(qs: readonly Quat[]): void;
  /** Playback on or off: while on, the resolution follows the frame rate (renderer.ts `setMoving`). */
  setMoving(moving: boolean): void;
  /** The current fraction of the full resolution (for the benchmark). */
  readonly resolutionScale: number;
  readonly arcball: ObjectArcball;
  /** Draws arrows in world coordinates (the letter turns about the origin), e.g. a key's angular velocity ω; [] for none. */
  setArrows(arrows: readonly ArrowData[]): void;
  /** Client coordinates of arrow i's tip, or null. */
  screenPositionOfArrowTip(i: number): { x: number; y: number } | null;
  /** Where the ray through a client point meets the plane through `point` facing the camera (world coordinates), or null. */
  pointFacingCamera(clientX: number, clientY: number, point: Vec3): Vec3 | null;
  resize(width: number, height: number): void;
  suspend(): void;
  resume(): void;
  capture(): ImageData | null;
  dispose(): void;
}

const AXIS_COLORS = ['#d1495b', '#3a9d5d', '#2f6fb5'];

function checkQuat(q: Quat, where: string): void {
  if (!q || q.length !== 4 || !q.every(Number.isFinite) || q.every((c) => c === 0)) {
    throw new RangeError(`${where} must be four finite numbers [w, x, y, z], not all zero`);
  }
}

/** Creates the object view drawing into `canvas`; the camera is fixed, the letter turns. */
export function createObjectView(canvas: HTMLCanvasElement, opts: ObjectViewOptions = {}): ObjectView {
  const scene = new Scene();
  const camera = new PerspectiveCamera(30, 1, 0.1, 100);
  camera.position.set(2.3, 1.7, 7.1);
  camera.lookAt(0, 0, 0);
  scene.add(camera);

  scene.add(new HemisphereLight('#ffffff', '#6d6a66', 1.4));
  scene.add(new AmbientLight('#ffffff', 0.35));
  // Lights fixed in the world, so the shading changes as the letter turns.
  const key = new DirectionalLight('#ffffff', 2.2);
  key.position.set(-2, 4, 5);
  const fill = new DirectionalLight('#ffffff', 0.7);
  fill.position.set(4, -1, 2);
  scene.add(key, fill);

  const host = createRenderHost(
    canvas,
    {
      draw(renderer) {
        renderer.render(scene, camera);
        return false;
      },
      compile: (r) => compileInChunks(r, scene, camera),
      warm: (renderer, later) => warmTextures(scene, renderer, later),
      release: () => releaseGpu(scene),
    },
    opts,
  );

  // The letter's geometry, the axes and their labels are built in short tasks before the first
  // frame (renderer.ts `defer`); until then the letter and its ghosts share an empty geometry.
  let geometry: BufferGeometry = new BufferGeometry();
  const letterMaterial = new MeshStandardMaterial({ vertexColors: true, roughness: 0.55, metalness: 0.05 });
  const body = new Group();
  const letter = new Mesh(geometry, letterMaterial);
  body.add(letter);
  scene.add(body);
  host.defer(() => {
    const empty = geometry;
    geometry = createLetterRGeometry({ colors: opts.colors });
    letter.geometry = geometry;
    for (const g of ghosts.children) (g as Mesh).geometry = geometry;
    empty.dispose();
  });

  if (opts.axes ?? true) {
    const len = 1.45;
    const axes: Group[] = [];
    host.defer(() => {
      const shaft = new CylinderGeometry(0.022, 0.022, len, 12);
      shaft.translate(0, len / 2, 0);
      const tip = new ConeGeometry(0.07, 0.2, 16);
      tip.translate(0, len + 0.1, 0);
      AXIS_COLORS.forEach((color, k) => {
        const mat = new MeshPhongMaterial({ color, shininess: 40 });
        const arrow = new Group();
        arrow.add(new Mesh(shaft, mat), new Mesh(tip, mat));
        if (k === 0) arrow.rotation.z = -Math.PI / 2;
        if (k === 2) arrow.rotation.x = Math.PI / 2;
        body.add(arrow);
        axes.push(arrow);
      });
    });
    ['x', 'y', 'z'].forEach((name, k) =>
      host.defer(() => {
        const label = makeLabel(name, { size: 0.26, color: AXIS_COLORS[k], onTop: false });
        label.position.set(0, len + 0.36, 0);
        axes[k].add(label);
      }),
    );
  }

  const ghostMaterial = new MeshStandardMaterial({
    vertexColors: true,
    roughness: 0.8,
    transparent: true,
    opacity: 0.12,
    depthWrite: false,
  });
  const ghosts = new Group();
  scene.add(ghosts);
  const arrows = createArrowLayer({ thickness: 2.2, onTop: true });
  scene.add(arrows.group);

  const previous = body.quaternion.clone();
  const scratch = body.quaternion.clone();
  function setRotation(q: Quat): void {
    checkQuat(q, 'object view: rotation');
    toThree(q, body.quaternion).normalize();
    // An unchanged rotation needs no frame (each frame is a full render, and a read-back under software compositing).
    if (body.quaternion.equals(previous)) return;
    previous.copy(body.quaternion);
    host.invalidate();
  }

  function setGhosts(qs: readonly Quat[]): void {
    qs.forEach((q, i) => checkQuat(q, `object view: ghost ${i}`));
    // Unchanged ghosts (none, typically, on every key edit) need no frame.
    if (qs.length === ghosts.children.length && qs.every((q, i) => toThree(q, scratch).normalize().equals(ghosts.children[i].quaternion))) return;
    while (ghosts.children.length > qs.length) ghosts.children[ghosts.children.length - 1].removeFromParent();
    while (ghosts.children.length < qs.length) {
      const g = new Mesh(geometry, ghostMaterial);
      g.renderOrder = 2;
      ghosts.add(g);
    }
    qs.forEach((q, i) => toThree(q, ghosts.children[i].quaternion).normalize());
    host.invalidate();
  }

  let last: [number, number] | null = null;
  const radiusFraction = opts.arcballRadius ?? 0.9;
  const arcball: ObjectArcball = {
    begin(clientX, clientY) {
      last = [clientX, clientY];
    },
    move(clientX, clientY) {
      if (!last) return IDENTITY;
      const rect: ClientRect = canvas.getBoundingClientRect();
      if (!(rect.width > 0 && rect.height > 0)) return IDENTITY;
      const inView = arcballDrag(last, [clientX, clientY], rect, radiusFraction);
      last = [clientX, clientY];
      // View space to world space: conjugate by the camera's orientation.
      const c = fromThree(camera.quaternion);
      return viewToWorld(inView, c);
    },
    end() {
      last = null;
    },
  };

  function resize(width: number, height: number): void {
    if (!(width > 0 && height > 0)) return;
    camera.aspect = width / height;
    camera.zoom = Math.min(1, camera.aspect);
    camera.updateProjectionMatrix();
    host.resize(width, height);
  }
  const rect = canvas.getBoundingClientRect();
  if (rect.width > 0 && rect.height > 0) resize(rect.width, rect.height);

  return {
    update(data) {
      setRotation(data.rotation);
      if (data.ghosts) setGhosts(data.ghosts);
    },
    setRotation,
    setGhosts,
    setMoving: (m) => host.setMoving(m),
    get resolutionScale() {
      return host.resolutionScale;
    },
    arcball,
    setArrows(list) {
      arrows.set(list);
      host.invalidate();
    },
    screenPositionOfArrowTip(i) {
      const t = arrows.tip(i);
      const r = canvas.getBoundingClientRect();
      if (!t || !(r.width > 0 && r.height > 0)) return null;
      camera.updateMatrixWorld();
      const v = new Vector3(t[0], t[1], t[2]).project(camera);
      return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
    },
    pointFacingCamera(clientX, clientY, point) {
      const r = canvas.getBoundingClientRect();
      if (!(r.width > 0 && r.height > 0)) return null;
      camera.updateMatrixWorld();
      const ray = new Raycaster();
      ray.setFromCamera(new Vector2(((clientX - r.left) / r.width) * 2 - 1, 1 - ((clientY - r.top) / r.height) * 2), camera);
      const n = camera.getWorldDirection(new Vector3());
      const p = new Vector3(point[0], point[1], point[2]);
      const denom = n.dot(ray.ray.direction);
      if (Math.abs(denom) < 1e-6) return null;
      const t = n.dot(p.sub(ray.ray.origin)) / denom;
      if (!(t > 0)) return null;
      const hitPoint = ray.ray.at(t, new Vector3());
      return [hitPoint.x, hitPoint.y, hitPoint.z];
    },
    resize,
    suspend: () => host.suspend(),
    resume: () => host.resume(),
    capture: () => host.capture(),
    dispose() {
      arrows.dispose();
      ghosts.clear();
      ghostMaterial.dispose();
      disposeObject(body);
      geometry.dispose();
      host.dispose();
    },
  };
}
