"""Closed-form families: the counts of vertices and facets that theory gives, through Cone and
through polycone.convert on cdd matrices (polytopes, homogenized as cddlib does)."""
import itertools
from math import comb

import numpy as np
import pytest

import polycone
from polycone import CddMatrix, Cone


def cube_faces(d):
    """[-1, 1]^d as the cone over {1} x cube in R^(d+1): rows a with a . (t, x) <= 0."""
    faces = []
    for i in range(d):
        for s in (1, -1):
            a = [-1] + [0] * d
            a[1 + i] = s
            faces.append(a)
    return faces


def cross_generators(d):
    gens = []
    for i in range(d):
        for s in (1, -1):
            g = [1] + [0] * d
            g[1 + i] = s
            gens.append(g)
    return gens


@pytest.mark.parametrize("d", range(1, 9))
def test_cube_has_2_to_the_d_vertices_and_2d_facets(d):
    c = Cone.from_face(cube_faces(d))
    assert len(c.rays) == 2**d and len(c.faces) == 2 * d
    assert set(map(tuple, c.rays)) == {(1, *s) for s in itertools.product((1, -1), repeat=d)}
    # its polar is the cone over the cross-polytope's dual description: the same counts swapped
    p = c.polar()
    assert len(p.rays) == 2 * d and len(p.faces) == 2**d


@pytest.mark.parametrize("d", range(1, 9))
def test_cross_polytope_has_2d_vertices_and_2_to_the_d_facets(d):
    c = Cone.from_span(cross_generators(d))
    assert len(c.rays) == 2 * d and len(c.faces) == 2**d
    # each facet: sum s_i x_i <= t, the row (-1, s)
    assert set(map(tuple, c.faces)) == {(-1, *s) for s in itertools.product((1, -1), repeat=d)}


@pytest.mark.parametrize("d", range(1, 9))
def test_simplex_has_d_plus_1_vertices_and_facets(d):
    gens = [[1] + [0] * d] + [[1] + [1 if j == i else 0 for j in range(d)] for i in range(d)]
    c = Cone.from_span(np.array(gens, dtype=np.int8))
    assert len(c.rays) == d + 1 and len(c.faces) == d + 1
    assert c.dimension == d + 1 and c.is_pointed


@pytest.mark.parametrize("a, b", [(1, 1), (1, 2), (2, 2), (2, 3), (3, 3)])
def test_product_of_simplices(a, b):
    # Delta_a x Delta_b: (a+1)(b+1) vertices and a+b+2 facets
    va = [[0] * a] + [[1 if j == i else 0 for j in range(a)] for i in range(a)]
    vb = [[0] * b] + [[1 if j == i else 0 for j in range(b)] for i in range(b)]
    gens = [[1] + p + q for p in va for q in vb]
    c = Cone.from_span(gens)
    assert len(c.rays) == (a + 1) * (b + 1) and len(c.faces) == a + b + 2


@pytest.mark.parametrize("n", [6, 7, 8, 10, 12])
def test_cyclic_polytope_upper_bound_theorem(n):
    # C(n, 4) on the moment curve: n(n-3)/2 facets (the Upper Bound Theorem's count for d = 4)
    gens = [[1, t, t**2, t**3, t**4] for t in range(n)]
    c = Cone.from_span(gens)
    assert len(c.rays) == n and len(c.faces) == n * (n - 3) // 2


@pytest.mark.parametrize("n, d", [(8, 6), (9, 6)])
def test_cyclic_polytope_6(n, d):
    # even d = 2m: C(n, d) has n/(n - m) * C(n - m, m) facets
    gens = [[1] + [t**k for k in range(1, d + 1)] for t in range(n)]
    c = Cone.from_span(gens)
    m = d // 2
    expected = comb(n - m, m) * n // (n - m)
    assert len(c.faces) == expected


def test_convert_cube_and_cross_matrices():
    for d in (2, 3, 5):
        h = CddMatrix("H", [[1] + [-1 if j == i else 0 for j in range(d)] for i in range(d)]
                      + [[1] + [1 if j == i else 0 for j in range(d)] for i in range(d)], [], "integer")
        v = polycone.convert(h)
        assert v.representation == "V" and len(v.rows) == 2**d and all(r[0] == 1 for r in v.rows)
        back = polycone.convert(v)
        assert back.representation == "H" and len(back.rows) == 2 * d
        # float mode gives the same counts here (well conditioned)
        assert len(polycone.convert(h, float=True).rows) == 2**d


def test_thin_box_and_flat_square():
    # a box 1e-6 thick keeps its 8 vertices, and a flat square in R^3 its 4 (Drake's
    # Qhull-based VPolytope returns 4 and 2 for these: drake#20985, drake#21427)
    eps = 1e-6
    box = [[1, x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, eps)]
    c = Cone.from_span(box)
    assert len(c.rays) == 8 and len(c.faces) == 6
    square = [[1, x, y, 0] for x in (0, 1) for y in (0, 1)]
    s = Cone.from_span(square)
    assert len(s.rays) == 4 and len(s.faces) == 4 and len(s.equalities) == 1
