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
    webglAvailable = gl !== null;
    if (gl) {
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
      softwareRenderer = /swiftshader|llvmpipe|softpipe|software/i.test(name);
      gl.getExtension('WEBGL_lose_context')?.loseContext();
    }
  } catch {
    webglAvailable = false;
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

/**
 * Runs the probe in a task of its own (it creates a context, a wait for the GPU process): called by a
 * page while its 3-D widgets' code downloads, so that the widgets' set-up finds the answer ready.
 */
export function probeSoon(): void {
  if (webglAvailable === undefined) setTimeout(probe, 0);
}
