/**
 * Whether the browser has WebGL 2, and whether it runs in software, without loading three.js: the
 * widgets ask before they fetch the 3-D views (three.js is loaded only when a view is about to show).
 */
let webglAvailable: boolean | undefined;
let softwareRenderer = false;

/**
 * The attributes of every view's context (three.js's own choice, renderer.ts), the probe's too: under
 * software WebGL the probe's context is then the first view's (see {@link takeProbeCanvas}).
 */
export function contextAttributes(antialias: boolean): WebGLContextAttributes {
  return {
    alpha: true,
    depth: true,
    stencil: false,
    antialias,
    premultipliedAlpha: true,
    preserveDrawingBuffer: false,
    powerPreference: 'low-power',
    failIfMajorPerformanceCaveat: false,
  };
}

/** Under software WebGL: the probe's canvas, its context still live, until a view takes it or SPARE_MS pass. */
let spare: HTMLCanvasElement | undefined;
let spareTimer: ReturnType<typeof setTimeout> | undefined;
const SPARE_MS = 10_000;

/** Gives up a WebGL context at once (the browser counts live contexts, about 16 a page); a lost one is left alone (losing it again makes WebGL warn). */
export function loseContext(gl: WebGLRenderingContext | WebGL2RenderingContext | null | undefined): void {
  if (gl && !gl.isContextLost()) gl.getExtension('WEBGL_lose_context')?.loseContext();
}

/** The WebGL 2 context of a canvas that has one (asking a canvas without one would create it). */
function contextOf(canvas: HTMLCanvasElement | undefined): WebGL2RenderingContext | undefined {
  return (canvas?.getContext('webgl2') as WebGL2RenderingContext | null) ?? undefined;
}

function probe(): void {
  if (webglAvailable !== undefined) return;
  try {
    const canvas = document.createElement('canvas');
    // Without multisampling, as views ask for under software WebGL (the only case its context is kept).
    const gl = canvas.getContext('webgl2', contextAttributes(false));
    webglAvailable = gl !== null;
    if (gl) {
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
      softwareRenderer = /swiftshader|llvmpipe|softpipe|software/i.test(name);
      if (softwareRenderer) {
        spare = canvas;
        spareTimer = setTimeout(() => loseContext(contextOf(takeProbeCanvas())), SPARE_MS);
      } else loseContext(gl);
    }
  } catch {
    webglAvailable = false;
  }
}

/**
 * Under software WebGL, the probe's canvas with its context still live (made with the attributes a view
 * asks for there), for the first view that is about to draw: creating a context is a wait for the GPU
 * process, tens of milliseconds of the page's main thread while it loads, so the page makes one fewer.
 * Once; undefined afterwards, with a GPU, or when no view took it within 10 s (it is then released).
 */
export function takeProbeCanvas(): HTMLCanvasElement | undefined {
  const c = spare;
  spare = undefined;
  clearTimeout(spareTimer);
  // The browser may have taken it meanwhile (a page past its limit of live contexts).
  return c && !contextOf(c)?.isContextLost() ? c : undefined;
}

/**
 * Whether this browser can give three.js (r163+, WebGL 2 only) a context. Tried once on a scratch
 * canvas whose context is released at once with a GPU, so the probe does not count against the page's
 * limit, and kept for the first view under software WebGL.
 */
export function hasWebGL(): boolean {
  probe();
  return webglAvailable as boolean;
}

/**
 * Whether WebGL runs on the CPU (SwiftShader, llvmpipe: school machines without a GPU driver, headless
 * test browsers). There every pixel counts, so views then skip multisampling and draw at pixel ratio 1.
 */
export function isSoftwareWebGL(): boolean {
  probe();
  return softwareRenderer;
}

/** Whether the probe has run (hasWebGL and isSoftwareWebGL then answer at once). */
export function webglKnown(): boolean {
  return webglAvailable !== undefined;
}

/**
 * Runs the probe in a task of its own (it creates a context, a wait for the GPU process): called by a
 * page while its 3-D widgets' code downloads, so that the widgets' set-up finds the answer ready.
 */
export function probeSoon(): void {
  if (webglAvailable === undefined) setTimeout(probe, 0);
}
