"""Polytopes and polyhedra (polycone/polytope.py): vertices, halfspaces and project against
cddlib's scdd_gmp (a test-only oracle, Debian's libcdd-tools) on 200 random polytopes and
against closed forms (cubes, cross-polytopes, simplices, cyclic polytopes); floats as users
mean them (the sphere's V -> H -> V round trip); exact inputs independent of the tolerance;
the LP, the Chebyshev centre, the operations; pickling."""
from __future__ import annotations

import itertools
import math
import pickle
import random
import shutil
import subprocess
import tempfile
from fractions import Fraction
from math import comb, gcd
from pathlib import Path

import numpy as np
import pytest

import polycone as pc

SCDD = shutil.which("scdd_gmp")


# ---- independent helpers (Fractions only) ----

def primitive(v):
    v = [Fraction(x) for x in v]
    den = 1
    for x in v:
        den = den * x.denominator // gcd(den, x.denominator)
    ints = [int(x * den) for x in v]
    g = 0
    for x in ints:
        g = gcd(g, abs(x))
    return tuple(x // g for x in ints) if g else tuple(ints)


def facet_set(A, b):
    """Rows a . x <= b as primitive integer (a, b), a set."""
    return {primitive(list(a) + [bb]) for a, bb in zip(A, b)}


def point_set(V):
    return {tuple(Fraction(x) for x in v) for v in V}


def ray_set(R):
    return {primitive(r) for r in R}


def write_cdd(kind, rows, path):
    cols = len(rows[0])
    text = ["%s-representation" % kind, "begin", " %d %d rational" % (len(rows), cols)]
    text += [" " + " ".join(str(Fraction(x)) for x in r) for r in rows]
    text += ["end", ""]
    Path(path).write_text("\n".join(text))


def read_cdd(path):
    rows, lin, inside = [], set(), False
    for line in Path(path).read_text().splitlines():
        s = line.strip()
        if s.startswith("linearity"):
            lin = {int(k) - 1 for k in s.split()[2:]}
        elif s == "begin":
            inside = True
        elif s == "end":
            break
        elif inside:
            parts = s.split()
            if len(parts) >= 2 and parts[-1] in ("rational", "integer", "real"):
                continue
            rows.append([Fraction(x) for x in parts])
    return rows, lin


class Scdd:
    """scdd_gmp through files in a scratch folder."""

    def __init__(self, folder):
        self.folder = Path(folder)
        self.count = 0

    def run(self, kind, rows):
        self.count += 1
        name = self.folder / ("p%d.%s" % (self.count, "ine" if kind == "H" else "ext"))
        write_cdd(kind, rows, name)
        subprocess.run([SCDD, str(name)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        ext = ".ext" if kind == "H" else ".ine"
        out = name.with_suffix(ext)  # scdd_gmp replaces the suffix (some builds append it)
        return read_cdd(out if out.exists() else Path(str(name) + ext))

    def vertices(self, A, b):
        rows, lin = self.run("H", [[bb] + [-x for x in a] for a, bb in zip(A, b)])
        assert not lin, "the random instances have no lines"
        pts = [[x / r[0] for x in r[1:]] for r in rows if r[0] != 0]
        rays = [r[1:] for r in rows if r[0] == 0]
        return point_set(pts), ray_set(rays)

    def halfspaces(self, V, R=()):
        rows, lin = self.run("V", [[1] + list(v) for v in V] + [[0] + list(r) for r in R])
        assert not lin, "the random instances are full-dimensional"
        # cdd writes the trivial row 1 0 .. 0 (t >= 0) for some unbounded sets
        return {primitive([-x for x in r[1:]] + [r[0]]) for r in rows if any(r[1:])}


@pytest.fixture(scope="module")
def scdd():
    if SCDD is None:
        pytest.fail("scdd_gmp (Debian libcdd-tools, installed by scripts/bootstrap.sh) is missing")
    with tempfile.TemporaryDirectory() as d:
        yield Scdd(d)


def random_h(rng, d, bounded):
    m = rng.randint(d + 1, 2 * d + 4)
    A = [[rng.randint(-6, 6) for _ in range(d)] for _ in range(m)]
    b = [rng.randint(1, 12) for _ in range(m)]  # 0 inside: full-dimensional
    for k in range(d):  # x_k <= 9 (no lines); with -x_k <= 9 too when bounded
        e = [0] * d
        e[k] = 1
        A.append(e), b.append(9)
        if bounded:
            A.append([-x for x in e]), b.append(9)
    return A, b


def random_v(rng, d):
    V = [[0] * d] + [[7 if j == k else 0 for j in range(d)] for k in range(d)]  # a full simplex
    V += [[Fraction(rng.randint(-20, 20), rng.randint(1, 3)) for _ in range(d)] for _ in range(rng.randint(1, 3 * d + 3))]
    rng.shuffle(V)
    return V


def test_random_polytopes_against_scdd_gmp(scdd):
    rng = random.Random(20261224)
    for i in range(200):
        d = 2 + i % 3
        # H -> V (every fourth unbounded: rays)
        A, b = random_h(rng, d, bounded=i % 4 != 0)
        V, R, L = pc.generators(A, b)
        assert len(L) == 0
        oracle_points, oracle_rays = scdd.vertices(A, b)
        assert point_set(V) == oracle_points, (A, b)
        assert ray_set(R) == oracle_rays, (A, b)
        if i % 4 != 0:
            assert point_set(pc.vertices(np.array(A), np.array(b))) == oracle_points
        # V -> H, and with the rays of the unbounded case
        W = random_v(rng, d)
        A2, b2 = pc.halfspaces(W)
        assert facet_set(A2, b2) == scdd.halfspaces(W), W
        if len(R):
            A3, b3 = pc.halfspaces(list(V), rays=list(R))
            assert facet_set(A3, b3) == scdd.halfspaces(list(V), list(R))
        # project: {E x + f | A x <= b}, the oracle's vertices mapped, then its facets
        if i % 4 != 0:
            k = 2 if d < 4 else rng.choice((2, 3))
            while True:
                E = [[rng.randint(-3, 3) for _ in range(d)] for _ in range(k)]
                if np.linalg.matrix_rank(np.array(E, dtype=float)) == k:
                    break
            f = [rng.randint(-2, 2) for _ in range(k)]
            image = [[sum(E[r][j] * v[j] for j in range(d)) + f[r] for r in range(k)] for v in oracle_points]
            PA, Pb, PAeq, Pbeq = pc.project(A, b, E, f, equalities=True)
            assert len(PAeq) == 0
            assert facet_set(PA, Pb) == scdd.halfspaces(image), (A, b, E, f)
            proj_vertices = pc.project_polytope((np.array(E), np.array(f)), (np.array(A), np.array(b)))
            assert point_set(proj_vertices) == point_set(pc.generators(PA, Pb)[0])


# ---- closed forms ----

def cube_h(n):
    A = [[(1 if j == k else 0) * s for j in range(n)] for k in range(n) for s in (1, -1)]
    return A, [1] * (2 * n)


def cross_v(n):
    return [[s if j == k else 0 for j in range(n)] for k in range(n) for s in (1, -1)]


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_cube_and_cross_polytope(n):
    A, b = cube_h(n)
    V = pc.vertices(A, b)
    assert point_set(V) == set(itertools.product((Fraction(-1), Fraction(1)), repeat=n))
    A2, b2 = pc.halfspaces(V)
    assert facet_set(A2, b2) == facet_set(A, b) and len(A2) == 2 * n
    # the cross-polytope conv{+-e_k}: 2n vertices, 2^n facets s . x <= 1 (s in {-1, 1}^n)
    C = cross_v(n)
    A3, b3 = pc.halfspaces(C)
    expected = {tuple(s) + (1,) for s in itertools.product((-1, 1), repeat=n)} if n > 1 else {(1, 1), (-1, 1)}
    assert facet_set(A3, b3) == expected
    assert point_set(pc.vertices(A3, b3)) == point_set(C)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 7])
def test_simplex(n):
    # {x >= 0, sum x <= 1}: n + 1 vertices 0, e_k; and back
    A = [[-1 if j == k else 0 for j in range(n)] for k in range(n)] + [[1] * n]
    b = [0] * n + [1]
    V = pc.vertices(A, b)
    assert point_set(V) == {tuple(Fraction(int(j == k)) for j in range(n)) for k in range(-1, n)}
    A2, b2 = pc.halfspaces(V)
    assert facet_set(A2, b2) == facet_set(A, b)


def cyclic_facets(m, d):
    k = d // 2
    if d % 2 == 0:
        return m * comb(m - k, k) // (m - k)
    return 2 * comb(m - k - 1, k)


@pytest.mark.parametrize("m,d", [(6, 2), (7, 3), (8, 4), (9, 4), (8, 5), (9, 6)])
def test_cyclic_polytope(m, d):
    V = [[t ** j for j in range(1, d + 1)] for t in range(1, m + 1)]
    A, b = pc.halfspaces(V)
    assert len(A) == cyclic_facets(m, d)
    # simplicial: every facet holds exactly d of the points (Gale's evenness, counted)
    for a, bb in zip(A, b):
        on = [v for v in V if sum(x * y for x, y in zip(a, v)) == bb]
        assert len(on) == d
        assert all(sum(x * y for x, y in zip(a, v)) <= bb for v in V)
    assert point_set(pc.vertices(A, b)) == point_set(V)


def rank(vectors):
    rows = [[Fraction(x) for x in v] for v in vectors]
    r = 0
    cols = len(rows[0]) if rows else 0
    for c in range(cols):
        pivot = next((i for i in range(r, len(rows)) if rows[i][c] != 0), None)
        if pivot is None:
            continue
        rows[r], rows[pivot] = rows[pivot], rows[r]
        for i in range(len(rows)):
            if i != r and rows[i][c] != 0:
                f = rows[i][c] / rows[r][c]
                rows[i] = [x - f * y for x, y in zip(rows[i], rows[r])]
        r += 1
    return r


def f_vector(V, A, b):
    """(f_0, .., f_{n-1}) from the vertex-facet incidences alone: the proper faces are the
    nonempty intersections of facets' vertex sets, each of the dimension of its affine hull."""
    V = [tuple(Fraction(x) for x in v) for v in V]
    facets = {frozenset(i for i, v in enumerate(V) if sum(x * y for x, y in zip(a, v)) == bb) for a, bb in zip(A, b)}
    faces, frontier = set(facets), set(facets)
    while frontier:
        new = {f & g for f in frontier for g in facets} - faces - {frozenset()}
        faces |= new
        frontier = new
    n = len(V[0])
    f = [0] * n
    for face in faces:
        pts = [V[i] for i in sorted(face)]
        f[rank([[x - y for x, y in zip(p, pts[0])] for p in pts[1:]]) if len(pts) > 1 else 0] += 1
    return f


@pytest.mark.parametrize("n", [2, 3, 4])
def test_f_vectors_in_closed_form(n):
    A, b = cube_h(n)
    assert f_vector(pc.vertices(A, b), A, b) == [2 ** (n - k) * comb(n, k) for k in range(n)]
    C = cross_v(n)
    A2, b2 = pc.halfspaces(C)
    assert f_vector(C, A2, b2) == [2 ** (k + 1) * comb(n, k + 1) for k in range(n)]
    S = [[0] * n] + [[int(j == k) for j in range(n)] for k in range(n)]
    A3, b3 = pc.halfspaces(S)
    assert f_vector(pc.vertices(A3, b3), A3, b3) == [comb(n + 1, k + 1) for k in range(n)]
    # cyclic polytopes C(m, n): polygons, then f = (m, 3m - 6, 2m - 4) and (m, C(m, 2), m(m - 3), m(m - 3)/2)
    m = 8
    V = [[t ** j for j in range(1, n + 1)] for t in range(1, m + 1)]
    A4, b4 = pc.halfspaces(V)
    expected = {2: [m, m], 3: [m, 3 * m - 6, 2 * m - 4], 4: [m, comb(m, 2), m * (m - 3), m * (m - 3) // 2]}[n]
    assert f_vector(pc.vertices(A4, b4), A4, b4) == expected


# ---- floats as users mean them ----

def sphere_points(seed=0, count=200):
    """200 float points on the unit sphere, from the 26 directions of {-1, 0, 1}^3 - {0}
    turned by a random rotation: each copy of a direction is scaled at random before it is
    normalized, so copies differ by rounding noise (45 distinct floats here)."""
    rng = np.random.default_rng(seed)
    dirs = np.array([d for d in itertools.product((-1, 0, 1), repeat=3) if any(d)], dtype=float)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    pick = np.concatenate([np.arange(26), rng.integers(0, 26, count - 26)])
    pts = []
    for k in pick:
        v = dirs[k] * rng.uniform(0.5, 2.0)
        pts.append(q @ (v / np.linalg.norm(v)))
    return np.array(pts)


def test_float_round_trip_gives_26():
    V = sphere_points()
    assert V.shape == (200, 3) and len({tuple(p) for p in V}) > 26
    A, b = pc.halfspaces(V)  # the documented default, tolerance=DEFAULT_TOLERANCE
    assert A.dtype == float and b.dtype == float
    W = pc.vertices(A, b)
    assert W.shape == (26, 3)
    # every direction found once, near its float copies
    for p in V:
        assert np.min(np.max(np.abs(W - p), axis=1)) < 1e-12
    # read exactly, the rounding noise stays: more than 26
    A0, b0 = pc.halfspaces(V, tolerance=0)
    assert len(pc.vertices(A0, b0, tolerance=0)) > 26
    assert pc.DEFAULT_TOLERANCE == 1e-9


def test_floats_read_as_meant():
    # 0.1 is 1/10, 2.0 is 2: exact results of float inputs
    V = pc.vertices([[1.0], [-1.0]], [0.1, 0.2], exact=True)
    assert point_set(V) == {(Fraction(-1, 5),), (Fraction(1, 10),)}
    assert point_set(pc.vertices([[1.0], [-1.0]], [0.1, 0.2], tolerance=0, exact=True)) == {
        (Fraction(-0.2),), (Fraction(0.1),)}
    assert point_set(pc.vertices([[1.0], [-1.0]], [0.1, 0.2], rationalize=10, exact=True)) == {
        (Fraction(-1, 5),), (Fraction(1, 10),)}
    # integers given as floats stay exact
    A, b = cube_h(3)
    Vf = pc.vertices(np.array(A, dtype=float), np.array(b, dtype=float), exact=True)
    assert point_set(Vf) == point_set(pc.vertices(A, b))
    Af, bf = pc.halfspaces(np.array(pc.vertices(A, b), dtype=float))
    assert Af.dtype == float and facet_set(Af, bf) == facet_set(A, b)
    # a point given twice with rounding noise is one vertex
    t = 1 / 3
    V2 = [[0.0, 0.0], [1.0, 0.0], [t, 1.0], [1 - 2 / 3, 1.0]]
    assert len(pc.vertices(*pc.halfspaces(V2))) == 3


def test_float_planes_through_one_apex_give_one_vertex():
    # a pyramid: 7 side planes through an apex, their b = n . apex rounded in floats, so that
    # read exactly they miss one another's apex by rounding errors; and z >= 0
    rng = np.random.default_rng(0)
    apex = rng.uniform(0.2, 0.9, 3)
    th = np.linspace(0, 2 * np.pi, 8)[:-1] + rng.uniform(0, 0.3, 7)
    N = np.array([[np.cos(t) * rng.uniform(0.5, 2), np.sin(t) * rng.uniform(0.5, 2), rng.uniform(0.3, 1.5)] for t in th])
    A = np.vstack([N, [0, 0, -1]])
    b = np.append(N @ apex, 0)
    V = pc.vertices(A, b)
    tops = V[V[:, 2] > 1e-6]
    assert len(tops) == 1 and np.max(np.abs(tops[0] - apex)) < 1e-12
    assert len(pc.vertices(A, b, tolerance=0)[pc.vertices(A, b, tolerance=0)[:, 2] > 1e-6]) > 1
    # the base: the same with and without merging (its points are far apart)
    base = V[V[:, 2] <= 1e-6]
    V0 = pc.vertices(A, b, tolerance=0)
    assert np.allclose(base, V0[V0[:, 2] <= 1e-6], rtol=0, atol=1e-12)


def test_tolerance_argument_checked():
    with pytest.raises(pc.InputError, match="tolerance"):
        pc.vertices([[1.0]], [1.0], tolerance=-1)
    with pytest.raises(pc.InputError, match="rationalize"):
        pc.vertices([[1.0]], [1.0], rationalize="nearest")


def test_exact_inputs_do_not_depend_on_tolerance():
    rng = random.Random(7)
    for i in range(30):
        d = 2 + i % 3
        A, b = random_h(rng, d, bounded=True)
        A = [[Fraction(x, rng.randint(1, 4)) for x in row] for row in A]
        W = random_v(rng, d)
        base_v = pc.vertices(A, b, tolerance=0)
        base_h = pc.halfspaces(W, tolerance=0)
        for kw in ({}, {"tolerance": 1e-9}, {"tolerance": 1e-3}, {"rationalize": "decimal"}, {"rationalize": 7}):
            v = pc.vertices(A, b, **kw)
            assert v.dtype == object and np.array_equal(v, base_v)
            h = pc.halfspaces(W, **kw)
            assert all(np.array_equal(x, y) for x, y in zip(h, base_h))
        # one exact type: ints where integral, Fractions otherwise
        assert all(type(x) is int or (type(x) is Fraction and x.denominator != 1) for x in base_v.flat)


def test_numpy_in_and_out():
    A = np.array([[1, 0], [0, 1], [-1, -1]], dtype=np.int64)
    b = np.array([1, 1, 0], dtype=np.int32)
    V = pc.vertices(A, b)
    assert isinstance(V, np.ndarray) and V.dtype == object and V.shape == (3, 2)
    Vf = pc.vertices(A, b, exact=False)
    assert Vf.dtype == float and point_set(Vf) == point_set(V)
    assert point_set(pc.vertices(A.astype(float), b.astype(float))) == point_set(V)
    assert pc.vertices(A.astype(float), b.astype(float)).dtype == float


# ---- the class, the operations, the questions ----

def test_polyhedron_class_and_drake_names():
    A, b = cube_h(2)
    P = pc.Polyhedron.from_halfspaces(A, b)
    H = pc.HPolyhedron(np.array(A), np.array(b))
    Q = pc.VPolytope(np.array([[-1, 1, 1, -1], [-1, -1, 1, 1]]))  # Drake: one vertex per column
    assert P == H == Q and pc.Polytope is pc.Polyhedron
    assert P.ambient_dimension() == 2 and P.dim == 2
    assert P.IsBounded() and not P.IsEmpty() and P.PointInSet([1, 1]) and not P.PointInSet([1.5, 0])
    assert facet_set(Q.A(), Q.b()) == facet_set(A, b)
    with pytest.raises(TypeError, match="from_halfspaces"):
        pc.Polyhedron(A, b)
    # unbounded: rays, and vertices() refuses
    U = pc.Polyhedron.from_halfspaces([[-1, 0], [0, -1]], [0, 0])
    assert not U.is_bounded() and ray_set(U.rays()) == {(1, 0), (0, 1)}
    with pytest.raises(pc.InputError, match="unbounded"):
        U.vertices()
    # a line
    Lset = pc.Polyhedron.from_vertices([[0, 0]], lines=[[1, 1]])
    assert len(Lset.lines()) == 1 and Lset.contains([5, 5]) and not Lset.contains([1, 0])


def test_operations_against_closed_forms():
    A, b = cube_h(2)
    sq = pc.Polyhedron.from_halfspaces(A, b)
    # Minkowski sum of two unit squares [-1, 1]^2: [-2, 2]^2
    assert point_set(pc.minkowski_sum(sq, sq).vertices()) == set(itertools.product((-2, 2), repeat=2))
    # the square + the segment [0, (1, 1)]: a hexagon
    seg = pc.convex_hull([[0, 0], [1, 1]])
    assert point_set((sq.minkowski_sum(seg)).vertices()) == {(-1, -1), (1, -1), (2, 0), (2, 2), (0, 2), (-1, 1)}
    # the intersection with the square shifted by (1, 1): [0, 1]^2
    shifted = pc.Polyhedron.from_halfspaces(A, [2, 0, 2, 0])
    assert point_set(pc.intersect(sq, shifted).vertices()) == set(itertools.product((0, 1), repeat=2))
    # the hull of two squares' corners
    assert point_set(pc.convex_hull(sq, shifted).vertices()) == {(-1, -1), (1, -1), (2, 0), (2, 2), (0, 2), (-1, 1)}
    # project the 3-cube on (x0, x2), and onto x0 + x1
    cube = pc.Polyhedron.from_halfspaces(*cube_h(3))
    assert point_set(cube.project([0, 2]).vertices()) == set(itertools.product((-1, 1), repeat=2))
    assert point_set(cube.affine_image([[1, 1, 0]], [1]).vertices()) == {(-1,), (3,)}
    # emptiness: x <= 0 and x >= 1
    assert pc.is_empty([[1], [-1]], [0, -1]) and not pc.is_empty([[1], [-1]], [0, 0])
    E = pc.Polyhedron.from_halfspaces([[1], [-1]], [0, -1])
    assert E.is_empty() and len(E.generators()[0]) == 0
    assert E == pc.Polyhedron.from_vertices([], dim=1)
    assert pc.contains((A, b), [0.5, -1]) and not pc.contains((A, b), [0.5, -1.0001])
    # floats within the tolerance of a face count as inside; exact points decide exactly
    assert pc.contains((A, b), [1 + 1e-12, 0]) and not pc.contains((A, b), [Fraction(10 ** 12 + 1, 10 ** 12), 0])


def test_chebyshev_center():
    # the square [-1, 1]^2: centre 0, radius 1, exact in every norm
    A, b = cube_h(2)
    for norm in (2, "inf", 1):
        c, r = pc.chebyshev_center(A, b, norm=norm)
        assert list(c) == [0, 0] and r == 1
    # the triangle x <= 1, y <= 1, x + y >= 0: r = sqrt(2) / (1 + sqrt(2)), centre (1 - r, 1 - r)
    T = pc.Polyhedron.from_halfspaces([[1, 0], [0, 1], [-1, -1]], [1, 1, 0])
    c, r = T.chebyshev_center()
    exact_r = math.sqrt(2) / (1 + math.sqrt(2))
    assert isinstance(r, Fraction) and r <= Fraction(exact_r) + Fraction(1, 2 ** 40) and exact_r - float(r) < 2 ** -30
    # the ball lies inside exactly: b - a . c >= r ||a||, squared (exact in Fractions)
    for a, bb in (((1, 0), 1), ((0, 1), 1), ((-1, -1), 0)):
        slack = bb - a[0] * c[0] - a[1] * c[1]
        assert slack >= 0 and slack ** 2 >= r ** 2 * (a[0] ** 2 + a[1] ** 2)
    # the largest cube (norm inf) in the triangle: exact, r = 1/2 at (1/2, 1/2)? -x-y <= -2r: r = 1/2
    c2, r2 = T.chebyshev_center(norm="inf")
    assert r2 == Fraction(1, 2) and c2[0] + r2 <= 1 and -(c2[0] + c2[1]) + 2 * r2 <= 0
    with pytest.raises(pc.InputError, match="empty"):
        pc.chebyshev_center([[1], [-1]], [0, -1])
    with pytest.raises(pc.InputError, match="any radius"):
        pc.chebyshev_center([[1, 0]], [1])
    # a segment: radius 0
    assert pc.chebyshev_center([[1, 0], [-1, 0], [0, 1], [0, -1]], [1, 1, 0, 0])[1] == 0


def test_linprog_scipy_form():
    # max x + y s.t. x + 2y <= 4, 3x + y <= 6, x, y >= 0: (8/5, 6/5), value 14/5 (by hand)
    r = pc.linprog([-1, -1], A_ub=[[1, 2], [3, 1]], b_ub=[4, 6])
    assert r.success and r.status == 0 and r.fun == Fraction(-14, 5)
    assert list(r.x) == [Fraction(8, 5), Fraction(6, 5)]
    # marginals: d fun / d b_ub = -(dual prices 2/5, 1/5)
    assert list(r.ineqlin) == [Fraction(-2, 5), Fraction(-1, 5)]
    r2 = pc.linprog([1, 1], A_ub=[[1, 2], [3, 1]], b_ub=[4, 6], maximize=True)
    assert r2.fun == Fraction(14, 5)
    # floats in, floats out
    r3 = pc.linprog(np.array([-1.0, -1.0]), A_ub=np.array([[1.0, 2.0], [3.0, 1.0]]), b_ub=np.array([4.0, 6.0]))
    assert r3.x.dtype == float and r3.fun == -2.8
    # equalities, free variables: min x s.t. x - y = 1, y >= 2 (bounds per variable)
    r4 = pc.linprog([1, 0], A_eq=[[1, -1]], b_eq=[1], bounds=[(None, None), (2, None)])
    assert r4.fun == 3 and list(r4.x) == [3, 2]
    # infeasible: x <= -1 with x >= 0; its Farkas certificate
    r5 = pc.linprog([1], A_ub=[[1]], b_ub=[-1])
    assert r5.status == 2 and not r5.success and r5.fun is None
    y = r5.certificate  # rows: A_ub (x <= -1), lower (-x <= 0): y >= 0, sum y a = 0, sum y b < 0
    assert all(v >= 0 for v in y) and y[0] * 1 + y[1] * -1 == 0 and y[0] * -1 + y[1] * 0 < 0
    # unbounded: min -x, x >= 0
    r6 = pc.linprog([-1], bounds=(0, None))
    assert r6.status == 3 and r6.certificate[0] > 0
    # the polyhedron's own
    sq = pc.Polyhedron.from_halfspaces(*cube_h(2))
    assert sq.linprog([1, 2]).fun == -3 and sq.linprog([1, 2], maximize=True).fun == 3


def test_errors_name_the_argument():
    with pytest.raises(pc.InputError, match=r"b: expected 2 numbers"):
        pc.vertices([[1, 0], [0, 1]], [1])
    with pytest.raises(pc.InputError, match=r"A\[1\]: expected 2 numbers"):
        pc.vertices([[1, 0], [0]], [1, 1])
    with pytest.raises(pc.InputError, match=r"V\[0\]\[1\]: nan"):
        pc.halfspaces([[0.0, float("nan")]])
    with pytest.raises(pc.LimitError, match="max_rays"):
        pc.vertices(*cube_h(8), max_rays=10)  # 256 vertices
    with pytest.raises(pc.InputError, match="max_rays"):
        pc.halfspaces([[0, 0]], max_rays=0)
    with pytest.raises(pc.InputError, match="intersect"):
        pc.intersect(pc.convex_hull([[0]]), pc.convex_hull([[0, 0]]))


def test_pickle_round_trips():
    A, b = cube_h(3)
    objs = [
        pc.Polyhedron.from_halfspaces(A, b),
        pc.Polyhedron.from_vertices(sphere_points()[:30]),
        pc.Polyhedron.from_halfspaces([[-1, 0], [0, -1]], [0, 0]),
        pc.linprog([-1, -1], A_ub=[[1, 2], [3, 1]], b_ub=[4, 6]),
        pc.linprog(np.array([-1.0, -1.0]), A_ub=np.array([[1.0, 2.0], [3.0, 1.0]]), b_ub=np.array([4.0, 6.0])),
        pc.linprog([1], A_ub=[[1]], b_ub=[-1]),
    ]
    for o in objs:
        back = pickle.loads(pickle.dumps(o))
        assert back == o and type(back) is type(o)
    P = objs[0]
    P.vertices()  # both forms held
    back = pickle.loads(pickle.dumps(P))
    assert back == P and np.array_equal(back.vertices(), P.vertices())
    for arr in (pc.vertices(A, b), pc.halfspaces(sphere_points())[0]):
        assert np.array_equal(pickle.loads(pickle.dumps(arr)), arr)
