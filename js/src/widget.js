// anywidget entry of the live explorer (scara_course/views/live.py). During a drag the browser plans
// each move with planner.mjs (the same algorithm as the kernel's, held equal by tests/test_js_planner.py)
// and draws it in the next frame; when the hand lets go (a release, or keys and controls resting for
// CONFIRM_AFTER_MS) the kernel plans the scene and its numbers replace the browser's: the plan
// LiveExplorer.plan holds, with the random-walk escape only the kernel has. The status line says
// which planner drew the frame.
import { FramePlanner, bodyOf, planInBrowser, warmUp } from "./browser_plan.js";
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
    const planner = new FramePlanner(setup, (numbers) => explorer.show(numbers));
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
    const onResult = () => {
      const result = model.get("result");
      kernel.answered(result.request);
      if (result.request < log.last) return; // the hand has moved since: a newer plan is drawn
      const path = floats(model.get("path"));
      explorer.show({ ...result, path, body: bodyOf(path, setup.arm), curve: floats(model.get("curve")), source: "kernel" });
    };
    // a change of the scene made in Python (explorer.obstacles = ...) moves the obstacles and controls
    const onScene = () => {
      if (kernel.idle && confirmTimer === null && !planner.pending && !explorer.dragging) {
        explorer.setScene(model.get("scene"));
      }
    };
    model.on("change:result", onResult);
    model.on("change:scene", onScene);
    if (model.get("result") && model.get("result").status) onResult();
    // the first plans of a page run while V8 compiles the loop: run two before the first drag
    const warm = setTimeout(() => {
      planInBrowser(setup, model.get("scene"));
      setTimeout(() => {
        const numbers = planInBrowser(setup, model.get("scene"));
        if (numbers.result && !planner.previous) planner.previous = numbers.result;  // the first drag resumes from it
        warmUp(setup, model.get("scene"), numbers.result, {
          busy: () => explorer.dragging || planner.pending !== null || planner.queued, each: explorer.drawScene,
        });
      }, 0);
    }, 0);
    return () => {
      clearTimeout(warm);
      clearTimeout(confirmTimer);
      model.off("change:result", onResult);
      model.off("change:scene", onScene);
      explorer.dispose();
    };
  },
};
