/**
 * A markdown-it plugin that gives every heading a stable id and a ¶ link to itself, and collects the
 * headings of a page (for its table of contents and for the link checker).
 */
import type { MarkdownIt, StateCore, Token } from 'markdown-it';

export interface Heading {
  readonly level: number;
  /** Plain text, math delimiters removed (for slugs and for the contents lists). */
  readonly text: string;
  /** The heading's inline Markdown, rendered by the caller where math should show. */
  readonly source: string;
  readonly id: string;
}

/** "3.3.2 Basic quaternion mathematics" → "3-3-2-basic-quaternion-mathematics" */
export function slugify(text: string): string {
  return (
    text
      .toLowerCase()
      .normalize('NFKD')
      .replace(/[\u0300-\u036f]/g, '')
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-+|-+$/g, '') || 'section'
  );
}

function plain(source: string): string {
  return source
    .replace(/\$([^$]*)\$/g, (_, tex: string) => tex.replace(/\\[a-zA-Z]+|[{}_^\\]/g, ''))
    .replace(/[*_`]/g, '')
    .trim();
}

function collect(state: StateCore): void {
  const env = state.env as { headings?: Heading[] };
  const list = (env.headings ??= []);
  const seen = new Set(list.map((h) => h.id));
  const tokens: Token[] = state.tokens;
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i];
    if (t.type !== 'heading_open') continue;
    const source = tokens[i + 1].content;
    const text = plain(source);
    let id = slugify(text);
    for (let k = 2; seen.has(id); k++) id = `${slugify(text)}-${k}`;
    seen.add(id);
    t.attrSet('id', id);
    list.push({ level: Number(t.tag.slice(1)), text, source, id });
  }
}

export function headingsPlugin(md: MarkdownIt): void {
  md.core.ruler.push('heading_ids', collect);
  md.renderer.rules.heading_close = (tokens, idx) => {
    const open = tokens[idx - 2];
    const id = String(open.attrGet('id') ?? '');
    const link =
      id && open.tag !== 'h1'
        ? ` <a class="anchor" href="#${md.utils.escapeHtml(id)}" aria-label="Link to this section">¶</a>`
        : '';
    return `${link}</${tokens[idx].tag}>\n`;
  };
}
