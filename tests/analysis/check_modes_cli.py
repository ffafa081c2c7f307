"""Golden test of `polycone modes --json` on examples/modes: the counts derived by hand in
test_modes.cpp, the report's keys, and every witness twist checked against its mode here,
from the point velocity v + omega x x in exact fractions (not polycone's contact rows).

    check_modes_cli.py POLYCONE EXAMPLES_DIR
"""
import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

# file: (contacting/separating modes, sticking/sliding modes or None when not derived)
EXPECTED = {
    "box_on_table.json": (4, 10),
    "box_in_corner.json": (10, 10),
    "peg_in_hole.json": (2, 2),
    "cube_on_plane.json": (10, None),
}


def point_velocity(planar, x, dq):
    if planar:
        return [dq[0] - dq[2] * x[1], dq[1] + dq[2] * x[0]]
    return [dq[0] + dq[4] * x[2] - dq[5] * x[1], dq[1] + dq[5] * x[0] - dq[3] * x[2],
            dq[2] + dq[3] * x[1] - dq[4] * x[0]]


def tangents(planar, n):
    if planar:
        return [[-n[1], n[0]]]
    t1 = [Fraction(1), Fraction(0), Fraction(0)] if n[0] == 0 and n[1] == 0 else [-n[1], n[0], Fraction(0)]
    t2 = [n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]]
    return [t1, t2]


def sign(x):
    return (x > 0) - (x < 0)


def check_mode(scene, mode, where):
    planar = scene["space"] == "planar"
    dq = [Fraction(x) for x in mode["twist"]]
    for i, c in enumerate(scene["contacts"]):
        x = [Fraction(v) for v in c["point"]]
        normals = c.get("normals", [c.get("normal")])
        v = point_velocity(planar, x, dq)
        rates = [sum(Fraction(a) * b for a, b in zip(n, v)) for n in normals]
        g = min(rates) if c.get("combine") == "any" else max(rates)
        if i in mode["contacting"]:
            assert g == 0, f"{where}: contact {i} should stay in contact, rate {g}"
            s = mode["sliding"].get(str(i))
            if s is None:
                continue
            if s == "sticking":
                assert all(u == 0 for u in v), f"{where}: contact {i} should stick"
                continue
            k = mode.get("tangent_normals", {}).get(str(i), 0)
            got = [sign(sum(Fraction(a) * b for a, b in zip(t, v)))
                   for t in tangents(planar, [Fraction(a) for a in normals[k]])]
            want = ([1] if s == "left" else [-1]) if planar else s
            assert got == want, f"{where}: contact {i} slides {got}, report says {s}"
        else:
            assert g < 0, f"{where}: contact {i} should separate, rate {g}"
            assert i in mode["separating"], where


def main():
    polycone, examples = sys.argv[1], Path(sys.argv[2])
    for name, (contacting, sliding) in EXPECTED.items():
        path = examples / name
        scene = json.loads(path.read_text())
        for friction in (False, True):
            args = [polycone, "modes", str(path), "--json"] + (["--friction"] if friction else [])
            report = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
            assert report["counts"]["contacting"] == contacting, (name, report["counts"])
            if friction and sliding is not None:
                assert report["counts"]["sliding"] == sliding, (name, report["counts"])
            assert len(report["modes"]) == report["counts"]["sliding" if friction else "contacting"]
            keys = set()
            for n, mode in enumerate(report["modes"]):
                assert {"contacting", "sliding", "twist"} <= mode.keys()
                check_mode(scene, mode, f"{name} mode {n + 1}")
                key = json.dumps([mode["contacting"], mode["sliding"], mode.get("normals")], sort_keys=True)
                assert key not in keys, f"{name}: mode {n + 1} repeats"
                keys.add(key)
        text = subprocess.run([polycone, "modes", str(path)], check=True, capture_output=True,
                              text=True).stdout
        assert f"contacting/separating modes  {contacting}\n" in text, text
    print("ok")


if __name__ == "__main__":
    main()
