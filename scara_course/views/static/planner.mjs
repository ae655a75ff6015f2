// The descent planner in JavaScript: the loop of scara_course/planning/_descent.py, step for step.
//
// Normalised gradient descent on the potential field of the course, for the explorer on the
// static site (no kernel). The kinematics come from ./kinematics.mjs, printed from the same SymPy
// derivation as the Python package's _generated.py; the loop below is _descent.descend written
// again in JavaScript, in the same order of operations, so that the two planners agree: the same
// status on every scenario, and the same step count except where Math.sin/Math.cos and Python's
// math.sin/math.cos round differently in the last bit (tests/test_js_planner.py measures it).
//
// A plain ES module without dependencies: it runs in Node and in a browser opened from file://.
//
//   import { plan, clearance, decimate } from "./planner.mjs";
//   const result = plan({ start: [0, 0.0873, 0.01], goal: [Math.PI / 2, 2 * Math.PI / 3, 0.3],
//                         obstacles: [[0.898, 0.397, 0.248], [0.58, 0.8, 0.2], [-0.58, 0.4, 0.0]] });
//   result.status;      // "converged"
//   result.iterations;  // 34793
//   clearance(result.path, obstacles);  // the body's minimum distance to each obstacle
//   replan(result, { ...options, obstacles: moved });  // plan()'s result, bitwise, resumed from result's loop
//
// Speed: a warm plan of the report's scenario takes about 6 ms of CPU in Node 20 (31,111 and 34,793
// steps; benchmarks/bench_js_planner.py). The first plan of a page runs while V8 compiles the loop
// (50 to 200 ms); a page that plans once when it loads has the fast loop by the first drag.
//
// What is not here: the escape walks of DescentSettings.escape (numpy's seeded generator has no
// twin in the browser); a local minimum is reported, as the Python planner does with escape=False.

import {
  body_points, body_points_scalar, body_trig_scalar, goal_aware_force_scalar, origins_trig_scalar,
  link_torque_link1_trig_scalar, link_torque_link2_trig_scalar, link_torque_quill_trig_scalar,
  origins_torque_trig_scalar,
} from "./kinematics.mjs";

/** The statuses of Python's Plan.status. */
export const STATUSES = Object.freeze(["converged", "local_minimum", "goal_in_influence", "max_iterations"]);
export const CONTROL_POINTS = Object.freeze(["origins", "links"]);
export const REPULSIONS = Object.freeze(["classic", "goal-aware"]);
/** Most steps a plan may take (Python's settings.MAX_ITERS): the path buffer is allocated up front. */
export const MAX_ITERS = 10_000_000;

/** The defaults of Python's Gains and DescentSettings (a test holds them equal). */
export const DEFAULTS = Object.freeze({
  zeta: Object.freeze([3.0, 2.5]),
  eta: Object.freeze([0.5, 0.5]),
  rho0: 0.2,
  alpha: 1e-4,
  eps: null, // null: 2 * alpha
  maxIters: 200_000,
  controlPoints: "origins",
  repulsion: "classic",
  switchDistance: null, // null: the parabolic well everywhere
  etaBody: 0.5,
  goalPower: 2.0,
  stuckWindow: 200,
  stuckProgress: 0.1,
  contact: 1e-3,
});

/** The report's arm (Python's Scara()): link lengths, column height and joint limits. */
export const ARM = Object.freeze({
  a1: 0.5,
  a2: 0.5,
  d1: 0.3,
  theta1Limits: Object.freeze([-Infinity, Infinity]),
  theta2Limits: Object.freeze([-Infinity, Infinity]),
  d3Limits: null, // null: [0, d1]
});

const PLAN_KEYS = ["start", "goal", "obstacles", "arm", ...Object.keys(DEFAULTS)];
const ARM_KEYS = Object.keys(ARM);
const LIMIT_TOLERANCE = 1e-7; // as Python's kinematics.LIMIT_TOLERANCE
const SEGMENT_LABELS = ["column", "link 1", "link 2", "quill"];

// the loop's codes, as in _descent
const CONVERGED = 0;
const STUCK = 1;
const MAX_ITERATIONS = 2;
const NO_TORQUE = 3;

const PI = Math.PI;
const TWO_PI = 2.0 * Math.PI;
const INF = Infinity;
const STEP_SLACK = 1.001;
const STEP_FLOOR = 1e-9;

/** A bad argument of plan(), clearance() or decimate(); `argument` names it. */
export class PlannerInputError extends Error {
  constructor(argument, message) {
    super(message);
    this.name = "PlannerInputError";
    this.argument = argument;
  }
}

/** start or goal beyond the arm's joint limits (Python's JointLimitError). */
export class JointLimitError extends PlannerInputError {
  constructor(argument, message) {
    super(argument, message);
    this.name = "JointLimitError";
  }
}

/** start or goal with the body on an obstacle (Python's CollisionError). */
export class CollisionError extends PlannerInputError {
  constructor(argument, message) {
    super(argument, message);
    this.name = "CollisionError";
  }
}

// -- input checks: each names its argument ---------------------------------------------------
function describe(value) {
  if (value === null) return "null";
  if (Array.isArray(value)) return `an array of ${value.length}`;
  if (ArrayBuffer.isView(value)) return `a ${value.constructor.name} of ${value.length}`;
  if (typeof value === "string") return `the string ${JSON.stringify(value)}`;
  return `${typeof value} ${String(value)}`;
}

function isArrayLike(value) {
  return Array.isArray(value) || (ArrayBuffer.isView(value) && !(value instanceof DataView));
}

function real(value, name, { low = null, lowInclusive = true, high = null } = {}) {
  if (typeof value !== "number") {
    throw new PlannerInputError(name, `${name} must be a number, got ${describe(value)}`);
  }
  if (!Number.isFinite(value)) throw new PlannerInputError(name, `${name} must be finite, got ${value}`);
  if (low !== null && (value < low || (!lowInclusive && value === low))) {
    throw new PlannerInputError(name, `${name} must be ${lowInclusive ? ">=" : ">"} ${low}, got ${value}`);
  }
  if (high !== null && value > high) throw new PlannerInputError(name, `${name} must be <= ${high}, got ${value}`);
  return value;
}

function integer(value, name, low, high) {
  if (typeof value !== "number" || !Number.isInteger(value)) {
    throw new PlannerInputError(name, `${name} must be an integer, got ${describe(value)}`);
  }
  if (value < low) throw new PlannerInputError(name, `${name} must be >= ${low}, got ${value}`);
  if (value > high) throw new PlannerInputError(name, `${name} must be <= ${high}, got ${value}`);
  return value;
}

