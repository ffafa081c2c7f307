#!/usr/bin/env python3
"""The Python module's costs, recorded (never a pass or fail):

1. overhead per call: the same small questions through `import polycone` and as a C++
   loop in the same build (the benchmark's own module _polycone_bench,
   bench/python/bench_hooks.cpp), so the difference is what the
   Python layer adds (argument conversion to GMP, the result objects, the lock, the GIL);
2. polycone from Python, exact, against cddlib's library in GMP and in double precision,
   loaded with ctypes (libcddgmp.so, libcdd.so from Debian's libcdd-dev), on the shared
   yardstick's robotics-size instances: contact wrench cones of feet and boxes and random
   cones in R^3 and R^6.

cddlib is called in-process through ctypes rather than through its scdd/scdd_gmp programs
so that both sides are timed on the same region, as the yardstick's drivers time it: the
conversion from a prebuilt input (cddlib: dd_DDMatrix2Poly + dd_CopyGenerators or
dd_CopyInequalities; polycone: Cone.from_face/from_span on Python lists + .rays/.faces,
i.e. including the conversion of every number from and to Python ints). The programs
would add process start-up, file parsing and printing to cddlib's side only. As in the
yardstick, the double-precision cddlib gets its input rows scaled to max-abs 1.

usage:
  PYTHONPATH=build/python python3 bench/python/bench_python.py [--instances DIR] [--quick]
DIR holds the yardstick's instances (python3 ../shared/bench/gen.py --out DIR); without it
they are generated into a temporary folder when ../shared/bench/gen.py is there, else only
part 1 runs. Timing: one warm-up call, then batches of >= 10 ms for 0.3 s (3..15 batches),
the median per call; a call over 1 s is timed once.
"""
from __future__ import annotations

import argparse
import ctypes
import ctypes.util
import os
import statistics
import subprocess
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path

import polycone
from polycone import Cone
import _polycone_bench  # bench/python/bench_hooks.cpp, built beside the package

DD_NO_ERROR = 17  # the last value of cddlib's dd_ErrorType (cddtypes.h)
HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

ROBOTICS = [
    "cwc_foot_e4.ext", "cwc_2feet_e4.ext", "cwc_foot_e8.ext", "cwc_2feet_e8.ext",
    "cwc_box_k06_e4.ext", "cwc_box_k12_e4.ext", "cwc_box_k24_e4.ext", "cwc_box_k12_e8.ext",
    "randsph_d6_m016.ine", "randsph_d6_m032.ine", "randsph_d6_m064.ine", "randsph_d6_m032.ext",
    "randsph_d3_m200.ine", "randhs_d6_m200.ine",
]


def measure(fn, target=0.3, batch=0.01, long=1.0):
    """Median seconds per call (the yardstick's protocol, src/bench_common.h)."""
    t = time.perf_counter()
    fn()
    first = time.perf_counter() - t
    if first > long:
        return first, 1
    reps = max(1, int(batch / max(first, 1e-9)))
    samples, spent = [], 0.0
    while (spent < target or len(samples) < 3) and len(samples) < 15:
        t = time.perf_counter()
        for _ in range(reps):
            fn()
        dt = time.perf_counter() - t
        samples.append(dt / reps)
        spent += dt
    return statistics.median(samples), reps * len(samples)


def measure_cpp(what, rows, vector):
    """Median seconds per call of the C++ loop, by the same protocol."""
    seconds, _ = _polycone_bench.time_calls(what, rows, vector or [], 1)
    reps = max(1, int(0.01 / max(seconds, 1e-9)))
    samples, spent = [], 0.0
    while (spent < 0.3 or len(samples) < 3) and len(samples) < 15:
        dt, _ = _polycone_bench.time_calls(what, rows, vector or [], reps)
        samples.append(dt / reps)
        spent += dt
    return statistics.median(samples)


# ---- part 1: overhead per call ----


