"""Moved to :mod:`scara_course.course._answers`; this path warns and goes after one term."""

import sys
import warnings

from .course import _answers as _moved

warnings.warn("scara_course._answers moved to scara_course.course._answers", DeprecationWarning, stacklevel=2)
sys.modules[__name__] = _moved
