// The one bundle that ships (scara_course/views/static/scara-course.js), so that the front end ships once.
// It is a classic script (a page opened from file:// may not load ES modules): on a page it mounts the
// site's static explorers and replays (site.js); the widgets' anywidget modules are this same text with
// one line appended, `export default scaraCourse.explorer` (or `.replay`), made in Python
// (scara_course/views/_front_end.py), so that each `_esm` stays a self-contained module.
import "./site.js";

export { default as explorer } from "./widget.js";
export { default as replay } from "./replay_widget.js";
