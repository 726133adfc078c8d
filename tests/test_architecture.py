"""The layers' direction, read from the imports (docs/architecture.md): studies compute data, the
faces (plots, writers, report, explorer, command line) draw and write it.

No module of a computing package may import a face, statically (``import``, ``from ... import``,
absolute or relative, at any depth of the module) or by name (``importlib.import_module`` /
``__import__`` with a literal name), so that a notebook can use a study's data without matplotlib
and a figure's look never reaches into a study.
"""
from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

import rollplane

SOURCE = Path(rollplane.__file__).resolve().parent
# the packages that compute data (their every module, recursively)
COMPUTING = ("studies", "linear", "ride", "synthesis")
# the faces and the drawing library itself; a name is forbidden with everything below it
FACES = ("rollplane.plots", "rollplane.writers", "rollplane.report", "rollplane.explore",
         "rollplane.cli", "rollplane.outputs", "rollplane.calibration_report", "matplotlib")


def _module_name(path, root):
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _package(path, root):
    name = _module_name(path, root)
    return name if path.name == "__init__.py" else name.rpartition(".")[0]


def _absolute(package, name, level):
    """The absolute module name of ``from <level dots><name> import`` in ``package``."""
    if level == 0:
        return name
    base = package.split(".")
    if level > 1:
        base = base[:-(level - 1)]
    return ".".join(base + ([name] if name else []))


def imported_names(path, root=SOURCE):
    """``(line, names, statement)`` of every import in the file at ``path``: the absolute names
    it may bring in (``from package import name`` may import the module ``package.name``) and
    the statement in words."""
    tree = ast.parse(path.read_text(), filename=str(path))
    package = _package(path, root)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(node.lineno, [alias.name], f"import {alias.name}") for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            module = _absolute(package, node.module or "", node.level)
            names = [alias.name for alias in node.names]
            found.append((node.lineno, [module] + [f"{module}.{name}" for name in names],
                          f"from {module} import {', '.join(names)}"))
        elif isinstance(node, ast.Call):
            func = node.func
            called = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
            if called in ("import_module", "__import__") and node.args \
                    and isinstance(node.args[0], ast.Constant) \
                    and isinstance(node.args[0].value, str):
                name = node.args[0].value
                level = len(name) - len(name.lstrip("."))
                module = _absolute(package, name.lstrip("."), level)
                found.append((node.lineno, [module], f"{called}({name!r}) = {module}"))
    return found


def _is_face(module):
    return any(module == face or module.startswith(face + ".") for face in FACES)


def violations(paths, root=SOURCE):
    """``"<module>:<line>: <import statement>"`` for every import of a face in ``paths`` (files
    of the package folder ``root``)."""
    out = []
    for path in paths:
        for line, names, statement in imported_names(path, root):
            if any(_is_face(name) for name in names):
                out.append(f"{_module_name(path, root)}:{line}: {statement}")
    return sorted(out)


def computing_modules():
    return sorted(p for package in COMPUTING for p in (SOURCE / package).rglob("*.py"))


def test_the_computing_packages_exist():
    # the rule below would pass vacuously on a renamed or empty package
    for package in COMPUTING:
        assert (SOURCE / package / "__init__.py").is_file(), package
    assert len(computing_modules()) >= 20


def test_no_computing_module_imports_a_face():
    found = violations(computing_modules())
    assert not found, "studies compute data, the faces draw it (docs/architecture.md):\n" + \
        "\n".join(found)


def test_importing_the_studies_loads_no_face():
    # what a notebook that wants the data only gets: no matplotlib, no writer, no server
    modules = ["rollplane"] + [f"rollplane.{p.relative_to(SOURCE).with_suffix('').as_posix()}"
                               .replace("/", ".").removesuffix(".__init__")
                               for p in computing_modules()]
    code = ("import json, sys\n" + "".join(f"import {m}\n" for m in modules)
            + "print(json.dumps(sorted(sys.modules)))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=600)   # a hang guard only
    assert run.returncode == 0, run.stderr
    loaded = json.loads(run.stdout.strip().splitlines()[-1])
    faces = [m for m in loaded if _is_face(m) or m.split(".")[0] in ("panel", "bokeh")]
    assert faces == [], faces


@pytest.mark.parametrize("source, expected", [
    ("from ..plots import save_figure\n", "rollplane.plots"),
    ("from .. import plots\n", "from rollplane import plots"),
    ("from .. import report as r\n", "from rollplane import report"),
    ("import rollplane.cli\n", "rollplane.cli"),
    ("def f():\n    from ..writers.reproduce import write_reproduction\n",
     "rollplane.writers.reproduce"),
    ("import importlib\nm = importlib.import_module('rollplane.plots.reproduce')\n",
     "rollplane.plots.reproduce"),
    ("from importlib import import_module\nm = import_module('..explore', __package__)\n",
     "rollplane.explore"),
    ("import matplotlib.pyplot as plt\n", "matplotlib.pyplot"),
])
def test_the_check_finds_every_form_of_import(tmp_path, source, expected):
    # a stand-in module at rollplane/studies/probe.py, read as the real ones are
    folder = tmp_path / "rollplane" / "studies"
    folder.mkdir(parents=True)
    probe = folder / "probe.py"
    probe.write_text(source)
    found = violations([probe], root=tmp_path / "rollplane")
    assert len(found) == 1 and found[0].startswith("rollplane.studies.probe:"), found
    assert expected in found[0], found


def test_data_layer_names_are_not_faces(tmp_path):
    folder = tmp_path / "rollplane" / "studies"
    folder.mkdir(parents=True)
    probe = folder / "probe.py"
    probe.write_text("from ..labels import damper_label\nfrom ..results import write_result\n"
                     "from . import paper_study\nimport rollplane.plotsmith\n")
    assert violations([probe], root=tmp_path / "rollplane") == []
