#!/usr/bin/env python3
"""Runs every `polycone ...` command of the README's ```sh blocks, as written, from a
scratch folder that holds the repository's examples/ (so that relative paths work and
outputs land in the scratch folder; `< FILE` feeds a file to the standard input). A command must exit 0, or 1 for `polycone test`
(a "no"). Also checks that every output the README quotes is what polycone prints.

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

    # Every quoted output: a plain ``` block after an ```sh block is what the first polycone
    # command of that block prints (the quick start's block: run-example.sh's command). Each
    # quoted line but "..." must appear in the real output, in the quoted order.
    blocks = list(re.finditer(r"```(\w*)\n(.*?)```", readme, re.S))
    quoted_outputs = 0
    for k, block in enumerate(blocks):
        if block.group(1) != "":
            continue
        sh = next((b for b in reversed(blocks[:k]) if b.group(1) == "sh"), None)
        if sh is None:
            continue
        lines = [l.split(" #")[0].strip() for l in sh.group(2).splitlines()]
        cmds = [l for l in lines if l.startswith("polycone ")]
        if cmds:
            args = shlex.split(cmds[0])[1:]
        elif any("run-example.sh" in l for l in lines):
            args = ["analyze", "examples/scenes/fig5.json"]
        else:
            continue
        quoted_outputs += 1
        out = [o.rstrip() for o in subprocess.run([polycone] + args, cwd=scratch,
                                                  capture_output=True, text=True,
                                                  timeout=120).stdout.splitlines()]
        at = 0
        for quoted in block.group(2).splitlines():
            if quoted.strip() in ("", "..."):
                continue
            try:
                at = out.index(quoted.rstrip(), at) + 1
            except ValueError:
                where = "not in" if quoted.rstrip() not in out else "out of order in"
                failures.append(f"`polycone {' '.join(args)}`: quoted line {where} the output: "
                                f"{quoted!r}")
    if quoted_outputs < 6:
        failures.append(f"only {quoted_outputs} quoted outputs found in the README")

for f in failures:
    print("FAIL:", f)
print(f"{len(commands)} README commands run, {len(failures)} failures")
sys.exit(1 if failures else 0)
