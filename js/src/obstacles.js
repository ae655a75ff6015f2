// The explorer's obstacles on the 2D canvas (flat3d.js): each one a lit ball, its sphere of influence ρ0
// (pale, with its outline and equator), a dashed stem down to a ring on the floor, a height cone above it
// and its label. The hand grabs the ball (to slide it on the plane at its height) or the cone (to change
// its height): ``pick`` finds which on the screen, nearest the eye first.
import { obstacleColor } from "./common.js";
import { insideHull } from "./flat3d.js";

export const BALL_RADIUS = 0.028;
export const CONE_LIFT = 0.075;  // the height cone's centre above the ball's
const CONE_RADIUS = 0.02;
const CONE_HEIGHT = 0.05;
const LABEL_LIFT = 0.14;
const SELECTED_SCALE = 1.35;
const GRAB_MARGIN = 4;  // px: a grab this close to a ball's or a cone's outline takes it

export class Obstacles {
  constructor() {
    this.handles = [];  // per obstacle {ball: {x, y, r, depth}, cone: hull, coneCentre: {x, y, depth}}
  }

  /** Add obstacles (their centres ``obstacles``, influence ``rho0``, ``selected`` index or -1) to ``painter``. */
  paint(painter, obstacles, rho0, selected) {
    this.handles = obstacles.map((p, i) => {
      const color = obstacleColor(i);
      const isSelected = i === selected;
      painter.sphere(p, rho0, color);
      painter.lines([[p[0], p[1], 0], p], { color, width: 1.5, dash: [5, 4], layer: 1 });
      painter.ring([p[0], p[1], 0.001], 0.024, color, { width: 2.5 });
      const ball = painter.ball(p, BALL_RADIUS * (isSelected ? SELECTED_SCALE : 1), color,
        { halo: isSelected ? "rgba(255, 213, 74, 0.75)" : null });
      const top = [p[0], p[1], p[2] + CONE_LIFT];
      const cone = painter.cone(top, CONE_RADIUS, CONE_HEIGHT, color);
      painter.label([p[0], p[1], p[2] + LABEL_LIFT], `b${i + 1}`, color);
      return { ball, cone, coneCentre: painter.camera.project(top) };
    });
  }

  /** The obstacle handle under the screen point (x, y), the nearest the eye: {index, mode: "xy" | "z"} or null. */
  pick(x, y) {
    let best = null;
    this.handles.forEach(({ ball, cone, coneCentre }, index) => {
      if (ball && Math.hypot(x - ball.x, y - ball.y) <= Math.max(ball.r, 6) + GRAB_MARGIN) {
        if (!best || ball.depth < best.depth) best = { index, mode: "xy", depth: ball.depth };
      }
      if (cone && insideHull(cone, x, y, GRAB_MARGIN)) {
        if (!best || coneCentre.depth < best.depth) best = { index, mode: "z", depth: coneCentre.depth };
      }
    });
    return best && { index: best.index, mode: best.mode };
  }

  /** Where obstacle i's ball ("ball") or height cone ("handle") is drawn (canvas CSS pixels). */
  screen(i, which = "ball") {
    const h = this.handles[i];
    if (!h) return null;
    return which === "ball" ? { x: h.ball.x, y: h.ball.y } : { x: h.coneCentre.x, y: h.coneCentre.y };
  }
}
