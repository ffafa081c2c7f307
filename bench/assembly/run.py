#!/usr/bin/env python3
"""The assembly benchmark of issue 28: generates the corpus (scripts/make-corpus.py) and times
`polycone assembly --json` on each item, one run each, printing a table.

  python3 bench/assembly/run.py [--polycone PATH] [--work DIR] [--only ITEM ...]
                                [--time-limit S]

Items: the peg in a blind and in a through hole of 48, 256 and 1024 segments, the shaft in
its bearing, the gears, the three- and six-piece burrs, the bracket, the noisy sphere on a
plate, and two boxes of 101,568 triangles each (their pair relations: contacts, pieces,
sweeps). Columns: triangles (all parts' faces, triangulated), seconds (wall clock of the whole
command), the verdict (`disassemblable`: yes / no / undetermined, or the exit code), steps,
the first step, the extended NDBG's cells and completeness, and the convex pieces when the
report gives them. Targets (issue 28): the 256-segment peg under 2 s, the 1024-segment one
under 20 s, the two boxes under 5 s.
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

ITEMS = [("peg-blind-48", "peg-blind", 48), ("peg-blind-256", "peg-blind", 256),
         ("peg-blind-1024", "peg-blind", 1024), ("peg-through-48", "peg-through", 48),
         ("peg-through-256", "peg-through", 256), ("peg-through-1024", "peg-through", 1024),
         ("shaft-bearing", "shaft-bearing", None), ("gears", "gears", None),
         ("burr3", "burr3", None), ("burr6", "burr6", None), ("bracket", "bracket", None),
         ("sphere", "sphere", None), ("boxes", "boxes", None)]


def triangles(folder, doc):
    n = 0
    for p in doc["parts"]:
        with open(os.path.join(folder, p["mesh"])) as f:
            for line in f:
                if line.startswith("f "):
                    n += len(line.split()) - 3
    return n


def pieces_of(report):
    """The convex pieces, if the report says (a "pieces" count per part or in total)."""
    for key in ("pieces", "convex_pieces"):
        if key in report:
            v = report[key]
            return sum(v.values()) if isinstance(v, dict) else v
    parts = report.get("parts", [])
    if parts and all("pieces" in p for p in parts):
        return sum(p["pieces"] for p in parts)
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--polycone", default=os.path.join(ROOT, "build", "polycone"))
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "bench-assembly"))
    ap.add_argument("--only", action="append")
    ap.add_argument("--time-limit", default="120")
    args = ap.parse_args()
    script = os.path.join(ROOT, "scripts", "make-corpus.py")
    items = [i for i in ITEMS if not args.only or i[0] in args.only]
    os.makedirs(args.work, exist_ok=True)
    for name, item, seg in items:
        cmd = [sys.executable, script, args.work, "--only", item]
        if seg:
            cmd += ["--segments", str(seg)]
        subprocess.run(cmd, check=True)
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True).stdout.strip()
    print("polycone assembly --json, one run each, %s, HEAD %s, --time-limit %s"
          % (args.polycone, rev, args.time_limit))
    head = "| item | triangles | seconds | verdict | steps | first step | cells (complete) | pieces |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for name, _, _ in items:
        path = os.path.join(args.work, name + ".json")
        with open(path) as f:
            doc = json.load(f)
        tri = triangles(args.work, doc)
        t0 = time.perf_counter()
        r = subprocess.run([args.polycone, "assembly", path, "--json", "--quiet", "--time-limit",
                            args.time_limit], capture_output=True, text=True)
        dt = time.perf_counter() - t0
        if r.returncode != 0:
            msg = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
            print("| %s | %d | %.2f | exit %d | | %s | | |" % (name, tri, dt, r.returncode, msg[:90]))
            continue
        rep = json.loads(r.stdout)
        verdict = {True: "yes", False: "no", None: "undetermined"}[rep["disassemblable"]]
        seq = rep["sequence"]
        first = ("{%s} along (%s)" % (", ".join(seq[0]["remove"]), ", ".join(map(str, seq[0]["direction"])))
                 if seq else "")
        ext = rep["ndbg"]["extended"]
        cells = "%d (%s)" % (len(ext["cells"]), "yes" if ext.get("complete") else "no")
        pieces = pieces_of(rep)
        print("| %s | %d | %.2f | %s | %d | %s | %s | %s |" % (
            name, tri, dt, verdict, len(seq), first, cells, "" if pieces is None else pieces))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
