#!/usr/bin/env python3
"""The package as pip users get it: a wheel built from this build directory (no second build
of the project: POLYCONE_BUILD_DIR makes setup.py reuse it), installed into a fresh
`python3 -m venv`, the pytest suite run against the installed package (imported from
outside the source tree, polycone.__file__ checked to lie in the venv), then
`pip uninstall` and a check that nothing of it is left.

usage: check_wheel.py SOURCE_DIR BUILD_DIR WORK_DIR [PYTEST_ARGS...]

The venv is made with --system-site-packages so that it sees Debian's python3-numpy,
python3-pytest and python3-pip (there is no PyPI here); the package itself comes only from
the wheel: the system has no polycone (checked first), and pip installs with --no-index
--no-deps.
"""
import os
import shutil
import subprocess
import sys
import time
import zipfile
from pathlib import Path

source, build, work = (Path(a).resolve() for a in sys.argv[1:4])
pytest_args = sys.argv[4:]
start = time.monotonic()
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)


def fail(message: str) -> None:
    sys.exit("FAIL: " + message)


def run(cmd, **kw) -> subprocess.CompletedProcess:
    t = time.monotonic()
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    if r.returncode != 0:
        fail(f"{' '.join(map(str, cmd))}: exit {r.returncode}\n{r.stdout}\n{r.stderr}")
    print(f"{time.monotonic() - t:6.1f} s  {' '.join(map(str, cmd[:4]))}")
    return r


# A clean environment: no PYTHONPATH (the build tree's package must not be seen).
env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
env["PYTHONDONTWRITEBYTECODE"] = "1"
env["PIP_NO_INDEX"] = "1"
env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"

# 1. the wheel, from the existing build
dist = work / "dist"
wheel_env = dict(env, POLYCONE_BUILD_DIR=str(build), CMAKE_BUILD_PARALLEL_LEVEL="2")
run([sys.executable, "-m", "build", "--no-isolation", "--wheel", "--outdir", dist, source], env=wheel_env, cwd=work)
wheels = sorted(dist.glob("polycone-*.whl"))
if len(wheels) != 1:
    fail(f"expected one wheel in {dist}, found {[w.name for w in wheels]}")
wheel = wheels[0]
names = zipfile.ZipFile(wheel).namelist()
for needed in ("polycone/__init__.py", "polycone/__init__.pyi", "polycone/py.typed", "polycone/_results.py",
               "polycone/cdd/__init__.py"):
    if needed not in names:
        fail(f"{needed} is not in {wheel.name}: {names}")
if not any(n.startswith("polycone/_polycone.") and n.endswith(".so") for n in names):
    fail(f"the compiled module is not in {wheel.name}: {names}")
if any("/tests/" in n or n.startswith("tests/") for n in names):
    fail(f"{wheel.name} carries the tests: {names}")
for f in (source / "python" / "polycone").rglob("*.py"):
    rel = "polycone/" + f.relative_to(source / "python" / "polycone").as_posix()
    if rel not in names:
        fail(f"{rel} (in python/polycone) is missing from {wheel.name}")

# 2. a fresh venv, the wheel installed into it
venv = work / "venv"
# --without-pip: Debian's pip (python3-pip) is seen through the system site and installs
# into the venv; ensurepip's copy would take 10 s more
run([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip", venv], env=env)
py = venv / "bin" / "python"
probe = "import importlib.util as u; s = u.find_spec('polycone'); print(s.origin if s else '')"
if run([sys.executable, "-c", probe], env=env, cwd="/").stdout.strip():
    fail("the system interpreter already imports a polycone: the test would not show the wheel's")
fresh = sorted(str(p.relative_to(venv)) for p in venv.rglob("*"))
run([py, "-m", "pip", "install", "--no-index", "--no-deps", wheel], env=env, cwd=work)
site = Path(run([py, "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"], env=env, cwd="/").stdout.strip())
if not str(site).startswith(str(venv)):
    fail(f"the venv's site-packages {site} is not in {venv}")
where = run([py, "-c", "import polycone; print(polycone.__file__)"], env=env, cwd="/").stdout.strip()
if Path(where).parent != site / "polycone":
    fail(f"polycone was imported from {where}, not from the venv's {site / 'polycone'}")
check = (
    "import polycone, numpy\n"
    f"r = polycone.analyze({str(source / 'examples' / 'scenes' / 'fig5.json')!r})\n"
    "assert r['force_set']['faces'] == [[1, 0, 0]], r\n"
    "c = polycone.Cone.from_span(numpy.eye(3, dtype=int))\n"
    "assert c.faces == [[-1, 0, 0], [0, -1, 0], [0, 0, -1]], c.faces\n"
)
run([py, "-c", check], env=env, cwd="/")

# 3. the pytest suite against the installed package, from the source tree's tests (pytest
# puts python/tests on sys.path, not python/), POLYCONE_EXPECT_PACKAGE making conftest.py
# check that every test imports the venv's polycone
tests = source / "python" / "tests"
test_env = dict(env, POLYCONE_EXPECT_PACKAGE=str(site / "polycone"), POLYCONE_SOURCE_DIR=str(source))
if "POLYCONE_CLI" in os.environ:
    test_env["POLYCONE_CLI"] = os.environ["POLYCONE_CLI"]
t = time.monotonic()
r = subprocess.run([str(py), "-m", "pytest", "-q", "-p", "no:cacheprovider", *pytest_args, str(tests)],
                   env=test_env, cwd=str(work), capture_output=True, text=True)
print(r.stdout[-3000:], r.stderr[-3000:], f"{time.monotonic() - t:6.1f} s  the pytest suite", sep="\n")
if r.returncode != 0:
    fail(f"the pytest suite failed against the installed package (exit {r.returncode})")

# 4. pip uninstall leaves nothing
run([py, "-m", "pip", "uninstall", "-y", "polycone"], env=env, cwd=work)
left = [p for p in site.iterdir() if p.name.lower().startswith("polycone")]
if left:
    fail(f"pip uninstall left {[p.name for p in left]} in {site}")
r = subprocess.run([str(py), "-c", "import polycone"], env=env, cwd="/", capture_output=True, text=True)
if r.returncode == 0 or "No module named 'polycone'" not in r.stderr:
    fail(f"polycone still imports after pip uninstall: {r.stdout} {r.stderr}")
now = sorted(str(p.relative_to(venv)) for p in venv.rglob("*"))
if now != fresh:
    fail(f"pip uninstall left the venv changed: {sorted(set(now) ^ set(fresh))}")
shutil.rmtree(work)
print(f"wheel {wheel.name}: built, installed in a fresh venv, its tests passed, uninstalled cleanly "
      f"in {time.monotonic() - start:.1f} s")
