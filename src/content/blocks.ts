/**
 * A markdown-it plugin for the container directives whose body is Markdown:
 *
 *     ::: proof of proposition 31        →  <details class="proof"><summary>Proof of proposition 31</summary>…</details>
 *     …Markdown and math…                   (plain `::: proof` gives the summary "Proof")
 *     :::
 *
 *     ::: predict set="methods=slerp,squad; frames=100" for=fig-5.1
 *     The question, in Markdown.
 *     ---
 *     The answer, in Markdown, revealed by the "Show me" button.
 *     :::
 *
 *     ::: glossary                        →  the table of symbols of src/content/glossary.ts
 *     :::
 *
 * A predict block renders a `<div role="group" data-predict>` (no landmark: a page has many) with the question, a button and the hidden answer;
 * pressing the button (src/content/interactive.ts) reveals the answer and sets the `set` attributes
 * (`name=value` pairs separated by `;`, carried as JSON in `data-set`) on the widget of the next figure after the block, or of the
 * figure whose anchor `for` names. Both the target and the attributes are checked at build time against
 * src/content/widgets.ts, like a `::: widget` line. Directives nest: a proof may hold a widget figure.
 */
import type { MarkdownIt, StateBlock, StateCore, Token } from 'markdown-it';
import { DirectiveError, parseAttributes, type WidgetUse } from './directive.ts';
import { escapeHtml } from './escape.ts';
import { GLOSSARY } from './glossary.ts';
import { typeset } from './math.ts';
import { directiveProblems } from './widgets.ts';

const OPENER = /^:::\s*[a-z]/;

function lineText(state: StateBlock, line: number): string {
  return state.src.slice(state.bMarks[line] + state.tShift[line], state.eMarks[line]);
}

/** The line of the `:::` that closes the directive opened at `start`, counting nested directives. */
function closingLine(state: StateBlock, start: number, end: number, name: string): number {
  let depth = 0;
  for (let l = start + 1; l < end; l++) {
    const t = lineText(state, l).trim();
    if (t === ':::') {
      if (depth === 0) return l;
      depth--;
    } else if (OPENER.test(t)) depth++;
  }
  throw new DirectiveError(`line ${start + 1}: "::: ${name}" is never closed with ":::"`);
}

/** Parse lines [from, to) of the source as nested Markdown blocks. */
function nested(state: StateBlock, from: number, to: number): void {
  const oldMax = state.lineMax;
  const oldParent = state.parentType;
  state.lineMax = to;
  // markdown-it-container's habit: a parent type of its own, so no parent-specific rule applies.
  state.parentType = 'container' as typeof state.parentType;
  state.md.block.tokenize(state, from, to);
  state.lineMax = oldMax;
  state.parentType = oldParent;
}

/** `set="a=1; b=x,y"` → { a: '1', b: 'x,y' }. A `;` only separates when a `name=` follows (compact keys use `;`). */
export function parseSetList(text: string): Record<string, string> {
  const out: Record<string, string> = {};
  const parts = text.split(/;\s*(?=[A-Za-z][\w-]*=)/).map((s) => s.trim());
  for (const part of parts) {
    const m = /^([A-Za-z][\w-]*)=(.*)$/.exec(part);
    if (!m) throw new DirectiveError(`set: cannot read "${part}" (write name=value pairs separated by ";")`);
    if (m[1] in out) throw new DirectiveError(`set: attribute "${m[1]}" given twice`);
    out[m[1]] = m[2].trim();
  }
  return out;
}

interface PredictMeta {
  readonly n: number;
  readonly set: Readonly<Record<string, string>>;
  readonly for?: string;
  readonly line: number;
  /** Anchor of the target figure, filled in by the check once the page is parsed. */
  target?: string;
}

function blockRule(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  if (state.sCount[startLine] - state.blkIndent >= 4) return false;
  const m = /^:::\s*(proof|predict|glossary)\b(.*)$/.exec(lineText(state, startLine));
  if (!m) return false;
  if (silent) return true;
  const [, kind, rest] = m;
  const close = closingLine(state, startLine, endLine, kind);
  const at = startLine + 1;
  if (kind === 'glossary') {
    if (rest.trim() || close !== startLine + 1) throw new DirectiveError(`line ${at}: "::: glossary" takes no attributes and no body`);
    state.push('glossary_directive', 'table', 0).map = [startLine, close + 1];
  } else if (kind === 'proof') {
    const title = rest.trim();
    if (title && !/^of\s/.test(title)) throw new DirectiveError(`line ${at}: write "::: proof" or "::: proof of …" (got "::: proof ${title}")`);
    const open = state.push('proof_open', 'details', 1);
    open.map = [startLine, close + 1];
    const inline = state.push('inline', '', 0);
    inline.content = title ? `Proof ${title}` : 'Proof';
    inline.map = [startLine, startLine + 1];
    inline.children = [];
    state.push('proof_summary_close', 'summary', 0);
    nested(state, startLine + 1, close);
    state.push('proof_close', 'details', -1);
  } else {
    let attrs: Record<string, string>;
    let set: Record<string, string> = {};
    try {
      attrs = parseAttributes(rest);
      for (const name of Object.keys(attrs)) if (name !== 'set' && name !== 'for') throw new DirectiveError(`predict has no attribute "${name}" (allowed: set, for)`);
      if (attrs.set !== undefined) set = parseSetList(attrs.set);
    } catch (e) {
      throw new DirectiveError(`line ${at}: ${(e as Error).message}`);
    }
    let sep = -1;
    let depth = 0;
    for (let l = startLine + 1; l < close; l++) {
      const t = lineText(state, l).trim();
      if (t === ':::') depth--;
      else if (OPENER.test(t)) depth++;
      else if (t === '---' && depth === 0 && sep < 0) sep = l;
    }
    if (sep < 0) throw new DirectiveError(`line ${at}: "::: predict" needs a line "---" between the question and the answer`);
    const blank = (a: number, b: number) => state.getLines(a, b, 0, false).trim() === '';
    if (blank(startLine + 1, sep)) throw new DirectiveError(`line ${at}: "::: predict" has no question before "---"`);
    if (blank(sep + 1, close)) throw new DirectiveError(`line ${at}: "::: predict" has no answer after "---"`);
    const env = state.env as { predicts?: number };
    const meta: PredictMeta = { n: (env.predicts = (env.predicts ?? 0) + 1), set, for: attrs.for, line: at };
    const open = state.push('predict_open', 'aside', 1);
    open.map = [startLine, close + 1];
    open.meta = meta as unknown as Record<string, unknown>;
    nested(state, startLine + 1, sep);
    // Closes the question's <div> and opens the answer's: the depth stays (predict_close ends the block).
    state.push('predict_answer_open', 'div', 0).meta = meta as unknown as Record<string, unknown>;
    nested(state, sep + 1, close);
    state.push('predict_close', 'aside', -1);
  }
  state.line = close + 1;
  return true;
}

