/**
 * The single widgets in a real browser: configured by attributes alone, the shared element API
 * (`keys`, `curves`, `change`, `screenPositionOfKey`), the keyboard, and untrusted attribute values.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, waitForExplorer, type Site } from './harness.ts';

type El = HTMLElement & { keys: number[][]; curves: Record<string, { frames: number[][]; keyIndices: number[]; energy: number }>; screenPositionOfKey(i: number): { x: number; y: number } | null };

describe.skipIf(!hasChromium)('the widgets on their own', () => {
  let site: Site;
  let browser: Browser;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch()]);
    page = await browser.newPage({ viewport: { width: 1000, height: 900 }, reducedMotion: 'reduce' });
    errors = collectErrors(page);
    await page.goto(site.url);
    await waitForExplorer(page);
    // The explorer page loads only the explorer's widgets (src/widgets/loaders.ts): register them all, as
    // the script embed does (a string, so that the test runner leaves the page's dynamic import alone).
    await page.evaluate(`import('/src/widgets/registry.ts').then((m) => m.defineAll())`);
    // A bare host page: the explorer goes, single widgets come in by tag name.
    await page.evaluate(() => {
      document.body.replaceChildren();
      const add = (html: string) => {
        const t = document.createElement('template');
        t.innerHTML = html;
        document.body.append(t.content);
      };
      add('<quat-velocity id="v" preset="cusp" methods="squad,slerp"></quat-velocity>');
      add(`<quat-sphere id="s" keys='{"keys":[{"angle":0.5,"axis":[1,0,0]},{"angle":1,"axis":[0,1,0]},{"angle":1.5,"axis":[1,1,0]}]}' methods="slerp" frames="60" style="width:420px"></quat-sphere>`);
      add('<quat-object id="bad" keys="[{&quot;w&quot;:1,&quot;x&quot;:0}]" methods="slerp,&lt;img src=x onerror=window.__pwned=1&gt;" frames="ten"></quat-object>');
      add('<quat-energy id="e" preset="pendulum" methods="slerp,squad,spring"></quat-energy>');
    });
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('quat-velocity draws the preset with the methods named in its attributes', async () => {
    await expect.poll(() => page.locator('#v svg path[data-method]').count()).toBe(2);
    const r = await page.evaluate(() => {
      const c = (document.getElementById('v') as El).curves;
      return { methods: Object.keys(c), frames: c.squad.frames.length, keys: c.squad.keyIndices.length };
    });
    expect(r).toEqual({ methods: ['squad', 'slerp'], frames: 200, keys: 5 });
    // Three interior keys on each of two lines: six asterisks (one path of marks per line).
    const marks = await page.locator('#v svg .key-marks path').evaluateAll((ps) => ps.map((p) => Number(p.getAttribute('data-marks'))));
    expect(marks).toEqual([3, 3]);
  });

  it('quat-velocity in a narrow box wraps its legend into rows above the plot, clear of the axis labels and of each other', async () => {
    const r = await page.evaluate(async () => {
      const host = document.createElement('div');
      host.style.width = '320px';
      host.innerHTML = '<quat-velocity id="narrow" preset="table51" methods="lineuler,linmat,lerp,slerp,squad,bezier"></quat-velocity>';
      document.body.append(host);
      const el = document.getElementById('narrow') as HTMLElement & { ready: Promise<unknown> };
      const svg = () => (el.shadowRoot ?? el).querySelector('svg');
      // Once its curves are in (the first ones come in slices after it connects, base.ts), the chart's
      // next draw writes the legend of every method (draws wait for the gates' frame budget).
      await el.ready;
      for (let i = 0; i < 100 && (svg()?.querySelectorAll('.legend .item text').length ?? 0) < 6; i++) await new Promise((res) => setTimeout(res, 50));
      await new Promise((res) => requestAnimationFrame(() => res(null)));
      const box = (e: Element) => e.getBoundingClientRect();
      const items = [...svg()!.querySelectorAll('.legend .item')].map(box);
      const ticks = [...svg()!.querySelectorAll('.tick text')].map(box).filter((b) => b.width > 0);
      const plot = box(svg()!.querySelector('.overlay')!);
      const hit = (a: DOMRect, b: DOMRect) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > 1 && Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 1;
      const out = {
        items: items.length,
        rows: new Set(items.map((b) => Math.round(b.top))).size,
        overTicks: items.filter((a) => ticks.some((t) => hit(a, t))).length,
        overEachOther: items.filter((a, i) => items.some((b, j) => j !== i && hit(a, b))).length,
        abovePlot: items.every((b) => b.bottom <= plot.top + 6),
        insidePlotWidth: items.every((b) => b.left >= plot.left - 1 && b.right <= plot.right + 1),
      };
      host.remove();
      return out;
    });
    expect(r).toEqual({ items: 6, rows: r.rows, overTicks: 0, overEachOther: 0, abovePlot: true, insidePlotWidth: true });
    expect(r.rows).toBeGreaterThan(1);
  });

  it('quat-sphere reads key-frame JSON from its keys attribute and places key handles on screen', async () => {
    const r = await page.evaluate(() => {
      const el = document.getElementById('s') as El;
      return { keys: el.keys, frames: el.curves.slerp.frames.length };
    });
    expect(r.frames).toBe(60);
    expect(r.keys.length).toBe(3);
    // {angle 0.5, axis x} is [cos 0.25, sin 0.25, 0, 0].
    expect(r.keys[0][0]).toBeCloseTo(Math.cos(0.25), 12);
    expect(r.keys[0][1]).toBeCloseTo(Math.sin(0.25), 12);
    await expect.poll(() => page.evaluate(() => (document.getElementById('s') as El).screenPositionOfKey(0) !== null)).toBe(true);
  });

  it('setting the keys property recomputes the curves and fires change', async () => {
    const r = await page.evaluate(async () => {
      const el = document.getElementById('s') as El;
      const fired = new Promise<boolean>((res) => el.addEventListener('change', () => res(true), { once: true }));
      el.keys = [
        [1, 0, 0, 0],
        [0, 0, 2, 0],
      ];
      const f = el.curves.slerp.frames;
      return { fired: await fired, n: f.length, mid: f[30], keys: el.keys };
    });
    expect(r.fired).toBe(true);
    expect(r.n).toBe(60);
    expect(r.keys[1]).toEqual([0, 0, 1, 0]);
    // Slerp from 1 to j over 60 frames: frame 30 is at h = 30/59, angle (π/2)·h from the identity.
    const h = 30 / 59;
    expect(r.mid[0]).toBeCloseTo(Math.cos((Math.PI / 2) * h), 9);
    expect(r.mid[2]).toBeCloseTo(Math.sin((Math.PI / 2) * h), 9);
  });

  it('a changed attribute applies alone: keys set by property stay; a new preset keeps the frames attribute', async () => {
    const r = await page.evaluate(async () => {
      // An element of its own, removed afterwards: the page's layout stays as the other tests left it.
      const host = document.createElement('div');
      host.innerHTML = '<quat-velocity id="attr" preset="cusp" methods="squad,slerp"></quat-velocity>';
      document.body.append(host);
      const el = document.getElementById('attr') as El;
      const frame = () => new Promise((res) => requestAnimationFrame(() => res(null)));
      await frame();
      el.keys = [
        [1, 0, 0, 0],
        [0.8, 0.6, 0, 0],
        [0.6, 0, 0.8, 0],
      ];
      el.setAttribute('methods', 'slerp');
      el.setAttribute('frames', '90');
      el.setAttribute('frames', 'ninety'); // rejected: reported, the last good value stays
      el.removeAttribute('methods'); // leaves the state as it is
      await frame();
      const errors = [...(el.shadowRoot?.querySelectorAll('.errors li') ?? [])].map((li) => li.textContent);
      const first = { keys: el.keys, methods: Object.keys(el.curves), n: el.curves.slerp.frames.length, errors };
      el.setAttribute('frames', '90');
      el.setAttribute('preset', 'table51');
      await frame();
      const second = { keys: el.keys.length, n: el.curves.slerp.frames.length };
      host.remove();
      return { first, second };
    });
    expect(r.first.keys).toEqual([
      [1, 0, 0, 0],
      [0.8, 0.6, 0, 0],
      [0.6, 0, 0.8, 0],
    ]);
    expect(r.first.methods).toEqual(['slerp']);
    expect(r.first.n).toBe(90);
    expect(r.first.errors.join(' ')).toMatch(/frames/);
    // Table 5.1's six keys, and the element's frames attribute rather than the preset's 550.
    expect(r.second).toEqual({ keys: 6, n: 90 });
  });

  it('screenPositionOfKey tells where a key is at once, in the same task as the change that moved it', async () => {
    await expect.poll(() => page.evaluate(() => (document.getElementById('s') as El).screenPositionOfKey(0) !== null)).toBe(true);
    const r = await page.evaluate(() => {
      const el = document.getElementById('s') as El;
      el.keys = [
        [1, 0, 0, 0],
        [0.3, 0.9, 0.3, 0],
        [0.2, 0.5, -0.8, 0],
      ];
      const a = el.screenPositionOfKey(1);
      el.keys = [
        [1, 0, 0, 0],
        [0.3, 0.9, -0.3, 0],
        [0.2, 0.5, -0.8, 0],
      ];
      const b = el.screenPositionOfKey(1);
      return { a, b };
    });
    // y (the third kept coordinate's neighbour) runs to the right: −0.3 instead of 0.3 is far to the left.
    expect(r.a && r.b).toBeTruthy();
    expect(Math.hypot((r.b?.x ?? 0) - (r.a?.x ?? 0), (r.b?.y ?? 0) - (r.a?.y ?? 0))).toBeGreaterThan(30);
  });

  it('a widget far below the viewport holds Spring until it comes near, or until a script reads curves', async () => {
    type Held = HTMLElement & { store: { traces: Map<string, { running: boolean }> } };
    const r = await page.evaluate(async () => {
      const host = document.createElement('div');
      host.innerHTML = '<div style="height:4000px"></div><quat-energy id="far" preset="cusp" methods="squad,spring" frames="80"></quat-energy><div style="height:4000px"></div><quat-energy id="read" preset="cusp" methods="squad,spring" frames="80"></quat-energy>';
      document.body.append(host);
      const far = document.getElementById('far') as Held;
      const read = document.getElementById('read') as Held;
      await new Promise((res) => setTimeout(res, 400));
      const before = { far: far.store.traces.has('spring'), read: read.store.traces.has('spring') };
      // Reading curves asks for Spring at once; scrolling brings the other one near.
      void (read as unknown as El).curves;
      const afterRead = read.store.traces.has('spring');
      far.scrollIntoView();
      await new Promise((res) => setTimeout(res, 400));
      const afterScroll = far.store.traces.has('spring');
      host.remove();
      window.scrollTo(0, 0);
      return { before, afterRead, afterScroll };
    });
    expect(r.before).toEqual({ far: false, read: false });
    expect(r.afterRead).toBe(true);
    expect(r.afterScroll).toBe(true);
  });

  it('quat-comparison-table fills its rows, Spring solved by the worker, and states the verdict', async () => {
    const r = await page.evaluate(async () => {
      const host = document.createElement('div');
      host.innerHTML = '<quat-comparison-table presets="cusp,pendulum" methods="squad,spring"></quat-comparison-table>';
      document.body.prepend(host);
      const el = host.firstElementChild as HTMLElement;
      const t0 = performance.now();
      while (!/of 2 examples/.test(el.shadowRoot?.querySelector('.readout')?.textContent ?? '') && performance.now() - t0 < 20000) await new Promise((res) => setTimeout(res, 50));
      const rows = [...(el.shadowRoot?.querySelectorAll('tbody tr') ?? [])].map((tr) => [...tr.children].map((c) => c.textContent ?? ''));
      const verdict = el.shadowRoot?.querySelector('.readout')?.textContent ?? '';
      host.remove();
      return { rows, verdict };
    });
    expect(r.verdict).toMatch(/^Spring has the lower energy on 2 of 2 examples/);
    expect(r.rows).toHaveLength(2);
    for (const row of r.rows) {
      // name, Squad E, Spring E, ratio, min V Squad, min V Spring, Spring iterations
      expect(row).toHaveLength(7);
      const [squadE, springE, ratio] = [Number(row[1]), Number(row[2]), Number(row[3])];
      expect(springE).toBeGreaterThan(0);
      expect(springE).toBeLessThan(squadE);
      expect(ratio).toBeCloseTo(springE / squadE, 2);
      expect(Number(row[6])).toBeGreaterThan(0);
    }
  });

  it('the sphere is driven by the keyboard alone: ] selects, arrows move, + adds, Delete removes', async () => {
    // Keys facing the default camera (x towards the viewer, w up, y to the right).
    await page.evaluate(() => {
      (document.getElementById('s') as El).keys = [
        [1, 0, 0, 0],
        [0.3, 0.9, 0.3, 0],
        [0.2, 0.5, -0.8, 0],
      ];
    });
    await page.waitForTimeout(100);
    const view = page.locator('#s .view').first();
    await view.focus();
    const before = await page.evaluate(() => (document.getElementById('s') as El).keys);
    await page.keyboard.press(']');
    const at = await page.evaluate(() => (document.getElementById('s') as El).screenPositionOfKey(1));
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    const moved = await page.evaluate(() => (document.getElementById('s') as El).keys);
    expect(moved[0]).toEqual(before[0]);
    expect(moved[2]).toEqual(before[2]);
    // Key 1 moved a little, stays a unit quaternion in the z = 0 hyperplane, and its handle went right.
    const dot = moved[1].reduce((s, c, i) => s + c * before[1][i], 0);
    const angle = Math.acos(Math.min(1, Math.abs(dot)));
    expect(angle).toBeGreaterThan(0.005);
    expect(angle).toBeLessThan(0.4);
    expect(Math.hypot(...moved[1])).toBeCloseTo(1, 12);
    expect(moved[1][3]).toBe(0);
    const after = await page.evaluate(() => (document.getElementById('s') as El).screenPositionOfKey(1));
    // Two presses of 6 px each (STEP_PX = 3 per degree of the 2° step) move the handle 12 px to the right.
    expect((after?.x ?? 0) - (at?.x ?? 0)).toBeGreaterThan(10);
    expect((after?.x ?? 0) - (at?.x ?? 0)).toBeLessThan(14);
    expect(Math.abs((after?.y ?? 0) - (at?.y ?? 0))).toBeLessThan(2);
    await page.keyboard.press('+');
    expect(await page.evaluate(() => (document.getElementById('s') as El).keys.length)).toBe(4);
    for (let i = 0; i < 3; i++) await page.keyboard.press('Delete');
    // Two keys always remain; the refusal is shown, not thrown.
    expect(await page.evaluate(() => (document.getElementById('s') as El).keys.length)).toBe(2);
    await expect(page.locator('#s .errors').innerText()).resolves.toMatch(/at least two key frames/);
  });

  it('untrusted attribute values show as text in an error box, run nothing, and leave the widget working', async () => {
    const box = page.locator('#bad .errors');
    await expect(box.isVisible()).resolves.toBe(true);
    const text = await box.innerText();
    expect(text).toMatch(/keys attribute: key 0 lacks "y"/);
    expect(text).toMatch(/unknown method "<img src=x onerror=window.__pwned=1>"/);
    expect(text).toMatch(/frames: "ten" is not a whole number/);
    const r = await page.evaluate(() => {
      const el = document.getElementById('bad') as El;
      return { pwned: (window as unknown as { __pwned?: number }).__pwned, imgs: el.shadowRoot?.querySelectorAll('img').length, methods: Object.keys(el.curves), keys: el.keys.length };
    });
    expect(r).toEqual({ pwned: undefined, imgs: 0, methods: ['slerp', 'squad'], keys: 6 });
  });

  it('quat-object from the keyboard: its view takes focus, arrows step frames, End jumps, Space plays and pauses', async () => {
    const view = page.locator('#bad .view').first();
    await view.focus();
    const frame = () => page.evaluate(() => Number(/frame (\d+)/.exec((document.getElementById('bad') as El).shadowRoot?.querySelector('.readout')?.textContent ?? '')?.[1]));
    await page.keyboard.press('Home');
    expect(await frame()).toBe(0);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowRight');
    expect(await frame()).toBe(11);
    await page.keyboard.press('ArrowLeft');
    expect(await frame()).toBe(10);
    await page.keyboard.press('End');
    const last = await frame();
    expect(last).toBeGreaterThan(10);
    await page.keyboard.press('Home');
    await page.keyboard.press(' ');
    await expect.poll(frame, { timeout: 10_000 }).toBeGreaterThan(3);
    await page.keyboard.press(' ');
    const paused = await frame();
    await page.waitForTimeout(200);
    expect(await frame()).toBe(paused);
    // Space in the toolbar's own checkbox is the checkbox's, not Play's.
    const loop = page.locator('#bad input[type="checkbox"]').first();
    const was = await loop.isChecked();
    await loop.focus();
    await page.keyboard.press(' ');
    expect(await loop.isChecked()).toBe(!was);
    await page.waitForTimeout(200);
    expect(await frame()).toBe(paused);
  });

  it('quat-energy shows Spring’s energy falling below the closed-form levels, and no console error occurred', async () => {
    await expect.poll(() => page.evaluate(() => 'spring' in (document.getElementById('e') as El).curves), { timeout: 15_000 }).toBe(true);
    const e = await page.evaluate(() => {
      const c = (document.getElementById('e') as El).curves;
      return { spring: c.spring.energy, squad: c.squad.energy, slerp: c.slerp.energy };
    });
    expect(e.spring).toBeLessThan(e.squad);
    expect(e.spring).toBeLessThan(e.slerp);
    await expect.poll(() => page.locator('#e svg .lines path[data-method="spring"]').getAttribute('d')).toMatch(/^M/);
    expect(errors).toEqual([]);
  });
});
