"""polycone.cdd's output order: cddlib's double description order (the row orders of its
reference manual, the DD of Fukuda and Prodon), modelled in the shim. Checked on cases with
known answers (the unit square's vertices under each pre-ordered row order, as pycddlib
documents them; sample H files with a free variable and an equality) and, where Debian's
scdd_gmp is installed (test-only oracle), against its LexMin output on random inputs:
every output equals polycone's minimal conversion as a set, and the order agrees on most
inputs (the model is not complete; see docs/PYTHON.md)."""
import os
import random
import shutil
import subprocess
import tempfile
from fractions import Fraction

import pytest

import polycone.cdd as cdd
import polycone.cdd.gmp as gmp

H, V = cdd.RepType.INEQUALITY, cdd.RepType.GENERATOR
SQUARE_V = [[1, 1, 0], [1, 0, 0], [1, 0, 1], [1, 1, 1]]
SQUARE_H = [[0, 0, 1], [0, 1, 0], [1, 0, -1], [1, -1, 0]]


@pytest.mark.parametrize(
    "row_order,order",
    [
        (cdd.RowOrderType.MAX_INDEX, [2, 3, 0, 1]),
        (cdd.RowOrderType.MIN_INDEX, [2, 1, 0, 3]),
        (cdd.RowOrderType.LEX_MIN, [0, 1, 2, 3]),
        (cdd.RowOrderType.LEX_MAX, [2, 3, 0, 1]),
        (cdd.RowOrderType.MIN_CUTOFF, [1, 0, 2, 3]),
        (cdd.RowOrderType.MAX_CUTOFF, [1, 0, 2, 3]),
        (cdd.RowOrderType.MIX_CUTOFF, [1, 0, 2, 3]),
        (None, [0, 1, 2, 3]),
    ],
)
def test_square_vertices_in_each_row_order(row_order, order):
    poly = gmp.polyhedron_from_matrix(gmp.matrix_from_array(SQUARE_H, rep_type=H), row_order=row_order)
    assert gmp.copy_generators(poly).array == [[Fraction(x) for x in SQUARE_V[i]] for i in order]


def test_block_elimination_lists_the_dual_rays_in_cddlib_order():
    # Fourier-Motzkin's textbook example: eliminating z combines the one row with a
    # positive z coefficient (-7 + x - 5y + 2z >= 0) with each of the three negative ones,
    # y scaled so that its smallest entry is 1: y = (1, 0, 2, 0), (0, 1, 3/2, 0), (0, 0, 3, 1)
    rows = [[10, -2, 5, -4], [9, -3, 6, -3], [-7, 1, -5, 2], [12, 3, -2, -6]]
    out = gmp.block_elimination(gmp.matrix_from_array(rows, rep_type=H), {3})
    assert out.array == [[-4, 0, -5], [Fraction(-3, 2), Fraction(-3, 2), Fraction(-3, 2)], [-9, 6, -17]]
    for y, r in zip([[1, 0, 2, 0], [0, 1, Fraction(3, 2), 0], [0, 0, 3, 1]], out.array):
        assert sum(a * row[3] for a, row in zip(y, rows)) == 0
        assert r == [sum(a * row[j] for a, row in zip(y, rows)) for j in range(3)]


def test_square_incidence_follows_the_order():
    # MIN_INDEX: (0,1), (0,0), (1,0), (1,1); rows y>=0, x>=0, y<=1, x<=1, then x0>=0
    poly = gmp.polyhedron_from_matrix(gmp.matrix_from_array(SQUARE_H, rep_type=H),
                                      row_order=cdd.RowOrderType.MIN_INDEX)
    assert gmp.copy_incidence(poly) == [{1, 2}, {0, 1}, {0, 3}, {2, 3}]
    assert gmp.copy_input_incidence(poly) == [{1, 2}, {0, 1}, {0, 3}, {2, 3}, set()]


def test_square_facets_from_vertices():
    poly = gmp.polyhedron_from_matrix(gmp.matrix_from_array([[1, 0, 1], [1, 1, 0], [1, 1, 1], [1, 0, 0]], rep_type=V))
    assert gmp.copy_inequalities(poly).array == [[Fraction(x) for x in r] for r in SQUARE_H]


def test_free_variable_is_a_line_listed_last():
    # x1 + x2 <= 2, x1, x2 >= 0, x3 free: the triangle's vertices with x0 = 1, then e3
    poly = gmp.polyhedron_from_matrix(gmp.matrix_from_array([[2, -1, -1, 0], [0, 1, 0, 0], [0, 0, 1, 0]], rep_type=H))
    gen = gmp.copy_generators(poly)
    assert gen.array == [[1, 0, 0, 0], [1, 2, 0, 0], [1, 0, 2, 0], [0, 0, 0, 1]]
    assert gen.lin_set == {3}


def test_an_equality_cuts_the_square_to_an_edge():
    # 7 >= 3x, 7 >= 3y, x >= -1, y >= -1, x = 3y - 7 (the equality), 3x <= 7 + y
    rows = [[7, -3, 0], [7, 0, -3], [1, 1, 0], [1, 0, 1], [7, 1, -3], [7, -3, 1]]
    mat = gmp.matrix_from_array(rows, lin_set={4}, rep_type=H)
    got = gmp.copy_generators(gmp.polyhedron_from_matrix(mat)).array
    assert got == [[1, -1, 2], [1, 0, Fraction(7, 3)]]
    for x in got:  # each endpoint on the line and in the square
        assert 7 + x[1] - 3 * x[2] == 0
        assert all(r[0] + r[1] * x[1] + r[2] * x[2] >= 0 for r in rows)


