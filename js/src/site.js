// The static site's entry (a classic script: a page opened from file:// may not load ES modules).
// It finds the explorers and replays that the site build wrote into the page, each a
// <div class="scara-live-static"> or <div class="scara-replay-static"> holding its numbers as JSON,
// and runs them in the browser: the explorer plans with planner.mjs (no kernel), the replay plays
// the path's numbers saved when the page was built.
import { FramePlanner, planInBrowser, warmUp } from "./browser_plan.js";
import { createReplay } from "./replay.js";
import { InputLog, createExplorer } from "./view.js";

function mountExplorer(box) {
  const { setup, scene } = JSON.parse(box.querySelector("script[type='application/json']").textContent);
  const root = document.createElement("div");
  box.append(root);
  const log = new InputLog();
  const planner = new FramePlanner(setup, (numbers) => explorer.show(numbers));
  const explorer = createExplorer(root, {
    setup, scene, escape: false, beforeFrame: planner.beforeFrame,
    onChange: (next, timeStamp, kind, times) => {
      if (kind === "release") return; // the last move's plan is drawn already
      planner.request(log.add(timeStamp, kind, times), next);
      explorer.requestRender();
    },
  });
  explorer.inputs = log.inputs;
  const first = planInBrowser(setup, scene);
  if (first.result) planner.previous = first.result;  // the first drag's plans resume from it
  explorer.show({ ...first, request: 0, source: "browser" });
  warmUp(setup, scene, first.result, {
    busy: () => explorer.dragging || planner.pending !== null || planner.queued, each: explorer.drawScene,
  });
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
