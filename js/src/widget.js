// anywidget entry of the live explorer: the kernel plans (scara_course/views/live.py), this draws.
import { Coalescer, createExplorer } from "./view.js";

function floats(view) {
  // a Bytes trait arrives as a DataView over float64 little-endian numbers
  if (!view || !view.byteLength) return new Float64Array(0);
  return new Float64Array(view.buffer.slice(view.byteOffset, view.byteOffset + view.byteLength));
}

function numbersOf(model) {
  const result = model.get("result");
  return { ...result, path: floats(model.get("path")), body: floats(model.get("body")), curve: floats(model.get("curve")) };
}

export default {
  render({ model, el }) {
    let coalescer;
    const explorer = createExplorer(el, {
      setup: model.get("setup"),
      scene: model.get("scene"),
      source: "kernel",
      onChange: (scene, timeStamp) => coalescer.request(scene, timeStamp),
    });
    coalescer = new Coalescer((id, scene) => {
      model.set("scene", { ...scene, request: id });
      model.save_changes();
    });
    explorer.inputs = coalescer.inputs;
    const onResult = () => {
      const numbers = numbersOf(model);
      explorer.show(numbers);
      coalescer.answered(numbers.request);
    };
    // a change of the scene made in Python (explorer.obstacles = ...) moves the obstacles and controls
    const onScene = () => {
      if (coalescer.inFlight === null && coalescer.pending === null) explorer.setScene(model.get("scene"));
    };
    model.on("change:result", onResult);
    model.on("change:scene", onScene);
    if (model.get("result") && model.get("result").status) onResult();
    return () => {
      model.off("change:result", onResult);
      model.off("change:scene", onScene);
      if (explorer.renderer) explorer.renderer.dispose();
    };
  },
};
