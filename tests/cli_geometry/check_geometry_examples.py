#!/usr/bin/env python3
"""Runs the geometry examples (examples/geometry) through `polycone contacts` and
`polycone analyze --json`, and checks the verdicts that mechanics gives for them (not
polycone's own earlier output): the contacts found, form closure, accessibility and the
translational directions. Also checks that
- each derived scene, read back as a plain scene, gives the same analysis;
- Fig. 5 from its polygon gives the same analysis as the hand-written examples/scenes/fig5.json
  (the paper's eq. 33-36), and the peg in its hole the same as examples/scenes/peg_in_hole.json;
- `--svg` draws the object and the environment.

usage: check_geometry_examples.py POLYCONE EXAMPLES_DIR WORK_DIR
"""
import json
import os
import subprocess
import sys
from fractions import Fraction

polycone, root, work = sys.argv[1], sys.argv[2], sys.argv[3]
geo = os.path.join(root, "geometry")
os.makedirs(work, exist_ok=True)
failures = []
checks = 0


def expect(name, cond, what):
    global checks
    checks += 1
    if not cond:
        failures.append(f"{name}: {what}")


def run(*args):
    r = subprocess.run([polycone, *args], capture_output=True, text=True)
    if r.returncode != 0:
        failures.append(f"{' '.join(args)}: exit {r.returncode}: {r.stderr}")
        return None
    return r.stdout


def analysis(path):
    out = run("analyze", path, "--json")
    return json.loads(out) if out else None


def contacts(name):
    out = run("contacts", os.path.join(geo, name))
    return json.loads(out)["contacts"] if out else []


def num(x):
    return Fraction(x) if isinstance(x, str) else Fraction(x)


def points(cs, normal=None):
    """The set of contact points, with the given single normal (as a direction) if any."""
    out = set()
    for c in cs:
        if normal is not None:
            n = c.get("normal")
            if n is None:
                continue
            n = [num(v) for v in n]
            # same direction: positive multiples
            k = next(num(a) / num(b) for a, b in zip(n, normal) if b != 0)
            if k <= 0 or any(num(a) != k * b for a, b in zip(n, normal)):
                continue
        out.add(tuple(num(v) for v in c["point"]))
    return out


def same_analysis(name, a, b):
    keys = ["form_closure", "accessible", "displacement_set", "force_set", "translational_directions"]
    for k in keys:
        expect(name, a[k] == b[k], f"'{k}' differs: {a[k]} vs {b[k]}")


def translations(a):
    return [(sorted(c["rays"]), sorted(c["lines"])) for c in a["translational_directions"]]


def roundtrip(name):
    """The derived scene, written and read back, gives the same analysis."""
    out = run("contacts", os.path.join(geo, name), "-o", os.path.join(work, name))
    a = analysis(os.path.join(geo, name))
    b = analysis(os.path.join(work, name))
    if a and b:
        same_analysis(name + " (read back)", a, b)
    return a


# Fig. 5: the four contacts of eq. (33), the verdicts of eq. (34)-(36), and the same analysis
# as the hand-written scene.
cs = contacts("fig5_polygon.json")
expect("fig5", [c["kind"] for c in cs] == ["face", "convex-vertex", "face", "face"], "kinds")
expect("fig5", cs[1].get("normals") == [[-1, 1], [-1, -1]] and cs[1].get("combine") == "any",
       "P2 is 'any' of the two edge normals (convex vertex)")
expect("fig5", cs[0].get("normal") == [0, 1], "P1 normal (0, 1): d11 = [0, 1, 1]")
a = roundtrip("fig5_polygon.json")
hand = analysis(os.path.join(root, "scenes", "fig5.json"))
if a and hand:
    same_analysis("fig5 vs scenes/fig5.json", a, hand)
    expect("fig5", a["form_closure"] is False and a["accessible"] is True, "accessible, not closed")

# Disassembly in the spirit of Fig. 2: (a) and (b) accessible and detachable, (c) neither.
for name, accessible in [("disassembly_a_corner.json", True), ("disassembly_b_vgroove.json", True),
                         ("disassembly_c_dovetail.json", False)]:
    a = roundtrip(name)
    if a:
        expect(name, a["accessible"] is accessible, f"accessible is {accessible}")
        expect(name, a["form_closure"] is (not accessible), "form closure iff not accessible")
a = analysis(os.path.join(geo, "disassembly_a_corner.json"))
if a:
    expect("a", translations(a) == [([[0, 1], [1, 0]], [])], "a: translations up and away from the wall")
a = analysis(os.path.join(geo, "disassembly_b_vgroove.json"))
if a:
    expect("b", translations(a) == [([[-1, 1], [1, 1]], [])], "b: translations up between the groove's walls")
expect("c", len(contacts("disassembly_c_dovetail.json")) == 6, "c: three patches, two corners each")

