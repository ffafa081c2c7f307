"""polycone.cdd, the pycddlib-like shim: the calls pypoman-style code makes (pycddlib 2.x
classes and 3.x functions), with numpy arrays in and out, on polytopes and cones whose
answers are known."""
import itertools
from fractions import Fraction

import numpy as np
import pytest

import polycone
import polycone.cdd as cdd
import polycone.cdd.gmp as cdd_gmp


# The three routines below are written the way pypoman's duality module uses pycddlib 2.x.
def polytope_vertices(A, b):
    b = b.reshape((b.shape[0], 1))
    mat = cdd.Matrix(np.hstack([b, -A]), number_type="float")
    mat.rep_type = cdd.RepType.INEQUALITY
    P = cdd.Polyhedron(mat)
    g = P.get_generators()
    V = np.array(g)
    vertices = []
    for i in range(V.shape[0]):
        if V[i, 0] != 1:
            raise ValueError("not a polytope")
        if i not in g.lin_set:
            vertices.append(V[i, 1:])
    return vertices


def polytope_halfspaces(vertices):
    V = np.vstack(vertices)
    t = np.ones((V.shape[0], 1))
    mat = cdd.Matrix(np.hstack([t, V]), number_type="float")
    mat.rep_type = cdd.RepType.GENERATOR
    P = cdd.Polyhedron(mat)
    bA = np.array(P.get_inequalities())
    if bA.shape == (0,):
        raise ValueError("no inequalities")
    return -bA[:, 1:], bA[:, 0]  # A x <= b


def cone_face_matrix(S):
    """Rows A with A x <= 0 exactly for x = S y, y >= 0 (the span form S given by columns)."""
    V = np.hstack([np.zeros((S.shape[1], 1)), S.T])
    mat = cdd.Matrix(V, number_type="float")
    mat.rep_type = cdd.RepType.GENERATOR
    P = cdd.Polyhedron(mat)
    ineq = P.get_inequalities()
    H = np.array(ineq)
    if H.shape == (0,):
        return np.zeros((1, S.shape[0]))
    A = []
    for i in range(H.shape[0]):
        if np.linalg.norm(H[i, 1:]) < 1e-10:
            continue
        if abs(H[i, 0]) > 1e-10:
            raise ValueError("not a cone")
        if i not in ineq.lin_set:
            A.append(-H[i, 1:])
    return np.array(A)


def test_cube_vertices_from_inequalities():
    A = np.vstack([np.eye(3), -np.eye(3)])
    b = np.ones(6)
    verts = polytope_vertices(A, b)
    assert sorted(map(tuple, verts)) == sorted(itertools.product((-1.0, 1.0), repeat=3))


def test_halfspaces_of_a_triangle():
    A, b = polytope_halfspaces([np.array([0, 0]), np.array([1, 0]), np.array([0, 1]), np.array([0.25, 0.25])])
    assert A.shape == (3, 2)  # the interior point adds no facet
    # every vertex satisfies A x <= b, two of them tightly per facet
    for row, rhs in zip(A, b):
        tight = [v for v in ([0, 0], [1, 0], [0, 1]) if abs(row @ v - rhs) < 1e-12]
        assert len(tight) == 2 and all(row @ v <= rhs + 1e-12 for v in ([0, 0], [1, 0], [0, 1]))


def test_cone_face_matrix_of_a_friction_cone():
    # a planar friction cone with mu = 1/2 around +y: generators (1/2, 1) and (-1/2, 1)
    S = np.array([[0.5, -0.5], [1.0, 1.0]])
    A = cone_face_matrix(S)
    assert A.shape == (2, 2)
    for a in A:
        assert all(a @ S[:, j] <= 1e-12 for j in range(2))
    assert (A @ np.array([0.0, 1.0]) < 0).all() and (A @ np.array([1.0, 0.0]) > 0).any()


