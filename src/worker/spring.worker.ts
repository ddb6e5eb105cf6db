/**
 * The Spring Web Worker: binds the plain handler to the worker's `self`, the only file touching worker
 * globals. Yields between chunks of iterations through a MessageChannel (unlike setTimeout it is not
 * clamped to 4 ms), so a newer request is seen within one chunk.
 */
import { createSpringHandler } from './handler.ts';

const scope = self as unknown as {
  postMessage(msg: unknown, transfer: ArrayBuffer[]): void;
  addEventListener(type: 'message', fn: (e: MessageEvent) => void): void;
};

const channel = new MessageChannel();
const queue: (() => void)[] = [];
channel.port1.onmessage = () => queue.shift()?.();

const handle = createSpringHandler((msg, transfer) => scope.postMessage(msg, transfer ?? []), {
  schedule: (fn) => {
    queue.push(fn);
    channel.port2.postMessage(null);
  },
});

scope.addEventListener('message', (e: MessageEvent) => handle(e.data));