def overhead():
    fig5_a1 = [[0, 1, 1], [-1, 1, -2], [0, -1, 0], [0, -1, -2]]
    cube7 = polycone.Scene.from_file(ROOT / "examples" / "scenes" / "cube_7_contacts.json")
    rows7 = [r for rs in cube7.contact_vectors() for r in rs]
    quad6 = [[-1 if i == j else 0 for j in range(6)] for i in range(6)]
    cases = [
        ("Fig. 5 piece A1 (3 x 4): rays", "rays", fig5_a1, None, lambda: Cone.from_face(fig5_a1).rays),
        ("Fig. 5 piece A1: is_nonzero", "is_nonzero", fig5_a1, None, lambda: Cone.from_face(fig5_a1).is_nonzero()),
        ("orthant of R^6: contains", "contains", quad6, [1, 2, 3, 4, 5, 6],
         lambda: Cone.from_face(quad6).contains([1, 2, 3, 4, 5, 6])),
        ("orthant of R^6: rays", "rays", quad6, None, lambda: Cone.from_face(quad6).rays),
        ("cube, 7 contacts (6 x 7): is_form_closed", "is_form_closed", rows7, None,
         lambda: polycone.is_form_closed(rows7)),
    ]
    print("\n## Overhead per call: Python against the C++ API (same build, same process)\n")
    print("| call | C++ us | Python us | added us | ratio |")
    print("|---|---:|---:|---:|---:|")
    for name, what, rows, vector, fn in cases:
        cpp = measure_cpp(what, rows, vector)
        py, _ = measure(fn)
        print(f"| {name} | {cpp * 1e6:.2f} | {py * 1e6:.2f} | {(py - cpp) * 1e6:.2f} | {py / cpp:.2f} |")
    # the same call from numpy arrays and from Fractions
    import numpy as np

    arr = np.array(fig5_a1, dtype=np.int64)
    arr_f = arr.astype(np.float64)
    frac = [[Fraction(x) for x in r] for r in fig5_a1]
    print("\n| input of Cone.from_face(A1).rays | Python us |")
    print("|---|---:|")
    for label, rows in (("list of ints", fig5_a1), ("numpy int64", arr), ("numpy float64", arr_f),
                        ("list of Fractions", frac)):
        t, _ = measure(lambda: Cone.from_face(rows).rays)
        print(f"| {label} | {t * 1e6:.2f} |")
    batch = [rows7] * 10000
    stack = np.array(batch, dtype=np.int64)
    print("\n| form_closed_batch, 10000 sets of the 7 contacts | 1 thread us/set | 2 threads us/set |")
    print("|---|---:|---:|")
    for label, sets in (("list of lists of ints", batch), ("numpy int64 array (10000, 7, 6)", stack)):
        t1, _ = measure(lambda: polycone.form_closed_batch(sets, threads=1))
        t2, _ = measure(lambda: polycone.form_closed_batch(sets, threads=2))
        print(f"| {label} | {t1 / 1e4 * 1e6:.2f} | {t2 / 1e4 * 1e6:.2f} |")


# ---- part 2: against cddlib through ctypes ----


class Cdd:
    """cddlib's library through ctypes: read a file, convert, copy the output, free."""

    def __init__(self, name):
        self.lib = ctypes.CDLL(name)
        self.libc = ctypes.CDLL(ctypes.util.find_library("c"))
        self.libc.fopen.restype = ctypes.c_void_p
        self.libc.fopen.argtypes = [ctypes.c_char_p, ctypes.c_char_p]
        self.libc.fclose.argtypes = [ctypes.c_void_p]
        lib = self.lib
        lib.dd_set_global_constants()
        lib.dd_PolyFile2Matrix.restype = ctypes.c_void_p
        lib.dd_PolyFile2Matrix.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int)]
        lib.dd_DDMatrix2Poly.restype = ctypes.c_void_p
        lib.dd_DDMatrix2Poly.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int)]
        for f in ("dd_CopyGenerators", "dd_CopyInequalities"):
            getattr(lib, f).restype = ctypes.c_void_p
            getattr(lib, f).argtypes = [ctypes.c_void_p]
        lib.dd_FreeMatrix.argtypes = [ctypes.c_void_p]
        lib.dd_FreePolyhedra.argtypes = [ctypes.c_void_p]
        lib.dd_WriteMatrix.argtypes = [ctypes.c_void_p, ctypes.c_void_p]

    def read(self, path):
        f = self.libc.fopen(str(path).encode(), b"r")
        err = ctypes.c_int(0)
        saved = os.dup(2)  # dd_PolyFile2Matrix prints "size = ..." on stderr
        os.dup2(os.open(os.devnull, os.O_WRONLY), 2)
        try:
            m = self.lib.dd_PolyFile2Matrix(f, ctypes.byref(err))
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        self.libc.fclose(f)
        if err.value != DD_NO_ERROR or not m:
            raise RuntimeError(f"cddlib cannot read {path} (error {err.value})")
        return m

    def convert(self, m, to_v):
        err = ctypes.c_int(0)
        poly = self.lib.dd_DDMatrix2Poly(m, ctypes.byref(err))
        if err.value != DD_NO_ERROR:
            raise RuntimeError(f"cddlib error {err.value}")
        out = self.lib.dd_CopyGenerators(poly) if to_v else self.lib.dd_CopyInequalities(poly)
        self.lib.dd_FreePolyhedra(poly)
        return out

    def counts(self, out, scratch):
        """(output rows with a nonzero homogeneous part, outside linearity; linearity rows)."""
        f = self.libc.fopen(str(scratch).encode(), b"w")
        self.lib.dd_WriteMatrix(f, out)
        self.libc.fclose(f)
        m = polycone.parse_cdd(Path(scratch).read_text(), "cddlib output")
        lin = set(m.linearity)
        real = [i for i, r in enumerate(m.rows) if any(x != 0 for x in r[1:])]
        return sum(1 for i in real if i not in lin), sum(1 for i in real if i in lin)