function vector3(value, name) {
  if (!isArrayLike(value) || value.length !== 3) {
    throw new PlannerInputError(name, `${name} must be an array of 3 numbers, got ${describe(value)}`);
  }
  const out = new Float64Array(3);
  for (let i = 0; i < 3; i++) out[i] = real(value[i], `${name}[${i}]`);
  return out;
}

function choice(value, name, choices) {
  if (!choices.includes(value)) {
    throw new PlannerInputError(
      name, `${name} must be one of ${choices.map((c) => JSON.stringify(c)).join(", ")}; got ${describe(value)}`);
  }
  return value;
}

// zeta and eta: one number for both, [O2, O3] as Python's Gains has them, or [O1, O2, O3] (O1, the
// column top, never moves: its Jacobian is zero, so its gain exerts no torque and is only checked)
function gains(value, name) {
  if (typeof value === "number") value = [value, value];
  if (!isArrayLike(value) || (value.length !== 2 && value.length !== 3)) {
    throw new PlannerInputError(
      name, `${name} must be a number or an array of 2 (O2, O3) or 3 (O1, O2, O3) numbers, got ${describe(value)}`);
  }
  const checked = Array.from(value, (v, i) => real(v, `${name}[${i}]`, { low: 0 }));
  return checked.slice(-2);
}

function limitsPair(value, name, fallback) {
  if (value === undefined || value === null) return fallback;
  if (!isArrayLike(value) || value.length !== 2) {
    throw new PlannerInputError(name, `${name} must be a pair [low, high], got ${describe(value)}`);
  }
  const bound = (v, k) => {
    if (v === -Infinity || v === Infinity || v === null) return v === null ? (k ? INF : -INF) : v;
    return real(v, `${name}[${k}]`);
  };
  const low = bound(value[0], 0);
  const high = bound(value[1], 1);
  if (!(low < high)) throw new PlannerInputError(name, `${name} must satisfy low < high, got [${low}, ${high}]`);
  return [low, high];
}

function plainObject(value, name) {
  if (value === null || typeof value !== "object" || isArrayLike(value)) {
    throw new PlannerInputError(name, `${name} must be an object of named options, got ${describe(value)}`);
  }
  return value;
}

function unknownKeys(value, known, prefix, where) {
  for (const key of Object.keys(value)) {
    if (!known.includes(key)) {
      const argument = prefix ? `${prefix}.${key}` : key;
      throw new PlannerInputError(argument, `${argument} is not an option of ${where}; known: ${known.join(", ")}`);
    }
  }
}

/** The arm as {a1, a2, d1, limits: Float64Array(6) lo1, hi1, lo2, hi2, lo3, hi3}, checked. */
function checkArm(value) {
  const arm = value === undefined ? {} : plainObject(value, "arm");
  unknownKeys(arm, ARM_KEYS, "arm", "arm");
  const get = (key) => (arm[key] === undefined ? ARM[key] : arm[key]);
  const a1 = real(get("a1"), "arm.a1", { low: 0, lowInclusive: false });
  const a2 = real(get("a2"), "arm.a2", { low: 0, lowInclusive: false });
  const d1 = real(get("d1"), "arm.d1", { low: 0, lowInclusive: false });
  const t1 = limitsPair(get("theta1Limits"), "arm.theta1Limits", [-INF, INF]);
  const t2 = limitsPair(get("theta2Limits"), "arm.theta2Limits", [-INF, INF]);
  const d3 = limitsPair(get("d3Limits"), "arm.d3Limits", [0.0, d1]);
  return { a1, a2, d1, limits: Float64Array.of(t1[0], t1[1], t2[0], t2[1], d3[0], d3[1]) };
}

function checkObstacles(value, name = "obstacles") {
  if (value === undefined) value = [];
  if (!isArrayLike(value)) {
    throw new PlannerInputError(name, `${name} must be an array of [x, y, z] points, got ${describe(value)}`);
  }
  const m = value.length;
  const out = new Float64Array(3 * m);
  for (let b = 0; b < m; b++) {
    const row = value[b];
    if (!isArrayLike(row) || row.length !== 3) {
      throw new PlannerInputError(`${name}[${b}]`, `${name}[${b}] must be an [x, y, z] point, got ${describe(row)}`);
    }
    for (let i = 0; i < 3; i++) out[3 * b + i] = real(row[i], `${name}[${b}][${i}]`);
  }
  return out;
}

function checkRho0(value, m) {
  const out = new Float64Array(m);
  if (typeof value === "number") {
    out.fill(real(value, "rho0", { low: 0, lowInclusive: false }));
    return out;
  }
  if (!isArrayLike(value) || value.length !== m) {
    throw new PlannerInputError("rho0", `rho0 must be a number or an array of ${m} numbers (one per obstacle), `
      + `got ${describe(value)}`);
  }
  for (let b = 0; b < m; b++) out[b] = real(value[b], `rho0[${b}]`, { low: 0, lowInclusive: false });
  return out;
}

// -- geometry ----------------------------------------------------------------------------------
const BODY = new Float64Array(15);
const PUSH = new Float64Array(5); // s, distance, offset (point - p)

// _descent._segment_push: the fraction s, distance and offset of segment ab's point nearest to p
function segmentPush(ax, ay, az, bx, by, bz, px, py, pz, out) {
  const dx = bx - ax;
  const dy = by - ay;
  const dz = bz - az;
  const dd = dx * dx + dy * dy + dz * dz;
  let s = 0.0;
  if (dd > 0.0) {
    s = ((px - ax) * dx + (py - ay) * dy + (pz - az) * dz) / dd;
    if (s < 0.0) s = 0.0;
    else if (s > 1.0) s = 1.0;
  }
  const ox = ax + s * dx - px;
  const oy = ay + s * dy - py;
  const oz = az + s * dz - pz;
  out[0] = s;
  out[1] = Math.sqrt(ox * ox + oy * oy + oz * oz);
  out[2] = ox;
  out[3] = oy;
  out[4] = oz;
  return out;
}

function segmentDistance(body, j, px, py, pz) {
  const i = 3 * j;
  return segmentPush(body[i], body[i + 1], body[i + 2], body[i + 3], body[i + 4], body[i + 5], px, py, pz, PUSH)[1];
}

// the body's distance to obstacle b, and which of its four segments is nearest
function bodyDistance(body, obstacles, b) {
  const px = obstacles[3 * b];
  const py = obstacles[3 * b + 1];
  const pz = obstacles[3 * b + 2];
  let best = INF;
  let segment = 0;
  for (let j = 0; j < 4; j++) {
    const d = segmentDistance(body, j, px, py, pz);
    if (d < best) {
      best = d;
      segment = j;
    }
  }
  return [best, segment];
}

