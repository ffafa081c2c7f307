"""Pictures from Python (issue 31, item 2): _repr_html_ on scenes, cones and reports (the
3-D page of the CLI's --html, framed in an iframe for notebooks), _repr_svg_ on cones of
R^2 and R^3 and on scenes (spatial ones as an orthographic view). The pages are checked by what they carry: the data the
viewer draws (against the input files and hand-worked answers), the three.js licence, and
no address to fetch anything from."""
from __future__ import annotations

import html
import json
import re
import xml.etree.ElementTree as ET

import pytest

import polycone as pc
from conftest import SOURCE_DIR

EX = SOURCE_DIR / "examples"
needs_viewer = pytest.mark.skipif(bool(pc._polycone._viewer_missing()),
                                  reason="built without the viewer's files (web/node_modules)")


def page_of(framed: str) -> str:
    m = re.fullmatch(r'<iframe srcdoc="(.*)" style="[^"]*"></iframe>',
                     framed, re.S)
    assert m, framed[:200]
    return html.unescape(m.group(1))


def data_of(page: str) -> dict:
    m = re.search(r'<script type="application/json" id="polycone-data">\n(.*?)\n</script>',
                  page, re.S)
    assert m
    return json.loads(m.group(1))


def rational(x):
    if isinstance(x, str) and "/" in x:
        p, q = x.split("/")
        return int(p) / int(q)
    return float(x)


@needs_viewer
def test_analysis_page_carries_the_scene_and_works_offline():
    a = pc.analyze(EX / "scenes" / "fig5.json")
    page = page_of(a._repr_html_())
    assert page.startswith("<!DOCTYPE html>") and page.rstrip().endswith("</html>")
    # the MIT notice of the embedded three.js, and nothing fetched from anywhere
    assert "The MIT License" in page and "three.js authors" in page
    assert not re.search(r'(src|href)\s*=\s*["\']?(https?:)?//', page)
    d = data_of(page)
    assert d["kind"] == "scene" and d["space"] == "planar"
    given = json.loads((EX / "scenes" / "fig5.json").read_text())
    assert len(d["scene"]["contacts"]) == len(given["contacts"])
    for mine, theirs in zip(d["scene"]["contacts"], given["contacts"]):
        assert [rational(x) for x in mine["point"]] == [rational(x) for x in theirs["point"]]
    # Fig. 5's piece slides away (the paper: not form-closed), and the page says so
    assert d["report"]["form_closure"] is False
    assert d["report"]["form_closure_certificate"]["escape"]
    # the outline is the part's polygon
    part = [b for b in d["bodies"] if b["role"] == "part"]
    assert len(part) == 1 and len(part[0]["polygon"]) == len(given["outline"])


@needs_viewer
def test_spatial_scene_page_has_its_meshes():
    a = pc.analyze(EX / "geometry" / "peg_in_hole_obj.json")
    d = data_of(page_of(a._repr_html_()))
    roles = sorted(b["role"] for b in d["bodies"])
    assert roles == ["environment", "part"]
    peg = [b for b in d["bodies"] if b["role"] == "part"][0]
    obj = [l for l in (EX / "geometry" / "peg.obj").read_text().splitlines() if l.startswith("v ")]
    assert len(peg["vertices"]) == len(obj)
    # a closed triangulated surface: E = 3F/2 and V - E + F = 2 (a peg has genus 0)
    f = len(peg["triangles"])
    assert f % 2 == 0 and len(peg["vertices"]) - 3 * f // 2 + f == 2


