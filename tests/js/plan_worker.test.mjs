// The explorer's planning worker (js/src/plan_worker.js) behind browser_plan.js's WorkerPlanner, run in a
// Node thread (plan_worker_thread.mjs), against planner.mjs's plan() afresh on this thread: the same
// status, steps and path, bitwise; one plan in flight, the newest change next; each plan resumed from the
// last in the worker. (In Chromium, tests/test_live.py: the page's worker, its fallback.)
import assert from "node:assert/strict";
import { test } from "node:test";
import { Worker } from "node:worker_threads";

import { WorkerPlanner, planOptions } from "../../js/src/browser_plan.js";
import { ARM, decimate, distances, nearestRows, plan } from "../../scara_course/views/static/planner.mjs";

const OBSTACLES = [[0.898, 0.397, 0.248], [0.58, 0.8, 0.2], [-0.58, 0.4, 0.0]];
const SETTINGS = { zeta2: 3.0, zeta3: 2.5, eta: 0.5, rho0: 0.2, alpha: 1e-4, control_points: "origins", repulsion: "classic" };

// the explorer's setup for the report's scene; maxPoints above the plan's rows: the whole path comes back
function setupWith(maxPoints) {
  return {
    start: [0, 0.0873, 0.01], goal: [Math.PI / 2, (2 * Math.PI) / 3, 0.3],
    arm: { a1: ARM.a1, a2: ARM.a2, d1: ARM.d1 }, epsRatio: null, planner: {}, maxPoints,
  };
}

// a WorkerPlanner talking to a Node thread; ``answers`` fills with what it shows
function startWorker(setup) {
  const thread = new Worker(new URL("./plan_worker_thread.mjs", import.meta.url));
  const port = {
    postMessage: (message, transfer) => thread.postMessage(message, transfer),
    addEventListener: (type, listener) => thread.on(type, (data) => listener({ data })),
  };
  const answers = [];
  let wake = null;
  const planner = new WorkerPlanner(setup, (numbers) => {
    answers.push(numbers);
    if (wake) wake();
  }, port);
  const until = (count) => new Promise((resolve) => {
    wake = () => answers.length >= count && resolve();
    wake();
  });
  return { planner, answers, until, stop: () => thread.terminate() };
}

function sameFloats(got, want, what) {
  assert.ok(got instanceof Float64Array, `${what} is a Float64Array`);
  assert.equal(got.length, want.length, `${what}: length`);
  for (let i = 0; i < want.length; i++) {
    if (!Object.is(got[i], want[i])) assert.fail(`${what}[${i}] = ${got[i]}, not ${want[i]}`);
  }
}

// what the worker must have sent for ``scene``, from plan() afresh and planner.mjs's own functions
function assertAnswers(numbers, setup, scene, what) {
  const options = planOptions(setup, scene);
  const want = plan(options);
  assert.equal(numbers.status, want.status, `${what}: status`);
  assert.equal(numbers.iterations, want.iterations, `${what}: steps`);
  const path = decimate(want.path, setup.maxPoints);
  sameFloats(numbers.path, path, `${what}: path`);
  sameFloats(numbers.curve, distances(path, scene.obstacles, options.arm), `${what}: curve`);
  assert.deepEqual(numbers.clearance, Array.from(nearestRows(want.path, scene.obstacles, options.arm).distances));
  assert.equal(numbers.rows, path.length / 3);
  assert.equal(numbers.body.length, 15 * numbers.rows);
  assert.equal(numbers.result, undefined, `${what}: the whole plan stays in the worker`);
  return want;
}

test("the worker's plan of the report's scene is plan()'s, bitwise: 34,793 steps, the whole path", { timeout: 60_000 }, async () => {
  const setup = setupWith(100_000);
  const { planner, answers, until, stop } = startWorker(setup);
  try {
    const scene = { obstacles: OBSTACLES, settings: SETTINGS };
    planner.request(1, scene);
    assert.ok(planner.busy);
    await until(1);
    assert.equal(answers[0].request, 1);
    assert.equal(answers[0].source, "browser");
    const want = assertAnswers(answers[0], setup, scene, "report");
    assert.equal(want.iterations, 34_793);
    assert.equal(answers[0].path.length, want.path.length);  // not decimated: every row, bitwise
    assert.ok(!planner.busy);
  } finally {
    await stop();
  }
});

test("during a drag one plan is in flight, the newest change is planned next, resumed from the last", { timeout: 60_000 }, async () => {
  const setup = setupWith(300);
  const { planner, answers, until, stop } = startWorker(setup);
  try {
    const scene = (dx) => ({ obstacles: OBSTACLES.map((p, b) => (b === 1 ? [p[0] - dx, p[1] + dx / 3, p[2]] : p)), settings: SETTINGS });
    planner.warm(scene(0), { show: true });
    await until(1);
    assert.equal(answers[0].request, 0);
    assertAnswers(answers[0], setup, scene(0), "first");
    // ten moves of b2 while the first is planned: only the first and the tenth are planned
    for (let k = 1; k <= 10; k++) planner.request(k, scene(0.004 * k));
    await until(3);
    assert.deepEqual(answers.map((a) => a.request), [0, 1, 10]);
    assertAnswers(answers[1], setup, scene(0.004), "move 1");
    assertAnswers(answers[2], setup, scene(0.04), "move 10");
    // the worker resumed them from the plan before (replan(): the rows before b2 first acts are shared)
    assert.ok(answers[1].timings.resumedAt > 0 && answers[2].timings.resumedAt > 0, JSON.stringify(answers.map((a) => a.timings)));
    // a move answered while the next waits: that one follows at once
    planner.request(11, scene(0.044));
    planner.request(12, scene(0.048));
    await until(5);
    assert.deepEqual(answers.slice(3).map((a) => a.request), [11, 12]);
    assertAnswers(answers[4], setup, scene(0.048), "move 12");
    // a scene the planner refuses (a step of 0) is answered with its error
    const refused = { obstacles: OBSTACLES, settings: { ...SETTINGS, alpha: 0 } };
    planner.request(13, refused);
    await until(6);
    assert.equal(answers[5].request, 13);
    assert.throws(() => plan(planOptions(setup, refused)), (e) => e.argument === "alpha" && e.message === answers[5].error);
    // and the next plan is still the planner's
    planner.request(14, scene(0.05));
    await until(7);
    assertAnswers(answers[6], setup, scene(0.05), "move 14");
  } finally {
    await stop();
  }
});
