"""Typed reports (issue 30 item 4): analyze, modes, epsilon_quality, resists, synth_grasp,
synth_fixture and assembly return dicts of the CLI's report whose declared keys are also
typed attributes; numbers exact and of one kind (int, or Fraction when not an integer; never
"p/q" strings); cones as ConeForms; pickle round trips equal and keep the types; numpy in,
numpy out for form_closed_batch. The answers are checked against the paper (Fig. 5) and by
algebra done here in Fractions (a balance sums to the wrench, a mode's twist keeps its
contacts), not against values the program printed."""
import json
import math
import pickle
from fractions import Fraction

import numpy as np
import pytest

import polycone
from polycone import (
    Analysis,
    AssemblyPlan,
    Balance,
    ConeForms,
    ContactForce,
    Fixture,
    FixtureSynthesis,
    Grasp,
    GraspSynthesis,
    Mode,
    Modes,
    Quality,
    Report,
    Resistance,
    Step,
)

from conftest import SOURCE_DIR, dot

EXAMPLES = SOURCE_DIR / "examples"
FIG5 = EXAMPLES / "scenes" / "fig5.json"


def walk(x):
    yield x
    if isinstance(x, dict):
        for v in x.values():
            yield from walk(v)
    elif isinstance(x, list):
        for v in x:
            yield from walk(v)


def check_exact_numbers(report, names=()):
    """No number written as text (but the `names`); a Fraction is never an integer (then it
    is an int)."""
    for v in walk(report):
        if isinstance(v, str) and v not in names:
            assert not (v.lstrip("-").replace("/", "").isdigit() and any(c.isdigit() for c in v)), v
        if isinstance(v, Fraction):
            assert v.denominator != 1, v


def check_round_trip(report):
    again = pickle.loads(pickle.dumps(report))
    assert again == report and type(again) is type(report)
    for a, b in zip(walk(report), walk(again)):
        assert type(a) is type(b)
        if isinstance(a, polycone.Rows):
            assert a.dim == b.dim


def check_typed(report, cls, names=()):
    assert type(report) is cls and isinstance(report, dict) and isinstance(report, Report)
    for key in report:
        attribute = "from_" if key == "from" else key
        assert getattr(report, attribute) is report[key]
    for key in cls.declared_keys():  # a declared key the report lacks reads None
        if key not in report:
            assert getattr(report, "from_" if key == "from" else key) is None
    with pytest.raises(AttributeError, match="no key"):
        report.no_such_key
    check_exact_numbers(report, names)
    check_round_trip(report)


def fractions(v):
    return [Fraction(x) for x in v]


def test_analysis_is_typed_and_gives_the_papers_fig5():
    a = polycone.analyze(FIG5)
    check_typed(a, Analysis)
    # eq. (33)-(35): A = A1 u A2, both span{[1, 0, 0]} (the report keeps one of equal pieces);
    # F = face{[1, 0, 0]} = {fx <= 0}
    assert a.form_closure is False and a.accessible is True
    assert a.displacement_set and all(type(p) is ConeForms for p in a.displacement_set)
    assert all(p.rays == [[1, 0, 0]] and p.lines == [] for p in a.displacement_set)
    assert type(a.force_set) is ConeForms and a.force_set.faces == [[1, 0, 0]] and a.force_set.dim == 3
    assert a.force_set.cone() == polycone.Cone.from_face([[1, 0, 0]])
    assert a.force_set.faces.as_array().tolist() == [[1.0, 0.0, 0.0]]
    # still the CLI's JSON: a dict equal to it, json.dumps as before
    assert json.loads(json.dumps(a)) == a
    assert a.to_dict() == a and type(a.to_dict()) is dict and type(a.to_dict()["force_set"]) is dict


def test_modes_are_typed_and_each_twist_keeps_its_mode():
    scene = polycone.Scene.from_file(EXAMPLES / "modes" / "box_on_table.json")
    m = polycone.modes(scene)
    check_typed(m, Modes)
    assert m.modes and all(type(x) is Mode for x in m.modes)
    rows = scene.contact_vectors()
    for mode in m.modes:
        for i in mode.contacting:
            assert all(dot(d, mode.twist) == 0 for d in rows[i])
        for i in mode.separating:
            assert any(dot(d, mode.twist) < 0 for d in rows[i])


def test_quality_is_typed_and_epsilon_is_the_root_of_the_exact_square():
    q = polycone.epsilon_quality(EXAMPLES / "quality" / "square_two_fingers.json")
    check_typed(q, Quality)
    assert isinstance(q.epsilon_squared, (int, Fraction)) and isinstance(q.epsilon, float)
    assert math.isclose(q.epsilon, math.sqrt(q.epsilon_squared), rel_tol=1e-12)


