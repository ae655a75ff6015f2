// A 3D scene drawn on a 2D canvas: a perspective camera turning around a target, the pointer's ray and
// its meeting with a plane (to grab and drag), and a painter that draws a list of shapes far to near.
// A 2D canvas is rasterised on the CPU straight into the compositor's bitmap (Skia): on a machine
// without a GPU, where WebGL is SwiftShader and each picture is drawn in software and read back, a
// whole picture here costs about what one WebGL pixel costs (README, "What a student sees").
//
// Coordinates: metres, z up (the arm's base frame). Screen: CSS pixels from the canvas's top left.

const DEG = Math.PI / 180;

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => {
  const n = Math.hypot(a[0], a[1], a[2]) || 1;
  return [a[0] / n, a[1] / n, a[2] / n];
};

/**
 * A perspective camera looking at ``target`` from ``distance`` metres, at ``azimuth`` (radians about +z,
 * from +x) and ``elevation`` (radians above the floor), with a vertical field of view ``fov`` (degrees).
 * The elevation stays above the floor (``minElevation``), so that the floor is behind everything on it.
 * A picture narrower than ``minAspect`` times its height (a phone, a narrow notebook) sees as wide a view
 * as a picture of that aspect would, with more above and below, instead of losing its sides.
 */
export class Camera {
  constructor({ target = [0, 0, 0], azimuth = 0, elevation = 0.4, distance = 2, fov = 35, minAspect = 0,
    minElevation = 2 * DEG, maxElevation = 89 * DEG, minDistance = 0.6, maxDistance = 8 } = {}) {
    Object.assign(this, { target: target.slice(), azimuth, elevation, distance, fov, minAspect, minElevation,
      maxElevation, minDistance, maxDistance });
    this.width = 640;
    this.height = 480;
    this.update();
  }

  /** The camera at ``position`` looking at ``target``. */
  static lookingFrom(position, target, options = {}) {
    const v = sub(position, target);
    const distance = Math.hypot(...v);
    return new Camera({ ...options, target, distance, azimuth: Math.atan2(v[1], v[0]), elevation: Math.asin(v[2] / distance) });
  }

  setSize(width, height) {
    this.width = width;
    this.height = height;
    this.update();
  }

  /** Recompute the eye and its axes after a change of the angles, the distance or the size. */
  update() {
    this.elevation = Math.min(Math.max(this.elevation, this.minElevation), this.maxElevation);
    this.distance = Math.min(Math.max(this.distance, this.minDistance), this.maxDistance);
    const ce = Math.cos(this.elevation);
    const toEye = [ce * Math.cos(this.azimuth), ce * Math.sin(this.azimuth), Math.sin(this.elevation)];
    this.position = this.target.map((t, k) => t + this.distance * toEye[k]);
    this.forward = toEye.map((v) => -v);
    this.right = norm(cross(this.forward, [0, 0, 1]));
    this.up = cross(this.right, this.forward);
    // pixels per unit of x / depth: from the vertical field of view, or, in a picture narrower than
    // minAspect, from the horizontal one a picture of minAspect would have
    const span = this.minAspect > 0 ? Math.min(this.height, this.width / this.minAspect) : this.height;
    this.focal = span / 2 / Math.tan((this.fov * DEG) / 2);
    this.version = (this.version || 0) + 1;
  }

  /** The point p on the screen: {x, y} (CSS pixels), its depth along the view (m), pixels per metre there. */
  project(p) {
    const v = [p[0] - this.position[0], p[1] - this.position[1], p[2] - this.position[2]];
    const depth = dot(v, this.forward);
    const scale = this.focal / Math.max(depth, 1e-6);
    return { x: this.width / 2 + scale * dot(v, this.right), y: this.height / 2 - scale * dot(v, this.up), depth, scale };
  }

  /** The ray from the eye through the screen point (x, y): {origin, direction} (a unit vector). */
  ray(x, y) {
    const u = (x - this.width / 2) / this.focal;
    const w = (this.height / 2 - y) / this.focal;
    const direction = norm(this.forward.map((f, k) => f + u * this.right[k] + w * this.up[k]));
    return { origin: this.position.slice(), direction };
  }

  /** Turn around the target as a hand drags by (dx, dy) pixels (a drag across the height: a full turn). */
  orbit(dx, dy) {
    this.azimuth -= (2 * Math.PI * dx) / this.height;
    this.elevation += (2 * Math.PI * dy) / this.height;
    this.update();
  }

  zoom(factor) {
    this.distance *= factor;
    this.update();
  }
}

/** Where ``ray`` meets the plane through ``point`` with normal ``normal`` (null: parallel, or behind the eye). */
export function intersectPlane(ray, normal, point) {
  const denominator = dot(ray.direction, normal);
  if (Math.abs(denominator) < 1e-9) return null;
  const t = dot(sub(point, ray.origin), normal) / denominator;
  if (!(t > 0)) return null;
  return ray.origin.map((o, k) => o + t * ray.direction[k]);
}