/** Finds each predict block's target figure and checks its `set` against that widget's attributes. */
function checkPredicts(state: StateCore): void {
  const tokens: Token[] = state.tokens;
  const figures = tokens.map((t, i) => ({ t, i })).filter(({ t }) => t.type === 'widget_open');
  for (let i = 0; i < tokens.length; i++) {
    if (tokens[i].type !== 'predict_open') continue;
    const meta = tokens[i].meta as unknown as PredictMeta;
    const found = meta.for
      ? figures.find(({ t }) => (t.meta as unknown as WidgetUse).figureId === meta.for)
      : figures.find(({ i: j }) => j > i);
    if (!found) {
      throw new DirectiveError(
        meta.for
          ? `line ${meta.line}: predict for=${meta.for} names no figure on this page (known: ${figures.map(({ t }) => (t.meta as unknown as WidgetUse).figureId).join(', ') || 'none'})`
          : `line ${meta.line}: predict has no widget figure after it (give for=fig-… to name an earlier one)`,
      );
    }
    const use = found.t.meta as unknown as WidgetUse;
    const problems = directiveProblems(use.id, meta.set);
    if (problems.length) throw new DirectiveError(`line ${meta.line}: predict set: ${problems.join('; ')}`);
    meta.target = use.figureId;
  }
}

/** Slug → display title of every page, so the glossary can name the page that introduces a symbol. */
export type PageTitles = ReadonlyMap<string, string>;

/** The glossary page's table: symbol, meaning, and a link to the page that introduces it. */
export function glossaryTable(titles: PageTitles | undefined): string {
  const rows = Object.entries(GLOSSARY).map(([id, e]) => {
    if (titles && !titles.has(e.page)) throw new DirectiveError(`glossary symbol "${id}" names page "${e.page}", which does not exist`);
    const title = titles?.get(e.page) ?? e.page;
    return (
      `<tr id="sym-${escapeHtml(id)}"><td class="glossary-symbol">${typeset(e.tex, false)}</td>` +
      `<td>${escapeHtml(e.meaning)}</td><td><a href="${escapeHtml(e.page)}.html">${escapeHtml(title)}</a></td></tr>`
    );
  });
  return (
    `<table class="glossary">\n<thead><tr><th scope="col">Symbol</th><th scope="col">Meaning</th><th scope="col">Introduced in</th></tr></thead>\n` +
    `<tbody>\n${rows.join('\n')}\n</tbody>\n</table>\n`
  );
}

export function blocksPlugin(md: MarkdownIt): void {
  md.block.ruler.before('fence', 'container_directive', blockRule, { alt: ['paragraph'] });
  md.core.ruler.after('block', 'predict_check', checkPredicts);
  const esc = md.utils.escapeHtml;
  md.renderer.rules.proof_open = () => '<details class="proof">\n<summary>';
  md.renderer.rules.proof_summary_close = () => '</summary>\n<div class="proof-body">\n';
  md.renderer.rules.proof_close = () => '</div>\n</details>\n';
  md.renderer.rules.predict_open = (tokens, idx) => {
    const m = tokens[idx].meta as unknown as PredictMeta;
    const id = `predict-${m.n}`;
    return (
      `<div class="predict" role="group" id="${id}" data-predict="${id}" data-target="${esc(m.target ?? '')}"` +
      (Object.keys(m.set).length ? ` data-set="${esc(JSON.stringify(m.set))}"` : '') +
      ` aria-labelledby="${id}-label">\n<p class="predict-label" id="${id}-label">Predict, then see</p>\n<div class="predict-question">\n`
    );
  };
  md.renderer.rules.predict_answer_open = (tokens, idx) => {
    const id = `predict-${(tokens[idx].meta as unknown as PredictMeta).n}`;
    return (
      `</div>\n<button type="button" class="predict-button" aria-expanded="false" aria-controls="${id}-answer">Show me</button>\n` +
      `<div class="predict-answer" id="${id}-answer" role="region" aria-label="Answer" hidden>\n`
    );
  };
  md.renderer.rules.predict_close = () => '</div>\n</div>\n';
}
