#!/usr/bin/env python3
"""Records what the CLI prints on every input the repository holds, for refactors that must
not change a byte: run it with the old binary and the new one, then `diff -r` the folders.

usage: scripts/snapshot-outputs.py POLYCONE OUTDIR [--jobs N]

For each scene (examples/ and tests/ *.json) it runs analyze (text, JSON, SVG), contacts,
cwc, modes (text, JSON, --friction), quality (text, JSON), assembly (text, JSON, SVG),
synth grasp -k 2/3 and synth fixture; for each cdd file (*.ine, *.ext) convert (both
methods), info, dual, plot and test nonzero; and every command of the README's sh blocks in
order. Each run leaves OUTDIR/<name>.txt with its exit code, stdout and stderr, followed by
each file it wrote (-o, --svg). Paths of the scratch folder are replaced by "@", so two runs
compare equal when the program's outputs are equal. A run past 60 s is recorded as
"timeout".
"""
import concurrent.futures
import hashlib
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

if len(sys.argv) < 3:
    sys.exit(__doc__)
polycone = os.path.abspath(sys.argv[1])
outdir = os.path.abspath(sys.argv[2])
jobs = int(sys.argv[sys.argv.index("--jobs") + 1]) if "--jobs" in sys.argv else 2
root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
os.makedirs(outdir, exist_ok=True)


def inputs(ext):
    found = []
    for top in ("examples", "tests"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            found += [os.path.relpath(os.path.join(dirpath, f), root) for f in files
                      if f.endswith(ext)]
    return sorted(found)


runs = []  # (name, argv, stdin file or None, output files)
for scene in inputs(".json"):
    key = scene.replace("/", "_")
    for tag, args, outs in (
            ("analyze", ["analyze", scene], []),
            ("analyze_json", ["analyze", "--json", scene], []),
            ("analyze_svg", ["analyze", scene, "--svg", "out.svg"], ["out.svg"]),
            ("contacts", ["contacts", scene], []),
            ("cwc", ["cwc", scene], []),
            ("modes", ["modes", scene], []),
            ("modes_json", ["modes", "--json", scene], []),
            ("modes_friction", ["modes", "--friction", scene], []),
            ("quality", ["quality", scene], []),
            ("quality_json", ["quality", "--json", scene], []),
            ("assembly", ["assembly", scene], []),
            ("assembly_json", ["assembly", "--json", scene], []),
            ("assembly_svg", ["assembly", scene, "--svg", "out.svg"], ["out.svg"]),
            ("grasp2", ["synth", "grasp", "-k", "2", "--best", "3", "--threads", "1", scene], []),
            ("grasp3_json", ["synth", "grasp", "-k", "3", "--json", "--threads", "1", scene], []),
            ("fixture", ["synth", "fixture", "--json", scene], []),
            ("resists", ["test", "resists", scene, "--wrench", "0,-1,0"], []),
            ("batch", ["batch"], []),
    ):
        if tag == "batch":
            runs.append((f"{key}.{tag}", args, scene, outs))
        else:
            runs.append((f"{key}.{tag}", args, None, outs))
for cdd in inputs(".ine") + inputs(".ext"):
    key = cdd.replace("/", "_")
    for tag, args, outs in (
            ("convert", ["convert", cdd], []),
            ("convert_rs", ["convert", "--method", "rs", cdd], []),
            ("convert_float", ["convert", "--float", cdd], []),
            ("info", ["info", cdd], []),
            ("dual", ["dual", cdd], []),
            ("plot", ["plot", cdd, "--svg", "out.svg"], ["out.svg"]),
            ("nonzero", ["test", "nonzero", cdd], []),
            ("subset", ["test", "subset", cdd, cdd], []),
    ):
        runs.append((f"{key}.{tag}", args, None, outs))
for bad in ("", "--bogus", "analyze", "analyze missing.json", "convert --max-rays 0 x.ine"):
    runs.append((f"cli.{bad.replace(' ', '_') or 'none'}", shlex.split(bad), None, []))


def run(name, args, stdin, outs):
    scratch = tempfile.mkdtemp()
    try:
        for top in ("examples", "tests"):
            os.symlink(os.path.join(root, top), os.path.join(scratch, top))
        feed = open(os.path.join(root, stdin), "rb").read() if stdin else b""
        try:
            r = subprocess.run([polycone] + args, cwd=scratch, input=feed, capture_output=True,
                               timeout=60)
            text = f"exit {r.returncode}\n--- stdout\n{r.stdout.decode(errors='replace')}" \
                   f"--- stderr\n{r.stderr.decode(errors='replace')}"
        except subprocess.TimeoutExpired:
            text = "timeout\n"
        for out in outs:
            path = os.path.join(scratch, out)
            if os.path.exists(path):
                text += f"--- {out}\n" + open(path, encoding="utf-8", errors="replace").read()
        text = text.replace(scratch, "@")
        with open(os.path.join(outdir, name + ".txt"), "w", encoding="utf-8") as f:
            f.write(text)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


# The README's commands, in order, in one scratch folder (a later one may read an earlier
# one's output), each recorded with the files in the folder afterwards.
readme = open(os.path.join(root, "README.md"), encoding="utf-8").read()
lines = []
for block in re.findall(r"```sh\n(.*?)```", readme, re.S):
    lines += [l.split(" #")[0].strip() for l in block.splitlines()
              if l.split(" #")[0].strip().startswith("polycone ")]
scratch = tempfile.mkdtemp()
os.symlink(os.path.join(root, "examples"), os.path.join(scratch, "examples"))
for k, line in enumerate(lines):
    args = shlex.split(line)[1:]
    feed = b""
    if "<" in args:
        i = args.index("<")
        feed = open(os.path.join(scratch, args[i + 1]), "rb").read()
        args = args[:i] + args[i + 2:]
    r = subprocess.run([polycone] + args, cwd=scratch, input=feed, capture_output=True,
                       timeout=300)
    text = f"{line}\nexit {r.returncode}\n--- stdout\n{r.stdout.decode(errors='replace')}" \
           f"--- stderr\n{r.stderr.decode(errors='replace')}"
    for f in sorted(os.listdir(scratch)):
        if f != "examples":
            data = open(os.path.join(scratch, f), "rb").read()
            text += f"--- {f} sha256 {hashlib.sha256(data).hexdigest()}\n"
    with open(os.path.join(outdir, f"readme.{k:02d}.txt"), "w", encoding="utf-8") as f:
        f.write(text.replace(scratch, "@"))
shutil.rmtree(scratch, ignore_errors=True)

with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
    list(pool.map(lambda r: run(*r), runs))
print(f"{len(runs) + len(lines)} runs recorded in {outdir}")
