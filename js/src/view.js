// The explorer's view: the scene (a 2D canvas, flat3d.js), the clearance curve (a 2D canvas), the status
// line, the key and the controls. It holds no maths of the planner: it draws the numbers it is given
// (planner.mjs's in the browser, or the kernel's) and reports what the hand changed.
import { COLORS, KeptBitmap, bodyRow, bodyTip, ensureStyle, obstacleColor, scaleCanvas } from "./common.js";
import { BACKDROP, Camera, FLOOR, Painter, SHADOW, circlePoints, intersectPlane, orbitControls } from "./flat3d.js";
import { CONE_LIFT, Obstacles } from "./obstacles.js";

export const VERDICT_TEXT = {
  safe: "Safe arrival",
  touching: "Converged, but the body touches an obstacle",
  stopped: "Stopped before the goal",
  rejected: "Rejected",
};

const SOURCE_WORDS = {
  browser: "the browser (planner.mjs)",
  kernel: "the kernel",
};

const STATUS_WORDS = {
  converged: "converged",
  local_minimum: "stuck in a local minimum",
  goal_in_influence: "the goal lies inside an obstacle's influence ρ0, so it is no longer a minimum",
  max_iterations: "the step budget ran out",
};

// the controls' ranges (exact values are typed in the number boxes, which take any valid value)
const NUMBER_CONTROLS = [
  { key: "zeta2", label: "ζ2 (attract O2)", min: 0, max: 10, step: 0.1 },
  { key: "zeta3", label: "ζ3 (attract O3)", min: 0, max: 10, step: 0.1 },
  { key: "eta", label: "η (repel)", min: -3, max: 1, step: 0.05, log: true },
  { key: "rho0", label: "ρ0 (influence, m)", min: 0.02, max: 0.5, step: 0.01 },
  { key: "alpha", label: "α (step)", min: -5, max: -2, step: 0.05, log: true },
];

/** The word the status line shows, from the plan's numbers (Python: LiveExplorer.verdict). */
export function verdictOf(result, threshold) {
  if (!result || result.error) return "rejected";
  if (result.status !== "converged") return "stopped";
  const min = Math.min(...result.clearance);
  return !(min < threshold) ? "safe" : "touching";
}

function fmt(x, digits = 3) {
  return Number.isFinite(x) ? x.toFixed(digits) : "∞";
}

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") node.className = v;
    else if (k === "style") node.style.cssText = v;
    else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v);
  }
  for (const child of children) node.append(child);
  return node;
}

/**
 * The view both scenes open with: up = +z, from (1.25, -1.55, 1.05) looking at the arm's working space; all
 * of it also in a picture narrower than 5:4 (a laptop's is wider, and sees it as before).
 */
export function defaultCamera() {
  return Camera.lookingFrom([1.25, -1.55, 1.05], [0.15, 0.3, 0.1], { minAspect: 1.25 });
}

const ARM_RADIUS = 0.014;

/**
 * An arm from its five body points (base, column top, O2, quill top, O3, as ``bodyRow`` gives them): four
 * tubes (column, link 1, link 2, quill), three joint balls and its shadow on the floor, added to ``painter``.
 */
export function paintArm(painter, points, color, radius = ARM_RADIUS, { shadow = true } = {}) {
  if (shadow) painter.shadow(points, 2.2 * radius);
  for (let k = 0; k < 4; k++) {
    const a = points[k], b = points[k + 1];
    if (Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) > 1e-9) painter.tube(a, b, radius, color);
  }
  for (let k = 1; k < 4; k++) painter.ball(points[k], 1.5 * radius, color, { outline: false });
}

/** The floor's grid (2.4 m, 12 squares, as the explorer always had it) and the circle of the arm's reach. */
export function paintFloor(painter, reach, layer = FLOOR) {
  const grid = [];
  for (let k = 0; k <= 12; k++) {
    const v = -1.2 + 0.2 * k;
    grid.push([v, -1.2, 0], [v, 1.2, 0], [-1.2, v, 0], [1.2, v, 0]);
  }
  painter.lines(grid, { color: "#d0d0d0", width: 1, layer });
  const circle = circlePoints([0, 0, 0], reach, 96);
  painter.polyline(circle, { color: COLORS.reachCss, width: 1.5, piece: 96, layer, count: 97, at: (i) => circle[i % 96] });
}

