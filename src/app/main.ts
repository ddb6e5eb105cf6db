/**
 * The landing page: loads and registers the explorer (and the widgets it is built from), so the
 * `<quat-explorer>` in index.html comes alive. Only the widgets on the page are downloaded
 * (src/widgets/loaders.ts); three.js follows when the 3-D views come into view.
 */
import { defineUsedWidgets } from '../widgets/loaders.ts';
import { probeSoon } from '../widgets/views.ts';

void defineUsedWidgets();
// The explorer's 3-D views ask whether there is WebGL as it is set up: find out while its code downloads.
probeSoon();
