// The explorer's 2D-canvas projection (js/src/flat3d.js) and its picking (js/src/obstacles.js), by
// identities: a point on the pointer's ray projects back to the pointer, the ray meets a plane on it, the
// camera sits where it was put, and the hand's grab finds the ball or the cone drawn under it.
// Run: node --test tests/js/
import assert from "node:assert/strict";
import { test } from "node:test";

import { Camera, Painter, convexHull, insideHull, intersectPlane } from "../../js/src/flat3d.js";
import { CONE_LIFT, Obstacles } from "../../js/src/obstacles.js";

const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

function camera() {
  const c = Camera.lookingFrom([1.25, -1.55, 1.05], [0.15, 0.3, 0.1]);
  c.setSize(692, 458);
  return c;
}

test("the camera stands where it was put, looking at its target", () => {
  const c = camera();
  [1.25, -1.55, 1.05].forEach((v, k) => close(c.position[k], v, 1e-12, `position[${k}]`));
  const centre = c.project([0.15, 0.3, 0.1]);
  close(centre.x, 346, 1e-9, "target x");
  close(centre.y, 229, 1e-9, "target y");
  close(centre.depth, Math.hypot(1.1, -1.85, 0.95), 1e-12, "target depth");
  // the axes are orthonormal and up leans to +z
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  for (const [a, b] of [[c.forward, c.right], [c.forward, c.up], [c.right, c.up]]) close(dot(a, b), 0, 1e-12, "orthogonal");
  for (const a of [c.forward, c.right, c.up]) close(dot(a, a), 1, 1e-12, "unit");
  assert.ok(c.up[2] > 0);
  assert.ok(c.project([0, 0, 1]).y < c.project([0, 0, 0]).y, "higher points are higher on the screen");
});

test("a picture narrower than minAspect sees the width a minAspect picture sees; a wider one is as without it", () => {
  const H = 460, fov = 35, minAspect = 1.25;
  const at = (w, options) => {
    const c = Camera.lookingFrom([1.25, -1.55, 1.05], [0.15, 0.3, 0.1], options);
    c.setSize(w, H);
    return c;
  };
  const vertical = H / 2 / Math.tan((fov * Math.PI) / 180 / 2);  // the focal length of a vertical field of view
  close(at(702, { minAspect }).focal, vertical, 1e-9, "wide: unchanged");
  close(at(702, {}).focal, vertical, 1e-9, "without minAspect");
  close(at(388, {}).focal, vertical, 1e-9, "without minAspect, narrow: unchanged (its sides cut)");
  const wide = at(minAspect * H, {});
  const narrow = at(388, { minAspect });
  // a point at the wide picture's left edge is at the narrow one's left edge: the same horizontal field
  const { origin, direction } = wide.ray(0, H / 2);
  const p = origin.map((o, k) => o + 3 * direction[k]);
  close(narrow.project(p).x, 0, 1e-9, "left edge");
  close(narrow.project(wide.target).x, 388 / 2, 1e-9, "centre");
  // and the pointer's ray still projects back to the pointer in the narrow picture
  for (const [x, y] of [[10, 20], [200, 300]]) {
    const r = narrow.ray(x, y);
    const q = narrow.project(r.origin.map((o, k) => o + 2 * r.direction[k]));
    close(q.x, x, 1e-9, "ray x");
    close(q.y, y, 1e-9, "ray y");
  }
});

test("a point on the pointer's ray projects back to the pointer", () => {
  const c = camera();
  for (const [x, y] of [[0, 0], [346, 229], [600, 40], [13, 450]]) {
    const { origin, direction } = c.ray(x, y);
    for (const t of [0.5, 2, 7]) {
      const q = c.project(origin.map((o, k) => o + t * direction[k]));
      close(q.x, x, 1e-9, "x");
      close(q.y, y, 1e-9, "y");
      close(q.depth, t * (direction[0] * c.forward[0] + direction[1] * c.forward[1] + direction[2] * c.forward[2]), 1e-9, "depth");
    }
  }
});

test("the ray meets a plane at a point of that plane under the pointer; none behind the eye", () => {
  const c = camera();
  const p = [0.58, 0.8, 0.2];
  for (const normal of [[0, 0, 1], [0.6, -0.8, 0]]) {
    const at = intersectPlane(c.ray(400, 300), normal, p);
    const off = (at[0] - p[0]) * normal[0] + (at[1] - p[1]) * normal[1] + (at[2] - p[2]) * normal[2];
    close(off, 0, 1e-12, "on the plane");
    const q = c.project(at);
    close(q.x, 400, 1e-9, "under the pointer x");
    close(q.y, 300, 1e-9, "under the pointer y");
  }
  // a horizontal plane above the eye, seen looking down: the ray never meets it ahead
  assert.equal(intersectPlane(c.ray(346, 400), [0, 0, 1], [0, 0, 5]), null);
  assert.equal(intersectPlane({ origin: [0, 0, 1], direction: [1, 0, 0] }, [0, 0, 1], [0, 0, 0]), null);
});

test("orbiting keeps the distance to the target and the floor behind", () => {
  const c = camera();
  const d = c.distance;
  c.orbit(120, -900);  // far down: the elevation stops above the floor
  close(Math.hypot(...c.position.map((v, k) => v - c.target[k])), d, 1e-12, "distance");
  assert.ok(c.position[2] > c.target[2], "above the target");
  close(c.elevation, c.minElevation, 1e-12, "clamped");
});

test("a convex hull holds the points inside it and not those outside", () => {
  const pts = [{ x: 0, y: 0 }, { x: 4, y: 0 }, { x: 4, y: 3 }, { x: 0, y: 3 }, { x: 2, y: 1 }];
  const hull = convexHull(pts);
  assert.equal(hull.length, 4);
  assert.ok(insideHull(hull, 2, 1));
  assert.ok(!insideHull(hull, 5, 1));
  assert.ok(insideHull(hull, 4.5, 1, 1), "within the margin");
  assert.ok(insideHull(hull.slice().reverse(), 1, 2), "either winding");
});

test("a grab takes the ball or the height cone drawn under the pointer, the nearer when two overlap", () => {
  const c = camera();
  const painter = new Painter(c);
  const obstacles = new Obstacles();
  const scene = [[0.898, 0.397, 0.248], [0.58, 0.8, 0.2], [-0.58, 0.4, 0]];
  obstacles.paint(painter, scene, 0.2, -1);
  scene.forEach((p, i) => {
    const ball = c.project(p);
    assert.deepEqual(obstacles.pick(ball.x, ball.y), { index: i, mode: "xy" });
    const cone = c.project([p[0], p[1], p[2] + CONE_LIFT]);
    assert.deepEqual(obstacles.pick(cone.x, cone.y), { index: i, mode: "z" });
    assert.deepEqual(obstacles.screen(i, "handle"), { x: cone.x, y: cone.y });
  });
  assert.equal(obstacles.pick(5, 5), null, "the background");
  // two obstacles on one line of sight: the nearer is taken
  const eye = c.position;
  const far = [0.3, 0.3, 0.1];
  const near = far.map((v, k) => v + 0.4 * (eye[k] - v));
  obstacles.paint(painter, [far, near], 0.2, -1);
  const q = c.project(far);
  assert.deepEqual(obstacles.pick(q.x, q.y), { index: 1, mode: "xy" });
});
