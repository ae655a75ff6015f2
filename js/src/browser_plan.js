// Plans in the browser with planner.mjs and makes of them the numbers the kernel sends
// (scara_course/views/live.py): the path decimated, the body's clearance curve along it, the exact
// minimum clearances and the row where the body comes nearest. The static site plans every
// change here; in Jupyter and Voilà the widget plans here during a drag and the kernel confirms.
import { body_points } from "../../scara_course/views/static/kinematics.mjs";
import { decimate, distances, nearestRows, replan } from "../../scara_course/views/static/planner.mjs";

/** The body points (five [x, y, z] per row, flat) of a flat path's rows. */
export function bodyOf(path, arm) {
  const n = path.length / 3;
  const body = new Float64Array(15 * n);
  const point = new Float64Array(15);
  for (let i = 0; i < n; i++) {
    body_points(path[3 * i], path[3 * i + 1], path[3 * i + 2], arm.a1, arm.a2, arm.d1, point);
    body.set(point, 15 * i);
  }
  return body;
}

/** The keywords of planner.mjs's plan() for a scene, as LiveExplorer.planner_keywords makes them in Python. */
export function planOptions(setup, scene) {
  const { a1, a2, d1 } = setup.arm;
  const s = scene.settings;
  return {
    start: setup.start, goal: setup.goal, obstacles: scene.obstacles, arm: { a1, a2, d1 },
    zeta: [s.zeta2, s.zeta3], eta: [s.eta, s.eta], etaBody: s.eta, rho0: s.rho0, alpha: s.alpha,
    eps: setup.epsRatio === null || setup.epsRatio === undefined ? null : setup.epsRatio * s.alpha,
    controlPoints: s.control_points, repulsion: s.repulsion,
    ...(setup.planner || {}),
  };
}

/**
 * Plan a scene in the browser: the numbers LiveExplorer sends, plus ``timings`` (ms) of each part
 * (plan, clearance, curve: the decimated rows' distances and body points) and ``result``, planner.mjs's
 * plan. Given the ``previous`` one (a drag's last), the loop resumes from it where only obstacles moved
 * (planner.mjs's replan(): the same path, bitwise, as planning afresh; ``resumedAt`` is its row).
 */
export function planInBrowser(setup, scene, previous = null) {
  const options = planOptions(setup, scene);
  const t0 = performance.now();
  let result;
  try {
    result = replan(previous, options);
  } catch (error) {
    return { error: error.message };
  }
  const t1 = performance.now();
  const m = scene.obstacles.length;
  const nearest = m ? nearestRows(result.path, scene.obstacles, options.arm) : null;
  const t2 = performance.now();
  const path = decimate(result.path, setup.maxPoints);
  const n = path.length / 3;
  const curve = m ? distances(path, scene.obstacles, options.arm) : new Float64Array(0);
  const body = bodyOf(path, options.arm);
  let closest = null;
  if (m) {
    let worst = 0;
    for (let b = 1; b < m; b++) if (nearest.distances[b] < nearest.distances[worst]) worst = b;
    const row = nearest.rows[worst];
    const q = Array.from(result.path.subarray(3 * row, 3 * row + 3));
    const points = bodyOf(Float64Array.from(q), options.arm);
    closest = { row, q, body: [0, 1, 2, 3, 4].map((j) => Array.from(points.subarray(3 * j, 3 * j + 3))) };
  }
  const t3 = performance.now();
  const warnings = result.goalInInfluence.length
    ? [`the goal lies within rho0 of ${result.goalInInfluence.join(", ")}: it is no longer a minimum`] : [];
  return {
    status: result.status, iterations: result.iterations, converged: result.status === "converged", escapes: 0,
    clearance: m ? Array.from(nearest.distances) : [], elapsed: (t1 - t0) / 1000, rows: n, path, body, curve,
    warnings, error: null, closest,
    timings: { plan: t1 - t0, clearance: t2 - t1, curve: t3 - t2, resumedAt: result.resumedAt },
    result,
  };
}

