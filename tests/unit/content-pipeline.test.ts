/**
 * The content pipeline's parts on small inputs: KaTeX math, equation tags, widget directives and
 * their validation, heading ids, front matter.
 */
import { describe, expect, it } from 'vitest';
import { parseAttributes } from '../../src/content/directive.ts';
import { slugify } from '../../src/content/headings.ts';
import { equationTag } from '../../src/content/math.ts';
import { renderBody } from '../../src/content/render.ts';
import { displayTitle, parseFrontMatter } from '../../src/content/site.ts';
import { attrProblem, directiveProblems, WIDGETS } from '../../src/content/widgets.ts';

describe('math', () => {
  it('renders inline $…$ as MathML only (no HTML copy) and leaves no dollar sign', () => {
    const { html } = renderBody('A unit quaternion $q = [\\cos\\theta, \\sin\\theta\\,\\mathbf{n}]$ rotates.');
    expect(html).toContain('class="katex"');
    expect(html).toContain('<math');
    expect(html).not.toContain('katex-html');
    expect(html).toContain('<mi>𝐧</mi>'); // \mathbf{n} as the Unicode bold letter (src/content/mathml.ts)
    expect(html).not.toContain('$');
  });

  it('keeps a dollar amount followed by a space as text', () => {
    const { html } = renderBody('It costs $ 5 and $ 6.');
    expect(html).not.toContain('katex');
  });

  it('marks a bold run that opens a paragraph (or follows *Proof.*) as a lead-in, and no other', () => {
    expect(renderBody('**Definition 17.** For h').html).toContain('<strong class="lead-in">Definition 17.</strong>');
    expect(renderBody('*Proof.* **(1) = (3).** Insert').html).toContain('<em>Proof.</em> <strong class="lead-in">(1) = (3).</strong>');
    expect(renderBody('The one that **Slerp** is').html).toContain('<strong>Slerp</strong>');
    expect(renderBody('*Proof.* The arc **bold**').html).not.toContain('lead-in');
    expect(renderBody('**Definition 6** and **proposition 7.** Subtraction').html).toContain(
      '<strong class="lead-in">Definition 6</strong> and <strong class="lead-in">proposition 7.</strong>',
    );
  });

  it('keeps punctuation after a one-box formula on its line, and after a longer one in the text', () => {
    const short = renderBody('the derivation of $s_i$. Next').html;
    expect(short).toMatch(/<span class="math-nobr"><math class="katex"[\s\S]*<\/math>\.<\/span> Next/);
    const long = renderBody('so $a = b + c$, and').html;
    expect(long).not.toContain('math-nobr');
    expect(long).toMatch(/<\/math>, and/);
    expect(renderBody('$x$ y').html).not.toContain('math-nobr');
  });

  it('renders a $$ block with \\tag as a numbered display equation with an anchor', () => {
    const { html } = renderBody('$$\n\\Slerp(p,q,h) = p(p^*q)^h \\tag{6.4}\n$$\n');
    expect(html).toContain('<div class="math-display" id="eq-6.4">');
    expect(html).toContain('<math class="katex" xmlns="http://www.w3.org/1998/Math/MathML" display="block">');
    expect(html).toContain('</math><span class="eq-tag">(6.4)</span></div>');
    expect(equationTag('x \\tag{3.4}')).toBe('3.4');
  });

  it('fails on a formula KaTeX cannot parse instead of printing it raw', () => {
    expect(() => renderBody('broken $\\frac{1}{$ formula')).toThrow(/KaTeX/);
    expect(() => renderBody('$$\n\\begin{aligned} x \n$$')).toThrow(/KaTeX/);
  });

  it('leaves dollar signs inside code alone', () => {
    const { html } = renderBody('Write `$x$` to get math.');
    expect(html).toContain('<code>$x$</code>');
  });
});

describe('typography', () => {
  it('keeps list labels such as (c) and (r) as typed (markdown-it\'s replacements rule would make them © and ®)', () => {
    const { html } = renderBody('# T\n\nFaults (a), (b) and (c); also (r) and (tm).\n');
    expect(html).toContain('(a), (b) and (c); also (r) and (tm).');
    expect(html).not.toMatch(/[©®™]/);
  });
});

