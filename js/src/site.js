// The static site's entry (a classic script: a page opened from file:// may not load ES modules).
// It finds the explorers and replays that the site build wrote into the page, each a
// <div class="scara-live-static"> or <div class="scara-replay-static"> holding its numbers as JSON,
// and runs them in the browser: the explorer plans with planner.mjs (no kernel), the replay plays
// the path's numbers saved when the page was built.
import { startPlanner } from "./planners.js";
import { createReplay } from "./replay.js";
import { InputLog, createExplorer } from "./view.js";

function mountExplorer(box) {
  const { setup, scene } = JSON.parse(box.querySelector("script[type='application/json']").textContent);
  const root = document.createElement("div");
  box.append(root);
  const log = new InputLog();
  const planner = startPlanner(setup, (numbers) => explorer.show(numbers));
  let sentAtOnce = false;
  const explorer = createExplorer(root, {
    setup, scene, escape: false, beforeFrame: planner.beforeFrame, answersSoon: () => sentAtOnce,
    onChange: (next, timeStamp, kind, times) => {
      if (kind === "release") return; // the last move's plan is drawn already
      sentAtOnce = planner.request(log.add(timeStamp, kind, times), next);
      if (!sentAtOnce) explorer.requestRender();
    },
  });
  explorer.inputs = log.inputs;
  Object.defineProperty(explorer, "planner", { get: () => planner.kind });  // "worker" or "main thread"
  // the first plan, drawn as request 0; the first drag's plans resume from it
  planner.warm(scene, { busy: () => explorer.dragging, each: explorer.drawScene });
}

function mountReplay(box) {
  const data = JSON.parse(box.querySelector("script[type='application/json']").textContent);
  const root = document.createElement("div");
  box.append(root);
  const floats = (b64) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    return new Float64Array(bytes.buffer);
  };
  createReplay(root, { ...data.setup, body: floats(data.body), times: floats(data.times) });
}

function mountAll() {
  document.querySelectorAll(".scara-live-static:not([data-mounted])").forEach((box) => {
    box.dataset.mounted = "1";
    mountExplorer(box);
  });
  document.querySelectorAll(".scara-replay-static:not([data-mounted])").forEach((box) => {
    box.dataset.mounted = "1";
    mountReplay(box);
  });
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", mountAll);
else mountAll();
