// planner.mjs on its own (node --test tests/js/planner.test.mjs; tests/test_js_planner.py runs it in CI).
// Agreement with the Python planner is tests/test_js_planner.py's business; here: bad inputs, and
// clearance() and decimate() against values worked out by hand; replan() against plan() afresh.
import assert from "node:assert/strict";
import { test } from "node:test";

import {
  CollisionError,
  JointLimitError,
  PlannerInputError,
  STATUSES,
  clearance,
  decimate,
  distances,
  nearestRows,
  plan,
  replan,
} from "../../scara_course/views/static/planner.mjs";

const START = [0, 0.0873, 0.01];
const GOAL = [Math.PI / 2, (2 * Math.PI) / 3, 0.3];
const OBSTACLES = [[0.898, 0.397, 0.248], [0.58, 0.8, 0.2], [-0.58, 0.4, 0.0]];

// each bad option, the argument the error must name, and a word its message must hold
const BAD_PLANS = [
  [{ start: undefined }, "start", "missing"],
  [{ start: [0, 0] }, "start", "3 numbers"],
  [{ start: "0, 0, 0" }, "start", "3 numbers"],
  [{ start: [0, NaN, 0] }, "start[1]", "finite"],
  [{ start: [0, null, 0] }, "start[1]", "number"],
  [{ goal: [0, 0, "0.1"] }, "goal[2]", "number"],
  [{ goal: [0, Infinity, 0] }, "goal[1]", "finite"],
  [{ obstacles: [[1, 2]] }, "obstacles[0]", "[x, y, z]"],
  [{ obstacles: [[1, 2, NaN]] }, "obstacles[0][2]", "finite"],
  [{ obstacles: { x: 1 } }, "obstacles", "array"],
  [{ zeta: [1, 2, 3, 4] }, "zeta", "2 (O2, O3)"],
  [{ zeta: [1, -2] }, "zeta[1]", ">= 0"],
  [{ eta: "high" }, "eta", "number"],
  [{ rho0: 0 }, "rho0", "> 0"],
  [{ obstacles: OBSTACLES, rho0: [0.2, 0.2] }, "rho0", "3 numbers"],
  [{ obstacles: OBSTACLES, rho0: [0.2, -1, 0.2] }, "rho0[1]", "> 0"],
  [{ alpha: 0 }, "alpha", "> 0"],
  [{ alpha: -1e-4 }, "alpha", "> 0"],
  [{ alpha: 1e-3, eps: 1e-4 }, "eps", "smaller than alpha"],
  [{ maxIters: 2.5 }, "maxIters", "integer"],
  [{ maxIters: 0 }, "maxIters", ">= 1"],
  [{ maxIters: 1e9 }, "maxIters", "<= 10000000"],
  [{ controlPoints: "body" }, "controlPoints", "\"origins\", \"links\""],
  [{ repulsion: "goal_aware" }, "repulsion", "\"classic\", \"goal-aware\""],
  [{ switchDistance: -1 }, "switchDistance", "> 0"],
  [{ etaBody: -0.5 }, "etaBody", ">= 0"],
  [{ goalPower: 1 }, "goalPower", "> 1"],
  [{ stuckWindow: 1 }, "stuckWindow", ">= 2"],
  [{ stuckProgress: 2 }, "stuckProgress", "<= 1"],
  [{ contact: -1 }, "contact", ">= 0"],
  [{ escape: true }, "escape", "not an option of plan()"],
  [{ arm: { a1: 0 } }, "arm.a1", "> 0"],
  [{ arm: { length: 1 } }, "arm.length", "not an option of arm"],
  [{ arm: { theta1Limits: [1, -1] } }, "arm.theta1Limits", "low < high"],
];

test("every bad option throws a PlannerInputError naming it", () => {
  for (const [bad, argument, words] of BAD_PLANS) {
    const options = { start: START, goal: GOAL, ...bad };
    for (const key of Object.keys(bad)) if (bad[key] === undefined) delete options[key];
    assert.throws(() => plan(options), (error) => {
      assert.ok(error instanceof PlannerInputError, `${argument}: ${error}`);
      assert.equal(error.argument, argument);
      assert.ok(error.message.includes(argument), error.message);
      assert.ok(error.message.includes(words), `${argument}: "${error.message}" lacks "${words}"`);
      return true;
    }, argument);
  }
});

