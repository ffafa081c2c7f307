#!/usr/bin/env python3
"""Runs an example notebook as CI does: `jupyter nbconvert --to notebook --execute` (Debian's
jupyter-nbconvert and python3-ipykernel) in the notebook's folder, its executed copy written
to OUT_DIR; where nbconvert is not installed, its code cells run in order as one script
(the cells' assertions are the test either way).

usage: run_notebook.py NOTEBOOK OUT_DIR
"""
import json
import os
import subprocess
import sys
from pathlib import Path

notebook, out_dir = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve()
out_dir.mkdir(parents=True, exist_ok=True)
env = dict(os.environ, PYDEVD_DISABLE_FILE_VALIDATION="1")
try:
    import nbconvert  # noqa: F401
    import ipykernel  # noqa: F401
except ImportError:
    cells = json.loads(notebook.read_text(encoding="utf-8"))["cells"]
    code = "\n\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
    os.chdir(notebook.parent)
    print(f"nbconvert or ipykernel is missing: {notebook.name}'s code cells run as a script")
    exec(compile(code, str(notebook), "exec"), {"__name__": "__main__"})
    sys.exit(0)
r = subprocess.run(
    [sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute", "--ExecutePreprocessor.timeout=300",
     "--output-dir", str(out_dir), notebook.name],
    cwd=notebook.parent, env=env, capture_output=True, text=True)
print(r.stdout, r.stderr[-4000:], sep="\n")
sys.exit(r.returncode)
