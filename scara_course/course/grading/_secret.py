"""The instructor's secret and the random inputs of hidden tests drawn from it."""

from __future__ import annotations

import hashlib
import os
import pathlib

import numpy as np

from scara_course.errors import GradingSecretError, InputTypeError, InputValueError

SECRET_VARIABLE = "SCARA_COURSE_GRADING_SECRET"
SECRET_FILE = ".grading_secret"
# nbgrader's course root is the folder that holds this file (assignments/ in the repository)
COURSE_MARKER = "nbgrader_config.py"
# a fixed prefix keeps these seeds apart from any other use of the same secret
_DOMAIN = b"scara-course grading_rng v1\0"


def _course_root(start: pathlib.Path) -> pathlib.Path | None:
    for folder in (start, *start.parents):
        if (folder / COURSE_MARKER).is_file():
            return folder
    return None


def read_secret(course_root: str | os.PathLike | None = None) -> bytes:
    """The instructor's grading secret, as bytes.

    Parameters
    ----------
    course_root : path-like, optional
        The nbgrader course root holding ``.grading_secret``. By default, the first of the current
        folder and its parents that holds ``nbgrader_config.py``.

    Returns
    -------
    bytes
        The value of ``$SCARA_COURSE_GRADING_SECRET`` if it is set and not empty, else the
        content of ``<course root>/.grading_secret`` (surrounding whitespace removed).

    Raises
    ------
    GradingSecretError
        If neither holds a secret; the message says how to set one.
    """
    value = os.environ.get(SECRET_VARIABLE, "").strip()
    if value:
        return value.encode()
    root = pathlib.Path(course_root) if course_root is not None else _course_root(pathlib.Path.cwd())
    where = "no nbgrader course root (a folder holding nbgrader_config.py) above the current folder"
    if root is not None:
        path = root / SECRET_FILE
        where = f"{path} does not exist"
        if path.is_file():
            text = path.read_bytes().strip()
            if text:
                return text
            where = f"{path} is empty"
    raise GradingSecretError(
        f"grading_rng needs the instructor's grading secret and found none ({where}). Set the "
        f"environment variable {SECRET_VARIABLE}, or write a long random string into "
        f"{SECRET_FILE} in the nbgrader course root, e.g. "
        f'python -c "import secrets; print(secrets.token_hex(32))" > {SECRET_FILE}; '
        "keep it out of git and out of every release."
    )


def grading_rng(question_id: str, *, course_root: str | os.PathLike | None = None) -> np.random.Generator:
    """A random generator for a hidden test's inputs, seeded by the instructor's secret.

    The same secret and question id always give the same stream (a regrade draws the same
    cases); another question id, or another secret, gives an unrelated stream. Without the
    secret (it is never released) nobody can know the cases in advance.

    Parameters
    ----------
    question_id : str
        Names the question, e.g. ``"a1-q2"`` (a test cell's grade id may be used as it is).
    course_root : path-like, optional
        Where ``.grading_secret`` lives; see :func:`read_secret`.

    Returns
    -------
    numpy.random.Generator
        Seeded from SHA-256 of the secret and the question id.

    Raises
    ------
    InputTypeError
        If `question_id` is not a string.
    InputValueError
        If `question_id` is empty or only whitespace.
    GradingSecretError
        If no secret is set (see :func:`read_secret`).
    """
    if not isinstance(question_id, str):
        raise InputTypeError(f"question_id must be a str such as 'a1-q2', got {type(question_id).__name__}")
    if not question_id.strip():
        raise InputValueError("question_id must name the question, e.g. 'a1-q2', got an empty string")
    secret = read_secret(course_root)
    digest = hashlib.sha256(_DOMAIN + secret + b"\0" + question_id.encode()).digest()
    return np.random.default_rng(np.random.SeedSequence(int.from_bytes(digest, "big")))
