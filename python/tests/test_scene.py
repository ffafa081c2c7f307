"""polycone.Scene from dicts, JSON, files and numpy arrays; the analyses' inputs; faults named
by their JSON path or position."""
import json
import pickle
from fractions import Fraction

import numpy as np
import pytest

import polycone
from polycone import InputError, Scene

from conftest import SCENES, SOURCE_DIR

FIG5 = {
    "polycone": 1,
    "name": "Hirai & Asada, Fig. 5",
    "space": "planar",
    "contacts": [
        {"name": "P1", "point": [1, 1], "normal": [0, 1]},
        {"name": "P2", "point": [-2, 0], "normals": [[-1, 1], [-1, -1]], "combine": "any"},
        {"name": "P3", "point": [0, -1], "normal": [0, -1]},
        {"name": "P4", "point": [2, -1], "normal": [0, -1]},
    ],
}


def test_fig5_analysis():
    r = polycone.analyze(FIG5)
    assert r["dof"] == 3 and r["form_closure"] is False and r["accessible"] is True
    # eq. (33): A = A1 u A2, both span{[1, 0, 0]}; the simplified union keeps one piece
    for piece in r["displacement_set"]:
        assert piece["rays"] == [[1, 0, 0]] and piece["lines"] == []
    assert r["pieces"]["total"] == 2
    # eq. (34): F = face{[1, 0, 0]} = {fx <= 0}
    assert r["force_set"]["faces"] == [[1, 0, 0]] and r["force_set"]["equalities"] == []
    assert polycone.Cone.from_dict(r["force_set"]) == polycone.Cone.from_face([[1, 0, 0]])
    assert r["form_closure_certificate"]["escape"] == [1, 0, 0]
    assert r["force_closure"] is False


def test_scene_sources_agree():
    from_dict = Scene.from_dict(FIG5)
    from_file = Scene.from_file(SOURCE_DIR / "examples" / "scenes" / "fig5.json")
    from_text = Scene.from_json(json.dumps(FIG5))
    assert from_dict.to_dict()["contacts"] == from_file.to_dict()["contacts"]
    assert from_text == from_dict
    for s in (from_dict, from_file, str(SOURCE_DIR / "examples" / "scenes" / "fig5.json"), FIG5):
        assert polycone.analyze(s)["force_set"]["faces"] == [[1, 0, 0]]
    assert len(from_dict) == 4 and from_dict.dof == 3 and from_dict.space == "planar"
    assert repr(from_dict) == "<polycone.Scene 'Hirai & Asada, Fig. 5' planar, 4 contacts>"


def test_round_trips():
    for path in SCENES:
        s = Scene.from_file(path)
        again = Scene.from_dict(s.to_dict())
        assert again == s
        assert Scene.from_json(s.to_json()) == s
        assert pickle.loads(pickle.dumps(s)) == s
        assert polycone.analyze(again) == polycone.analyze(s)


def test_numbers_in_dicts_are_exact():
    base = {"polycone": 1, "space": "planar", "contacts": [{"point": [0, 0], "normal": [1, 0], "friction": None}]}
    # a float is its exact binary value; a decimal string or a Fraction is exact as written
    for mu, want in [(0.5, Fraction(1, 2)), (0.1, Fraction(0.1)), ("0.1", Fraction(1, 10)),
                     (Fraction(1, 3), Fraction(1, 3)), (np.float32(0.25), Fraction(1, 4))]:
        d = json.loads(json.dumps(base))
        d["contacts"][0]["friction"] = mu
        assert Scene.from_dict(d).contacts[0]["friction"] == want
    d["contacts"][0]["friction"] = 0.1
    assert Scene.from_dict(d, rationalize="decimal").contacts[0]["friction"] == Fraction(1, 10)
    assert Scene.from_dict(d, rationalize=7).contacts[0]["friction"] == Fraction(1, 7)
    # json.load with parse_float=Fraction keeps a file's decimals as the CLI reads them
    path = SOURCE_DIR / "examples" / "scenes" / "square_4_contacts.json"
    with open(path) as f:
        exact = json.load(f, parse_float=Fraction)
    assert Scene.from_dict(exact) == Scene.from_file(path)
    with open(path) as f:
        rounded = json.load(f)  # 0.5 is exact in binary too, so this one agrees as well
    assert Scene.from_dict(rounded) == Scene.from_file(path)


