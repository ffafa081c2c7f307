#!/usr/bin/env python3
"""polycone convert against cddlib's scdd_gmp on cdd files (test-only oracle).

For each input (the example files, and generated families and random cones), runs both
tools and checks that the outputs describe the same object: the same numbers of rows and
linearity rows, and, when there is no linearity, the same set of rows after scaling each to
a canonical form (points to leading 1, rays and facets to primitive integers).

With linearity, for a cone (a homogeneous file), it also checks that the two outputs
describe the same object modulo the lineality space: polycone's linearity rows are
orthogonal to every input row and in echelon form (so independent: the whole space), and
the other rows, mapped by v -> (v . g for every input row g) (whose kernel is that space),
give the same set of primitive vectors.

--high-lineality replaces the generated inputs by cones with a lineality space of
dimension close to the ambient one (issue 10): 10 rows in R^200, 20 in R^500, one
half-space in R^1999 (the rows of bench_convert's lineality family, the same seeds), and
the span side of 10 rays in R^200; on the homogeneous ones `polycone info --json` must
report scdd_gmp's lineality dimension and number of extreme rays or facets.

usage: compare_scdd.py [--high-lineality] POLYCONE SCDD_GMP FILE_OR_DIR...
"""
import itertools
import json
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
            rows = [[Fraction(x) if "/" in x else int(x) for x in lines[i + 2 + k].split()]
                    for k in range(m)]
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


def primitive(v):
    """v as a tuple of integers, scaled by a positive number to gcd 1."""
    den = 1
    for x in v:
        if isinstance(x, Fraction):
            den = den * x.denominator // gcd(den, x.denominator)
    ints = [int(x * den) for x in v]
    g = 0
    for x in ints:
        g = gcd(g, abs(x))
    return tuple(x // g for x in ints) if g else tuple(ints)


def same_modulo_lineality(rows_in, ours, lin_ours, theirs, lin_theirs):
    """For a cone: our linearity rows orthogonal to the input and in echelon form, and both
    tools' other rows the same set once mapped by v -> (v . g for g in the input rows)."""
    inputs = [r[1:] for r in rows_in]
    lead = -1
    for i in sorted(lin_ours):
        v = ours[i][1:]
        if any(sum(a * b for a, b in zip(v, g) if a and b) != 0 for g in inputs):
            return False, "a linearity row is not orthogonal to the input"
        first = next((j for j, x in enumerate(v) if x != 0), None)
        if first is None or first <= lead:
            return False, "the linearity rows are not in echelon form"
        lead = first

    def images(rows, lin):
        return {primitive([sum(a * b for a, b in zip(r[1:], g) if a and b) for g in inputs])
                for k, r in enumerate(rows) if k not in lin}

    if images(ours, lin_ours) != images(theirs, lin_theirs):
        return False, "different rows modulo the lineality space"
    return True, ""


def lineality_inputs(tmp):
    """Cones with a lineality space of dimension close to the ambient one: the rows of
    bench_convert's lineality family (random.Random(1000 d + m).randint(-9, 9))."""
    out = []
    for kind, d, m in (("H", 200, 10), ("H", 500, 20), ("H", 1999, 1), ("V", 200, 10)):
        rng = random.Random(1000 * d + m)
        rows = [[0] + [rng.randint(-9, 9) for _ in range(d)] for _ in range(m)]
        p = os.path.join(tmp, f"lin_d{d:04d}_m{m:03d}.{'ine' if kind == 'H' else 'ext'}")
        write(p, kind, rows)
        out.append(p)
    return out


def check_info(polycone, inp, kind_in, theirs, lin_theirs):
    """polycone info --json reports scdd_gmp's lineality dimension and ray / facet count."""
    r = subprocess.run([polycone, "info", inp, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        return False, f"info exit {r.returncode}: {r.stderr.strip()}"
    info = json.loads(r.stdout)
    if kind_in == "H":
        want = {"lineality_dimension": len(lin_theirs), "extreme_rays": len(theirs) - len(lin_theirs)}
    else:
        want = {"implicit_equalities": len(lin_theirs), "facets": len(theirs) - len(lin_theirs)}
    got = {k: info[k] for k in want}
    return got == want, f"info {got}, scdd_gmp {want}"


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
    args = sys.argv[1:]
    high_lineality = "--high-lineality" in args
    args = [a for a in args if a != "--high-lineality"]
    polycone, scdd = args[0], args[1]
    tmp = tempfile.mkdtemp(prefix="polycone_scdd_")
    inputs = []
    for a in args[2:]:
        if os.path.isdir(a):
            inputs += sorted(os.path.join(a, f) for f in os.listdir(a) if f.endswith((".ine", ".ext")))
        else:
            inputs.append(a)
    inputs += lineality_inputs(tmp) if high_lineality else generated(tmp)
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
        why = "" if ok else "different counts"
        cone = all(r[0] == 0 for r in rows_in)
        if ok and not lo and not lt:
            ok = {canonical(ko, r) for r in ro} == {canonical(kt, r) for r in rt}
            why = "" if ok else "different rows"
        elif ok and cone:
            ok, why = same_modulo_lineality(rows_in, ro, lo, rt, lt)
        if ok and high_lineality and cone:
            ok, why = check_info(polycone, inp, kind_in, rt, lt)
        status = "ok  " if ok else "FAIL"
        print(f"{status} {base}: polycone {len(ro)} rows ({len(lo)} linearity), "
              f"scdd_gmp {len(rt)} rows ({len(lt)} linearity){'' if ok else ': ' + why}")
        failures += not ok
    shutil.rmtree(tmp)
    print(f"{len(inputs) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
