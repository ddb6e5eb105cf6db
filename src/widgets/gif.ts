/** Animated GIF of the rotating object, as the report published its animations: one rendered picture per sampled frame. */
import { GIFEncoder, applyPalette, quantize } from 'gifenc';
import type { Quat } from '../lib/quat/types.ts';

/** What the GIF export needs of the object view. */
export interface CapturingView {
  setRotation(q: Quat): void;
  capture(): ImageData | null;
}

export interface GifOptions {
  /** Longest side of the GIF in pixels (default 320). */
  readonly size?: number;
  /** At most this many pictures; the curve is subsampled evenly (default 90). */
  readonly maxFrames?: number;
  /** Playback rate the GIF should reproduce, curve frames per second (default 60). */
  readonly fps?: number;
}

/**
 * Renders `rotations` through `view` and encodes them as a looping GIF. The pictures are composited on
 * white (the view's background is transparent) and share one 256-colour palette taken from the first,
 * so the colours do not flicker between frames. Yields to the browser between pictures.
 */
export async function renderGif(view: CapturingView, rotations: readonly Quat[], opts: GifOptions = {}): Promise<Blob> {
  if (rotations.length === 0) throw new RangeError('renderGif: no rotations to render');
  const size = opts.size ?? 320;
  const step = Math.max(1, Math.ceil(rotations.length / (opts.maxFrames ?? 90)));
  const delay = Math.round((1000 * step) / (opts.fps ?? 60));
  const src = document.createElement('canvas');
  const dst = document.createElement('canvas');
  const sctx = src.getContext('2d');
  const dctx = dst.getContext('2d', { willReadFrequently: true });
  if (!sctx || !dctx) throw new Error('renderGif: no 2-D canvas available');
  const gif = GIFEncoder();
  let palette: number[][] | undefined;
  for (let i = 0; i < rotations.length; i += step) {
    view.setRotation(rotations[i]);
    const img = view.capture();
    if (!img) throw new Error('renderGif: the 3-D view has no live WebGL context');
    const scale = size / Math.max(img.width, img.height);
    const w = Math.max(1, Math.round(img.width * scale));
    const h = Math.max(1, Math.round(img.height * scale));
    src.width = img.width;
    src.height = img.height;
    sctx.putImageData(img, 0, 0);
    dst.width = w;
    dst.height = h;
    dctx.fillStyle = '#ffffff';
    dctx.fillRect(0, 0, w, h);
    dctx.drawImage(src, 0, 0, w, h);
    const data = dctx.getImageData(0, 0, w, h).data;
    palette ??= quantize(data, 256);
    gif.writeFrame(applyPalette(data, palette), w, h, { palette, delay });
    await new Promise((r) => setTimeout(r, 0));
  }
  gif.finish();
  return new Blob([gif.bytes() as Uint8Array<ArrayBuffer>], { type: 'image/gif' });
}
