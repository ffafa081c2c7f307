"""Scenes with geometry (object, fingers, environment) from Python: the contacts are derived
as by `polycone contacts`, and the analysis is the one of the equivalent hand-written scene."""
import os

import polycone
from polycone import InputError

from conftest import SOURCE_DIR

FIG5_POLYGON = {
    "polycone": 1,
    "space": "planar",
    "object": {"polygon": [[-2, 0], [-1, 1], [3, 1], [3, -1], [-1, -1]]},
    "fingers": [{"point": [1, 1]}, {"point": [-2, 0]}, {"point": [0, -1]}, {"point": [2, -1]}],
}


def test_fig5_from_its_polygon_is_the_hand_written_fig5():
    derived = polycone.analyze(FIG5_POLYGON)
    hand = polycone.analyze(os.path.join(SOURCE_DIR, "examples", "scenes", "fig5.json"))
    for key in ("form_closure", "accessible", "displacement_set", "force_set"):
        assert derived[key] == hand[key], key


def test_mesh_scene_from_a_file():
    r = polycone.analyze(os.path.join(SOURCE_DIR, "examples", "geometry", "peg_in_hole_obj.json"))
    assert [c["rays"] for c in r["translational_directions"]] == [[[0, 0, 1]]]


def test_finger_inside_is_an_input_error():
    bad = dict(FIG5_POLYGON, fingers=[{"name": "F", "point": [0, 0]}])
    try:
        polycone.analyze(bad)
    except InputError as e:
        assert "fingers[0] ('F') at (0, 0) is inside the object" in str(e)
    else:
        raise AssertionError("no error")
