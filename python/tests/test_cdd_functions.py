"""polycone.cdd's pycddlib 3 functions, each against answers worked out by hand: ranks and
bases by elimination, redundancy and linearity certificates checked by their defining
inequalities, canonical forms, Fourier-Motzkin and block elimination of small systems,
exact LPs with their optimal values and dual multipliers, and the incidences and
adjacencies of squares, cubes and cross-polytopes (closed forms, independent of order)."""
import itertools
import pickle
from fractions import Fraction

import pytest

import polycone
import polycone.cdd as cdd
import polycone.cdd.gmp as gmp

H, V = cdd.RepType.INEQUALITY, cdd.RepType.GENERATOR


def value(row, x):
    """b + A.x of an H row at the point x."""
    return row[0] + sum(a * t for a, t in zip(row[1:], x))


def hvalue(row, z):
    """The row (t, v) . (z_0, z) of a V row on the halfspace z_0 + z.x >= 0."""
    return sum(a * t for a, t in zip(row, z))


# ---- enums --------------------------------------------------------------------------------


def test_enums_are_intenums_with_cddlibs_values_shared_by_gmp():
    assert [(e.name, int(e)) for e in cdd.RepType] == [("UNSPECIFIED", 0), ("INEQUALITY", 1), ("GENERATOR", 2)]
    assert [e.name for e in cdd.RowOrderType] == [
        "MAX_INDEX", "MIN_INDEX", "MIN_CUTOFF", "MAX_CUTOFF", "MIX_CUTOFF", "LEX_MIN", "LEX_MAX", "RANDOM_ROW"]
    assert [(e.name, int(e)) for e in cdd.LPObjType] == [("NONE", 0), ("MAX", 1), ("MIN", 2)]
    assert cdd.LPStatusType.UNDECIDED == 0 and cdd.LPStatusType.OPTIMAL == 1
    for name in ("RepType", "RowOrderType", "LPObjType", "LPSolverType", "LPStatusType"):
        assert getattr(cdd, name) is getattr(gmp, name)


# ---- matrices -----------------------------------------------------------------------------


def test_matrix_attributes_copy_append_and_pickle():
    m = cdd.matrix_from_array([[1, 2], [3, 4]], lin_set={1}, rep_type=V, obj_type=cdd.LPObjType.MAX, obj_func=[5, 6])
    assert m.array == [[1.0, 2.0], [3.0, 4.0]] and all(type(x) is float for r in m.array for x in r)
    assert m.lin_set == {1} and m.rep_type == V and m.obj_type == cdd.LPObjType.MAX and m.obj_func == [5.0, 6.0]
    assert cdd.matrix_from_array([[1, 2, 3]]).obj_func == [0.0, 0.0, 0.0]
    c = cdd.matrix_copy(m)
    cdd.matrix_append_to(c, cdd.matrix_from_array([[7, 8]], lin_set={0}))
    assert c.array == [[1, 2], [3, 4], [7, 8]] and c.lin_set == {1, 2} and m.array == [[1, 2], [3, 4]]
    back = pickle.loads(pickle.dumps(m))
    assert (back.array, back.lin_set, back.rep_type, back.obj_type, back.obj_func) == (
        m.array, m.lin_set, m.rep_type, m.obj_type, m.obj_func)
    g = gmp.matrix_from_array([[1, Fraction(1, 3)]])
    assert g.array == [[1, Fraction(1, 3)]] and all(type(x) is Fraction for x in g.array[0])
    assert pickle.loads(pickle.dumps(g)).array == g.array


def test_matrix_errors_as_pycddlib_raises_them():
    with pytest.raises(ValueError):
        cdd.matrix_from_array([[1, 2], [3]])
    with pytest.raises(TypeError, match="must be real number"):
        cdd.matrix_from_array([["1"]])
    with pytest.raises(AttributeError, match="'float' object has no attribute 'numerator'"):
        gmp.matrix_from_array([[0.5]])
    m = cdd.matrix_from_array([[1, 2]])
    with pytest.raises(ValueError, match="column size"):
        m.obj_func = [1, 2, 3]
    with pytest.raises(ValueError, match="column sizes differ"):
        cdd.matrix_append_to(m, cdd.matrix_from_array([[1, 2, 3]]))
    with pytest.raises(ValueError, match="rep_type"):
        cdd.redundant(m, 0)
    with pytest.raises(ValueError, match="rep_type unspecified"):
        cdd.matrix_canonicalize(m)
    with pytest.raises(ValueError, match="rep_type"):
        cdd.polyhedron_from_matrix(m)
    m.rep_type = H
    with pytest.raises(IndexError):
        cdd.redundant(m, 1)
    m.lin_set = {0}
    with pytest.raises(ValueError, match="row must not be in lin_set"):
        cdd.implicit_linearity(m, 0)


