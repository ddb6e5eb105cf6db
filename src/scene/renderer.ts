/**
 * One WebGL renderer per view, managed for pages with many views: created lazily, released while the
 * view is off screen, recovered after a context loss, and drawing on demand rather than in a loop.
 *
 * Why: browsers keep only about 16 live WebGL contexts per page and silently drop the oldest beyond
 * that, so ten embedded widgets must not all hold one. A suspended view frees its context with
 * WEBGL_lose_context (the browser then stops counting it) and asks for it back on resume; three.js
 * re-uploads geometries, materials and textures after `webglcontextrestored` by itself.
 *
 * Creation is staged in short main-thread tasks, so that a view mounting on a page is a run of short
 * tasks rather than one of 150 ms and more under software WebGL: the view's deferred building steps
 * (`defer`: labels, the letter's geometry, the curves), about 8 ms of them a task, then the context
 * (`getContext`: one task, the GPU process creates it meanwhile and this thread waits for it), then
 * three.js's renderer on that context (its capabilities and state), then compiling and the first
 * frame (`compileFirst`).
 */
import { Texture, WebGLRenderer, type Camera, type Material, type Object3D, type Scene } from 'three';

import { createReadback, type Readback } from './readback.ts';
import { contextAttributes, isSoftwareWebGL, loseContext, takeProbeCanvas } from './webgl.ts';

/** Options shared by every view's renderer. */
export interface RenderHostOptions {
  /** Start without a context; the first `resume()` creates it (for views not yet scrolled into view). */
  readonly suspended?: boolean;
  /** Called when the browser takes the context away (not when `suspend()` does). */
  readonly onContextLost?: () => void;
  /** Called when a context lost by the browser is back (a redraw is already scheduled). */
  readonly onContextRestored?: () => void;
  /**
   * Largest device pixel ratio used for the drawing buffer (default 2: sharp, yet cheap on phones;
   * 1 under software WebGL).
   */
  readonly maxPixelRatio?: number;
  /**
   * Multisampled edges (default: on, except under software WebGL, where 4× multisampling more than
   * doubles the cost of a frame).
   */
  readonly antialias?: boolean;
  /**
   * Treat frames rendered back to back (less than ~120 ms apart: a drag, a stream of solver updates)
   * as animation, with the adaptive resolution of `setMoving`, and redraw at full resolution once they
   * stop. Default: on under software WebGL only, where each frame's pixels cost main-thread time.
   */
  readonly adaptive?: boolean;
  /**
   * Draw into a canvas off the page and show each frame through the given canvas's 2-D context,
   * copied without waiting (scene/readback.ts). Default: on under software WebGL only, where the
   * compositor would otherwise read every frame back on the main thread and wait for it.
   */
  readonly asyncReadback?: boolean;
}

/** What a view hands to its host besides the options. */
export interface RenderHostHooks {
  /** Renders the view; returns true when it wants another frame right away (camera damping). */
  draw(renderer: WebGLRenderer): boolean;
  /**
   * Compiles the view's shaders without drawing, e.g. `compileInChunks(renderer, scene, camera)`; the host
   * calls it on a new or restored context and draws only once it has resolved, so compiling and linking
   * happen off the main thread (KHR_parallel_shader_compile) instead of blocking the first frame.
   */
  compile?(renderer: WebGLRenderer): Promise<unknown>;
  /**
   * After compiling, before the first frame: hands `later` the view's one-off GPU uploads (e.g.
   * `() => renderer.initTexture(texture)` for each label), which the host runs in short tasks of their own.
   */
  warm?(renderer: WebGLRenderer, later: (upload: () => void) => void): void;
  /** Frees the view's GPU objects (not the objects themselves) just before the context is given up. */
  release?(): void;
}