/**
 * Build the explorer inside ``root``.
 *
 * @param {HTMLElement} root
 * @param {object} options
 *   setup: {start, goal, startBody, goalBody (five [x, y, z] each), arm: {a1, a2, d1}, threshold}
 *   scene: {obstacles: [[x, y, z]...], settings: {...}}
 *   onChange(scene, timeStamp, kind, times): the hand changed the scene ("drag", "key", "control", "release");
 *     timeStamp is that of the earliest input event the change answers, ``times`` (a drag's) those of every
 *     move the browser delivered as this one event (its coalesced events)
 *   beforeFrame(): called at the start of each animation frame, before the scene is drawn: a planner that
 *     calls show() there has its path in that very frame (FramePlanner plans there the newest change
 *     that came while its last plan waited for a frame)
 *   escape: false where no planner here can walk out of a local minimum (the checkbox is disabled)
 *   confirms: true where the kernel replans what the browser planned (the status line says so)
 * Each result given to show() says who planned it in ``result.source`` ("browser" or "kernel"): the
 * status line says it, and the frames log (``api.frames``) records it with the request it answers.
 */
export function createExplorer(root, options) {
  ensureStyle();
  const { setup } = options;
  let scene = structuredClone(options.scene);
  let last = null;  // the last numbers shown
  // {request, t, source, plan, render, timings}: when a plan's picture was drawn (render() returned, ms on
  // performance.now()), by whom, the milliseconds of the frame's planning (beforeFrame: planning, clearance,
  // the curve and the status line) and of its drawing, and the planner's own timings (benchmarks read this)
  const frames = [];
  let renderQueued = false;
  let dirty = false;  // something changed since the scene was last drawn
  let inFrame = false;
  let drawnRequest = null;
  let drawnSource = null;
  let drawnTimings = null;
  let drawnStart = null;
  let size = [0, 0];
  let obstacleRows = [];
  let obstacleInputs = [];  // per obstacle its x, y, z number boxes
  let inputsDirty = false;  // an obstacle moved since its boxes were written
  let pendingStatus = null;  // the numbers whose status line the next frame writes
  let curveDirty = false;  // the clearance curve waits for the next frame
  const threshold = setup.threshold;
  const reach = setup.arm.a1 + setup.arm.a2;
  const zMax = 1.25 * setup.arm.d1;

  // -- DOM ----------------------------------------------------------------------------------
  root.classList.add("scara-live");
  root.tabIndex = 0;
  const status = el("div", { class: "scara-live-status", role: "status", "aria-live": "polite" });
  const headline = el("div", { class: "scara-live-headline" }, "planning…");
  const details = el("div", { class: "scara-live-details" });
  status.append(headline, details);
  const sceneBox = el("div", { class: "scara-live-scene" });
  const hint = el("div", { class: "scara-live-hint" },
    "Drag an obstacle: it slides on the plane at its height. Shift-drag, or drag its cone, to change its height. " +
    "Click one, then arrow keys move it (Shift: ×4), PageUp/PageDown raise and lower it. Drag elsewhere to turn the view.");
  const curveCanvas = el("canvas", { class: "scara-live-curve" });
  const side = el("div", { class: "scara-live-side" }, curveCanvas);
  const key = el("div", { class: "scara-live-key" });
  const main = el("div", { class: "scara-live-main" }, sceneBox, side);
  const controls = el("div", { class: "scara-live-controls" });
  root.append(status, main, hint, key, controls);

  // -- the scene: a 2D canvas drawn by flat3d.js's painter ----------------------------------------
  const canvas = el("canvas", {});
  sceneBox.append(canvas);
  const camera = defaultCamera();
  const painter = new Painter(camera);
  const obstacles = new Obstacles();
  let selected = -1;
  let draws = 0;  // pictures of the scene drawn (benchmarks count them)
  let items = 0;  // shapes in the last one
  let traceRows = 0;  // the path of O3: the rows of the last plan shown
  let traceBody = null;
  let closestBody = null;  // the arm at the body's closest approach (five points), or null
  let endBody = null;  // where a plan that stopped short ends, or null

  // The floor's grid and reach, and the start and goal arms' shadows: the same in every picture while the
  // camera stays, under all else (BACKDROP), kept as a bitmap (the arms themselves are not: the path,
  // the obstacles and their spheres pass in front of them and behind)
  function paintBackdrop(p) {
    paintFloor(p, reach, BACKDROP);
    p.shadow(setup.goalBody, 2.2 * ARM_RADIUS, BACKDROP);
    p.shadow(setup.startBody, 2.2 * ARM_RADIUS, BACKDROP);
  }
  const backdropPainter = new Painter(camera);
  const backdrop = new KeptBitmap((ctx, width, height) => {
    ctx.fillStyle = "white";
    ctx.fillRect(0, 0, width, height);
    backdropPainter.clear();
    paintBackdrop(backdropPainter);
    backdropPainter.paint(ctx);
  });

  /** Draw the scene's picture on its canvas, as it stands (``cached: false``: its backdrop painted too). */
  function drawScene({ cached = true } = {}) {
    const { ctx, width, height, ratio } = scaleCanvas(canvas, size);
    painter.clear();
    if (cached) {
      backdrop.copyOnto(ctx, camera.version, width, height, ratio);
    } else {
      ctx.fillStyle = "white";
      ctx.fillRect(0, 0, width, height);
      paintBackdrop(painter);
    }
    paintArm(painter, setup.goalBody, COLORS.goalArmCss, ARM_RADIUS, { shadow: false });
    paintArm(painter, setup.startBody, COLORS.startCss, ARM_RADIUS, { shadow: false });
    if (traceBody && traceRows > 1) {
      painter.polyline(null, { color: COLORS.traceCss, width: 2.5, count: traceRows, at: (i) => bodyTip(traceBody, i) });
    }
    if (closestBody) paintArm(painter, closestBody, COLORS.closestCss, 0.01);
    if (endBody) paintArm(painter, endBody, COLORS.armCss, 0.011);
    obstacles.paint(painter, scene.obstacles, scene.settings.rho0, selected);
    items = painter.paint(ctx);
    draws += 1;
  }

  // -- dragging (added before the orbit's handlers, so that a grab disables the orbit first) ----------
  let drag = null;

  // A drag reads the canvas's place on the page once (at the press, again after a scroll): reading it at
  // every move, after an update changed the status line's text, would lay the page out in the handler.
  function rayFrom(event, rect = canvas.getBoundingClientRect()) {
    return camera.ray(event.clientX - rect.left, event.clientY - rect.top);
  }
  const onScroll = () => { if (drag) drag.rect = null; };
  window.addEventListener("scroll", onScroll, { capture: true, passive: true });

  function planeFor(mode, p) {
    if (mode === "xy") return { normal: [0, 0, 1], point: p };
    const toCamera = [camera.position[0] - p[0], camera.position[1] - p[1], 0];
    const n = Math.hypot(toCamera[0], toCamera[1]);
    return { normal: n > 1e-9 ? [toCamera[0] / n, toCamera[1] / n, 0] : [1, 0, 0], point: p };
  }

  canvas.addEventListener("pointerdown", (event) => {
    const rect = canvas.getBoundingClientRect();
    const hit = obstacles.pick(event.clientX - rect.left, event.clientY - rect.top);
    if (!hit) return;
    const { index } = hit;
    const mode = event.shiftKey ? "z" : hit.mode;
    const p = scene.obstacles[index];
    const plane = planeFor(mode, p);
    const at = intersectPlane(rayFrom(event, rect), plane.normal, plane.point);
    if (!at) return;
    orbit.enabled = false;
    select(index);
    drag = { index, mode, plane, offset: [p[0] - at[0], p[1] - at[1], p[2] - at[2]], pointerId: event.pointerId, rect };
    canvas.setPointerCapture(event.pointerId);
    root.focus({ preventScroll: true });
    event.preventDefault();
  });
  // The hand's moves as they arrive: a pointermove waits for the next frame (the browser delivers it at the
  // start of the frame), a pointerrawupdate comes at once (secure pages: https, localhost, file), so that
  // the move is planned while the page waits for that frame, and the frame only draws it.
  const moveEvent = "onpointerrawupdate" in window ? "pointerrawupdate" : "pointermove";
  canvas.addEventListener(moveEvent, (event) => {
    if (!drag || event.pointerId !== drag.pointerId) return;
    // the browser may deliver several moves as one (a busy frame): the input is the earliest of them
    const coalesced = event.getCoalescedEvents ? event.getCoalescedEvents() : [];
    const times = coalesced.length ? coalesced.map((e) => e.timeStamp) : [event.timeStamp];
    const since = Math.min(event.timeStamp, ...times);
    if (!drag.rect) drag.rect = canvas.getBoundingClientRect();
    const hit = intersectPlane(rayFrom(event, drag.rect), drag.plane.normal, drag.plane.point);
    if (!hit) return;
    const at = hit.map((v, k) => v + drag.offset[k]);
    const p = scene.obstacles[drag.index].slice();
    if (drag.mode === "xy") {
      const r = Math.hypot(at[0], at[1]);
      const limit = 1.2 * reach;
      const k = r > limit ? limit / r : 1;
      p[0] = at[0] * k;
      p[1] = at[1] * k;
    } else {
      p[2] = Math.min(Math.max(at[2], 0), zMax);
    }
    moveObstacle(drag.index, p, since, "drag", times);
  });
  const endDrag = (event) => {
    if (!drag || event.pointerId !== drag.pointerId) return;
    drag = null;
    orbit.enabled = true;
    options.onChange(structuredClone(scene), event.timeStamp, "release");
  };
  canvas.addEventListener("pointerup", endDrag);
  canvas.addEventListener("pointercancel", endDrag);

  const orbit = orbitControls(camera, canvas, () => requestRender());

  root.addEventListener("keydown", (event) => {
    if (event.target.closest && event.target.closest("input, select, button")) return;
    if (/^[1-9]$/.test(event.key) && Number(event.key) <= scene.obstacles.length) {
      select(Number(event.key) - 1);
      event.preventDefault();
      return;
    }
    if (selected < 0) return;
    const stepSize = event.shiftKey ? 0.02 : 0.005;
    const moves = {
      ArrowRight: [stepSize, 0, 0], ArrowLeft: [-stepSize, 0, 0], ArrowUp: [0, stepSize, 0],
      ArrowDown: [0, -stepSize, 0], PageUp: [0, 0, stepSize], PageDown: [0, 0, -stepSize],
    };
    const d = moves[event.key];
    if (!d) return;
    event.preventDefault();
    const p = scene.obstacles[selected].map((v, j) => v + d[j]);
    p[2] = Math.min(Math.max(p[2], 0), zMax);
    moveObstacle(selected, p, event.timeStamp, "key");
  });

  function select(index) {
    selected = index;
    obstacleRows.forEach((row, i) => row.classList.toggle("scara-live-selected", i === index));
    requestRender();
  }

  function moveObstacle(index, p, timeStamp, kind, times = null) {
    scene.obstacles[index] = p;
    inputsDirty = true;  // the boxes follow in the next frame
    requestRender();
    options.onChange(structuredClone(scene), timeStamp, kind, times);
  }

  // -- the controls ------------------------------------------------------------------------------
  const numberInputs = {};
  const gains = el("div", { class: "scara-live-column" }, el("div", { class: "scara-live-heading" }, "Gains and step"));
  for (const spec of NUMBER_CONTROLS) {
    const range = el("input", { type: "range", min: spec.min, max: spec.max, step: spec.step, class: `scara-live-${spec.key}-range` });
    const box = el("input", { type: "number", step: "any", class: `scara-live-${spec.key}` });
    const toRange = (v) => (spec.log ? Math.log10(v) : v);
    const fromRange = (v) => (spec.log ? 10 ** v : v);
    range.addEventListener("input", (event) => {
      const value = Number(fromRange(Number(range.value)).toPrecision(3));
      box.value = value;
      setSetting(spec.key, value, event.timeStamp);
    });
    box.addEventListener("change", (event) => {
      const value = Number(box.value);
      if (!(box.value !== "" && Number.isFinite(value))) return;
      range.value = toRange(value);
      setSetting(spec.key, value, event.timeStamp);
    });
    numberInputs[spec.key] = { range, box, toRange };
    gains.append(el("label", { class: "scara-live-row" }, el("span", {}, spec.label), range, box));
  }
  const controlPoints = el("select", { class: "scara-live-control_points" },
    el("option", { value: "origins" }, "origins O2, O3"), el("option", { value: "links" }, "links too"));
  const repulsion = el("select", { class: "scara-live-repulsion" },
    el("option", { value: "classic" }, "classic"), el("option", { value: "goal-aware" }, "goal-aware (Ge and Cui)"));
  const escape = el("input", { type: "checkbox", class: "scara-live-escape" });
  controlPoints.addEventListener("change", (e) => setSetting("control_points", controlPoints.value, e.timeStamp));
  repulsion.addEventListener("change", (e) => setSetting("repulsion", repulsion.value, e.timeStamp));
  escape.addEventListener("change", (e) => setSetting("escape", escape.checked, e.timeStamp));
  gains.append(
    el("label", { class: "scara-live-row" }, el("span", {}, "control points"), controlPoints),
    el("label", { class: "scara-live-row" }, el("span", {}, "repulsion"), repulsion),
    el("label", { class: "scara-live-row" }, el("span", {}, "escape local minima"), escape),
  );
  if (options.escape === false) {
    escape.disabled = true;
    escape.title = "random-walk escape needs the kernel's planner";
  }
  const obstacleBox = el("div", {});
  const addButton = el("button", { type: "button", class: "scara-live-add" }, "Add obstacle");
  const removeButton = el("button", { type: "button", class: "scara-live-remove" }, "Remove last");
  addButton.addEventListener("click", (event) => {
    const angle = -0.5 * Math.PI + 0.9 * scene.obstacles.length;
    scene.obstacles.push([0.75 * reach * Math.cos(angle), 0.75 * reach * Math.sin(angle), 0.5 * setup.arm.d1]);
    buildObstacleRows();
    buildKey();  // one entry per obstacle
    requestRender();
    options.onChange(structuredClone(scene), event.timeStamp, "control");
  });
  removeButton.addEventListener("click", (event) => {
    if (!scene.obstacles.length) return;
    scene.obstacles.pop();
    if (selected >= scene.obstacles.length) selected = -1;
    buildObstacleRows();
    buildKey();  // one entry per obstacle
    requestRender();
    options.onChange(structuredClone(scene), event.timeStamp, "control");
  });
  const obstaclesColumn = el("div", { class: "scara-live-column" },
    el("div", { class: "scara-live-heading" }, "Obstacles (x, y, z in metres)"), obstacleBox,
    el("div", { class: "scara-live-row" }, addButton, removeButton));
  controls.append(obstaclesColumn, gains);

  function buildObstacleRows() {
    obstacleBox.replaceChildren();
    obstacleInputs = [];
    obstacleRows = scene.obstacles.map((p, i) => {
      const inputs = [0, 1, 2].map((axis) => {
        const input = el("input", { type: "number", step: "0.001", class: `scara-live-obstacle-${i}-${"xyz"[axis]}` });
        input.addEventListener("change", (event) => {
          const value = Number(input.value);
          if (input.value === "" || !Number.isFinite(value)) return;
          const q = scene.obstacles[i].slice();
          q[axis] = value;
          moveObstacle(i, q, event.timeStamp, "control");
        });
        return input;
      });
      const swatch = el("span", { class: "scara-live-swatch", style: `background:${obstacleColor(i)}` });
      obstacleInputs.push(inputs);
      const row = el("div", { class: "scara-live-row scara-live-obstacle" }, swatch, el("b", {}, `b${i + 1}`), ...inputs);
      row.addEventListener("click", () => select(i));
      return row;
    });
    obstacleBox.append(...obstacleRows);
    syncObstacleInputs();
    removeButton.disabled = scene.obstacles.length === 0;
  }

  function syncObstacleInputs() {
    inputsDirty = false;
    obstacleInputs.forEach((inputs, i) => {
      inputs.forEach((input, axis) => {
        const text = scene.obstacles[i][axis].toFixed(3);
        if (document.activeElement !== input && input.value !== text) input.value = text;
      });
    });
  }

  function syncControls() {
    for (const [k, { range, box, toRange }] of Object.entries(numberInputs)) {
      const value = scene.settings[k];
      if (document.activeElement !== box) box.value = Number(value.toPrecision(4));
      if (document.activeElement !== range) range.value = toRange(value);
    }
    controlPoints.value = scene.settings.control_points;
    repulsion.value = scene.settings.repulsion;
    escape.checked = !!scene.settings.escape;
  }

  function setSetting(k, value, timeStamp) {
    scene.settings[k] = value;
    requestRender();
    options.onChange(structuredClone(scene), timeStamp, "control");
  }

  // -- the key -------------------------------------------------------------------------------------
  function buildKey() {
    const entry = (color, text, style = "") =>
      el("span", { class: "scara-live-key-entry" },
        el("span", { class: "scara-live-swatch", style: `background:${color};${style}` }), text);
    key.replaceChildren(
      entry(COLORS.startCss, "start arm"),
      entry(COLORS.goalArmCss, "goal arm"),
      entry(COLORS.closestCss, "arm at the body's closest approach"),
      entry(COLORS.traceCss, "path of O3"),
      entry(COLORS.armCss, "arm where a plan that stopped short ends"),
      ...scene.obstacles.map((_, i) => entry(obstacleColor(i), `b${i + 1}: obstacle, its ρ0 sphere (outline and equator), stem and height cone`)),
      entry(COLORS.thresholdCss, `clearance threshold ${fmt(threshold)} m (dashed)`),
      entry(COLORS.rho0Css, "ρ0 (dotted)"),
      entry(COLORS.reachCss, "reach of the arm (circle)"),
      entry(SHADOW.replace("0.13", "0.3"), "the arms' shadows on the floor"),
      entry("#ffd54a", "selected obstacle glows"),
    );
  }

  // -- the clearance curve ----------------------------------------------------------------------------
  let curveKeys = [];
  function drawCurve() {
    curveDirty = false;
    curveKeys = [];
    const { ctx, width, height } = scaleCanvas(curveCanvas, sizeOf(curveCanvas, [400, 300]));
    ctx.clearRect(0, 0, width, height);
    const left = 52, right = 30, top = 34, bottom = 44;
    const w = width - left - right, h = height - top - bottom;
    ctx.font = "15px sans-serif";
    ctx.fillStyle = "#222";
    ctx.textAlign = "center";
    ctx.textBaseline = "alphabetic";  // (not the last picture's, which a context keeps)
    ctx.fillText("Body clearance to each obstacle along the path (m)", left + w / 2, 18);
    if (!last || !last.rows) return;
    const m = last.clearance.length;
    const n = last.rows;
    // the scale ends at 2 rho0: beyond rho0 no obstacle acts, and the closest approaches are what matter
    const yMax = Math.max(2 * scene.settings.rho0, 4 * threshold);
    const xMax = Math.max(last.iterations, 1);
    const X = (i) => left + (w * i) / Math.max(n - 1, 1);
    const Y = (v) => top + h * (1 - Math.min(v, yMax) / yMax);  // clipped at the top
    // axes and ticks
    ctx.strokeStyle = "#888";
    ctx.lineWidth = 1;
    ctx.strokeRect(left, top, w, h);
    ctx.fillStyle = "#333";
    ctx.font = "13px sans-serif";
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (let k = 0; k <= 4; k++) {
      const v = (yMax * k) / 4;
      ctx.fillText(v.toFixed(2), left - 6, Y(v));
    }
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    for (let k = 0; k <= 4; k++) {
      ctx.fillText(Math.round((xMax * k) / 4).toLocaleString("en"), left + (w * k) / 4, top + h + 6);
    }
    ctx.fillText("step", left + w / 2, top + h + 24);
    // threshold and rho0: their lines under the curves, their labels and the legend over them (drawn last,
    // so that no curve crosses a word)
    const hline = (v, color, dash) => {
      ctx.save();
      ctx.strokeStyle = color;
      ctx.setLineDash(dash);
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.moveTo(left, Y(v));
      ctx.lineTo(left + w, Y(v));
      ctx.stroke();
      ctx.restore();
    };
    const lines = [
      [scene.settings.rho0, COLORS.rho0Css, [2, 3], `ρ0 ${fmt(scene.settings.rho0, 2)}`],
      [threshold, COLORS.thresholdCss, [6, 4], `threshold ${fmt(threshold)}`],
    ];
    for (const [v, color, dash] of lines) hline(v, color, dash);
    for (let j = 0; j < m; j++) {
      ctx.strokeStyle = obstacleColor(j);
      ctx.lineWidth = 2;
      ctx.beginPath();
      for (let i = 0; i < n; i++) {
        const v = last.curve[i * m + j];
        if (i === 0) ctx.moveTo(X(i), Y(v));
        else ctx.lineTo(X(i), Y(v));
      }
      ctx.stroke();
    }
    // each text on a white box of its own size: {x, y, w, h, color, text} in CSS pixels, for tests
    const label = (text, color, x, y, align) => {
      const width = Math.ceil(ctx.measureText(text).width) + 8, height = 18;
      const box = { x: align === "right" ? x - width : x, y, w: width, h: height, color, text };
      ctx.fillStyle = "rgba(255, 255, 255, 0.85)";
      ctx.fillRect(box.x, box.y, box.w, box.h);
      ctx.fillStyle = color;
      ctx.textAlign = "left";
      ctx.textBaseline = "top";
      ctx.fillText(text, box.x + 4, box.y + 2);
      curveKeys.push(box);
    };
    for (const [v, color, , text] of lines) label(text, color, left + w - 2, Y(v) - 19, "right");
    for (let j = 0; j < m; j++) label(`b${j + 1}: min ${fmt(last.clearance[j], 4)} m`, obstacleColor(j), left + 4, top + 4 + 18 * j, "left");
  }

  // -- status ------------------------------------------------------------------------------------------
  // Each write only where it changes something: an equal write still marks the line for layout.
  const setText = (node, text) => { if (node.textContent !== text) node.textContent = text; };
  const setData = (node, name, value) => { if (node.dataset[name] !== value) node.dataset[name] = value; };

  function showStatus(result) {
    const verdict = verdictOf(result, threshold);
    const className = `scara-live-status scara-verdict-${verdict}`;
    if (status.className !== className) status.className = className;
    setData(status, "verdict", verdict);
    if (result.source) setData(status, "source", result.source);
    if (verdict === "rejected") {
      setText(headline, `${VERDICT_TEXT.rejected}: ${result.error}`);
      setText(details, last ? "The scene shows the last accepted plan." : "");
      return;
    }
    setData(status, "status", result.status);
    setData(status, "iterations", String(result.iterations));
    const steps = `${result.iterations.toLocaleString("en")} steps`;
    const m = result.clearance.length;
    const min = m ? Math.min(...result.clearance) : Infinity;
    const worst = m ? result.clearance.indexOf(min) : -1;
    let text;
    if (verdict === "safe") {
      text = `✓ ${VERDICT_TEXT.safe}: converged in ${steps}; ` +
        (m ? `the body stays ${fmt(min)} m or more from every obstacle (threshold ${fmt(threshold)} m)` : "no obstacles");
    } else if (verdict === "touching") {
      text = `⚠ ${VERDICT_TEXT.touching}: it passes ${fmt(min, 4)} m from b${worst + 1}, ` +
        `under the ${fmt(threshold)} m threshold (${steps})`;
    } else {
      text = `✗ ${VERDICT_TEXT.stopped}: ${STATUS_WORDS[result.status] || result.status} (${result.status}) after ${steps}` +
        (m ? `; min body clearance ${fmt(min, 4)} m` : "");
    }
    setText(headline, text);
    const extra = [`status ${result.status}`, steps];
    if (result.escapes) extra.push(`${result.escapes} random walk${result.escapes === 1 ? "" : "s"}`);
    extra.push(`planned in ${(1000 * result.elapsed).toFixed(0)} ms by ${SOURCE_WORDS[result.source] || result.source}`);
    if (options.confirms && result.source === "browser") {
      extra.push("the kernel's plan follows when you let go" + (scene.settings.escape ? " (with its escape walks)" : ""));
    }
    extra.push(`${result.rows} points drawn`);
    setText(details, extra.join(" · ") + (result.warnings && result.warnings.length ? ` · ${result.warnings[0]}` : ""));
  }

  // -- rendering ---------------------------------------------------------------------------------------
  function requestRender() {
    dirty = true;
    if (renderQueued || inFrame) return;
    renderQueued = true;
    requestAnimationFrame(frame);
  }

  function frame() {
    renderQueued = false;
    const t0 = performance.now();
    inFrame = true;
    try {
      if (options.beforeFrame) options.beforeFrame();
    } finally {
      inFrame = false;
    }
    if (dirty) draw(t0, performance.now(), true);
    // the DOM's text once a frame, whatever number of plans came since the last one
    if (pendingStatus) {
      showStatus(pendingStatus);
      pendingStatus = null;
    }
    if (inputsDirty) syncObstacleInputs();
    if (curveDirty) drawCurve();
  }

  // Draw the scene as it stands, and log it. Drawn inside an animation frame (``inAnimationFrame``), the
  // picture goes to the screen with that frame; drawn between frames (a plan's numbers, as soon as they
  // come), with the next one, which has only to pass it on (a 2D canvas is rasterised into the bitmap the
  // compositor takes).
  function draw(t0, t1, inAnimationFrame) {
    dirty = false;
    resize();
    drawScene();
    const t2 = performance.now();
    if (drawnRequest !== null) {
      // start: when the work for this picture began (its frame's start, or the plan's when it was planned
      // before the frame): from there to ``next`` the page was busy with this update, or waiting for the screen
      const start = inAnimationFrame || drawnStart === null ? t0 : drawnStart;
      const entry = { request: drawnRequest, t: t2, source: drawnSource, start, plan: t1 - t0, render: t2 - t1, timings: drawnTimings, inFrame: inAnimationFrame };
      frames.push(entry);
      // "committed": the start of the first frame after the one that takes this picture to the compositor,
      // an upper bound of when it is on the
      // screen: the next frame's start when drawn in a frame, the one after when drawn between frames
      const mark = () => { entry.next = performance.now(); };
      requestAnimationFrame(inAnimationFrame ? mark : () => requestAnimationFrame(mark));
      root.dataset.frames = String(frames.length);
      drawnRequest = null;
    }
  }

  // the boxes' sizes (CSS pixels), kept by a ResizeObserver, whose callbacks run with the layout done: a
  // frame never reads the layout (a read after the status line's text changed would lay out the page,
  // a whole notebook in JupyterLab, in the middle of the frame)
  const boxSizes = new Map();
  function sizeOf(box, fallback) {
    if (!boxSizes.has(box)) boxSizes.set(box, [box.clientWidth || fallback[0], box.clientHeight || fallback[1]]);
    return boxSizes.get(box);
  }

  function resize() {
    const [width, height] = sizeOf(sceneBox, [640, 480]);
    if (width !== size[0] || height !== size[1]) {
      size = [width, height];
      camera.setSize(width, height);
      canvas.style.width = `${width}px`;
      canvas.style.height = `${height}px`;
      drawCurve();
    }
  }
  const observer = new ResizeObserver((entries) => {
    for (const { target } of entries) boxSizes.set(target, [target.clientWidth, target.clientHeight]);
    // the status line's fixed height (common.js) by the explorer's width: room for its longest texts,
    // which wrap to more lines in a narrow notebook or on a phone
    const width = sizeOf(root, [1180, 0])[0];
    const fit = width < 440 ? "narrowest" : width < 700 ? "narrower" : width < 740 ? "narrow" : "wide";
    if (root.dataset.fit !== fit) root.dataset.fit = fit;
    requestRender();
    drawCurve();
  });
  for (const box of [root, sceneBox, curveCanvas]) observer.observe(box);

  /** Draw a plan's numbers (see the module's header for their layout; ``started``: when its plan began, ms). */
  function show(result) {
    if (result.error) {
      pendingStatus = result;
      if (result.request !== undefined) {
        drawnRequest = result.request;
        drawnSource = result.source;
        drawnTimings = null;
        drawnStart = null;
      }
      requestRender();
      return;
    }
    const t0 = performance.now();
    last = result;
    const n = result.rows;
    traceBody = result.body;
    traceRows = n;
    closestBody = result.closest ? result.closest.body : null;
    endBody = result.status !== "converged" && n ? bodyRow(result.body, n - 1) : null;
    const t1 = performance.now();
    pendingStatus = result;  // written in the frame that takes this picture (frame())
    if (!inFrame && !renderQueued) {
      renderQueued = true;
      requestAnimationFrame(frame);
    }
    const t2 = performance.now();
    curveDirty = true;  // drawn once, in the frame that takes this picture
    const t3 = performance.now();
    root.dataset.request = String(result.request);
    drawnRequest = result.request;
    drawnSource = result.source;
    drawnTimings = { ...(result.timings || {}), scene: t1 - t0, status: t2 - t1, curveDrawing: t3 - t2 };
    drawnStart = result.started === undefined ? null : result.started;
    if (inFrame) requestRender();  // the frame draws it next
    else draw(t3, t3, false);
  }

  /** Replace the scene (obstacles and settings) from outside, unless the hand is on it. */
  function setScene(next) {
    if (drag) return;
    const rebuild = next.obstacles.length !== scene.obstacles.length;
    scene = structuredClone(next);
    if (rebuild) {
      buildObstacleRows();
      buildKey();
    } else {
      syncObstacleInputs();
    }
    syncControls();
    requestRender();
  }

  buildObstacleRows();
  buildKey();
  syncControls();
  requestRender();
  const api = { show, setScene, frames, requestRender, get last() { return last; }, get scene() { return structuredClone(scene); }, get dragging() { return !!drag; },
    camera, canvas, drawScene, obstacleScreen, dispose: () => {
      observer.disconnect();
      window.removeEventListener("scroll", onScroll, { capture: true });
    },
    /** the scene's pictures drawn so far, and the shapes in the last one */
    get draws() { return draws; }, get items() { return items; }, get backdropDraws() { return backdrop.draws; },
    /** the clearance curve's canvas, and the boxes of its legend and line labels drawn over the curves */
    curveCanvas, get curveKeys() { return curveKeys.map((k) => ({ ...k })); } };
  root.__scara = api;

  /** Where obstacle i's ball ("ball") or height cone ("handle") is on the screen (client pixels): for tests and benchmarks that drag it. */
  function obstacleScreen(i, which = "ball") {
    const p = scene.obstacles[i];
    const q = camera.project(which === "ball" ? p : [p[0], p[1], p[2] + CONE_LIFT]);
    const rect = canvas.getBoundingClientRect();
    return { x: rect.left + q.x, y: rect.top + q.y };
  }
  return api;
}

