// FramePlanner (js/src/browser_plan.js), the explorer's scheduling of the browser's plans, on its own
// (node --test tests/js/frame_planner.test.mjs; tests/test_js_planner.py runs it in CI): a change is
// planned at once; the changes that come while a picture waits for its frame leave the newest, which is
// planned at the start of that frame, so that the frame draws it (one picture a plan, the obstacles with
// the path planned for them), and nothing is left to plan after the frame.
import assert from "node:assert/strict";
import { test } from "node:test";

import { FramePlanner, planInBrowser } from "../../js/src/browser_plan.js";

// the report's scenario, as scara_course.views.live.LiveExplorer's setup has it (eps = 2 alpha)
const SETUP = {
  start: [0, 0.0873, 0.01], goal: [Math.PI / 2, (2 * Math.PI) / 3, 0.3],
  arm: { a1: 0.5, a2: 0.5, d1: 0.3, limits: [[null, null], [null, null], [0, 0.3]] },
  threshold: 0.01, maxPoints: 400, epsRatio: 2,
};
const SETTINGS = { zeta2: 3, zeta3: 2.5, eta: 0.5, rho0: 0.2, alpha: 1e-4, control_points: "origins", repulsion: "classic" };
const sceneWith = (b2) => ({ obstacles: [[0.898, 0.397, 0.248], b2, [-0.58, 0.4, 0.0]], settings: SETTINGS });
const afterMicrotasks = () => new Promise((resolve) => queueMicrotask(resolve));
const afterTasks = () => new Promise((resolve) => setTimeout(resolve, 20));

test("one picture a plan: what comes while a picture waits for its frame is planned in that frame", async () => {
  const shown = [];
  let inFrame = false;
  const planner = new FramePlanner(SETUP, (numbers) => shown.push({ ...numbers, inFrame }));
  const frame = () => {
    inFrame = true;
    try {
      planner.beforeFrame();
    } finally {
      inFrame = false;
    }
  };

  planner.request(1, sceneWith([0.58, 0.8, 0.2]));
  await afterMicrotasks();
  assert.deepEqual(shown.map((s) => [s.request, s.inFrame]), [[1, false]]);  // planned at once

  // two moves while that picture waits for its frame: neither is planned yet
  planner.request(2, sceneWith([0.57, 0.8, 0.2]));
  planner.request(3, sceneWith([0.56, 0.8, 0.2]));
  await afterMicrotasks();
  assert.equal(shown.length, 1);

  frame();  // it draws the first picture: the newest move is planned in it, and this frame draws that too
  assert.deepEqual(shown.map((s) => [s.request, s.inFrame]), [[1, false], [3, true]]);
  const afresh = planInBrowser(SETUP, sceneWith([0.56, 0.8, 0.2]));  // the newest scene, planned from scratch
  assert.equal(shown[1].iterations, afresh.iterations);
  assert.deepEqual(shown[1].clearance, afresh.clearance);
  assert.deepEqual(Array.from(shown[1].path), Array.from(afresh.path));

  await afterTasks();
  assert.equal(shown.length, 2);  // nothing left to plan after the frame

  frame();  // a frame with nothing new plans nothing
  planner.request(4, sceneWith([0.55, 0.8, 0.2]));
  await afterMicrotasks();
  assert.deepEqual(shown.map((s) => [s.request, s.inFrame]), [[1, false], [3, true], [4, false]]);
});
