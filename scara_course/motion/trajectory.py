r"""Joint-space trajectories.

The report animates the arm along a *cycloidal* profile between two configurations,

.. math:: q(\tau) = q_0 + (q_1 - q_0)\left(\tau - \frac{\sin 2\pi\tau}{2\pi}\right),
          \quad \tau \in [0, 1],

whose velocity and acceleration vanish at both ends, so the arm starts and stops smoothly.
"""

from __future__ import annotations

import numpy as np

from .._validation import validate_configuration, validate_int

__all__ = ["cycloidal"]


def cycloidal(q0, q1, n: int) -> np.ndarray:
    """Sample the cycloidal trajectory from q0 to q1 at n evenly spaced times.

    Parameters
    ----------
    q0, q1 : array_like, shape (3,)
        Start and end configurations.
    n : int
        Number of samples (>= 2), the end points included.

    Returns
    -------
    ndarray, shape (n, 3)
    """
    start = validate_configuration(q0, "q0", allow_batch=False)
    end = validate_configuration(q1, "q1", allow_batch=False)
    n = validate_int(n, "n", low=2, high=10_000_000)
    tau = np.linspace(0.0, 1.0, n)[:, None]
    return start + (end - start) * (tau - np.sin(2.0 * np.pi * tau) / (2.0 * np.pi))