def scaled_copy(path, out):
    """The file with every row scaled to max-abs 1 (number type real), for cddlib in double."""
    m = polycone.read_cdd_matrix(path)
    rows = []
    for r in m.rows:
        top = max(abs(Fraction(x)) for x in r) or 1
        rows.append([float(Fraction(x) / top) for x in r])
    lines = [f"{'H' if m.representation == 'H' else 'V'}-representation"]
    if m.linearity:
        lines.append("linearity " + " ".join(str(k) for k in [len(m.linearity)] + [i + 1 for i in m.linearity]))
    lines += ["begin", f" {len(rows)} {m.cols} real"] + [" " + " ".join(repr(x) for x in r) for r in rows] + ["end"]
    Path(out).write_text("\n".join(lines) + "\n")


def versus_cddlib(instances, names):
    gmp = Cdd("libcddgmp.so.0")
    dbl = Cdd("libcdd.so.0")
    print("\n## Python polycone (exact) against cddlib GMP and double, through ctypes\n")
    print("| instance | dir | out | polycone us | cdd GMP us | cdd double us | GMP / polycone | double / polycone | counts |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---|")
    ratios_gmp, ratios_dbl = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            path = Path(instances) / name
            if not path.exists():
                print(f"| {name} | missing | | | | | | | |")
                continue
            m = polycone.read_cdd_matrix(path)
            h = m.representation == "H"
            vecs = [[-x for x in r[1:]] if h else list(r[1:]) for r in m.rows]  # face a = -c; ray u
            lin = set(m.linearity)
            main = [v for i, v in enumerate(vecs) if i not in lin]
            extra = [v for i, v in enumerate(vecs) if i in lin]
            dim = m.cols - 1
            if h:
                fn = lambda: (lambda c: (c.rays, c.lines))(Cone.from_face(main, extra, dim=dim))
            else:
                fn = lambda: (lambda c: (c.faces, c.equalities))(Cone.from_span(main, extra, dim=dim))
            out = fn()
            n_out, n_lin = len(out[0]), len(out[1])
            t_pc, _ = measure(fn)

            mg = gmp.read(path)
            t_g, _ = measure(lambda: gmp.lib.dd_FreeMatrix(gmp.convert(mg, h)))
            res = gmp.convert(mg, h)
            c_g = gmp.counts(res, Path(tmp) / "out_gmp.txt")
            gmp.lib.dd_FreeMatrix(res)
            gmp.lib.dd_FreeMatrix(mg)

            scaled = Path(tmp) / ("scaled" + path.suffix)
            scaled_copy(path, scaled)
            md = dbl.read(scaled)
            t_d, _ = measure(lambda: dbl.lib.dd_FreeMatrix(dbl.convert(md, h)))
            res = dbl.convert(md, h)
            c_d = dbl.counts(res, Path(tmp) / "out_dbl.txt")
            dbl.lib.dd_FreeMatrix(res)
            dbl.lib.dd_FreeMatrix(md)

            agree = "same" if c_g == (n_out, n_lin) else f"GMP {c_g}"
            if c_d != (n_out, n_lin):
                agree += f", double wrong {c_d}"
            ratios_gmp.append(t_g / t_pc)
            ratios_dbl.append(t_d / t_pc)
            print(f"| {path.stem} | {'HtoV' if h else 'VtoH'} | {n_out}+{n_lin} | {t_pc * 1e6:.1f} | {t_g * 1e6:.1f} | "
                  f"{t_d * 1e6:.1f} | {t_g / t_pc:.1f} | {t_d / t_pc:.2f} | {agree} |")
    if ratios_gmp:
        gm = lambda xs: statistics.geometric_mean(xs)
        print(f"\nGeometric means over {len(ratios_gmp)} instances: cddlib GMP / Python polycone "
              f"{gm(ratios_gmp):.1f}x, cddlib double / Python polycone {gm(ratios_dbl):.2f}x")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--instances", help="the yardstick's instances folder")
    p.add_argument("--quick", action="store_true", help="the first four robotics instances only")
    args = p.parse_args()
    print(f"polycone {polycone.__version__} from {polycone.__file__}, Python {sys.version.split()[0]}")
    overhead()
    names = ROBOTICS[:4] if args.quick else ROBOTICS
    if args.instances:
        versus_cddlib(args.instances, names)
        return
    gen = ROOT.parent / "shared" / "bench" / "gen.py"
    if not gen.exists():
        print(f"\n(no --instances and no {gen}: the comparison with cddlib is left out)")
        return
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, str(gen), "--out", tmp], check=True, stdout=subprocess.DEVNULL)
        versus_cddlib(tmp, names)


if __name__ == "__main__":
    main()