/** The renderer of one view. */
export interface RenderHost {
  /** The renderer, or null while none has been created (suspended from the start, or no WebGL). */
  readonly renderer: WebGLRenderer | null;
  /** True between `suspend()` and `resume()`. */
  readonly suspended: boolean;
  /** True while the browser has taken the context away. */
  readonly contextLost: boolean;
  /** Asks for one render at the next animation frame; repeated calls before it coalesce. */
  invalidate(): void;
  /**
   * A building step of the view that the first picture needs but the view's creation does not (a
   * label's texture, a geometry): run before the context is created, in tasks of at most about 8 ms
   * (several steps to a task when they are quick); when the host is past that stage, at once, up to
   * about 8 ms of steps a task, the rest in tasks of their own. Every step has run before anything is
   * drawn or captured. A step with the `key` of one still waiting takes its place (a view updated before
   * it was first drawn, while it waits off screen, or faster than its steps run, builds only its latest
   * data).
   */
  defer(step: () => void, key?: string): void;
  /** Renders immediately (when a context is live); returns whether it did. */
  renderNow(): boolean;
  /** Sets the drawing buffer to `width` × `height` CSS pixels; the canvas's CSS size is the caller's. */
  resize(width: number, height: number): void;
  /** Releases the WebGL context (rendering stops; the scene stays in memory). */
  suspend(): void;
  /** Gets a context back (creating the renderer the first time) and redraws. */
  resume(): void;
  /** The current picture as ImageData, rendered now; null when no context is live. */
  capture(): ImageData | null;
  /**
   * Marks the view as animating (playback) or still. While animating, the drawing buffer's resolution
   * follows the frame rate: below about 52 frames a second it steps down (to half the linear
   * resolution at most), and back up when frames come fast again. A still view is always drawn at
   * full resolution. With software WebGL the cost of a frame is its pixel count, so this is what keeps
   * playback at 60 frames a second there; with a GPU the resolution does not move.
   */
  setMoving(moving: boolean): void;
  /** The current fraction of the full pixel ratio (1 unless animating on a slow renderer). */
  readonly resolutionScale: number;
  /**
   * Pictures that have reached the visible canvas: every render, or with the asynchronous read-back
   * every copy put on the page (a render whose copy was overtaken by a newer one is not counted).
   */
  readonly framesShown: number;
  /** Frees the renderer, its context and its listeners. The host is unusable afterwards. */
  dispose(): void;
}

/** Adaptive resolution while animating: lowest scale, step, and the frame-time band kept, ms. */
const MIN_SCALE = 0.5;
const SCALE_STEP = 0.1;
const SLOW_MS = 19.2;
const FAST_MS = 17.6;
/**
 * Main-thread time, ms, of the tasks that build, compile and warm a new view: short enough that the
 * longest stays well under Lighthouse's 50 ms even with its 4× CPU slow-down.
 */
const SLICE_MS = 8;
/** Frames between two resolution changes (a change reallocates the drawing buffer). */
const ADAPT_EVERY = 4;