def test_fraction_number_type_is_exact():
    mat = cdd.Matrix([[2, -1, -1, 0], [0, 1, 0, 0], [0, 0, 1, 0]], number_type="fraction")
    mat.rep_type = cdd.RepType.INEQUALITY
    gen = cdd.Polyhedron(mat).get_generators()
    assert gen.rep_type == cdd.RepType.GENERATOR and gen.col_size == 4
    # the triangle (0,0), (2,0), (0,2) times the z axis: 3 vertices and a line
    lines = [gen[i] for i in gen.lin_set]
    assert lines == [(0, 0, 0, 1)]
    points = sorted(gen[i] for i in range(gen.row_size) if i not in gen.lin_set)
    assert points == [(1, 0, 0, 0), (1, 0, 2, 0), (1, 2, 0, 0)]
    assert all(type(x) in (int, Fraction) for row in gen for x in row)


def test_float_input_is_read_exactly():
    # the point 0.1 is the double nearest 1/10; the fraction view shows its exact value
    mat = cdd.Matrix([[1, 0.1], [1, 1]], number_type="fraction")
    mat.rep_type = cdd.RepType.GENERATOR
    h = cdd.Polyhedron(mat).get_inequalities()
    assert Fraction(0.1) in {abs(row[0] / row[1]) for row in h if row[1] != 0}


def test_matrix_api():
    m = cdd.Matrix([[1, 2], [3, 4]])
    assert m.number_type == "fraction" and m.row_size == 2 and m.col_size == 2 and len(m) == 2
    assert m[0] == (1, 2) and m[0:2] == ((1, 2), (3, 4)) and list(m) == [(1, 2), (3, 4)]
    m.extend([[5, 6]], linear=True)
    assert m.lin_set == frozenset({2}) and m.row_size == 3
    c = m.copy()
    c.lin_set = {0}
    assert m.lin_set == frozenset({2})
    assert cdd.Matrix([[1.5, 2]]).number_type == "float"
    with pytest.raises(IndexError):
        m.lin_set = {7}
    with pytest.raises(polycone.InputError):
        m.extend([[1, 2, 3]])
    with pytest.raises(polycone.InputError, match="rep_type"):
        cdd.Polyhedron(m)
    m.rep_type = cdd.RepType.INEQUALITY
    assert str(m) == ("H-representation\nlinearity 1 3\nbegin\n 3 2 integer\n 1 2\n 3 4\n 5 6\nend\n")
    # pycddlib 2's canonicalize: 1 + 2x >= 0 and 3 + 4x >= 0 with 5 + 6x = 0 (x = -5/6):
    # 1 - 5/3 < 0, so the set is empty and the matrix is left as it is
    assert m.canonicalize() == (frozenset(), frozenset())
    assert m.row_size == 3


def test_pycddlib3_functions():
    A = np.vstack([np.eye(2), -np.eye(2)])
    mat = cdd.matrix_from_array(np.hstack([np.ones((4, 1)), -A]), rep_type=cdd.RepType.INEQUALITY)
    poly = cdd.polyhedron_from_matrix(mat)
    gen = cdd.copy_generators(poly)
    assert sorted(map(tuple, gen.array)) == [(1.0, -1.0, -1.0), (1.0, -1.0, 1.0), (1.0, 1.0, -1.0), (1.0, 1.0, 1.0)]
    assert all(type(x) is float for row in gen.array for x in row)
    assert cdd.copy_input(poly).array == mat.array
    assert len(cdd.copy_inequalities(poly).array) == 4
    exact = cdd_gmp.matrix_from_array([[1, -1, 0], [1, 0, -1], [0, 1, 0], [0, 0, 1]], rep_type=cdd.RepType.INEQUALITY)
    g = cdd_gmp.copy_generators(cdd_gmp.polyhedron_from_matrix(exact))
    assert sorted(map(tuple, g.array)) == [(1, 0, 0), (1, 0, 1), (1, 1, 0), (1, 1, 1)]


def test_thin_box_keeps_eight_vertices():
    # drake#20985: a box 1e-9 thin; the exact conversion keeps all 8 vertices
    A = np.vstack([np.eye(3), -np.eye(3)])
    b = np.array([1.0, 1.0, 1e-9, 0, 0, 0])
    assert len(polytope_vertices(A, b)) == 8