// -- colours ---------------------------------------------------------------------------------------------
const shades = new Map();

/** ``css`` (#rrggbb) moved towards white (f > 0) or black (f < 0) by |f|, as an rgb() string (cached). */
export function shade(css, f, alpha = 1) {
  const key = `${css}|${f}|${alpha}`;
  let out = shades.get(key);
  if (out) return out;
  const n = parseInt(css.slice(1), 16);
  const rgb = [(n >> 16) & 255, (n >> 8) & 255, n & 255].map((c) => Math.round(f >= 0 ? c + (255 - c) * f : c * (1 + f)));
  out = alpha < 1 ? `rgba(${rgb.join(",")},${alpha})` : `rgb(${rgb.join(",")})`;
  shades.set(key, out);
  return out;
}

// -- the painter -----------------------------------------------------------------------------------------
/**
 * Layers, drawn in this order; inside each layer, shapes far to near. BACKDROP: the marks on the floor
 * that do not change while the camera stays (a view may keep them as a bitmap: common.js's KeptBitmap).
 */
export const BACKDROP = -1;
export const FLOOR = 0;
export const SCENE = 1;
export const OVERLAY = 2;

/**
 * A draw list for one picture: each shape is projected when it is added and drawn by ``paint`` back to
 * front (the painter's algorithm: a shape's depth is that of its centre, so that two long shapes that
 * cross may be drawn in the wrong order; the arm's joints, drawn as balls, hide where its links meet).
 */
/** The colour of the arms' shadows on the floor. */
export const SHADOW = "rgba(60, 64, 67, 0.13)";

export class Painter {
  constructor(camera) {
    this.camera = camera;
    this.items = [];
  }

  clear() {
    this.items.length = 0;
  }

  push(depth, draw, layer = SCENE) {
    this.items.push({ depth, draw, layer });
  }

  paint(ctx) {
    this.items.sort((a, b) => a.layer - b.layer || b.depth - a.depth);
    for (const item of this.items) item.draw(ctx);
    return this.items.length;
  }

  /** Straight lines (pairs of points, flat [a, b, a, b, ...]) stroked in one path. */
  lines(points, { color, width = 1, dash = null, layer = FLOOR }) {
    const projected = points.map((p) => this.camera.project(p));
    let depth = 0;
    for (const q of projected) depth += q.depth / projected.length;
    this.push(depth, (ctx) => {
      ctx.beginPath();
      for (let i = 0; i + 1 < projected.length; i += 2) {
        if (projected[i].depth <= 0 || projected[i + 1].depth <= 0) continue;
        ctx.moveTo(projected[i].x, projected[i].y);
        ctx.lineTo(projected[i + 1].x, projected[i + 1].y);
      }
      stroke(ctx, color, width, dash);
    }, layer);
  }

  /**
   * A polyline through ``points`` ([x, y, z] each, or ``count`` points read by ``at(i)``), drawn in pieces
   * of ``piece`` points, each at its own depth (a path that winds among the arm's links).
   */
  polyline(points, { color, width = 2, piece = 12, layer = SCENE, count = points.length, at = (i) => points[i] }) {
    if (count < 2) return;
    const projected = new Array(count);
    for (let i = 0; i < count; i++) projected[i] = this.camera.project(at(i));
    for (let from = 0; from < count - 1; from += piece) {
      const to = Math.min(from + piece, count - 1);
      const depth = (projected[from].depth + projected[to].depth) / 2;
      this.push(depth, (ctx) => {
        ctx.beginPath();
        ctx.moveTo(projected[from].x, projected[from].y);
        for (let i = from + 1; i <= to; i++) ctx.lineTo(projected[i].x, projected[i].y);
        ctx.lineJoin = "round";
        stroke(ctx, color, width, null, "round");
      }, layer);
    }
  }