// Python's _engine.validate_collision
function checkCollision(arm, q, name, obstacles, contact) {
  const body = body_points(q[0], q[1], q[2], arm.a1, arm.a2, arm.d1, BODY);
  const m = obstacles.length / 3;
  let worst = -1;
  let worstDistance = INF;
  let worstSegment = 0;
  for (let b = 0; b < m; b++) {
    const [d, segment] = bodyDistance(body, obstacles, b);
    if (d <= contact && d < worstDistance) {
      worst = b;
      worstDistance = d;
      worstSegment = segment;
    }
  }
  if (worst >= 0) {
    const where = Array.from(obstacles.subarray(3 * worst, 3 * worst + 3));
    throw new CollisionError(name, `${name} puts the arm's ${SEGMENT_LABELS[worstSegment]} at `
      + `${worstDistance.toPrecision(3)} m from obstacle b${worst + 1} at [${where.join(", ")}] `
      + `(contact distance ${contact} m): ${name} is in collision`);
  }
}

// Python's Scara.validate_limits (no wrapping)
function checkLimits(arm, q, name) {
  const labels = ["theta1", "theta2", "d3"];
  for (let j = 0; j < 3; j++) {
    const low = arm.limits[2 * j];
    const high = arm.limits[2 * j + 1];
    if (!(q[j] >= low - LIMIT_TOLERANCE && q[j] <= high + LIMIT_TOLERANCE)) {
      throw new JointLimitError(name, `${name} has ${labels[j]} = ${q[j]}, outside its limits [${low}, ${high}]`
        + (j === 2 ? " (the quill's stroke, in metres)" : " (radians)"));
    }
  }
}

// Python's _engine.goal_influence: the control points inside an obstacle's influence at the goal
function goalInfluence(arm, goal, obstacles, rho0, controlPoints, repulsion) {
  const m = rho0.length;
  const found = [];
  const body = body_points(goal[0], goal[1], goal[2], arm.a1, arm.a2, arm.d1, BODY);
  if (repulsion !== "goal-aware") {
    // goal-aware repulsion vanishes at the goal with its gradient: O2 and O3 leave it a minimum
    for (const [label, row] of [["O2", 2], ["O3", 4]]) {
      for (let b = 0; b < m; b++) {
        const dx = body[3 * row] - obstacles[3 * b];
        const dy = body[3 * row + 1] - obstacles[3 * b + 1];
        const dz = body[3 * row + 2] - obstacles[3 * b + 2];
        const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (d <= rho0[b]) found.push(`${label} is ${d.toFixed(3)} m from b${b + 1} (rho0 = ${rho0[b]} m)`);
      }
    }
  }
  if (controlPoints === "links") {
    for (let b = 0; b < m; b++) {
      let best = INF;
      let segment = 1;
      for (let j = 1; j < 4; j++) { // the moving links
        const d = segmentDistance(body, j, obstacles[3 * b], obstacles[3 * b + 1], obstacles[3 * b + 2]);
        if (d < best) {
          best = d;
          segment = j;
        }
      }
      if (best <= rho0[b]) {
        found.push(`the ${SEGMENT_LABELS[segment]} is ${best.toFixed(3)} m from b${b + 1} (rho0 = ${rho0[b]} m)`);
      }
    }
  }
  return found;
}

// -- the loop ----------------------------------------------------------------------------------
let pathBuffer = new Float64Array(0);
let activeBuffer = new Int32Array(1);
// the loop's state at each refresh row (rows 0, refresh, 2 refresh, ...): where its next goal and
// progress tests are due; with the path's row that is all replan() needs to resume there
let goalsBuffer = new Int32Array(1);
let progressBuffer = new Int32Array(1);
const POINTS = new Float64Array(16);
const TAU = new Float64Array(3);
const FORCE = new Float64Array(3);

// Python's Python float modulo (the sign of the divisor), for wrapping angles to [-pi, pi)
function wrap(e) {
  let r = (e + PI) % TWO_PI;
  if (r < 0) r += TWO_PI;
  return r - PI;
}

// the neighbour list's test, at a refresh: is obstacle (bx, by, bz) within reach of a control point
// (origins: O2, O3; links: the moving segments link 1, link 2 and the quill; the column never moves)
function nearBody(links, b, bx, by, bz, reach) {
  if (links) {
    return segmentPush(b[0], b[1], b[2], b[3], b[4], b[5], bx, by, bz, PUSH)[1] <= reach
      || segmentPush(b[3], b[4], b[5], b[6], b[7], b[8], bx, by, bz, PUSH)[1] <= reach
      || segmentPush(b[6], b[7], b[8], b[9], b[10], b[11], bx, by, bz, PUSH)[1] <= reach;
  }
  let dx = b[3] - bx;
  let dy = b[4] - by;
  let dz = b[5] - bz;
  if (dx * dx + dy * dy + dz * dz <= reach * reach) return true;
  dx = b[9] - bx;
  dy = b[10] - by;
  dz = b[11] - bz;
  return dx * dx + dy * dy + dz * dz <= reach * reach;
}

/**
 * _descent.descend: from (t1, t2, d3), stored at path row p.k0 (0, or a refresh row replan() resumes
 * at, with the goal and progress tests due at p.goalAt0 and p.progressAt0), until a stop condition.
 * At each refresh row k it stores in p.goals and p.progress, at k / refresh, where those two tests were
 * due as the row began. Returns k (the last stored row) * 4 + the code, to return two integers without
 * allocating.
 */
