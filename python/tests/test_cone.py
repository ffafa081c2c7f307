"""polycone.Cone: the paper's Fig. 5 pieces, the forms and their canonical order, the
operations (polar, intersection, convex sum, projection), the derived quantities, round trips
(forms, dicts, cdd text, pickle) and ConeUnion."""
import pickle
import random
from fractions import Fraction

import pytest

import polycone
from polycone import Cone, ConeUnion, InputError

from conftest import SOURCE_DIR, brute_force_extreme_rays, check_subset, dot, kernel, primitive, rank

# Fig. 5: d = [n; x cross n] for P1 (1,1) n (0,1); P2 (-2,0) n (-1,1) or (-1,-1); P3 (0,-1) n (0,-1);
# P4 (2,-1) n (0,-1)
D11, D21, D22, D3, D4 = [0, 1, 1], [-1, 1, -2], [-1, -1, 2], [0, -1, 0], [0, -1, -2]


def test_contact_vectors_of_fig5():
    assert polycone.contact_vector("planar", [1, 1], [0, 1]) == D11
    assert polycone.contact_vector("planar", [-2, 0], [-1, 1]) == D21
    assert polycone.contact_vector("planar", [-2, 0], [-1, -1]) == D22
    assert polycone.contact_vector("planar", [2, -1], [0, -1]) == D4
    assert polycone.contact_vector("planar", ["1/2", 0], [0, 2]) == [0, 2, 1]  # primitive: [0, 1, 1/2] * 2
    with pytest.raises(InputError, match="normal: the normal is zero"):
        polycone.contact_vector("planar", [0, 0], [0, 0])


def test_fig5_pieces_and_force_set():
    a1 = Cone.from_face([D11, D21, D3, D4])
    a2 = Cone.from_face([D11, D22, D3, D4])
    for a in (a1, a2):
        assert a.rays == [[1, 0, 0]] and a.lines == []
        assert a.dimension == 1 and a.is_pointed
    # eq. (34): F = (A1 + A2)* = face{[1, 0, 0]}: fx <= 0
    f = (a1 + a2).polar()
    assert f.faces == [[1, 0, 0]] and f.equalities == []
    assert f.rays == [[-1, 0, 0]] and sorted(f.lines) == [[0, 0, 1], [0, 1, 0]]
    assert f == Cone.from_face([[1, 0, 0]])
    # the file of the same piece reads the same cone
    assert polycone.read_cdd(SOURCE_DIR / "examples" / "data" / "fig5_A2.ine") == a2


def test_forms_are_canonical_and_minimal():
    # a redundant, scaled, shuffled description of the positive quadrant times a line
    c = Cone.from_face([[-2, 0, 0], [0, -1, 0], [-1, -1, 0], [-3, 0, 0]])
    assert c.faces == [[-1, 0, 0], [0, -1, 0]]
    assert c.rays == [[0, 1, 0], [1, 0, 0]] and c.lines == [[0, 0, 1]]
    d = Cone.from_span([[0, 5, 0], [3, 0, 0], [1, 1, 0], [0, 0, 1], [0, 0, -1]])
    assert d.rays == c.rays and d.lines == c.lines and d.faces == c.faces
    assert hash(c) == hash(d) and c == d and len({c, d}) == 1


def test_polar_swaps_forms_without_computing():
    c = Cone.from_face([[1, 2, 3], [-1, 0, 0]])
    p = c.polar()
    assert p.has_span_form and not p.has_face_form
    assert p.stored_forms()["rays"] == [[1, 2, 3], [-1, 0, 0]]
    assert p.polar() == c
    assert Cone.zero(3).polar() == Cone.whole_space(3)


