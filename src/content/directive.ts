/**
 * A markdown-it plugin for the fenced widget directive, the only way a chapter names a live figure:
 *
 *     ::: widget quat-explorer preset=table51 methods=slerp,squad frames=550
 *     Figure 5.1–5.3: the caption, Markdown with $math$.
 *     :::
 *
 * The opening line is `::: widget`, the widget id, then `name=value` attributes; a value with spaces
 * or JSON is quoted with '…' or "…". Lines up to the closing `:::` are the caption. The directive is
 * validated against src/content/widgets.ts (an unknown id, attribute or value fails the build) and
 * renders as a `<figure>` whose element sits in a `<template>`: inert until src/content/page.ts
 * mounts it near the viewport, so a page with many figures opens fast and never holds more live
 * WebGL contexts than it needs.
 */
import type { MarkdownIt, StateBlock, Token } from 'markdown-it';
import { directiveProblems, WIDGETS } from './widgets.ts';

export class DirectiveError extends Error {}

export interface WidgetUse {
  readonly id: string;
  readonly attrs: Readonly<Record<string, string>>;
  /** 1-based line of the opening `:::` in the Markdown source. */
  readonly line: number;
  /** Anchor id of the figure (from "Figure 6.4" in the caption, else numbered). */
  readonly figureId: string;
}

/** Split `a=1 keys='[1, 2]' b="x y"` into name → value, honouring quotes. */
export function parseAttributes(text: string): Record<string, string> {
  const out: Record<string, string> = {};
  const re = /\s*([A-Za-z][\w-]*)=(?:'([^']*)'|"([^"]*)"|(\S+))/gy;
  let m: RegExpExecArray | null;
  let last = 0;
  while ((m = re.exec(text)) !== null) {
    const name = m[1];
    if (name in out) throw new DirectiveError(`attribute "${name}" given twice`);
    out[name] = m[2] ?? m[3] ?? m[4];
    last = re.lastIndex;
  }
  const rest = text.slice(last).trim();
  if (rest) throw new DirectiveError(`cannot read attributes at "${rest}" (write name=value, quote values with spaces)`);
  return out;
}

/** "Figure 6.15–6.17: …" → "fig-6.15" */
function figureIdFrom(caption: string): string | null {
  const m = /^\s*\**Figures?\s+([0-9A-C]+\.[0-9]+)/.exec(caption);
  return m ? `fig-${m[1]}` : null;
}

function directiveRule(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  const start = state.bMarks[startLine] + state.tShift[startLine];
  const first = state.src.slice(start, state.eMarks[startLine]);
  const m = /^:::\s*(widget|contents)\b(.*)$/.exec(first);
  if (!m) return false;
  if (silent) return true;
  let next = startLine + 1;
  while (next < endLine && state.src.slice(state.bMarks[next] + state.tShift[next], state.eMarks[next]).trim() !== ':::') next++;
  if (next >= endLine) throw new DirectiveError(`line ${startLine + 1}: "::: ${m[1]}" is never closed with ":::"`);
  const caption = state.getLines(startLine + 1, next, state.tShift[startLine], false).trim();
  state.line = next + 1;
  if (m[1] === 'contents') {
    const t = state.push('contents_directive', 'nav', 0);
    t.map = [startLine, state.line];
    return true;
  }
  const rest = m[2].trim();
  const idMatch = /^([a-z][a-z0-9-]*)(.*)$/.exec(rest);
  if (!idMatch) throw new DirectiveError(`line ${startLine + 1}: "::: widget" needs a widget id`);
  const id = idMatch[1];
  let attrs: Record<string, string>;
  try {
    attrs = parseAttributes(idMatch[2]);
  } catch (e) {
    throw new DirectiveError(`line ${startLine + 1}: ${(e as Error).message}`);
  }
  const problems = directiveProblems(id, attrs);
  if (problems.length) throw new DirectiveError(`line ${startLine + 1}: ${problems.join('; ')}`);
  if (!caption) throw new DirectiveError(`line ${startLine + 1}: widget ${id} needs a caption`);
  const env = state.env as { widgets?: WidgetUse[] };
  const used = (env.widgets ??= []);
  const figureId = figureIdFrom(caption) ?? `figure-${used.length + 1}`;
  const use: WidgetUse = { id, attrs, line: startLine + 1, figureId };
  used.push(use);
  const open = state.push('widget_open', 'figure', 1);
  open.map = [startLine, state.line];
  open.meta = use as unknown as Record<string, unknown>;
  const inline = state.push('inline', '', 0);
  inline.content = caption;
  inline.map = [startLine + 1, next];
  inline.children = [];
  state.push('widget_close', 'figure', -1);
  return true;
}

function renderOpen(md: MarkdownIt, token: Token): string {
  const use = token.meta as unknown as WidgetUse;
  const esc = md.utils.escapeHtml;
  const attrs = Object.entries(use.attrs)
    .map(([k, v]) => ` ${k}="${esc(v)}"`)
    .join('');
  return (
    `<figure class="widget${WIDGETS[use.id].wide ? ' wide' : ''}" id="${esc(use.figureId)}" data-widget="${esc(use.id)}"${WIDGETS[use.id].contexts ? ` data-contexts="${WIDGETS[use.id].contexts}"` : ''}>\n` +
    `<div class="widget-slot">` +
    `<template><${use.id}${attrs}></${use.id}></template>` +
    `<p class="widget-placeholder"><span>Interactive figure <code>${esc(use.id)}</code>: it starts when scrolled into view.</span></p>` +
    `</div>\n<figcaption>`
  );
}

/** Install the `:::` directive rule; widgets used on a page are collected in `env.widgets`. */
export function directivePlugin(md: MarkdownIt): void {
  md.block.ruler.before('fence', 'widget_directive', directiveRule, { alt: ['paragraph'] });
  md.renderer.rules.widget_open = (tokens, idx) => renderOpen(md, tokens[idx]);
  md.renderer.rules.widget_close = () => '</figcaption>\n</figure>\n';
}
