"""tolerance= on every float entry point besides the polytope functions (those are in
test_polytope.py): Cone.from_face / from_span / from_dict / contains, the cone unions,
is_form_closed and form_closed_batch, contact_vector, resists, convert, Scene.from_dict and
Scene.from_arrays. The default is None there (floats exact, as before, docs/PYTHON.md);
with a tolerance each vector's floats within tolerance * (its largest magnitude) of one
another are one value, the shortest decimal of the group's middle member. Exact inputs
(ints, Fractions, Decimals, strings) give the same results with or without it."""
import json
import random
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import polycone
from polycone import Cone, InputError, Scene

TOL = polycone.DEFAULT_TOLERANCE


def test_default_is_exact_and_a_tolerance_reads_decimals():
    # 0.1 is 3602879701896397 / 2^55 as a binary float, 1/10 as the user means it
    assert Cone.from_span([[0.1, 1]]).rays == [[3602879701896397, 2**55]]
    assert Cone.from_span([[0.1, 1]], tolerance=TOL).rays == [[1, 10]]
    assert Cone.from_span([[0.1, 1]], tolerance=0).rays == [[3602879701896397, 2**55]]
    assert Cone.from_face([[0.1, -0.2]], tolerance=TOL).faces == [[1, -2]]
    assert Cone.from_dict({"rays": [[2.5, 0.5]]}, tolerance=TOL).rays == [[5, 1]]


def test_nearby_floats_of_a_vector_are_one_value():
    # 0.1 + 0.2 = 0.30000000000000004 and 0.3 differ by rounding noise: one value, 3/10
    x = 0.1 + 0.2
    assert x != 0.3
    assert Cone.from_span([[x, 0.3, 1]], tolerance=TOL).rays == [[3, 3, 10]]
    # read exactly they are two numbers
    r = Cone.from_span([[x, 0.3, 1]]).rays[0]
    assert r[0] != r[1]
    # values further apart than tolerance * max stay apart: 0.3 and 0.3 + 1e-6 at 1e-9
    assert Cone.from_span([[0.3, 0.300001, 1]], tolerance=TOL).rays == [[300000, 300001, 1000000]]
    # ... and merge at a tolerance of 1e-5 (the value of the group's middle member in sorted
    # order: of two, the smaller; of three, the middle one)
    assert Cone.from_span([[0.3, 0.300001, 1]], tolerance=1e-5).rays == [[3, 3, 10]]
    assert Cone.from_span([[0.300002, 0.3, 0.300001, 1]], tolerance=1e-5).rays == [[300001] * 3 + [1000000]]
    # chained: 0.3, 0.3 + 8e-6, 0.3 + 16e-6 are one group at 1e-5 although the ends differ by more
    assert Cone.from_span([[0.3, 0.300008, 0.300016, 1]], tolerance=1e-5).rays == [[37501] * 3 + [125000]]


def test_numpy_arrays_of_floats():
    a64 = np.array([[0.1, 1.0], [0.25, 0.5]])
    assert Cone.from_span(a64, tolerance=TOL) == Cone.from_span([[1, 10], [1, 2]])
    # a float32 is read as its own shortest decimal (0.1f is 13421773 / 2^27 exactly)
    a32 = np.array([[0.1, 1.0]], dtype=np.float32)
    assert Cone.from_span(a32).rays == [[13421773, 2**27]]
    assert Cone.from_span(a32, tolerance=TOL).rays == [[1, 10]]
    assert Cone.from_span([[np.float32(0.1), 1]], tolerance=TOL).rays == [[1, 10]]
    # a 1-D vector (contains): the coefficient of 0.1 e1 on the ray e1 is 1/10
    c = Cone.from_span([[1, 0]])
    r = c.contains(np.array([0.1, 0.0]), tolerance=TOL)
    assert r.contains and r.ray_coefficients == [Fraction(1, 10)]
    assert c.contains([0.1, 0.0]).ray_coefficients == [Fraction(0.1)]


def random_exact_rows(rng, m, n):
    kinds = [
        lambda: rng.randint(-9, 9),
        lambda: Fraction(rng.randint(-9, 9), rng.randint(1, 9)),
        lambda: str(Fraction(rng.randint(-9, 9), rng.randint(1, 9))),
        lambda: Decimal(rng.randint(-99, 99)) / 10,
        lambda: np.int32(rng.randint(-9, 9)),
    ]
    return [[rng.choice(kinds)() for _ in range(n)] for _ in range(m)]