test("plan() without an object of options throws", () => {
  for (const bad of [undefined, null, 3, [START, GOAL]]) {
    assert.throws(() => plan(bad), PlannerInputError);
  }
});

test("a start or goal beyond the joint limits throws a JointLimitError naming it", () => {
  assert.throws(() => plan({ start: [0, 0, 0.31], goal: GOAL }),
    (e) => e instanceof JointLimitError && e.argument === "start" && e.message.includes("d3"));
  assert.throws(() => plan({ start: START, goal: [2, 0, 0], arm: { theta1Limits: [-1, 1] } }),
    (e) => e instanceof JointLimitError && e.argument === "goal" && e.message.includes("theta1"));
});

test("a start or goal with the body on an obstacle throws a CollisionError naming it and the obstacle", () => {
  // the stretched arm (theta = 0) has its link 2 along x from 0.5 to 1 at the height d1 = 0.3
  assert.throws(() => plan({ start: [0, 0, 0.1], goal: GOAL, obstacles: [[2, 2, 2], [0.75, 0, 0.3]] }),
    (e) => e instanceof CollisionError && e.argument === "start" && /link 2 .* b2/.test(e.message));
  assert.throws(() => plan({ start: START, goal: [0, 0, 0.1], obstacles: [[1, 0, 0.2]] }),
    (e) => e instanceof CollisionError && e.argument === "goal" && e.message.includes("quill"));
});

test("plan() returns a status of Plan.status and a flat path of 3 (iterations + 1) numbers", () => {
  const result = plan({ start: START, goal: GOAL, obstacles: OBSTACLES, maxIters: 1000 });
  assert.ok(STATUSES.includes(result.status));
  assert.equal(result.status, "max_iterations");
  assert.equal(result.iterations, 1000);
  assert.ok(result.path instanceof Float64Array);
  assert.equal(result.path.length, 3 * 1001);
  assert.deepEqual(Array.from(result.path.subarray(0, 3)), START);
  // every step has length alpha (no joint limit is met on the way)
  for (let k = 1; k <= result.iterations; k++) {
    const d = Math.hypot(...[0, 1, 2].map((i) => result.path[3 * k + i] - result.path[3 * k - 3 + i]));
    assert.ok(Math.abs(d - 1e-4) < 1e-12, `step ${k} has length ${d}`);
  }
});

test("clearance() measures the body's distance by hand: the stretched arm along x", () => {
  // theta1 = theta2 = 0: link 1 from (0, 0, 0.3) to (0.5, 0, 0.3), link 2 to (1, 0, 0.3), the quill down to z = 0.3 - d3
  const path = Float64Array.of(0, 0, 0.2, 0, 0, 0.1);
  const got = clearance(path, [[0.25, 0.1, 0.3], [1.0, 0.0, 0.0], [0.0, 0.0, 0.5], [1.3, 0.4, 0.15]]);
  assert.ok(Math.abs(got[0] - 0.1) < 1e-15); // above link 1
  assert.ok(Math.abs(got[1] - 0.1) < 1e-15); // below the quill's tip at its lowest, z = 0.1 (row 0)
  assert.ok(Math.abs(got[2] - 0.2) < 1e-15); // above the column's top
  assert.ok(Math.abs(got[3] - 0.5) < 1e-15); // beside the quill (0.3, 0.4 away in x, y)
  assert.deepEqual(Array.from(clearance(path, [])), []);
  assert.throws(() => clearance(Float64Array.of(0, 0), []), (e) => e.argument === "path");
  assert.throws(() => clearance(path, [[0, 0]]), (e) => e.argument === "obstacles[0]");
});

