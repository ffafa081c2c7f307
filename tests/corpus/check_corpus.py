#!/usr/bin/env python3
"""The corpus of issue 28 through `polycone assembly --json`, each answer against the one
worked out below, each step of each plan checked by the independent sweep oracle
(corpus_oracle: the separating axis theorem over geometry::convex_pieces).

  check_corpus.py POLYCONE ORACLE SOURCE_DIR WORK_DIR CASE

CASE is a corpus item (peg-blind-48, peg-through-256, shaft-bearing, gears, burr3, burr6,
bracket, sphere), `rotated:<item>` (the item with every coordinate rotated by a rational
rotation: the same verdict and steps, each direction rotated), or `bad:<kind>` (open,
nonmanifold, inverted, selfintersecting: exit 2 naming the mesh file and the first bad face,
edge or triangle). The committed files of examples/assembly/corpus must be what
scripts/make-corpus.py writes (checked for the items committed).
"""
import filecmp
import importlib.util
import json
import os
import re
import subprocess
import sys
from fractions import Fraction

POLYCONE, ORACLE, SOURCE, WORK, CASE = sys.argv[1:6]
SCRIPT = os.path.join(SOURCE, "scripts", "make-corpus.py")
COMMITTED = os.path.join(SOURCE, "examples", "assembly", "corpus")
TIME_LIMIT = "900"  # a hang fails the test instead of the whole suite; not a timing

