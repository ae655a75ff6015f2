"""The grading process: one clean ``python`` per submitted notebook, run by :mod:`._runner`.

``python -m scara_course.course.grading._child JOB RESULTS`` reads the job (JSON: the cells in the
source notebook's order, each a setup cell, an answer or a test cell, with the source to run) and
appends one JSON line per cell to RESULTS as soon as the cell is done, so a process stopped from
outside still leaves the results of the cells before. Nothing of the student's kernel is here: the
setup and the tests are the instructor's, and each answer runs only if the policy accepts its source.
"""

from __future__ import annotations

import ast
import builtins
import io
import json
import linecache
import re
import resource
import signal
import sys
import time
import traceback

MAGIC = re.compile(r"^\s*[%!].*$", re.M)  # IPython magics and shell lines: the grading process is plain Python


class CellTimeout(BaseException):
    """A cell ran longer than the time limit (a BaseException: the checks' `except Exception` lets it through)."""


class CellCPUTimeout(CellTimeout):
    """A cell used more CPU time than its limit (``cpu_timeout``), however busy the machine."""


class _Capped(io.StringIO):
    def __init__(self, limit: int):
        super().__init__()
        self.limit, self.size = limit, 0

    def write(self, text):
        self.size += len(text)
        room = self.limit - self.tell()
        if room > 0:
            super().write(text[:room])
        return len(text)

    def text(self) -> str:
        value = self.getvalue()
        if self.size > self.limit:
            value += f"\n... {self.size - self.limit:,} more characters not kept ...\n"
        return value


def _on_alarm(signum, frame):
    raise CellTimeout


def _on_cpu_alarm(signum, frame):
    raise CellCPUTimeout


def _error(exc: BaseException, skip_files: tuple) -> dict:
    frames = [f for f in traceback.extract_tb(exc.__traceback__) if f.filename not in skip_files]
    lines = traceback.format_list(frames)
    name = type(exc).__name__
    value = str(exc)
    return {
        "ename": name,
        "evalue": value,
        "traceback": ["Traceback (most recent call last):\n", *lines, f"{name}: {value}"],
    }


def _run(
    code_or_source,
    namespace: dict,
    filename: str,
    timeout: float,
    limit: int,
    *,
    last_value: bool = False,
    cpu_timeout: float = 0,
):
    """Run one cell with its output captured and a time limit (and a CPU-time limit, when ``cpu_timeout``):
    (stdout, stderr, error or None, result)."""
    out, err = _Capped(limit), _Capped(limit)
    result, error = None, None
    old_out, old_err = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = out, err
    signal.setitimer(signal.ITIMER_REAL, timeout)
    if cpu_timeout:
        signal.setitimer(signal.ITIMER_PROF, cpu_timeout)  # this process's CPU time, user and system
    try:
        if isinstance(code_or_source, str):
            tree = ast.parse(MAGIC.sub("", code_or_source), filename=filename)
            tail = None
            if last_value and tree.body and isinstance(tree.body[-1], ast.Expr):
                tail = ast.Expression(tree.body.pop().value)
            exec(compile(tree, filename, "exec"), namespace)
            if tail is not None:
                value = eval(compile(tail, filename, "eval"), namespace)
                result = None if value is None else repr(value)
        else:
            exec(code_or_source, namespace)
    except CellCPUTimeout:
        error = {
            "ename": "CellTimeoutError",
            "evalue": f"the cell used more than {cpu_timeout:g} s of CPU time and was stopped",
            "traceback": [f"CellTimeoutError: the cell used more than {cpu_timeout:g} s of CPU time and was stopped"],
        }
    except CellTimeout:
        error = {
            "ename": "CellTimeoutError",
            "evalue": f"the cell ran longer than {timeout:g} s and was stopped",
            "traceback": [f"CellTimeoutError: the cell ran longer than {timeout:g} s and was stopped"],
        }
    except BaseException as exc:
        error = _error(exc, (__file__,))
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.setitimer(signal.ITIMER_PROF, 0)
        sys.stdout, sys.stderr = old_out, old_err
    return out.text(), err.text(), error, result


