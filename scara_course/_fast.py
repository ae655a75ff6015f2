"""Placeholder for the numba backend (issue 6): reports it unavailable for now."""


def available() -> bool:
    return False