# Rotations by unit quaternions (w, x, y, z) with |q|^2 = 10 and 25: exact decimals.
ROTATIONS = {"q1": (1, 1, 2, 2), "q2": (4, 2, 2, 1)}

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def load_script():
    spec = importlib.util.spec_from_file_location("make_corpus", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def generate(folder, item, segments=None, rotate=None):
    cmd = [sys.executable, SCRIPT, folder, "--only", item]
    if segments:
        cmd += ["--segments", str(segments)]
    if rotate:
        cmd += ["--rotate", ",".join(map(str, rotate))]
    subprocess.run(cmd, check=True)


def plan(path):
    r = subprocess.run([POLYCONE, "assembly", path, "--json", "--quiet", "--time-limit", TIME_LIMIT],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail("%s: exit %d: %s" % (path, r.returncode, r.stderr.strip()))
        return None
    return json.loads(r.stdout)


class Oracle:
    """corpus_oracle on one assembly file: sweep queries."""

    def __init__(self, path):
        self.path = path
        self.queries = []

    def ask(self, direction, remove, frm, want, why):
        self.queries.append((direction, list(remove), list(frm), want, why))

    def run(self):
        text = "".join("%s\t%s\t%s\n" % (" ".join(str(x) for x in d), "|".join(r), "|".join(f))
                       for d, r, f, _, _ in self.queries)
        r = subprocess.run([ORACLE, self.path], input=text, capture_output=True, text=True)
        if r.returncode != 0:
            fail("oracle on %s: %s" % (self.path, r.stderr.strip()))
            return
        lines = r.stdout.splitlines()
        pieces = [l for l in lines if l.startswith("pieces ")]
        print("  oracle: " + ", ".join(l[7:].replace("\t", " ") for l in pieces) + " pieces")
        answers = lines[len(pieces):]
        for (d, rm, fr, want, why), got in zip(self.queries, answers):
            ok = got == "free" if want == "free" else got.startswith("hit")
            if not ok:
                fail("%s: %s along %s from %s: the oracle says %s, expected %s (%s)"
                     % (self.path, rm, d, fr, got.replace("\t", " "), want, why))
        if len(answers) != len(self.queries):
            fail("oracle on %s: %d answers to %d queries" % (self.path, len(answers), len(self.queries)))


def check_steps(report, oracle):
    """Every step of the plan: `remove` swept along `direction` meets no piece of `from`."""
    for k, s in enumerate(report["sequence"]):
        oracle.ask(s["direction"], s["remove"], s["from"], "free", "step %d of the plan" % (k + 1))


def expect(cond, msg):
    if not cond:
        fail(msg)


def common(report, path, steps, disassemblable=True):
    expect(report["disassemblable"] is disassemblable,
           "%s: disassemblable %s, expected %s" % (path, report["disassemblable"], disassemblable))
    expect(len(report["sequence"]) == steps,
           "%s: %d steps, expected %d" % (path, len(report["sequence"]), steps))
    ext = report["ndbg"]["extended"]
    expect(ext.get("complete") is True, "%s: the extended NDBG is not complete" % path)
    expect(ext.get("exact", True) is True, "%s: the extended NDBG is not exact" % path)
    if disassemblable:
        expect(report["blocked"] == [], "%s: blocked groups %s" % (path, report["blocked"]))


def step_is(report, k, remove, frm, directions, path):
    s = report["sequence"][k] if k < len(report["sequence"]) else None
    if s is None:
        return
    expect(sorted(s["remove"]) == sorted(remove),
           "%s: step %d removes %s, expected %s" % (path, k + 1, s["remove"], remove))
    if frm is not None:
        expect(sorted(s["from"]) == sorted(frm),
               "%s: step %d from %s, expected %s" % (path, k + 1, s["from"], frm))
    if directions is not None:
        expect(any(parallel(s["direction"], d) for d in directions),
               "%s: step %d along %s, expected one of %s" % (path, k + 1, s["direction"], directions))


def parallel(a, b):
    """a = t b for some t > 0."""
    a, b = [Fraction(x) for x in a], [Fraction(x) for x in b]
    t = [x / y for x, y in zip(a, b) if y != 0]
    return (all((x == 0) == (y == 0) for x, y in zip(a, b)) and t and t[0] > 0
            and all(x == t[0] for x in t))


AXES = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
UP = (0, 0, 1)

# --------------------------------------------------------------------------------------------
# The expected answers, each worked out from the geometry (scripts/make-corpus.py builds it).


def peg(report, path, oracle, through):
    """A peg of the n-gon in the block's hole of the same n-gon: they touch along all n walls,
    whose normals positively span the horizontal plane, so any translation with a horizontal
    part pushes into a wall: only (0, 0, t). Blind: the hole's floor forbids t < 0 and
    nothing is above, so exactly one direction, +z, 1 step. Through: the peg sticks out at
    both ends, so +z and -z, 1 step."""
    common(report, path, 1)
    step_is(report, 0, ["peg"], ["block"], [UP, (0, 0, -1)] if through else [UP], path)
    check_steps(report, oracle)
    for d in [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (1, 0, 1), (1, 1, 100), (-1, 3, -5)]:
        oracle.ask(d, ["peg"], ["block"], "hit", "the walls")
    oracle.ask((0, 0, -1), ["peg"], ["block"], "free" if through else "hit", "the hole's floor")
    oracle.ask(UP, ["peg"], ["block"], "free", "up the hole")


def shaft_bearing(report, path, oracle):
    """The shaft fills the bearing's bore (the same 48-gon): only (0, 0, t) as for the peg;
    its shoulder rests on the bearing's top face, so t < 0 is blocked: +z, 1 step."""
    common(report, path, 1)
    step_is(report, 0, ["shaft"], ["bearing"], [UP], path)
    check_steps(report, oracle)
    oracle.ask((0, 0, -1), ["shaft"], ["bearing"], "hit", "the shoulder")
    oracle.ask((1, 0, 0), ["shaft"], ["bearing"], "hit", "the bore")


def gears(report, path, oracle):
    """The lid's plug fits the housing's pocket, so the lid leaves along +z only, and it is
    free that way: step 1, {lid}. A gear fills its shaft (bore = shaft, one 24-gon) so it moves
    along z only; it rests on its shaft's collar (not -z) and is under the lid (+z blocked
    until the lid is gone); the gears' teeth are prisms along z, so the other gear never
    blocks +z. A shaft sits in a blind hole of the floor (not -z) and its collar is under its
    gear (+z blocked until the gear is gone). So: the lid, then each gear before its own
    shaft, all along +z; 5 steps (5 parts leave the fixed housing one by one: the smallest
    removed set is a single part whenever one can leave)."""
    common(report, path, 5)
    step_is(report, 0, ["lid"], None, [UP], path)
    order = [s["remove"] for s in report["sequence"]]
    flat = [r[0] for r in order if len(r) == 1]
    expect(all(len(r) == 1 for r in order), "%s: a step removes several parts: %s" % (path, order))
    for g, s in (("gear A", "shaft A"), ("gear B", "shaft B")):
        if g in flat and s in flat:
            expect(flat.index(g) < flat.index(s), "%s: %s leaves before %s" % (path, s, g))
    for k, s in enumerate(report["sequence"]):
        expect(parallel(s["direction"], UP), "%s: step %d along %s" % (path, k + 1, s["direction"]))
    check_steps(report, oracle)
    rest = ["housing", "lid", "gear A", "gear B", "shaft A", "shaft B"]
    oracle.ask(UP, ["gear A"], [p for p in rest if p != "gear A"], "hit", "under the lid")
    oracle.ask(UP, ["shaft B"], ["gear B"], "hit", "the collar under the gear")
    oracle.ask((0, 0, -1), ["gear A"], ["shaft A"], "hit", "on the collar")
    oracle.ask((1, 0, 0), ["gear A"], ["shaft A"], "hit", "the bore")
    oracle.ask((1, 0, 0), ["gear A"], ["gear B"], "hit", "the teeth mesh")
    oracle.ask(UP, ["gear A"], ["gear B"], "free", "the teeth are prisms along z")
    oracle.ask((1, 0, 0), ["lid"], ["housing"], "hit", "the plug in the pocket")


def burr3(report, path, oracle, mod):
    """Three crossing sticks, the z stick held. make-corpus.py's voxel check (check_burr)
    shows that neither the x nor the y stick alone can leave the other two (each face
    contact set allows one axis at most, and along it the sweep is blocked), while the two
    together leave the z stick along an axis and then come apart: the first step must
    remove {x stick, y stick} (no single part can go), the second split them: 2 steps."""
    common(report, path, 2)
    pieces = mod.burr3_pieces()
    pair = pieces["x stick"] | pieces["y stick"]
    axes = mod.free_axes(pair, pieces["z stick"])
    step_is(report, 0, ["x stick", "y stick"], ["z stick"], None, path)
    if len(report["sequence"]) == 2:
        expect(sorted(report["sequence"][1]["remove"] + report["sequence"][1]["from"])
               == ["x stick", "y stick"], "%s: step 2 is not the pair's split" % path)
    check_steps(report, oracle)
    for p in ("x stick", "y stick"):
        others = [q for q in ("x stick", "y stick", "z stick") if q != p]
        for d in AXES:
            oracle.ask(d, [p], others, "hit", "%s alone is locked" % p)
    for d in axes:
        oracle.ask(d, ["x stick", "y stick"], ["z stick"], "free", "the voxel check's axis")


def burr6(report, path, oracle, mod):
    """Six notched 2x2x6 sticks, none fixed. The voxel check shows every stick but the key
    locked (one axis at most left open by its face contacts, and that sweep blocked), the key
    free along its axis, and the rest taken apart by single translations afterwards; so the
    first step removes {key} (the smallest removable set) along a free axis of the voxel
    check (an axis is the plainest direction there is), and there are 5 steps (6 parts, one
    group split per step)."""
    common(report, path, 5)
    pieces = mod.burr6_pieces()
    everything = set().union(*pieces.values())
    axes = mod.free_axes(pieces["key"], everything - pieces["key"])
    step_is(report, 0, ["key"], None, axes, path)
    check_steps(report, oracle)
    for p in pieces:
        if p == "key":
            continue
        for d in AXES:
            oracle.ask(d, [p], [q for q in pieces if q != p], "hit", "%s is locked" % p)


def bracket(report, path, oracle):
    """The bracket's tongue fills the plate's slot ([0, 1] x [-2, 2] x [-1/2, 0]: x and y
    blocked both ways), its foot and the tongue rest on the plate (not -z): +z, 1 step."""
    common(report, path, 1)
    step_is(report, 0, ["bracket"], ["plate"], [UP], path)
    check_steps(report, oracle)
    for d in [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, -1), (1, 0, 10)]:
        oracle.ask(d, ["bracket"], ["plate"], "hit", "the tongue in the slot")


def sphere(report, path, oracle):
    """The sphere touches the plate at its lowest pole only (every other point is higher), so
    it leaves along any direction with dz >= 0 (sliding along the plate's top included) and
    no other: 1 step, dz >= 0."""
    common(report, path, 1)
    step_is(report, 0, ["sphere"], ["plate"], None, path)
    if report["sequence"]:
        expect(Fraction(report["sequence"][0]["direction"][2]) >= 0, "%s: the step goes down" % path)
    check_steps(report, oracle)
    oracle.ask((0, 0, -1), ["sphere"], ["plate"], "hit", "into the plate")
    oracle.ask((1, 0, 0), ["sphere"], ["plate"], "free", "sliding on the pole")
    oracle.ask((3, -4, 1), ["sphere"], ["plate"], "free", "up and away")


def run_item(folder, item, segments, mod):
    name = item + ("-%d" % segments if segments else "")
    path = os.path.join(folder, name + ".json")
    report = plan(path)
    if report is None:
        return None
    oracle = Oracle(path)
    if item.startswith("peg"):
        peg(report, path, oracle, item == "peg-through")
    elif item == "burr3":
        burr3(report, path, oracle, mod)
    elif item == "burr6":
        burr6(report, path, oracle, mod)
    else:
        {"shaft-bearing": shaft_bearing, "gears": gears, "bracket": bracket,
         "sphere": sphere}[item](report, path, oracle)
    oracle.run()
    for k, s in enumerate(report["sequence"]):
        print("  %d. remove %s from %s along %s" % (k + 1, s["remove"], s["from"], s["direction"]))
    return report


def split_case(case):
    m = re.fullmatch(r"(peg-blind|peg-through)-(\d+)", case)
    return (m.group(1), int(m.group(2))) if m else (case, None)


def committed_check(folder, item, segments):
    """The committed copy of an item (when there is one) is what the script writes."""
    name = item + ("-%d" % segments if segments else "")
    committed = os.path.join(COMMITTED, name + ".json")
    if not os.path.exists(committed):
        return
    with open(os.path.join(folder, name + ".json")) as f:
        doc = json.load(f)
    files = [name + ".json"] + [p["mesh"] for p in doc["parts"]]
    for f in files:
        if not filecmp.cmp(os.path.join(folder, f), os.path.join(COMMITTED, f), shallow=False):
            fail("examples/assembly/corpus/%s differs from what make-corpus.py writes" % f)


def rotation(q):
    w, x, y, z = q
    n = w * w + x * x + y * y + z * z
    r = [[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]]
    r = [[Fraction(c, n) for c in row] for row in r]
    # exactly orthogonal, determinant 1
    for i in range(3):
        for j in range(3):
            assert sum(r[i][k] * r[j][k] for k in range(3)) == (1 if i == j else 0)
    det = (r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
           + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]))
    assert det == 1
    return r