def test_float_matrix_text_in_cddlibs_layout():
    m = cdd.matrix_from_array([[1, 0.5], [-2, 10]], rep_type=H, lin_set={1})
    assert str(m) == "H-representation\nlinearity 1 2\nbegin\n 2 2 real\n  1  5.000000000E-01\n -2 10\nend"


def test_gmpy2_numbers_are_read_exactly():
    gmpy2 = pytest.importorskip("gmpy2")
    m = gmp.matrix_from_array([[gmpy2.mpq(1, 3), gmpy2.mpz(2)]])
    assert m.array == [[Fraction(1, 3), Fraction(2)]]


# ---- rank ---------------------------------------------------------------------------------


def test_matrix_rank_by_elimination_in_row_order():
    # row 1 = 2 row 0; row 2 independent; the pivots: column 0 for row 0, then row 2's
    # first nonzero after reduction, column 1
    m = cdd.matrix_from_array([[1, 2, 0], [2, 4, 0], [0, 1, 1]])
    assert cdd.matrix_rank(m) == ({0, 2}, {0, 1}, 2)
    assert cdd.matrix_rank(m, ignored_rows={0}) == ({1, 2}, {0, 1}, 2)
    assert cdd.matrix_rank(m, ignored_cols={0}) == ({0, 2}, {1, 2}, 2)
    assert cdd.matrix_rank(cdd.matrix_from_array([[0, 0]])) == (set(), set(), 0)


# ---- redundancy and linearity ---------------------------------------------------------------


def test_redundant_inequality_and_its_certificate():
    # 1 - x >= 0, 2 - x >= 0, x >= 0: only row 1 is redundant
    rows = [[1, -1], [2, -1], [0, 1]]
    m = cdd.matrix_from_array(rows, rep_type=H)
    assert cdd.redundant(m, 1) is None
    x = cdd.redundant(m, 0)  # a point violating row 0 only: the least 1 - x >= -1 is x = 2
    assert x == [2.0] and value(rows[0], x) < 0 <= min(value(rows[1], x), value(rows[2], x))
    x = cdd.redundant(m, 2)
    assert value(rows[2], x) < 0 <= min(value(rows[0], x), value(rows[1], x))
    assert cdd.redundant_rows(m) == {1}


def test_redundant_generator_and_its_halfspace():
    # the points 0, 1, 2 on a line: 1 is redundant; 0 is cut off by a halfspace keeping 1, 2
    rows = [[1, 0], [1, 1], [1, 2]]
    m = gmp.matrix_from_array(rows, rep_type=V)
    assert gmp.redundant(m, 1) is None
    z = gmp.redundant(m, 0)
    assert hvalue(rows[0], z) < 0 <= min(hvalue(rows[1], z), hvalue(rows[2], z))
    assert all(type(t) is Fraction for t in z)
    assert gmp.redundant_rows(m) == {1}


def test_redundant_rows_keep_the_first_of_equal_rows():
    # x >= 0 twice and 1 + x >= 0: the later copy and the implied row go
    m = cdd.matrix_from_array([[0, 1], [0, 1], [1, 1], [1, -1]], rep_type=H)
    assert cdd.redundant_rows(m) == {1, 2}
    assert cdd.matrix_redundancy_remove(m) == ({1, 2}, [0, None, None, 1])
    assert m.array == [[0, 1], [1, -1]]


