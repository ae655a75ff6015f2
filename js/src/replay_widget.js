// anywidget entry of the motion replay (scara_course/views/replay.py): the numbers come from the kernel.
import { createReplay } from "./replay.js";

const floats = (view) => new Float64Array(view.buffer.slice(view.byteOffset, view.byteOffset + view.byteLength));

export default {
  render({ model, el }) {
    const replay = createReplay(el, { ...model.get("setup"), body: floats(model.get("body")), times: floats(model.get("times")) });
    return () => replay.dispose();
  },
};
