"""The public interface: every exported name exists, is documented (help() shows a docstring
and a signature), and is in the type stub; errors are the documented classes."""
import inspect
import re
from pathlib import Path

import polycone

STUB = (Path(polycone.__file__).parent / "__init__.pyi").read_text()


def test_exports_exist_and_are_documented():
    for name in polycone.__all__:
        obj = getattr(polycone, name)
        if name == "cdd":
            assert inspect.ismodule(obj) and obj.__doc__
            continue
        assert obj.__doc__ and len(obj.__doc__.strip()) > 10, name


def test_stub_covers_the_exports():
    declared = set(re.findall(r"^(?:class|def) (\w+)", STUB, re.M)) | set(re.findall(r"^(\w+):", STUB, re.M))
    for name in polycone.__all__:
        if name != "cdd":
            assert name in declared, f"{name} is missing from __init__.pyi"
    # and every public method of Cone and Scene is in the stub
    for cls in (polycone.Cone, polycone.Scene, polycone.ConeUnion):
        for member in dir(cls):
            if not member.startswith("_"):
                assert re.search(rf"def {member}\b", STUB), f"{cls.__name__}.{member} is missing from __init__.pyi"


def test_help_shows_signatures_and_arguments():
    doc = polycone.Cone.from_face.__doc__
    assert "from_face(rows" in doc and "rationalize" in doc and "max_rays" in doc
    assert "method" in polycone.Cone.is_nonzero.__doc__
    assert "analyze" in polycone.analyze.__doc__ or "report" in polycone.analyze.__doc__
    assert polycone.__version__ and re.match(r"\d+\.\d+\.\d+", polycone.__version__)


def test_error_classes():
    assert issubclass(polycone.InputError, ValueError)
    assert issubclass(polycone.ParseError, polycone.InputError)
    assert issubclass(polycone.LimitError, RuntimeError)
    assert polycone.InputError.__module__ == "polycone" and polycone.InputError.__name__ == "InputError"


def test_numpy_is_optional():
    # the module neither imports nor needs numpy: lists work without it
    import subprocess
    import sys

    code = ("import sys, polycone; assert 'numpy' not in sys.modules, 'numpy imported';"
            "assert polycone.Cone.from_face([[1, 0], [0, 1]]).rays == [[-1, 0], [0, -1]];"
            "assert polycone.analyze({'polycone': 1, 'space': 'planar', 'contacts': []})['dof'] == 3;"
            "assert 'numpy' not in sys.modules")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