def test_resistance_is_typed_and_its_balance_sums_to_the_wrench():
    wrench = [-1, 0, Fraction(1, 3)]
    r = polycone.resists(FIG5, wrench)
    check_typed(r, Resistance)
    assert r.resists is True and r.balances
    for b in r.balances:
        assert type(b) is Balance and all(type(f) is ContactForce for f in b.forces)
        total = [sum(f.multiplier * Fraction(f.wrench[k]) for f in b.forces) for k in range(3)]
        assert total == fractions(wrench) and all(f.multiplier >= 0 for f in b.forces)
    no = polycone.resists(FIG5, [1, 0, 0])  # fx > 0: the part slides off along +x (Fig. 5)
    check_typed(no, Resistance)
    assert no.resists is False and no.balances is None and dot([1, 0, 0], no.twist) > 0


def test_grasp_synthesis_is_typed_with_fractions_not_strings():
    hexagon = EXAMPLES / "synthesis" / "hexagon.json"
    g = polycone.synth_grasp(hexagon, 4, best=3)
    check_typed(g, GraspSynthesis)
    assert len(g.grasps) == 3 and all(type(x) is Grasp for x in g.grasps)
    polygon = json.loads(hexagon.read_text())["object"]["polygon"]
    for grasp in g.grasps:
        assert math.isclose(grasp.quality, math.sqrt(grasp.quality_squared), rel_tol=1e-9)
        for p in grasp.points:  # every point lies on an edge of the hexagon, exactly
            assert any(on_segment(p, polygon[i], polygon[(i + 1) % len(polygon)]) for i in range(len(polygon)))
    assert any(isinstance(x, Fraction) for grasp in g.grasps for p in grasp.points for x in p)


def on_segment(p, a, b):
    p, a, b = fractions(p), fractions(a), fractions(b)
    cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    return cross == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1])


def test_fixture_synthesis_is_typed():
    f = polycone.synth_fixture(EXAMPLES / "synthesis" / "fixture_l_plate.json", 1, locator_radius=Fraction(1, 4))
    check_typed(f, FixtureSynthesis)
    assert f.lattice == 1 and type(f.lattice) is int and f.locator_radius == Fraction(1, 4)
    assert f.fixtures and all(type(x) is Fixture for x in f.fixtures)
    for fx in f.fixtures:
        assert 0 <= fx.clamp_parameter <= 1 and len(fx.locators) == 3


def test_assembly_plan_is_typed_and_names_stay_names():
    stack = json.loads((EXAMPLES / "assembly" / "stack.json").read_text())
    for part, name in zip(stack["parts"], ["bin", "12", "1/2", "top"]):
        part["name"] = name  # names that look like numbers stay strings
    plan = polycone.assembly(stack)
    check_typed(plan, AssemblyPlan, names={"12", "1/2"})
    assert plan.disassemblable is True and all(type(s) is Step for s in plan.sequence)
    # the blocks leave the bin from the top down, each straight up
    assert [s.remove for s in plan.sequence] == [["top"], ["1/2"], ["12"]]
    assert plan.sequence[0].from_ == plan.sequence[0]["from"] == ["bin", "12", "1/2"]
    assert all(s.direction == [0, 1] for s in plan.sequence)


def test_form_closed_batch_numpy_in_numpy_out():
    square = [[1, 0, 0], [0, 1, 0], [-1, 0, 1], [0, -1, -1]]
    closed = [[1, 0, 1], [1, 0, -1], [-1, 0, 0], [0, 1, 0], [0, -1, 0]]
    stack = np.array([square[:3], closed[:3]])
    out = polycone.form_closed_batch(stack)
    assert isinstance(out, np.ndarray) and out.dtype == bool and out.shape == (2,)
    assert out.tolist() == [False, False]  # 3 vectors never positively span R^3
    as_list = polycone.form_closed_batch([square, closed])
    assert type(as_list) is list and as_list == [polycone.is_form_closed(square), polycone.is_form_closed(closed)]
    assert as_list == [True, True]  # they sum to 0 with rank 3; +-y, -x and x +- z


def test_grasp_regions_from_python():
    # synth_grasp(regions=True) as `synth grasp --regions`: one region per finger, each a
    # segment of the hexagon's boundary (planar: 2 vertices) holding the grasp's point
    g = polycone.synth_grasp(EXAMPLES / "synthesis" / "hexagon.json", 4, regions=True)
    assert g.grasps
    for grasp in g.grasps:
        regions = grasp["regions"]
        assert len(regions) == 4 and [r["candidate"] for r in regions] == grasp.candidates
        for r, p in zip(regions, grasp.points):
            a, b = r["vertices"] if len(r["vertices"]) == 2 else (r["vertices"][0], r["vertices"][0])
            # p on the segment ab: collinear, and between a and b
            cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
            dot = (p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])
            assert cross == 0 and 0 <= dot <= (b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2
    assert g.grasps[0].regions is grasp_regions_of(g) and g.region_steps == 8
    assert "regions" not in polycone.synth_grasp(EXAMPLES / "synthesis" / "hexagon.json", 4).grasps[0]
    with pytest.raises(polycone.LimitError, match="max_region_grasps="):
        polycone.synth_grasp(EXAMPLES / "synthesis" / "hexagon.json", 4, best=3, regions=True, max_region_grasps=2)


def grasp_regions_of(report):
    return report["grasps"][0]["regions"]
