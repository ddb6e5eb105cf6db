/**
 * The landing page: loads and registers the explorer (and the widgets it is built from), so the
 * `<quat-explorer>` in index.html comes alive. Only the widgets on the page are downloaded
 * (src/widgets/loaders.ts); three.js follows when the 3-D views come into view.
 */
import { defineUsedWidgets } from '../widgets/loaders.ts';

void defineUsedWidgets();
