#!/usr/bin/env python3
"""Runs every `polycone ...` command of the README's ```sh blocks, as written, from a
scratch folder that holds the repository's examples/ (so that relative paths work and
outputs land in the scratch folder; `< FILE` feeds a file to the standard input). A command must exit 0, or 1 for `polycone test`
(a "no"). Also checks that the report the README quotes for Fig. 5 is what polycone prints.

usage: check_readme.py POLYCONE REPO_ROOT
"""
import os
import re
import shlex
import subprocess
import sys
import tempfile

polycone, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
readme = open(os.path.join(root, "README.md"), encoding="utf-8").read()
failures = []

commands = []
for block in re.findall(r"```sh\n(.*?)```", readme, re.S):
    for line in block.splitlines():
        line = line.split(" #")[0].strip()
        if line.startswith("polycone "):
            commands.append(line)
if len(commands) < 12:
    failures.append(f"only {len(commands)} polycone commands found in the README's sh blocks")

with tempfile.TemporaryDirectory() as scratch:
    os.symlink(os.path.join(root, "examples"), os.path.join(scratch, "examples"))
    for line in commands:  # in order: a later command may read an earlier one's output
        args = shlex.split(line)
        stdin = None
        if "<" in args:  # `polycone ... < FILE`: the file on standard input
            i = args.index("<")
            stdin = open(os.path.join(scratch, args[i + 1]), encoding="utf-8").read()
            args = args[:i] + args[i + 2:]
        r = subprocess.run([polycone] + args[1:], cwd=scratch, capture_output=True, text=True,
                           input=stdin, timeout=120)
        allowed = (0, 1) if args[1] == "test" else (0,)
        if r.returncode not in allowed:
            failures.append(f"`{line}`: exit {r.returncode}: {r.stderr.strip()}")
        elif not r.stdout and "-o" not in args and "--svg" not in args:
            failures.append(f"`{line}`: printed nothing")

    # the quoted Fig. 5 report: each quoted line (but "...") appears in the real output
    m = re.search(r"The first command prints.*?\n```\n(.*?)```", readme, re.S)
    if not m:
        failures.append("the README's quoted Fig. 5 report was not found")
    else:
        out = subprocess.run([polycone, "analyze", "examples/scenes/fig5.json"], cwd=scratch,
                             capture_output=True, text=True).stdout.splitlines()
        for quoted in m.group(1).splitlines():
            if quoted.strip() in ("", "..."):
                continue
            if quoted.rstrip() not in [o.rstrip() for o in out]:
                failures.append(f"quoted line not in the report: {quoted!r}")

    # the quoted `polycone modes` report, likewise
    m = re.search(r"the first command prints\n\n```\n(.*?)```", readme, re.S)
    if not m:
        failures.append("the README's quoted modes report was not found")
    else:
        out = subprocess.run([polycone, "modes", "examples/modes/box_on_table.json", "--friction"],
                             cwd=scratch, capture_output=True, text=True).stdout.splitlines()
        for quoted in m.group(1).splitlines():
            if quoted.strip() in ("", "..."):
                continue
            if quoted.rstrip() not in [o.rstrip() for o in out]:
                failures.append(f"quoted modes line not in the report: {quoted!r}")

for f in failures:
    print("FAIL:", f)
print(f"{len(commands)} README commands run, {len(failures)} failures")
sys.exit(1 if failures else 0)
