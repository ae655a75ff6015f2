// The static site's entry (a classic script: a page opened from file:// may not load ES modules).
// It finds the explorers and replays that the site build wrote into the page, each a
// <div class="scara-live-static"> or <div class="scara-replay-static"> holding its numbers as JSON,
// and runs them in the browser: the explorer plans with planner.mjs (no kernel), the replay plays
// the path's numbers saved when the page was built.
import { clearance, decimate, plan } from "../../scara_course/views/static/planner.mjs";
import { body_points } from "../../scara_course/views/static/kinematics.mjs";
import { createReplay } from "./replay.js";
import { Coalescer, createExplorer } from "./view.js";

/** The numbers the kernel sends (views/live.py), computed here with planner.mjs. */
export function planInBrowser(setup, scene) {
  const { a1, a2, d1 } = setup.arm;
  const s = scene.settings;
  const arm = { a1, a2, d1 };
  const t0 = performance.now();
  let result;
  try {
    result = plan({
      start: setup.start, goal: setup.goal, obstacles: scene.obstacles, arm,
      zeta: [s.zeta2, s.zeta3], eta: [s.eta, s.eta], etaBody: s.eta, rho0: s.rho0, alpha: s.alpha,
      eps: setup.epsRatio === null || setup.epsRatio === undefined ? null : setup.epsRatio * s.alpha,
      controlPoints: s.control_points, repulsion: s.repulsion,
      ...(setup.planner || {}),
    });
  } catch (error) {
    return { error: error.message };
  }
  const elapsed = (performance.now() - t0) / 1000;
  const path = decimate(result.path, setup.maxPoints);
  const n = path.length / 3;
  const m = scene.obstacles.length;
  const body = new Float64Array(15 * n);
  const point = new Float64Array(15);
  const curve = new Float64Array(n * m);
  let closest = null;
  for (let i = 0; i < n; i++) {
    body_points(path[3 * i], path[3 * i + 1], path[3 * i + 2], a1, a2, d1, point);
    body.set(point, 15 * i);
    if (m) {
      const row = clearance(path.subarray(3 * i, 3 * i + 3), scene.obstacles, arm);
      curve.set(row, m * i);
      const least = Math.min(...row);
      if (!closest || least < closest.distance) closest = { distance: least, i };
    }
  }
  const minima = m ? Array.from(clearance(result.path, scene.obstacles, arm)) : [];
  const warnings = result.goalInInfluence.length
    ? [`the goal lies within rho0 of ${result.goalInInfluence.join(", ")}: it is no longer a minimum`] : [];
  return {
    total: (performance.now() - t0) / 1000,
    status: result.status, iterations: result.iterations, converged: result.status === "converged", escapes: 0,
    clearance: minima, elapsed, rows: n, path, body, curve, warnings, error: null,
    // the arm at the decimated row nearest an obstacle (the kernel finds the exact row)
    closest: closest && { body: [0, 1, 2, 3, 4].map((j) => Array.from(body.subarray(15 * closest.i + 3 * j, 15 * closest.i + 3 * j + 3))) },
  };
}

function mountExplorer(box) {
  const { setup, scene } = JSON.parse(box.querySelector("script[type='application/json']").textContent);
  const root = document.createElement("div");
  box.append(root);
  let coalescer;
  const explorer = createExplorer(root, {
    setup, scene, source: "browser, planner.mjs", escape: false,
    onChange: (next, timeStamp) => coalescer.request(next, timeStamp),
  });
  // plan after the event's frame, so that pointer moves arriving meanwhile are coalesced
  coalescer = new Coalescer((id, next) => setTimeout(() => {
    const numbers = planInBrowser(setup, next);
    explorer.show({ ...numbers, request: id });
    coalescer.answered(id);
  }, 0));
  explorer.inputs = coalescer.inputs;
  explorer.show({ ...planInBrowser(setup, scene), request: 0 });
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