function descend(path, p) {
  const { a1, a2, d1, lo1, hi1, lo2, hi2, lo3, hi3 } = p;
  const { zeta2, zeta3, eta2, eta3, etaBody, switchDistance, links, goalAware, goalPower } = p;
  const { alpha, eps, maxIters, window, minProgress, refresh, margin } = p;
  const { g1, g2, g3, gx2, gy2, gz2, gx3, gy3, gz3 } = p;
  const { obstacles, rho0, active, goals, progress } = p;
  const nObs = rho0.length;
  let k = p.k0 | 0; // (| 0: an integer to V8's compiler)
  let t1 = path[3 * k];
  let t2 = path[3 * k + 1];
  let d3 = path[3 * k + 2];
  let nActive = 0;
  const conic = switchDistance < INF;
  const attractiveGain = (dist, zeta) => (dist <= switchDistance ? zeta : (zeta * switchDistance) / dist);
  let negGain2 = -attractiveGain(0.0, zeta2);
  let negGain3 = -attractiveGain(0.0, zeta3);
  const clipAngles = lo1 > -INF || hi1 < INF || lo2 > -INF || hi2 < INF;
  const perStep = STEP_SLACK * alpha + STEP_FLOOR;
  let goalAt = p.goalAt0;
  let progressAt = p.progressAt0;
  let refreshAt = k;
  let due = k;
  let j = 3 * k;
  let xc = 0.0, yc = 0.0, zc = 0.0, xw = 0.0, yw = 0.0, zw = 0.0;
  let x2 = 0.0, y2 = 0.0, z2 = 0.0, x3 = 0.0, y3 = 0.0, z3 = 0.0;
  let c1 = 0.0, s1 = 0.0, c12 = 0.0, s12 = 0.0;
  for (;;) {
    if (k >= due) {
      const goalEntry = goalAt;
      const progressEntry = progressAt;
      if (k >= goalAt) {
        // the report's test, revolute joints compared modulo 2 pi
        let e1 = t1 - g1;
        if (e1 > PI || e1 < -PI) e1 = wrap(e1);
        let e2 = t2 - g2;
        if (e2 > PI || e2 < -PI) e2 = wrap(e2);
        const e3 = d3 - g3;
        const dist = Math.sqrt(e1 * e1 + e2 * e2 + e3 * e3);
        if (dist < eps) return 4 * k + CONVERGED;
        goalAt = k + Math.max(1, Math.trunc((dist - eps) / perStep));
      }
      if (k >= maxIters) return 4 * k + MAX_ITERATIONS;
      if (k >= progressAt) {
        const i = 3 * (k - window);
        let e1 = t1 - path[i];
        if (e1 > PI || e1 < -PI) e1 = wrap(e1);
        let e2 = t2 - path[i + 1];
        if (e2 > PI || e2 < -PI) e2 = wrap(e2);
        const e3 = d3 - path[i + 2];
        if (Math.sqrt(e1 * e1 + e2 * e2 + e3 * e3) < minProgress) return 4 * k + STUCK;
        progressAt = k + window;
      }
      if (k >= refreshAt) {
        const b = body_points_scalar(t1, t2, d3, a1, a2, d1, POINTS);
        nActive = 0;
        for (let m = 0; m < nObs; m++) {
          if (nearBody(links, b, obstacles[3 * m], obstacles[3 * m + 1], obstacles[3 * m + 2], rho0[m] + margin)) {
            active[nActive++] = m;
          }
        }
        goals[k / refresh] = goalEntry;
        progress[k / refresh] = progressEntry;
        refreshAt = k + refresh;
      }
      due = Math.min(goalAt, maxIters, progressAt, refreshAt);
    }

    if (links) {
      const b = body_trig_scalar(t1, t2, d3, a1, a2, d1, POINTS);
      xc = b[0]; yc = b[1]; zc = b[2]; x2 = b[3]; y2 = b[4]; z2 = b[5];
      xw = b[6]; yw = b[7]; zw = b[8]; x3 = b[9]; y3 = b[10]; z3 = b[11];
      c1 = b[12]; s1 = b[13]; c12 = b[14]; s12 = b[15];
    } else {
      const b = origins_trig_scalar(t1, t2, d3, a1, a2, d1, POINTS);
      x2 = b[0]; y2 = b[1]; z2 = b[2]; x3 = b[3]; y3 = b[4]; z3 = b[5];
      c1 = b[6]; s1 = b[7]; c12 = b[8]; s12 = b[9];
    }

    // attractive forces on O2 and O3
    let dx = x2 - gx2;
    let dy = y2 - gy2;
    let dz = z2 - gz2;
    if (conic) negGain2 = -attractiveGain(Math.sqrt(dx * dx + dy * dy + dz * dz), zeta2);
    let f2x = negGain2 * dx;
    let f2y = negGain2 * dy;
    let f2z = negGain2 * dz;
    dx = x3 - gx3;
    dy = y3 - gy3;
    dz = z3 - gz3;
    if (conic) negGain3 = -attractiveGain(Math.sqrt(dx * dx + dy * dy + dz * dz), zeta3);
    let f3x = negGain3 * dx;
    let f3y = negGain3 * dy;
    let f3z = negGain3 * dz;

    // repulsive forces on O2 and O3 (and, with links, on the body's nearest points)
    let tl1 = 0.0;
    let tl2 = 0.0;
    let tl3 = 0.0;
    for (let n = 0; n < nActive; n++) {
      const m = active[n];
      const bx = obstacles[3 * m];
      const by = obstacles[3 * m + 1];
      const bz = obstacles[3 * m + 2];
      const r0 = rho0[m];
      dx = x2 - bx;
      dy = y2 - by;
      dz = z2 - bz;
      let rho = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (rho > 0.0 && rho <= r0) {
        if (goalAware) {
          const ex = x2 - gx2;
          const ey = y2 - gy2;
          const ez = z2 - gz2;
          if (ex * ex + ey * ey + ez * ez > 0.0) { // at the goal itself the force vanishes
            const u = goal_aware_force_scalar(dx, dy, dz, ex, ey, ez, eta2, r0, goalPower, FORCE);
            f2x += u[0];
            f2y += u[1];
            f2z += u[2];
          }
        } else {
          const c = (eta2 * (1.0 / rho - 1.0 / r0)) / (rho * rho) / rho;
          f2x += c * dx;
          f2y += c * dy;
          f2z += c * dz;
        }
      }
      dx = x3 - bx;
      dy = y3 - by;
      dz = z3 - bz;
      rho = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (rho > 0.0 && rho <= r0) {
        if (goalAware) {
          const ex = x3 - gx3;
          const ey = y3 - gy3;
          const ez = z3 - gz3;
          if (ex * ex + ey * ey + ez * ez > 0.0) {
            const u = goal_aware_force_scalar(dx, dy, dz, ex, ey, ez, eta3, r0, goalPower, FORCE);
            f3x += u[0];
            f3y += u[1];
            f3z += u[2];
          }
        } else {
          const c = (eta3 * (1.0 / rho - 1.0 / r0)) / (rho * rho) / rho;
          f3x += c * dx;
          f3y += c * dy;
          f3z += c * dz;
        }
      }
      if (links) {
        // floating control points: the nearest point of each moving segment. Unrolled, one block a
        // segment (like O2's and O3's above), as _descent.py's loop is (numba): the same blocks in the
        // same order, so that both languages add the same numbers in the same order.
        let q = segmentPush(xc, yc, zc, x2, y2, z2, bx, by, bz, PUSH);
        rho = q[1];
        if (rho > 0.0 && rho <= r0) {
          const c = (etaBody * (1.0 / rho - 1.0 / r0)) / (rho * rho) / rho;
          const u = link_torque_link1_trig_scalar(c1, s1, c12, s12, q[0], a1, a2, d1, c * q[2], c * q[3], c * q[4], TAU);
          tl1 += u[0];
          tl2 += u[1];
          tl3 += u[2];
        }
        q = segmentPush(x2, y2, z2, xw, yw, zw, bx, by, bz, PUSH);
        rho = q[1];
        if (rho > 0.0 && rho <= r0) {
          const c = (etaBody * (1.0 / rho - 1.0 / r0)) / (rho * rho) / rho;
          const u = link_torque_link2_trig_scalar(c1, s1, c12, s12, q[0], a1, a2, d1, c * q[2], c * q[3], c * q[4], TAU);
          tl1 += u[0];
          tl2 += u[1];
          tl3 += u[2];
        }
        q = segmentPush(xw, yw, zw, x3, y3, z3, bx, by, bz, PUSH);
        rho = q[1];
        if (rho > 0.0 && rho <= r0) {
          const c = (etaBody * (1.0 / rho - 1.0 / r0)) / (rho * rho) / rho;
          const u = link_torque_quill_trig_scalar(c1, s1, c12, s12, q[0], a1, a2, d1, c * q[2], c * q[3], c * q[4], TAU);
          tl1 += u[0];
          tl2 += u[1];
          tl3 += u[2];
        }
      }
    }

    const tau = origins_torque_trig_scalar(c1, s1, c12, s12, a1, a2, d1, f2x, f2y, f2z, f3x, f3y, f3z, TAU);
    let tau1 = tau[0];
    let tau2 = tau[1];
    let tau3 = tau[2];
    if (links) {
      tau1 += tl1;
      tau2 += tl2;
      tau3 += tl3;
    }
    // at a joint limit, drop the part of tau that pushes into it before normalising
    if ((d3 >= hi3 && tau3 > 0.0) || (d3 <= lo3 && tau3 < 0.0)) tau3 = 0.0;
    if (clipAngles) {
      if ((t1 >= hi1 && tau1 > 0.0) || (t1 <= lo1 && tau1 < 0.0)) tau1 = 0.0;
      if ((t2 >= hi2 && tau2 > 0.0) || (t2 <= lo2 && tau2 < 0.0)) tau2 = 0.0;
    }
    const norm = Math.sqrt(tau1 * tau1 + tau2 * tau2 + tau3 * tau3);
    if (norm === 0.0) return 4 * k + NO_TORQUE;
    const step = alpha / norm;
    t1 += step * tau1;
    t2 += step * tau2;
    d3 += step * tau3;
    // joint limits: project onto the box (the angles are usually free)
    if (clipAngles) {
      if (t1 < lo1) t1 = lo1;
      else if (t1 > hi1) t1 = hi1;
      if (t2 < lo2) t2 = lo2;
      else if (t2 > hi2) t2 = hi2;
    }
    if (d3 < lo3) d3 = lo3;
    else if (d3 > hi3) d3 = hi3;
    k += 1;
    j += 3;
    path[j] = t1;
    path[j + 1] = t2;
    path[j + 2] = d3;
  }
}

