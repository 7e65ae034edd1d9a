"""The compiled modules' type stubs (_core.pyi) name what the modules hold: a binding
added, renamed or removed without its stub fails here."""

import ast
import importlib
import inspect
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "catkin_ws" / "src"


def stub_names(path: Path) -> dict[str, set[str]]:
    """{"": module-level names, class name: its member names} of a .pyi file."""
    tree = ast.parse(path.read_text())
    names: dict[str, set[str]] = {"": set()}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names[""].add(node.name)
            # Methods and properties, and attributes a class declares (read-write fields).
            names[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id
                for n in node.body
                if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)
            }
        elif isinstance(node, ast.FunctionDef):
            names[""].add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[""].add(node.target.id)
    return names


def module_names(module) -> dict[str, set[str]]:
    names: dict[str, set[str]] = {"": set()}
    for name, value in vars(module).items():
        if name.startswith("_"):
            continue
        names[""].add(name)
        if inspect.isclass(value):
            names[name] = {
                k for k in vars(value) if not k.startswith("_") or k in ("__init__", "__len__")
            }
    return names


@pytest.mark.parametrize("package", ["hip_planner", "hip_costmap", "husky_sim"])
def test_the_stub_names_every_binding(package):
    stub = stub_names(SRC / package / "src" / package / "_core.pyi")
    real = module_names(importlib.import_module(f"{package}._core"))
    assert stub[""] == real[""]
    for cls, members in real.items():
        if cls:
            # pybind11 gives every class an __init__ (a read-only struct's raises).
            assert stub[cls] | {"__init__"} == members | {"__init__"}, cls
