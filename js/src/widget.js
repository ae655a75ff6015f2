// anywidget entry of the live explorer (scara_course/views/live.py). During a drag the browser plans
// each move with planner.mjs (the same algorithm as the kernel's, held equal by tests/test_js_planner.py)
// and draws it in the next frame; when the hand lets go (a release, or keys and controls resting for
// CONFIRM_AFTER_MS) the kernel plans the scene and its numbers replace the browser's: the plan
// LiveExplorer.plan holds, with the random-walk escape only the kernel has. The status line says
// which planner drew the frame.
import { bodyOf } from "./browser_plan.js";
import { startPlanner } from "./planners.js";
import { Coalescer, InputLog, createExplorer } from "./view.js";

/** Keys and controls: the kernel plans once no change has come for this long (ms). */
export const CONFIRM_AFTER_MS = 300;

function floats(view) {
  // a Bytes trait arrives as a DataView over float64 little-endian numbers
  if (!view || !view.byteLength) return new Float64Array(0);
  return new Float64Array(view.buffer.slice(view.byteOffset, view.byteOffset + view.byteLength));
}

export default {
  render({ model, el }) {
    const setup = model.get("setup");
    const log = new InputLog();
    let latest = null;
    let confirmTimer = null;
    // (a worker's plan that comes after the kernel's plan of a later change is not drawn)
    const planner = startPlanner(setup, (numbers) => {
      if (!(explorer.last && explorer.last.request > numbers.request)) explorer.show(numbers);
    });
    const kernel = new Coalescer((id, scene) => {
      model.set("scene", { ...scene, request: id });
      model.save_changes();
    });
    const confirm = () => {
      confirmTimer = null;
      kernel.submit(log.last, latest);
    };
    const explorer = createExplorer(el, {
      setup, scene: model.get("scene"), beforeFrame: planner.beforeFrame, confirms: true,
      onChange: (scene, timeStamp, kind, times) => {
        clearTimeout(confirmTimer);
        confirmTimer = null;
        const id = log.add(timeStamp, kind, times);
        latest = scene;
        if (kind === "release") {
          kernel.submit(id, scene); // the last move's plan is drawn already: the kernel's confirms it
          return;
        }
        planner.request(id, scene);
        explorer.requestRender();
        if (kind !== "drag") confirmTimer = setTimeout(confirm, CONFIRM_AFTER_MS);
      },
    });
    explorer.inputs = log.inputs;
    Object.defineProperty(explorer, "planner", { get: () => planner.kind });  // "worker" or "main thread"
    const onResult = () => {
      const result = model.get("result");
      kernel.answered(result.request);
      if (result.request < log.last) return; // the hand has moved since: a newer plan is drawn
      const path = floats(model.get("path"));
      explorer.show({ ...result, path, body: bodyOf(path, setup.arm), curve: floats(model.get("curve")), source: "kernel" });
    };
    // a change of the scene made in Python (explorer.obstacles = ...) moves the obstacles and controls
    const onScene = () => {
      if (kernel.idle && confirmTimer === null && !planner.busy && !explorer.dragging) {
        explorer.setScene(model.get("scene"));
      }
    };
    model.on("change:result", onResult);
    model.on("change:scene", onScene);
    if (model.get("result") && model.get("result").status) onResult();
    // the first plans of a page run while V8 compiles the loop: plan before the first drag (not drawn: the
    // kernel's plan is), which the first drag resumes from
    planner.warm(model.get("scene"), {
      show: false, busy: () => explorer.dragging, each: explorer.drawScene,
    });
    return () => {
      planner.dispose();
      clearTimeout(confirmTimer);
      model.off("change:result", onResult);
      model.off("change:scene", onScene);
      explorer.dispose();
    };
  },
};
