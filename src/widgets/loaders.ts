/**
 * The site's widget loaders: widget id (its tag name) → a dynamic import of the module that defines its
 * custom element, so each page downloads only the code of the widgets it shows (each import is a chunk
 * of its own in the build; code shared by several widgets goes into shared chunks). A chapter of flat
 * SVG figures thus never loads the explorer, the Spring solver, three.js or the GIF encoder.
 *
 * src/widgets/registry.ts holds the same widgets as classes, imported eagerly, for the script embed,
 * which must be one file; a browser test checks that the two lists agree.
 */

type Loader = () => Promise<CustomElementConstructor>;

export const WIDGET_LOADERS: Readonly<Record<string, Loader>> = {
  'quat-sphere': () => import('./sphere.ts').then((m) => m.QuatSphereElement),
  'quat-object': () => import('./object.ts').then((m) => m.QuatObjectElement),
  'quat-velocity': () => import('./velocity.ts').then((m) => m.QuatVelocityElement),
  'quat-energy': () => import('./energy.ts').then((m) => m.QuatEnergyElement),
  'quat-timeline': () => import('./timeline.ts').then((m) => m.QuatTimelineElement),
  'quat-explorer': () => import('./explorer.ts').then((m) => m.QuatExplorerElement),
  'quat-calculator': () => import('./figures/calculator.ts').then((m) => m.QuatCalculatorElement),
  'quat-rotate-vector': () => import('./figures/rotate-vector.ts').then((m) => m.QuatRotateVectorElement),
  'quat-double-cover': () => import('./figures/double-cover.ts').then((m) => m.QuatDoubleCoverElement),
  'quat-power': () => import('./figures/power.ts').then((m) => m.QuatPowerElement),
  'quat-euler-theorem': () => import('./figures/euler-theorem.ts').then((m) => m.QuatEulerTheoremElement),
  'quat-gimbal': () => import('./figures/gimbal.ts').then((m) => m.QuatGimbalElement),
  'quat-euler-order': () => import('./figures/euler-order.ts').then((m) => m.QuatEulerOrderElement),
  'quat-converter': () => import('./figures/converter.ts').then((m) => m.QuatConverterElement),
  'quat-lerp-slerp': () => import('./figures/lerp-slerp.ts').then((m) => m.QuatLerpSlerpElement),
  'quat-plane-curves': () => import('./figures/plane-curves.ts').then((m) => m.QuatPlaneCurvesElement),
  'quat-spring-steps': () => import('./figures/spring-steps.ts').then((m) => m.QuatSpringStepsElement),
  'quat-key-weight': () => import('./figures/key-weight.ts').then((m) => m.QuatKeyWeightElement),
  'quat-comparison-table': () => import('./figures/comparison-table.ts').then((m) => m.QuatComparisonTableElement),
  'quat-curvature': () => import('./figures/curvature.ts').then((m) => m.QuatCurvatureElement),
  'quat-dexp': () => import('./figures/dexp.ts').then((m) => m.QuatDexpElement),
  'quat-bezier-ends': () => import('./figures/bezier-ends.ts').then((m) => m.QuatBezierEndsElement),
  'quat-hermite': () => import('./figures/hermite.ts').then((m) => m.QuatHermiteElement),
  'quat-complex-plane': () => import('./figures/complex-plane.ts').then((m) => m.QuatComplexPlaneElement),
  'quat-sandwich': () => import('./figures/sandwich.ts').then((m) => m.QuatSandwichElement),
  'quat-long-way': () => import('./figures/long-way.ts').then((m) => m.QuatLongWayElement),
  'quat-worked-example': () => import('./figures/worked-example.ts').then((m) => m.QuatWorkedExampleElement),
};

/**
 * Widgets that construct other widgets (`new QuatSphereElement()`): their parts are registered first,
 * since an element class can be constructed only once it is defined. The parts' modules are static
 * imports of the composing widget's module, so they come in the same download.
 */
const PARTS: Readonly<Record<string, readonly string[]>> = {
  'quat-explorer': ['quat-sphere', 'quat-object', 'quat-velocity', 'quat-energy', 'quat-timeline'],
};

const defining = new Map<string, Promise<boolean>>();

/**
 * Loads and registers the widget `tag` (and its parts) unless it is registered already. Resolves to
 * false for a tag that is no quatlab widget; rejects when its code cannot be downloaded (a later call
 * tries again).
 */
export function defineWidget(tag: string, registry: CustomElementRegistry = customElements): Promise<boolean> {
  const load = Object.hasOwn(WIDGET_LOADERS, tag) ? WIDGET_LOADERS[tag] : undefined;
  if (!load) return Promise.resolve(false);
  if (registry.get(tag)) return Promise.resolve(true);
  let p = defining.get(tag);
  if (!p) {
    p = (async () => {
      const [cls] = await Promise.all([load(), ...(PARTS[tag] ?? []).map((part) => defineWidget(part, registry))]);
      if (!registry.get(tag)) registry.define(tag, cls);
      return true;
    })();
    defining.set(tag, p);
    p.catch(() => defining.delete(tag));
  }
  return p;
}

/** Loads and registers every quatlab widget used by an element in `root` (not inside templates). */
export async function defineUsedWidgets(root: ParentNode = document, registry: CustomElementRegistry = customElements): Promise<void> {
  const tags = Object.keys(WIDGET_LOADERS).filter((tag) => root.querySelector(tag));
  await Promise.all(tags.map((tag) => defineWidget(tag, registry)));
}