/**
 * Every input the explorer answered: ``{request, t, kind}`` (t: the event's time stamp; ``times``, when the
 * browser merged several pointer moves into the event, each one's), ids counted up.
 */
export class InputLog {
  constructor() {
    this.last = 0;
    this.inputs = [];
  }

  add(timeStamp, kind, times = null) {
    const request = ++this.last;
    this.inputs.push(times && times.length > 1 ? { request, t: timeStamp, kind, times } : { request, t: timeStamp, kind });
    return request;
  }
}

/**
 * Keep one plan in flight: while one is being planned, only the newest request waits.
 * ``send(id, scene)`` starts a plan; call ``answered(id)`` when its numbers arrive.
 */
export class Coalescer {
  constructor(send) {
    this.send = send;
    this.inFlight = null;
    this.pending = null;
  }

  get idle() {
    return this.inFlight === null && this.pending === null;
  }

  submit(id, scene) {
    if (this.inFlight !== null) this.pending = { id, scene };
    else this._start(id, scene);
  }

  _start(id, scene) {
    this.inFlight = id;
    this.send(id, scene);
  }

  answered(id) {
    if (this.inFlight === null || id < this.inFlight) return;
    this.inFlight = null;
    if (this.pending) {
      const { id: next, scene } = this.pending;
      this.pending = null;
      this._start(next, scene);
    }
  }
}
