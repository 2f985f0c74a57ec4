"""The package as a user meets it: what `import dqanim` loads, its stubs and its docstrings."""

import ast
import os
import pathlib
import subprocess
import sys

import dqanim

STUBS = pathlib.Path(dqanim.__file__).with_name("__init__.pyi")


def test_import_loads_no_gl_library_scipy_or_matplotlib():
    code = ("import sys, dqanim; maps = open('/proc/self/maps').read(); "
            "print(sorted(m for m in ('scipy', 'matplotlib', 'IPython') if m in sys.modules)); "
            "print(sorted({l.split('/')[-1] for l in maps.splitlines() if any(g in l for g in "
            "('libGL', 'libEGL', 'libOSMesa', 'libLLVM', 'libgallium', 'swrast'))}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=os.environ, check=True).stdout.splitlines()
    assert out == ["[]", "[]"], out


def stub_names():
    tree = ast.parse(STUBS.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return names


def test_the_stubs_name_every_public_name_and_nothing_else():
    public = set(dqanim.__all__) | {"__version__"}
    declared = stub_names() - {"ArrayLike", "FloatArray", "Path"}
    assert declared == public
    assert set(dqanim.__all__) <= set(dir(dqanim))


def test_the_stubs_methods_exist():
    tree = ast.parse(STUBS.read_text())
    for node in tree.body:
        if not isinstance(node, ast.ClassDef) or node.name.endswith("Error"):
            continue
        cls = getattr(dqanim, node.name)
        for item in node.body:
            if isinstance(item, ast.FunctionDef) and item.name != "__init__":
                assert hasattr(cls, item.name), f"{node.name}.{item.name}"


def test_every_public_function_and_class_has_a_docstring_naming_the_convention():
    for name in dqanim.__all__:
        doc = getattr(dqanim, name).__doc__ or ""
        assert len(doc) > 40, name
    assert "R + ε/2·T·R" in dqanim.DualQuaternion.__doc__
    assert "Hamilton" in dqanim.DualQuaternion.__doc__
    assert "Trditev 5.35" in dqanim.sclerp.__doc__
    assert "Example 2.7" in dqanim.helix.__doc__


def test_errors_are_value_and_runtime_errors():
    assert issubclass(dqanim.Error, ValueError)
    assert issubclass(dqanim.NotGenericError, dqanim.Error)
    assert issubclass(dqanim.RenderError, RuntimeError)
    assert dqanim.Error.__module__ == "dqanim"
