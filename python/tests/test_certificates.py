"""Every certificate polycone returns, checked in Python with Fraction arithmetic from its
definition: NONZERO (an element, or Gordan's multipliers), ELEMENT (coefficients that rebuild
the vector, or a separating face), SUBSET and equality, form closure (Gordan on the scene's
own contact rows, or an escape motion every contact allows) and force closure (Gordan on the
contact wrenches, or a wrench no contact force balances)."""
import random
from fractions import Fraction

import pytest

import polycone
from polycone import Cone

from conftest import SCENES, check_element, check_gordan, check_nonzero, check_subset, dot, primitive, rank


def random_cone(rng, n, m, form):
    vecs = [[rng.randint(-3, 3) for _ in range(n)] for _ in range(m)]
    eqs = [[rng.randint(-2, 2) for _ in range(n)] for _ in range(rng.choice([0, 0, 0, 1]))]
    return Cone.from_face(vecs, eqs, dim=n) if form == "face" else Cone.from_span(vecs, eqs, dim=n)


@pytest.mark.parametrize("method", ["auto", "lp", "conversion"])
def test_nonzero_certificates(method):
    rng = random.Random(1 + len(method))
    outcomes = set()
    for _ in range(80):
        n = rng.randint(2, 5)
        c = random_cone(rng, n, rng.randint(1, 3 * n), rng.choice(["face", "span"]))
        r = c.is_nonzero(method)
        check_nonzero(c, r)
        outcomes.add(r.nonzero)
    assert outcomes == {True, False}


@pytest.mark.parametrize("method", ["auto", "lp", "conversion"])
def test_element_certificates(method):
    rng = random.Random(10 + len(method))
    outcomes = set()
    for _ in range(120):
        n = rng.randint(2, 5)
        c = random_cone(rng, n, rng.randint(1, 2 * n), rng.choice(["face", "span"]))
        x = [Fraction(rng.randint(-4, 4), rng.randint(1, 3)) for _ in range(n)]
        r = c.contains(x, method)
        check_element(c, x, r)
        assert bool(r) == (x in c)
        outcomes.add((r.contains, bool(r.rays or r.lines)))
    assert (False, False) in outcomes
    # a face form answers alone (no coefficients); on a span form the LP gives coefficients,
    # while the paper's route converts to a face form
    assert (True, False) in outcomes
    assert ((True, True) in outcomes) == (method != "conversion")


def test_subset_and_equal_certificates():
    rng = random.Random(3)
    outcomes = set()
    for _ in range(80):
        n = rng.randint(2, 4)
        a = random_cone(rng, n, rng.randint(1, 4), rng.choice(["face", "span"]))
        b = random_cone(rng, n, rng.randint(1, 4), rng.choice(["face", "span"]))
        if rng.random() < 0.3:
            b = a + b  # a superset
        s = a.is_subset(b)
        check_subset(a, b, s)
        outcomes.add(s.subset)
        e = a.equals(b)
        if e.equal:
            check_subset(a, b, a.is_subset(b))
            check_subset(b, a, b.is_subset(a))
        else:
            first, second = (a, b) if e.a_not_in_b else (b, a)
            check_subset(first, second, e.counterexample)
            assert not e.counterexample.subset
    assert outcomes == {True, False}


# ---- scenes: the rows of each choice, computed here from the definitions ----


def cross(space, x, f):
    x = [Fraction(v) for v in x]
    f = [Fraction(v) for v in f]
    if space == "planar":
        return [x[0] * f[1] - x[1] * f[0]]
    return [x[1] * f[2] - x[2] * f[1], x[2] * f[0] - x[0] * f[2], x[0] * f[1] - x[1] * f[0]]


def d_row(space, point, normal):
    return primitive([Fraction(v) for v in normal] + cross(space, point, normal))


def choice_rows(scene_dict, choice, wrench_of=None):
    """The rows of the (partial) piece reached by `choice`: every "all" contact's rows, and the
    chosen normal's row of each of the first len(choice) "any" contacts (several normals)."""
    space = scene_dict["space"]
    row = wrench_of or (lambda c, n: [d_row(space, c["point"], n)])
    rows, k = [], 0
    for c in scene_dict["contacts"]:
        normals = c["normals"] if "normals" in c else [c["normal"]]
        if c.get("combine") == "any" and len(normals) > 1:
            if k < len(choice):
                rows += row(c, normals[choice[k]])
            k += 1
        else:
            for n in normals:
                rows += row(c, n)
    return rows


def random_planar_scene(rng, contacts):
    cs = []
    for _ in range(contacts):
        p = [Fraction(rng.randint(-4, 4), rng.choice([1, 2])) for _ in range(2)]
        if rng.random() < 0.3:
            normals = [[rng.randint(-2, 2) or 1, rng.randint(-2, 2)] for _ in range(2)]
            cs.append({"point": p, "normals": normals, "combine": rng.choice(["any", "any", "all"])})
        else:
            cs.append({"point": p, "normal": [rng.randint(-2, 2), rng.randint(-2, 2) or -1]})
    return {"polycone": 1, "space": "planar", "contacts": cs}