describe('widget directives', () => {
  const src = [
    '::: widget quat-explorer preset=table51 methods=slerp,squad frames=550',
    'Figure 5.1: the $\\Slerp$ curve.',
    ':::',
  ].join('\n');

  it('render as a figure with the element inert in a template and the caption typeset', () => {
    const { html, widgets } = renderBody(src);
    expect(html).toContain('<figure class="widget wide" id="fig-5.1" data-widget="quat-explorer" data-contexts="3">');
    expect(html).toContain('<template><quat-explorer preset="table51" methods="slerp,squad" frames="550"></quat-explorer></template>');
    expect(html).toMatch(/<figcaption>Figure 5\.1: the <math class="katex"/);
    expect(widgets).toEqual([
      { id: 'quat-explorer', attrs: { preset: 'table51', methods: 'slerp,squad', frames: '550' }, line: 1, figureId: 'fig-5.1' },
    ]);
  });

  it('read quoted attribute values, so key-frame JSON can carry spaces', () => {
    expect(parseAttributes(` keys='[{"angle": 1, "axis": [1, 3, 0]}]' frames=30`)).toEqual({
      keys: '[{"angle": 1, "axis": [1, 3, 0]}]',
      frames: '30',
    });
    expect(() => parseAttributes(' frames=3 frames=4')).toThrow(/twice/);
    expect(() => parseAttributes(' frames')).toThrow(/cannot read/);
  });

  it('escape attribute values into the HTML', () => {
    const { html } = renderBody(`::: widget quat-sphere keys='[{"w":1,"x":0,"y":0,"z":0},{"angle":1,"axis":[0,0,1]}]'\nA caption.\n:::`);
    expect(html).toContain('keys="[{&quot;w&quot;:1');
  });

  it('fail the build on an unknown widget, attribute, preset or method, naming the line', () => {
    expect(() => renderBody('text\n\n::: widget quat-nope\nc\n:::')).toThrow(/line 3: unknown widget "quat-nope"/);
    expect(() => renderBody('::: widget quat-explorer colour=red\nc\n:::')).toThrow(/no attribute "colour"/);
    expect(() => renderBody('::: widget quat-explorer preset=tabel51\nc\n:::')).toThrow(/preset="tabel51" is rejected/);
    expect(() => renderBody('::: widget quat-explorer methods=slerp,sqaud\nc\n:::')).toThrow(/unknown method "sqaud"/);
    expect(() => renderBody('::: widget quat-explorer frames=1\nc\n:::')).toThrow(/frames="1" is rejected/);
    expect(() => renderBody('::: widget quat-explorer preset=cusp\n\n')).toThrow(/never closed/);
    expect(() => renderBody('::: widget quat-explorer preset=cusp\n:::')).toThrow(/needs a caption/);
  });

  it('check values of every attribute kind', () => {
    expect(attrProblem({ kind: 'vec3' }, '1,2,3')).toBeNull();
    expect(attrProblem({ kind: 'vec3' }, '1,2')).toMatch(/three/);
    expect(attrProblem({ kind: 'vec3' }, '1,,3')).toMatch(/three/);
    expect(attrProblem({ kind: 'quat' }, '0,0,0,0')).toMatch(/zero/);
    expect(attrProblem({ kind: 'number', min: 0, max: 1 }, '1.5')).toMatch(/\[0, 1\]/);
    expect(attrProblem({ kind: 'number', min: 0, max: 1 }, '')).toMatch(/number/);
    expect(attrProblem({ kind: 'enums', values: ['xyz', 'yxz'] }, 'xyz,yxz')).toBeNull();
    expect(attrProblem({ kind: 'int', min: 2, max: 32 }, '2.5')).toMatch(/integer/);
    expect(attrProblem({ kind: 'presets' }, 'cusp,semicircle')).toBeNull();
    expect(attrProblem({ kind: 'presets' }, 'cusp,nope')).toMatch(/nope/);
  });

  it("check keys with the library's key-frame parser, naming the bad entry", () => {
    const keys = WIDGETS['quat-sphere'].attrs.keys.type;
    expect(attrProblem(keys, '[{"angle":1,"axis":[0,0,0]},{"w":1,"x":0,"y":0,"z":0}]')).toMatch(/key 0 has a zero axis/);
    expect(attrProblem(keys, '[{"w":1,"x":0,"y":0,"z":0},{"w":0,"x":0,"y":1,"z":0}]')).toBeNull();
    expect(attrProblem(keys, '1,0,0,0;0,1,0,0')).toBeNull();
    expect(attrProblem(keys, '1,0,0,0')).toMatch(/two/);
    expect(attrProblem(keys, '[{"w":1,"x":0,"y":0}')).toMatch(/malformed JSON/);
  });

  it('refuse keys and preset on the same widget', () => {
    expect(directiveProblems('quat-sphere', { preset: 'cusp', keys: '[{"w":1,"x":0,"y":0,"z":0},{"w":0,"x":1,"y":0,"z":0}]' })).toEqual([
      'quat-sphere names both keys and preset; give one',
    ]);
  });

  it('list a doc line for every widget and attribute', () => {
    for (const [id, w] of Object.entries(WIDGETS)) {
      expect(w.doc.length, id).toBeGreaterThan(10);
      for (const [name, a] of Object.entries(w.attrs)) expect(a.doc.length, `${id}.${name}`).toBeGreaterThan(3);
    }
  });
});