def apply(r, v):
    return [sum(r[i][j] * Fraction(v[j]) for j in range(3)) for i in range(3)]


def main():
    mod = load_script()
    os.makedirs(WORK, exist_ok=True)
    if CASE.startswith("bad:"):
        kind = CASE[4:]
        folder = os.path.join(WORK, "bad")
        generate(folder, "bad")
        path = os.path.join(folder, "bad-%s.json" % kind)
        r = subprocess.run([POLYCONE, "assembly", path, "--quiet"], capture_output=True, text=True)
        print("  exit %d: %s" % (r.returncode, r.stderr.strip()))
        expect(r.returncode == 2, "%s: exit %d, expected 2" % (path, r.returncode))
        expect(r.stdout == "", "%s: output on an error" % path)
        # the message names the mesh file and the first bad face, edge or triangle(s)
        expect(("bad-%s.obj" % kind) in r.stderr, "%s: the message does not name the mesh" % path)
        want = {"open": r"edge \d+-\d+", "nonmanifold": r"edge \d+-\d+", "inverted": r"face \d+",
                "selfintersecting": r"(triangles|faces) \d+ and \d+"}[kind]
        expect(re.search(want, r.stderr), "%s: the message names no %s" % (path, want))
    elif CASE.startswith("rotated:"):
        item, segments = split_case(CASE[8:])
        base = os.path.join(WORK, "plain")
        generate(base, item, segments)
        plain = run_item(base, item, segments, mod)
        rotations = ROTATIONS if item in ("peg-blind", "burr3") else {"q1": ROTATIONS["q1"]}
        name = item + ("-%d" % segments if segments else "")
        variants = [(key, q, False) for key, q in rotations.items()]
        if item in ("peg-blind", "burr3", "burr6", "bracket"):
            variants.append(("q1-pose", ROTATIONS["q1"], True))
        for key, q, posed in variants:
            r = rotation(q)
            if posed:
                # the plain meshes, each part with the rotation as its "pose" (the reader's path)
                with open(os.path.join(base, name + ".json")) as f:
                    doc = json.load(f)
                rows = [[str(x) for x in row] for row in r]
                for part in doc["parts"]:
                    part["pose"] = {"rotation": rows}
                path = os.path.join(base, name + "-posed.json")
                with open(path, "w") as f:
                    json.dump(doc, f, indent=1)
            else:
                folder = os.path.join(WORK, key)
                generate(folder, item, segments, q)
                path = os.path.join(folder, name + ".json")
            report = plan(path)
            if report is None or plain is None:
                continue
            print("  rotated by %s%s:" % (q, " (as poses)" if posed else ""))
            for k, s in enumerate(report["sequence"]):
                print("  %d. remove %s from %s along %s" % (k + 1, s["remove"], s["from"], s["direction"]))
            expect(report["disassemblable"] == plain["disassemblable"], "%s: another verdict" % path)
            expect(len(report["sequence"]) == len(plain["sequence"]), "%s: another step count" % path)
            expect(report["ndbg"]["extended"].get("complete") is True, "%s: not complete" % path)
            oracle = Oracle(path)
            check_steps(report, oracle)
            back = Oracle(os.path.join(base, name + ".json"))
            rt = [[r[j][i] for j in range(3)] for i in range(3)]  # the inverse
            for k, (a, b) in enumerate(zip(plain["sequence"], report["sequence"])):
                expect(sorted(a["remove"] + a["from"]) == sorted(b["remove"] + b["from"]) or k > 0,
                       "%s: step %d splits another group" % (path, k + 1))
                # the rotated plan's direction, rotated back, is a step of the plain assembly
                back.ask([str(x) for x in apply(rt, b["direction"])], b["remove"], b["from"], "free",
                         "step %d rotated back" % (k + 1))
                if item in ("peg-blind", "shaft-bearing", "bracket", "gears"):
                    # one direction only (+z, worked out above): the step's is the plain one rotated
                    expect(parallel(b["direction"], apply(r, a["direction"])),
                           "%s: step %d along %s, not R %s" % (path, k + 1, b["direction"], a["direction"]))
                if len(plain["sequence"]) == 1 or k == 0:
                    expect(sorted(a["remove"]) == sorted(b["remove"]),
                           "%s: step %d removes %s, not %s" % (path, k + 1, b["remove"], a["remove"]))
            oracle.run()
            back.run()
    else:
        item, segments = split_case(CASE)
        folder = os.path.join(WORK, "plain")
        generate(folder, item, segments)
        committed_check(folder, item, segments)
        run_item(folder, item, segments, mod)
    if failures:
        print("%d failure(s)" % len(failures))
        sys.exit(1)
    print("ok")


if __name__ == "__main__":
    main()
