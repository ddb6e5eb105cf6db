/**
 * Entry of the script embed, built into `dist/embed/quatlab-widgets.js` by scripts/build-embed.ts:
 * `<script defer src="…/quatlab-widgets.js"></script>` (a classic script: no CORS header needed, works in
 * sandboxed frames) registers every quatlab custom element (`quat-explorer`, `quat-sphere`, …) and
 * nothing else. It sets no global besides those element names; styles are constructable stylesheets
 * adopted by each widget's shadow root, and the Spring worker travels inside this one file.
 */
import { defineAll } from '../widgets/registry.ts';

defineAll();
