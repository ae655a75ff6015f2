"""The compiled backend (the ``fast`` extra): the descent loop of :mod:`._descent`, compiled by numba.

Nothing is re-written for numba. :func:`kernel` walks the code of
:func:`._descent.descend_many` and finds every Python function it calls, and every function
those call (the inner :func:`._descent.descend`, the generated ``*_scalar`` kinematics, the
force formulas of :mod:`.fields`): there is no list of helpers to keep. Each function is
rebuilt from its own code object with globals in which its callees are the compiled ones,
and compiled. The paths are therefore identical to the pure-Python loop's, bit for bit
(tested).

Variants are cloned code, not a runtime flag
    The goal-aware loop is the same code with the global :data:`._descent.GOAL_AWARE` set,
    which numba folds as a constant, so the classic loop carries no goal-aware branch at all.
    A runtime flag (the flag passed in ``gains`` and tested where the global is) would give
    one kernel instead of two, but it was measured (``benchmarks/bench_variants.py``, both
    kernels in one process, interleaved): the classic loop runs 1.2 to 1.4 times slower with
    the flag (1.28x on the report's origins plan and 1.19x with links in the committed run,
    1.35x and 1.26x in an earlier one), and the goal-aware loop is no faster (1.02x). The
    classic loop is the one the course runs most, so the variants stay cloned. (Origins
    versus links, and ``plan`` versus ``plan_many``, are not compiled apart: ``links`` is a
    runtime flag in ``gains``, and both planners call the one batched kernel.)

The on-disk cache, and why it is keyed and checked
    Compilation (several seconds) is cached by numba (``cache=True``, in ``__pycache__``
    next to :mod:`._descent` or in ``NUMBA_CACHE_DIR``); a later process loads the machine
    code. numba itself keys a cached function on its qualified name and the time stamp of
    its own file, so it would miss an edit to a helper in another file, and it knows nothing
    of the constants a clone was given. Worse, the symbols inside a cached library are named
    after each function's qualified name and a counter that restarts in every process: two
    clones compiled in two processes can define the same symbol, and a process that loads
    both links the second library's calls to the first one's code (issue 21: the goal-aware
    plan answered with the classic loop, depending on which process filled the cache).

    So every clone's qualified name carries :func:`cache_key`: a hash of the code of every
    function compiled in (the code objects themselves: bytecode, constants, names), every
    global value they read (the variant's constants among them) and the code that clones
    and compiles them. Two libraries that can define the same symbol then hold the
    same code. And after loading, :func:`kernel` runs a canary: 150 steps of four small
    problems (origins and links, in the obstacles' influence) on both backends, compared bit
    for bit (about 20 ms). A kernel loaded from the cache that disagrees is dropped from the
    cache and compiled afresh, with a :class:`~scara_course.errors.CompiledKernelWarning`;
    a freshly compiled kernel that disagrees makes numba count as unavailable.
    Where no cache directory is writable the kernel is compiled in memory instead.

numba is imported on first use, not with the package: ``import scara_course`` stays quick,
and without numba (or with a broken one) ``backend="auto"`` quietly runs the Python loop.
"""

from __future__ import annotations

import builtins
import dis
import functools
import hashlib
import types
import warnings

import numpy as np

from .._validation import _caller_stacklevel
from ..errors import CompiledKernelWarning
from . import _descent
from .fields import make_field
from .settings import DescentSettings

__all__ = ["available", "cache_enabled", "cache_key", "compiled_functions", "kernel", "unavailable_reason"]

_state: dict = {}
_PLAIN = (bool, int, float, complex, str, bytes, type(None))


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


# -- what is compiled in ------------------------------------------------------------------------
def _global_reads(code: types.CodeType):
    """(name, attribute or None) for every global the code (and its nested code) reads."""
    found = []
    stack = [code]
    while stack:
        code = stack.pop()
        instructions = list(dis.get_instructions(code))
        for i, ins in enumerate(instructions):
            if ins.opname in ("LOAD_GLOBAL", "LOAD_NAME"):
                after = instructions[i + 1] if i + 1 < len(instructions) else None
                attribute = after.argval if after is not None and after.opname in ("LOAD_ATTR", "LOAD_METHOD") else None
                found.append((ins.argval, attribute))
        stack.extend(c for c in code.co_consts if isinstance(c, types.CodeType))
    return found


def _describe(value) -> str:
    """A stable text for a global value compiled in (no memory addresses)."""
    if isinstance(value, _PLAIN):
        return f"{type(value).__name__}:{value!r}"
    if isinstance(value, tuple) and all(isinstance(v, _PLAIN) for v in value):
        return f"tuple:{value!r}"
    if isinstance(value, types.ModuleType):
        return f"module:{value.__name__}"
    name = getattr(value, "__qualname__", None) or getattr(value, "__name__", None)
    if name is not None:
        return f"{type(value).__name__}:{getattr(value, '__module__', '')}.{name}"
    raise TypeError(
        f"the compiled loop reads a global of type {type(value).__name__} ({value!r}), "
        f"which the cache key cannot describe"
    )