def main(job_path: str, results_path: str) -> None:
    from scara_course.course.grading import _policy, _runtime  # imported by `prepare`, after the limits

    with open(job_path, encoding="utf-8") as handle:
        job = json.load(handle)
    timeout, limit = float(job["timeout"]), int(job["max_output"])
    cpu = {"cpu_timeout": float(job.get("cpu_timeout") or 0)}
    signal.signal(signal.SIGALRM, _on_alarm)
    signal.signal(signal.SIGPROF, _on_cpu_alarm)
    results = open(results_path, "a", encoding="utf-8")

    clock = [time.perf_counter(), time.process_time()]

    def emit(record: dict) -> None:
        now, cpu_now = time.perf_counter(), time.process_time()
        record["seconds"], record["cpu_seconds"] = round(now - clock[0], 3), round(cpu_now - clock[1], 3)
        clock[:] = now, cpu_now
        results.write(json.dumps(record) + "\n")
        results.flush()

    guard = _runtime.Guard()
    namespace = {
        "__name__": "__main__",
        "__builtins__": builtins,
        _policy.ATTRIBUTE: guard.attribute,
        _policy.COPY: _runtime.copy_arguments,
    }

    def names_of(kind: str) -> tuple[set, set]:
        names, functions = set(), set()
        for cell in job["cells"]:
            if cell["kind"] != kind:
                continue
            try:
                bound, defs = _policy.top_level_names(ast.parse(MAGIC.sub("", cell["source"])))
            except SyntaxError:
                continue
            names |= bound
            functions |= defs
        return names, functions

    setup_names, _ = names_of("setup")
    test_names, _ = names_of("test")
    own_names, own_functions = names_of("answer")
    work_names, _ = names_of("work")  # never run: an answer that reads one of these is told so
    setup_failed = None
    for cell in job["cells"]:
        kind, cell_id = cell["kind"], cell["id"]
        if kind == "setup":
            out, err, error, _ = _run(cell["source"], namespace, f"<setup {cell_id}>", timeout, limit, **cpu)
            if error is not None:
                setup_failed = setup_failed or (
                    f"the notebook's setup cell {cell_id} failed: {error['ename']}: {error['evalue']}"
                )
            emit({"kind": kind, "id": cell_id, "error": error, "stdout": out, "stderr": err})
        elif kind == "answer":
            record = {"kind": kind, "id": cell_id, "refusals": [], "error": None}
            try:
                allow = _runtime.Allowances.resolve(cell.get("allow", []))
            except ValueError as exc:
                record["refusals"] = [
                    f"{cell_id}: the source notebook's allowances are wrong ({exc}); tell the instructor"
                ]
                emit(record)
                continue
            context = _policy.Context(
                setup=dict(namespace),
                setup_names=frozenset(setup_names),
                test_names=frozenset(test_names),
                own_names=frozenset(own_names),
                own_functions=frozenset(own_functions),
                work_names=frozenset(work_names - own_names - setup_names),
                allow=allow,
            )
            refusals = _policy.check(cell_id, cell["source"], context)
            if refusals:
                record["refusals"] = [str(r) for r in refusals]
                emit(record)
                continue
            filename = f"<answer {cell_id}>"
            linecache.cache[filename] = (len(cell["source"]), None, cell["source"].splitlines(True), filename)
            code = _policy.rewrite(cell["source"], cell_id, guard.site(cell_id, allow), context)
            before = len(guard.refused)
            out, err, error, _ = _run(code, namespace, filename, timeout, limit, **cpu)
            record.update(error=error, stdout=out, stderr=err)
            record["refusals"] = guard.refused[before:]
            emit(record)
        elif kind == "work":
            continue  # the student's own computation, not graded: not run here (its names are known above)
        else:
            before = len(guard.refused)
            if setup_failed:
                out, err, result = "", "", None
                error = {"ename": "GradingSetupError", "evalue": setup_failed, "traceback": [setup_failed]}
            else:
                out, err, error, result = _run(
                    cell["source"], namespace, f"<test {cell_id}>", timeout, limit, last_value=True, **cpu
                )
            refused = guard.refused[before:]
            emit(
                {
                    "kind": kind,
                    "id": cell_id,
                    "stdout": out,
                    "stderr": err,
                    "error": error,
                    "result": result,
                    "refusals": refused,
                }
            )
    results.close()


def prepare() -> None:
    """What a grading process does before its job: its limits, numba hidden, then its imports.

    Run first in a plain grading process (``python -m ...``), and once in the zygote that forks them
    (:mod:`._forkserver`), whose children inherit all three.
    """
    # The library plans in pure Python here: the same path bit for bit as the compiled kernel
    # (tests/test_fast.py), 0.02 s for a test cell's plan of 3,500 steps, where importing numba and
    # loading its cached kernel costs 1.3 s of every grading process that plans. backend="auto" then
    # quietly runs the Python loop; nothing in a grading process asks for backend="numba".
    sys.modules["numba"] = None
    # a runaway answer must not take the machine: 4 GB of address space, no core files
    for limit_name, value in (("RLIMIT_AS", 4 << 30), ("RLIMIT_CORE", 0)):
        try:
            resource.setrlimit(getattr(resource, limit_name), (value, value))
        except (ValueError, OSError, AttributeError):
            pass
    from scara_course.course.grading import _policy, _runtime  # noqa: F401  (after the limits: importing numpy counts)


if __name__ == "__main__":
    prepare()
    main(sys.argv[1], sys.argv[2])