/** Creates the renderer host of a view drawing into `canvas`. */
export function createRenderHost(canvas: HTMLCanvasElement, hooks: RenderHostHooks, opts: RenderHostOptions = {}): RenderHost {
  const { draw } = hooks;
  let renderer: WebGLRenderer | null = null;
  let suspended = opts.suspended ?? false;
  let lost = false;
  let restorePending = false;
  let lostByBrowser = false;
  let disposed = false;
  let frame = 0;
  let width = Math.max(1, canvas.clientWidth || canvas.width || 300);
  let height = Math.max(1, canvas.clientHeight || canvas.height || 150);
  const maxRatio = opts.maxPixelRatio ?? (isSoftwareWebGL() ? 1 : 2);
  let moving = false;
  /** Resolution scale while moving; kept between playbacks, so the next one starts where this one ended. */
  let motionScale = 1;
  let scale = 1;
  let lastFrameAt = 0;
  let meanFrameMs = 0;
  let framesSinceAdapt = 0;
  const adaptive = opts.adaptive ?? isSoftwareWebGL();
  let settleTimer = 0;
  const offPage = opts.asyncReadback ?? isSoftwareWebGL();
  /** The canvas three.js draws into: the given one, or one off the page copied into it. */
  const antialias = opts.antialias ?? !isSoftwareWebGL();
  // Under software WebGL the first view that is to draw at once takes the probe's canvas and context.
  const probed = offPage && !suspended && !antialias ? takeProbeCanvas() : undefined;
  const glCanvas = probed ?? (offPage ? document.createElement('canvas') : canvas);
  let readback: Readback | undefined;
  /** Renders so far (what reaches the page without the read-back). */
  let renders = 0;
  /** A frame was asked for while every readback slot was busy: draw it once one is free. */
  let held = false;
  /** suspend() asked for the context loss and the browser has not delivered it yet. */
  let lossRequested = false;
  /** The shaders of a new context are being compiled (hooks.compile): no frame until they are. */
  let compiling = false;
  /** Building steps handed to `defer` and not run yet. */
  const steps: { run: () => void; key?: string }[] = [];
  /** When the current task ran its first step after the creation (performance.now()), or −1. */
  let sliceStart = -1;
  /** The steps left over by a task past its budget are being run in tasks of their own. */
  let draining = false;
  /** Number of the staged creation in progress (0: none); a newer number or 0 stops an older one. */
  let creating = 0;
  let creations = 0;

  /**
   * Starts compiling the view's shaders on a fresh context and draws when they are ready, so that no
   * single task of the page waits for the GPU process. Where the browser cannot report a program's
   * status without blocking (no KHR_parallel_shader_compile, e.g. SwiftShader), the GPU process still
   * compiles on its own thread: a fence after the compile commands says when it has got through them
   * (`gpuCaughtUp`). The view's data (curves, keys) is in the scene by then: it was built in the steps
   * before the context (`defer`). Then each program's first use (three.js reads its status, uniforms and
   * attributes, one round trip to the GPU process each) and each texture's upload run in short tasks
   * (`inSlices`), and only then is the first frame drawn: a few short tasks instead of one long one (under
   * SwiftShader the first frame of a sphere view was one task of about 250 ms; the longest is now the
   * view's creation).
   */
  function compileFirst(): void {
    if (!hooks.compile || !renderer) return;
    const r = renderer;
    const compile = hooks.compile;
    compiling = true;
    const parallel = r.extensions.has('KHR_parallel_shader_compile');
    const stale = () => disposed || renderer !== r || r.getContext().isContextLost();
    const step = async (): Promise<void> => {
      await nextTask(); // creating the renderer was one task; compiling is the next
      await compile(r);
      if (!parallel && !stale()) await gpuCaughtUp(r.getContext() as WebGL2RenderingContext);
      const programs = [...(r.info.programs ?? [])];
      await inSlices(() => {
        programs.shift()?.getUniforms();
        return programs.length > 0;
      }, stale);
      if (stale()) return;
      hooks.warm?.(r, (fn) => pendingUploads.push(fn));
      await inSlices(() => {
        pendingUploads.shift()?.();
        return pendingUploads.length > 0;
      }, stale);
    };
    const pendingUploads: (() => void)[] = [];
    void step()
      .catch(() => undefined) // a failed compile shows in the first render, as without this step
      .then(() => {
        if (renderer !== r) return;
        compiling = false;
        invalidate();
      });
  }

  function onLost(event: Event): void {
    event.preventDefault(); // allows restoration (three.js does the same)
    lost = true;
    lossRequested = false;
    cancel();
    readback?.reset();
    // Drop the GPU objects of the dead context now (WebGL ignores calls on a lost context), so none
    // is deleted later against the restored one.
    if (!suspended) hooks.release?.();
    if (restorePending) {
      // resume() came before the browser had delivered the loss. Restoring is allowed only once this
      // event's dispatch is over, so ask in a fresh task.
      restorePending = false;
      setTimeout(() => {
        if (!disposed && !suspended && lost) renderer?.forceContextRestore();
      }, 0);
    } else if (!suspended) {
      lostByBrowser = true;
      opts.onContextLost?.();
    }
  }

  function onRestored(): void {
    lost = false;
    if (suspended) {
      // Restored by the browser while we are meant to be idle: give it back again.
      lossRequested = true;
      renderer?.forceContextLoss();
      return;
    }
    compileFirst();
    invalidate();
    if (lostByBrowser) {
      lostByBrowser = false;
      opts.onContextRestored?.();
    }
  }

  glCanvas.addEventListener('webglcontextlost', onLost);
  glCanvas.addEventListener('webglcontextrestored', onRestored);

  /** Runs every building step not run yet (before a picture: capture, an early render). */
  function runSteps(): void {
    while (steps.length) runStep();
  }

  /** Runs the oldest waiting step; one that throws does not stop the view's creation (its error is reported). */
  function runStep(): void {
    const step = steps.shift();
    try {
      step?.run();
    } catch (e) {
      setTimeout(() => {
        throw e;
      }, 0);
    }
  }

  /** The context three.js would ask for itself, with the same attributes (WebGLRenderer's `getContext`). */
  function openContext(): WebGL2RenderingContext | null {
    return glCanvas.getContext('webgl2', contextAttributes(antialias)) as WebGL2RenderingContext | null;
  }

  /**
   * Creates the renderer in stages (see the header): the building steps in short tasks, then the
   * context and the renderer in a task each. Stops before the context if the view is suspended or disposed meanwhile (the next
   * `resume` goes on from there); `createNow` finishes it at once.
   */
  function createStaged(): void {
    if (renderer || creating) return;
    const token = (creating = ++creations);
    const current = () => creating === token && !disposed;
    const stop = () => !current() || suspended;
    void (async () => {
      // The view hands its steps to `defer` after creating the host: the first task looks for them.
      await nextTask();
      await inSlices(() => {
        runStep();
        return steps.length > 0;
      }, stop);
      if (stop()) return void (creating === token && (creating = 0));
      const gl = openContext();
      await nextTask();
      if (disposed && !renderer) return loseContext(gl);
      if (creating !== token) return; // finished meanwhile by createNow
      creating = 0;
      finishCreate(gl);
    })();
  }

  /** Finishes the creation in this task (a picture is wanted now). */
  function createNow(): void {
    creating = 0;
    runSteps();
    if (!renderer) finishCreate(openContext());
  }

  /**
   * three.js's renderer on the context (null: none could be had, and three.js says why when it tries
   * again itself), then compiling and the first frame. Suspended meanwhile: the context is given up
   * at once, as `suspend` does, and `resume` restores it.
   */
  function finishCreate(gl: WebGL2RenderingContext | null): void {
    runSteps();
    renderer = new WebGLRenderer({
      canvas: glCanvas,
      context: gl ?? undefined,
      antialias,
      alpha: true,
      powerPreference: 'low-power',
    });
    renderer.setClearColor(0x000000, 0);
    if (offPage) {
      readback = createReadback(renderer.getContext() as WebGL2RenderingContext, canvas, () => {
        if (held) {
          held = false;
          invalidate();
        }
      });
    }
    applySize();
    if (suspended) {
      lossRequested = true;
      renderer.forceContextLoss();
      return;
    }
    compileFirst();
    invalidate();
  }

  function applySize(): void {
    if (!renderer) return;
    const ratio = Math.min(maxRatio, typeof devicePixelRatio === 'number' ? devicePixelRatio : 1) * scale;
    renderer.setPixelRatio(ratio);
    renderer.setSize(width, height, false);
  }

  function cancel(): void {
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
  }

  function live(): boolean {
    return !disposed && !suspended && !lost && renderer !== null;
  }

  /**
   * Resolves once the GPU process has executed every command issued so far (a WebGL 2 fence, polled
   * between tasks: reading a fence's status never blocks), or after `timeout` ms at the latest.
   */
  function gpuCaughtUp(gl: WebGL2RenderingContext, timeout = 3000): Promise<void> {
    const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (!sync) return nextTask();
    gl.flush();
    const until = performance.now() + timeout;
    return new Promise((done) => {
      const poll = () => {
        if (gl.isContextLost() || disposed || performance.now() > until || gl.getSyncParameter(sync, gl.SYNC_STATUS) === gl.SIGNALED) {
          if (!gl.isContextLost()) gl.deleteSync(sync);
          done();
        } else setTimeout(poll, 16);
      };
      setTimeout(poll, 16);
    });
  }

  /** Tracks the interval between animation frames while moving and adapts the resolution. */
  function adapt(dt: number): void {
    if (!(dt > 0) || dt > 250) return; // first frame, or a pause (tab hidden, GC): not a frame time
    meanFrameMs = meanFrameMs > 0 ? 0.75 * meanFrameMs + 0.25 * dt : dt;
    if (++framesSinceAdapt < ADAPT_EVERY) return;
    let next = motionScale;
    // A frame's cost is about proportional to its pixel count, the square of the scale: far too slow
    // frames jump most of the way at once, nearly right ones step.
    if (meanFrameMs > SLOW_MS) next = Math.max(MIN_SCALE, Math.min(motionScale - SCALE_STEP, motionScale * Math.sqrt(FAST_MS / meanFrameMs)));
    else if (meanFrameMs < FAST_MS) next = Math.min(1, motionScale + SCALE_STEP);
    if (next !== motionScale) {
      motionScale = Math.round(next * 100) / 100;
      scale = motionScale;
      framesSinceAdapt = 0;
      meanFrameMs = 0;
      applySize();
    }
  }

  /** After back-to-back frames at a lowered resolution: one sharp frame once they have stopped. */
  function settleSoon(): void {
    clearTimeout(settleTimer);
    settleTimer = window.setTimeout(() => {
      settleTimer = 0;
      if (moving || scale === 1 || disposed) return;
      scale = 1;
      applySize();
      lastFrameAt = 0;
      invalidate();
    }, 160);
  }

  function tick(now: number): void {
    frame = 0;
    if (!live() || compiling) return;
    const dt = lastFrameAt > 0 ? now - lastFrameAt : Infinity;
    lastFrameAt = now;
    if (moving) adapt(dt);
    else if (adaptive && dt < 120) {
      if (scale !== motionScale) {
        scale = motionScale;
        applySize();
      }
      adapt(dt);
      settleSoon();
    } else {
      meanFrameMs = 0;
      framesSinceAdapt = 0;
    }
    if (readback && !readback.ready()) {
      // Every copy is still on its way: draw when one has arrived (the GPU process is the bottleneck).
      held = true;
      return;
    }
    render();
  }

  /**
   * A step handed over after the creation: run at once while the task's steps have taken less than
   * SLICE_MS, otherwise (a dozen curves of 5,000 frames replaced at once) kept with the later ones for
   * tasks of their own, and all run before the next picture at the latest.
   */
  function deferAfterCreation(run: () => void): boolean {
    if (steps.length === 0) {
      const now = performance.now();
      if (sliceStart < 0) {
        sliceStart = now;
        queueMicrotask(() => (sliceStart = -1));
      }
      if (now - sliceStart < SLICE_MS) {
        run();
        return true;
      }
    }
    if (!draining) {
      draining = true;
      void (async () => {
        await nextTask();
        await inSlices(() => {
          runStep();
          return steps.length > 0;
        }, () => disposed || steps.length === 0);
        draining = false;
      })();
    }
    return false;
  }

  /** Draws the view and, off the page, queues the copy to the visible canvas. */
  function render(): void {
    runSteps();
    const again = draw(renderer as WebGLRenderer);
    renders++;
    // No free slot (a draw outside tick()): draw again once a copy has arrived, or the frame is lost.
    if (readback && !readback.queue(glCanvas.width, glCanvas.height)) held = true;
    if (again) invalidate();
  }

  function invalidate(): void {
    if (frame || !live()) return;
    frame = requestAnimationFrame(tick);
  }

  if (!suspended) createStaged();

  return {
    get renderer() {
      return renderer;
    },
    get suspended() {
      return suspended;
    },
    get contextLost() {
      return lost;
    },
    invalidate,
    defer(run, key) {
      if (renderer && deferAfterCreation(run)) return;
      const i = key === undefined ? -1 : steps.findIndex((s) => s.key === key);
      if (i >= 0) steps[i].run = run;
      else steps.push({ run, key });
    },
    renderNow() {
      if (!disposed && !suspended && !renderer) createNow();
      if (!live()) return false;
      cancel();
      render();
      return true;
    },
    resize(w, h) {
      if (!(w > 0) || !(h > 0)) return; // a hidden container reports 0 × 0: keep the last size
      width = w;
      height = h;
      applySize();
      invalidate();
    },
    suspend() {
      if (disposed || suspended) return;
      suspended = true;
      restorePending = false;
      cancel();
      if (renderer && !lost) {
        hooks.release?.();
        readback?.reset();
        lossRequested = true;
        renderer.forceContextLoss();
      }
    },
    resume() {
      if (disposed || !suspended) return;
      suspended = false;
      if (!renderer) {
        createStaged();
      } else if (lost) {
        renderer.forceContextRestore();
      } else {
        // suspend() asked for the loss but the browser has not delivered it yet.
        restorePending = true;
      }
    },
    capture() {
      if (!disposed && !suspended && !renderer) createNow();
      if (!live()) return null;
      if (scale !== 1) {
        // Exports and tests get the full resolution, whatever the last animation left.
        scale = 1;
        applySize();
      }
      runSteps();
      draw(renderer as WebGLRenderer);
      // Read back in the same task as the render: the drawing buffer is not preserved.
      const out = document.createElement('canvas');
      out.width = glCanvas.width;
      out.height = glCanvas.height;
      const ctx = out.getContext('2d');
      if (!ctx) return null;
      ctx.drawImage(glCanvas, 0, 0);
      // The visible canvas gets this full-resolution frame too, now or once a readback slot is free.
      if (readback && !readback.queue(glCanvas.width, glCanvas.height)) held = true;
      return ctx.getImageData(0, 0, out.width, out.height);
    },
    setMoving(m) {
      if (m === moving) return;
      moving = m;
      lastFrameAt = 0;
      meanFrameMs = 0;
      framesSinceAdapt = 0;
      clearTimeout(settleTimer);
      const want = m ? motionScale : 1;
      if (want !== scale) {
        scale = want;
        applySize();
        invalidate();
      }
    },
    get resolutionScale() {
      return scale;
    },
    get framesShown() {
      return readback ? readback.presented : renders;
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      creating = 0;
      cancel();
      clearTimeout(settleTimer);
      glCanvas.removeEventListener('webglcontextlost', onLost);
      glCanvas.removeEventListener('webglcontextrestored', onRestored);
      readback?.reset();
      if (renderer) {
        renderer.dispose();
        // Asking twice (suspend() already did, the event is still on its way) makes WebGL warn.
        if (!lost && !lossRequested) renderer.forceContextLoss();
        renderer = null;
      } else if (probed) loseContext(probed.getContext('webgl2')); // the probe's context, taken and never used
    },
  };
}

