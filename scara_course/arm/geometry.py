"""Distances between points and segments: one scalar kernel and its broadcasting numpy twins.

The arm's body is four segments (see :meth:`scara_course.Scara.body_points`); a point
obstacle's distance to the body is its distance to the nearest of them. With sizes, the body
is four capsules of radius ``Scara.link_radius`` round those segments and an obstacle a sphere;
their *surface distance* is the segment-to-centre distance minus both radii (the nearest points
lie on the line between the segment's nearest point and the centre, so the segment maths is all
there is).

The closest-point maths has one home, :func:`closest_on_segment_scalar`, on plain floats: the
descent loop (:mod:`scara_course.planning._descent`, compiled by numba as it stands) calls it.
:func:`closest_on_segment` and :func:`body_distances` are the same formula broadcast over
arrays, for the plots, the clearances and the other planners; a test holds both equal to the
scalar kernel.
"""

from __future__ import annotations

import itertools
import math
from math import sqrt

import numpy as np

from . import _generated as gen
from ._generated import SEGMENTS

__all__ = [
    "SEGMENTS",
    "SEGMENT_LABELS",
    "body_clearance_scalar",
    "body_distances",
    "closest_on_segment",
    "closest_on_segment_scalar",
]

# the body's four segments, in the order of Scara.body_points: names (from the derivation) and labels;
# the "links" of control_points="links" are these four (the column and the quill included)
SEGMENT_LABELS = tuple(name.replace("link", "link ") for name in SEGMENTS)


def closest_on_segment_scalar(ax, ay, az, bx, by, bz, px, py, pz):
    r"""Fraction s, distance and offset (nearest point - p) of segment ab's point nearest to p.

    Plain floats in, plain floats out, so that numba compiles it inside the descent loop.

    .. math:: s = \operatorname{clip}\left(\frac{(p - a)\cdot(b - a)}{\lVert b - a\rVert^2}, 0, 1\right)

    Parameters
    ----------
    ax, ay, az, bx, by, bz : float
        The segment's ends a and b.
    px, py, pz : float
        The point p.

    Returns
    -------
    (s, distance, ox, oy, oz) : tuple of float
        A degenerate segment (a == b, e.g. the quill fully retracted) gives s = 0, its first end.
    """
    dx = bx - ax
    dy = by - ay
    dz = bz - az
    dd = dx * dx + dy * dy + dz * dz
    s = 0.0
    if dd > 0.0:
        s = ((px - ax) * dx + (py - ay) * dy + (pz - az) * dz) / dd
        if s < 0.0:
            s = 0.0
        elif s > 1.0:
            s = 1.0
    ox = ax + s * dx - px
    oy = ay + s * dy - py
    oz = az + s * dz - pz
    return s, sqrt(ox * ox + oy * oy + oz * oz), ox, oy, oz


def body_clearance_scalar(q, params, obstacles, radii=0.0) -> float:
    """Smallest surface distance from the body at one configuration to any obstacle, on plain floats.

    :func:`body_distances` for a single configuration, minus the radii, minimised: a sampling
    planner's validity test and the random walk call it thousands of times, where numpy's
    overhead on (5, 3) arrays would cost several times the arithmetic.

    Parameters
    ----------
    q : ndarray, shape (3,)
    params : (float, float, float)
        The arm's a1, a2, d1 (:attr:`scara_course.Scara.params`).
    obstacles : ndarray, shape (M, 3) or (M, 4)
        Centres (a fourth column is ignored).
    radii : float or ndarray, shape (M,)
        Taken off each obstacle's distance.

    Returns
    -------
    float
        inf without obstacles, NaN if q holds NaN.
    """
    xc, yc, zc, x2, y2, z2, xw, yw, zw, x3, y3, z3 = gen.body_points_scalar(*q.tolist(), *params)
    ends = ((0.0, 0.0, 0.0), (xc, yc, zc), (x2, y2, z2), (xw, yw, zw), (x3, y3, z3))
    radius = [float(radii)] * len(obstacles) if np.ndim(radii) == 0 else np.asarray(radii, dtype=float).tolist()
    gaps = [
        closest_on_segment_scalar(*a, *b, *p)[1] - r
        for p, r in zip(np.asarray(obstacles)[:, :3].tolist(), radius, strict=True)
        for a, b in itertools.pairwise(ends)
    ]
    if not gaps:
        return math.inf
    return math.nan if any(g != g for g in gaps) else min(gaps)


def closest_on_segment(p, a, b):
    """Fraction s in [0, 1] and point a + s (b - a) of segment ab nearest to p.

    Parameters
    ----------
    p, a, b : array_like, shape (..., 3)
        Broadcast against each other.

    Returns
    -------
    s : ndarray, shape (...)
    point : ndarray, shape (..., 3)
    """
    p, a, b = (np.asarray(v, dtype=float) for v in (p, a, b))
    d = b - a
    dd = np.einsum("...i,...i->...", d, d)
    w = np.einsum("...i,...i->...", p - a, d)
    # a degenerate segment (a == b, e.g. the quill fully retracted) is its first end
    s = np.clip(np.divide(w, dd, out=np.zeros(np.broadcast(w, dd).shape), where=dd > 0), 0.0, 1.0)
    return s, a + s[..., None] * d


def body_distances(body_points, obstacles):
    """Distance from each obstacle to each body segment.

    Parameters
    ----------
    body_points : array_like, shape (..., 5, 3)
        The body polyline of :meth:`Scara.body_points` (any polyline of K points works).
    obstacles : array_like, shape (M, 3)

    Returns
    -------
    ndarray, shape (..., 4, M)
        Segment order: column, link1, link2, quill.

    Notes
    -----
    Same answer as :func:`closest_on_segment`, computed one segment and one coordinate at a
    time in preallocated (n, M) buffers: a whole path against hundreds of obstacles would
    otherwise build (n, 4, M, 3) temporaries (hundreds of MB, and ten times slower).
    """
    pts = np.asarray(body_points, dtype=float)
    obs = np.asarray(obstacles, dtype=float).reshape(-1, 3)
    batch, k = pts.shape[:-2], pts.shape[-2]
    pts = pts.reshape(-1, k, 3)
    n, m = len(pts), len(obs)
    out = np.empty((n, k - 1, m))
    s, tmp, acc = np.empty((n, m)), np.empty((n, m)), np.empty((n, m))
    for j in range(k - 1):
        a = pts[:, j]
        d = pts[:, j + 1] - a
        dd = np.einsum("ni,ni->n", d, d)
        # s = clip((p - a).d / d.d, 0, 1); a degenerate segment (a == b) is its first end. Divided, not
        # multiplied by 1 / d.d: a segment of 1e-158 m has a subnormal d.d whose reciprocal overflows,
        # while the quotient stays below |p - a| / |d|
        np.matmul(d, obs.T, out=s)
        s -= np.einsum("ni,ni->n", a, d)[:, None]
        flat = dd <= 0
        np.divide(s, dd[:, None], out=s, where=~flat[:, None])
        s[flat] = 0.0
        np.clip(s, 0.0, 1.0, out=s)
        acc.fill(0.0)
        for c in range(3):
            np.multiply(s, d[:, c, None], out=tmp)
            tmp += a[:, c, None]
            tmp -= obs[None, :, c]
            tmp *= tmp
            acc += tmp
        np.sqrt(acc, out=out[:, j])
    return out.reshape(*batch, k - 1, m)