// plan()'s options, checked (each error names its argument), and the loop's settings made from them
function prepare(options) {
  plainObject(options, "options");
  unknownKeys(options, PLAN_KEYS, "", "plan()");
  const get = (key) => (options[key] === undefined ? DEFAULTS[key] : options[key]);
  if (options.start === undefined) throw new PlannerInputError("start", "start is missing: give [theta1, theta2, d3]");
  if (options.goal === undefined) throw new PlannerInputError("goal", "goal is missing: give [theta1, theta2, d3]");
  const start = vector3(options.start, "start");
  const goal = vector3(options.goal, "goal");
  const arm = checkArm(options.arm);
  const obstacles = checkObstacles(options.obstacles);
  const m = obstacles.length / 3;
  const [zeta2, zeta3] = gains(get("zeta"), "zeta");
  const [eta2, eta3] = gains(get("eta"), "eta");
  const rho0 = checkRho0(get("rho0"), m);
  const alpha = real(get("alpha"), "alpha", { low: 0, lowInclusive: false });
  let eps = get("eps");
  if (eps === null) {
    eps = 2.0 * alpha;
  } else {
    real(eps, "eps", { low: 0, lowInclusive: false });
    if (eps < alpha) {
      throw new PlannerInputError("eps", `eps = ${eps} is smaller than alpha = ${alpha}: with normalised steps of `
        + "length alpha the loop could step over the goal forever; use eps >= alpha (default 2 * alpha)");
    }
  }
  const maxIters = integer(get("maxIters"), "maxIters", 1, MAX_ITERS);
  const controlPoints = choice(get("controlPoints"), "controlPoints", CONTROL_POINTS);
  const repulsion = choice(get("repulsion"), "repulsion", REPULSIONS);
  const switchValue = get("switchDistance");
  const switchDistance = switchValue === null ? INF : real(switchValue, "switchDistance", { low: 0, lowInclusive: false });
  const etaBody = real(get("etaBody"), "etaBody", { low: 0 });
  const goalPower = real(get("goalPower"), "goalPower", { low: 1, lowInclusive: false });
  const window = integer(get("stuckWindow"), "stuckWindow", 2, MAX_ITERS);
  const stuckProgress = real(get("stuckProgress"), "stuckProgress", { low: 0, high: 1 });
  const contact = real(get("contact"), "contact", { low: 0 });

  checkLimits(arm, start, "start");
  checkLimits(arm, goal, "goal");
  checkCollision(arm, start, "start", obstacles, contact);
  checkCollision(arm, goal, "goal", obstacles, contact);
  const influence = goalInfluence(arm, goal, obstacles, rho0, controlPoints, repulsion);

  // the neighbour list's refresh period and margin, as _descent.kernel_inputs computes them
  const speedBound = Math.sqrt((arm.a1 + arm.a2) ** 2 + arm.a2 ** 2 + 1.0);
  let rhoMin = 1.0;
  if (m) rhoMin = Math.min(...rho0);
  const refresh = Math.max(1, Math.trunc(Math.min((0.5 * rhoMin) / (alpha * speedBound), maxIters)));
  const margin = refresh * alpha * speedBound;
  const at = body_points(goal[0], goal[1], goal[2], arm.a1, arm.a2, arm.d1, BODY);

  const [lo1, hi1, lo2, hi2, lo3, hi3] = arm.limits;
  const settings = {
    a1: arm.a1, a2: arm.a2, d1: arm.d1, lo1, hi1, lo2, hi2, lo3, hi3,
    zeta2, zeta3, eta2, eta3, etaBody, switchDistance, goalPower,
    links: controlPoints === "links", goalAware: repulsion === "goal-aware",
    alpha, eps, maxIters, window, minProgress: stuckProgress * window * alpha, refresh, margin,
    g1: goal[0], g2: goal[1], g3: goal[2], gx2: at[6], gy2: at[7], gz2: at[8], gx3: at[12], gy3: at[13], gz3: at[14],
  };
  return { start, settings, obstacles, rho0, influence };
}