@needs_viewer
def test_cone_pictures_orthant_and_its_polar():
    c = pc.Cone.from_span([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    d = data_of(page_of(c._repr_html_()))
    assert d["kind"] == "cone" and d["dim"] == 3
    # the orthant's polar is the negative orthant (x . y <= 0 for all x >= 0)
    assert sorted(d["cone"]["rays"]) == [[0, 0, 1], [0, 1, 0], [1, 0, 0]]
    assert sorted(d["polar"]["rays"]) == [[-1, 0, 0], [0, -1, 0], [0, 0, -1]]
    svg = ET.fromstring(c._repr_svg_())
    panels = [g.get("data-cone") for g in svg.iter("{http://www.w3.org/2000/svg}g")
              if g.get("class") == "panel"]
    assert panels == ["A", "polar"]


def test_cone_outside_the_pictures_dimensions_has_none():
    c = pc.Cone.from_span([[1, 0, 0, 0], [0, 1, 0, 0]])
    assert c._repr_html_() is None and c._repr_svg_() is None


def test_scene_svg_planar_and_spatial():
    planar = pc.Scene.from_file(EX / "scenes" / "fig5.json")
    svg = ET.fromstring(planar._repr_svg_())
    contacts = [g for g in svg.iter("{http://www.w3.org/2000/svg}g") if g.get("class") == "contact"]
    assert len(contacts) == len(json.loads((EX / "scenes" / "fig5.json").read_text())["contacts"])
    # a spatial scene without meshes: its 7 contacts, each with its normal, in an
    # orthographic view
    spatial = pc.Scene.from_file(EX / "scenes" / "cube_7_contacts.json")
    svg = ET.fromstring(spatial._repr_svg_())
    ns = "{http://www.w3.org/2000/svg}"
    views = [g for g in svg.iter(ns + "g") if g.get("class") == "view"]
    assert [g.get("data-projection") for g in views] == ["orthographic"]
    given = json.loads((EX / "scenes" / "cube_7_contacts.json").read_text())["contacts"]
    contacts = [g for g in svg.iter(ns + "g") if g.get("class") == "contact"]
    assert len(contacts) == len(given) == 7
    assert all(len([n for n in g.iter(ns + "g") if n.get("class") == "normal"]) == 1
               for g in contacts)


def test_spatial_scene_svg_draws_the_meshes_orthographically():
    # peg.obj's vertices seen along the view's direction (data-toward): the picture of the
    # peg's front faces is the box of their projections, scaled by the picture's one scale
    # (the same for the hole's block), so its aspect is the projections' aspect
    s = pc.Scene.from_file(EX / "geometry" / "peg_in_hole_obj.json")
    svg = ET.fromstring(s._repr_svg_())
    ns = "{http://www.w3.org/2000/svg}"
    view = [g for g in svg.iter(ns + "g") if g.get("class") == "view"][0]
    toward = [float(x) for x in view.get("data-toward").split()]
    right = [-toward[1], toward[0], 0.0]  # z x toward, normalized below
    n = sum(x * x for x in right) ** 0.5
    right = [x / n for x in right]
    up = [toward[1] * right[2] - toward[2] * right[1], toward[2] * right[0] - toward[0] * right[2],
          toward[0] * right[1] - toward[1] * right[0]]
    faces = [p for p in svg.iter(ns + "path") if p.get("class") == "face"]
    assert {p.get("data-body") for p in faces} == {"peg", "block"}
    obj = [[float(x) for x in l.split()[1:4]]
           for l in (EX / "geometry" / "peg.obj").read_text().splitlines() if l.startswith("v ")]
    xs = [sum(a * b for a, b in zip(v, right)) for v in obj]
    ys = [sum(a * b for a, b in zip(v, up)) for v in obj]
    pts = [(float(x), float(y)) for p in faces if p.get("data-body") == "peg"
           for x, y in re.findall(r"(-?[0-9.]+) (-?[0-9.]+)", p.get("d"))]
    width = max(p[0] for p in pts) - min(p[0] for p in pts)
    height = max(p[1] for p in pts) - min(p[1] for p in pts)
    assert width > 20 and height > 20
    assert abs(width / height - (max(xs) - min(xs)) / (max(ys) - min(ys))) < 0.02
    contacts = [g for g in svg.iter(ns + "g") if g.get("class") == "contact"]
    assert len(contacts) == len(s.contacts) > 0


@needs_viewer
def test_scene_object_page_has_its_contacts():
    s = pc.Scene.from_file(EX / "scenes" / "cube_7_contacts.json")
    d = data_of(page_of(s._repr_html_()))
    assert d["kind"] == "scene" and len(d["scene"]["contacts"]) == 7
    assert d["report"]["form_closure"] is True  # seven frictionless points hold the cube


@needs_viewer
def test_modes_assembly_and_grasp_pages():
    m = pc.modes(EX / "modes" / "box_on_table.json")
    d = data_of(page_of(m._repr_html_()))
    # a box on its two bottom corners: both on, either one alone, or none: 4 modes
    assert d["kind"] == "modes" and len(d["report"]["modes"]) == 4
    plan = pc.assembly(EX / "assembly" / "sliding_lid.json", arcs=True)
    d = data_of(page_of(plan._repr_html_()))
    given = json.loads((EX / "assembly" / "sliding_lid.json").read_text())
    assert sorted({b["part"] for b in d["bodies"]}) == sorted(p["name"] for p in given["parts"])
    g = pc.synth_grasp(EX / "synthesis" / "l_part.json", 7, best=2)
    d = data_of(page_of(g._repr_html_()))
    assert d["kind"] == "grasps" and len(d["report"]["grasps"]) <= 2
    assert [b["role"] for b in d["bodies"]] == ["part"]
