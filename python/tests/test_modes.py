"""polycone.modes: the CLI's report as a dict, counts derived by hand (see
tests/analysis/test_modes.cpp), witnesses checked from the point velocity in Fractions, the same
answer as `polycone modes --json`, and bad arguments."""
import json
from fractions import Fraction

import pytest

import polycone
from polycone import InputError, LimitError

from conftest import SOURCE_DIR

MODES = SOURCE_DIR / "examples" / "modes"

# A planar block on a line at (-1, 0) and (1, 0): A = {dy >= |dtheta|}, a wedge times the line
# dx: its line, two facets and its interior. With friction the line and each facet split by
# the sign of dx (3 each): 3 + 3 + 3 + 1.
BLOCK = {
    "polycone": 1,
    "space": "planar",
    "contacts": [
        {"point": [-1, 0], "normal": [0, -1]},
        {"point": [1, 0], "normal": [0, -1]},
    ],
}


def rates(contact, dq):
    x, n = [Fraction(v) for v in contact["point"]], [Fraction(v) for v in contact["normal"]]
    v = (dq[0] - dq[2] * x[1], dq[1] + dq[2] * x[0])
    return n[0] * v[0] + n[1] * v[1], -n[1] * v[0] + n[0] * v[1]  # normal, tangent (n turned +90)


def test_block_on_a_line():
    r = polycone.modes(BLOCK)
    assert r["counts"] == {"contacting": 4}
    assert sorted(m["contacting"] for m in r["modes"]) == [[], [0], [0, 1], [1]]
    assert all(m["sliding"] == {} for m in r["modes"])
    f = polycone.modes(BLOCK, friction=True)
    assert f["counts"] == {"contacting": 4, "sliding": 10}
    for m in f["modes"]:
        dq = [Fraction(x) for x in m["twist"]]
        assert all(isinstance(x, int) for x in m["twist"])
        for i, c in enumerate(BLOCK["contacts"]):
            normal, tangent = rates(c, dq)
            if i not in m["contacting"]:
                assert normal < 0
                continue
            assert normal == 0
            want = {"sticking": 0, "left": 1, "right": -1}[m["sliding"][str(i)]]
            assert (tangent > 0) - (tangent < 0) == want


def test_same_as_cli(cli):
    path = MODES / "box_in_corner.json"
    out = cli("modes", path, "--json", "--friction")
    assert polycone.modes(path, friction=True) == json.loads(out)
    assert polycone.modes(str(path))["counts"]["contacting"] == 10


def test_scene_object_and_any_contacts():
    fig5 = polycone.Scene.from_file(SOURCE_DIR / "examples" / "scenes" / "fig5.json")
    r = polycone.modes(fig5, friction=True)
    # Fig. 5: A is the ray dx >= 0 (dy = dtheta = 0), where P2 separates
    assert [m["contacting"] for m in r["modes"]] == [[0, 1, 2, 3], [0, 2, 3]]
    assert r["modes"][1]["sliding"] == {"0": "right", "2": "left", "3": "left"}


def test_bad_arguments():
    with pytest.raises(InputError, match="normal"):
        polycone.modes({"polycone": 1, "space": "planar",
                        "contacts": [{"point": [0, 0], "normal": [0, 0]}]})
    with pytest.raises(InputError, match="max_modes"):
        polycone.modes(BLOCK, max_modes=0)
    with pytest.raises(LimitError, match="more than 9 modes"):
        polycone.modes(BLOCK, friction=True, max_modes=9)