// every row measured, the first least row kept: what nearestRows() must find while measuring few rows
function fullScan(path, obstacles) {
  const m = obstacles.length;
  const all = distances(path, obstacles);
  const rows = new Int32Array(m);
  const least = new Float64Array(m).fill(Infinity);
  for (let r = 0; r < path.length / 3; r++) {
    for (let b = 0; b < m; b++) {
      if (all[r * m + b] < least[b]) {
        least[b] = all[r * m + b];
        rows[b] = r;
      }
    }
  }
  return { rows, least };
}

test("nearestRows() finds the rows and distances of a full scan, measuring a few per cent of the rows", () => {
  // the report's plans (origins and links), then obstacles moved as a drag moves them, some near the path
  const cases = [
    { obstacles: OBSTACLES },
    { obstacles: OBSTACLES, controlPoints: "links" },
    { obstacles: OBSTACLES, repulsion: "goal-aware" },
  ];
  for (let i = 0; i < 6; i++) {
    const moved = OBSTACLES.map((p) => p.slice());
    moved[1][0] -= 0.03 * i;
    moved[1][1] += 0.01 * i;
    moved[0][2] -= 0.02 * i;
    cases.push({ obstacles: moved, controlPoints: i % 2 ? "links" : "origins" });
  }
  cases.push({ obstacles: [[0.7, 0.3, 0.1], [0.2, 0.6, 0.25]], maxIters: 5000 }); // a plan that stops short
  for (const options of cases) {
    const result = plan({ start: START, goal: GOAL, ...options });
    const { rows, least } = fullScan(result.path, options.obstacles);
    const found = nearestRows(result.path, options.obstacles);
    assert.deepEqual(Array.from(found.distances), Array.from(least), JSON.stringify(options));
    assert.deepEqual(Array.from(found.rows), Array.from(rows), JSON.stringify(options));
    assert.deepEqual(Array.from(clearance(result.path, options.obstacles)), Array.from(least));
    assert.ok(found.measured < 0.2 * (result.iterations + 1), `${found.measured} of ${result.iterations + 1} rows`);
  }
  // a path that jumps (rows far apart in joint space): the bound opens every stretch, still exact
  const jumpy = new Float64Array(3 * 300).map((_, i) => Math.sin(7.3 * i) * (i % 3 === 2 ? 0.15 : 3) + (i % 3 === 2 ? 0.15 : 0));
  const { rows, least } = fullScan(jumpy, OBSTACLES);
  const found = nearestRows(jumpy, OBSTACLES);
  assert.deepEqual(Array.from(found.distances), Array.from(least));
  assert.deepEqual(Array.from(found.rows), Array.from(rows));
  assert.deepEqual(Array.from(nearestRows(Float64Array.of(0, 0, 0.1), OBSTACLES).rows), [0, 0, 0]);
  assert.throws(() => nearestRows(Float64Array.of(0, 0), OBSTACLES), (e) => e.argument === "path");
  assert.throws(() => distances(jumpy, [[0, 0]]), (e) => e.argument === "obstacles[0]");
});

