"""Notebook helpers: the matplotlib backend a course notebook runs with.

The explorer (notebook 09) is nicer with ipympl's interactive figures, but ipympl is an
optional extra (``pip install 'scara-course[lab]'``). :func:`use_interactive_backend`
switches to it when it can be imported and otherwise keeps the static inline backend, so
the notebook runs either way (under nbval too).
"""

from __future__ import annotations

__all__ = ["ipympl_available", "use_interactive_backend"]

INLINE, WIDGET, NO_KERNEL = "inline", "widget", "none"


def ipympl_available() -> bool:
    """True when ipympl can be imported (any failure to import it counts as absent)."""
    try:
        import ipympl  # noqa: F401
    except Exception:  # a broken install (e.g. a version clash) is as good as absent here
        return False
    return True


def use_interactive_backend(*, verbose: bool = True) -> str:
    """Switch matplotlib to ipympl (``%matplotlib widget``) if possible, else to inline.

    Parameters
    ----------
    verbose : bool
        Print one line saying which backend is in use and, when falling back, why.

    Returns
    -------
    str
        ``"widget"`` (interactive figures), ``"inline"`` (static pictures) or ``"none"``
        when not running under IPython (nothing is changed then).
    """
    try:
        from IPython import get_ipython
    except ImportError:
        return NO_KERNEL
    shell = get_ipython()
    if shell is None:
        return NO_KERNEL
    if ipympl_available():
        try:
            shell.run_line_magic("matplotlib", WIDGET)
        except Exception as exc:  # the magic can fail on a frontend without widget support
            reason = f"%matplotlib widget failed ({type(exc).__name__}: {exc})"
        else:
            if verbose:
                print("matplotlib backend: widget (interactive figures, ipympl)")
            return WIDGET
    else:
        reason = "ipympl is not installed (pip install 'scara-course[lab]' for interactive figures)"
    shell.run_line_magic("matplotlib", INLINE)
    if verbose:
        print(f"matplotlib backend: inline (static pictures): {reason}")
    return INLINE
