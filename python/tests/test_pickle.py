"""Every result type round-trips through pickle and compares equal, keeping its type (and
the types of what it holds: ints stay ints, Fractions Fractions, Rows keep their dim).

The list of result types is taken from the module itself (every class polycone exports
from its result, report and polytope modules, and Cone, Scene, ConeUnion): a new result
type without an instance here fails test_every_result_type_is_covered."""
import inspect
import pickle
from fractions import Fraction

import numpy as np
import pytest

import polycone
from conftest import SOURCE_DIR

SCENES = SOURCE_DIR / "examples" / "scenes"
SYNTHESIS = SOURCE_DIR / "examples" / "synthesis"
ASSEMBLY = SOURCE_DIR / "examples" / "assembly"


def instances():
    """(name, object) pairs: at least one of each result type, produced by the module."""
    cone = polycone.Cone.from_face([[-1, 0, 0], [0, -1, 0], [1, 1, -1]])
    other = polycone.Cone.from_span([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    fig5 = SCENES / "fig5.json"
    out = [
        ("Cone", cone),
        ("Cone (span form)", other),
        ("Rows", cone.rays),
        ("NonzeroResult", cone.is_nonzero()),
        ("NonzeroResult (zero)", polycone.Cone.zero(2).is_nonzero()),
        ("ElementResult", other.contains([1, Fraction(1, 2), 3])),
        ("ElementResult (separated)", other.contains([-1, 0, 0])),
        ("SubsetResult", cone.is_subset(other)),
        ("EqualResult", cone.equals(other)),
        ("ConeUnion", polycone.ConeUnion([cone, other])),
        ("Scene", polycone.Scene.from_file(fig5)),
        ("FormClosure", polycone.form_closure(fig5)),
        ("ForceClosure", polycone.force_closure(fig5)),
        ("FormClosure (closed)", polycone.form_closure(SCENES / "square_4_contacts.json")),
        ("ForceClosure (closed)", polycone.force_closure(SCENES / "square_4_contacts.json")),
        ("DisplacementSet", polycone.admissible_displacements(fig5)),
        ("Analysis", polycone.analyze(fig5)),
        ("Modes", polycone.modes(fig5)),
        ("Quality", polycone.epsilon_quality(SOURCE_DIR / "examples" / "quality" / "square_two_fingers.json")),
        ("Resistance", polycone.resists(fig5, [-1, 0, 0])),
        ("Resistance (no)", polycone.resists(fig5, [1, 0, 0])),
        ("GraspSynthesis", polycone.synth_grasp(SYNTHESIS / "hexagon.json", 4)),
        ("FixtureSynthesis", polycone.synth_fixture(SYNTHESIS / "fixture_l_plate.json", 1)),
        ("AssemblyPlan", polycone.assembly(ASSEMBLY / "peg_in_hole.json")),
        ("CddMatrix", polycone.parse_cdd("H-representation\nbegin\n 2 3 rational\n 1 -1 0\n 1/2 0 -1\nend\n")),
        ("Polyhedron", polycone.Polyhedron.from_halfspaces([[1, 0], [0, 1], [-1, -1]], [1, 1, 0])),
        ("Polyhedron (floats)", polycone.Polyhedron.from_vertices([[0.5, 0.0], [0.0, 0.25], [0.0, 0.0]])),
        ("LinprogResult", polycone.linprog([-1, -1], A_ub=[[1, 2], [3, 1]], b_ub=[4, 5], bounds=None)),
        ("LinprogResult (infeasible)", polycone.linprog([1], A_ub=[[1], [-1]], b_ub=[-1, 0], bounds=None)),
    ]
    # the typed parts of the reports, each on its own
    a, m, r, g, f, p = (dict(out)[k] for k in ("Analysis", "Modes", "Resistance", "GraspSynthesis",
                                                 "FixtureSynthesis", "AssemblyPlan"))
    out += [("ConeForms", a.force_set), ("Mode", m.modes[0]), ("Balance", r.balances[0]),
            ("ContactForce", r.balances[0].forces[0]), ("Grasp", g.grasps[0]), ("Fixture", f.fixtures[0]),
            ("Step", p.sequence[0]), ("Motion", p.motions[0]),
            ("Piece", dict(out)["DisplacementSet"].pieces[0])]
    out.append(("ClosureCertificate", dict(out)["FormClosure (closed)"].certificates[0]))
    return out


INSTANCES = instances()


def walk(x):
    yield x
    if isinstance(x, dict):
        for v in x.values():
            yield from walk(v)
    elif isinstance(x, (list, tuple)):
        for v in x:
            yield from walk(v)


def equal(a, b):
    if isinstance(a, np.ndarray):
        return isinstance(b, np.ndarray) and a.dtype == b.dtype and np.array_equal(a, b)
    return a == b


@pytest.mark.parametrize("name, obj", INSTANCES, ids=[n for n, _ in INSTANCES])
def test_round_trip(name, obj):
    for protocol in (2, pickle.DEFAULT_PROTOCOL, pickle.HIGHEST_PROTOCOL):
        back = pickle.loads(pickle.dumps(obj, protocol=protocol))
        assert type(back) is type(obj)
        assert back == obj and obj == back
        assert not (back != obj)
        # what it holds keeps its types too (ints stay ints, Fractions Fractions, Rows their dim)
        for x, y in zip(walk(obj), walk(back)):
            assert type(x) is type(y), (name, x, y)
            if isinstance(x, polycone.Rows):
                assert x.dim == y.dim
        # and the fields of dataclass results, one by one
        if hasattr(type(obj), "__dataclass_fields__"):
            for field in type(obj).__dataclass_fields__:
                assert equal(getattr(back, field), getattr(obj, field)), (name, field)


def test_a_round_trip_is_still_usable():
    cone, union = dict(INSTANCES)["Cone"], dict(INSTANCES)["ConeUnion"]
    back = pickle.loads(pickle.dumps(cone))
    assert back.rays == cone.rays and back.contains([0, 0, 1]).contains == cone.contains([0, 0, 1]).contains
    ub = pickle.loads(pickle.dumps(union))
    assert ub.contains([0, 0, 1]) and ub.dim == 3
    P = pickle.loads(pickle.dumps(dict(INSTANCES)["Polyhedron"]))
    assert P.contains([Fraction(1, 2), 0]) and not P.contains([2, 2])
    s = pickle.loads(pickle.dumps(dict(INSTANCES)["Scene"]))
    assert polycone.analyze(s) == dict(INSTANCES)["Analysis"]


def result_types():
    """The result types polycone exports: its classes defined in the result, report and
    polytope modules, and Cone, Scene, ConeUnion."""
    modules = {"polycone._results", "polycone._reports", "polycone.polytope", "polycone._union", "polycone"}
    skip = {"Report", "HPolyhedron", "VPolytope", "Polytope"}  # a base class; aliases of Polyhedron
    out = set()
    for name in dir(polycone):
        obj = getattr(polycone, name)
        if inspect.isclass(obj) and getattr(obj, "__module__", "") in modules and name not in skip:
            if issubclass(obj, BaseException):
                continue
            out.add(obj)
    return out


def test_every_result_type_is_covered():
    covered = {type(o) for _, o in INSTANCES}
    missing = {t.__name__ for t in result_types()} - {t.__name__ for t in covered}
    assert not missing, f"result types with no pickle round trip here: {sorted(missing)}"
    assert len(covered) >= 30
