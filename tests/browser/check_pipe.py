#!/usr/bin/env python3
"""Pictures are written before the report (issue 31, item 4): a reader that closes the
standard output at once (`polycone analyze s.json --svg s.svg | head`) ends the run with
SIGPIPE on the report's first write, and the pictures must already be whole on disk.

    check_pipe.py --polycone BIN --source DIR --out DIR
"""
import argparse
import json
import os
import re
import signal
import subprocess
import sys


def run_closed(cmd):
    """Runs cmd with its stdout a pipe whose reading end is closed before it writes."""
    r, w = os.pipe()
    os.close(r)  # nobody reads: the first write gets SIGPIPE (or EPIPE)
    p = subprocess.run(cmd, stdout=w, stderr=subprocess.PIPE, text=True)
    os.close(w)
    return p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--polycone", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--html", action="store_true", help="also check --html (a viewer build)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    ex = os.path.join(args.source, "examples")
    runs = [
        ("analyze", [f"{ex}/scenes/fig5.json"], [("--svg", "fig5.svg", b"</svg>")]),
        ("assembly", [f"{ex}/assembly/puzzle.json"], [("--svg", "puzzle.svg", b"</svg>")]),
        ("synth", ["grasp", f"{ex}/synthesis/l_part.json", "-k", "7", "--best", "3"],
         [("--svg", "l_part.svg", b"</svg>")]),
        ("synth", ["fixture", f"{ex}/synthesis/fixture_l_plate.json", "--lattice", "1"],
         [("--svg", "fixture.svg", b"</svg>")]),
    ]
    if args.html:
        runs[0][2].append(("--html", "fig5.html", b"</html>"))
        runs.append(("modes", [f"{ex}/modes/box_on_table.json"], [("--html", "modes.html", b"</html>")]))
        runs.append(("analyze", [f"{ex}/geometry/peg_in_hole_obj.json"],
                     [("--html", "peg.html", b"</html>")]))
    failed = passed = 0
    for command, inputs, pictures in runs:
        cmd = [args.polycone, command] + inputs
        paths = []
        for option, name, _ in pictures:
            path = os.path.join(args.out, name)
            if os.path.exists(path):
                os.remove(path)
            cmd += [option, path]
            paths.append(path)
        p = run_closed(cmd)
        problems = []
        # killed by SIGPIPE, or (SIGPIPE ignored) the report's write refused: exit 2
        if p.returncode not in (-signal.SIGPIPE, 2, 128 + signal.SIGPIPE):
            problems.append(f"exit {p.returncode}, expected death by SIGPIPE; stderr {p.stderr!r}")
        for (option, name, end), path in zip(pictures, paths):
            if not os.path.exists(path):
                problems.append(f"{option} {name}: not written")
                continue
            with open(path, "rb") as f:
                text = f.read()
            if not text.rstrip().endswith(end):
                problems.append(f"{option} {name}: cut short ({len(text)} bytes, no {end!r} at its end)")
        label = " ".join([command] + [os.path.basename(i) for i in inputs] + [o for o, _, _ in pictures])
        if problems:
            failed += 1
            print("FAIL " + label)
            for x in problems:
                print("  " + x)
        else:
            passed += 1
            print("ok   " + label)
    problems = time_limit(args, ex)
    print(("FAIL" if problems else "ok  ") + " synth grasp --svg at the time limit")
    for x in problems:
        print("  " + x)
    failed, passed = failed + bool(problems), passed + (not problems)
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


def time_limit(args, ex):
    """synth grasp --svg at --time-limit: the picture of the best grasps so far is written
    before the exit code 3, and it draws the grasps the report lists (a box with friction and
    386 candidates: its 9.5 million 3-subsets take minutes)."""
    scene = os.path.join(args.out, "box_friction.json")
    with open(scene, "w") as f:
        json.dump({"polycone": 1, "name": "a box with friction, candidates every 1/4",
                   "space": "spatial", "object": {"mesh": os.path.abspath(f"{ex}/synthesis/box.off")},
                   "friction": "1/2", "candidates": {"spacing": "1/4"}}, f)
    svg = os.path.join(args.out, "box_friction.svg")
    if os.path.exists(svg):
        os.remove(svg)
    p = subprocess.run([args.polycone, "synth", "grasp", scene, "-k", "3", "--best", "3",
                        "--time-limit", "1", "--json", "--svg", svg],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 3:
        return [f"exit {p.returncode}, expected 3 (the time limit); stderr {p.stderr!r}"]
    if not p.stdout.strip():  # a machine too slow to reach the search in 1 s: no report
        return [f"{svg} written with no report"] if os.path.exists(svg) else []
    grasps = json.loads(p.stdout)["grasps"]
    if not grasps:  # a machine too slow to close any subset in 1 s: nothing to draw
        return [f"{svg} written with no grasp to draw"] if os.path.exists(svg) else []
    if not os.path.exists(svg):
        return [f"{len(grasps)} grasps so far, and no picture"]
    with open(svg) as f:
        text = f.read()
    problems = [] if text.rstrip().endswith("</svg>") else ["the picture is cut short"]
    if "(so far)" not in text:
        problems.append("the picture does not say its grasps are the best so far")
    for k, g in enumerate(grasps):
        row = f">{k + 1}. " + "\u03b5 = "
        names = ", ".join(f"c{i}" for i in g["candidates"])
        if not any(line.endswith(names) for line in re.findall(re.escape(row) + r"[^<]*", text)):
            problems.append(f"grasp {k + 1} ({names}) is not in the picture's ranked list")
    return problems


if __name__ == "__main__":
    sys.exit(main())
