/**
 * Whether the browser has WebGL 2, and whether it runs in software, without loading three.js: the
 * widgets ask before they fetch the 3-D views (three.js is loaded only when a view is about to show).
 */
let webglAvailable: boolean | undefined;
let softwareRenderer = false;

function probe(): void {
  if (webglAvailable !== undefined) return;
  try {
    const canvas = document.createElement('canvas');
    const gl = canvas.getContext('webgl2');
    if (!gl) return settle(false, '');
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    settle(true, String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? ''));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
  } catch {
    settle(false, '');
  }
}

/**
 * Whether this browser can give three.js (r163+, WebGL 2 only) a context. Tried once on a scratch
 * canvas whose context is released at once, so the probe does not count against the page's limit.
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

/** Reads what a probe found: whether there is a context, and the GPU's renderer string. */
function settle(available: boolean, renderer: string): void {
  webglAvailable = available;
  softwareRenderer = available && /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
}

/**
 * The probe for a worker, on an OffscreenCanvas (as `probe`): posts `[hasContext, rendererName]`. A
 * string, not a function's source, so that no bundler helper can creep into it.
 */
const WORKER_PROBE = `let r = [false, ''];
try {
  const gl = new OffscreenCanvas(1, 1).getContext('webgl2');
  if (gl) {
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    r = [true, String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) || '')];
    const lose = gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
  }
} catch (e) {}
postMessage(r);`;

/** A worker probing meanwhile (see `probeSoon`). */
let probing: Worker | undefined;

/**
 * Starts the probe early: called by a page while its 3-D widgets' code downloads, so that the widgets'
 * set-up finds the answer ready. Creating a context is a wait for the GPU process (50–60 ms of one
 * main-thread task under SwiftShader, all of it blocking time), so it is done in a worker, on an
 * OffscreenCanvas, where the browser has one; the main thread only reads the answer. Without
 * OffscreenCanvas WebGL 2 in workers, or when the worker cannot start (a Content-Security-Policy
 * without `blob:`) or finds no context, the probe runs on the main thread in a task of its own, as
 * before. A widget asking before the worker has answered probes at once on the main thread.
 */
export function probeSoon(): void {
  if (webglAvailable !== undefined || probing) return;
  const fallback = () => {
    probing?.terminate();
    probing = undefined;
    if (webglAvailable === undefined) setTimeout(probe, 0);
  };
  if (typeof Worker !== 'function' || typeof OffscreenCanvas !== 'function') return fallback();
  let url = '';
  try {
    url = URL.createObjectURL(new Blob([WORKER_PROBE], { type: 'text/javascript' }));
    probing = new Worker(url);
  } catch {
    if (url) URL.revokeObjectURL(url);
    return fallback();
  }
  probing.onmessage = (e: MessageEvent<[boolean, string]>) => {
    URL.revokeObjectURL(url);
    const [available, renderer] = Array.isArray(e.data) ? e.data : [false, ''];
    // No context in a worker says little about the page (OffscreenCanvas WebGL may be missing): ask there.
    if (available && webglAvailable === undefined) settle(true, String(renderer));
    fallback();
  };
  probing.onerror = () => {
    URL.revokeObjectURL(url);
    fallback();
  };
}