describe('headings and front matter', () => {
  it('give every heading an id from its text and a ¶ link, de-duplicating repeats', () => {
    const { html, headings } = renderBody('# 6 Interpolation\n\n## 6.1.5 Slerp in $H_1$\n\n## Proof\n\n## Proof\n');
    expect(headings.map((h) => h.id)).toEqual(['6-interpolation', '6-1-5-slerp-in-h1', 'proof', 'proof-2']);
    expect(html).toContain('<h2 id="proof-2">Proof <a class="anchor" href="#proof-2" aria-label="Link to this section">¶</a></h2>');
    expect(html).toContain('<h1 id="6-interpolation">6 Interpolation</h1>');
    expect(slugify('Appendix B Conversions')).toBe('appendix-b-conversions');
  });

  it('parse front matter and name the file and line of a bad one', () => {
    const { fields, markdown, firstLine } = parseFrontMatter('---\nnumber: B\ntitle: Conversions\n---\n# Appendix B', 'b.md');
    expect(fields).toEqual({ number: 'B', title: 'Conversions' });
    expect(markdown).toBe('# Appendix B');
    expect(firstLine).toBe(5);
    expect(() => parseFrontMatter('# no front matter', 'x.md')).toThrow(/x.md: must start/);
    expect(() => parseFrontMatter('---\nnot a field\n---\n', 'y.md')).toThrow(/y.md:2/);
  });

  it('titles a chapter with its number and an appendix with "Appendix"', () => {
    const base = { slug: 's', order: 1, summary: '' };
    expect(displayTitle({ ...base, number: '6', title: 'Interpolation of rotation' })).toBe('6 Interpolation of rotation');
    expect(displayTitle({ ...base, number: 'B', title: 'Conversions' })).toBe('Appendix B Conversions');
    expect(displayTitle({ ...base, number: '', title: 'Contents' })).toBe('Contents');
  });
});

describe('runs of prose', () => {
  it('groups the blocks between headings and figures into prose runs, and leaves headings and figures outside', () => {
    const md = [
      'Intro with $x$.',
      '',
      '## First',
      '',
      'One.',
      '',
      '$$\nx = 1\n$$',
      '',
      '::: predict',
      'Guess?',
      '---',
      'This.',
      ':::',
      '',
      '::: widget quat-explorer preset=table51\nFigure 5.1: the explorer.\n:::',
      '',
      'After the figure.',
      '',
      '### Second',
      '',
      '- a',
      '- b',
    ].join('\n');
    const { html } = renderBody(md);
    // Top-level structure, inner HTML left out: run, h2, run (paragraph, display, predict), figure, run, h3, run.
    const top: string[] = [];
    const re = /<(\/?)(div|h2|h3|figure|details|aside)\b[^>]*>/g;
    let depth = 0;
    for (let m = re.exec(html); m; m = re.exec(html)) {
      if (m[1]) depth--;
      else {
        if (depth === 0) top.push(m[2] === 'div' ? (/class="prose-run"/.test(m[0]) ? 'run' : 'div') : m[2]);
        depth++;
      }
    }
    expect(top).toEqual(['run', 'h2', 'run', 'figure', 'run', 'h3', 'run']);
    expect(depth).toBe(0);
    // A predict block is one block of a run: its question, answer and the run all close.
    expect(html).toMatch(/<div class="prose-run">\n<p>One\.<\/p>\n<div class="math-display">[\s\S]*<div class="predict"[\s\S]*<\/div>\n<\/div>\n<\/div>\n<figure/);
  });

  it('lays out the runs of the first screens at once and leaves the later ones lazy', () => {
    const para = 'word '.repeat(240); // 1,200 characters: runs start at about 0, 1,200, 2,400, 3,600 and 4,800
    const { html } = renderBody([para, '## A', para, '## B', para, '## C', para, '## D', para].join('\n\n'));
    expect([...html.matchAll(/<div class="prose-run( lazy)?">/g)].map((m) => (m[1] ? 'lazy' : 'eager'))).toEqual(['eager', 'eager', 'eager', 'lazy', 'lazy']);
  });
});