class _Tree(types.SimpleNamespace):
    """The functions reached from a root (callees first), with the globals each reads."""


def _tree(root: types.FunctionType, overrides: dict) -> _Tree:
    """Every Python function root reaches through its globals, callees before callers.

    ``overrides`` replace globals of root's module (for root and every function of that
    module), as :func:`kernel` sets :data:`._descent.GOAL_AWARE`.
    """
    order: list = []
    reads: dict = {}
    namespaces: dict = {}

    def visit(func, path):
        if func in namespaces:
            return
        if func in path:
            raise TypeError(f"{func.__qualname__} calls itself: the compiled loop rebuilds no recursive function")
        if func.__closure__:
            raise TypeError(f"{func.__qualname__} is a closure: the compiled loop can only rebuild plain functions")
        namespace = dict(func.__globals__)
        if func.__globals__ is root.__globals__:
            namespace.update(overrides)
        seen = []
        for name, attribute in _global_reads(func.__code__):
            if name in namespace:
                value = namespace[name]
            elif hasattr(builtins, name):
                value = getattr(builtins, name)
            else:
                raise NameError(f"{func.__qualname__} reads the global {name!r}, which is not defined")
            if isinstance(value, types.FunctionType):
                visit(value, (*path, func))
                seen.append((name, value))
            elif isinstance(value, types.ModuleType) and attribute is not None:
                inner = getattr(value, attribute, None)
                if isinstance(inner, types.FunctionType):
                    raise TypeError(
                        f"{func.__qualname__} calls {name}.{attribute}, a Python function reached "
                        f"through its module: import it by name, so that the compiled loop compiles it"
                    )
                seen.append((f"{name}.{attribute}", inner if inner is not None else value))
            else:
                seen.append((name, value))
        namespaces[func] = namespace
        reads[func] = seen
        order.append(func)

    visit(root, ())
    return _Tree(order=order, reads=reads, namespaces=namespaces, root=root)


def _code_text(code: types.CodeType) -> str:
    """The code object as compiled (bytecode, constants, names), not the file as it is now."""
    consts = [_code_text(c) if isinstance(c, types.CodeType) else f"{type(c).__name__}:{c!r}" for c in code.co_consts]
    return f"{code.co_code.hex()}|{consts}|{code.co_names}|{code.co_varnames}|{code.co_argcount}"


def _key(tree: _Tree) -> str:
    digest = hashlib.sha256()
    for recipe in (_build, _jit):  # how the clones are built and compiled
        digest.update(_code_text(recipe.__code__).encode())
    for func in tree.order:
        digest.update(f"\0{func.__module__}.{func.__qualname__}\0{_code_text(func.__code__)}".encode())
        digest.update(repr(func.__defaults__).encode())
        for name, value in tree.reads[func]:
            if isinstance(value, types.FunctionType):
                value = f"function:{value.__module__}.{value.__qualname__}"
            else:
                value = _describe(value)
            digest.update(f"\0{name}={value}".encode())
    return digest.hexdigest()[:16]


def _variant_tree(goal_aware: bool) -> _Tree:
    # a constant to numba: the other branch is gone
    return _tree(_descent.descend_many, {"GOAL_AWARE": bool(goal_aware)})


def compiled_functions(goal_aware: bool = False) -> list[str]:
    """The qualified names of every function compiled into the kernel, callees first.

    Parameters
    ----------
    goal_aware : bool
        Which variant (:func:`kernel`).
    """
    return [f"{func.__module__}.{func.__qualname__}" for func in _variant_tree(goal_aware).order]


def cache_key(goal_aware: bool = False) -> str:
    """The hash that names a variant's compiled kernel (and every symbol in it) in numba's cache.

    It covers the code of every function compiled in (:func:`compiled_functions`), every
    global value they read, among them the variant's constants, and the code that clones
    and compiles them.

    Parameters
    ----------
    goal_aware : bool
        Which variant (:func:`kernel`).
    """
    return _key(_variant_tree(goal_aware))


# -- compiling --------------------------------------------------------------------------------
def _jit(numba, func, cache: bool):
    """numba.njit(func), cached on disk when a cache directory is writable."""
    if cache:
        try:
            return numba.njit(cache=True)(func), True
        except (RuntimeError, OSError):  # "cannot cache function ...: no locator available"
            pass
    return numba.njit(func), False


def _build(numba, tree: _Tree, salt: str, cache: bool):
    """Clone and compile every function of the tree; the root cached on disk if it can be."""
    compiled: dict = {}
    for func in tree.order:
        namespace = tree.namespaces[func]
        for name, value in tree.reads[func]:
            if isinstance(value, types.FunctionType):
                namespace[name] = compiled[value]
        clone = types.FunctionType(func.__code__, namespace, func.__name__, func.__defaults__)
        # the salt names the cache entry and every symbol of the library, so that no two
        # libraries holding different code define the same symbol (see the module docstring)
        clone.__qualname__ = f"{func.__qualname__}_{salt}"
        if func is tree.root:
            return _jit(numba, clone, cache)
        # compiled into the root's library (and so into its cache): no cache of their own
        compiled[func] = numba.njit(clone)
    raise AssertionError("the root is the last function of the tree")