/** Resolves in a fresh task, after the browser has had the chance to render and handle input. */
function nextTask(): Promise<void> {
  return new Promise((done) => setTimeout(done, 0));
}

/**
 * Calls `next` (which does one piece of work and says whether more is left) in tasks of about
 * `budgetMs` each, until it returns false or `stop()` is true. One piece per task would be shortest,
 * but on a busy page each task waits for the page's other work (frames, charts): with a view's two
 * dozen pieces that put its first picture seconds late.
 */
async function inSlices(next: () => boolean, stop: () => boolean, budgetMs = SLICE_MS): Promise<void> {
  while (!stop()) {
    const start = performance.now();
    let more: boolean;
    do more = next();
    while (more && !stop() && performance.now() - start < budgetMs);
    if (!more) return;
    await nextTask();
  }
}

/**
 * Compiles the programs of everything in `scene` as `renderer.compile` does, object by object in tasks
 * of at most about `budgetMs` each (three.js builds each material's shader source in JavaScript, and
 * compiling a whole scene at once was one task of 30–60 ms under SwiftShader). Resolves when the last
 * chunk has been issued; the GPU process may still be compiling (see `compileFirst`).
 */
export async function compileInChunks(renderer: WebGLRenderer, scene: Object3D, camera: Camera, budgetMs = SLICE_MS): Promise<void> {
  const parts: Object3D[] = [];
  scene.traverseVisible((o) => {
    if ((o as Object3D & { material?: unknown }).material) parts.push(o);
  });
  let i = 0;
  // A part's children are compiled with it; a part compiled twice costs a cache look-up.
  await inSlices(
    () => {
      if (i < parts.length) renderer.compile(parts[i++], camera, scene as Scene);
      return i < parts.length;
    },
    () => false,
    budgetMs,
  );
}

/**
 * The texture uploads of everything in `scene` (labels' canvases, a ball's map), for a view's
 * `warm` hook: each `renderer.initTexture` is one task of the host's warm-up instead of part of the
 * first frame.
 */
export function warmTextures(scene: Object3D, renderer: WebGLRenderer, later: (upload: () => void) => void): void {
  const seen = new Set<Texture>();
  scene.traverse((o) => {
    const m = (o as Object3D & { material?: Material | Material[] }).material;
    for (const mat of Array.isArray(m) ? m : m ? [m] : []) {
      for (const v of Object.values(mat)) {
        if (v instanceof Texture && !seen.has(v)) {
          seen.add(v);
          later(() => renderer.initTexture(v));
        }
      }
    }
  });
}
