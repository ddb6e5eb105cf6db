/** The explorer's "Copy link": built from the site root, never the current page, and it restores the view on index.html. */
import { describe, expect, it } from 'vitest';
import { getPreset } from '../../src/lib/presets/index.ts';
import type { Quat } from '../../src/lib/quat/types.ts';
import { explorerFragment, explorerLink } from '../../src/widgets/embed-code.ts';
import { decodeState, defaultState, type WidgetState } from '../../src/widgets/url-state.ts';

const METHODS = ['lineuler', 'linmat', 'lerp', 'nlerp', 'slerp', 'squad', 'bezier', 'hermite', 'spring'];

/** What index.html's `<quat-explorer url-state methods="slerp,squad,spring">` holds before reading its URL. */
const indexBase: WidgetState = { ...defaultState(), methods: ['slerp', 'squad', 'spring'] };

/** Opens `link` as index.html would: its fragment decoded onto the page's own starting state. */
function open(link: string): { state: WidgetState; errors: readonly string[] } {
  const u = new URL(link);
  expect(u.pathname.endsWith('/index.html')).toBe(true);
  return decodeState(u.hash, { methods: METHODS }, indexBase);
}

describe('explorerLink', () => {
  it('points at index.html under the site root, whatever the root’s trailing slash', () => {
    const s = defaultState();
    expect(explorerLink(s, 'https://example.org/quatlab/')).toBe('https://example.org/quatlab/index.html#preset=table51&methods=slerp,squad');
    expect(explorerLink(s, 'https://example.org/quatlab')).toBe('https://example.org/quatlab/index.html#preset=table51&methods=slerp,squad');
  });

  it('always writes methods, so the library default (slerp,squad) survives index.html’s own methods attribute', () => {
    const { state, errors } = open(explorerLink(defaultState(), 'http://127.0.0.1:5173/'));
    expect(errors).toEqual([]);
    expect(state.methods).toEqual(['slerp', 'squad']);
    expect(explorerFragment(defaultState())).toBe('preset=table51&methods=slerp,squad');
  });

  it('restores a preset view with every option changed', () => {
    const p = getPreset('cusp');
    const s: WidgetState = { ...defaultState(), keys: p.keys.slice(), preset: 'cusp', frames: 321, ck: 7.5, methods: ['bezier', 'spring'], distribution: 'uniform', dropped: 'w', solver: 'paper' };
    const { state, errors } = open(explorerLink(s, 'https://example.org/'));
    expect(errors).toEqual([]);
    expect(state).toEqual(s);
  });

  it('restores edited keys to 1e-6 (the compact form’s precision) and the other settings exactly', () => {
    const keys: Quat[] = [
      [1, 0, 0, 0],
      [Math.cos(0.4), Math.sin(0.4), 0, 0],
      [0.5, 0.5, 0.5, 0.5],
    ] as unknown as Quat[];
    const s: WidgetState = { ...defaultState(), keys, preset: undefined, frames: 90, ck: 3, methods: ['squad'] };
    const link = explorerLink(s, 'https://example.org/site/');
    expect(link).toMatch(/^https:\/\/example\.org\/site\/index\.html#keys=/);
    const { state, errors } = open(link);
    expect(errors).toEqual([]);
    expect(state.keys.length).toBe(3);
    state.keys.forEach((q, i) => q.forEach((c, j) => expect(Math.abs(c - keys[i][j])).toBeLessThan(1e-6)));
    expect({ ...state, keys: [] }).toEqual({ ...s, keys: [] });
  });
});
