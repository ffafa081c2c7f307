"""Shared fixtures and independent checks for the polycone tests.

The checks here are written from the definitions, in Fraction arithmetic, without polycone:
a certificate is verified by the algebra it claims (Gordan: positive multipliers summing the
rows to zero with the rows of full rank; ELEMENT: the coefficients rebuild the vector; a
separating vector is a face of the cone on the wrong side of the point), and extreme rays
are enumerated by brute force for small cones.
"""
from __future__ import annotations

import itertools
import json
import os
import subprocess
from fractions import Fraction
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("POLYCONE_SOURCE_DIR", Path(__file__).resolve().parents[2]))

# check_wheel.py runs this suite against the package pip installed into a venv: every test
# must then import that package, not the build tree's or the source tree's.
if os.environ.get("POLYCONE_EXPECT_PACKAGE"):
    import polycone as _installed

    _where = Path(_installed.__file__).resolve().parent
    if _where != Path(os.environ["POLYCONE_EXPECT_PACKAGE"]).resolve():
        raise RuntimeError(f"polycone was imported from {_where}, not from {os.environ['POLYCONE_EXPECT_PACKAGE']}")
CLI = os.environ.get("POLYCONE_CLI", str(SOURCE_DIR / "build" / "polycone"))
SCENES = sorted((SOURCE_DIR / "examples" / "scenes").glob("*.json"))
CDD_FILES = sorted((SOURCE_DIR / "examples" / "data").glob("*.*"))


@pytest.fixture(scope="session")
def cli():
    if not os.path.exists(CLI):
        pytest.fail(f"the CLI {CLI} is missing (CTest sets POLYCONE_CLI)")

    def run(*args: str, ok=(0,)) -> str:
        r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
        assert r.returncode in ok, f"polycone {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}"
        return r.stdout

    return run


