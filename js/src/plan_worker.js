// The planning worker's side: it plans the scenes the page sends with planInBrowser (planner.mjs), resuming
// each from the last (replan()), and sends back the numbers the explorer draws, their arrays transferred.
// The page's thread then only draws and handles the hand (browser_plan.js's WorkerPlanner; planners.js
// starts the worker from the bundle's own text, so that nothing is fetched).
//
// Messages from the page: {setup} first; then {id, scene, warm, quiet}: plan ``scene`` and answer
// {id, numbers} (unless ``quiet``); with ``warm``, run warmUp's drag-like plans from it while no
// other request comes. Its first message to the page is {ready: true}.
import { planInBrowser, warmUp } from "./browser_plan.js";

/**
 * Answer the plan requests that come to ``scope`` (a worker's global scope, or anything with
 * ``addEventListener("message")`` and ``postMessage(message, transfer)``).
 */
export function servePlans(scope) {
  let setup = null;
  let previous = null;  // the last plan, which the next one resumes from
  let requests = 0;  // plan requests so far: a warm-up stops at the next one
  scope.addEventListener("message", ({ data }) => {
    if (data.setup) {
      setup = data.setup;
      return;
    }
    requests += 1;
    const got = performance.timeOrigin + performance.now();  // EXPERIMENT
    const numbers = planInBrowser(setup, data.scene, previous);
    const { result, ...sent } = numbers;  // the whole path stays here: the page draws the decimated one
    if (result) previous = result;
    if (!data.quiet) {
      const transfer = sent.error ? [] : [sent.path.buffer, sent.body.buffer, sent.curve.buffer];
      if (sent.timings) sent.timings.posted = performance.timeOrigin + performance.now();  // EXPERIMENT
      if (sent.timings) sent.timings.received = data.sentAt ? got - data.sentAt : null;
      if (sent.timings) sent.timings.work = sent.timings.posted - got;
      scope.postMessage({ id: data.id, numbers: sent }, transfer);
    }
    if (data.warm && result) {
      const asked = requests;
      warmUp(setup, data.scene, result, { busy: () => requests !== asked });
    }
  });
  scope.postMessage({ ready: true });
}
