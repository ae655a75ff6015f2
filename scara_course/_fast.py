"""The compiled backend (the ``fast`` extra): the descent loop of :mod:`._descent`, compiled by numba.

Nothing is re-written for numba. :func:`kernel` compiles the helpers :mod:`._descent` calls
(the generated ``*_scalar`` kinematics and the force formulas of :mod:`.fields`), then
rebuilds :func:`._descent.descend` and :func:`._descent.descend_many` from their own code
objects with globals in which those helpers are the compiled ones, and compiles them too.
The paths are therefore identical to the pure-Python loop's, bit for bit (tested).

Compilation (several seconds) is cached on disk with numba's ``cache=True``, in
``__pycache__`` next to :mod:`._descent` or in ``NUMBA_CACHE_DIR``; a later process loads
the machine code instead of compiling it. The cached function's name carries a hash of the
helpers' source, because numba itself only notices edits to the file of the cached
function. Where no cache directory is writable the kernel is compiled in memory instead.

numba is imported on first use, not with the package: ``import scara_course`` stays quick,
and without numba (or with a broken one) ``backend="auto"`` quietly runs the Python loop.
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import types

import numpy as np

from . import _descent
from .fields import make_field
from .settings import DescentSettings

__all__ = ["available", "cache_enabled", "kernel", "unavailable_reason"]

_state: dict = {}


def _import_numba():
    """numba, or None (remembering why) if it cannot be imported."""
    if "numba" not in _state:
        try:
            import numba
        except Exception as exc:  # a broken install is as good as none
            _state["numba"] = None
            _state["reason"] = f"numba cannot be imported ({type(exc).__name__}: {exc})"
        else:
            _state["numba"] = numba
            _state["reason"] = ""
    return _state["numba"]


def available() -> bool:
    """True when numba can be imported (the kernel itself compiles on first use)."""
    return _import_numba() is not None


def unavailable_reason() -> str:
    """Why :func:`available` is False (empty when it is True)."""
    _import_numba()
    return _state["reason"]


def _source_hash() -> str:
    """A short hash of the source of descend, descend_many and every helper they call."""
    digest = hashlib.sha256()
    for func in [getattr(_descent, name) for name in _descent.HELPERS] + [_descent.descend, _descent.descend_many]:
        try:
            digest.update(inspect.getsource(func).encode())
        except (OSError, TypeError):  # no source file: fall back to the bytecode
            digest.update(func.__code__.co_code)
    return digest.hexdigest()[:12]


def _rebuild(func, namespace: dict, salt: str):
    """func's code with the given globals, renamed so that numba's cache sees the salt."""
    clone = types.FunctionType(func.__code__, namespace, func.__name__, func.__defaults__)
    clone.__qualname__ = f"{func.__qualname__}_{salt}"
    return clone


def _jit(numba, func, cache: bool):
    """numba.njit(func), cached on disk when a cache directory is writable."""
    if cache:
        try:
            return numba.njit(cache=True)(func), True
        except (RuntimeError, OSError):  # "cannot cache function ...: no locator available"
            pass
    return numba.njit(func), False


@functools.cache
def _compiled(goal_aware: bool = False):
    numba = _import_numba()
    if numba is None:
        raise ImportError(unavailable_reason())
    namespace = dict(vars(_descent), GOAL_AWARE=goal_aware)  # a constant to numba: the other branch is gone
    for name in _descent.HELPERS:
        # compiled inline into the callers (and so into their cache): no cache of their own
        namespace[name] = numba.njit(getattr(_descent, name))
    salt = _source_hash() + ("_goal_aware" if goal_aware else "")
    # descend is compiled into descend_many, the one entry point, and cached with it. Its name carries
    # the variant too: two cached libraries that define one symbol name resolve to whichever loaded
    # first, so a process that loaded the classic kernel ran the goal-aware one with classic's descend
    namespace["descend"] = numba.njit(_rebuild(_descent.descend, namespace, "goal_aware" if goal_aware else ""))
    many, cached = _jit(numba, _rebuild(_descent.descend_many, namespace, salt), True)
    _warm_up(many, goal_aware)
    return many, cached


def _warm_up(many, goal_aware: bool) -> None:
    """Compile (or load from the cache) with the argument types the planner passes.

    The arguments come from the planner's own constructor, :func:`._descent.kernel_inputs`,
    on a one-obstacle field with floating control points (so every branch of the loop is
    typed as the planner will call it).
    """
    field_ = make_field((0.0, 0.5, 0.1), ((0.6, 0.6, 0.1),), control_points="links",
                        repulsion="goal-aware" if goal_aware else "classic")
    settings = DescentSettings(max_iters=2)
    ints = np.zeros(1, dtype=np.int64)
    paths = np.zeros((1, 3 * (settings.max_iters + 1)))
    paths[0, :3] = (0.0, 0.4, 0.1)
    many(ints.copy(), ints.copy(), ints.copy(), paths, *_descent.kernel_inputs([field_], settings, True))


def kernel(goal_aware: bool = False):
    """The compiled :func:`._descent.descend_many` (compiled or loaded from the cache on first call).

    Parameters
    ----------
    goal_aware : bool
        The variant with goal-aware repulsion (:func:`._descent.variant`), compiled apart.

    Raises
    ------
    ImportError
        numba is not available.
    Exception
        Whatever numba raised if it could not compile the loop; :func:`available` is False
        from then on, with the reason in :func:`unavailable_reason`.
    """
    try:
        return _compiled(bool(goal_aware))[0]
    except ImportError:
        raise
    except Exception as exc:
        _state["numba"] = None
        _state["reason"] = f"numba could not compile the descent loop ({type(exc).__name__}: {exc})"
        raise


def cache_enabled() -> bool:
    """Whether the compiled kernel is cached on disk (False when no cache directory is writable)."""
    return _compiled()[1]
