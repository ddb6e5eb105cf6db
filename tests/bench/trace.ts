/**
 * Reading a Chrome trace (playwright's `browser.startTracing`): the page's renderer main thread and its
 * tasks. Shared by trace-load.mts (where load time goes) and heavy.browser.ts (the longest task in CPU time).
 */

/** A trace event, as far as these scripts read it (`tdur`: the thread's CPU time, where recorded). */
export interface TraceEvent {
  name: string;
  cat: string;
  ph: string;
  ts: number;
  dur?: number;
  tdur?: number;
  pid: number;
  tid: number;
  id?: string;
  args?: { data?: { url?: string; frame?: string }; name?: string };
}

/**
 * "pid:tid" of the main thread of the renderer that parsed a document from `origin`: the thread named
 * CrRendererMain with the most RunTask time in that process (Chromium's own WebUI renderers run too).
 */
export function pageMainThread(events: readonly TraceEvent[], origin: string): string | undefined {
  const names = events.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  const totals = new Map<string, number>();
  for (const e of events) if (isTask(e) && e.dur) totals.set(`${e.pid}:${e.tid}`, (totals.get(`${e.pid}:${e.tid}`) ?? 0) + e.dur);
  const pagePid = events.find((e) => e.name === 'ParseHTML' && JSON.stringify(e.args ?? {}).includes(origin))?.pid;
  return names
    .filter((n) => pagePid === undefined || n.pid === pagePid)
    .map((n) => `${n.pid}:${n.tid}`)
    .sort((a, b) => (totals.get(b) ?? 0) - (totals.get(a) ?? 0))[0];
}

/** The complete ('X') events of thread `thread` ("pid:tid"). */
export function eventsOn(events: readonly TraceEvent[], thread: string | undefined): TraceEvent[] {
  return events.filter((e) => `${e.pid}:${e.tid}` === thread && e.ph === 'X' && e.dur !== undefined);
}

/**
 * A top-level task of a thread: 'RunTask' where the devtools timeline's detailed category is on,
 * 'ThreadControllerImpl::RunTask' with the cheaper 'toplevel' alone (the two mark the same tasks).
 */
export function isTask(e: TraceEvent): boolean {
  return e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask';
}
