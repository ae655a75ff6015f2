"""The checks' old path: :mod:`scara_course.course.checks` under the name the notebooks import.

``from scara_course import checks`` and ``from scara_course.checks import check_x`` give the
package itself (one module object, so its state is shared), without a warning: the course's
notebooks, solutions and assignments use this name.
"""

import sys

from .course import checks as _checks

sys.modules[__name__] = _checks