// what a plan's numbers depend on besides its obstacles: replan() resumes only when all are the same
const SETTING_NAMES = [
  "a1", "a2", "d1", "lo1", "hi1", "lo2", "hi2", "lo3", "hi3", "zeta2", "zeta3", "eta2", "eta3", "etaBody",
  "switchDistance", "goalPower", "links", "goalAware", "alpha", "eps", "maxIters", "window", "minProgress",
  "refresh", "margin", "g1", "g2", "g3", "gx2", "gy2", "gz2", "gx3", "gy3", "gz3",
];

// a plan's loop state, kept for replan(): its inputs, its stop code, and the loop's state at its refresh rows
const SAVED = new WeakMap();

/**
 * Run the loop of a prepared plan: from its start, or (``from``) from a refresh row of an earlier plan
 * whose path is the same up to that row: ``{row, previous}``, previous a SAVED entry.
 */
function run(prepared, from) {
  const { start, settings, obstacles, rho0, influence } = prepared;
  const { maxIters, refresh, window } = settings;
  const m = rho0.length;
  const width = 3 * (maxIters + 1);
  if (pathBuffer.length < width) pathBuffer = new Float64Array(width);
  if (activeBuffer.length < m) activeBuffer = new Int32Array(m);
  const checkpoints = Math.floor(maxIters / refresh) + 1;
  if (goalsBuffer.length < checkpoints) {
    goalsBuffer = new Int32Array(checkpoints);
    progressBuffer = new Int32Array(checkpoints);
  }
  const path = pathBuffer;
  let k0 = 0;
  let goalAt0 = 0;
  let progressAt0 = window;
  if (from) {
    const { row, previous } = from;
    path.set(previous.path.subarray(0, 3 * (row + 1)));
    const i = row / refresh;
    goalsBuffer.set(previous.goals.subarray(0, i + 1));
    progressBuffer.set(previous.progress.subarray(0, i + 1));
    k0 = row;
    goalAt0 = previous.goals[i];
    progressAt0 = previous.progress[i];
  } else {
    path[0] = start[0];
    path[1] = start[1];
    path[2] = start[2];
  }
  // an object literal of the loop's own shape (one made by spreading settings slows the loop by a quarter in V8)
  const q = settings;
  const packed = descend(path, {
    a1: q.a1, a2: q.a2, d1: q.d1, lo1: q.lo1, hi1: q.hi1, lo2: q.lo2, hi2: q.hi2, lo3: q.lo3, hi3: q.hi3,
    zeta2: q.zeta2, zeta3: q.zeta3, eta2: q.eta2, eta3: q.eta3, etaBody: q.etaBody, switchDistance: q.switchDistance,
    goalPower: q.goalPower, links: q.links, goalAware: q.goalAware, alpha: q.alpha, eps: q.eps, maxIters: q.maxIters,
    window: q.window, minProgress: q.minProgress, refresh: q.refresh, margin: q.margin,
    g1: q.g1, g2: q.g2, g3: q.g3, gx2: q.gx2, gy2: q.gy2, gz2: q.gz2, gx3: q.gx3, gy3: q.gy3, gz3: q.gz3,
    obstacles, rho0, active: activeBuffer, goals: goalsBuffer, progress: progressBuffer, k0, goalAt0, progressAt0,
  });
  const k = Math.floor(packed / 4);
  return finish(prepared, k, packed % 4, path.slice(0, 3 * (k + 1)), goalsBuffer.slice(0, Math.floor(k / refresh) + 1),
    progressBuffer.slice(0, Math.floor(k / refresh) + 1));
}

function finish(prepared, k, code, path, goals, progress) {
  const { influence } = prepared;
  let status;
  if (code === CONVERGED) status = "converged";
  else if (code === MAX_ITERATIONS) status = "max_iterations";
  else status = influence.length ? "goal_in_influence" : "local_minimum";
  const result = { status, iterations: k, path, goalInInfluence: influence };
  SAVED.set(result, { ...prepared, k, code, path, goals, progress });
  return result;
}

/**
 * Plan a path from start to goal by normalised gradient descent on the potential (Python's plan()).
 *
 * @param {object} options
 * @param {number[]} options.start - (theta1, theta2, d3), within the joint limits, out of collision.
 * @param {number[]} options.goal - likewise.
 * @param {number[][]} [options.obstacles=[]] - point obstacles [x, y, z].
 * @param {number|number[]} [options.zeta=[3, 2.5]] - attractive gains of O2 and O3 (or of O1, O2, O3).
 * @param {number|number[]} [options.eta=[0.5, 0.5]] - repulsive gains of O2 and O3 (or of O1, O2, O3).
 * @param {number|number[]} [options.rho0=0.2] - radius of influence, one or one per obstacle.
 * @param {number} [options.alpha=1e-4] - step length in joint space.
 * @param {number|null} [options.eps=null] - stop within eps of the goal; null: 2 * alpha; >= alpha.
 * @param {number} [options.maxIters=200000] - most steps taken.
 * @param {"origins"|"links"} [options.controlPoints="origins"] - "links" adds a floating control point on
 *   each of the body's four segments, SEGMENTS of kinematics.mjs (column, link1, link2, quill).
 * @param {"classic"|"goal-aware"} [options.repulsion="classic"] - goal-aware: Ge and Cui's repulsion on O2, O3.
 * @param {number|null} [options.switchDistance=null] - Spong's conic well beyond this distance.
 * @param {number} [options.etaBody=0.5] - repulsive gain of the floating control points.
 * @param {number} [options.goalPower=2] - the goal-aware factor's power (> 1).
 * @param {number} [options.stuckWindow=200] - steps over which net progress is measured.
 * @param {number} [options.stuckProgress=0.1] - stuck below this fraction of the distance walked.
 * @param {number} [options.contact=1e-3] - distance at which an obstacle touches the body.
 * @param {object} [options.arm] - {a1, a2, d1, theta1Limits, theta2Limits, d3Limits}; default ARM.
 * @returns {{status: string, iterations: number, path: Float64Array, goalInInfluence: string[]}}
 *   path holds 3 * (iterations + 1) numbers, row k = (theta1, theta2, d3) after k steps.
 * @throws {PlannerInputError} a bad argument (JointLimitError, CollisionError for start and goal); the
 *   message and `argument` name it.
 */
