#!/usr/bin/env python3
"""`cmake --install` of the python component into a scratch prefix, then `import polycone`
from there alone (not from the build tree), and the Fig. 5 analysis through it.

usage: check_install.py CMAKE BUILD_DIR PREFIX SITE_DIR SCENE
(SITE_DIR: POLYCONE_PYTHON_INSTALL_DIR, relative to the prefix)
"""
import os
import shutil
import subprocess
import sys

cmake, build, prefix, site, scene = sys.argv[1:6]
shutil.rmtree(prefix, ignore_errors=True)
subprocess.run([cmake, "--install", build, "--prefix", prefix, "--component", "python"], check=True,
               stdout=subprocess.DEVNULL)
package = os.path.join(prefix, site, "polycone")
installed = sorted(os.listdir(package))
for needed in ("__init__.py", "__init__.pyi", "py.typed", "_results.py", "_union.py", "cdd"):
    if needed not in installed:
        sys.exit(f"FAIL: {needed} is not installed in {package} ({installed})")
if not any(f.startswith("_polycone.") and f.endswith(".so") for f in installed):
    sys.exit(f"FAIL: the compiled module is not installed in {package} ({installed})")

env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
env["PYTHONPATH"] = os.path.join(prefix, site)
code = f"""
import polycone, polycone.cdd
assert polycone.__file__.startswith({prefix!r}), polycone.__file__
r = polycone.analyze({scene!r})
assert r["force_set"]["faces"] == [[1, 0, 0]], r["force_set"]
print("installed polycone", polycone.__version__, "at", polycone.__file__)
"""
r = subprocess.run([sys.executable, "-c", code], env=env, cwd="/", capture_output=True, text=True)
print(r.stdout, r.stderr, end="")
sys.exit(r.returncode)
