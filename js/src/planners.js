// Where the explorer plans in the page: in a worker when the page can start one, else on its own thread.
// The worker's code is its own esbuild bundle (js/build.mjs), carried in this one as text and started from
// a Blob URL: nothing is fetched, from a file:// page too, and inside an anywidget module.
import workerSource from "plan-worker-source";
import { FramePlanner, WorkerPlanner } from "./browser_plan.js";

function startWorker() {
  if (typeof Worker !== "function" || typeof Blob !== "function" || typeof URL.createObjectURL !== "function") return null;
  const url = URL.createObjectURL(new Blob([workerSource], { type: "text/javascript" }));
  try {
    return { worker: new Worker(url), url };
  } catch {
    URL.revokeObjectURL(url);  // e.g. a page whose content security policy refuses blob: workers
    return null;
  }
}

/**
 * A planner for ``setup`` that gives its numbers to ``show``: a WorkerPlanner, or a FramePlanner (the page's
 * thread) where Worker is missing, refuses to start, or fails (an error event: the worker's code did not
 * run). A failed worker's unanswered changes are planned on the page's thread. ``kind`` says which plans
 * ("worker" or "main thread"); request(), warm(), beforeFrame(), busy and dispose() as both planners have them.
 */
export function startPlanner(setup, show) {
  const started = startWorker();
  let current = started ? new WorkerPlanner(setup, show, started.worker) : new FramePlanner(setup, show);
  let warmed = null;  // warm()'s arguments, to warm a fallback the same way
  const fallBack = () => {
    if (current.kind !== "worker") return;
    const { unanswered, answers } = current;
    current.dispose();
    started.worker.terminate();
    URL.revokeObjectURL(started.url);
    current = new FramePlanner(setup, show);
    // the first plan again where the worker drew none (a first plan drawn after a drag would undo it)
    if (warmed && !(answers && warmed[1].show !== false)) current.warm(...warmed);
    if (unanswered && unanswered.id !== 0) current.request(unanswered.id, unanswered.scene);
  };
  if (started) {
    started.worker.addEventListener("error", fallBack);
    started.worker.addEventListener("messageerror", fallBack);
    started.worker.addEventListener("message", ({ data }) => data.ready && URL.revokeObjectURL(started.url));
  }
  return {
    get kind() { return current.kind; },
    get busy() { return current.busy; },
    request: (id, scene) => current.request(id, scene) === true,
    beforeFrame: () => current.beforeFrame(),
    warm: (scene, options) => {
      warmed = [scene, options];
      current.warm(scene, options);
    },
    dispose: () => {
      current.dispose();
      if (started) started.worker.terminate();
    },
  };
}