export function plan(options) {
  return run(prepare(options), null);
}

/**
 * The first refresh row of a previous plan from which its loop would take other steps with the new
 * obstacles, or -1 when it takes the same steps to its end (same stop).
 *
 * The loop adds obstacle b's push only while b is on its neighbour list, which each refresh row
 * rebuilds from the test nearBody (with the row's body and b's reach, rho0[b] + margin). Up to the
 * first refresh row at which an obstacle that changed is on the list, with its old place or its new
 * one, neither loop adds anything of it, and the others are the same: both loops add the same numbers
 * in the same order, so their rows, and their tests of goal, progress and iterations, are the same.
 */
function divergence(previous, next) {
  const a = previous.settings;
  const b = next.settings;
  for (const name of SETTING_NAMES) if (!Object.is(a[name], b[name])) return 0;
  const m = next.rho0.length;
  if (previous.rho0.length !== m) return 0;
  const changed = [];
  for (let i = 0; i < m; i++) {
    if (!Object.is(previous.rho0[i], next.rho0[i]) || !Object.is(previous.obstacles[3 * i], next.obstacles[3 * i])
      || !Object.is(previous.obstacles[3 * i + 1], next.obstacles[3 * i + 1])
      || !Object.is(previous.obstacles[3 * i + 2], next.obstacles[3 * i + 2])) changed.push(i);
  }
  if (!changed.length) return -1;
  const { a1, a2, d1, links, refresh, margin } = b;
  const path = previous.path;
  for (let row = 0; row <= previous.k; row += refresh) {
    const body = body_points_scalar(path[3 * row], path[3 * row + 1], path[3 * row + 2], a1, a2, d1, POINTS);
    for (const i of changed) {
      for (const [points, rho0] of [[previous.obstacles, previous.rho0], [next.obstacles, next.rho0]]) {
        if (nearBody(links, body, points[3 * i], points[3 * i + 1], points[3 * i + 2], rho0[i] + margin)) return row;
      }
    }
  }
  return -1;
}

/**
 * plan(options), bitwise, from an earlier plan's loop where it can: when only obstacles moved (a drag),
 * the steps up to the first refresh row at which a moved obstacle, at its old place or its new one, is
 * on the loop's neighbour list are the earlier plan's (see divergence), and the loop resumes there with
 * the state it had (its row, where its goal and progress tests were due). Anything else that differs
 * (start, goal, gains, settings, the number of obstacles) plans afresh.
 *
 * @param {object|null} previous - a result of plan() or replan() (its path unmodified), or null.
 * @param {object} options - as plan()'s.
 * @returns the same as plan(options) (tests/js/planner.test.mjs holds the two equal), plus, under
 *   ``resumedAt``, the row the loop resumed at (0: a plan afresh; the last row: the same steps as
 *   previous, whose path it then shares).
 */
export function replan(previous, options) {
  const next = prepare(options);
  const saved = previous ? SAVED.get(previous) : undefined;
  const row = saved ? divergence(saved, next) : 0;
  let result;
  if (row < 0) result = finish(next, saved.k, saved.code, saved.path, saved.goals, saved.progress);
  else result = run(next, row ? { row, previous: saved } : null);
  result.resumedAt = row < 0 ? saved.k : row;
  return result;
}

function checkPath(path, name = "path") {
  if (!isArrayLike(path) || path.length < 3 || path.length % 3 !== 0) {
    throw new PlannerInputError(name, `${name} must be a flat array of 3 * (K + 1) numbers (theta1, theta2, d3 per `
      + `row), got ${describe(path)}`);
  }
  for (let i = 0; i < path.length; i++) {
    if (typeof path[i] !== "number" || !Number.isFinite(path[i])) {
      throw new PlannerInputError(name, `${name}[${i}] must be a finite number, got ${describe(path[i])}`);
    }
  }
  return path;
}

// the body's distance to each obstacle at one path row, into out (m numbers)
function rowDistances(path, r, points, m, a1, a2, d1, out) {
  const body = body_points(path[r], path[r + 1], path[r + 2], a1, a2, d1, BODY);
  for (let b = 0; b < m; b++) {
    const px = points[3 * b];
    const py = points[3 * b + 1];
    const pz = points[3 * b + 2];
    let best = INF;
    for (let j = 0; j < 4; j++) {
      const d = segmentDistance(body, j, px, py, pz);
      if (d < best) best = d;
    }
    out[b] = best;
  }
  return out;
}

let reachBuffer = new Float64Array(0);
const COARSE = 64; // the first pass measures every 64th row, then every 16th, 4th and every row where needed
const REFINE = [16, 4, 1];

/**
 * For each obstacle, the first path row where the body is nearest to it, and that distance
 * (Python's plan.nearest_rows(("body",))["body"]), found without measuring every row.
 *
 * From row r to row r + 1 no point of the arm moves further than
 * (a1 + a2)|d theta1| + a2 |d theta2| + |d d3| (chords are shorter than arcs), and the distance from
 * an obstacle to a segment changes no more than its ends move; so between two measured rows with
 * distances di and dj, D the sum of those bounds over the steps between, no row is nearer than
 * (di + dj - D) / 2. A first pass measures every 64th row and the last, then, for each obstacle on its
 * own, every 16th, 4th and every row, each only in the stretches whose bound is below that obstacle's
 * best distance found (with a margin of 1e-9 for the sums' rounding). The result is that of measuring
 * every row (tests/js/planner.test.mjs).
 *
 * @param {Float64Array|number[]} path - flat, 3 * (K + 1) numbers, as plan() returns it.
 * @param {number[][]} obstacles - point obstacles [x, y, z].
 * @param {object} [arm] - as in plan(); default ARM.
 * @returns {{rows: Int32Array, distances: Float64Array, measured: number}} per obstacle; measured
 *   counts the body's placements computed (a row of the first pass once, a later row once per obstacle).
 */
