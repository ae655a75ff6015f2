"""The student module's old path: :mod:`scara_course.course.student` under the name the notebooks import.

``from scara_course import student`` gives the module itself (one object, so its state is
shared), without a warning: the course's notebooks and solutions use this name.
"""

import sys

from .course import student as _student

sys.modules[__name__] = _student