def test_from_arrays_with_numpy():
    # the Fig. 5 scene from arrays: P2 has two normals, combined "any"
    points = np.array([[1, 1], [-2, 0], [0, -1], [2, -1]])
    normals = [np.array([0, 1]), np.array([[-1, 1], [-1, -1]]), [0, -1], (0, -1)]
    s = Scene.from_arrays(points, normals, combine=["all", "any", "all", "all"], names=["P1", "P2", "P3", "P4"],
                          name="Hirai & Asada, Fig. 5")
    assert s.to_dict()["contacts"] == Scene.from_dict(FIG5).to_dict()["contacts"]
    assert polycone.analyze(s) == polycone.analyze(FIG5)
    # a spatial grasp from float arrays, friction for all
    pts = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0]])
    nrm = -pts
    g = Scene.from_arrays(pts, nrm, friction=0.5)
    assert g.space == "spatial" and all(c["friction"] == Fraction(1, 2) for c in g.contacts)
    assert g.contact_vectors()[0] == [[-1, 0, 0, 0, 0, 0]]
    # friction per contact, None for frictionless
    h = Scene.from_arrays(pts, nrm, friction=[0.5, None, 1])
    assert [c.get("friction") for c in h.contacts] == [Fraction(1, 2), None, 1]


def test_from_arrays_faults():
    with pytest.raises(InputError, match=r"points\[1\]: expected 2 numbers, got 3"):
        Scene.from_arrays([[0, 0], [1, 1, 1]], [[1, 0], [0, 1]])
    with pytest.raises(InputError, match="normals: expected one normal"):
        Scene.from_arrays([[0, 0], [1, 1]], [[1, 0]])
    with pytest.raises(InputError, match=r"contacts\[1\]\.normal: the normal is zero"):
        Scene.from_arrays([[0, 0], [1, 1]], [[1, 0], [0, 0]])
    with pytest.raises(InputError, match=r"normals\[0\]\[1\]: nan"):
        Scene.from_arrays([[0, 0]], [[1, float("nan")]])
    with pytest.raises(InputError, match=r"combine\[1\]: expected \"all\" or \"any\""):
        Scene.from_arrays([[0, 0], [1, 1]], [[1, 0], [0, 1]], combine=["all", "some"])
    with pytest.raises(InputError, match="friction: expected one value per contact"):
        Scene.from_arrays([[0, 0], [1, 1]], [[1, 0], [0, 1]], friction=[0.5])
    with pytest.raises(InputError, match="friction"):
        Scene.from_arrays([[0, 0]], [[1, 0]], friction=-1)
    with pytest.raises(InputError, match="give space="):
        Scene.from_arrays(np.zeros((0, 2)), [])
    assert len(Scene.from_arrays([], [], space="spatial")) == 0


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda d: d.pop("polycone"), "<dict>: missing key 'polycone'"),
        (lambda d: d.update(polycone="1"), "<dict>: polycone: the format version must be the number 1"),
        (lambda d: d.update(spaec="planar"), "<dict>: spaec: unknown key 'spaec'; did you mean 'space'?"),
        (lambda d: d["contacts"][2].update(normal=[0, 0]), "<dict>: contacts[2].normal: the normal is zero"),
        (lambda d: d["contacts"][0].update(point=[1, 1, 1]), "<dict>: contacts[0].point: expected 2 numbers"),
        (lambda d: d["contacts"][0].update(point=[1, float("nan")]), "contacts[0].point[1]: nan is not a finite number"),
        (lambda d: d["contacts"][0].update(point=[1, object()]), "contacts[0].point[1]: expected a number"),
        (lambda d: d["contacts"][1].update(combine="some"), "<dict>: contacts[1].combine"),
        (lambda d: d.update({1: 2}), "a key must be a string"),
    ],
)
def test_bad_scene_dicts_name_the_path(change, message):
    d = json.loads(json.dumps(FIG5))
    change(d)
    with pytest.raises(InputError) as e:
        polycone.analyze(d)
    assert message in str(e.value)


