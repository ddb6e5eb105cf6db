/** HTML escaping for text and attribute values: markdown-it's own, so the site escapes in one way. */
import MarkdownIt from 'markdown-it';

export const escapeHtml: (text: string) => string = new MarkdownIt().utils.escapeHtml;
