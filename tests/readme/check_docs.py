#!/usr/bin/env python3
"""A clone's documents stand alone: every relative link of the Markdown files in the
repository (README.md, docs/, examples/, bench/, python/) resolves to a file of the
repository, and every citation "CONVENTIONS.md N" in the sources and documents names a
section N of docs/CONVENTIONS.md.

usage: check_docs.py REPO_ROOT
"""
import os
import re
import subprocess
import sys

root = os.path.abspath(sys.argv[1])
failures = []
tracked = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True)
if tracked.returncode == 0 and tracked.stdout.strip():
    files = tracked.stdout.split()
else:  # not a git checkout (a source tarball): walk the tree
    files = [os.path.relpath(os.path.join(d, f), root)
             for d, _, names in os.walk(root) if "/build" not in d and "/.git" not in d
             for f in names]
files = [f for f in files if os.path.isfile(os.path.join(root, f))]

conventions = os.path.join(root, "docs", "CONVENTIONS.md")
sections = set()
if not os.path.exists(conventions):
    failures.append("docs/CONVENTIONS.md is missing")
else:
    sections = set(re.findall(r"^## (\d+)\. ", open(conventions, encoding="utf-8").read(), re.M))

citations = 0
for f in files:
    if not f.endswith((".md", ".cpp", ".hpp", ".py", ".pyi", ".txt", ".cmake", ".sh")):
        continue
    text = open(os.path.join(root, f), encoding="utf-8", errors="replace").read()
    if f.endswith(".md"):
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
            if re.match(r"[a-z]+:", target):
                continue  # a URL
            path = os.path.normpath(os.path.join(root, os.path.dirname(f), target))
            if not path.startswith(root + os.sep) or not os.path.exists(path):
                failures.append(f"{f}: the link {target!r} leads outside the repository or "
                                "to nothing")
    for m in re.finditer(r"CONVENTIONS\.md,? (?:section |sections )?(\d+)", text):
        citations += 1
        if m.group(1) not in sections:
            line = text[:m.start()].count("\n") + 1
            failures.append(f"{f}:{line}: cites CONVENTIONS.md {m.group(1)}, which "
                            "docs/CONVENTIONS.md does not have")
if citations < 20:
    failures.append(f"only {citations} citations of CONVENTIONS.md found: is the pattern right?")

for f in failures:
    print("FAIL:", f)
print(f"{len(files)} files, {citations} citations of CONVENTIONS.md, {len(failures)} failures")
sys.exit(1 if failures else 0)
