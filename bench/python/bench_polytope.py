#!/usr/bin/env python3
"""Per-call cost of polycone's polytope functions from Python against cddlib (records only).

On the same small inputs, times:
  - polycone.vertices(A, b) / polycone.halfspaces(V): the whole call from numpy arrays of
    ints to numpy arrays of Fractions (exact) or of floats (exact=False, or float input);
  - the conversion alone as the functions call it (polycone._polycone._poly_h_to_v /
    _poly_v_to_h on prebuilt homogenized int rows), so that the difference is what the
    layer adds (reading numpy, the rows' scaling, the Fractions or floats out);
  - cddlib's own library (Debian's libcdd-dev) loaded with ctypes, in GMP and in double
    precision, as bench/RESULTS.md section 11 does: dd_DDMatrix2Poly + dd_CopyGenerators /
    dd_CopyInequalities + the frees, on a matrix read beforehand (in double, the rows scaled
    to max-abs 1). pycddlib calls the same functions, plus its own conversions from and to
    Python, so these are a lower bound on pycddlib's per-call time.
Counts are compared (vertices or facets found by each).

Timing: one warm-up call, then batches of >= 10 ms for 0.3 s (3..15 batches), the median
per call (section 11's protocol).

usage: PYTHONPATH=build/python python3 bench/python/bench_polytope.py
"""
from __future__ import annotations

import ctypes
import ctypes.util
import itertools
import os
import statistics
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path

import numpy as np

import polycone as pc
from polycone import _polycone

DD_NO_ERROR = 17  # the last value of cddlib's dd_ErrorType (cddtypes.h)


def measure(fn, target=0.3, batch=0.01, long=1.0):
    t = time.perf_counter()
    fn()
    first = time.perf_counter() - t
    if first > long:
        return first
    reps = max(1, int(batch / max(first, 1e-9)))
    samples, spent = [], 0.0
    while (spent < target or len(samples) < 3) and len(samples) < 15:
        t = time.perf_counter()
        for _ in range(reps):
            fn()
        dt = time.perf_counter() - t
        samples.append(dt / reps)
        spent += dt
    return statistics.median(samples)


class Cdd:
    def __init__(self, name):
        self.lib = lib = ctypes.CDLL(name)
        self.libc = ctypes.CDLL(ctypes.util.find_library("c"))
        self.libc.fopen.restype = ctypes.c_void_p
        self.libc.fopen.argtypes = [ctypes.c_char_p, ctypes.c_char_p]
        self.libc.fclose.argtypes = [ctypes.c_void_p]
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
        saved = os.dup(2)
        os.dup2(os.open(os.devnull, os.O_WRONLY), 2)
        try:
            m = self.lib.dd_PolyFile2Matrix(f, ctypes.byref(err))
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        self.libc.fclose(f)
        if err.value != DD_NO_ERROR or not m:
            raise RuntimeError("cddlib cannot read %s (error %d)" % (path, err.value))
        return m

    def convert(self, m, to_v):
        err = ctypes.c_int(0)
        poly = self.lib.dd_DDMatrix2Poly(m, ctypes.byref(err))
        if err.value != DD_NO_ERROR:
            raise RuntimeError("cddlib error %d" % err.value)
        out = self.lib.dd_CopyGenerators(poly) if to_v else self.lib.dd_CopyInequalities(poly)
        self.lib.dd_FreePolyhedra(poly)
        return out

    def count(self, out, scratch):
        f = self.libc.fopen(str(scratch).encode(), b"w")
        self.lib.dd_WriteMatrix(f, out)
        self.libc.fclose(f)
        m = pc.parse_cdd(Path(scratch).read_text(), "cddlib output")
        return sum(1 for r in m.rows if any(x != 0 for x in r[1:]))


def write_cdd(path, kind, rows, real=False):
    if real:
        rows = [[float(x) / (max(abs(float(y)) for y in r) or 1) for x in r] for r in rows]
    cols = len(rows[0])
    lines = ["%s-representation" % kind, "begin", " %d %d %s" % (len(rows), cols, "real" if real else "rational")]
    lines += [" " + " ".join(repr(x) if real else str(Fraction(x)) for x in r) for r in rows]
    Path(path).write_text("\n".join(lines + ["end", ""]))


def cube(n):
    A = np.array([[(1 if j == k else 0) * s for j in range(n)] for k in range(n) for s in (1, -1)])
    return A, np.ones(2 * n, dtype=int)


