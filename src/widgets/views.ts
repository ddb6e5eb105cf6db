/**
 * Loads the three.js views once for every widget on the page (a separate chunk in the build). The
 * first 3-D widget to come into view starts the download; the others wait for the same promise.
 */
type Views = typeof import('../scene/views.ts');

let pending: Promise<Views> | undefined;

export function loadViews(): Promise<Views> {
  pending ??= import('../scene/views.ts').catch((e: unknown) => {
    pending = undefined; // a failed download may be retried by the next widget that asks
    throw e;
  });
  return pending;
}