def _normalized_set(rows, lin):
    """The rows outside lin, modulo the span of the lin rows, up to positive scaling, with
    the trivial row e0 left out."""
    basis = []  # (pivot, row with 1 at the pivot), reduced against each other
    for i in sorted(lin):
        r = _reduce([Fraction(x) for x in rows[i]], basis)
        p = next((j for j, x in enumerate(r) if x != 0), None)
        if p is not None:
            basis.append((p, [x / r[p] for x in r]))
    out = set()
    e0 = _reduce([Fraction(int(j == 0)) for j in range(len(rows[0]) if rows else 0)], basis)
    for i, r in enumerate(rows):
        r = _reduce([Fraction(x) for x in r], basis)
        if i in lin or not any(r):
            continue
        m = next(abs(x) for x in r if x != 0)
        out.add(tuple(x / m for x in r))
    if any(e0):
        m = next(abs(x) for x in e0 if x != 0)
        out.discard(tuple(x / m for x in e0))
    return out


def _reduce(r, basis):
    # each basis row is zero at the pivots before its own, so one pass in order zeroes all
    for p, b in basis:
        if r[p] != 0:
            f = r[p]
            r = [x - f * y for x, y in zip(r, b)]
    return r


def test_every_row_order_gives_the_same_set():
    rng = random.Random(4)
    for _ in range(30):
        d = rng.randint(2, 3)
        rows = [[rng.randint(-3, 3) for _ in range(d + 1)] for _ in range(rng.randint(d + 1, d + 4))]
        sets = set()
        for order in cdd.RowOrderType:
            g = gmp.copy_generators(gmp.polyhedron_from_matrix(gmp.matrix_from_array(rows, rep_type=H), row_order=order))
            sets.add(frozenset(_normalized_set(g.array, g.lin_set)))
        assert len(sets) == 1


def _scdd_gmp(rows, rep):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "in.ine" if rep == "H" else "in.ext")
        with open(path, "w") as f:
            f.write(f"{rep}-representation\nbegin\n{len(rows)} {len(rows[0])} rational\n")
            for r in rows:
                f.write(" ".join(str(x) for x in r) + "\n")
            f.write("end\n")
        subprocess.run(["scdd_gmp", path], cwd=tmp, capture_output=True, check=True, timeout=60)
        text = open(os.path.join(tmp, "in.ext" if rep == "H" else "in.ine")).read().splitlines()
    start = next(i for i, ln in enumerate(text) if ln.strip() == "begin")
    lin = set()
    for ln in text[:start]:
        if ln.startswith("linearity"):
            lin = {int(t) - 1 for t in ln.split()[2:]}
    n = int(text[start + 1].split()[0])
    return [[Fraction(t) for t in text[start + 2 + k].split()] for k in range(n)], lin


@pytest.mark.skipif(shutil.which("scdd_gmp") is None, reason="cddlib's scdd_gmp (libcdd-tools) not installed")
@pytest.mark.parametrize("rep", ["H", "V"])
def test_lexmin_order_agrees_with_scdd_gmp_on_random_inputs(rep):
    rng = random.Random(9 if rep == "H" else 10)
    agree = total = 0
    for _ in range(80):
        d = rng.randint(2, 4)
        rows = [[rng.randint(-3, 3) for _ in range(d + 1)] for _ in range(rng.randint(d + 1, d + 4))]
        if rep == "V":
            for r in rows:
                r[0] = rng.randint(0, 1)  # points and rays
        ref, ref_lin = _scdd_gmp(rows, rep)
        poly = gmp.polyhedron_from_matrix(gmp.matrix_from_array(rows, rep_type=H if rep == "H" else V))
        out = gmp.copy_generators(poly) if rep == "H" else gmp.copy_inequalities(poly)
        # the same set always (up to positive scaling, modulo the equalities or lines)
        assert _normalized_set(out.array, out.lin_set) == _normalized_set(ref, ref_lin)
        total += 1
        agree += (out.array, set(out.lin_set)) == (ref, ref_lin)
    # when written, rows, scaling and lin_set agreed on all 80 of each (and on 99% of
    # 300-input batches, the misses all with parallel rows): the model is checked, not proved
    assert agree >= 0.95 * total


def test_adjacency_of_a_redundant_row_is_cddlibs():
    # the unit square x, y >= 0, x, y <= 1 and the redundant row x >= -1 (row 4). Row j is
    # adjacent to row i when it is not redundant once row i is an equality (redundant rows
    # removed from the last): on x = 0 the facets are y = 0 and y = 1; on x = -1 the system
    # has no solution and only x >= 0 stays (tested last, alone with x = -1). Weakly adjacent
    # when row j's least value is <= 0 there (or the system without it has no solution).
    rows = [[0, 1, 0], [0, 0, 1], [1, -1, 0], [1, 0, -1], [1, 1, 0]]
    mat = gmp.matrix_from_array(rows, rep_type=H)
    assert gmp.matrix_adjacency(mat) == [{1, 3}, {0, 2}, {1, 3}, {0, 2}, {0}]
    assert gmp.matrix_weak_adjacency(mat) == [{1, 3}, {0, 2}, {1, 3}, {0, 2}, {0, 1, 2, 3}]
    # without the redundant row: the square's facets sharing a vertex, both ways
    sq = gmp.matrix_from_array(rows[:4], rep_type=H)
    assert gmp.matrix_adjacency(sq) == gmp.matrix_weak_adjacency(sq) == [{1, 3}, {0, 2}, {1, 3}, {0, 2}]
