// The planning worker's side: it plans the scenes the page sends with planInBrowser (planner.mjs), resuming
// each from the last (replan()), and sends back the numbers the explorer draws, their arrays transferred.
// The page's thread then only draws and handles the hand (browser_plan.js's WorkerPlanner; planners.js
// starts the worker from the bundle's own text, so that nothing is fetched).
//
// Messages from the page: {setup} first; then {id, scene, warm, quiet}: plan ``scene`` and answer
// {id, numbers} (unless ``quiet``); with ``warm``, run warmUp's drag-like plans from it while no
// other request comes. Its first message to the page is {ready: true}.
import { planInBrowser, warmUp } from "./browser_plan.js";
import { bodyRow } from "./common.js";
import { Camera, Painter } from "./flat3d.js";
import { Obstacles } from "./obstacles.js";
import { paintScene } from "./view.js";

// The scene's canvas, when the page gave it (an OffscreenCanvas): the worker draws each plan's picture
function sceneDrawer(setup) {
  const camera = new Camera();
  const painter = new Painter(camera);
  const obstacles = new Obstacles();
  let canvas = null, ctx = null, view = null, state = null;
  return {
    attach(offscreen) {
      canvas = offscreen;
      ctx = canvas.getContext("2d");
    },
    get ready() { return ctx !== null && view !== null && state !== null; },
    set(next) {
      if (next.camera) view = next;
      if (next.scene) state = { ...(state || {}), ...next.scene };
    },
    plan(numbers, scene) {
      state = { ...(state || { selected: -1 }), points: scene.obstacles, rho0: scene.settings.rho0 };
      if (!numbers.error) {
        const n = numbers.rows;
        state.traceBody = numbers.body.slice();  // (the numbers' own arrays go to the page)
        state.traceRows = n;
        state.closestBody = numbers.closest ? numbers.closest.body : null;
        state.endBody = numbers.status !== "converged" && n ? bodyRow(numbers.body, n - 1) : null;
      }
    },
    draw() {
      if (!ctx || !view || !state) return null;
      Object.assign(camera, view.camera);
      camera.update();
      const { ratio, size } = view;
      const width = Math.round(size[0] * ratio), height = Math.round(size[1] * ratio);
      if (canvas.width !== width || canvas.height !== height) {
        canvas.width = width;
        canvas.height = height;
      }
      ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
      ctx.fillStyle = "white";
      ctx.fillRect(0, 0, size[0], size[1]);
      paintScene(painter, obstacles, setup, state);
      painter.paint(ctx);
      return performance.timeOrigin + performance.now();
    },
  };
}

/**
 * Answer the plan requests that come to ``scope`` (a worker's global scope, or anything with
 * ``addEventListener("message")`` and ``postMessage(message, transfer)``).
 */
export function servePlans(scope) {
  let setup = null;
  let previous = null;  // the last plan, which the next one resumes from
  let requests = 0;  // plan requests so far: a warm-up stops at the next one
  let drawer = null;
  scope.addEventListener("message", ({ data }) => {
    if (data.setup) {
      setup = data.setup;
      drawer = sceneDrawer(setup);
      return;
    }
    if (data.canvas) {
      drawer.attach(data.canvas);
      return;
    }
    if (data.draw) {
      drawer.set(data.draw);
      const at = drawer.draw();
      if (data.draw.request !== null && data.draw.request !== undefined) scope.postMessage({ drawn: data.draw.request, at });
      return;
    }
    requests += 1;
    latest = data;  // only the newest request waits: it is planned once the messages that came are read
    if (!scheduled) {
      scheduled = true;
      setTimeout(planLatest, 0);
    }
  });
  let latest = null;
  let scheduled = false;
  const planLatest = () => {
    scheduled = false;
    const data = latest;
    latest = null;
    const got = performance.timeOrigin + performance.now();  // EXPERIMENT
    const numbers = planInBrowser(setup, data.scene, previous);
    const { result, ...sent } = numbers;  // the whole path stays here: the page draws the decimated one
    if (result) previous = result;
    if (!data.quiet && drawer.ready) {
      drawer.plan(sent, data.scene);
      sent.drawnAt = drawer.draw();
    }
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
  };
  scope.postMessage({ ready: true });
}