// a seeded generator (mulberry32), so that the drags below are the same on every run
function seeded(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function samePlan(got, want, what) {
  assert.equal(got.status, want.status, what);
  assert.equal(got.iterations, want.iterations, what);
  assert.deepEqual(got.goalInInfluence, want.goalInInfluence, what);
  assert.equal(got.path.length, want.path.length, what);
  // bitwise: Object.is tells -0 from 0 (a Float64Array's deepEqual compares with ==)
  for (let i = 0; i < want.path.length; i++) {
    if (!Object.is(got.path[i], want.path[i])) assert.fail(`${what}: path[${i}] = ${got.path[i]}, not ${want.path[i]}`);
  }
}

test("replan() during a seeded drag is plan() afresh, bitwise, and resumes part-way", () => {
  // each drag: one obstacle moved a little at a time, each plan resumed from the one before, as the
  // explorer's browser planner does; a move that puts the body on an obstacle must throw as plan() does
  const drags = [
    { controlPoints: "origins", seed: 1 },
    { controlPoints: "links", seed: 2 },
    { controlPoints: "origins", repulsion: "goal-aware", seed: 3 },
    { controlPoints: "origins", rho0: [0.2, 0.25, 0.15], seed: 4 },
    { controlPoints: "origins", maxIters: 12_000, seed: 5 }, // stops at max_iterations
    { controlPoints: "links", switchDistance: 0.3, seed: 6 },
  ];
  const statuses = new Set();
  let resumed = 0;
  let unchanged = 0;
  let steps = 0;
  for (const { seed, ...settings } of drags) {
    const random = seeded(seed);
    const obstacles = OBSTACLES.map((p) => p.slice());
    let previous = null;
    for (let move = 0; move < 7; move++) {
      const b = Math.floor(random() * obstacles.length);
      for (let i = 0; i < 3; i++) obstacles[b][i] += (random() - 0.5) * (i === 2 ? 0.04 : 0.12);
      const options = { start: START, goal: GOAL, obstacles: obstacles.map((p) => p.slice()), ...settings };
      let want;
      try {
        want = plan(options);
      } catch (error) {
        assert.throws(() => replan(previous, options), (e) => e.message === error.message);
        continue;
      }
      const got = replan(previous, options);
      samePlan(got, want, `drag ${seed}, move ${move}`);
      statuses.add(want.status);
      steps += 1;
      if (got.resumedAt > 0 && got.resumedAt < want.iterations) resumed += 1;
      if (got.resumedAt === want.iterations) unchanged += 1;
      previous = got;
    }
  }
  // the resumed loop was exercised, and so were plans of every kind of stop these drags reach
  assert.ok(resumed >= 10, `${resumed} of ${steps} plans resumed part-way`);
  assert.ok(statuses.has("converged") && statuses.has("max_iterations"), [...statuses].join(", "));
  assert.ok(unchanged + resumed <= steps);
  // anything but the obstacles changed: a plan afresh, still equal
  const first = plan({ start: START, goal: GOAL, obstacles: OBSTACLES });
  for (const change of [{ alpha: 2e-4 }, { goal: [1.5, 2, 0.3] }, { obstacles: OBSTACLES.slice(0, 2) },
    { zeta: [3, 2] }, { controlPoints: "links" }, { rho0: 0.3 }]) {
    const options = { start: START, goal: GOAL, obstacles: OBSTACLES, ...change };
    const got = replan(first, options);
    samePlan(got, plan(options), JSON.stringify(change));
    if (!change.rho0 && !change.obstacles) assert.equal(got.resumedAt, 0, JSON.stringify(change));
  }
  // the same obstacles again: the same steps, shared; no previous plan: afresh
  const again = replan(first, { start: START, goal: GOAL, obstacles: OBSTACLES.map((p) => p.slice()) });
  samePlan(again, first, "unchanged");
  assert.equal(again.resumedAt, first.iterations);
  samePlan(replan(null, { start: START, goal: GOAL, obstacles: OBSTACLES }), first, "no previous plan");
  assert.throws(() => replan(first, { start: START, goal: GOAL, alpha: 0 }), (e) => e.argument === "alpha");
});

test("decimate() keeps the first and last rows and n evenly spaced rows in order", () => {
  const rows = 1001;
  const path = new Float64Array(3 * rows).map((_, i) => Math.floor(i / 3) + (i % 3) / 10);
  const out = decimate(path, 7);
  assert.equal(out.length, 21);
  const kept = Array.from({ length: 7 }, (_, i) => out[3 * i]);
  assert.deepEqual(kept, [0, 167, 333, 500, 667, 833, 1000]);
  for (let i = 0; i < 7; i++) assert.deepEqual([out[3 * i + 1] - kept[i], out[3 * i + 2] - kept[i]].map((v) => Math.round(v * 10)), [1, 2]);
  assert.deepEqual(Array.from(decimate(path.subarray(0, 9), 7)), Array.from(path.subarray(0, 9)));
  assert.throws(() => decimate(path, 1), (e) => e.argument === "n");
  assert.throws(() => decimate(path, 2.5), (e) => e.argument === "n");
  assert.throws(() => decimate([0, 0, NaN], 2), (e) => e.argument === "path");
});