export function nearestRows(path, obstacles, arm) {
  checkPath(path);
  const points = checkObstacles(obstacles);
  const { a1, a2, d1 } = checkArm(arm);
  const m = points.length / 3;
  const count = path.length / 3;
  const last = count - 1;
  const nearest = new Int32Array(m);
  const distances = new Float64Array(m).fill(INF);
  if (!m) return { rows: nearest, distances, measured: 0 };
  // reach[r]: the running sum of the per-step bound, so a stretch's bound is a difference of two (in a
  // buffer kept between calls: a drag asks for one per move, and fresh ones would keep the collector busy)
  if (reachBuffer.length < count) reachBuffer = new Float64Array(Math.max(count, 2 * reachBuffer.length));
  const reach = reachBuffer;
  fillReach(path, count, a1 + a2, a2, reach);
  // the first pass: every 64th row and the last, all obstacles at each (one body per row)
  const coarse = [];
  for (let r = 0; r < last; r += COARSE) coarse.push(r);
  coarse.push(last);
  const row = new Float64Array(m);
  const coarseValues = [];
  for (const r of coarse) {
    rowDistances(path, 3 * r, points, m, a1, a2, d1, row);
    for (let b = 0; b < m; b++) coarseValues.push(row[b]);
  }
  let measured = coarse.length;
  // then each obstacle on its own: its stretches that may hold a row nearer than its best
  for (let b = 0; b < m; b++) {
    const values = coarse.map((_, i) => coarseValues[m * i + b]);
    measured += refineObstacle(path, reach, coarse, values, points[3 * b], points[3 * b + 1], points[3 * b + 2],
      a1, a2, d1, b, nearest, distances);
  }
  return { rows: nearest, distances, measured };
}

// nearestRows's loops, each its own function: V8 then compiles each once, as a whole function, where
// loops nested in one long function were compiled on stack replacement and thrown away each time the
// inner loop was left (a drag's trace: 33 deoptimizations of nearestRows, 24 "exit from OSR'd inner loop")

/** reach[r]: the sum of the per-step bounds of the body's motion over rows 1..r (reach[0] = 0). */
function fillReach(path, count, r1, a2, reach) {
  reach[0] = 0.0;
  for (let r = 1; r < count; r++) {
    const i = 3 * r;
    reach[r] = reach[r - 1] + r1 * Math.abs(path[i] - path[i - 3]) + a2 * Math.abs(path[i + 1] - path[i - 2])
      + Math.abs(path[i + 2] - path[i - 1]);
  }
}

/**
 * Obstacle b's nearest row: its coarse rows (``values`` their distances) refined, at each stride of REFINE,
 * in the stretches that may hold a row nearer than its best; writes nearest[b] and distances[b] and returns
 * the rows measured.
 */
function refineObstacle(path, reach, coarse, coarseValues, px, py, pz, a1, a2, d1, b, nearest, distances) {
  let rows = coarse;
  let values = coarseValues;
  let measured = 0;
  for (const stride of REFINE) {
    let best = INF;
    for (let i = 0; i < values.length; i++) if (values[i] < best) best = values[i];
    const oldRows = rows;
    const oldValues = values;
    rows = [];
    values = [];
    for (let i = 0; i < oldRows.length; i++) {
      rows.push(oldRows[i]);
      values.push(oldValues[i]);
      if (i === oldRows.length - 1 || oldRows[i + 1] - oldRows[i] <= 1) continue;
      const moved = (reach[oldRows[i + 1]] - reach[oldRows[i]]) * (1.0 + 1e-9);
      const floor = (oldValues[i] + oldValues[i + 1] - moved) / 2.0;
      if (!(floor < best + 1e-9 * (1.0 + best))) continue;
      measured += measureStretch(path, oldRows[i] + stride, oldRows[i + 1], stride, px, py, pz, a1, a2, d1, rows, values);
    }
  }
  // rows is increasing: the first row of the least distance, as a full scan finds
  for (let i = 0; i < rows.length; i++) {
    if (values[i] < distances[b]) {
      distances[b] = values[i];
      nearest[b] = rows[i];
    }
  }
  return measured;
}

/** The body's distance from (px, py, pz) at rows from, from + stride, ... (< to), appended to rows and values. */
function measureStretch(path, from, to, stride, px, py, pz, a1, a2, d1, rows, values) {
  let n = 0;
  for (let r = from; r < to; r += stride) {
    const body = body_points(path[3 * r], path[3 * r + 1], path[3 * r + 2], a1, a2, d1, BODY);
    let d = INF;
    for (let s = 0; s < 4; s++) {
      const e = segmentDistance(body, s, px, py, pz);
      if (e < d) d = e;
    }
    rows.push(r);
    values.push(d);
    n += 1;
  }
  return n;
}

/**
 * The body's minimum clearance along a path, per obstacle (Python's plan.clearance["body"]).
 *
 * @param {Float64Array|number[]} path - flat, 3 * (K + 1) numbers, as plan() returns it.
 * @param {number[][]} obstacles - point obstacles [x, y, z].
 * @param {object} [arm] - as in plan(); default ARM.
 * @returns {Float64Array} for each obstacle, the least distance from it to the body's four segments
 *   (column, link 1, link 2, quill) over every row of the path (found as nearestRows finds it: the
 *   same numbers as measuring every row, in a few hundred rows' work).
 */
export function clearance(path, obstacles, arm) {
  return nearestRows(path, obstacles, arm).distances;
}

/**
 * The body's distance to each obstacle at every row of a path (for a curve of a decimated path).
 *
 * @param {Float64Array|number[]} path - flat, 3 * (K + 1) numbers.
 * @param {number[][]} obstacles - point obstacles [x, y, z].
 * @param {object} [arm] - as in plan(); default ARM.
 * @returns {Float64Array} flat, (K + 1) * M numbers: row r's distance to obstacle b at r * M + b.
 */
export function distances(path, obstacles, arm) {
  checkPath(path);
  const points = checkObstacles(obstacles);
  const { a1, a2, d1 } = checkArm(arm);
  const m = points.length / 3;
  const count = path.length / 3;
  const out = new Float64Array(count * m);
  const row = new Float64Array(m);
  for (let r = 0; r < count; r++) {
    rowDistances(path, 3 * r, points, m, a1, a2, d1, row);
    out.set(row, r * m);
  }
  return out;
}

/**
 * At most n rows of a path, evenly spaced, the first and the last always kept (for drawing).
 *
 * @param {Float64Array|number[]} path - flat, 3 * (K + 1) numbers.
 * @param {number} n - how many rows to keep, an integer >= 2.
 * @returns {Float64Array} flat, 3 * min(n, K + 1) numbers: row i is the path's row round(i K / (n - 1)).
 */
export function decimate(path, n) {
  checkPath(path);
  integer(n, "n", 2, Number.MAX_SAFE_INTEGER);
  const rows = path.length / 3;
  if (rows <= n) return Float64Array.from(path);
  const out = new Float64Array(3 * n);
  const last = rows - 1;
  for (let i = 0; i < n; i++) {
    const r = Math.round((i * last) / (n - 1));
    out[3 * i] = path[3 * r];
    out[3 * i + 1] = path[3 * r + 1];
    out[3 * i + 2] = path[3 * r + 2];
  }
  return out;
}
