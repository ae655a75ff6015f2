// The planning worker's entry: built on its own (js/build.mjs) and carried in the bundle as text, which
// planners.js starts from a Blob URL.
import { servePlans } from "./plan_worker.js";

servePlans(self);
