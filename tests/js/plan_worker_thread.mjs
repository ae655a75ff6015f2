// A Node thread that runs the explorer's planning worker (js/src/plan_worker.js) as a page's Worker runs it:
// tests/js/plan_worker.test.mjs talks to it through worker_threads' messages (structured clones, transfers).
import { parentPort } from "node:worker_threads";

import { servePlans } from "../../js/src/plan_worker.js";

servePlans(parentPort);
