#!/usr/bin/env python3
"""`polycone analyze` on unions of many pieces and on the faults issue's scenes, through the
CLI: a right answer or exit 3 (with the limit named) for 13, 15 and 20 "any" contacts,
the --time-limit exit, a piece count past 64 bits, and the verdicts that must agree
(frictionless force closure = form closure; B holds dx for the block under a corner finger).

usage: check_unions.py POLYCONE SCENES_DIR SCRATCH_DIR
"""
import json
import os
import random
import subprocess
import sys

polycone, scenes, scratch = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(scratch, exist_ok=True)
failures = []


def expect(name, cond, what):
    if not cond:
        failures.append(f"{name}: {what}")


def write(name, scene):
    path = os.path.join(scratch, name)
    with open(path, "w") as f:
        json.dump(scene, f)
    return path


def analyze(path, *extra):
    return subprocess.run([polycone, "analyze", path, "--json", *extra], capture_output=True,
                          text=True, timeout=300)


# k "any" vertices resting on a floor: every piece nonzero, 2^k leaves to simplify
for k in (13, 15):
    path = write(f"floor{k}.json", {"polycone": 1, "space": "planar", "contacts": [
        {"point": [i, 0], "normals": [[0, -1], [-1, -1 - i]], "combine": "any"} for i in range(k)]})
    r = analyze(path)
    expect(f"floor{k}", r.returncode == 0, f"exit {r.returncode}: {r.stderr}")
    if r.returncode == 0:
        rep = json.loads(r.stdout)
        expect(f"floor{k}", rep["pieces"]["total"] == 2 ** k, "2^k pieces in all")
        expect(f"floor{k}", rep["form_closure"] is False and rep["force_closure"] is False,
               "neither form nor force closed")
        expect(f"floor{k}", len(rep["displacement_set"]) >= 1, "some piece kept")

# twenty spatial "any" contacts: a right answer or the documented limit
rng = random.Random(3)
contacts = []
for _ in range(20):
    normals = []
    for _ in range(2):
        n = [rng.randint(-3, 3) for _ in range(3)]
        normals.append(n if any(n) else [1, 0, 0])
    contacts.append({"point": [rng.randint(-5, 5) for _ in range(3)], "normals": normals, "combine": "any"})
path = write("spatial20.json", {"polycone": 1, "space": "spatial", "contacts": contacts})
r = analyze(path)
expect("spatial20", r.returncode in (0, 3), f"exit {r.returncode}: {r.stderr}")
if r.returncode == 3:
    expect("spatial20", "--max-pieces" in r.stderr, "the message names --max-pieces: " + r.stderr)
r = analyze(path, "--time-limit", "0.5")
expect("spatial20 --time-limit", r.returncode == 3 and "--time-limit" in r.stderr,
       f"exit {r.returncode}, {r.stderr.strip()}")

# a closed square and 70 "any" contacts: the count is 2^70, a string past 64 bits
square = json.load(open(os.path.join(scenes, "square_4_contacts.json")))
square["contacts"] += [{"point": [1, 1], "normals": [[1, 0], [0, 1]], "combine": "any"}] * 70
r = analyze(write("square70.json", square))
expect("square70", r.returncode == 0, f"exit {r.returncode}: {r.stderr}")
if r.returncode == 0:
    rep = json.loads(r.stdout)
    expect("square70", rep["pieces"]["total"] == str(2 ** 70), f"total {rep['pieces']['total']!r}")
    expect("square70", rep["form_closure"] is True and rep["force_closure"] is True, "closed")
text = subprocess.run([polycone, "analyze", os.path.join(scratch, "square70.json")],
                      capture_output=True, text=True).stdout
expect("square70 text", str(2 ** 70) + " in all" in text, "the text report prints 2^70 in full")

# the faults issue's scene: two convex vertices, F = {0}, not force-closed
r = analyze(write("two_vertices.json", {"polycone": 1, "space": "planar", "contacts": [
    {"name": "A", "point": [0, 0], "normals": [[1, 0], [-1, 0], [0, 1], [0, -1]], "combine": "any"},
    {"name": "B", "point": [1, 0], "normals": [[0, 1], [0, -1]], "combine": "any"}]}))
rep = json.loads(r.stdout)
expect("two vertices", rep["form_closure"] is False and rep["force_closure"] is False,
       "neither form nor force closed")
expect("two vertices", rep["force_set"]["rays"] == [] and rep["force_set"]["lines"] == [], "F = {0}")

# every example scene: frictionless force closure = form closure
for name in sorted(os.listdir(scenes)):
    scene = json.load(open(os.path.join(scenes, name)))
    scene.pop("friction", None)
    for c in scene["contacts"]:
        c.pop("friction", None)
    rep = json.loads(analyze(write("frictionless_" + name, scene)).stdout)
    expect(name, rep["force_closure"] == rep["form_closure"], "frictionless force closure = form closure")

# the block under a corner finger slides both ways along x (B), and no piece says otherwise
rep = json.loads(analyze(os.path.join(scenes, "block_corner_finger.json")).stdout)
b = rep["hybrid_control"]["position_both_senses"]
expect("corner finger", any([1, 0, 0] in p["lines"] or [-1, 0, 0] in p["lines"] for p in b),
       f"dx both senses: {b}")
ones = [r for piece in rep["hybrid_control"]["position_unidirectional"] for r in piece]
expect("corner finger", [-1, 0, 0] not in ones and [1, 0, 0] not in ones, "dx is not one-sense")

# the text report's wording: a closed part is neither accessible nor detachable; the force
# set says it ignores friction; long integers are shown as scaled decimals unless --exact
def text(path, *extra):
    return subprocess.run([polycone, "analyze", path, *extra], capture_output=True, text=True).stdout


t = text(os.path.join(scenes, "square_4_contacts.json"))
expect("text square", "accessible         no    (nor detachable: the same test, eq. 9)" in t, t[:400])
expect("text square", "Force closure certificate:" in t and "positively span R^3" in t, "certificate shown")
t = text(os.path.join(scenes, "antipodal_friction.json"))
expect("text antipodal", "frictionless (eq. 31 ignores friction" in t, "F says it ignores friction")
long_scene = {"polycone": 1, "space": "planar", "contacts": [
    {"point": ["0.1234567890123456789", 0], "normal": [1, "0.98765432109876543210"]},
    {"point": [1, 1], "normal": [0, 1]}]}
path = write("long_numbers.json", long_scene)
t, te = text(path), text(path, "--exact")
expect("text decimals", "~[" in t, "long vectors as scaled decimals")
expect("text --exact", "~[" not in te and any(len(w) > 12 and w.strip("[]-").isdigit() for w in te.split()),
       "--exact prints the long integers")
rep = json.loads(analyze(path).stdout)
big = [x for piece in rep["displacement_set"] for r in piece["rays"] for x in r]
expect("json long integers", any(isinstance(x, str) for x in big), "integers past 64 bits are strings")

for f in failures:
    print("FAIL", f)
print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
