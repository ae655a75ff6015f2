// Node side of tests/test_js_planner.py: JSON in on stdin, JSON out on stdout.
//
// In:  {"scenarios": [plan() options, ...],
//       "kinematics": {"q": [[theta1, theta2, d3], ...], "s": [...], "trig": [[c1, s1, c12, s12], ...],
//                      "forces": [[6 numbers], ...], "offsets": [[dx, dy, dz, ex, ey, ez, eta, rho0, n], ...]}}
// Out: {"plans": [{status, iterations, path (base64 of the Float64Array), clearance, ms}],
//       "kinematics": {name: [[...], ...]}, "defaults": DEFAULTS, "arm": ARM}
import * as kin from "../../scara_course/views/static/kinematics.mjs";
import { ARM, DEFAULTS, clearance, plan } from "../../scara_course/views/static/planner.mjs";

const chunks = [];
for await (const chunk of process.stdin) chunks.push(chunk);
const input = JSON.parse(Buffer.concat(chunks).toString("utf8"));

const plans = input.scenarios.map((options) => {
  const began = performance.now();
  const result = plan(options);
  const ms = performance.now() - began;
  const bytes = Buffer.from(result.path.buffer, result.path.byteOffset, result.path.byteLength);
  return {
    status: result.status,
    iterations: result.iterations,
    path: bytes.toString("base64"),
    clearance: options.obstacles && options.obstacles.length
      ? Array.from(clearance(result.path, options.obstacles, options.arm)) : [],
    goalInInfluence: result.goalInInfluence,
    ms,
  };
});

const { q, s, trig, forces, offsets } = input.kinematics;
const values = {};
const record = (name, row) => (values[name] ??= []).push(Array.from(row));
const a = [ARM.a1, ARM.a2, ARM.d1];
for (let i = 0; i < q.length; i++) {
  const [t1, t2, d3] = q[i];
  const [c1, s1, c12, s12] = trig[i];
  const f = forces[i];
  record("origins", kin.origins(t1, t2, d3, ...a, new Float64Array(12)));
  for (const j of [0, 1, 2, 3]) record(`jacobian_${j}`, kin[`jacobian_${j}`](t1, t2, d3, ...a, new Float64Array(9)));
  record("body_points", kin.body_points(t1, t2, d3, ...a, new Float64Array(15)));
  for (const link of kin.SEGMENTS) {
    record(`link_point_jacobian_${link}`, kin[`link_point_jacobian_${link}`](t1, t2, d3, s[i], ...a, new Float64Array(9)));
  }
  record("body_points_scalar", kin.body_points_scalar(t1, t2, d3, ...a, new Float64Array(12)));
  record("origins_trig_scalar", kin.origins_trig_scalar(t1, t2, d3, ...a, new Float64Array(10)));
  record("body_trig_scalar", kin.body_trig_scalar(t1, t2, d3, ...a, new Float64Array(16)));
  record("origins_torque_trig_scalar", kin.origins_torque_trig_scalar(c1, s1, c12, s12, ...a, ...f, new Float64Array(3)));
  for (const link of ["link1", "link2", "quill"]) {
    record(`link_torque_${link}_trig_scalar`,
      kin[`link_torque_${link}_trig_scalar`](c1, s1, c12, s12, s[i], ...a, ...f.slice(0, 3), new Float64Array(3)));
  }
  record("goal_aware_force_scalar", kin.goal_aware_force_scalar(...offsets[i], new Float64Array(3)));
}

process.stdout.write(JSON.stringify({ plans, kinematics: values, defaults: DEFAULTS, arm: ARM }));
