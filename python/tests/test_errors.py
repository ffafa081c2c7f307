"""Errors a Python user expects (issue 30 item 5): FileNotFoundError for a missing file,
TypeError in our words for a wrong constructor, and messages that name the Python keyword
arguments (max_modes=), never the CLI's flags (--max-modes)."""
import inspect
import pathlib
import json
import re

import pytest

import polycone

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples"


@pytest.mark.parametrize(
    "call",
    [
        lambda p: polycone.read_cdd(p.with_suffix(".ine")),
        lambda p: polycone.read_cdd_matrix(p.with_suffix(".ext")),
        lambda p: polycone.convert(p.with_suffix(".ine")),
        lambda p: polycone.Scene.from_file(p),
        lambda p: polycone.analyze(p),
        lambda p: polycone.modes(str(p)),
        lambda p: polycone.form_closure(p),
        lambda p: polycone.assembly(p),
        lambda p: polycone.synth_grasp(p, 3),
        lambda p: polycone.synth_fixture(p, 1),
    ],
    ids=["read_cdd", "read_cdd_matrix", "convert", "Scene.from_file", "analyze", "modes", "form_closure",
         "assembly", "synth_grasp", "synth_fixture"],
)
def test_a_missing_file_is_file_not_found(tmp_path, call):
    path = tmp_path / "nowhere.json"
    with pytest.raises(FileNotFoundError) as e:
        call(path)
    missing = e.value
    assert missing.errno == 2 and missing.filename.startswith(str(tmp_path / "nowhere"))
    assert "No such file or directory" in str(missing) and missing.filename in str(missing)
    # still the ParseError (an InputError) it was before
    assert isinstance(missing, polycone.ParseError) and isinstance(missing, polycone.InputError)
    assert missing.line == 0 and missing.fault.startswith("cannot open")


