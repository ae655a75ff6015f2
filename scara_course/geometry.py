"""Distances between points and segments (broadcasting numpy).

The arm's body is four segments (see :meth:`scara_course.Scara.body_points`); a point
obstacle's distance to the body is its distance to the nearest of them.
"""

from __future__ import annotations

import numpy as np

__all__ = ["body_distances", "closest_on_segment"]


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
        The body polyline of :meth:`Scara.body_points`.
    obstacles : array_like, shape (M, 3)

    Returns
    -------
    ndarray, shape (..., 4, M)
        Segment order: column, link1, link2, quill.
    """
    pts = np.asarray(body_points, dtype=float)
    obs = np.asarray(obstacles, dtype=float)
    a = pts[..., :-1, None, :]
    b = pts[..., 1:, None, :]
    _, nearest = closest_on_segment(obs, a, b)
    return np.linalg.norm(nearest - obs, axis=-1)