def test_exact_inputs_are_unchanged_by_any_tolerance():
    rng = random.Random(30)
    for _ in range(60):
        n = rng.randint(2, 4)
        rows = random_exact_rows(rng, rng.randint(1, 6), n)
        base_f, base_s = Cone.from_face(rows), Cone.from_span(rows)
        for tol in (None, 0, 1e-12, TOL, 1e-3, 0.01):
            f = Cone.from_face(rows, tolerance=tol)
            s = Cone.from_span(rows, tolerance=tol)
            assert (f.faces, f.equalities, f.rays, f.lines) == (base_f.faces, base_f.equalities, base_f.rays, base_f.lines)
            assert (s.rays, s.lines) == (base_s.rays, base_s.lines)
            assert polycone.is_form_closed(rows, n, tolerance=tol) == polycone.is_form_closed(rows, n)
    # an integer numpy array too
    a = np.array([[1, 2, 3], [-4, 5, 6]], dtype=np.int64)
    assert Cone.from_span(a, tolerance=0.01).rays == Cone.from_span(a).rays


def test_rationalize_decides_when_given():
    # the closest fraction with denominator <= 2 to 0.1 is 0, whatever the tolerance
    assert Cone.from_span([[0.1, 1]], rationalize=2, tolerance=TOL).rays == [[0, 1]]
    assert Cone.from_span([[1 / 3, 1]], rationalize=10, tolerance=TOL).rays == [[1, 3]]


@pytest.mark.parametrize("bad", [True, -1e-9, 0.5, "1e-9", [1e-9], float("nan")])
def test_tolerance_argument_checked(bad):
    with pytest.raises(InputError, match="tolerance"):
        Cone.from_span([[1.5, 1]], tolerance=bad)
    with pytest.raises(InputError, match="tolerance"):
        Scene.from_dict({"polycone": 1, "space": "planar", "contacts": []}, tolerance=bad)


def test_bad_floats_are_still_named_by_position():
    with pytest.raises(InputError, match=r"rows\[1\]\[0\]: nan is not a finite number"):
        Cone.from_face([[1.0, 0.0], [float("nan"), 1.0]], tolerance=TOL)


def test_unions_form_closure_batches_and_contact_vectors():
    u = polycone.ConeUnion([Cone.from_span([[1, 0]]), Cone.from_span([[0, 1]])])
    assert u.find_piece_containing([0.0, 0.3], tolerance=TOL) == 1
    assert u.contains([0.1, 0.0], tolerance=TOL) and not u.contains([-0.1, 0.0], tolerance=TOL)
    # the four planar contact vectors of a square's sides, in floats with rounding noise
    rows = [[1.0, 0.0, 0.1 + 0.2], [-1.0, 0.0, 0.3], [0.0, 1.0, 0.1], [0.0, -1.0, -0.1]]
    exact = [[10, 0, 3], [-10, 0, 3], [0, 10, 1], [0, -10, -1]]
    assert polycone.is_form_closed(rows, 3, tolerance=TOL) == polycone.is_form_closed(exact, 3)
    assert polycone.form_closed_batch([rows, exact], 3, tolerance=TOL) == [
        polycone.is_form_closed(exact, 3)] * 2
    # d = [n; x cross n] for x = (0.1, 0.2), n = (0, 1): [0, 1, 1/10], primitive [0, 10, 1]
    assert polycone.contact_vector("planar", [0.1, 0.2], [0.0, 1.0], tolerance=TOL) == [0, 10, 1]


SCENE_TEXT = """{"polycone": 1, "space": "planar", "name": "floats",
 "contacts": [
  {"point": [0.1, 0.0], "normal": [0.0, 1.0]},
  {"point": [0.30000000000000004, 0.3], "normal": [-0.6, -0.8], "friction": 0.2},
  {"point": [-0.7, 0.25], "normals": [[1.0, 0.0], [0.5, 0.5]], "combine": "any"}
 ]}"""


def test_scene_dict_with_tolerance_reads_as_the_file_does():
    # a JSON file's "0.1" is 1/10 (the scene reader is exact on decimals); a dict from
    # json.loads holds the float 0.1, its binary value unless tolerance= is given. The one
    # value that the file and the dict do not share: 0.30000000000000004 (the file reads its
    # 17 digits exactly; the tolerance makes it 3/10 beside the point's 0.3).
    from_file = Scene.from_json(SCENE_TEXT.replace("0.30000000000000004", "0.3")).to_dict()
    d = json.loads(SCENE_TEXT)
    got = Scene.from_dict(d, tolerance=TOL).to_dict()
    assert got == from_file
    assert got["contacts"][0]["point"] == [Fraction(1, 10), 0]
    assert got["contacts"][1]["friction"] == Fraction(1, 5)
    # without it, floats stay binary
    exact = Scene.from_dict(d).to_dict()
    assert exact["contacts"][0]["point"][0] == Fraction(0.1)
    # and a scene with exact numbers only is the same with or without a tolerance
    e = json.loads(SCENE_TEXT, parse_float=Fraction)
    assert Scene.from_dict(e, tolerance=0.01).to_dict() == Scene.from_dict(e).to_dict()