def test_operations():
    quadrant = Cone.from_span([[1, 0], [0, 1]])
    halfplane = Cone.from_face([[0, -1]])
    assert (quadrant & halfplane) == quadrant and quadrant.intersection(halfplane) == quadrant
    assert quadrant.convex_sum(Cone.from_span([[-1, 0]])) == halfplane
    cube = Cone.from_face([[-1, 1, 0, 0], [-1, -1, 0, 0], [-1, 0, 1, 0], [-1, 0, -1, 0], [-1, 0, 0, 1], [-1, 0, 0, -1]])
    square = cube.projection([0, 1, 2])
    assert sorted(square.rays) == [[1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    with pytest.raises(InputError):
        cube.projection([0, 0])
    with pytest.raises(InputError, match="R\\^2 and R\\^3"):
        quadrant.intersection(Cone.zero(3))
    assert quadrant.relative_interior_point == [1, 1]
    assert halfplane.lineality_space == [[1, 0]] and not halfplane.is_pointed


def test_decisions_and_their_certificates():
    quadrant = Cone.from_span([[1, 0], [0, 1]])
    assert [1, 2] in quadrant and [-1, 2] not in quadrant
    r = quadrant.contains([-1, 2])
    assert not r and dot(r.separating, [-1, 2]) > 0
    s = Cone.from_span([[1, 1]]).is_subset(quadrant)
    assert s and s.subset
    s = quadrant.is_subset(Cone.from_span([[1, 1]]))
    assert not s
    check_subset(quadrant, Cone.from_span([[1, 1]]), s)
    e = quadrant.equals(Cone.from_span([[1, 0], [0, 1], [1, 1]]))
    assert e and e.counterexample is None
    e = quadrant.equals(Cone.from_span([[1, 0]]))
    assert not e and e.a_not_in_b
    check_subset(quadrant, Cone.from_span([[1, 0]]), e.counterexample)
    for method in ("auto", "lp", "conversion"):
        assert Cone.from_face([[1, 0], [-1, 0], [0, 1], [0, -1]]).is_nonzero(method).nonzero is False
    with pytest.raises(InputError, match="method"):
        quadrant.is_nonzero("simplex")
    with pytest.raises(InputError, match="vector: expected 2 numbers, got 3"):
        quadrant.contains([1, 2, 3])


def test_random_cones_against_brute_force():
    rng = random.Random(2014)
    checked = 0
    for trial in range(60):
        n = rng.choice([3, 4])
        m = rng.randint(n, n + 5)
        faces = [[rng.randint(-3, 3) for _ in range(n)] for _ in range(m)]
        c = Cone.from_face(faces)
        if c.lines or c.equalities or not c.rays:
            continue  # the brute force handles pointed full cones
        assert set(map(tuple, c.rays)) == brute_force_extreme_rays(faces, n)
        # every facet is tight on rays spanning a hyperplane, and holds every ray
        for a in c.faces:
            assert all(dot(a, r) <= 0 for r in c.rays)
            assert rank([r for r in c.rays if dot(a, r) == 0]) == n - 1
        # and the face form's rays agree with the polar's: c* = span{faces}
        assert c.polar().rays == c.faces
        checked += 1
    assert checked >= 15


def test_round_trips():
    rng = random.Random(7)
    for _ in range(20):
        n = rng.randint(2, 5)
        rows = [[rng.randint(-4, 4) for _ in range(n)] for _ in range(rng.randint(1, 8))]
        c = Cone.from_face(rows)
        again = Cone.from_span(c.rays, c.lines, dim=n)
        assert again.faces == c.faces and again.equalities == c.equalities
        back = Cone.from_face(again.faces, again.equalities, dim=n)
        assert back.rays == c.rays and back.lines == c.lines
        assert Cone.from_dict({"rays": c.rays, "lines": c.lines, "faces": c.faces, "equalities": c.equalities}) == c
        assert pickle.loads(pickle.dumps(c)) == c
        for form in ("face", "span"):
            text = polycone.write_cdd(c, form=form)
            assert polycone.parse_cdd(text).to_cone() == c


def test_from_dict_keys():
    assert Cone.from_dict({"faces": [[1, 0]]}) == Cone.from_face([[1, 0]])
    assert Cone.from_dict({"rays": [], "lines": [], "faces": [], "equalities": [[1, 0], [0, 1]]}) == Cone.zero(2)
    with pytest.raises(InputError, match='unknown key "ray"'):
        Cone.from_dict({"ray": [[1, 0]]})


def test_write_cdd_files(tmp_path):
    c = Cone.from_face([[0, 1, 1], [-1, 1, -2], [0, -1, 0], [0, -1, -2]])
    # the minimal face form: the facet a = [-1, 0, 0] as the row 0 -a, the equalities dy = dtheta = 0
    assert polycone.write_cdd(c) == (
        "H-representation\nlinearity 2 2 3\nbegin\n 3 4 integer\n 0 1 0 0\n 0 0 -1 0\n 0 0 0 -1\nend\n")
    out = tmp_path / "a1.ext"
    assert polycone.write_cdd(c, out, form="span") is None
    assert out.read_text() == "V-representation\nbegin\n 1 4 integer\n 0 1 0 0\nend\n"
    with pytest.raises(OSError):
        polycone.write_cdd(c, tmp_path / "missing" / "x.ine")
    with pytest.raises(InputError, match="form"):
        polycone.write_cdd(c, form="H")


def test_read_cdd_and_polyhedra():
    data = SOURCE_DIR / "examples" / "data"
    with pytest.raises(InputError, match="expected a cone"):
        polycone.read_cdd(data / "cube3.ine")
    cube = polycone.read_cdd(data / "cube3.ine", homogenize=True)
    assert len(cube.rays) == 8 and all(r[0] == 1 for r in cube.rays)
    with pytest.raises(polycone.ParseError) as e:
        polycone.parse_cdd("H-representation\nbegin\n 1 3 integer\n 0 1\nend\n", "bad.ine")
    assert e.value.file == "bad.ine" and e.value.line > 0 and isinstance(e.value, InputError)
    with pytest.raises(FileNotFoundError, match="No such file or directory") as missing:
        polycone.read_cdd(data / "no_such_file.ine")
    assert missing.value.errno == 2 and missing.value.filename == str(data / "no_such_file.ine")


def test_max_rays_limit():
    # the 8-cube's cone has 256 rays: a limit of 100 rays stops the conversion
    n = 8
    faces = []
    for i in range(n):
        for s in (1, -1):
            a = [-1] + [0] * n
            a[1 + i] = s
            faces.append(a)
    c = Cone.from_face(faces, max_rays=100)
    with pytest.raises(polycone.LimitError, match="100"):
        c.rays
    assert len(Cone.from_face(faces).rays) == 256


def test_time_limit():
    # the 16-cross-polytope's cone: 65536 facets, about 0.5 s here, cut by a 0.01 s deadline
    n = 16
    gens = []
    for i in range(n):
        for s in (1, -1):
            g = [1] + [0] * n
            g[1 + i] = s
            gens.append(g)
    with polycone.time_limit(0.01):
        assert polycone.time_limit_seconds() == 0.01
        with pytest.raises(polycone.LimitError, match="time limit"):
            Cone.from_span(gens).faces
    assert polycone.time_limit_seconds() == 0
    with pytest.raises(InputError):
        polycone.set_time_limit(-1)


def test_union():
    a1 = Cone.from_face([D11, D21, D3, D4])
    a2 = Cone.from_face([D11, D22, D3, D4])
    u = ConeUnion([a1, a2])
    assert len(u) == 2 and u.dim == 3
    assert u.polar() == Cone.from_face([[1, 0, 0]])
    assert u.convex_hull() == Cone.from_span([[1, 0, 0]])
    assert u.essential_pieces() == [0] and len(u.simplified()) == 1
    zero, k, cert = u.is_zero()
    assert not zero and k == 0 and cert.element == [1, 0, 0]
    assert [2, 0, 0] in u and u.find_piece_containing([0, 1, 0]) is None
    two = ConeUnion([Cone.from_span([[1, 0]]), Cone.from_span([[0, 1]])])
    assert two.find_piece_containing([0, 5]) == 1 and [1, 1] not in two
    assert two.convex_hull() == Cone.from_span([[1, 0], [0, 1]])
    assert two.intersected(Cone.from_face([[0, 1]])).essential_pieces() == [0]
    z = ConeUnion([Cone.zero(2)])
    assert z.is_zero()[0] and z.polar() == Cone.whole_space(2)
    with pytest.raises(InputError, match="give dim="):
        ConeUnion([])
    assert ConeUnion([], dim=2).polar() == Cone.whole_space(2)
    with pytest.raises(InputError, match="R\\^3"):
        ConeUnion([Cone.zero(2), Cone.zero(3)])


def test_repr_and_svg():
    c = Cone.from_face([[1, 0], [0, 1]])
    assert repr(c) == "<polycone.Cone in R^2: face form, 2 inequalities, 0 equalities>"
    svg = c.svg("Q")
    assert svg.startswith("<svg") or svg.startswith("<?xml")
    assert 'data-cone="polar"' in svg
    with pytest.raises(InputError):
        Cone.zero(4).svg()


def test_no_constructor():
    with pytest.raises(TypeError):
        Cone()
