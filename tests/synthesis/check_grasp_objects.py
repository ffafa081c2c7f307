#!/usr/bin/env python3
"""The files under examples/synthesis/objects are what scripts/make-grasp-objects.py
--set examples writes, byte for byte; and the benchmark set is written too (every scene's
mesh exists, every candidate count as named).

  check_grasp_objects.py SOURCE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys

src, work = sys.argv[1], sys.argv[2]
script = os.path.join(src, "scripts", "make-grasp-objects.py")
committed = os.path.join(src, "examples", "synthesis", "objects")
shutil.rmtree(work, ignore_errors=True)
subprocess.run([sys.executable, script, os.path.join(work, "examples"), "--set", "examples"],
               check=True)
subprocess.run([sys.executable, script, os.path.join(work, "bench")], check=True)
failures = 0
names = sorted(os.listdir(committed))
fresh = sorted(os.listdir(os.path.join(work, "examples")))
if names != fresh:
    print("files differ: committed %s, written %s" % (names, fresh))
    failures += 1
for name in set(names) & set(fresh):
    with open(os.path.join(committed, name), "rb") as a, \
            open(os.path.join(work, "examples", name), "rb") as b:
        if a.read() != b.read():
            print("%s: the committed file is not what the script writes" % name)
            failures += 1
bench = os.path.join(work, "bench")
for name in sorted(os.listdir(bench)):
    if not name.endswith(".json"):
        continue
    with open(os.path.join(bench, name)) as f:
        scene = json.load(f)
    mesh = os.path.join(bench, scene["object"]["mesh"])
    count = int(name.rsplit("faces", 1)[1].split(".")[0])
    if not os.path.exists(mesh) or len(scene["candidates"]) != count:
        print("%s: mesh %s, %d candidates" % (name, mesh, len(scene["candidates"])))
        failures += 1
print("%d passed, %d failed" % (len(names) + 1 - failures, failures))
sys.exit(1 if failures else 0)