def test_a_file_that_exists_but_is_bad_is_no_file_not_found(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    with pytest.raises(polycone.InputError, match="invalid JSON") as e:
        polycone.analyze(bad)
    assert not isinstance(e.value, FileNotFoundError)
    with pytest.raises(polycone.ParseError) as e:
        polycone.read_cdd(tmp_path)  # a directory
    assert not isinstance(e.value, FileNotFoundError) and "directory" in str(e.value)


def test_wrong_constructors_say_how_to_build_one():
    with pytest.raises(TypeError, match=r"Cone\.from_span\(rays\).*Cone\.from_face\(rows\)") as e:
        polycone.Cone([[1, 0], [0, 1]])
    assert "No constructor defined" not in str(e.value) and "1 positional argument" in str(e.value)
    with pytest.raises(TypeError, match=r"Cone\.zero\(dim\)"):
        polycone.Cone()
    with pytest.raises(TypeError, match=r"keywords contacts=.*Scene\.from_dict\(d\).*Scene\.from_file\(path\)"):
        polycone.Scene(contacts=[])
    # the ways it names do build the cone the user meant: the quadrant of R^2
    q = polycone.Cone.from_span([[1, 0], [0, 1]])
    assert q == polycone.Cone.from_face([[-1, 0], [0, -1]])


def limit_message(call):
    with pytest.raises(polycone.LimitError) as e:
        call()
    message = str(e.value)
    assert "--" not in message, message
    return message


def test_limit_messages_name_the_keyword_arguments():
    fig5 = EXAMPLES / "scenes" / "fig5.json"
    assert "max_modes=" in limit_message(lambda: polycone.modes(fig5, max_modes=1))
    assert "max_pieces=" in limit_message(lambda: polycone.analyze(fig5, max_pieces=1))
    plate = EXAMPLES / "synthesis" / "fixture_l_plate.json"
    assert "max_holes=" in limit_message(lambda: polycone.synth_fixture(plate, 1, max_holes=1))
    assert "max_triples=" in limit_message(lambda: polycone.synth_fixture(plate, 1, max_triples=1))
    mesh = EXAMPLES / "assembly" / "peg_in_hole_mesh.json"
    assert "max_convex_pieces=" in limit_message(lambda: polycone.assembly(mesh, max_convex_pieces=1))
    # the cone over the 6-cube, {|x_i| <= t}: 64 rays
    rows = [[s if j == i else 0 for j in range(6)] + [-1] for i in range(6) for s in (1, -1)]
    cube = polycone.Cone.from_face(rows, max_rays=2)
    assert "max_rays=" in limit_message(lambda: cube.rays)
    # a spatial assembly's picture is an orthographic view now (issue 31), not an error
    assert 'data-projection="orthographic"' in polycone.assembly_svg(
        EXAMPLES / "assembly" / "tower.json")


def keyword_arguments():
    """Every keyword argument of the package's functions and Cone/Scene's static methods."""
    names = set()
    objects = [getattr(polycone, n) for n in polycone.__all__ if n != "cdd"]
    objects += [getattr(polycone.Cone, n) for n in dir(polycone.Cone) if not n.startswith("_")]
    for obj in objects:
        if not callable(obj):
            continue
        try:
            names |= set(inspect.signature(obj).parameters)
        except (TypeError, ValueError):  # a compiled function: its signature is in __doc__
            names |= set(re.findall(r"(\w+): ", (obj.__doc__ or "").split("\n", 1)[0]))
    return names


def test_every_option_key_of_the_library_is_a_python_keyword():
    # the keys the library marks in its messages (errors.hpp: option_key), read from its sources
    keys = set()
    for f in (SOURCE_DIR / "src").rglob("*.cpp"):
        keys |= set(re.findall(r'option_key\("(\w+)"', f.read_text(encoding="utf-8")))
    assert {"max_modes", "max_rays", "max_pieces", "time_limit"} <= keys
    spelt = {"pitch": "lattice", "radius": "locator_radius"}  # module.cpp: python_spelling
    keys -= {"svg"}  # spelt assembly_svg(), checked above
    missing = {spelt.get(k, k) for k in keys} - keyword_arguments()
    assert not missing, f"option keys with no Python keyword argument: {sorted(missing)}"


GEOMETRY = pathlib.Path(SOURCE_DIR) / "examples" / "geometry"


def scene_dict(obj, env):
    return {"polycone": 1, "space": "spatial", "object": {"mesh": str(obj)},
            "environment": [{"name": "block", "mesh": str(env)}]}


def synthesis_dict(obj, env):
    return {"polycone": 1, "space": "spatial", "object": {"mesh": str(obj)},
            "candidates": [{"point": [0, 0, 0]}]}


@pytest.mark.parametrize(
    "call, make, json_path",
    [
        (polycone.Scene.from_dict, scene_dict, "object.mesh"),
        (polycone.Scene.from_dict, scene_dict, "environment[0].mesh"),
        (polycone.analyze, scene_dict, "object.mesh"),
        (polycone.form_closure, scene_dict, "environment[0].mesh"),
        (lambda d: polycone.synth_grasp(d, 3), synthesis_dict, "object.mesh"),
    ],
    ids=["Scene.from_dict-object", "Scene.from_dict-environment", "analyze", "form_closure", "synth_grasp"],
)
def test_a_missing_mesh_named_in_a_scene_dict_is_file_not_found(tmp_path, call, make, json_path):
    missing = tmp_path / "no" / "such.obj"
    if json_path == "object.mesh":
        d = make(missing, GEOMETRY / "hole.obj")
    else:
        d = make(GEOMETRY / "peg.obj", missing)
    with pytest.raises(FileNotFoundError) as e:
        call(d)
    err = e.value
    assert err.errno == 2 and err.filename == str(missing)
    # the message names the dict, the JSON path and the file, as the CLI's does for a file;
    # str() (OSError's: strerror and filename) says where it was named
    assert err.args[0] == f"<dict>: {json_path}: {missing}: cannot open: No such file or directory"
    assert err.strerror == f"No such file or directory (named at <dict>: {json_path})"
    assert str(err) == f"[Errno 2] No such file or directory (named at <dict>: {json_path}): {str(missing)!r}"
    assert isinstance(err, polycone.ParseError) and isinstance(err, polycone.InputError)


def test_an_assembly_dict_with_a_missing_mesh_is_file_not_found(tmp_path):
    missing = tmp_path / "gone.obj"
    d = {"polycone": 1, "space": "spatial",
         "parts": [{"name": "block", "fixed": True, "mesh": str(GEOMETRY / "hole.obj")},
                   {"name": "peg", "mesh": str(missing)}]}
    with pytest.raises(FileNotFoundError, match=r"named at <dict>: parts\[1\]\.mesh\): '.*gone\.obj'") as e:
        polycone.assembly(d)
    assert e.value.filename == str(missing)


def test_a_mesh_that_exists_but_is_bad_is_no_file_not_found(tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nf 1 2 3\n")
    d = {"polycone": 1, "space": "spatial", "object": {"mesh": str(bad)},
         "environment": [{"mesh": str(GEOMETRY / "hole.obj")}]}
    with pytest.raises(polycone.InputError, match=r"<dict>: object\.mesh: ") as e:
        polycone.Scene.from_dict(d)
    assert not isinstance(e.value, FileNotFoundError)
