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
 * What the worker of `probeSoon` runs: a WebGL 2 context on an OffscreenCanvas, released at once, then
 * a message. A string, not a function's source, so that no bundler helper can creep into it.
 */
const WORKER_WARM_UP = `try {
  const gl = new OffscreenCanvas(1, 1).getContext('webgl2');
  const lose = gl && gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
} catch (e) {}
postMessage(0);`;

/** The worker of `probeSoon` while it runs. */
let warming: Worker | undefined;

/**
 * Starts the probe early: called by a page while its 3-D widgets' code downloads, so that the widgets'
 * set-up finds the answer ready. The page's first WebGL context is a long wait for the GPU process
 * (30–80 ms of one main-thread task under SwiftShader, all of it blocking time), most of it for
 * setting up the page's connection to the GPU process, which every later context shares, workers'
 * included. So a worker first creates a context on an OffscreenCanvas, off the main thread, and only
 * then does the probe run on the page's thread, in a task of its own, about 13 ms now. The answer is
 * the page's own (a browser can refuse WebGL to canvas elements and still give it to an
 * OffscreenCanvas: Chromium's --disable-webgl). Without workers or OffscreenCanvas, or when the worker
 * cannot start (a Content-Security-Policy without `blob:`), the probe runs at once in a task of its own,
 * as before; a widget asking before the answer probes there and then.
 */
export function probeSoon(): void {
  if (webglAvailable !== undefined || warming) return;
  const probeNext = () => {
    warming?.terminate();
    warming = undefined;
    if (webglAvailable === undefined) setTimeout(probe, 0);
  };
  if (typeof Worker !== 'function' || typeof OffscreenCanvas !== 'function') return probeNext();
  let url = '';
  try {
    url = URL.createObjectURL(new Blob([WORKER_WARM_UP], { type: 'text/javascript' }));
    warming = new Worker(url);
  } catch {
    if (url) URL.revokeObjectURL(url);
    return probeNext();
  }
  warming.onmessage = warming.onerror = () => {
    URL.revokeObjectURL(url);
    probeNext();
  };
}
