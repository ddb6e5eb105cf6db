/**
 * Entry of the script embed, built into `dist/embed/quatlab-widgets.js` by scripts/build-embed.ts:
 * `<script type="module" src="…/quatlab-widgets.js"></script>` registers every quatlab custom element
 * (`quat-explorer`, `quat-sphere`, …) and nothing else. It sets no global besides those element names;
 * styles live in each widget's shadow root, and the Spring worker travels inside this one file.
 */
import { defineAll } from '../widgets/registry.ts';

defineAll();