/**
 * Plan the newest scene as soon as the page is free, and draw it in the next animation frame.
 *
 * A change (``request(id, scene)``) made while no plan waits for its frame is planned at once, in a
 * microtask after the event that made it, and its numbers go to ``show`` (the status line, the curve and
 * the scene) before the frame. Changes that come while a plan waits for its frame leave only the newest
 * scene, which the next animation frame plans and draws itself (``beforeFrame``: give it to
 * createExplorer's options). That frame is long (the plan, then the page's commit), and it may miss a
 * refresh; but planning it in a task after the frame instead (as this did before) lost more: the plan then
 * ran while the compositor's next begin-frame came and went, and the picture waited one or two refreshes
 * more (benchmarks/live_latency.py and a Chromium trace; the README's latency section).
 */
export class FramePlanner {
  constructor(setup, show) {
    this.setup = setup;
    this.show = show;
    this.pending = null;  // the newest scene not yet planned
    this.previous = null;  // the last plan, which the next one resumes from
    this.waiting = false;  // a plan shown that no frame has drawn yet
    this.queued = false;  // a run() is queued
    this.run = () => {
      this.queued = false;
      if (this.waiting || !this.pending) return;
      const { id, scene } = this.pending;
      this.pending = null;
      this.waiting = true;
      const started = performance.now();
      const numbers = planInBrowser(this.setup, scene, this.previous);
      if (numbers.result) this.previous = numbers.result;
      this.show({ ...numbers, request: id, source: "browser", started });
    };
    this.beforeFrame = () => this.frame();
  }

  request(id, scene) {
    this.pending = { id, scene };
    if (this.waiting || this.queued) return;
    this.queued = true;
    queueMicrotask(this.run);
  }

  frame() {
    this.waiting = false;  // this frame draws the plan shown since the last one
    if (!this.pending || this.queued) return;
    this.run();  // the newest scene: planned here, and this frame draws it
    this.waiting = false;
  }

  /** Whether a change waits to be planned. */
  get busy() {
    return this.pending !== null || this.queued;
  }

  /**
   * The page's first plan of ``scene``, which the first drag resumes from, then warmUp's drag-like plans
   * while the page is idle (no change waits, nor ``busy()``: the hand is on the scene; ``each()`` after
   * each, to draw). ``show``: the plan is drawn (as
   * request 0) at once; otherwise (the widget, whose first plan is the kernel's) it is planned twice in
   * tasks after this one (the first plans of a page run while V8 compiles the loop), and not drawn.
   */
  warm(scene, { show = true, busy: hand = () => false, each = null } = {}) {
    const busy = () => hand() || this.busy;
    if (show) {
      const first = planInBrowser(this.setup, scene);
      if (first.result) this.previous = first.result;
      this.show({ ...first, request: 0, source: "browser" });
      warmUp(this.setup, scene, first.result, { busy, each });
      return;
    }
    this.warming = setTimeout(() => {
      planInBrowser(this.setup, scene);
      this.warming = setTimeout(() => {
        const numbers = planInBrowser(this.setup, scene);
        if (numbers.result && !this.previous) this.previous = numbers.result;
        warmUp(this.setup, scene, numbers.result, { busy, each });
      }, 0);
    }, 0);
  }

  dispose() {
    clearTimeout(this.warming);
  }
}

FramePlanner.prototype.kind = "main thread";

/**
 * Plan in a worker (plan_worker.js, started by planners.js): the page's thread sends each scene and draws
 * the numbers that come back, so that it is free to handle the hand, draw and commit its frames while
 * the worker plans. One plan at a time is in flight; of the changes made meanwhile only the newest waits,
 * and it goes to the worker as soon as the last plan's numbers come, before they are drawn. The worker
 * resumes each plan from its last (replan()).
 *
 * ``port``: the worker (``postMessage`` and ``addEventListener("message")``). ``show(numbers)`` as
 * FramePlanner's, with ``started``: when the page sent the scene (ms).
 */