def test_strong_redundancy():
    # the square |x|, |y| <= 1 with 3 - x >= 0 (never tight) and a second 1 - x >= 0
    rows = [[1, -1, 0], [1, 1, 0], [1, 0, -1], [1, 0, 1], [3, -1, 0], [1, -1, 0]]
    m = cdd.matrix_from_array(rows, rep_type=H)
    assert cdd.s_redundant(m, 4) is None
    x = cdd.s_redundant(m, 5)  # redundant, but tight at x = 1: a point of the square there
    assert cdd.redundant(m, 5) is None and value(rows[5], x) == 0
    x = cdd.s_redundant(m, 0)  # not even redundant: still a point where the row is 0
    assert value(rows[0], x) == 0 and all(value(rows[k], x) >= 0 for k in range(1, 6))
    assert all(value(rows[k], x) >= 0 for k in range(5))
    assert cdd.s_redundant_rows(m) == {4}
    # V: the midpoint of a segment is strongly redundant, a repeated end point is not
    g = cdd.matrix_from_array([[1, 0], [1, 2], [1, 1], [1, 2]], rep_type=V)
    assert cdd.s_redundant_rows(g) == {2}


def test_implicit_linearity():
    # x >= 0 and -x >= 0 force x = 0; y >= 0 does not force y = 0
    rows = [[0, 1, 0], [0, -1, 0], [0, 0, 1]]
    m = cdd.matrix_from_array(rows, rep_type=H)
    assert cdd.implicit_linearity(m, 0) is None and cdd.implicit_linearity(m, 1) is None
    x = cdd.implicit_linearity(m, 2)
    assert value(rows[2], x) > 0 and all(value(r, x) >= 0 for r in rows)
    assert cdd.implicit_linearity_rows(m) == {0, 1}
    # V: the rays +u and -u make a line; the point is no linearity
    g = cdd.matrix_from_array([[0, 1, 0], [0, -1, 0], [1, 0, 1]], rep_type=V)
    assert cdd.implicit_linearity_rows(g) == {0, 1}


def test_matrix_canonicalize():
    # x + y >= 0 and -x - y >= 0 (so x + y = 0), 1 + x + y >= 0 (then redundant), x >= 0
    m = cdd.matrix_from_array([[0, 1, 1], [0, -1, -1], [1, 1, 1], [0, 1, 0]], rep_type=H)
    assert cdd.matrix_canonicalize(m) == ({0, 1}, {2}, [0, None, None, 1])
    assert m.array == [[0, 1, 1], [0, 1, 0]] and m.lin_set == {0}
    m = cdd.matrix_from_array([[0, 1, 1], [0, -1, -1], [1, 1, 1], [0, 1, 0]], rep_type=H)
    assert cdd.matrix_canonicalize_linearity(m) == ({0, 1}, [0, None, 1, 2])
    assert m.array == [[0, 1, 1], [1, 1, 1], [0, 1, 0]] and m.lin_set == {0}
    # no solution (x = 1 and x = -1): left as it is
    m = cdd.matrix_from_array([[1, -1], [1, 1]], rep_type=H, lin_set={0, 1})
    assert cdd.matrix_canonicalize(m) == (set(), set(), [0, 1]) and m.array == [[1, -1], [1, 1]]


# ---- adjacency by LPs -----------------------------------------------------------------------


def test_matrix_adjacency_of_a_square_and_a_triangle():
    square = cdd.matrix_from_array([[1, -1, 0], [1, 0, -1], [1, 1, 0], [1, 0, 1]], rep_type=H)  # sides in turn
    cyclic = [{1, 3}, {0, 2}, {1, 3}, {0, 2}]
    assert cdd.matrix_adjacency(square) == cyclic and cdd.matrix_weak_adjacency(square) == cyclic
    corners = cdd.matrix_from_array([[1, 1, 1], [1, -1, 1], [1, -1, -1], [1, 1, -1]], rep_type=V)
    assert cdd.matrix_adjacency(corners) == cyclic
    triangle = cdd.matrix_from_array([[1, 0, 0], [1, 1, 0], [1, 0, 1]], rep_type=V)
    assert cdd.matrix_adjacency(triangle) == [{1, 2}, {0, 2}, {0, 1}]


# ---- elimination -----------------------------------------------------------------------------


