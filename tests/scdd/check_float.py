#!/usr/bin/env python3
"""polycone convert --float prints only answers verified exactly (issue 10, part 5).

  - the cyclic polytope C(30, 6) as a V file: the double path alone finds 1282 of its 3250
    facets; --float must print the exact answer (the bytes of `polycone convert`, but for
    the number type), which scdd_gmp confirms, say on stderr in one line that it
    recomputed, and exit 0;
  - simple cones (the example cube, the octahedron, a product of simplices): verified,
    nothing on stderr, the exact answer;
  - seeded random cones and polyhedra: the printed answer is the exact one, every time,
    with one line on stderr exactly when the verification declined.

usage: check_float.py POLYCONE SCDD_GMP EXAMPLES_DIR
"""
import os
import random
import subprocess
import sys
import tempfile

from compare_scdd import canonical, parse, write


def without_number_type(text):
    """The cdd text with the number type (integer / rational / real) blanked."""
    lines = text.split("\n")
    for i, line in enumerate(lines):
        if line == "begin" and i + 1 < len(lines):
            lines[i + 1] = " ".join(lines[i + 1].split()[:2])
    return "\n".join(lines)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def check(polycone, path, expect_recomputed=None):
    """--float against the exact answer on one file; returns a failure message or ''."""
    exact = run([polycone, "convert", path])
    fl = run([polycone, "convert", path, "--float"])
    name = os.path.basename(path)
    if exact.returncode != 0 or fl.returncode != 0:
        return f"{name}: exit {exact.returncode} / {fl.returncode}: {fl.stderr.strip()}"
    if without_number_type(fl.stdout) != without_number_type(exact.stdout):
        return f"{name}: --float printed another answer than the exact conversion"
    note = fl.stderr.strip()
    if note and ("\n" in note or "not verified" not in note):
        return f"{name}: stderr is not one line saying the answer was not verified: {note!r}"
    if expect_recomputed is not None and bool(note) != expect_recomputed:
        return f"{name}: expected {'a' if expect_recomputed else 'no'} note, got {note!r}"
    return ""


def main():
    polycone, scdd, examples = sys.argv[1:4]
    tmp = tempfile.mkdtemp(prefix="polycone_float_")
    failures = []

    # the cyclic polytope: the double path is wrong, the printed answer is the exact one
    cyclic = os.path.join(tmp, "cyclic30_6.ext")
    write(cyclic, "V", [[1] + [t ** k for k in range(1, 7)] for t in range(1, 31)])
    failures.append(check(polycone, cyclic, expect_recomputed=True))
    out = os.path.join(tmp, "ours.ine")
    run([polycone, "convert", cyclic, "--float", "-o", out])
    _, ours, _ = parse(out) if os.path.exists(out) else ("H", [], set())
    if len(ours) != 3250:
        failures.append(f"cyclic30_6.ext: --float printed {len(ours)} facets, not 3250")
    run([scdd, cyclic])  # writes cyclic30_6.ine beside it
    _, theirs, _ = parse(os.path.join(tmp, "cyclic30_6.ine"))
    if {canonical("H", x) for x in ours} != {canonical("H", x) for x in theirs}:
        failures.append("cyclic30_6.ext: --float's facets are not scdd_gmp's")

    # simple cones: verified, silently
    for name in ("cube3.ine", "octahedron.ext"):
        failures.append(check(polycone, os.path.join(examples, name), expect_recomputed=False))
    prod = os.path.join(tmp, "prodsimp_2x3.ine")
    rows = [[0] + [1 if j == i else 0 for j in range(5)] for i in range(5)]
    rows += [[1, -1, -1, 0, 0, 0], [1, 0, 0, -1, -1, -1]]
    write(prod, "H", rows)
    failures.append(check(polycone, prod, expect_recomputed=False))

    # seeded random cones and polyhedra
    rng = random.Random(10)
    notes = 0
    for k in range(60):
        d = 2 + k % 6
        m = 1 + rng.randrange(3 * d)
        rows = [[0] + [rng.randint(-3, 3) for _ in range(d)] for _ in range(m)]
        if not any(any(r[1:]) for r in rows):
            continue
        kind = "H" if k % 2 else "V"
        if k % 4 == 1:  # a polyhedron
            for r in rows:
                r[0] = rng.randint(0, 3)
        elif k % 4 == 2 and kind == "V":  # a polytope
            for r in rows:
                r[0] = 1
        p = os.path.join(tmp, f"random{k}.{'ine' if kind == 'H' else 'ext'}")
        write(p, kind, rows, [0] if k % 9 == 4 and kind == "H" else [])
        failures.append(check(polycone, p))
        notes += bool(run([polycone, "convert", p, "--float"]).stderr.strip())

    failures = [f for f in failures if f]
    for f in failures:
        print("FAIL", f)
    print(f"{len(failures)} failed; {notes} of the random inputs were recomputed exactly")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