export class WorkerPlanner {
  constructor(setup, show, port) {
    this.setup = setup;
    this.show = show;
    this.port = port;
    this.pending = null;  // the newest change not yet sent
    this.inFlight = null;  // {id, scene, started} being planned
    this.unanswered = null;  // the newest change sent or waiting, until its numbers come
    this.ready = false;  // the worker has started
    this.answers = 0;  // plans drawn
    port.addEventListener("message", ({ data }) => (data.ready ? (this.ready = true) : this.answered(data)));
    port.postMessage({ setup });
    this.beforeFrame = () => {};  // nothing to plan in a frame: the numbers are drawn as they come
  }

  get busy() {
    return this.pending !== null || this.inFlight !== null;
  }

  request(id, scene, { warm = false } = {}) {
    this.pending = { id, scene, warm };
    this.unanswered = this.pending;
    if (this.inFlight !== null) return false;
    this.send();
    return true;
  }

  send() {
    const { id, scene, warm } = this.pending;
    this.pending = null;
    this.inFlight = { id, scene, started: performance.now() };
    this.port.postMessage({ id, scene, warm, sentAt: performance.timeOrigin + performance.now() });
  }

  answered({ id, numbers }) {
    if (!this.inFlight || id !== this.inFlight.id) return;
    const { started } = this.inFlight;
    if (numbers.timings) numbers.timings.arrival = performance.timeOrigin + performance.now() - numbers.timings.posted;  // EXPERIMENT
    this.inFlight = null;
    if (this.unanswered && this.unanswered.id === id) this.unanswered = null;
    this.answers += 1;
    if (this.pending) this.send();  // the worker plans the next while this one is drawn
    this.show({ ...numbers, request: id, source: "browser", started });
  }

  /**
   * The first plan, in the worker, then its warm-up there (warmUp's plans, until the next request);
   * ``each()`` runs as many times on the page's thread while it is idle (no change waits, nor ``busy()``),
   * to warm the drawing.
   * ``show``: the plan is drawn as request 0; otherwise only planned (the first drag resumes from it).
   */
  warm(scene, { show = true, busy = () => false, each = null, rounds = 12 } = {}) {
    if (show) this.request(0, scene, { warm: true });
    else this.port.postMessage({ id: 0, scene, warm: true, quiet: true });
    if (!each) return;
    let k = 0;
    const step = () => {
      if (k >= rounds || this.disposed || busy()) return;
      if (this.inFlight && this.inFlight.id === 0) {  // the first plan: not drawn yet
        this.warming = setTimeout(step, 20);
        return;
      }
      if (this.busy) return;  // the hand has changed the scene
      each();
      k += 1;
      this.warming = setTimeout(step, 0);
    };
    this.warming = setTimeout(step, 20);
  }

  dispose() {
    this.disposed = true;
    clearTimeout(this.warming);
  }
}

WorkerPlanner.prototype.kind = "worker";

/**
 * Run a drag's code while the page is idle, before the hand's first drag: ``rounds`` plans resumed from
 * ``previous`` (the page's first plan) with one obstacle nudged a few millimetres, as a drag moves it,
 * each with its clearance and curve, and ``each()`` after each (the explorer draws its scene there). V8
 * compiles a function for speed only once it has run often: without this, the first drag runs that code
 * slow and compiles it meanwhile on the same few cores (in benchmarks/live_latency.py on a shared machine,
 * a first drag's plans took 1.4 to 2.5 times as long as a second drag's). The numbers are thrown away; ``previous``
 * is not changed (replan() copies its rows). Stops as soon as ``busy()`` (the hand is on the scene).
 */
export function warmUp(setup, scene, previous, { busy = () => false, each = null, rounds = 12 } = {}) {
  const m = scene.obstacles.length;
  if (!m || !previous) return;
  let k = 0;
  const step = () => {
    if (k >= rounds || busy()) return;
    const i = k % m, j = 1 + Math.floor(k / m);
    const obstacles = scene.obstacles.map((p, b) => (b === i ? [p[0] - 0.003 * j, p[1] + 0.001 * j, p[2]] : p));
    planInBrowser(setup, { ...scene, obstacles }, previous);
    if (each) each();
    k += 1;
    setTimeout(step, 0);
  };
  setTimeout(step, 0);
}
