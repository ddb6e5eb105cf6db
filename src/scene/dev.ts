/**
 * Dev harness for the three.js views (served by vite at /src/scene/dev.html): the sphere, the ball and
 * the letter R on the Table 5.1 keys, wired by hand the way a widget would wire them.
 */
import { sampleCurve, type InterpMethod } from '../lib/interp/index.ts';
import { mul } from '../lib/quat/algebra.ts';
import type { Quat } from '../lib/quat/types.ts';
import { getPreset } from '../lib/presets/index.ts';
import { liftFromSphere, type Coord } from './convert.ts';
import { createBallView } from './ball.ts';
import { createObjectView } from './object.ts';
import { createSphereView } from './sphere.ts';
import type { CurveData } from './plot.ts';
import { runSceneSelfTest } from './selftest.ts';

const METHODS: { name: InterpMethod; color: string }[] = [
  { name: 'slerp', color: '#0072B2' },
  { name: 'squad', color: '#D55E00' },
  { name: 'lineuler', color: '#CC79A7' },
  { name: 'linmat', color: '#E69F00' },
  { name: 'lerp', color: '#56B4E9' },
  { name: 'nlerp', color: '#7A7A7A' },
  { name: 'bezier', color: '#222222' },
  { name: 'hermite', color: '#8C6D31' },
];
const params = new URLSearchParams(location.search);
const FRAMES = Number(params.get('frames') ?? 200);
const shown = (params.get('methods') ?? 'slerp,squad,lineuler').split(',');

let keys: Quat[] = [...getPreset(params.get('preset') ?? 'table51').keys];
let dropped: Coord = (params.get('dropped') as Coord) ?? 'z';
let frame = 0;
let curves: CurveData[] = [];

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const sphereCanvas = $<HTMLCanvasElement>('sphere');
const ballCanvas = $<HTMLCanvasElement>('ball');
const objectCanvas = $<HTMLCanvasElement>('object');
const sphere = createSphereView(sphereCanvas);
const ball = createBallView(ballCanvas);
const object = createObjectView(objectCanvas);
for (const [v, c] of [[sphere, sphereCanvas], [ball, ballCanvas], [object, objectCanvas]] as const) {
  new ResizeObserver(() => v.resize(c.clientWidth, c.clientHeight)).observe(c);
}

$('legend').innerHTML = '';
for (const m of METHODS.filter((m) => shown.includes(m.name))) {
  const s = document.createElement('span');
  const i = document.createElement('i');
  i.style.background = m.color;
  s.append(i, m.name);
  $('legend').append(s);
}

function recompute(): void {
  curves = METHODS.filter((m) => shown.includes(m.name)).map((m) => {
    const c = sampleCurve(m.name, keys, FRAMES);
    return { name: m.name, color: m.color, frames: c.frames, keyIndices: c.keyIndices };
  });
  sphere.update({ keys, curves, dropped, cursorFrame: frame });
  ball.update({ keys, curves, cursorFrame: frame });
  object.setGhosts(keys);
  showFrame();
}

function showFrame(): void {
  const f = curves[0]?.frames;
  if (!f) return;
  const i = Math.min(frame, f.length / 4 - 1);
  object.setRotation([f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]]);
  sphere.setCursor(frame);
  ball.setCursor(frame);
  $<HTMLInputElement>('scrub').value = String(frame);
}

// Key dragging on the sphere, as the widget does it: pick, disable orbit, lift the hit point.
let dragged = -1;
sphereCanvas.addEventListener('pointerdown', (e) => {
  const i = sphere.pickKey(e.clientX, e.clientY);
  if (i < 0) return;
  dragged = i;
  sphere.setDragging(true);
  sphere.setSelected(i);
  sphereCanvas.setPointerCapture(e.pointerId);
});
sphereCanvas.addEventListener('pointermove', (e) => {
  if (dragged < 0) {
    sphere.setHover(sphere.pickKey(e.clientX, e.clientY));
    return;
  }
  const p = sphere.pointOnSphere(e.clientX, e.clientY, true);
  if (!p) return;
  keys = keys.map((k, j) => (j === dragged ? liftFromSphere(p, dropped, 0) : k));
  recompute();
});
const endDrag = (): void => {
  dragged = -1;
  sphere.setDragging(false);
};
sphereCanvas.addEventListener('pointerup', endDrag);
sphereCanvas.addEventListener('pointercancel', endDrag);

// Arcball on the object: turns the selected key (or key 0).
objectCanvas.addEventListener('pointerdown', (e) => {
  object.arcball.begin(e.clientX, e.clientY);
  objectCanvas.setPointerCapture(e.pointerId);
});
objectCanvas.addEventListener('pointermove', (e) => {
  if (e.buttons === 0) return;
  const inc = object.arcball.move(e.clientX, e.clientY);
  const f = curves[0].frames;
  const i = Math.min(frame, f.length / 4 - 1);
  object.setRotation(mul(inc, [f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]]));
});
objectCanvas.addEventListener('pointerup', () => object.arcball.end());

let playing = 0;
$('play').addEventListener('click', () => {
  if (playing) {
    cancelAnimationFrame(playing);
    playing = 0;
    return;
  }
  const step = (): void => {
    frame = (frame + 1) % FRAMES;
    showFrame();
    playing = requestAnimationFrame(step);
  };
  playing = requestAnimationFrame(step);
});
$('scrub').setAttribute('max', String(FRAMES - 1));
$('scrub').addEventListener('input', (e) => {
  frame = Number((e.target as HTMLInputElement).value);
  showFrame();
});
$<HTMLSelectElement>('dropped').value = dropped;
$('dropped').addEventListener('change', (e) => {
  dropped = (e.target as HTMLSelectElement).value as Coord;
  recompute();
});
let suspended = false;
$('suspend').addEventListener('click', () => {
  suspended = !suspended;
  for (const v of [sphere, ball, object]) (suspended ? v.suspend() : v.resume());
});

frame = Number(params.get('frame') ?? 0);
recompute();
Object.assign(window, {
  quatlabViews: { sphere, ball, object, get keys() { return keys; } },
  quatlabSceneSelfTest: runSceneSelfTest,
});
