// Build the front-end bundles into scara_course/views/static/ (committed, so that pip needs no Node).
//   node build.mjs          write them
//   node build.mjs --check  build in memory and fail, naming the files, when a committed one differs
import { build } from "esbuild";
import { existsSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join, relative } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, "..", "scara_course", "views", "static");

// One bundle, so that the view ships once: a classic script (a page opened from file:// may not load
// module scripts, their origin is null) defining the global `scaraCourse` = {explorer, replay}; the
// widgets' modules are its text plus `export default scaraCourse.<name>` (scara_course/views/_front_end.py).
export const BUNDLES = [
  { entry: "src/bundle.js", file: "scara-course.js", format: "iife", globalName: "scaraCourse" },
];

const common = { bundle: true, minify: true, legalComments: "eof", target: "es2020", write: false, logLevel: "warning",
  absWorkingDir: here };  // (esbuild escapes non-ASCII by default: a page without a charset still reads it)

// The planning worker (src/worker_entry.js) is a bundle of its own, carried in the main one as the text of
// the module "plan-worker-source" (src/planners.js starts it from a Blob URL: nothing is fetched).
const worker = await build({ ...common, entryPoints: ["src/worker_entry.js"], format: "iife", legalComments: "none" });
const workerSource = {
  name: "plan-worker-source",
  setup(b) {
    b.onResolve({ filter: /^plan-worker-source$/ }, () => ({ path: "plan-worker-source", namespace: "plan-worker" }));
    b.onLoad({ filter: /.*/, namespace: "plan-worker" }, () => ({ contents: worker.outputFiles[0].text, loader: "text" }));
  },
};

const check = process.argv.includes("--check");
let stale = [];
for (const { entry, file, format, globalName } of BUNDLES) {
  if (!existsSync(join(here, entry))) continue;
  const result = await build({ ...common, entryPoints: [entry], format, globalName, plugins: [workerSource] });
  const text = result.outputFiles[0].text;
  const target = join(out, file);
  if (check) {
    if (!existsSync(target) || readFileSync(target, "utf8") !== text) stale.push(relative(join(here, ".."), target));
  } else {
    writeFileSync(target, text);
    console.log(`${relative(join(here, ".."), target)}  ${(text.length / 1024).toFixed(0)} KiB`);
  }
}
if (stale.length) {
  console.error(`out of date with js/src (run: cd js && npm ci && npm run build): ${stale.join(", ")}`);
  process.exit(1);
}