def sphere_points(seed=0, count=200):
    rng = np.random.default_rng(seed)
    dirs = np.array([d for d in itertools.product((-1, 0, 1), repeat=3) if any(d)], dtype=float)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    pick = np.concatenate([np.arange(26), rng.integers(0, 26, count - 26)])
    return np.array([q @ (dirs[k] * s / np.linalg.norm(dirs[k] * s))
                     for k, s in zip(pick, rng.uniform(0.5, 2.0, count))])


def instances():
    rng = np.random.default_rng(1)
    out = []
    out.append(("square, H (4 x 2)", "H", cube(2)))
    out.append(("cube R^3, H (6 x 3)", "H", cube(3)))
    out.append(("cube R^6, H (12 x 6)", "H", cube(6)))
    A = rng.integers(-6, 7, size=(20, 3))
    out.append(("random R^3, H (20 x 3)", "H", (A, rng.integers(1, 13, size=20))))
    out.append(("triangle, V (3 x 2)", "V", np.array([[0, 0], [1, 0], [0, 1]])))
    out.append(("cross-polytope R^4, V (8 x 4)", "V",
                np.array([[s if j == k else 0 for j in range(4)] for k in range(4) for s in (1, -1)])))
    out.append(("cyclic C(10, 4), V (10 x 4)", "V", np.array([[t ** j for j in range(1, 5)] for t in range(1, 11)])))
    out.append(("sphere, 200 float points, V (200 x 3)", "V", sphere_points()))
    return out


def main():
    gmp, dbl = Cdd("libcddgmp.so.0"), Cdd("libcdd.so.0")
    print("| call | out | polycone us | polycone float-out us | conversion alone us | "
          "cdd GMP us | cdd double us | GMP / polycone | double / polycone | counts |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    ratios_g, ratios_d = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for name, kind, data in instances():
            if kind == "H":
                A, b = data
                full = lambda: pc.vertices(A, b)
                full_f = lambda: pc.vertices(A, b, exact=False)
                n, rows, eqs, _ = _polycone._poly_read_h(A, b, None, None, None, pc.DEFAULT_TOLERANCE, None)
                alone = lambda: _polycone._poly_h_to_v(n, rows, eqs)
                ours = len(full())
                cdd_rows = [[int(bb)] + [-int(x) for x in a] for a, bb in zip(A, b)]
            else:
                V = data
                full = lambda: pc.halfspaces(V)
                full_f = lambda: pc.halfspaces(V, exact=False)
                n, gens, lns, _ = _polycone._poly_read_v(V, None, None, None, pc.DEFAULT_TOLERANCE, None)
                alone = lambda: _polycone._poly_v_to_h(n, gens, lns)
                ours = len(full()[0])
                cdd_rows = [[1] + list(v) for v in V]
            floats = np.asarray(data[0] if kind == "H" else data).dtype.kind == "f"
            t_full = measure(full)
            t_float = measure(full_f)
            t_alone = measure(alone)
            p_exact, p_real = Path(tmp) / "m.txt", Path(tmp) / "r.txt"
            if floats:  # cddlib GMP reads the shortest decimals exactly
                write_cdd(p_exact, kind, [[repr(float(x)) for x in r] for r in cdd_rows])
            else:
                write_cdd(p_exact, kind, cdd_rows)
            write_cdd(p_real, kind, cdd_rows, real=True)
            counts = []
            times = []
            for lib, path in ((gmp, p_exact), (dbl, p_real)):
                m = lib.read(path)
                times.append(measure(lambda: lib.lib.dd_FreeMatrix(lib.convert(m, kind == "H"))))
                res = lib.convert(m, kind == "H")
                counts.append(lib.count(res, Path(tmp) / "o.txt"))
                lib.lib.dd_FreeMatrix(res)
                lib.lib.dd_FreeMatrix(m)
            ratios_g.append(times[0] / t_full)
            ratios_d.append(times[1] / t_full)
            same = "same" if counts == [ours, ours] else "polycone %d, cdd GMP %d, cdd double %d" % (ours, *counts)
            print("| %s | %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %s |" % (
                name, ours, t_full * 1e6, t_float * 1e6, t_alone * 1e6, times[0] * 1e6, times[1] * 1e6,
                times[0] / t_full, times[1] / t_full, same))
            sys.stdout.flush()
    geo = lambda xs: float(np.exp(np.mean(np.log(xs))))
    print("\nGeometric means: cddlib GMP / polycone (whole Python call) %.2fx, cddlib double / polycone %.2fx"
          % (geo(ratios_g), geo(ratios_d)))


if __name__ == "__main__":
    main()