def check_form_closure(scene_dict, fc):
    dof = 3 if scene_dict["space"] == "planar" else 6
    if fc.closed:
        assert fc.certificates and fc.escape is None
        for cert in fc.certificates:
            allowed = {tuple(r) for r in choice_rows(scene_dict, cert.choice)}
            assert {tuple(r) for r in cert.rows} <= allowed
            check_gordan(cert.rows, cert.multipliers, cert.equality_rows, cert.equality_multipliers, dof)
    else:
        dq = fc.escape
        assert any(x != 0 for x in dq)
        rows = choice_rows(scene_dict, fc.escape_choice)
        assert all(dot(d, dq) <= 0 for d in rows)


def test_form_closure_certificates_on_random_scenes():
    rng = random.Random(5)
    outcomes = set()
    for _ in range(150):
        s = random_planar_scene(rng, rng.randint(3, 6))
        try:
            scene = polycone.Scene.from_dict(s)
        except polycone.InputError:
            continue  # a zero normal: the generator is crude
        fc = polycone.form_closure(scene)
        check_form_closure(scene.to_dict(), fc)
        assert polycone.is_form_closed(scene) == fc.closed
        outcomes.add(fc.closed)
    assert outcomes == {True, False}


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_form_closure_certificates_on_examples(path):
    scene = polycone.Scene.from_file(path)
    check_form_closure(scene.to_dict(), polycone.form_closure(path))


def planar_friction_wrenches(space, mu):
    def wrenches(c, n):
        mu_c = Fraction(c.get("friction", mu or 0))
        n = [Fraction(v) for v in n]
        perp = [-n[1], n[0]]
        edges = [n] if mu_c == 0 else [[n[i] + s * mu_c * perp[i] for i in range(2)] for s in (1, -1)]
        return [primitive(f + cross(space, c["point"], f)) for f in edges]

    return wrenches


def check_force_closure(scene_dict, fc):
    assert fc.determined and fc.closed is not None
    wrench_of = planar_friction_wrenches(scene_dict["space"], None)
    if fc.closed:
        for cert in fc.certificates:
            allowed = {tuple(r) for r in choice_rows(scene_dict, cert.choice, wrench_of)}
            assert {tuple(r) for r in cert.rows} <= allowed
            check_gordan(cert.rows, cert.multipliers, cert.equality_rows, cert.equality_multipliers, 3)
    else:
        u = fc.unbalanced_wrench
        assert any(x != 0 for x in u)
        # no nonnegative combination of the choice's wrenches is u: u is a face of their cone
        assert all(dot(u, w) <= 0 for w in choice_rows(scene_dict, fc.unbalanced_choice, wrench_of))


def test_force_closure_certificates_planar_friction():
    rng = random.Random(8)
    outcomes = set()
    for _ in range(100):
        s = random_planar_scene(rng, rng.randint(2, 4))
        for c in s["contacts"]:
            if rng.random() < 0.7:
                c["friction"] = Fraction(rng.randint(0, 4), 4)
        try:
            scene = polycone.Scene.from_dict(s)
        except polycone.InputError:
            continue
        fc = polycone.force_closure(scene)
        check_force_closure(scene.to_dict(), fc)
        outcomes.add(fc.closed)
    assert outcomes == {True, False}


def test_force_closure_antipodal_grasp():
    # Nguyen: two fingers on opposite faces, the line between them inside both friction cones
    fc = polycone.force_closure(next(p for p in SCENES if p.stem == "antipodal_friction"))
    assert fc.closed and fc.decided_by
    check_force_closure(polycone.Scene.from_file(next(p for p in SCENES if p.stem == "antipodal_friction")).to_dict(), fc)


def test_frictionless_force_closure_is_form_closure():
    for path in SCENES:
        scene = polycone.Scene.from_file(path)
        if any("friction" in c for c in scene.contacts):
            continue
        assert polycone.force_closure(scene).closed == polycone.form_closure(scene).closed


def test_spatial_cube_held_by_seven_points():
    path = next(p for p in SCENES if p.stem == "cube_7_contacts")
    fc = polycone.form_closure(path)
    assert fc.closed
    check_form_closure(polycone.Scene.from_file(path).to_dict(), fc)
    # is_form_closed on the rows directly, and without one contact (6 < 7 cannot close)
    rows = [r for rs in polycone.Scene.from_file(path).contact_vectors() for r in rs]
    assert polycone.is_form_closed(rows) and not polycone.is_form_closed(rows[:-1])
    assert rank(rows) == 6
