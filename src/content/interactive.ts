/**
 * The page script's part for the prose itself (called from src/content/page.ts):
 *
 * - predict blocks (`::: predict`, src/content/blocks.ts): the "Show me" button reveals the answer
 *   (aria-expanded, the answer a labelled region) and, the first time, sets the block's `data-set`
 *   attributes on its target figure's widget: on the live element if it is mounted, and on the inert
 *   template, so a figure mounted later (or remounted) starts with them too;
 * - glossary symbols (`\sym{id}{…}` in math, src/content/glossary.ts): hovering a marked symbol, or
 *   focusing a formula that holds marked symbols with the keyboard, shows their meanings in a tooltip
 *   (role="tooltip", referenced by aria-describedby while it shows).
 *
 * Everything it shows was rendered at build time; it only reads data attributes and sets text.
 */

/** The live widget element of a figure, if it is mounted (src/content/page.ts clones it out of the template). */
function liveWidget(figure: HTMLElement): Element | null {
  return figure.querySelector(':scope > .widget-slot > :not(template):not(.widget-placeholder)');
}

/** Set `attrs` on the figure's widget, live and in its template; keys and preset replace each other. */
export function applyToFigure(figure: HTMLElement, attrs: Readonly<Record<string, string>>): void {
  const template = figure.querySelector<HTMLTemplateElement>(':scope > .widget-slot > template');
  const targets = [template?.content.firstElementChild, liveWidget(figure)].filter((e): e is Element => !!e);
  for (const el of targets) {
    if ('keys' in attrs) el.removeAttribute('preset');
    if ('preset' in attrs) el.removeAttribute('keys');
    for (const [name, value] of Object.entries(attrs)) el.setAttribute(name, value);
  }
}

function inView(el: HTMLElement): boolean {
  const r = el.getBoundingClientRect();
  return r.bottom > 0 && r.top < innerHeight;
}

/** Wires every `div[data-predict]` of the page. */
export function startPredicts(root: ParentNode = document): void {
  for (const aside of root.querySelectorAll<HTMLElement>('div[data-predict]')) {
    const button = aside.querySelector<HTMLButtonElement>(':scope > .predict-button');
    const answer = aside.querySelector<HTMLElement>(':scope > .predict-answer');
    if (!button || !answer) continue;
    let applied = false;
    button.addEventListener('click', () => {
      const open = button.getAttribute('aria-expanded') !== 'true';
      button.setAttribute('aria-expanded', String(open));
      answer.hidden = !open;
      button.textContent = open ? 'Hide the answer' : 'Show me';
      if (!open || applied) return;
      applied = true;
      const figure = aside.dataset.target ? document.getElementById(aside.dataset.target) : null;
      if (!figure) return;
      const attrs = aside.dataset.set ? (JSON.parse(aside.dataset.set) as Record<string, string>) : {};
      applyToFigure(figure, attrs);
      figure.classList.add('predicted');
      setTimeout(() => figure.classList.remove('predicted'), 1600);
      if (!inView(figure)) figure.scrollIntoView({ block: 'nearest', behavior: 'smooth' });
    });
  }
}

/** A formula (`<math class="katex">`) or a symbol's mark in it: MathML elements, focusable like HTML's. */
type Mark = HTMLElement | MathMLElement;

/** Wires the glossary tooltip for every `[data-glossary]` symbol of the page; returns the tooltip element. */
export function startGlossary(): HTMLElement | null {
  const marks = [...document.querySelectorAll<Mark>('[data-glossary]')];
  if (!marks.length) return null;
  const tip = document.createElement('div');
  tip.className = 'glossary-tip';
  tip.id = 'glossary-tip';
  tip.setAttribute('role', 'tooltip');
  tip.hidden = true;
  // Inside the main landmark, so all of the page's content is in a landmark (axe's `region` rule).
  (document.querySelector('main') ?? document.body).append(tip);
  let owner: Mark | null = null;
  let shown: readonly Mark[] = [];

  const formulas = new Set(marks.map((m) => m.closest<Mark>('.katex')).filter((f): f is Mark => !!f));
  for (const f of formulas) {
    f.tabIndex = 0;
    f.classList.add('has-symbols');
  }

  const show = (anchor: Mark, symbols: readonly Mark[]) => {
    const seen = new Set<string>();
    tip.replaceChildren();
    for (const s of symbols) {
      const id = s.dataset.glossary ?? '';
      if (seen.has(id)) continue;
      seen.add(id);
      const p = document.createElement('p');
      const b = document.createElement('b');
      b.textContent = (s.textContent ?? '').trim();
      p.append(b, `: ${s.dataset.meaning ?? ''}`);
      tip.append(p);
    }
    owner?.removeAttribute('aria-describedby');
    owner = anchor;
    shown = symbols;
    anchor.setAttribute('aria-describedby', tip.id);
    tip.hidden = false;
    const r = anchor.getBoundingClientRect();
    const w = tip.offsetWidth;
    const h = tip.offsetHeight;
    const left = Math.max(8, Math.min(r.left, document.documentElement.clientWidth - w - 8));
    const below = r.bottom + 6 + h < innerHeight;
    tip.style.left = `${left}px`;
    tip.style.top = `${below ? r.bottom + 6 : r.top - 6 - h}px`;
  };
  const hide = () => {
    tip.hidden = true;
    owner?.removeAttribute('aria-describedby');
    owner = null;
  };
  const markOf = (t: EventTarget | null) => (t instanceof Element ? t.closest<Mark>('[data-glossary]') : null);

  document.addEventListener('mouseover', (e) => {
    const m = markOf(e.target);
    if (m) show(m.closest<Mark>('.katex') ?? m, [m]);
  });
  document.addEventListener('mouseout', (e) => {
    if (markOf(e.target) && !markOf(e.relatedTarget)) hide();
  });
  // A tap on a touch screen: show the tapped symbol (a tap elsewhere hides it, via focusout or this).
  document.addEventListener('click', (e) => {
    const m = markOf(e.target);
    if (m) show(m.closest<Mark>('.katex') ?? m, [m]);
    else if (!tip.hidden) hide();
  });
  document.addEventListener('focusin', (e) => {
    const f = e.target instanceof Element && formulas.has(e.target as Mark) ? (e.target as Mark) : null;
    if (f) show(f, [...f.querySelectorAll<Mark>('[data-glossary]')]);
  });
  document.addEventListener('focusout', (e) => {
    if (e.target === owner) hide();
  });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && !tip.hidden) hide();
  });
  // The tooltip is fixed to the viewport: on a scroll it follows a focused formula, and leaves a hovered one.
  addEventListener(
    'scroll',
    () => {
      if (tip.hidden || !owner) return;
      if (document.activeElement === owner) show(owner, shown);
      else hide();
    },
    { passive: true },
  );
  return tip;
}