def test_bad_scene_files_and_arguments(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"polycone": 1, "space": "planar", "contacts": [}')
    with pytest.raises(InputError, match="bad.json: invalid JSON: line 1"):
        polycone.analyze(bad)
    with pytest.raises(FileNotFoundError, match="No such file or directory") as missing:
        polycone.form_closure(str(tmp_path / "missing.json"))
    assert missing.value.filename == str(tmp_path / "missing.json") and isinstance(missing.value, polycone.ParseError)
    with pytest.raises(TypeError):
        polycone.analyze(42)
    with pytest.raises(InputError, match="max_pieces"):
        polycone.analyze(FIG5, max_pieces=0)
    with pytest.raises(InputError, match="friction_model"):
        polycone.analyze(FIG5, friction_model="cone")


def test_max_pieces_limit():
    # 12 convex-vertex contacts: 4096 choices, a limit of 10 tree nodes stops the walk
    contacts = [{"point": [k, 0], "normals": [[0, -1], [1, -1]], "combine": "any"} for k in range(12)]
    d = {"polycone": 1, "space": "planar", "contacts": contacts}
    with pytest.raises(polycone.LimitError, match=r"max_pieces="):
        polycone.analyze(d, max_pieces=10)


def test_other_analyses():
    a = polycone.admissible_displacements(FIG5)
    assert a.dof == 3 and a.pieces_total == 2 and len(a.pieces) == 1
    assert a.pieces[0].cone.rays == [[1, 0, 0]] and a.pieces[0].choice in ([0], [1])
    every = polycone.admissible_displacements(FIG5, simplify=False)
    assert len(every.pieces) == 2 and every.as_union().polar() == polycone.admissible_forces(FIG5)
    assert polycone.admissible_forces(FIG5).faces == [[1, 0, 0]]
    # with mu = 0 the contact wrench cone is the force set F
    assert polycone.cwc(FIG5) == polycone.admissible_forces(FIG5)
    svg = polycone.scene_svg(FIG5)
    assert "<svg" in svg and 'class="contact"' in svg
    # a spatial scene's picture is an orthographic view (issue 31), no longer refused
    cube = polycone.scene_svg(SOURCE_DIR / "examples" / "scenes" / "cube_7_contacts.json")
    assert "<svg" in cube and 'data-projection="orthographic"' in cube


def test_is_form_closed_and_batch():
    # the square held by four points (pinwheel) closes; any three of them do not
    s = Scene.from_file(SOURCE_DIR / "examples" / "scenes" / "square_4_contacts.json")
    rows = np.array([r for rs in s.contact_vectors() for r in rs])
    assert polycone.is_form_closed(rows) and polycone.is_form_closed(s)
    subsets = [rows[[i for i in range(4) if i != k]] for k in range(4)] + [rows]
    assert polycone.form_closed_batch(subsets) == [False] * 4 + [True]
    stack = np.stack([rows] * 300)  # (300, 4, 3)
    assert polycone.form_closed_batch(stack, threads=4).tolist() == [True] * 300  # numpy in, numpy out
    assert polycone.form_closed_batch([]) == []
    with pytest.raises(InputError, match=r"sets\[1\]\[0\]: expected 3 numbers"):
        polycone.form_closed_batch([rows, [[1, 0]]])
    with pytest.raises(InputError, match="n: give n only"):
        polycone.is_form_closed(s, 3)
