/** The widget registry: widget id (its tag name) → custom element class, and `defineAll()` to register them. */
import { QuatEnergyElement } from './energy.ts';
import { QuatExplorerElement } from './explorer.ts';
import { QuatObjectElement } from './object.ts';
import { QuatSphereElement } from './sphere.ts';
import { QuatTimelineElement } from './timeline.ts';
import { QuatVelocityElement } from './velocity.ts';
import { FIGURE_ELEMENTS } from './figures/index.ts';

/**
 * Every widget, by the id content and embeds name it with. Composing widgets come after their parts:
 * `define` upgrades elements already in the page at once, and the explorer constructs its parts.
 */
export const WIDGET_ELEMENTS: Readonly<Record<string, CustomElementConstructor>> = {
  'quat-sphere': QuatSphereElement,
  'quat-object': QuatObjectElement,
  'quat-velocity': QuatVelocityElement,
  'quat-energy': QuatEnergyElement,
  'quat-timeline': QuatTimelineElement,
  'quat-explorer': QuatExplorerElement,
  // The chapter pages' own figures (src/widgets/figures): SVG only, no WebGL context.
  ...FIGURE_ELEMENTS,
};

/** The registered widget ids. */
export const WIDGET_IDS: readonly string[] = Object.keys(WIDGET_ELEMENTS);

/** Registers every widget not yet registered (safe to call twice, or next to another copy of the script). */
export function defineAll(registry: CustomElementRegistry = customElements): void {
  for (const [tag, cls] of Object.entries(WIDGET_ELEMENTS)) {
    if (!registry.get(tag)) registry.define(tag, cls);
  }
}

export { QuatEnergyElement, QuatExplorerElement, QuatObjectElement, QuatSphereElement, QuatTimelineElement, QuatVelocityElement };