# The peg in its slot: detachable along +y only; the slot's floor and walls give 3 patches.
a = roundtrip("peg_in_slot.json")
if a:
    expect("slot", translations(a) == [([[0, 1]], [])], "detachable along +y only")
    expect("slot", [c["rays"] for c in a["displacement_set"]] == [[[0, 1, 0]]], "A = span{e_y}")
cs = contacts("peg_in_slot.json")
expect("slot", points(cs, [0, -1]) == {(-1, 0), (1, 0)}, "the floor patch's two ends")
expect("slot", points(cs, [-1, 0]) == {(-1, 0), (-1, 2)}, "the left wall's patch")

# The square peg in its hole, from OBJ and from STL: detachable along +z only, the same
# analysis as the hand-written scene, and the same contacts from either file format.
hand = analysis(os.path.join(root, "scenes", "peg_in_hole.json"))
for name in ["peg_in_hole_obj.json", "peg_in_hole_stl.json"]:
    a = roundtrip(name)
    if a:
        expect(name, translations(a) == [([[0, 0, 1]], [])], "detachable along +z only")
        if hand:
            same_analysis(name + " vs scenes/peg_in_hole.json", a, hand)
# Both turned by one rotation R (and moved): A is mapped by the adjoint, here R e_z.
a = roundtrip("peg_in_hole_rotated.json")
if a:
    expect("rotated peg", translations(a) == [([[2, 2, 1]], [])], "detachable along R e_z only")
    expect("rotated peg", [c["rays"] for c in a["displacement_set"]] == [[[2, 2, 1, 0, 0, 0]]],
           "A = span{(R e_z; 0)}: a translation stays a translation")
expect("peg", contacts("peg_in_hole_obj.json") == contacts("peg_in_hole_stl.json"),
       "OBJ and STL give the same contacts")
cs = contacts("peg_in_hole_obj.json")
expect("peg", points(cs, [0, 0, -1]) == {(x, y, 0) for x in (-1, 1) for y in (-1, 1)},
       "the floor patch's four corners")

# A box on a table: the patch's four corners, normal -z.
cs = contacts("box_on_table.json")
expect("table", len(cs) == 4 and all(c["kind"] == "patch-corner" for c in cs), "four patch corners")
expect("table", points(cs, [0, 0, -1]) == {(x, y, 0) for x in (0, 2) for y in (0, 1)}, "at the box's base corners")
a = roundtrip("box_on_table.json")
if a:
    expect("table", translations(a) == [([[0, 0, 1]], [[0, 1, 0], [1, 0, 0]])],
           "translations: slide in the plane, lift up")

# A box in a corner: floor and two walls, four corners each; it leaves along +x, +y, +z.
cs = contacts("box_in_corner.json")
expect("corner", len(cs) == 12, "12 patch corners")
for n in ([0, 0, -1], [-1, 0, 0], [0, -1, 0]):
    expect("corner", len(points(cs, n)) == 4, f"four corners with normal {n}")
a = roundtrip("box_in_corner.json")
if a:
    expect("corner", translations(a) == [([[0, 0, 1], [0, 1, 0], [1, 0, 0]], [])],
           "translations: the octant away from the walls")

# Two boxes face to face with an offset: the patch is the square [1,2] x [1,2] at z = 0.
cs = contacts("two_boxes_offset.json")
expect("offset", points(cs, [0, 0, -1]) == {(1, 1, 0), (2, 1, 0), (2, 2, 0), (1, 2, 0)},
       "all four corners of the overlap")
roundtrip("two_boxes_offset.json")

# The L-bracket on a 3-2-1 fixture: six face contacts; not form closure (it can lift off),
# but located: A is pointed (no motion keeps every locator touching both ways).
cs = contacts("l_bracket_321.json")
expect("bracket", len(cs) == 6 and all(c["kind"] == "face" for c in cs), "six face contacts")
a = roundtrip("l_bracket_321.json")
if a:
    expect("bracket", a["form_closure"] is False and a["accessible"] is True, "accessible")
    expect("bracket", all(c["lines"] == [] for c in a["displacement_set"]), "A is pointed: located")
    expect("bracket", translations(a) == [([[0, 0, 1], [0, 1, 0], [1, 0, 0]], [])],
           "lifts off the three locating planes")

# cwc takes geometry too: the same contact wrench cone as the hand-written Fig. 5.
expect("cwc", run("cwc", os.path.join(geo, "fig5_polygon.json")) ==
       run("cwc", os.path.join(root, "scenes", "fig5.json")), "the same wrench cone as scenes/fig5.json")

# The picture draws the object's polygon and the environment.
svg = os.path.join(work, "peg_in_slot.svg")
if run("analyze", os.path.join(geo, "peg_in_slot.json"), "--svg", svg) is not None:
    text = open(svg).read()
    expect("svg", 'class="environment-shape" data-name="slot"' in text, "the slot is drawn")
    expect("svg", 'data-source="outline"' in text, "the peg's polygon is drawn")

print(f"{checks} checks, {len(failures)} failures")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