def cli_report(path) -> dict:
    r = subprocess.run([CLI, "analyze", str(path), "--json"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


# ---- exact linear algebra in Fractions ----


def dot(a, b):
    assert len(a) == len(b)
    return sum(Fraction(x) * Fraction(y) for x, y in zip(a, b))


def rank(rows) -> int:
    m = [[Fraction(x) for x in r] for r in rows]
    r = 0
    cols = len(m[0]) if m else 0
    for c in range(cols):
        pivot = next((i for i in range(r, len(m)) if m[i][c] != 0), None)
        if pivot is None:
            continue
        m[r], m[pivot] = m[pivot], m[r]
        for i in range(len(m)):
            if i != r and m[i][c] != 0:
                f = m[i][c] / m[r][c]
                m[i] = [a - f * b for a, b in zip(m[i], m[r])]
        r += 1
    return r


def kernel(rows, n):
    """A basis of {x | r . x = 0 for every row}, in Fractions."""
    m = [[Fraction(x) for x in r] for r in rows]
    pivots = []
    r = 0
    for c in range(n):
        pivot = next((i for i in range(r, len(m)) if m[i][c] != 0), None)
        if pivot is None:
            continue
        m[r], m[pivot] = m[pivot], m[r]
        m[r] = [x / m[r][c] for x in m[r]]
        for i in range(len(m)):
            if i != r and m[i][c] != 0:
                f = m[i][c]
                m[i] = [a - f * b for a, b in zip(m[i], m[r])]
        pivots.append(c)
        r += 1
    basis = []
    for free in (c for c in range(n) if c not in pivots):
        v = [Fraction(0)] * n
        v[free] = Fraction(1)
        for i, c in enumerate(pivots):
            v[c] = -m[i][free]
        basis.append(v)
    return basis


def primitive(v):
    from math import gcd

    den = 1
    for x in v:
        den = den * Fraction(x).denominator // gcd(den, Fraction(x).denominator)
    ints = [int(Fraction(x) * den) for x in v]
    g = 0
    for x in ints:
        g = gcd(g, abs(x))
    return [x // g for x in ints] if g else ints


def brute_force_extreme_rays(faces, n):
    """The extreme rays of the pointed cone face{faces} in R^n, by trying every (n-1)-subset of
    rows: a ray spans the kernel of n-1 independent tight rows and satisfies every row."""
    rays = set()
    for subset in itertools.combinations(faces, n - 1):
        k = kernel(subset, n)
        if len(k) != 1:
            continue
        for sign in (1, -1):
            v = [sign * x for x in k[0]]
            if all(dot(a, v) <= 0 for a in faces):
                rays.add(tuple(primitive(v)))
    return rays


def in_span_form(x, rays, lines, n):
    """Is x in span{rays} + lin{lines}? Decided by brute force over the bases (Caratheodory):
    x is a nonnegative combination of linearly independent rays plus lines."""
    x = [Fraction(v) for v in x]
    for k in range(0, min(len(rays), n) + 1):
        for subset in itertools.combinations(rays, k):
            gens = list(subset) + list(lines)
            # solve sum c_i g_i = x (least structure: Gaussian elimination on the augmented system)
            cols = len(gens)
            aug = [[Fraction(g[i]) for g in gens] + [x[i]] for i in range(n)]
            sol = solve(aug, cols)
            if sol is not None and all(c >= 0 for c in sol[: len(subset)]):
                return True
    return False


def solve(aug, cols):
    """One solution of the augmented system [A | b], or None."""
    m = [row[:] for row in aug]
    pivots = []
    r = 0
    for c in range(cols):
        pivot = next((i for i in range(r, len(m)) if m[i][c] != 0), None)
        if pivot is None:
            continue
        m[r], m[pivot] = m[pivot], m[r]
        m[r] = [v / m[r][c] for v in m[r]]
        for i in range(len(m)):
            if i != r and m[i][c] != 0:
                f = m[i][c]
                m[i] = [a - f * b for a, b in zip(m[i], m[r])]
        pivots.append(c)
        r += 1
    if any(all(v == 0 for v in row[:cols]) and row[cols] != 0 for row in m):
        return None
    sol = [Fraction(0)] * cols
    for i, c in enumerate(pivots):
        sol[c] = m[i][cols]
    return sol


# ---- certificates ----


def check_gordan(rows, multipliers, eq_rows, eq_multipliers, n):
    """Gordan's alternative: positive multipliers on the rows (any on the equalities) sum them
    to zero, and the rows have rank n; then only x = 0 satisfies them."""
    assert len(rows) == len(multipliers) and len(eq_rows) == len(eq_multipliers)
    assert all(isinstance(y, int) and y > 0 for y in multipliers), multipliers
    assert all(isinstance(z, int) for z in eq_multipliers)
    total = [Fraction(0)] * n
    for y, a in zip(multipliers, rows):
        total = [t + y * Fraction(v) for t, v in zip(total, a)]
    for z, e in zip(eq_multipliers, eq_rows):
        total = [t + z * Fraction(v) for t, v in zip(total, e)]
    assert total == [0] * n
    assert rank(list(rows) + list(eq_rows)) == n


def check_nonzero(cone, result):
    import polycone

    assert isinstance(result, polycone.NonzeroResult)
    if result.nonzero:
        assert any(x != 0 for x in result.element)
        assert all(isinstance(x, int) for x in result.element)
        assert all(dot(a, result.element) <= 0 for a in cone.faces)
        assert all(dot(e, result.element) == 0 for e in cone.equalities)
    else:
        check_gordan(result.rows, result.multipliers, result.equality_rows, result.equality_multipliers, cone.dim)
        # the rows are the cone's: each satisfied by every vector of a cone known to be {0}
        assert cone.rays == [] and cone.lines == []


def check_element(cone, vector, result):
    v = [Fraction(x) for x in vector]
    if result.contains:
        if result.rays or result.lines:
            assert all(c >= 0 for c in result.ray_coefficients)
            # one exact type: an int when integral, else a Fraction
            assert all(type(c) is int or (type(c) is Fraction and c.denominator != 1)
                       for c in result.ray_coefficients + result.line_coefficients)
            rebuilt = [Fraction(0)] * cone.dim
            for c, r in zip(result.ray_coefficients, result.rays):
                rebuilt = [t + c * x for t, x in zip(rebuilt, r)]
            for c, l in zip(result.line_coefficients, result.lines):
                rebuilt = [t + c * x for t, x in zip(rebuilt, l)]
            assert rebuilt == v
            # the generators are the cone's: each lies in it
            for g in result.rays:
                assert all(dot(a, g) <= 0 for a in cone.faces)
        else:
            assert all(dot(a, v) <= 0 for a in cone.faces)
            assert all(dot(e, v) == 0 for e in cone.equalities)
    else:
        a = result.separating
        assert dot(a, v) > 0
        # a is a face vector of the cone: a . x <= 0 on every generator
        assert all(dot(a, r) <= 0 for r in cone.rays)
        assert all(dot(a, l) == 0 for l in cone.lines)


def check_subset(a, b, result):
    if result.subset:
        for r in a.rays:
            assert all(dot(f, r) <= 0 for f in b.faces) and all(dot(e, r) == 0 for e in b.equalities)
        for l in a.lines:
            assert all(dot(f, l) == 0 for f in b.faces) and all(dot(e, l) == 0 for e in b.equalities)
    else:
        w, s = result.witness, result.separating
        assert dot(s, w) > 0
        assert all(dot(f, w) <= 0 for f in a.faces) and all(dot(e, w) == 0 for e in a.equalities)
        assert all(dot(s, r) <= 0 for r in b.rays) and all(dot(s, l) == 0 for l in b.lines)