def test_fourier_elimination_of_a_triangle():
    # x >= 0, y >= 0, 1 - x - y >= 0; eliminating y: x >= 0 and (y >= 0) + (1 - x - y >= 0)
    m = gmp.matrix_from_array([[0, 1, 0], [0, 0, 1], [1, -1, -1]], rep_type=H)
    out = gmp.fourier_elimination(m)
    assert out.array == [[0, 1], [1, -1]] and out.lin_set == set() and out.rep_type == H
    # the combination is scaled by its smallest nonzero absolute entry: 2y >= 3x, 6 - y >= 0
    out = gmp.fourier_elimination(gmp.matrix_from_array([[0, -3, 2], [6, 0, -1]], rep_type=H))
    assert out.array == [[4, -1]]  # 12 - 3x >= 0, over 3
    with pytest.raises(RuntimeError, match="cannot handle linearity"):
        gmp.fourier_elimination(gmp.matrix_from_array([[0, 1, 1]], rep_type=H, lin_set={0}))


def test_block_elimination():
    m = gmp.matrix_from_array([[0, 1, 0], [0, 0, 1], [1, -1, -1]], rep_type=H)
    out = gmp.block_elimination(m, {2})
    assert sorted(map(tuple, out.array)) == [(0, 1), (1, -1)] and out.lin_set == set()
    # x + y = 2 and y >= 0, y eliminated: 2 - x >= 0
    m = gmp.matrix_from_array([[-2, 1, 1], [0, 0, 1]], rep_type=H, lin_set={0})
    assert gmp.block_elimination(m, {2}).array == [[2, -1]]
    # two variables at once: 1 + x + y + z >= 0, 1 + 2x - y - z >= 0 -> 2 + 3x >= 0
    m = gmp.matrix_from_array([[1, 1, 1, 1], [1, 2, -1, -1]], rep_type=H)
    assert gmp.block_elimination(m, {2, 3}).array == [[2, 3]]


# ---- linear programs ------------------------------------------------------------------------


def test_linprog_optimal_values_and_dual_multipliers():
    # max x + y subject to 1 - x >= 0, 2 - y >= 0, x >= 0, y >= 0: 3 at (1, 2), y = (1, 1)
    array = [[1, -1, 0], [2, 0, -1], [0, 1, 0], [0, 0, 1], [0, 1, 1]]
    lp = cdd.linprog_from_array(array, obj_type=cdd.LPObjType.MAX)
    assert lp.status == cdd.LPStatusType.UNDECIDED and lp.obj_value == 0.0 and lp.primal_solution == [0.0, 0.0]
    assert lp.dual_solution == [] and lp.array == array
    cdd.linprog_solve(lp, solver=cdd.LPSolverType.CRISS_CROSS)
    assert lp.solver == cdd.LPSolverType.CRISS_CROSS and lp.status == cdd.LPStatusType.OPTIMAL
    assert lp.obj_value == 3.0 and lp.primal_solution == [1.0, 2.0] and lp.dual_solution == [(0, 1.0), (1, 1.0)]
    lp = cdd.linprog_from_array(array, obj_type=cdd.LPObjType.MIN)
    cdd.linprog_solve(lp)
    assert lp.obj_value == 0.0 and lp.primal_solution == [0.0, 0.0]
    assert lp.dual_solution == [(2, -1.0), (3, -1.0)]  # <= 0 when minimizing
    back = pickle.loads(pickle.dumps(lp))
    assert back.array == array and back.obj_type == cdd.LPObjType.MIN


def test_linprog_statuses():
    def status(array, obj):
        lp = cdd.linprog_from_array(array, obj_type=obj)
        cdd.linprog_solve(lp)
        return lp.status

    MAX, MIN, S = cdd.LPObjType.MAX, cdd.LPObjType.MIN, cdd.LPStatusType
    assert status([[0, 1], [0, 1]], MAX) == S.DUAL_INCONSISTENT  # x >= 0, max x
    assert status([[0, 1], [0, 1]], MIN) == S.OPTIMAL
    assert status([[-1, 1], [0, -1], [0, 1]], MAX) == S.INCONSISTENT  # x >= 1, x <= 0
    assert status([[0, 1, 0], [0, 0, 1]], MAX) == S.STRUC_DUAL_INCONSISTENT  # y in no row
    with pytest.raises(ValueError, match="obj_type must be MIN or MAX"):
        cdd.linprog_from_array([[1, 1], [1, 1]], obj_type=cdd.LPObjType.NONE)


