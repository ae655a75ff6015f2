"""Moved to :mod:`scara_course.course._guard`; this path warns and goes after one term."""

import sys
import warnings

from .course import _guard as _moved

warnings.warn("scara_course._guard moved to scara_course.course._guard", DeprecationWarning, stacklevel=2)
sys.modules[__name__] = _moved
