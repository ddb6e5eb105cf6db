/**
 * Shows a WebGL picture through a 2-D canvas, copied asynchronously: for WebGL in software.
 *
 * Why: without a GPU, Chromium composites the page in software, and a WebGL canvas on the page is
 * read back (glReadPixels) on the main thread when each frame is committed. That read waits until
 * the GPU process (SwiftShader, on the CPU) has finished drawing the frame, so every drawn frame
 * blocked the main thread for as long as the drawing took, 20–40 ms per view on a loaded machine,
 * and a key drag produced one long task after another. Here three.js draws into a canvas that is not
 * on the page; right after each frame a readPixels into a pixel-pack buffer and a fence are queued,
 * which returns at once; a later animation frame, once the fence has passed, copies the buffer into
 * the visible 2-D canvas (a few milliseconds). The main thread never waits for the drawing, which
 * proceeds in the GPU process on another core meanwhile; the picture is one or two frames late.
 */

/**
 * Frames in flight at most; a frame drawn while all slots are busy waits (back-pressure). A copy is
 * read two or three animation frames after its draw (see `check`), so with two slots a drag drawing
 * every other frame lost about one picture in ten to the wait; three keep up with it.
 */
const SLOTS = 3;

interface Slot {
  buffer: WebGLBuffer | null;
  bytes: number;
  sync: WebGLSync | null;
  width: number;
  height: number;
  seq: number;
  /** The fence was seen passed at an earlier check. */
  seen?: boolean;
}

export interface Readback {
  /** Pictures put on the visible canvas so far. */
  readonly presented: number;
  /** Whether a newly drawn frame can be read now (false while every slot is in flight). */
  ready(): boolean;
  /**
   * Queues the read of the frame just drawn into the WebGL canvas (same task as the draw); false when
   * every slot was busy (or the context is lost), so the frame will not reach the page.
   */
  queue(width: number, height: number): boolean;
  /** Forgets the GPU objects (context lost or about to be given up). */
  reset(): void;
}

/**
 * Converts `w` × `h` pixels read from a WebGL drawing buffer (rows bottom-up, colour premultiplied by
 * alpha) into ImageData order (rows top-down, straight colour), as the compositor would show the
 * canvas. Pixels that are opaque or fully transparent (nearly all of a view) are copied four bytes at
 * a time; `src` and `out` need 4-byte aligned buffers, and alpha is read as the high byte of a 32-bit
 * word (little-endian, as on every platform browsers run on).
 */
export function flipToStraight(src: Uint8Array, out: Uint8ClampedArray | Uint8Array, w: number, h: number): void {
  const src32 = new Uint32Array(src.buffer, src.byteOffset, w * h);
  const out32 = new Uint32Array(out.buffer, out.byteOffset, w * h);
  for (let y = 0; y < h; y++) {
    const s = (h - 1 - y) * w;
    const d = y * w;
    for (let x = 0; x < w; x++) {
      const p = src32[s + x];
      const a = p >>> 24;
      if (a === 255 || a === 0) {
        out32[d + x] = p;
        continue;
      }
      const i = 4 * (s + x);
      const o = 4 * (d + x);
      const f = 255 / a;
      out[o] = Math.min(255, Math.round(src[i] * f));
      out[o + 1] = Math.min(255, Math.round(src[i + 1] * f));
      out[o + 2] = Math.min(255, Math.round(src[i + 2] * f));
      out[o + 3] = a;
    }
  }
}

/**
 * Starts copying the frames of `gl` into `target`'s 2-D context. `onIdle` is called when no read is
 * in flight any more (a draw held back for a free slot may go ahead).
 */
export function createReadback(gl: WebGL2RenderingContext, target: HTMLCanvasElement, onIdle: () => void): Readback {
  const ctx = target.getContext('2d');
  if (!ctx) throw new Error('readback: the visible canvas has no 2-D context');
  const slots: Slot[] = Array.from({ length: SLOTS }, () => ({ buffer: null, bytes: 0, sync: null, width: 0, height: 0, seq: 0 }));
  let seq = 0;
  let shown = 0;
  let presented = 0;
  let poll = 0;
  let image: ImageData | null = null;
  let raw = new Uint8Array(0);

  function present(s: Slot): void {
    const { width: w, height: h } = s;
    const n = 4 * w * h;
    if (raw.length < n) raw = new Uint8Array(n);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, s.buffer);
    gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, raw, 0, n);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    gl.deleteBuffer(s.buffer);
    s.buffer = null;
    if (s.seq < shown) return; // an older frame finished after a newer one: keep the newer
    shown = s.seq;
    if (!image || image.width !== w || image.height !== h) image = new ImageData(w, h);
    flipToStraight(raw, image.data, w, h);
    // Resized in the same task as the new picture is put, so the canvas is never shown blank.
    if (target.width !== w) target.width = w;
    if (target.height !== h) target.height = h;
    (ctx as CanvasRenderingContext2D).putImageData(image, 0, 0);
    presented++;
  }

  function check(): void {
    poll = 0;
    if (gl.isContextLost()) return;
    let busy = false;
    // Oldest first, so the pictures appear in order.
    const order = slots.filter((s) => s.sync).sort((a, b) => a.seq - b.seq);
    for (const s of order) {
      const status = gl.getSyncParameter(s.sync as WebGLSync, gl.SYNC_STATUS);
      // Read one frame after the fence is first seen passed: the shadow copy reaches this process
      // asynchronously, and reading before it has arrived is a synchronous round trip (up to 100 ms
      // measured under load).
      if (status !== gl.SIGNALED || !s.seen) {
        if (status === gl.SIGNALED) s.seen = true;
        busy = true;
        break;
      }
      gl.deleteSync(s.sync);
      s.sync = null;
      present(s);
    }
    if (busy || slots.some((s) => s.sync)) poll = requestAnimationFrame(check);
    else onIdle();
  }

  return {
    get presented() {
      return presented;
    },
    ready() {
      return slots.some((s) => s.sync === null);
    },
    queue(width, height) {
      const s = slots.find((x) => x.sync === null);
      if (!s || gl.isContextLost()) return false;
      const bytes = 4 * width * height;
      // A fresh buffer per frame: Chromium keeps a shadow copy of a fenced pixel-pack buffer for a
      // read without a round trip, and drops it (with a console warning) when the same buffer is
      // written again, even after it was read.
      s.buffer = gl.createBuffer();
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, s.buffer);
      gl.bufferData(gl.PIXEL_PACK_BUFFER, bytes, gl.STREAM_READ);
      s.bytes = bytes;
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, 0);
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
      s.sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      s.width = width;
      s.height = height;
      s.seq = ++seq;
      s.seen = false;
      gl.flush();
      if (!poll) poll = requestAnimationFrame(check);
      return true;
    },
    reset() {
      if (poll) cancelAnimationFrame(poll);
      poll = 0;
      for (const s of slots) {
        if (!gl.isContextLost()) {
          if (s.sync) gl.deleteSync(s.sync);
          if (s.buffer) gl.deleteBuffer(s.buffer);
        }
        s.sync = null;
        s.buffer = null;
        s.bytes = 0;
      }
    },
  };
}