def test_linprog_from_matrix_exact():
    # min 3x + 2y subject to x + y = 4/3 (lin_set), x, y >= 0: 8/3 at (0, 4/3)
    m = gmp.matrix_from_array([[Fraction(4, 3), -1, -1], [0, 1, 0], [0, 0, 1]], rep_type=H, lin_set={0},
                              obj_type=cdd.LPObjType.MIN, obj_func=[0, 3, 2])
    lp = gmp.linprog_from_matrix(m)
    assert lp.array == [[Fraction(4, 3), -1, -1], [0, 1, 0], [0, 0, 1], [Fraction(-4, 3), 1, 1], [0, 3, 2]]
    gmp.linprog_solve(lp)
    assert lp.obj_value == Fraction(8, 3) and type(lp.obj_value) is Fraction
    assert lp.primal_solution == [0, Fraction(4, 3)]
    m.obj_type = cdd.LPObjType.NONE
    with pytest.raises(ValueError, match="obj_type must be MIN or MAX"):
        gmp.linprog_from_matrix(m)


# ---- polyhedra: incidence and adjacency (closed forms) ------------------------------------------


def cube_h(d):
    rows = []
    for k in range(d):
        for s in (1, -1):
            r = [1] + [0] * d
            r[1 + k] = -s  # 1 - s x_k >= 0
            rows.append(r)
    return rows


