/** The landing page: registers the widgets, so the explorer in index.html comes alive. */
import { defineAll } from '../widgets/registry.ts';

defineAll();
