"""Every public function and method has a numpydoc docstring naming its parameters.

As python-control does: parse each docstring with ``numpydoc.docscrape`` and compare the
names in its Parameters section with the signature. The modules are
found by walking the package, so plotting, widgets, the command line and checks join the
list when they land (private ``_modules`` are skipped).
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import inspect
import pathlib
import pkgutil
import warnings

import pytest
from numpydoc.docscrape import ClassDoc, FunctionDoc

import scara_course

CORE = [
    "arm.symbolic",
    "arm.kinematics",
    "planning.fields",
    "planning.planner",
    "planning.plans",
    "planning.scenarios",
    "planning.settings",
    "motion.trajectory",
    "arm.geometry",
    "errors",
]
# every public module of the package, so plotting, widgets, cli, checks, ... join as they land
PRESENT = sorted(
    info.name.removeprefix("scara_course.")
    for info in pkgutil.walk_packages(scara_course.__path__, "scara_course.")
    if not any(part.startswith("_") for part in info.name.split("."))
)


def _public_callables():
    """(label, object, owner class or None) for every public function, class and method."""
    found = []
    for module_name in PRESENT:
        module = importlib.import_module(f"scara_course.{module_name}")
        names = getattr(module, "__all__", [n for n in vars(module) if not n.startswith("_")])
        for name in names:
            obj = getattr(module, name)
            home = getattr(obj, "__module__", None) or ""
            if home != module.__name__ and not home.startswith(module.__name__ + "."):
                continue  # re-exported from elsewhere: checked in its own module (a package's submodules are its own)
            if inspect.isfunction(inspect.unwrap(obj)):  # functools.cache hides a function
                found.append((f"{module_name}.{name}", inspect.unwrap(obj), None))
            elif inspect.isclass(obj):
                found.append((f"{module_name}.{name}", obj, None))
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(member, (staticmethod, classmethod)):
                        member = member.__func__
                    if isinstance(member, (property, functools.cached_property)):
                        found.append((f"{module_name}.{name}.{attr}", member, obj))
                    elif inspect.isfunction(inspect.unwrap(member)):
                        found.append((f"{module_name}.{name}.{attr}", inspect.unwrap(member), obj))
    return found


CALLABLES = _public_callables()


def _signature_parameters(func, owner) -> list[str]:
    names = []
    for i, param in enumerate(inspect.signature(func).parameters.values()):
        if i == 0 and owner is not None and param.name in ("self", "cls"):
            continue
        prefix = {inspect.Parameter.VAR_POSITIONAL: "*", inspect.Parameter.VAR_KEYWORD: "**"}.get(param.kind, "")
        names.append(prefix + param.name)
    return names


def _documented(section) -> set[str]:
    names = set()
    for entry in section:
        for name in entry.name.split(","):
            names.add(name.strip())
    return names


def _documented_by_bases(cls) -> set[str]:
    """The fields a dataclass inherits from a base that documents them, when its docstring names that base."""
    doc, names = inspect.getdoc(cls) or "", set()
    for base in cls.__mro__[1:]:
        if dataclasses.is_dataclass(base) and f":class:`{base.__name__}`" in doc.replace(f"~{base.__module__}.", ""):
            fields = {f.name for f in dataclasses.fields(base)}
            names |= fields & _documented(ClassDoc(base, config={"show_class_members": False})["Attributes"])
    return names


def _constructor_parameters(cls) -> list[str]:
    if dataclasses.is_dataclass(cls):
        return [f.name for f in dataclasses.fields(cls) if f.init and not f.name.startswith("_")]
    init = cls.__dict__.get("__init__")
    return _signature_parameters(init, cls) if init is not None else []


def test_the_module_list_is_not_empty():
    assert set(CORE) <= set(PRESENT)
    assert len(CALLABLES) > 50


@pytest.mark.parametrize(("label", "obj", "owner"), CALLABLES, ids=[c[0] for c in CALLABLES])
def test_numpydoc_docstring_names_every_parameter(label, obj, owner):
    doc = inspect.getdoc(obj)
    assert doc, f"{label} has no docstring"
    if isinstance(obj, (property, functools.cached_property)):
        return  # an attribute: a docstring, no parameters
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # numpydoc warns on unknown sections and malformed ones
        parsed = ClassDoc(obj, config={"show_class_members": False}) if inspect.isclass(obj) else FunctionDoc(obj)
    assert parsed["Summary"], f"{label}: no one-line summary"
    if inspect.isclass(obj):
        expected = _constructor_parameters(obj)
        if not expected or issubclass(obj, BaseException):
            return
        # a user-built class documents its arguments; a result class its attributes (or names the base
        # class that documents those it inherits)
        documented = _documented(parsed["Parameters"]) | _documented(parsed["Attributes"]) | _documented_by_bases(obj)
    else:
        expected = _signature_parameters(obj, owner)
        documented = _documented(parsed["Parameters"])
    assert "" not in documented, f"{label}: a malformed Parameters entry (a name list ending in a comma?)"
    missing = [name for name in expected if name not in documented and name.lstrip("*") not in documented]
    assert not missing, f"{label}: Parameters section does not name {missing}"
    extra = sorted(documented - set(expected) - {n.lstrip("*") for n in expected}) if not inspect.isclass(obj) else []
    assert not extra, f"{label}: Parameters section names {extra}, which the signature does not have"


def _control_characters(text: str) -> list[str]:
    """'line N: CHAR' for each control character but the newline (a TAB or CR inside a raw docstring
    reaches Sphinx, MathJax and ``help()`` as is: ``\\Delta<TAB>heta_1`` rendered as garbage once)."""
    return [
        f"line {number}: {char!r}"
        for number, line in enumerate(text.split("\n"), start=1)
        for char in line
        if ord(char) < 32 or ord(char) == 127
    ]


def test_a_tab_in_a_raw_docstring_is_found():
    # the line kinematics.py had (commit 74021ed): r"...", where "\t" was typed as a TAB
    assert _control_characters('    r"""\\Delta\theta_1\r\n"""') == ["line 1: '\\t'", "line 1: '\\r'"]
    assert _control_characters('    r"""\\Delta\\theta_1"""\n') == []


def test_no_source_file_holds_a_control_character():
    package = pathlib.Path(scara_course.__file__).parent
    sources = sorted(p for p in package.rglob("*") if p.suffix in {".py", ".mjs", ".js"})
    assert len(sources) > 80  # the Python modules, planner.mjs, kinematics.mjs and the bundles
    found = {str(p.relative_to(package)): _control_characters(p.read_text(encoding="utf-8"))[:5] for p in sources}
    assert not {name: chars for name, chars in found.items() if chars}
