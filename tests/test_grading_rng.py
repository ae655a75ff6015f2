"""grading_rng: hidden tests' inputs drawn from the instructor's secret and the question id."""

from __future__ import annotations

import numpy as np
import pytest

from scara_course.course.grading import grading_rng, read_secret
from scara_course.errors import GradingSecretError, InputTypeError, InputValueError

VARIABLE = "SCARA_COURSE_GRADING_SECRET"


@pytest.fixture
def course(tmp_path, monkeypatch):
    """An nbgrader course root with no secret yet, the current folder an assignment inside it."""
    monkeypatch.delenv(VARIABLE, raising=False)
    (tmp_path / "nbgrader_config.py").write_text("c = get_config()\n")
    inside = tmp_path / "source" / "01_fk_ik"
    inside.mkdir(parents=True)
    monkeypatch.chdir(inside)
    return tmp_path


def draws(question_id, **kwargs):
    return grading_rng(question_id, **kwargs).random(8)


def test_same_secret_and_question_draw_the_same_cases(course, monkeypatch):
    monkeypatch.setenv(VARIABLE, "s3cret")
    first = draws("a1-q2")
    assert np.array_equal(first, draws("a1-q2"))
    assert isinstance(grading_rng("a1-q2"), np.random.Generator)


def test_another_question_or_secret_draws_other_cases(course, monkeypatch):
    monkeypatch.setenv(VARIABLE, "s3cret")
    base = draws("a1-q2")
    assert not np.allclose(base, draws("a1-q3"))
    assert not np.allclose(base, draws("a1-q2-tests-edges"))
    monkeypatch.setenv(VARIABLE, "s3cret2")
    assert not np.allclose(base, draws("a1-q2"))


def test_the_file_in_the_course_root_is_read_from_any_folder_below_it(course, monkeypatch):
    (course / ".grading_secret").write_text("from the file\n")
    from_file = draws("a2-q1")
    monkeypatch.setenv(VARIABLE, "from the file")  # trailing whitespace of the file does not count
    assert np.array_equal(from_file, draws("a2-q1"))
    assert read_secret() == b"from the file"


def test_the_environment_variable_wins_over_the_file(course, monkeypatch):
    (course / ".grading_secret").write_text("file")
    monkeypatch.setenv(VARIABLE, "variable")
    assert read_secret() == b"variable"
    monkeypatch.setenv(VARIABLE, "")  # an empty variable is no secret: the file is read
    assert read_secret() == b"file"


def test_an_explicit_course_root_is_used(tmp_path, monkeypatch):
    monkeypatch.delenv(VARIABLE, raising=False)
    (tmp_path / ".grading_secret").write_text("abc")
    monkeypatch.chdir(tmp_path.parent)
    assert read_secret(tmp_path) == b"abc"
    assert np.array_equal(draws("a3-q1", course_root=tmp_path), draws("a3-q1", course_root=tmp_path))


@pytest.mark.parametrize("content", [None, "", "  \n"])
def test_no_secret_says_how_to_set_one(course, content):
    if content is not None:
        (course / ".grading_secret").write_text(content)
    with pytest.raises(GradingSecretError, match=rf"{VARIABLE}.*\.grading_secret"):
        grading_rng("a1-q1")


def test_no_course_root_says_so(tmp_path, monkeypatch):
    monkeypatch.delenv(VARIABLE, raising=False)
    monkeypatch.chdir(tmp_path)
    with pytest.raises(GradingSecretError, match="no nbgrader course root"):
        grading_rng("a1-q1")


def test_a_bad_question_id_is_named(course, monkeypatch):
    monkeypatch.setenv(VARIABLE, "x")
    with pytest.raises(InputTypeError, match="question_id"):
        grading_rng(12)
    with pytest.raises(InputValueError, match="question_id"):
        grading_rng("  ")
