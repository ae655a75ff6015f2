// What a drag's update costs planner.mjs in Node: a plan afresh against replan() from the move before,
// and nearestRows() (the exact body clearance), for drags of each of the report's obstacles.
//
//   node benchmarks/js_drag_work.mjs [--moves 30] [--rounds 5] [other/planner.mjs]
//
// Each drag moves one obstacle of the report's scenario (origins, eps = 2 alpha: 34,793 steps) by
// (-4, +1.4) mm a move, as the latency benchmark's mouse moves b2 (2 px left, 0.7 px down), and plans
// each move both ways in turn, checking that the two paths are the same, bitwise. Times are CPU
// milliseconds of this process (process.cpuUsage: other processes on a shared machine do not inflate
// them), medians over the moves of all rounds. Given another planner.mjs (e.g. main's, copied next to
// its kinematics.mjs), its nearestRows() is timed beside this one's on the same paths, in turn.
import { nearestRows, plan, replan } from "../scara_course/views/static/planner.mjs";

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i < 0 ? fallback : Number(args.splice(i, 2)[1]);
};
const moves = option("--moves", 30);
const rounds = option("--rounds", 5);
const other = args[0] ? await import(new URL(args[0], `file://${process.cwd()}/`).href) : null;

const START = [0, 0.0873, 0.01];
const GOAL = [Math.PI / 2, (2 * Math.PI) / 3, 0.3];
const OBSTACLES = [[0.898, 0.397, 0.248], [0.58, 0.8, 0.2], [-0.58, 0.4, 0.0]];

const cpu = (f) => {
  const t = process.cpuUsage();
  const out = f();
  const d = process.cpuUsage(t);
  return [out, (d.user + d.system) / 1000];
};
const median = (v) => {
  const s = [...v].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

for (let i = 0; i < 3; i++) replan(plan({ start: START, goal: GOAL, obstacles: OBSTACLES }), { start: START, goal: GOAL, obstacles: OBSTACLES });
console.log(`| dragged | moves | steps | resumed at (median row) | plan afresh, ms | replan, ms | ratio | nearestRows, ms${other ? " | other's nearestRows, ms | ratio" : ""} |`);
console.log(`|---|---:|---:|---:|---:|---:|---:|---:${other ? "|---:|---:" : ""}|`);
for (const dragged of [0, 1, 2]) {
  const fresh = [], resumed = [], rows = [], steps = [], nearest = [], nearestOther = [];
  for (let round = 0; round < rounds; round++) {
    let previous = plan({ start: START, goal: GOAL, obstacles: OBSTACLES });
    for (let move = 1; move <= moves; move++) {
      const obstacles = OBSTACLES.map((p) => p.slice());
      obstacles[dragged][0] -= 0.004 * move;
      obstacles[dragged][1] += 0.0014 * move;
      const options = { start: START, goal: GOAL, obstacles };
      const [a, ta] = cpu(() => plan(options));
      const [b, tb] = cpu(() => replan(previous, options));
      if (a.iterations !== b.iterations || a.path.some((v, i) => !Object.is(v, b.path[i]))) {
        throw new Error(`replan() differs from plan() at move ${move} of b${dragged + 1}`);
      }
      fresh.push(ta);
      resumed.push(tb);
      rows.push(b.resumedAt);
      steps.push(a.iterations);
      const [n1, t1] = cpu(() => nearestRows(b.path, obstacles));
      nearest.push(t1);
      if (other) {
        const [n2, t2] = cpu(() => other.nearestRows(b.path, obstacles));
        if (n1.rows.some((r, i) => r !== n2.rows[i]) || n1.distances.some((d, i) => !Object.is(d, n2.distances[i]))) {
          throw new Error(`the two nearestRows() differ at move ${move} of b${dragged + 1}`);
        }
        nearestOther.push(t2);
      }
      previous = b;
    }
  }
  const f = median(fresh), r = median(resumed), n = median(nearest);
  let line = `| b${dragged + 1} | ${moves} x ${rounds} | ${median(steps)} | ${median(rows)} | ${f.toFixed(2)} | ${r.toFixed(2)}`
    + ` | ${(r / f).toFixed(2)} | ${n.toFixed(2)}`;
  if (other) line += ` | ${median(nearestOther).toFixed(2)} | ${(n / median(nearestOther)).toFixed(2)}`;
  console.log(`${line} |`);
}