@pytest.mark.parametrize("d", [2, 3])
def test_cube_incidence_and_adjacency(d):
    rows = cube_h(d)
    poly = cdd.polyhedron_from_matrix(cdd.matrix_from_array(rows, rep_type=H), row_order=cdd.RowOrderType.LEX_MIN)
    gen = cdd.copy_generators(poly)
    assert cdd.copy_output(poly).array == gen.array and cdd.copy_input(poly).array == rows
    verts = [tuple(int(t) for t in r[1:]) for r in gen.array]
    assert sorted(verts) == sorted(itertools.product((-1, 1), repeat=d))
    inc = cdd.copy_incidence(poly)
    for v, s in zip(verts, inc):  # vertex v is on the sides 1 - v_k x_k >= 0
        assert s == {2 * k + (0 if v[k] == 1 else 1) for k in range(d)}
    inp = cdd.copy_input_incidence(poly)
    assert len(inp) == 2 * d + 1 and inp[-1] == set()  # the added row x_0 >= 0 holds no vertex
    assert all(len(s) == 2 ** (d - 1) for s in inp[:-1])
    adj = cdd.copy_adjacency(poly)  # vertices differing in one coordinate
    for i, v in enumerate(verts):
        assert adj[i] == {j for j, w in enumerate(verts) if sum(a != b for a, b in zip(v, w)) == 1}
    iadj = cdd.copy_input_adjacency(poly)  # sides of different coordinates meet
    for i in range(2 * d):
        assert iadj[i] == {j for j in range(2 * d) if j // 2 != i // 2}
    assert iadj[-1] == set()


def test_cross_polytope_facets_from_vertices():
    # conv(+-e_k) in R^3: 8 facets s.x <= 1, each on 3 vertices, adjacent when one sign differs
    pts = [[1] + [s if j == k else 0 for j in range(3)] for k in range(3) for s in (1, -1)]
    poly = gmp.polyhedron_from_matrix(gmp.matrix_from_array(pts, rep_type=V))
    ineq = gmp.copy_inequalities(poly)
    assert ineq.rep_type == H and ineq.lin_set == set()
    signs = [tuple(-int(t / r[0]) for t in r[1:]) for r in ineq.array]
    assert sorted(signs) == sorted(itertools.product((-1, 1), repeat=3))
    inc = gmp.copy_incidence(poly)
    for s, vs in zip(signs, inc):
        assert vs == {2 * k + (0 if s[k] == 1 else 1) for k in range(3)}
    adj = gmp.copy_adjacency(poly)
    for i, s in enumerate(signs):
        assert adj[i] == {j for j, t in enumerate(signs) if sum(a != b for a, b in zip(s, t)) == 1}
    assert all(len(s) == 4 for s in gmp.copy_input_incidence(poly))  # each vertex on 4 facets


def test_a_line_through_a_point_as_a_generator():
    # pycddlib's nonstandard V row: the line through (1/2, 1/2) in lin_set as (2, 1, 1), and
    # the point (1, 3/2, 1) as (4, 6, 4): the half-line (1/2, 1/2) + t (2, 1), t >= 0
    poly = gmp.polyhedron_from_matrix(gmp.matrix_from_array([[2, 1, 1], [4, 6, 4]], rep_type=V, lin_set={0}))
    h = gmp.copy_inequalities(poly)

    def inside(x):
        return all(value(r, x) == 0 if i in h.lin_set else value(r, x) >= 0 for i, r in enumerate(h.array))

    assert inside([Fraction(1, 2), Fraction(1, 2)]) and inside([Fraction(5, 2), Fraction(3, 2)])
    assert not inside([Fraction(-3, 2), Fraction(-1, 2)]) and not inside([1, 1])
    assert len(h.lin_set) == 1 and len(h.array) == 2


def test_empty_matrix_makes_an_empty_polyhedron():
    poly = cdd.polyhedron_from_matrix(cdd.matrix_from_array([], rep_type=H))
    assert cdd.copy_generators(poly).array == []


def test_matrix_adjacency_by_lps_agrees_with_the_conversion():
    # a random polytope in R^3 (a box cut by random planes), made irredundant: the facets
    # adjacent by LPs are those the conversion's incidences make adjacent; weak adjacency
    # (a common point) holds for every adjacent pair
    import random

    rnd = random.Random(7)
    rows = [[3, -1, 0, 0], [3, 1, 0, 0], [3, 0, -1, 0], [3, 0, 1, 0], [3, 0, 0, -1], [3, 0, 0, 1]]
    rows += [[rnd.randint(2, 6)] + [rnd.randint(-3, 3) for _ in range(3)] for _ in range(6)]
    m = gmp.matrix_from_array(rows, rep_type=H)
    gmp.matrix_redundancy_remove(m)
    adj = gmp.matrix_adjacency(m)
    assert adj == gmp.copy_input_adjacency(gmp.polyhedron_from_matrix(m))[:-1]
    weak = gmp.matrix_weak_adjacency(m)
    assert all(a <= w for a, w in zip(adj, weak))
    assert all(len(a) >= 3 for a in adj)  # a facet of a 3-polytope has at least 3 neighbours


def test_tolerance_reads_the_floats_as_decimals():
    # the triangle (0, 0), (0.3, 0), (0, 0.3) and the point (0.1, 0.2) on its long edge as
    # decimals; in binary 0.1 + 0.2 > 0.3, so read exactly the point is a fourth vertex
    rows = [[1, 0, 0], [1, 0.3, 0], [1, 0, 0.3], [1, 0.1, 0.2]]

    def facets(**kw):
        m = cdd.matrix_from_array(rows, rep_type=cdd.RepType.GENERATOR, **kw)
        return len(cdd.copy_inequalities(cdd.polyhedron_from_matrix(m)).array)

    assert facets() == 4
    assert facets(tolerance=0) == 4
    assert facets(tolerance=1e-9) == 3
    # the matrix keeps the floats it was given, and its copies keep the tolerance
    m = cdd.matrix_from_array(rows, rep_type=cdd.RepType.GENERATOR, tolerance=1e-9)
    assert m.array[3] == [1.0, 0.1, 0.2]
    c = cdd.matrix_copy(m)
    assert len(cdd.copy_inequalities(cdd.polyhedron_from_matrix(c)).array) == 3
    # pycddlib 2's constructor too
    m2 = cdd.Matrix(rows, number_type="float", tolerance=1e-9)
    m2.rep_type = cdd.RepType.GENERATOR
    assert len(cdd.Polyhedron(m2).get_inequalities()) == 3
    # integers stay exact whatever the tolerance
    ints = [[1, 0, 0], [1, 3, 0], [1, 0, 3], [1, 1, 2]]
    for tol in (None, 1e-9, 1e-3):
        m3 = cdd.matrix_from_array(ints, rep_type=cdd.RepType.GENERATOR, tolerance=tol)
        assert len(cdd.copy_inequalities(cdd.polyhedron_from_matrix(m3)).array) == 3
    with pytest.raises(polycone.InputError, match="tolerance"):
        cdd.matrix_from_array(rows, tolerance=-1)
