#!/usr/bin/env python3
"""Pictures are written before the report (issue 31, item 4): a reader that closes the
standard output at once (`polycone analyze s.json --svg s.svg | head`) ends the run with
SIGPIPE on the report's first write, and the pictures must already be whole on disk.

    check_pipe.py --polycone BIN --source DIR --out DIR
"""
import argparse
import os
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
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
