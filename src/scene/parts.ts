/**
 * Small three.js building blocks shared by the views: text labels, a latitude–longitude graticule,
 * a colour helper and the disposal of a whole object tree (three.js manual, "How to dispose of objects").
 */
import {
  BufferGeometry,
  CanvasTexture,
  Color,
  Float32BufferAttribute,
  LineBasicMaterial,
  LineSegments,
  Material,
  Mesh,
  MeshPhongMaterial,
  PlaneGeometry,
  Object3D,
  SRGBColorSpace,
  ShaderChunk,
  Sprite,
  SpriteMaterial,
  Texture,
} from 'three';

/**
 * Frees every geometry, material and texture under `root` and detaches it from its parent. Shared
 * geometries may be disposed twice; three.js makes that harmless.
 */
export function disposeObject(root: Object3D): void {
  root.traverse((o) => {
    const m = o as Partial<Mesh>;
    m.geometry?.dispose();
    const mats = m.material === undefined ? [] : Array.isArray(m.material) ? m.material : [m.material];
    for (const mat of mats as Material[]) {
      for (const value of Object.values(mat)) if (value instanceof Texture) value.dispose();
      mat.dispose();
    }
  });
  root.removeFromParent();
}

/**
 * Frees the GPU side of everything under `root` (buffers, programs, textures) but keeps the objects:
 * three.js uploads them again at the next render. Called before a view gives up its context, so that
 * no GPU object of the old context outlives it (deleting one later, after a restore, would make
 * WebGL warn that it "does not belong to this context").
 */
export function releaseGpu(root: Object3D): void {
  root.traverse((o) => {
    const m = o as Partial<Mesh> & { isInstancedMesh?: boolean; dispose?: () => void };
    m.geometry?.dispose();
    if (m.isInstancedMesh) m.dispose?.();
    const mats = m.material === undefined ? [] : Array.isArray(m.material) ? m.material : [m.material];
    for (const mat of mats as Material[]) {
      for (const value of Object.values(mat)) if (value instanceof Texture) value.dispose();
      mat.dispose();
    }
  });
}

/** Options of {@link makeLabel}. */
export interface LabelOptions {
  /** Text colour (CSS). */
  readonly color?: string;
  /** Height of the label in world units. */
  readonly size?: number;
  /** CSS font, sized for a 64-pixel-high texture. */
  readonly font?: string;
  /** Draw over everything (default true); false lets the scene hide it, as a solid object should. */
  readonly onTop?: boolean;
}

/**
 * A text label that always faces the camera: a Sprite textured from a 2-D canvas, so it needs no font
 * file and works offline. By default it is drawn on top of everything (no depth test) to stay legible.
 */
export function makeLabel(text: string, opts: LabelOptions = {}): Sprite {
  const px = 64;
  const font = opts.font ?? `italic 600 ${Math.round(px * 0.78)}px "Latin Modern Math", "STIX Two Math", Georgia, "Times New Roman", serif`;
  const canvas = document.createElement('canvas');
  const measure = canvas.getContext('2d');
  if (!measure) throw new Error('makeLabel: no 2-D canvas context');
  measure.font = font;
  const w = Math.ceil(measure.measureText(text).width + px * 0.5);
  canvas.width = w;
  canvas.height = px;
  const ctx = canvas.getContext('2d') as CanvasRenderingContext2D;
  ctx.font = font;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  // A soft halo keeps the label readable over lines and dots.
  ctx.lineWidth = px * 0.14;
  ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.lineJoin = 'round';
  ctx.strokeText(text, w / 2, px * 0.54);
  ctx.fillStyle = opts.color ?? '#333';
  ctx.fillText(text, w / 2, px * 0.54);
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  const onTop = opts.onTop ?? true;
  const material = new SpriteMaterial({ map: texture, depthTest: !onTop, depthWrite: false, transparent: true });
  const sprite = new Sprite(material);
  const size = opts.size ?? 0.14;
  sprite.scale.set((size * w) / px, size, 1);
  sprite.renderOrder = onTop ? 10 : 0;
  return sprite;
}

/**
 * A sprite texture of a small lit ball (white, highlight to the upper left, darker rim, transparent
 * outside the disc), to be tinted by a point's colour: frames drawn as points still read as the
 * report's small spheres.
 */
export function makeBallSprite(px = 64): CanvasTexture {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = px;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('makeBallSprite: no 2-D canvas context');
  const g = ctx.createRadialGradient(px * 0.36, px * 0.34, px * 0.04, px / 2, px / 2, px / 2);
  g.addColorStop(0, '#ffffff');
  g.addColorStop(0.35, '#e6e6e6');
  g.addColorStop(1, '#8c8c8c');
  ctx.fillStyle = g;
  ctx.beginPath();
  ctx.arc(px / 2, px / 2, px / 2 - 1, 0, 2 * Math.PI);
  ctx.fill();
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  return texture;
}

/** Options of {@link makeGraticule}. */
export interface GraticuleOptions {
  readonly radius?: number;
  /** Number of meridians (great half circles through the poles). */
  readonly meridians?: number;
  /** Latitudes of the parallels, radians. */
  readonly parallels?: readonly number[];
  readonly color?: string;
  readonly opacity?: number;
  /** Points per full circle. */
  readonly segments?: number;
}

/**
 * Faint latitude and longitude lines on a sphere about the origin, poles on the y axis, as one
 * LineSegments object.
 */