  /** A cylinder of ``radius`` from a to b, as a round-capped stroke: a darker rim, its colour, a highlight. */
  tube(a, b, radius, color) {
    const pa = this.camera.project(a), pb = this.camera.project(b);
    if (pa.depth <= 0 || pb.depth <= 0) return;
    const w = Math.max(2 * radius * (pa.scale + pb.scale) / 2, 1.5);
    this.push((pa.depth + pb.depth) / 2, (ctx) => {
      ctx.lineCap = "round";
      ctx.beginPath();
      ctx.moveTo(pa.x, pa.y);
      ctx.lineTo(pb.x, pb.y);
      ctx.strokeStyle = shade(color, -0.4);
      ctx.lineWidth = w + 2;
      ctx.stroke();
      ctx.strokeStyle = color;
      ctx.lineWidth = w;
      ctx.stroke();
      // the highlight: a thin stroke on the side facing up the screen (the light comes from above)
      let nx = pb.y - pa.y, ny = pa.x - pb.x;
      const l = Math.hypot(nx, ny);
      if (l > 0.5) {
        nx /= l;
        ny /= l;
        if (ny > 0) { nx = -nx; ny = -ny; }
      } else {
        nx = -0.7;
        ny = -0.7;
      }
      const o = 0.22 * w;
      ctx.beginPath();
      ctx.moveTo(pa.x + o * nx, pa.y + o * ny);
      ctx.lineTo(pb.x + o * nx, pb.y + o * ny);
      ctx.strokeStyle = shade(color, 0.45);
      ctx.lineWidth = Math.max(0.3 * w, 1);
      ctx.stroke();
    });
  }

  /** The shadow on the floor (z = 0) of a chain of points, as a soft grey band ``width`` metres wide. */
  shadow(points, width, layer = FLOOR) {
    const projected = points.map((p) => this.camera.project([p[0], p[1], 0]));
    const depth = projected.reduce((sum, q) => sum + q.depth, 0) / projected.length;
    const w = Math.max(width * this.camera.project([points[0][0], points[0][1], 0]).scale, 2);
    this.push(depth, (ctx) => {
      ctx.beginPath();
      projected.forEach((q, i) => (i ? ctx.lineTo(q.x, q.y) : ctx.moveTo(q.x, q.y)));
      ctx.lineJoin = "round";
      stroke(ctx, SHADOW, w, null, "round");
    }, layer);
  }

  /** A ball of ``radius`` at p, lit from the upper left (a radial gradient); ``halo``: a glow around it. */
  ball(p, radius, color, { halo = null, outline = true } = {}) {
    const q = this.camera.project(p);
    if (q.depth <= 0) return;
    const r = Math.max(radius * q.scale, 1.5);
    this.push(q.depth, (ctx) => {
      if (halo) {
        ctx.beginPath();
        ctx.arc(q.x, q.y, r * 1.7, 0, 2 * Math.PI);
        ctx.fillStyle = halo;
        ctx.fill();
      }
      const g = ctx.createRadialGradient(q.x - 0.35 * r, q.y - 0.4 * r, 0.1 * r, q.x, q.y, r);
      g.addColorStop(0, shade(color, 0.65));
      g.addColorStop(0.55, color);
      g.addColorStop(1, shade(color, -0.45));
      ctx.beginPath();
      ctx.arc(q.x, q.y, r, 0, 2 * Math.PI);
      ctx.fillStyle = g;
      ctx.fill();
      if (outline) {
        ctx.strokeStyle = shade(color, -0.55);
        ctx.lineWidth = 1;
        ctx.stroke();
      }
    });
    return { ...q, r };
  }

  /**
   * A translucent sphere of ``radius`` at c: its outline as the eye sees it (the circle where the lines of
   * sight graze it, drawn as a circle of the projected radius), filled pale, and its equator (z = c's).
   */
  sphere(c, radius, color, { fill = 0.1, equator = true } = {}) {
    const q = this.camera.project(c);
    if (q.depth <= radius) return;
    const r = radius * q.scale;
    const ring = equator ? circlePoints(c, radius, 40).map((p) => this.camera.project(p)) : null;
    this.push(q.depth, (ctx) => {
      ctx.beginPath();
      ctx.arc(q.x, q.y, r, 0, 2 * Math.PI);
      ctx.fillStyle = shade(color, 0, fill);
      ctx.fill();
      stroke(ctx, shade(color, 0.1, 0.75), 1.5);
      if (ring) {
        ctx.beginPath();
        ring.forEach((p, i) => (i ? ctx.lineTo(p.x, p.y) : ctx.moveTo(p.x, p.y)));
        ctx.closePath();
        stroke(ctx, shade(color, 0.2, 0.6), 1);
      }
    });
  }

  /** A circle of ``radius`` about c in the plane z = c's (e.g. an obstacle's foot on the floor). */
  ring(c, radius, color, { width = 2, layer = FLOOR } = {}) {
    const ring = circlePoints(c, radius, 24).map((p) => this.camera.project(p));
    const depth = this.camera.project(c).depth;
    this.push(depth, (ctx) => {
      ctx.beginPath();
      ring.forEach((p, i) => (i ? ctx.lineTo(p.x, p.y) : ctx.moveTo(p.x, p.y)));
      ctx.closePath();
      stroke(ctx, color, width);
    }, layer);
  }

