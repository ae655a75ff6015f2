// A motion replayed from its numbers: the arm at each sampled time, the path of O3 so far, a time
// slider and a play button. The body points are interpolated between samples, so the motion is
// smooth at any frame rate; nothing is computed but that.
import { COLORS, ensureStyle, obstacleColor, scaleCanvas } from "./common.js";
import { Painter, SHADOW, orbitControls } from "./flat3d.js";
import { defaultCamera, paintArm, paintFloor } from "./view.js";

/**
 * @param {HTMLElement} root
 * @param {object} data
 *   body: Float64Array, 15 numbers a sample (five body points); times: Float64Array (s), increasing
 *   title: a line above the scene; obstacles: [[x, y, z]...] (optional); rho0 (optional)
 *   reach: a1 + a2 (for the circle); unit: what the slider's time is in ("s" or "step")
 */
export function createReplay(root, data) {
  ensureStyle();
  root.classList.add("scara-replay");
  const n = data.times.length;
  const duration = data.times[n - 1] - data.times[0];
  const title = document.createElement("div");
  title.className = "scara-live-heading";
  title.textContent = data.title || "";
  const box = document.createElement("div");
  box.className = "scara-replay-scene";
  const bar = document.createElement("div");
  bar.className = "scara-replay-bar";
  const play = document.createElement("button");
  play.type = "button";
  play.className = "scara-replay-play";
  play.textContent = "▶ play";
  const slider = document.createElement("input");
  slider.type = "range";
  slider.min = 0;
  slider.max = 1000;
  slider.value = 0;
  slider.className = "scara-replay-slider";
  slider.setAttribute("aria-label", "time");
  const clock = document.createElement("span");
  clock.className = "scara-replay-time";
  bar.append(play, slider, clock);
  const key = document.createElement("div");
  key.className = "scara-live-key";
  const entry = (color, text) => {
    const span = document.createElement("span");
    span.className = "scara-live-key-entry";
    const swatch = document.createElement("span");
    swatch.className = "scara-live-swatch";
    swatch.style.background = color;
    span.append(swatch, text);
    return span;
  };
  key.append(entry(COLORS.startCss, "the arm now"), entry(COLORS.goalArmCss, "where it starts and ends (pale)"),
    entry(COLORS.traceCss, "path of O3 so far"), entry(COLORS.reachCss, "reach of the arm (circle)"),
    entry(SHADOW.replace("0.13", "0.3"), "the arms' shadows on the floor"),
    ...(data.obstacles || []).map((_, i) => entry(obstacleColor(i), `b${i + 1} and its ρ0 sphere`)));
  root.append(title, box, bar, key);

  const canvas = document.createElement("canvas");
  canvas.style.display = "block";
  box.append(canvas);
  const camera = defaultCamera();
  const painter = new Painter(camera);
  const reach = data.reach || 1;
  const obstacles = data.obstacles || [];
  const row = (i) => [0, 1, 2, 3, 4].map((j) => [data.body[15 * i + 3 * j], data.body[15 * i + 3 * j + 1], data.body[15 * i + 3 * j + 2]]);
  const first = row(0);
  const lastRow = row(n - 1);
  const tip = (i) => [data.body[15 * i + 12], data.body[15 * i + 13], data.body[15 * i + 14]];
  let now = first;  // the arm at the time shown
  let traced = 1;  // the samples of the path drawn so far
  const orbit = orbitControls(camera, canvas, () => draw());
  let t = data.times[0];
  const end = data.times[n - 1];
  function clockText(time) {
    if (data.unit === "step") return `step ${Math.round(time).toLocaleString("en")} of ${Math.round(end).toLocaleString("en")}`;
    if (data.unit === "u") return `u = ${time.toFixed(2)} of ${end.toFixed(2)}`;
    return `t = ${time.toFixed(2)} s of ${end.toFixed(2)} s`;
  }
  function setTime(time) {
    t = Math.min(Math.max(time, data.times[0]), data.times[n - 1]);
    // the sample interval holding t, and the points interpolated linearly inside it
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (data.times[mid] <= t) lo = mid; else hi = mid;
    }
    const span = data.times[hi] - data.times[lo];
    const f = span > 0 ? (t - data.times[lo]) / span : 0;
    const a = row(lo), b = row(hi);
    now = a.map((p, j) => p.map((v, k) => v + f * (b[j][k] - v)));
    traced = lo + 1;
    if (document.activeElement !== slider) slider.value = String(Math.round((1000 * (t - data.times[0])) / (duration || 1)));
    clock.textContent = clockText(t);
    root.dataset.time = String(t);
    draw();
  }
  let size = [0, 0];
  let draws = 0;
  function draw() {
    const width = box.clientWidth || 640, height = box.clientHeight || 420;
    if (width !== size[0] || height !== size[1]) {
      size = [width, height];
      camera.setSize(width, height);
      canvas.style.width = `${width}px`;
      canvas.style.height = `${height}px`;
    }
    const { ctx } = scaleCanvas(canvas, size);
    ctx.fillStyle = "white";
    ctx.fillRect(0, 0, width, height);
    painter.clear();
    paintFloor(painter, reach);
    obstacles.forEach((p, i) => {
      if (data.rho0) painter.sphere(p, data.rho0, obstacleColor(i), { fill: 0.13, equator: false });
      painter.ball(p, 0.028, obstacleColor(i));
    });
    paintArm(painter, first, COLORS.goalArmCss);
    paintArm(painter, lastRow, COLORS.goalArmCss);
    if (traced > 1) painter.polyline(null, { color: COLORS.traceCss, width: 2.5, count: traced, at: tip });
    paintArm(painter, now, COLORS.startCss);
    painter.paint(ctx);
    draws += 1;
  }
  slider.addEventListener("input", () => setTime(data.times[0] + (Number(slider.value) / 1000) * duration));
  const seconds = data.playSeconds || Math.min(Math.max(duration, 2), 8);  // a replay lasts 2 to 8 s
  let playing = null;
  play.addEventListener("click", () => {
    if (playing) { cancelAnimationFrame(playing.frame); playing = null; play.textContent = "▶ play"; return; }
    if (t >= data.times[n - 1]) setTime(data.times[0]);
    const startedAt = performance.now(), from = t;
    playing = {};
    play.textContent = "❚❚ pause";
    const tick = (now) => {
      const next = from + ((now - startedAt) / 1000) * (duration / seconds);
      setTime(next);
      if (next >= data.times[n - 1]) { playing = null; play.textContent = "▶ play"; return; }
      playing.frame = requestAnimationFrame(tick);
    };
    playing.frame = requestAnimationFrame(tick);
  });
  const observer = new ResizeObserver(() => draw());
  observer.observe(box);
  const dispose = () => {
    observer.disconnect();
    if (playing) cancelAnimationFrame(playing.frame);
    playing = null;
  };
  setTime(data.times[0]);
  root.__scara = { setTime, dispose, camera, canvas, orbit, get draws() { return draws; } };
  return root.__scara;
}