export function makeGraticule(opts: GraticuleOptions = {}): LineSegments {
  const r = opts.radius ?? 1;
  const meridians = opts.meridians ?? 12;
  const parallels = opts.parallels ?? [-Math.PI / 3, -Math.PI / 6, 0, Math.PI / 6, Math.PI / 3];
  const seg = opts.segments ?? 96;
  const pos: number[] = [];
  for (let m = 0; m < meridians; m++) {
    const lon = (2 * Math.PI * m) / meridians;
    const half = seg / 2;
    for (let i = 0; i < half; i++) {
      for (const k of [i, i + 1]) {
        const lat = -Math.PI / 2 + (Math.PI * k) / half;
        pos.push(r * Math.cos(lat) * Math.sin(lon), r * Math.sin(lat), r * Math.cos(lat) * Math.cos(lon));
      }
    }
  }
  for (const lat of parallels) {
    for (let i = 0; i < seg; i++) {
      for (const k of [i, i + 1]) {
        const lon = (2 * Math.PI * k) / seg;
        pos.push(r * Math.cos(lat) * Math.sin(lon), r * Math.sin(lat), r * Math.cos(lat) * Math.cos(lon));
      }
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(pos, 3));
  const material = new LineBasicMaterial({
    color: opts.color ?? '#7a8699',
    transparent: true,
    opacity: opts.opacity ?? 0.35,
    depthWrite: false,
  });
  return new LineSegments(geometry, material);
}

/**
 * A CSS colour as a three.js Color, with a readable error for a malformed one (three.js would only
 * warn and draw black).
 */
export function parseColor(css: string, where: string): Color {
  const c = new Color();
  const s = typeof css === 'string' ? css.trim() : '';
  const ok = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.test(s) || /^(rgb|hsl)a?\([^()]*\)$/i.test(s) || s.toLowerCase() in Color.NAMES;
  if (!ok) throw new RangeError(`${where}: colour ${JSON.stringify(css)} must be #rgb, #rrggbb, rgb(...), hsl(...) or a CSS colour name`);
  if (s.startsWith('#') || /^(rgb|hsl)/i.test(s)) c.setStyle(s);
  else c.setColorName(s.toLowerCase());
  return c;
}

/** Options of {@link makeBackdropBall}. */
export interface BackdropBallOptions {
  readonly color: string;
  readonly opacity: number;
  readonly specular?: string;
  readonly shininess?: number;
}

/**
 * The translucent ball behind a view's curves, as three.js Phong shades it, but drawn as one square
 * facing the camera whose fragments find the sphere themselves (ray and sphere meet in closed form):
 * the normal, the lighting and the depth of each pixel are those of the true sphere, so dots behind
 * the ball are tinted by it and dots in front are not, exactly as with a tessellated sphere. Two
 * triangles instead of thousands, and a silhouette that is round at any zoom. The triangles mattered:
 * under software WebGL the 48 × 32 sphere was the largest single cost of a frame of the sphere view.
 * The ball is centred on its object's origin; its radius is in the object's units (scale 1).
 */
export function makeBackdropBall(radius: number, opts: BackdropBallOptions): Mesh {
  const material = new MeshPhongMaterial({
    color: opts.color,
    specular: opts.specular ?? '#111111',
    shininess: opts.shininess ?? 30,
    transparent: true,
    opacity: opts.opacity,
    depthWrite: false,
  });
  material.onBeforeCompile = (shader) => {
    shader.uniforms.ballRadius = { value: radius };
    shader.vertexShader = shader.vertexShader
      .replace('void main() {', 'uniform float ballRadius;\nvarying vec3 vBallCenter;\nvoid main() {')
      .replace(
        '#include <project_vertex>',
        `#include <project_vertex>
        {
          // A square about the centre, across the line of sight, just wider than the silhouette.
          vec3 c = (modelViewMatrix * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
          float d = length(c);
          float s = 1.2 * ballRadius * d / sqrt(max(d * d - ballRadius * ballRadius, 1e-6));
          mvPosition = vec4(c + vec3(position.xy * s, 0.0), 1.0);
          gl_Position = projectionMatrix * mvPosition;
          vBallCenter = c;
        }`,
      );
    shader.fragmentShader = shader.fragmentShader
      .replace('void main() {', 'uniform float ballRadius;\nuniform mat4 projectionMatrix;\nvarying vec3 vBallCenter;\nvoid main() {')
      .replace(
        '#include <normal_fragment_begin>',
        `// The nearer point where the ray from the eye (the origin of view space) meets the sphere.
        vec3 rayDir = normalize(-vViewPosition);
        float rb = dot(rayDir, vBallCenter);
        float rdisc = rb * rb - dot(vBallCenter, vBallCenter) + ballRadius * ballRadius;
        if (rdisc < 0.0) discard;
        vec3 ballPos = rayDir * (rb - sqrt(rdisc));
        vec4 ballClip = projectionMatrix * vec4(ballPos, 1.0);
        gl_FragDepth = 0.5 * (ballClip.z / ballClip.w) + 0.5;
        float faceDirection = 1.0;
        vec3 normal = normalize(ballPos - vBallCenter);
        vec3 nonPerturbedNormal = normal;`,
      )
      .replace('#include <lights_fragment_begin>', ShaderChunk.lights_fragment_begin.replaceAll('vViewPosition', '(-ballPos)'));
  };
  material.customProgramCacheKey = () => 'quatlab-backdrop-ball';
  const mesh = new Mesh(new PlaneGeometry(2, 2), material);
  // The square is placed by the vertex shader, not by its geometry's bounds.
  mesh.frustumCulled = false;
  return mesh;
}