  /**
   * An upright cone (base of ``radius`` at c - height / 2, apex at c + height / 2): its outline on the screen
   * (the convex hull of the base circle and the apex), shaded left to right. Returns that outline.
   */
  cone(c, radius, height, color) {
    const base = circlePoints([c[0], c[1], c[2] - height / 2], radius, 16).map((p) => this.camera.project(p));
    const apex = this.camera.project([c[0], c[1], c[2] + height / 2]);
    const q = this.camera.project(c);
    if (q.depth <= 0) return null;
    const hull = convexHull([...base, apex]);
    this.push(q.depth, (ctx) => {
      let left = Infinity, right = -Infinity;
      for (const p of hull) { left = Math.min(left, p.x); right = Math.max(right, p.x); }
      const g = ctx.createLinearGradient(left, 0, right, 0);
      g.addColorStop(0, shade(color, 0.45));
      g.addColorStop(0.45, color);
      g.addColorStop(1, shade(color, -0.4));
      ctx.beginPath();
      hull.forEach((p, i) => (i ? ctx.lineTo(p.x, p.y) : ctx.moveTo(p.x, p.y)));
      ctx.closePath();
      ctx.fillStyle = g;
      ctx.fill();
      stroke(ctx, shade(color, -0.5), 1);
    });
    return hull;
  }

  /** Text at p, on top of the scene, with a white rim. */
  label(p, text, color, { font = "bold 15px sans-serif" } = {}) {
    const q = this.camera.project(p);
    if (q.depth <= 0) return;
    this.push(q.depth, (ctx) => {
      ctx.font = font;
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.lineJoin = "round";
      ctx.lineWidth = 4;
      ctx.strokeStyle = "white";
      ctx.strokeText(text, q.x, q.y);
      ctx.fillStyle = color;
      ctx.fillText(text, q.x, q.y);
    }, OVERLAY);
  }
}

function stroke(ctx, color, width, dash = null, cap = "butt") {
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.lineCap = cap;
  if (dash) ctx.setLineDash(dash);
  ctx.stroke();
  if (dash) ctx.setLineDash([]);
}

/** ``count`` points of the circle of ``radius`` about c in the plane z = c's. */
export function circlePoints(c, radius, count) {
  return Array.from({ length: count }, (_, i) => {
    const a = (2 * Math.PI * i) / count;
    return [c[0] + radius * Math.cos(a), c[1] + radius * Math.sin(a), c[2]];
  });
}

/** The convex hull of screen points {x, y} (Andrew's monotone chain), counter-clockwise on the screen. */
export function convexHull(points) {
  const p = points.slice().sort((a, b) => a.x - b.x || a.y - b.y);
  if (p.length < 3) return p;
  const turn = (o, a, b) => (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  const lower = [], upper = [];
  for (const q of p) {
    while (lower.length >= 2 && turn(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
    lower.push(q);
  }
  for (let i = p.length - 1; i >= 0; i--) {
    const q = p[i];
    while (upper.length >= 2 && turn(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

/** Whether the screen point (x, y) lies inside the convex polygon ``hull`` (either winding) or within ``margin`` px of it. */
export function insideHull(hull, x, y, margin = 0) {
  if (!hull || hull.length < 3) return false;
  let sign = 0;
  for (let i = 0; i < hull.length; i++) {
    const a = hull[i], b = hull[(i + 1) % hull.length];
    const ex = b.x - a.x, ey = b.y - a.y;
    const s = (ex * (y - a.y) - ey * (x - a.x)) / (Math.hypot(ex, ey) || 1);  // signed distance to the edge
    if (Math.abs(s) <= margin) continue;
    const side = Math.sign(s);
    if (sign === 0) sign = side;
    else if (side !== sign) return false;
  }
  return true;
}

/**
 * Turn ``camera`` when the hand drags on ``canvas`` where ``grab(event)`` took nothing, and zoom with the
 * wheel; ``changed()`` after each change. Returns {enabled} (false: the hand holds something else).
 */
export function orbitControls(camera, canvas, changed) {
  const control = { enabled: true };
  let last = null;
  canvas.addEventListener("pointerdown", (event) => {
    if (!control.enabled || event.button !== 0) return;
    last = { x: event.clientX, y: event.clientY, id: event.pointerId };
    canvas.setPointerCapture(event.pointerId);
  });
  canvas.addEventListener("pointermove", (event) => {
    if (!last || event.pointerId !== last.id || !control.enabled) return;
    camera.orbit(event.clientX - last.x, event.clientY - last.y);
    last.x = event.clientX;
    last.y = event.clientY;
    changed();
  });
  const end = (event) => {
    if (last && event.pointerId === last.id) last = null;
  };
  canvas.addEventListener("pointerup", end);
  canvas.addEventListener("pointercancel", end);
  canvas.addEventListener("wheel", (event) => {
    event.preventDefault();
    camera.zoom(event.deltaY > 0 ? 1.08 : 1 / 1.08);
    changed();
  }, { passive: false });
  return control;
}
