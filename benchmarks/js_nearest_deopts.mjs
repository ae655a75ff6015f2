// V8's deoptimizations of planner.mjs's clearance code during a drag's worth of calls: nearestRows on the
// plans of b2 moved 40 times, as a drag moves it, run in a child Node under --trace-deopt, its bailouts
// counted per function, beside the calls' total time. Give another planner.mjs (e.g. main's, copied
// beside its kinematics.mjs) to compare:
//   node benchmarks/js_nearest_deopts.mjs [path/to/planner.mjs]
import { spawnSync } from "node:child_process";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = fileURLToPath(import.meta.url);
const target = process.argv[2]
  ? pathToFileURL(process.argv[2]).href
  : new URL("../scara_course/views/static/planner.mjs", import.meta.url).href;

if (process.argv[3] === "--child") {
  const { plan, nearestRows } = await import(target);
  const obstacles = [[0.35, -0.3, 0.12], [0.2, 0.35, 0.1], [-0.3, 0.1, 0.15]];
  const base = { start: [0.2, -1.2, 0.05], goal: [1.6, 0.6, 0.12], obstacles };
  let ms = 0;
  for (let k = 0; k < 40; k++) {
    const moved = obstacles.map((p, b) => (b === 1 ? [p[0] - 0.002 * k, p[1] + 0.001 * k, p[2]] : p));
    const result = plan({ ...base, obstacles: moved, maxIters: 40000 });
    const t0 = performance.now();
    nearestRows(result.path, moved);
    ms += performance.now() - t0;
  }
  console.log(`RESULT ${ms}`);
} else {
  const child = spawnSync(process.execPath, ["--trace-deopt", here, fileURLToPath(target), "--child"], {
    encoding: "utf8", maxBuffer: 1 << 28,
  });
  if (child.status !== 0) throw new Error(child.stderr);
  const out = child.stdout;
  const counts = {};
  for (const m of out.matchAll(/bailout[^\n]*?<JSFunction (\w+)/g)) counts[m[1]] = (counts[m[1]] || 0) + 1;
  const ms = Number(/RESULT ([\d.]+)/.exec(out)[1]);
  console.log(`${fileURLToPath(target)}: 40 nearestRows calls ${ms.toFixed(1)} ms (under --trace-deopt); deoptimizations:`,
    JSON.stringify(counts));
}
