#!/usr/bin/env python3
"""Runs `polycone analyze --json` on the example scenes and checks the answers that the
paper and grasping theory give for them. Also checks the text report's first lines and
the --max-pieces limit (exit code 3).

usage: check_reports.py POLYCONE SCENES_DIR
"""
import json
import os
import subprocess
import sys

polycone, scenes = sys.argv[1], sys.argv[2]
failures = []
checks = 0


def report(name, *extra):
    r = subprocess.run([polycone, "analyze", os.path.join(scenes, name), "--json", *extra],
                       capture_output=True, text=True)
    if r.returncode != 0:
        failures.append(f"{name}: exit {r.returncode}: {r.stderr}")
        return None
    return json.loads(r.stdout)


def expect(name, cond, what):
    global checks
    checks += 1
    if not cond:
        failures.append(f"{name}: {what}")


fig5 = report("fig5.json")
if fig5:
    expect("fig5", fig5["dof"] == 3, "dof 3")
    expect("fig5", fig5["form_closure"] is False, "not form closure")
    expect("fig5", fig5["accessible"] is True, "accessible")
    expect("fig5", [c["rays"] for c in fig5["displacement_set"]] == [[[1, 0, 0]]],
           "A = span{[1,0,0]}")
    expect("fig5", fig5["force_set"]["faces"] == [[1, 0, 0]] and fig5["force_set"]["equalities"] == [],
           "F = face{[1,0,0]} (eq. 34)")
    expect("fig5", [c["rays"] for c in fig5["translational_directions"]] == [[[1, 0]]],
           "translational directions: +x only")
    expect("fig5", fig5["pieces"]["total"] == 2, "two pieces in all")
    expect("fig5", fig5["form_closure_certificate"]["escape"] == [1, 0, 0], "escape along +x")

square = report("square_4_contacts.json")
if square:
    expect("square", square["form_closure"] is True and square["accessible"] is False, "form closure")
    g = square["form_closure_certificate"]["gordan"]
    expect("square", len(g) == 1 and all(y > 0 for y in g[0]["multipliers"]), "Gordan multipliers > 0")
    if g:
        combo = [sum(y * row[j] for y, row in zip(g[0]["multipliers"], g[0]["rows"])) for j in range(3)]
        expect("square", combo == [0, 0, 0], "sum y_i d_i = 0")

cube = report("cube_7_contacts.json")
if cube:
    expect("cube", cube["form_closure"] is True and cube["dof"] == 6, "7 contacts form-close the cube")

peg = report("peg_in_hole.json")
if peg:
    expect("peg", [c["rays"] for c in peg["translational_directions"]] == [[[0, 0, 1]]],
           "detachable along +z only")
    expect("peg", [c["rays"] for c in peg["displacement_set"]] == [[[0, 0, 1, 0, 0, 0]]],
           "A = span{e_z}")

grasp = report("antipodal_friction.json")
if grasp:
    expect("antipodal", grasp["force_closure"] is True and grasp["friction"] is True,
           "force closure with friction")
    expect("antipodal", grasp["form_closure"] is False, "two contacts never form-close")

corner = report("block_in_corner.json")
if corner:
    expect("corner", len(corner["displacement_set"]) == 1, "a concave corner gives one piece")

# the text report leads with the verdicts
r = subprocess.run([polycone, "analyze", os.path.join(scenes, "fig5.json")], capture_output=True, text=True)
lines = r.stdout.splitlines()
expect("text", r.returncode == 0 and lines[2].startswith("form closure       no"), "verdict first")
expect("text", any(l.strip() == "fx <= 0" for l in lines), "F printed as fx <= 0")

# the documented limit on pieces: exit code 3
r = subprocess.run([polycone, "analyze", os.path.join(scenes, "fig5.json"), "--max-pieces", "1"],
                   capture_output=True, text=True)
expect("limit", r.returncode == 3 and "--max-pieces" in r.stderr, f"exit 3 past --max-pieces, got {r.returncode}")

# the contact wrench cone: its face form holds every generating wrench, and is tight
def cdd_rows(text):
    lines = [l.split() for l in text.splitlines()]
    start = next(i for i, l in enumerate(lines) if l == ["begin"])
    m = int(lines[start + 1][0])
    return [[int(x) for x in l] for l in lines[start + 2:start + 2 + m]]


for name in ("fig5.json", "peg_in_hole.json", "antipodal_friction.json"):
    path = os.path.join(scenes, name)
    h = subprocess.run([polycone, "cwc", path], capture_output=True, text=True)
    v = subprocess.run([polycone, "cwc", path, "--span"], capture_output=True, text=True)
    expect("cwc " + name, h.returncode == 0 and v.returncode == 0, "cwc exits 0")
    if h.returncode == 0 and v.returncode == 0:
        faces = [[-x for x in row[1:]] for row in cdd_rows(h.stdout)]  # row 0 -a -> a
        wrenches = [row[1:] for row in cdd_rows(v.stdout)]
        ok = all(sum(a * w for a, w in zip(f, wr)) <= 0 for f in faces for wr in wrenches)
        tight = all(sum(1 for wr in wrenches if sum(a * w for a, w in zip(f, wr)) == 0) >= len(wrenches[0]) - 1
                    for f in faces)
        expect("cwc " + name, ok and tight, "each facet holds every wrench and is tight on dim-1 of them")
grasp_cwc = subprocess.run([polycone, "cwc", os.path.join(scenes, "antipodal_friction.json")],
                           capture_output=True, text=True)
expect("cwc antipodal", grasp_cwc.returncode == 0 and cdd_rows(grasp_cwc.stdout) == [],
       "a force-closed grasp's CWC is the whole space: no facet")

for f in failures:
    print("FAIL", f)
print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