@functools.cache
def _compiled(goal_aware: bool = False):
    numba = _import_numba()
    if numba is None:
        raise ImportError(unavailable_reason())
    tree = _variant_tree(goal_aware)
    key = _key(tree)
    many, cached = _build(numba, tree, key, True)
    wrong = _run_canary(many, goal_aware)  # the first call: loads the cached library, or compiles
    if wrong is None:
        return many, cached
    if not sum(many.stats.cache_hits.values()):
        raise RuntimeError(f"numba's compiled descent loop disagrees with the Python loop ({wrong})")
    # a cached library holding other code than this variant's: drop it, and compile afresh under
    # another name (the dropped library's symbols stay loaded in this process); the next process
    # compiles it again under its own name, and caches it
    many._cache.flush()
    variant = "goal-aware" if goal_aware else "classic"
    warnings.warn(
        f"numba's cache held a compiled {variant} descent loop that disagrees with the Python loop "
        f"({wrong}); it was dropped from the cache and compiled again",
        CompiledKernelWarning,
        stacklevel=_caller_stacklevel(),
    )
    many, _ = _build(numba, _variant_tree(goal_aware), key + "_recompiled", False)
    wrong = _run_canary(many, goal_aware)
    if wrong is not None:
        raise RuntimeError(f"numba's compiled descent loop disagrees with the Python loop ({wrong})")
    return many, cached


# -- the canary ---------------------------------------------------------------------------------
# 150 steps of two batches of two small problems, starting inside the obstacles' influence,
# so that every force the loop adds (attractive, both repulsions, the links) moves the path
_CANARY_START = (0.3, 0.9, 0.05)
_CANARY_GOAL = (1.2, 0.4, 0.15)
_CANARY_OBSTACLES = ((0.45, 0.5, 0.25), (0.05, 0.75, 0.2), (0.9, 0.6, 0.1))
_CANARY_BATCHES = (
    {"control_points": "origins", "switch_distance": None},
    {"control_points": "links", "switch_distance": 0.3},
)
_CANARY_STEPS = 150


def _canary_inputs(goal_aware: bool, batch: dict, compiled: bool):
    repulsion = "goal-aware" if goal_aware else "classic"
    fields = [
        make_field(goal, _CANARY_OBSTACLES, rho0=0.35, repulsion=repulsion, **batch)
        for goal in (_CANARY_GOAL, (0.9, 1.1, 0.2))
    ]
    settings = DescentSettings(alpha=5e-3, max_iters=_CANARY_STEPS)
    width = 3 * (settings.max_iters + 1)
    count = len(fields)
    if compiled:
        ints = functools.partial(np.zeros, count, dtype=np.int64)
        paths = np.zeros((count, width))
    else:
        ints = functools.partial(list, [0] * count)
        paths = [[0.0] * width for _ in fields]
    for p in range(count):
        paths[p][0:3] = _CANARY_START
    which = np.arange(count, dtype=np.int64) if compiled else list(range(count))
    return which, ints(), ints(), paths, _descent.kernel_inputs(fields, settings, compiled)


def _canary_run(many, goal_aware: bool, compiled: bool):
    """(ks, codes, paths) of the canary's batches under a kernel."""
    out = []
    for batch in _CANARY_BATCHES:
        which, ks, codes, paths, inputs = _canary_inputs(goal_aware, batch, compiled)
        many(which, ks, codes, paths, *inputs)
        out.append(
            (
                [int(k) for k in ks],
                [int(c) for c in codes],
                [np.asarray(paths[p], dtype=float)[: 3 * (int(ks[p]) + 1)] for p in range(len(ks))],
            )
        )
    return out


def _run_canary(many, goal_aware: bool):
    """None if the compiled kernel gives the Python loop's result bit for bit, else what differs."""
    expected = _canary_run(_descent.variant(goal_aware), goal_aware, False)
    got = _canary_run(many, goal_aware, True)
    for batch, (want, have) in zip(_CANARY_BATCHES, zip(expected, got, strict=True), strict=True):
        if want[0] != have[0] or want[1] != have[1]:
            return f"{batch['control_points']}: steps and codes {have[0]}, {have[1]} instead of {want[0]}, {want[1]}"
        for p, (a, b) in enumerate(zip(want[2], have[2], strict=True)):
            if not np.array_equal(a, b):
                row = int(np.flatnonzero((a != b).reshape(-1, 3).any(axis=1))[0])
                return f"{batch['control_points']}: problem {p} leaves the Python path at step {row}"
    return None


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
