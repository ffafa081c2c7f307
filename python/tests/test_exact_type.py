"""One exact type throughout (docs/PYTHON.md, "Numbers"): every exact number the module
returns is an int when it is an integer and a fractions.Fraction otherwise, never
Fraction(n, 1), never a string, never a float unless floats were asked for; the polytope
functions (numpy object arrays), the cone results, linprog and the reports alike."""
import dataclasses
from fractions import Fraction

import numpy as np

import polycone
from test_pickle import INSTANCES


def numbers(x, seen=None):
    """Every number inside x: dicts, lists, tuples, numpy arrays, dataclasses, Rows."""
    if isinstance(x, bool) or x is None or isinstance(x, str):
        return
    if isinstance(x, (int, Fraction, float)):
        yield x
    elif isinstance(x, np.ndarray):
        for v in x.flat:
            yield from numbers(v.item() if isinstance(v, np.generic) else v)
    elif isinstance(x, dict):
        for v in x.values():
            yield from numbers(v)
    elif isinstance(x, (list, tuple)):
        for v in x:
            yield from numbers(v)
    elif dataclasses.is_dataclass(x) and not isinstance(x, type):
        for f in dataclasses.fields(x):
            yield from numbers(getattr(x, f.name))


def check_one_exact_type(x, floats_allowed=False):
    count = 0
    for v in numbers(x):
        count += 1
        if isinstance(v, Fraction):
            assert v.denominator != 1, f"Fraction({v.numerator}, 1) where an int is expected"
        elif isinstance(v, float):
            assert floats_allowed, f"a float {v!r} in an exact result"
        else:
            assert type(v) is int, type(v)
    return count


def test_polytope_functions_give_ints_where_integral():
    A = [[1, 0], [0, 1], [-1, -1]]
    b = [1, 1, 0]
    V = polycone.vertices(A, b)
    # the triangle's vertices (-1, 1), (1, -1), (1, 1): ints, in an object array
    assert V.dtype == object and sorted(map(tuple, V.tolist())) == [(-1, 1), (1, -1), (1, 1)]
    assert all(type(x) is int for x in V.flat)
    # a vertex with halves: (1/2, 1/2) of x + y <= 1, x - y <= 0, x >= 0 ... as Fractions
    W = polycone.vertices([[1, 1], [1, -1], [-1, 0]], [1, 0, 0])
    got = sorted(map(tuple, W.tolist()))
    assert got == [(0, 0), (0, 1), (Fraction(1, 2), Fraction(1, 2))]
    assert [type(x) for x in got[0]] == [int, int] and type(got[2][0]) is Fraction
    n = 0
    for result in (V, W, polycone.halfspaces(V), polycone.generators(A, b), polycone.project(A, b, [[1, 0]]),
                   polycone.chebyshev_center(A, b, norm="inf"), polycone.Polyhedron.from_halfspaces(A, b).vertices(),
                   polycone.Polyhedron.from_vertices(V).A(), polycone.Polyhedron.from_vertices(V).b()):
        n += check_one_exact_type(result)
    assert n > 30


def test_linprog_gives_ints_where_integral():
    # min -x - y s.t. x + 2y <= 4, 3x + y <= 5: optimum (6/5, 7/5), value -13/5
    r = polycone.linprog([-1, -1], A_ub=[[1, 2], [3, 1]], b_ub=[4, 5], bounds=None)
    assert r.fun == Fraction(-13, 5) and list(r.x) == [Fraction(6, 5), Fraction(7, 5)]
    check_one_exact_type([r.fun, r.x, r.ineqlin, r.certificate])
    # an integral optimum: min x s.t. x >= 2 gives the int 2
    r2 = polycone.linprog([1], A_ub=[[-1]], b_ub=[-2], bounds=None)
    assert r2.fun == 2 and type(r2.fun) is int and type(r2.x[0]) is int


def test_cone_results_give_ints_where_integral():
    c = polycone.Cone.from_span([[1, 0], [0, 1]])
    r = c.contains([2, 3])
    assert r.ray_coefficients == [2, 3] or sorted(r.ray_coefficients) == [2, 3]
    assert all(type(x) is int for x in r.ray_coefficients)
    r = c.contains([Fraction(1, 2), 3])
    assert sorted(r.ray_coefficients) == [Fraction(1, 2), 3]
    check_one_exact_type(r)
    check_one_exact_type(polycone.Cone.zero(2).is_nonzero())


def test_every_result_of_test_pickle_has_one_exact_type():
    n = 0
    for name, obj in INSTANCES:
        floats = name.startswith(("Quality", "ForceClosure", "GraspSynthesis", "FixtureSynthesis", "Grasp",
                                  "Fixture", "Polyhedron (floats)"))  # epsilon and margins are floats
        n += check_one_exact_type(obj, floats_allowed=floats)
    assert n > 100