def test_scene_from_arrays_and_resists_with_tolerance():
    # (a lone 0.1 + 0.2 would be its own shortest decimal, 0.30000000000000004)
    pts = np.array([[0.1, 0.0], [0.0, 0.3]])
    nrm = np.array([[0.0, 1.0], [1.0, 0.0]])
    s = Scene.from_arrays(pts, nrm, tolerance=TOL)
    assert [c["point"] for c in s.to_dict()["contacts"]] == [[Fraction(1, 10), 0], [0, Fraction(3, 10)]]
    e = Scene.from_arrays([[Fraction(1, 10), 0], [0, Fraction(3, 10)]], [[0, 1], [1, 0]])
    assert s.to_dict() == e.to_dict()
    # the wrench's floats read the same way: a pure force (0, -0.3) pushes into the
    # contact normal (0, 1) at (0.1, 0): resisted iff the exact answer says so
    w = polycone.resists(e, [0.0, -0.1 - 0.2, 0.0], tolerance=TOL)
    assert w.resists == polycone.resists(e, [0, Fraction(-3, 10), 0]).resists


def test_convert_with_tolerance():
    m = polycone.CddMatrix("H", [[1.0, -1.0, 0.0], [1.0, 0.0, -1.0], [0.0, 1.0, 0.0], [0.1 + 0.2, 0.0, 0.3]], [], "real")
    # the square [0, 1]^2 cut by 3/10 + 3/10 y >= 0 (y >= -1, redundant): four vertices
    out = polycone.convert(m, tolerance=TOL)
    assert sorted(map(tuple, out.rows)) == sorted(map(tuple, polycone.convert(
        polycone.CddMatrix("H", [[1, -1, 0], [1, 0, -1], [0, 1, 0], [3, 0, 3]], [], "rational")).rows))
    # to_cone: the cone of the rows [0.1, 1] as [1, 10]
    v = polycone.CddMatrix("V", [[0.0, 0.1, 1.0]], [], "real")
    assert v.to_cone(tolerance=TOL).rays == [[1, 10]]  # a homogeneous V matrix: the rays u of its rows [0, u]
    assert v.to_cone().rays == [[3602879701896397, 2**55]]


def test_report_functions_read_a_dicts_floats_with_tolerance():
    from conftest import SOURCE_DIR
    path = SOURCE_DIR / "examples" / "scenes" / "sphere_3_fingers.json"
    d = json.loads(path.read_text())  # its decimals (0.71, 0.16, ...) become floats
    assert isinstance(d["friction"], float)
    # with a tolerance the dict is the file: the same reports as from the path
    assert polycone.analyze(d, tolerance=TOL) == polycone.analyze(path)
    assert polycone.epsilon_quality(d, tolerance=TOL) == polycone.epsilon_quality(path)
    assert polycone.modes(d, tolerance=TOL) == polycone.modes(path)
    w = [0, 0, -1, 0, 0, 0]
    assert polycone.resists(d, w, tolerance=TOL) == polycone.resists(path, w)
    # without one, the floats' binary values: another scene (its contact vectors differ)
    assert polycone.analyze(d).displacement_set != polycone.analyze(path).displacement_set


def test_synthesis_and_assembly_dicts_with_tolerance():
    # a hexagon scaled by 1/10 in floats (0.2, 0.1, ...): the candidates' points as the
    # decimal scene gives them
    hexagon = [[0.2, 0.0], [0.1, 0.2], [-0.1, 0.2], [-0.2, 0.0], [-0.1, -0.2], [0.1, -0.2]]
    d = {"polycone": 1, "space": "planar", "object": {"polygon": hexagon}, "candidates": {"spacing": 0.1}}
    text = json.dumps(d)
    exact = polycone.synth_grasp(json.loads(text, parse_float=Fraction), 4)
    assert polycone.synth_grasp(d, 4, tolerance=TOL) == exact
    assert exact.grasps and all(isinstance(x, (int, Fraction)) for g in exact.grasps for p in g.points for x in p)
    # an assembly: two unit squares side by side, in floats
    a = {"polycone": 1, "space": "planar",
         "parts": [{"name": "left", "fixed": True, "polygon": [[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.0, 0.1]]},
                   {"name": "right", "polygon": [[0.1, 0.0], [0.2, 0.0], [0.2, 0.1], [0.1, 0.1]]}]}
    e = json.loads(json.dumps(a), parse_float=Fraction)
    assert polycone.assembly(a, tolerance=TOL) == polycone.assembly(e)
    # a dict of exact numbers only: the same with or without a tolerance
    assert polycone.assembly(e, tolerance=0.01) == polycone.assembly(e)
