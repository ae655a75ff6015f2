// Colours, the style sheet and small helpers shared by the explorer and the motion replay.

export const COLORS = {
  start: 0x1f77b4, startCss: "#1f77b4",
  goal: 0x7f7f7f, goalCss: "#7f7f7f",
  goalArm: 0xbababa, goalArmCss: "#bababa",  // the goal's grey at 55 % on white, opaque
  closest: 0xd81b60, closestCss: "#d81b60",
  trace: 0x2ca02c, traceCss: "#2ca02c",
  arm: 0x263238, armCss: "#263238",
  grid: 0xd0d0d0, reach: 0xb0bec5, reachCss: "#b0bec5",
  thresholdCss: "#c62828", rho0Css: "#616161",
  selectedGlow: 0x8a6d00,
};

// one colour per obstacle, in the scene and in the clearance curve alike (none is a colour above)
const OBSTACLE_COLORS = ["#ef6c00", "#7b1fa2", "#00838f", "#8d6e63", "#9e9d24", "#3949ab", "#6d4c41", "#00695c"];

export function obstacleColor(i) {
  return OBSTACLE_COLORS[i % OBSTACLE_COLORS.length];
}

/** The tip O3 of the body points of row i (five points of three numbers per row, flat). */
export function bodyTip(body, i) {
  const k = 15 * i + 12;
  return [body[k], body[k + 1], body[k + 2]];
}

/** Row i of the flat body points as five [x, y, z]. */
export function bodyRow(body, i) {
  return [0, 1, 2, 3, 4].map((j) => [body[15 * i + 3 * j], body[15 * i + 3 * j + 1], body[15 * i + 3 * j + 2]]);
}

/**
 * A 2D context drawing in CSS pixels on a canvas sized to its box and the screen's pixel ratio.
 * ``size``: the box's [width, height] in CSS pixels when the caller knows it (reading it may force a layout).
 */
export function scaleCanvas(canvas, size = null) {
  const ratio = Math.min(window.devicePixelRatio || 1, 2);
  const width = (size ? size[0] : canvas.clientWidth) || 400;
  const height = (size ? size[1] : canvas.clientHeight) || 300;
  if (canvas.width !== Math.round(width * ratio) || canvas.height !== Math.round(height * ratio)) {
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(height * ratio);
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  return { ctx, width, height, ratio };
}

/**
 * A canvas's unchanging part kept as a bitmap: ``paint(ctx, width, height)`` draws it (in CSS pixels, on a
 * clear canvas of the target's size) when ``key`` differs from the last one; ``copyOnto`` then puts it
 * pixel for pixel on the target, in place of what was there, as the first thing of a picture. Drawing the
 * rest on top gives the same pixels as drawing everything (tests/test_live.py compares the two in Chromium).
 */
export class KeptBitmap {
  constructor(paint) {
    this.paint = paint;
    this.canvas = null;
    this.key = null;
    this.draws = 0;  // times the bitmap was drawn
  }

  copyOnto(ctx, key, width, height, ratio) {
    const target = ctx.canvas;
    const full = `${key}|${target.width}|${target.height}|${ratio}`;
    if (full !== this.key) {
      if (!this.canvas) this.canvas = document.createElement("canvas");
      this.canvas.width = target.width;  // (a new size clears the bitmap)
      this.canvas.height = target.height;
      const own = this.canvas.getContext("2d");
      own.setTransform(ratio, 0, 0, ratio, 0, 0);
      own.clearRect(0, 0, width, height);
      this.paint(own, width, height);
      this.key = full;
      this.draws += 1;
    }
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalCompositeOperation = "copy";
    ctx.drawImage(this.canvas, 0, 0);
    ctx.restore();
  }
}

const STYLE = `
.scara-live, .scara-replay { font: 15px/1.4 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #1d1d1d;
  max-width: 1180px; outline: none; }
.scara-live-status { padding: 8px 12px; border-radius: 6px; border-left: 8px solid #9e9e9e; background: #f5f5f5;
  margin-bottom: 8px; height: 84px; overflow-y: auto; contain: strict; }
.scara-live[data-fit="narrow"] .scara-live-status { height: 108px; }
.scara-live[data-fit="narrower"] .scara-live-status { height: 132px; }
.scara-live[data-fit="narrowest"] .scara-live-status { height: 200px; }
.scara-live-headline { font-size: 17px; font-weight: 600; }
.scara-live-details { font-size: 13px; color: #444; }
.scara-verdict-safe { border-left-color: #1a7f37; background: #e8f5e9; }
.scara-verdict-safe .scara-live-headline { color: #1a7f37; }
.scara-verdict-touching { border-left-color: #c62828; background: #ffebee; }
.scara-verdict-touching .scara-live-headline { color: #b71c1c; }
.scara-verdict-stopped { border-left-color: #b35900; background: #fff3e0; }
.scara-verdict-stopped .scara-live-headline { color: #8a4500; }
.scara-verdict-rejected { border-left-color: #5f6368; background: #eceff1; }
.scara-verdict-rejected .scara-live-headline { color: #37474f; }
.scara-live *, .scara-replay * { box-sizing: border-box; }
.scara-live-main { display: flex; flex-wrap: wrap; gap: 10px; }
.scara-live-scene { flex: 3 1 460px; height: 460px; min-width: 320px; border: 1px solid #ddd; border-radius: 6px;
  overflow: hidden; touch-action: none; }
.scara-live-scene canvas { display: block; }
.scara-live-side { flex: 2 1 320px; min-width: 280px; height: 460px; }
.scara-live-curve { width: 100%; height: 100%; display: block; border: 1px solid #ddd; border-radius: 6px; }
.scara-live-hint { font-size: 13px; color: #555; margin: 4px 2px; }
.scara-live-key { display: flex; flex-wrap: wrap; gap: 4px 16px; font-size: 13px; margin: 6px 2px; }
.scara-live-key-entry { display: inline-flex; align-items: center; gap: 6px; }
.scara-live-swatch { display: inline-block; width: 14px; height: 14px; border-radius: 3px; flex: none; }
.scara-live-controls { display: flex; flex-wrap: wrap; gap: 8px 32px; margin-top: 6px; }
.scara-live-column { display: flex; flex-direction: column; gap: 4px; }
.scara-live-heading { font-weight: 600; margin-bottom: 2px; }
.scara-live-row { display: flex; align-items: center; gap: 8px; }
.scara-live-row > span:first-child { min-width: 140px; }
.scara-live-row > span.scara-live-swatch { min-width: 0; }
.scara-live-row input[type=number] { width: 84px; height: 24px; font-size: 14px; contain: strict; }
.scara-live-row input[type=range] { width: 150px; }
.scara-live-obstacle { cursor: pointer; padding: 1px 4px; border-radius: 4px; }
.scara-live-selected { background: #fff3c4; }
.scara-live button { font-size: 14px; padding: 3px 10px; }
.scara-replay-scene { height: 420px; border: 1px solid #ddd; border-radius: 6px; overflow: hidden; }
.scara-replay-bar { display: flex; align-items: center; gap: 10px; margin-top: 6px; }
.scara-replay-bar input[type=range] { flex: 1; }
.scara-replay-time { font-variant-numeric: tabular-nums; min-width: 150px; }
`;

export function ensureStyle() {
  if (document.getElementById("scara-live-style")) return;
  const style = document.createElement("style");
  style.id = "scara-live-style";
  style.textContent = STYLE;
  document.head.append(style);
}
