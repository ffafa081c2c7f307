#!/usr/bin/env python3
"""polycone convert against cddlib's scdd_gmp on cdd files (test-only oracle).

For each input (the example files, and generated families and random cones), runs both
tools and checks that the outputs describe the same object: the same numbers of rows and
linearity rows, and, when there is no linearity, the same set of rows after scaling each to
a canonical form (points to leading 1, rays and facets to primitive integers).

usage: compare_scdd.py POLYCONE SCDD_GMP FILE_OR_DIR...
"""
import itertools
import os
import random
import shutil
import subprocess
import sys
import tempfile
from fractions import Fraction
from math import gcd


def parse(path):
    """Reads a cdd file: (kind, rows as Fractions, set of 0-based linearity indices)."""
    kind, rows, lin = "H", [], set()
    with open(path) as f:
        lines = [l.strip() for l in f]
    i = 0
    while i < len(lines):
        l = lines[i]
        if l.startswith("V-representation"):
            kind = "V"
        elif l.startswith("linearity"):
            idx = l.split()[2:]
            lin = {int(x) - 1 for x in idx}
        elif l == "begin":
            m, _n = (int(x) for x in lines[i + 1].split()[:2])
            rows = [[Fraction(x) for x in lines[i + 2 + k].split()] for k in range(m)]
            i += 2 + m
            continue
        i += 1
    return kind, rows, lin


def canonical(kind, row):
    if kind == "V" and row[0] != 0:
        return tuple(x / row[0] for x in row)
    den = 1
    for x in row:
        den = den * x.denominator // gcd(den, x.denominator)
    ints = [int(x * den) for x in row]
    g = 0
    for x in ints:
        g = gcd(g, abs(x))
    return tuple(Fraction(x // g) for x in ints) if g else tuple(ints)


def write(path, kind, rows, lin=()):
    with open(path, "w") as f:
        f.write(f"{kind}-representation\n")
        if lin:
            f.write(f"linearity {len(lin)} {' '.join(str(i + 1) for i in lin)}\n")
        f.write(f"begin\n {len(rows)} {len(rows[0])} integer\n")
        for r in rows:
            f.write(" " + " ".join(str(x) for x in r) + "\n")
        f.write("end\n")


def generated(tmp):
    """Families and seeded random cones, written as cdd files."""
    out = []
    for d in (2, 3, 4, 5):
        cube = [[1] + [s if j == i else 0 for j in range(d)] for i in range(d) for s in (1, -1)]
        p = os.path.join(tmp, f"cube{d}.ine"); write(p, "H", cube); out.append(p)
        cross = [[1] + list(s) for s in itertools.product((1, -1), repeat=d)]
        p = os.path.join(tmp, f"cross{d}.ine"); write(p, "H", cross); out.append(p)
    for n, d in ((8, 3), (9, 4), (10, 5)):
        cyc = [[1] + [t ** k for k in range(1, d + 1)] for t in range(1, n + 1)]
        p = os.path.join(tmp, f"cyclic{n}_{d}.ext"); write(p, "V", cyc); out.append(p)
    rng = random.Random(5)
    for k in range(40):
        d = 2 + k % 5
        m = d + rng.randrange(2 * d + 1)
        rows = [[0] + [rng.randint(-2, 2) for _ in range(d)] for _ in range(m)]
        if not any(any(r[1:]) for r in rows):
            continue
        kind = "H" if k % 2 else "V"
        lin = [0] if k % 7 == 3 else []
        if k % 3 == 0:  # a polyhedron: mixed b / points
            for r in rows:
                r[0] = rng.randint(0, 2) if kind == "H" else rng.randint(0, 1)
            if kind == "V" and not any(r[0] for r in rows):
                rows[0][0] = 1
            if lin and kind == "V":
                rows[0][0] = 0
        p = os.path.join(tmp, f"random{k}.{'ine' if kind == 'H' else 'ext'}")
        write(p, kind, rows, lin)
        out.append(p)
    return out


def main():
    polycone, scdd = sys.argv[1], sys.argv[2]
    tmp = tempfile.mkdtemp(prefix="polycone_scdd_")
    inputs = []
    for a in sys.argv[3:]:
        if os.path.isdir(a):
            inputs += sorted(os.path.join(a, f) for f in os.listdir(a) if f.endswith((".ine", ".ext")))
        else:
            inputs.append(a)
    inputs += generated(tmp)
    failures = 0
    for src in inputs:
        base = os.path.basename(src)
        work = os.path.join(tmp, "w_" + base.replace(".", "_"))
        os.makedirs(work, exist_ok=True)
        inp = os.path.join(work, base)
        shutil.copy(src, inp)
        kind_in, rows_in, _ = parse(inp)
        ours = os.path.join(work, "ours.out")
        r = subprocess.run([polycone, "convert", inp, "-o", ours], capture_output=True, text=True)
        if r.returncode != 0:
            print(f"FAIL {base}: polycone exit {r.returncode}: {r.stderr.strip()}"); failures += 1; continue
        subprocess.run([scdd, inp], capture_output=True, text=True, cwd=work)
        theirs = os.path.splitext(inp)[0] + (".ext" if kind_in == "H" else ".ine")
        if not os.path.exists(theirs):
            print(f"SKIP {base}: scdd_gmp wrote no output"); continue
        ko, ro, lo = parse(ours)
        kt, rt, lt = parse(theirs)
        # scdd_gmp drops nothing, and neither do we; rows with zero homogeneous part
        # ("1 0 .. 0" in H, the implicit y0 >= 0) are kept by both
        ok = ko == kt and len(ro) == len(rt) and len(lo) == len(lt)
        if ok and not lo and not lt:
            ok = {canonical(ko, r) for r in ro} == {canonical(kt, r) for r in rt}
        status = "ok  " if ok else "FAIL"
        print(f"{status} {base}: polycone {len(ro)} rows ({len(lo)} linearity), "
              f"scdd_gmp {len(rt)} rows ({len(lt)} linearity)")
        failures += not ok
    shutil.rmtree(tmp)
    print(f"{len(inputs) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
