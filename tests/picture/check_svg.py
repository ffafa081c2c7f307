#!/usr/bin/env python3
"""Checks the SVG pictures of `polycone analyze --svg` and `polycone plot --svg`.

  structure  well-formed XML (xml.etree), one group per contact at its scene coordinates,
             displacement arrows and lines of action counted against the JSON report,
             verdicts, readable fonts, text inside the picture, bad inputs give exit code 2.
  render     rsvg-convert (Debian librsvg2-bin) renders every picture to PNG; a small PNG
             decoder (zlib only) counts the pixels that are not white: none may be blank.
  docs       docs/fig5.svg is what `polycone analyze examples/scenes/fig5.json --svg` writes.

Only the Python standard library is used.
"""
import argparse
import json
import math
import os
import re
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
import zlib
from fractions import Fraction

SVG = "{http://www.w3.org/2000/svg}"
FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
    return cond


def run(cmd, expect=0):
    p = subprocess.run(cmd, capture_output=True, text=True)
    check(p.returncode == expect,
          f"{' '.join(cmd)}: exit {p.returncode}, expected {expect}; stderr: {p.stderr.strip()}")
    return p


def frac(x):
    return Fraction(str(x))


def classes(e):
    return e.get("class", "").split()


def groups(root, cls):
    return [e for e in root.iter(SVG + "g") if cls in classes(e)]


def planar_scenes(source):
    d = os.path.join(source, "examples", "scenes")
    out = []
    for f in sorted(os.listdir(d)):
        if f.endswith(".json"):
            with open(os.path.join(d, f)) as fh:
                if json.load(fh).get("space") == "planar":
                    out.append(os.path.join(d, f))
    data = os.path.join(source, "tests", "picture", "data")
    for f in ("no_contacts.json", "one_point.json", "far_centre.json"):
        out.append(os.path.join(data, f))
    return out


def cone_files(source):
    return [os.path.join(source, "tests", "picture", "data", "wedge2.ine"),
            os.path.join(source, "tests", "picture", "data", "pyramid3.ext"),
            os.path.join(source, "examples", "data", "fig5_A1.ine"),
            os.path.join(source, "examples", "data", "fig5_force_set.ext"),
            os.path.join(source, "examples", "data", "halfplane_strip.ine")]


def draw_scene(args, scene, out):
    p = run([args.polycone, "analyze", scene, "--json", "--svg", out])
    return json.loads(p.stdout) if p.returncode == 0 else None


NUMERIC = {"x", "y", "cx", "cy", "r", "width", "height", "font-size", "stroke-width",
           "data-scale", "data-tx", "data-ty"}


def check_numbers(root, name):
    """Every number in the picture is finite: no NaN or inf anywhere in the geometry."""
    for e in root.iter():
        for k, v in e.attrib.items():
            if k in NUMERIC:
                check(re.fullmatch(r"-?\d+(\.\d+)?", v) is not None, f"{name}: {k}={v!r}")
            if k in ("d", "data-transform", "viewBox") and re.search(r"nan|inf", v, re.I):
                check(False, f"{name}: {k} holds a non-finite number: {v[:60]}")


def check_text(root, name):
    width, height = float(root.get("width")), float(root.get("height"))
    for t in root.iter(SVG + "text"):
        check(float(t.get("font-size")) >= 12, f"{name}: font-size {t.get('font-size')} < 12")
        x, y = float(t.get("x")), float(t.get("y"))
        check(0 <= x <= width and 0 <= y <= height,
              f"{name}: text {t.text!r} at ({x}, {y}) outside the picture")


def transform_of(root, name):
    scene = groups(root, "scene")
    if not check(len(scene) == 1, f"{name}: expected one <g class='scene'>"):
        return None
    m = re.fullmatch(r"matrix\(([^)]*)\)", scene[0].get("data-transform", ""))
    if not check(m is not None, f"{name}: no data-transform"):
        return None
    a, b, c, d, e, f = (float(v) for v in m.group(1).split())
    return lambda x, y: (a * x + c * y + e, b * x + d * y + f)


def distinct(vectors):
    out = []
    for v in vectors:
        if v not in out:
            out.append(v)
    return out


def check_scene(scene_path, report, svg_path):
    name = os.path.basename(svg_path)
    root = ET.parse(svg_path).getroot()  # raises on malformed XML
    check(root.tag == SVG + "svg", f"{name}: root is {root.tag}")
    check_numbers(root, name)
    check_text(root, name)
    with open(scene_path) as fh:
        scene = json.load(fh)
    to_user = transform_of(root, name)
    # One group per contact, in file order, at the contact's point.
    contacts = groups(root, "contact")
    check(len(contacts) == len(scene["contacts"]),
          f"{name}: {len(contacts)} contact groups for {len(scene['contacts'])} contacts")
    for i, (g, c) in enumerate(zip(contacts, scene["contacts"])):
        check(g.get("id") == f"contact-{i}", f"{name}: contact {i} has id {g.get('id')}")
        kind = "single" if "normal" in c else ("any" if c.get("combine") == "any" else "all")
        if "normals" in c and len(c["normals"]) == 1:
            kind = "single"
        check(g.get("data-kind") == kind, f"{name}: contact {i} kind {g.get('data-kind')}")
        x, y = (frac(v) for v in c["point"])
        check(frac(g.get("data-x")) == x and frac(g.get("data-y")) == y,
              f"{name}: contact {i} data-x/y {g.get('data-x')}, {g.get('data-y')}")
        dots = [e for e in g.iter(SVG + "circle") if "contact-point" in classes(e)]
        if check(len(dots) == 1, f"{name}: contact {i} has no contact-point") and to_user:
            ux, uy = to_user(float(x), float(y))
            cx, cy = float(dots[0].get("cx")), float(dots[0].get("cy"))
            check(abs(cx - ux) < 0.01 and abs(cy - uy) < 0.01,
                  f"{name}: contact {i} drawn at ({cx}, {cy}), its point maps to ({ux}, {uy})")
        check(len(groups(g, "normal")) == len(c.get("normals", [c.get("normal")])),
              f"{name}: contact {i}: one <g class='normal'> per normal")
    # Displacements: the translational rays and lines, and the rotating rays and lines.
    def drawn(cls, kind):
        return sorted(g.get("data-dq") for g in groups(root, cls) if g.get("data-kind") == kind)

    def dq(v):
        return " ".join(str(x) for x in v)

    trans = report["translational_directions"]
    t_rays = distinct([r for c in trans for r in c["rays"]])
    t_lines = distinct([r for c in trans for r in c["lines"]])
    pieces = report["displacement_set"]
    r_rays = distinct([r for c in pieces for r in c["rays"] if r[2] != 0])
    r_lines = distinct([r for c in pieces for r in c["lines"] if r[2] != 0])
    for cls, kind, want in (("displacement-ray", "translation", [v + [0] for v in t_rays]),
                            ("displacement-line", "translation", [v + [0] for v in t_lines]),
                            ("displacement-ray", "rotation", r_rays),
                            ("displacement-line", "rotation", r_lines)):
        got = drawn(cls, kind)
        check(got == sorted(dq(v) for v in want), f"{name}: {cls} {kind}: drawn {got}, "
                                                  f"report {want}")
    for g in groups(root, "displacement-ray") + groups(root, "displacement-line"):
        if g.get("data-kind") == "rotation":
            dx, dy, dth = (Fraction(int(v)) for v in g.get("data-dq").split())
            check(frac(g.get("data-cx")) == -dy / dth and frac(g.get("data-cy")) == dx / dth,
                  f"{name}: instantaneous centre of {g.get('data-dq')}")
    # Verdicts.
    verdicts = {t.get("data-test"): t.get("data-value") for t in root.iter(SVG + "text")
                if "verdict" in classes(t)}
    for test, key in (("form-closure", "form_closure"), ("accessible", "accessible"),
                      ("force-closure", "force_closure")):
        check(verdicts.get(test) == ("yes" if report[key] else "no"),
              f"{name}: verdict {test} = {verdicts.get(test)}, report says {report[key]}")
    titles = [t for t in root.iter(SVG + "text") if "title" in classes(t)]
    if scene.get("name"):
        check(len(titles) == 1 and titles[0].text == scene["name"], f"{name}: title")
    return root


def specific(name, root):
    """The answers the issue names, and a few more, checked literally."""
    rays = groups(root, "displacement-ray")
    lines = groups(root, "displacement-line")
    if name == "fig5.svg":
        check(len(groups(root, "contact")) == 4, "fig5: 4 contact groups")
        check(groups(root, "contact")[1].get("data-kind") == "any", "fig5: P2 is 'any'")
        check(len(rays) == 1 and rays[0].get("data-kind") == "translation"
              and rays[0].get("data-dq") == "1 0 0", "fig5: exactly one arrow, +x")
        check(not lines, "fig5: no displacement line")
        check(len(groups(root, "force-wedge")) == 1, "fig5: the wedge fx <= 0 at the centroid")
        check([g.get("data-sense") for g in groups(root, "force-couple")] == ["both"],
              "fig5: couples of both senses are balanced")
    if name == "square_4_contacts.svg":
        check(not rays and not lines, "square_4_contacts: form-closed, no displacement arrow")
    if name == "block_in_corner.svg":
        centres = sorted((g.get("data-cx"), g.get("data-cy")) for g in rays
                         if g.get("data-kind") == "rotation")
        check(centres == [("0", "0"), ("2", "0")], f"block_in_corner: centres {centres}")
        wrenches = sorted(g.get("data-wrench") for g in groups(root, "force-ray"))
        check(wrenches == ["-1 0 0", "0 -1 -2", "0 -1 0"], f"block_in_corner: {wrenches}")
    if name == "no_contacts.svg":
        check(groups(root, "part")[0].get("data-source") == "none", "no_contacts: no part")
    if name == "far_centre.svg":
        off = [g for g in lines if g.get("data-offscreen") == "true"]
        check(len(off) == 1 and off[0].get("data-cy") == "1000", "far_centre: pinned centre")


def check_cone(path, svg_path):
    name = os.path.basename(svg_path)
    root = ET.parse(svg_path).getroot()
    check_numbers(root, name)
    check_text(root, name)
    panels = {g.get("data-cone"): g for g in groups(root, "panel")}
    check(sorted(panels) == ["A", "polar"], f"{name}: panels {sorted(panels)}")
    want = {"wedge2.ine": None, "pyramid3.ext": ((4, 4), (4, 4)),
            "fig5_A1.ine": ((1, 0), (3, 1))}.get(os.path.basename(path))
    if want and sorted(panels) == ["A", "polar"]:
        for cone, (n_rays, n_faces) in zip(("A", "polar"), want):
            got = (len(groups(panels[cone], "ray")), len(groups(panels[cone], "face")))
            check(got == (n_rays, n_faces), f"{name}: panel {cone}: (rays, faces) {got}")
    if os.path.basename(path) == "wedge2.ine":
        # In R^2 the generators are drawn over both wedges: u1, u2 of A, a1, a2 of A*.
        v = sorted((g.get("data-cone"), g.get("data-v")) for g in root.iter(SVG + "g")
                   if classes(g) and classes(g)[0] in ("ray", "face"))
        check(v == [("A", "1 3"), ("A", "2 1"), ("polar", "-3 1"), ("polar", "1 -2")],
              f"{name}: generators {v}")


def check_polytope(svg_path, want_vertices, n_facets, listing):
    name = os.path.basename(svg_path)
    root = ET.parse(svg_path).getroot()
    check_numbers(root, name)
    check_text(root, name)
    got = {tuple(Fraction(x) for x in g.get("data-v").strip("()").split(", "))
           for g in groups(root, "vertex")}
    check(got == want_vertices, f"{name}: vertices {sorted(got)}, expected {sorted(want_vertices)}")
    texts = ["".join(t.itertext()) for t in root.iter(SVG + "text")]
    check(any(t.startswith(f"{n_facets} ") for t in texts), f"{name}: no '{n_facets} facets'")
    check(any(t.endswith(listing) for t in texts), f"{name}: no facet '{listing}' listed")
    if len(next(iter(want_vertices))) == 3:
        faces = [p for p in root.iter(SVG + "path") if "face" in classes(p)]
        front = [p for p in faces if p.get("data-side") == "front"]
        hidden = [g for g in groups(root, "vertex") if g.get("data-hidden") == "true"]
        # Seen from a direction with no zero component, 3 of the cube's 6 faces face the
        # viewer and one corner is hidden, with its 3 edges.
        if n_facets == 6:
            edges = [p for p in root.iter(SVG + "path") if "hidden-edge" in classes(p)]
            check(len(faces) == 3 and len(front) == 3 and len(hidden) == 1 and len(edges) == 3,
                  f"{name}: {len(front)} front faces of {len(faces)}, {len(hidden)} hidden "
                  f"corners, {len(edges)} hidden edges")
        axes = groups(root, "axes")
        check(len(axes) == 1 and sorted("".join(t.itertext()) for t in axes[0].iter(SVG + "text"))
              == ["x1", "x2", "x3"], f"{name}: the axes x1, x2, x3 are named")


def spatial(args):
    """A spatial --svg is an orthographic view: the contacts (one group each, as the report
    counts them), the bodies' faces by name, and the steps' arrows of an assembly."""
    ex = os.path.join(args.source, "examples")
    for scene in (os.path.join(args.source, "tests", "picture", "data", "spatial.json"),
                  os.path.join(ex, "scenes", "cube_7_contacts.json"),
                  os.path.join(ex, "geometry", "peg_in_hole_obj.json")):
        out = os.path.join(args.out, "spatial_" + os.path.basename(scene).replace(".json", ".svg"))
        report = draw_scene(args, scene, out)
        if report is None:
            continue
        name = os.path.basename(out)
        root = ET.parse(out).getroot()
        check_numbers(root, name)
        check_text(root, name)
        view = groups(root, "view")
        check(len(view) == 1 and view[0].get("data-projection") == "orthographic",
              f"{name}: no orthographic view")
        with open(scene) as fh:
            written = json.load(fh).get("contacts")
        drawn = groups(root, "contact")
        points = [c for c in root.iter(SVG + "circle") if "contact-point" in classes(c)]
        check(len(points) == len(drawn) > 0 and (written is None or len(drawn) == len(written)),
              f"{name}: {len(drawn)} contacts drawn, {len(points)} points, file: "
              f"{None if written is None else len(written)}")
        check(report["space"] == "spatial", f"{name}: not spatial")
        if "peg_in_hole" in scene:
            bodies = {p.get("data-body") for p in root.iter(SVG + "path") if "face" in classes(p)}
            check(bodies == {"peg", "block"}, f"{name}: faces of {sorted(bodies)}")
    for f, steps in (("sliding_lid.json", 2), ("tower.json", 3)):
        out = os.path.join(args.out, "spatial_" + f.replace(".json", ".svg"))
        p = run([args.polycone, "assembly", os.path.join(ex, "assembly", f), "--json", "--svg", out])
        if p.returncode != 0:
            continue
        report = json.loads(p.stdout)
        root = ET.parse(out).getroot()
        check_numbers(root, f)
        motions = groups(root, "motion")
        check(len(motions) == len(report["sequence"]) == steps,
              f"{f}: {len(motions)} step arrows, {len(report['sequence'])} steps")
        with open(os.path.join(ex, "assembly", f)) as fh:
            boxes = [[[float(frac(x)) for x in corner] for corner in s["box"]]
                     for part in json.load(fh)["parts"] for s in part.get("shapes", [part])]
        check_painter(root, boxes, f)


def touched_frames(args):
    """A planar disassembly's frames mark what each step's parts touch (data-touch): the stack
    in its bin (examples/assembly/stack.json), by hand: each block spans the bin's inside,
    x in [-2, 2], so it touches both walls and the block under it (the bottom one the floor)."""
    ex = os.path.join(args.source, "examples", "assembly")
    out = os.path.join(args.out, "stack_steps.svg")
    if run([args.polycone, "assembly", os.path.join(ex, "stack.json"), "--svg", out]).returncode:
        return
    root = ET.parse(out).getroot()
    want = {1: {"bin", "middle"}, 2: {"bin", "bottom"}, 3: {"bin"}}
    for frame in groups(root, "frame"):
        k = int(frame.get("data-step"))
        got = {p.get("data-name") for p in frame.iter(SVG + "path")
               if "part" in classes(p) and p.get("data-touch") == "true"}
        check(got == want.get(k, set()), f"stack_steps.svg: step {k} marks {sorted(got)} touched, "
              f"expected {sorted(want.get(k, set()))}")


def nearest_box(boxes, origin, toward):
    """The box the line origin + t toward meets with the largest t (the nearest to an eye at
    infinity along toward), by the slab method, and the t of the two nearest."""
    hits = []
    for i, (lo, hi) in enumerate(boxes):
        t0, t1 = -1e300, 1e300
        for k in range(3):
            if abs(toward[k]) < 1e-15:
                if not lo[k] <= origin[k] <= hi[k]:
                    t0, t1 = 1, 0
                continue
            a, b = (lo[k] - origin[k]) / toward[k], (hi[k] - origin[k]) / toward[k]
            t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
        if t0 < t1:
            hits.append((t1, i))
    hits.sort(reverse=True)
    return hits[0][1] if hits else None


def check_painter(root, boxes, name):
    """The painter's order of a spatial picture of boxes: at points of the view, the last face
    drawn that covers the point is a face of the box nearest the eye there, found here by
    casting the view's ray through the point at the boxes themselves (the input file's)."""
    view = groups(root, "view")[0]
    toward = [float(x) for x in view.get("data-toward").split()]
    n = sum(x * x for x in toward) ** 0.5
    toward = [x / n for x in toward]
    right = [-toward[1], toward[0], 0.0]  # z x toward
    n = sum(x * x for x in right) ** 0.5
    right = [x / n for x in right]
    up = [toward[1] * right[2] - toward[2] * right[1], toward[2] * right[0] - toward[0] * right[2],
          toward[0] * right[1] - toward[1] * right[0]]
    scale, cx, cy, mx, my = [float(x) for x in view.get("data-map").split()]
    faces = []  # (body index, triangles in screen coordinates), in drawing order
    for p in root.iter(SVG + "path"):
        if "face" in classes(p):
            pts = [(float(x), float(y)) for x, y in re.findall(r"(-?[0-9.]+) (-?[0-9.]+)", p.get("d"))]
            rings, ring = [], []
            for part in re.split(r"(?=M)", p.get("d")):
                xy = [(float(x), float(y)) for x, y in re.findall(r"(-?[0-9.]+) (-?[0-9.]+)", part)]
                if len(xy) >= 3:
                    rings.append(xy)
            faces.append((int(p.get("data-index")), rings, pts))

    def inside(q, ring):
        sign = 0
        for k in range(len(ring)):
            (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % len(ring)]
            c = (x1 - x0) * (q[1] - y0) - (y1 - y0) * (q[0] - x0)
            if abs(c) < 1e-9:
                continue
            if sign == 0:
                sign = 1 if c > 0 else -1
            elif (c > 0) != (sign > 0):
                return False
        return True

    def world(q):
        a, b = mx + (q[0] - cx) / scale, my - (q[1] - cy) / scale
        return [a * right[k] + b * up[k] for k in range(3)]

    xs = [x for _, _, pts in faces for x, _ in pts]
    ys = [y for _, _, pts in faces for _, y in pts]
    checked = wrong = 0
    for i in range(41):
        for j in range(41):
            q = (min(xs) + (max(xs) - min(xs)) * (i + 0.5) / 41, min(ys) + (max(ys) - min(ys)) * (j + 0.5) / 41)
            want = nearest_box(boxes, world(q), toward)
            if want is None or any(nearest_box(boxes, world((q[0] + dx, q[1] + dy)), toward) != want
                                   for dx, dy in ((-2, 0), (2, 0), (0, -2), (0, 2))):
                continue  # off the bodies, or near an outline
            last = None
            for body, rings, _ in faces:
                if any(inside(q, r) for r in rings):
                    last = body
            checked += 1
            if last != want:
                wrong += 1
    check(checked > 100 and wrong == 0,
          f"{name}: the painter's order: at {wrong} of {checked} points the face drawn last is "
          "not of the box nearest the eye")


def path_points(d):
    return [(float(x), float(y)) for x, y in re.findall(r"[ML]\s*(-?[\d.]+)[ ,](-?[\d.]+)", d)]


def grasp_regions(args):
    """synth grasp --regions --svg draws each finger's contact region: planar, a segment whose
    ends are the report's vertices mapped by the frame's data-map (x at (tx + s x, ty - s y)),
    in the colour of the finger's dot, none for a one-vertex region; spatial, a triangle whose
    corners are the vertices projected by the view's data-map. Each frame says "maximal" when
    the report's regions_exact is true, else "guaranteed"."""
    ex = os.path.join(args.source, "examples", "synthesis")
    out = os.path.join(args.out, "grasp_regions.svg")
    p = run([args.polycone, "synth", "grasp", os.path.join(ex, "hexagon_friction.json"), "-k", "3",
             "--best", "3", "--regions", "--json", "--svg", out])
    if p.returncode:
        return
    report = json.loads(p.stdout)
    root = ET.parse(out).getroot()
    frames = groups(root, "grasp")
    check(len(frames) == len(report["grasps"]) == 3, f"grasp_regions.svg: {len(frames)} frames")
    for frame, grasp in zip(frames, report["grasps"]):
        word = "maximal" if grasp["regions_exact"] else "guaranteed"
        check(frame.get("data-regions") == word, f"grasp_regions.svg: data-regions "
              f"{frame.get('data-regions')!r}, the report's regions_exact {grasp['regions_exact']}")
        texts = ["".join(t.itertext()) for t in frame.iter(SVG + "text")]
        check("regions " + word in texts, f"grasp_regions.svg: no label 'regions {word}'")
        s_, tx, ty = (float(v) for v in frame.get("data-map").split())
        paths = [e for e in frame.iter(SVG + "path") if "region" in classes(e)]
        dots = [next(f.iter(SVG + "circle")) for f in groups(frame, "finger")]
        want = [r for r in grasp["regions"] if len(r["vertices"]) == 2]
        check(len(paths) == len(want) == len(grasp["regions"]) == 3,
              f"grasp_regions.svg: {len(paths)} region segments, {len(want)} in the report")
        for k, (path, region) in enumerate(zip(paths, grasp["regions"])):
            check(int(path.get("data-candidate")) == region["candidate"],
                  f"grasp_regions.svg: region {k} of candidate {path.get('data-candidate')}")
            exact = [frac(x) for v in region["vertices"] for x in v]
            check([frac(x) for x in path.get("data-vertices").split()] == exact,
                  f"grasp_regions.svg: data-vertices {path.get('data-vertices')}")
            ends = path_points(path.get("d"))
            mapped = [(tx + s_ * float(frac(v[0])), ty - s_ * float(frac(v[1])))
                      for v in region["vertices"]]
            check(len(ends) == 2 and all(abs(a - b) < 0.02 for e, m in zip(ends, mapped)
                                         for a, b in zip(e, m)),
                  f"grasp_regions.svg: region {k} drawn {ends}, the report's mapped {mapped}")
            check(path.get("stroke") == dots[k].get("fill") != "#000",
                  f"grasp_regions.svg: region {k} in {path.get('stroke')}, its finger "
                  f"{dots[k].get('fill')}")
    # spatial: the L part's best 7-finger grasp, its triangles on the faces
    out = os.path.join(args.out, "grasp_regions_spatial.svg")
    p = run([args.polycone, "synth", "grasp", os.path.join(ex, "l_part.json"), "-k", "7",
             "--regions", "--json", "--svg", out])
    if p.returncode:
        return
    grasp = json.loads(p.stdout)["grasps"][0]
    root = ET.parse(out).getroot()
    view = groups(root, "view")[0]
    t = [float(v) for v in view.get("data-toward").split()]
    s_, cx, cy, mx, my = (float(v) for v in view.get("data-map").split())
    nr = math.hypot(t[1], t[0])
    right = (-t[1] / nr, t[0] / nr, 0.0)  # z cross toward, unit
    up = (t[1] * right[2] - t[2] * right[1], t[2] * right[0] - t[0] * right[2],
          t[0] * right[1] - t[1] * right[0])
    paths = [e for e in root.iter(SVG + "path") if "region" in classes(e)]
    tri = [r for r in grasp["regions"] if len(r["vertices"]) == 3]
    check(len(tri) == len(grasp["regions"]) == 7, f"grasp_regions_spatial: {len(tri)} triangles")
    for region in tri:
        mine = [e for e in paths if int(e.get("data-candidate")) == region["candidate"]]
        check(len(mine) >= 1, f"grasp_regions_spatial: candidate {region['candidate']} not drawn")
        pts = [[float(frac(x)) for x in v] for v in region["vertices"]]
        want = [(cx + s_ * (sum(a * b for a, b in zip(x, right)) - mx),
                 cy - s_ * (sum(a * b for a, b in zip(x, up)) - my)) for x in pts]
        for e in mine:
            got = path_points(e.get("d"))
            check(len(got) == 3 and all(abs(a - b) < 0.05 for g, w in zip(got, want)
                                        for a, b in zip(g, w)),
                  f"grasp_regions_spatial: candidate {region['candidate']} drawn {got}, "
                  f"projected {want}")
    texts = ["".join(t.itertext()) for t in root.iter(SVG + "text")]
    word = "maximal" if grasp["regions_exact"] else "guaranteed"
    check(any("Contact regions: " + word in x for x in texts),
          f"grasp_regions_spatial: no 'Contact regions: {word}' in the panel")


def structure(args):
    os.makedirs(args.out, exist_ok=True)
    touched_frames(args)
    grasp_regions(args)
    for scene in planar_scenes(args.source):
        out = os.path.join(args.out, os.path.basename(scene).replace(".json", ".svg"))
        report = draw_scene(args, scene, out)
        if report is not None:
            specific(os.path.basename(out), check_scene(scene, report, out))
    for cone in cone_files(args.source):
        out = os.path.join(args.out, os.path.basename(cone) + ".svg")
        if run([args.polycone, "plot", cone, "--svg", out]).returncode == 0:
            check_cone(cone, out)
    # Polytopes (inhomogeneous cdd files): the vertices and facets against the closed forms.
    for f, want_v, n_facets, listing in (
            (os.path.join(args.source, "examples", "data", "cube3.ine"),
             {(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)}, 6, "x3 ≤ 1"),
            (os.path.join(args.source, "examples", "data", "octahedron.ext"),
             {tuple(s * (i == k) for i in range(3)) for k in range(3) for s in (-1, 1)}, 8,
             "x1 + x2 + x3 ≤ 1"),
            (os.path.join(args.source, "tests", "picture", "data", "triangle2.ext"),
             {(0, 0), (2, 0), (0, 1)}, 3, "x1 + 2 x2 ≤ 2")):
        out = os.path.join(args.out, os.path.basename(f) + ".svg")
        if run([args.polycone, "plot", f, "--svg", out]).returncode == 0:
            check_polytope(out, want_v, n_facets, listing)
    # Bad inputs: exit code 2 with a message that says what is wrong, and no file left.
    data = os.path.join(args.source, "tests", "picture", "data")
    spatial(args)
    bad = [([args.polycone, "plot", os.path.join(data, "cone5.ine"), "--svg"], "R\\^5"),
           ([args.polycone, "plot", os.path.join(data, "unbounded2.ine"), "--svg"],
            r"unbounded2.ine: plot draws bounded polytopes; this polyhedron is unbounded "
            r"\(a ray along \(0, 1\)\)")]
    for i, (cmd, message) in enumerate(bad):
        out = os.path.join(args.out, f"bad{i}.svg")
        if os.path.exists(out):
            os.remove(out)
        p = run(cmd + [out], expect=2)
        check(re.search(message, p.stderr) is not None, f"{cmd}: message {p.stderr.strip()!r}")
        check(not os.path.exists(out), f"{cmd}: left {out} behind")


def read_png(path):
    """(width, height, rows of RGBA tuples) of an 8-bit RGB or RGBA non-interlaced PNG."""
    with open(path, "rb") as fh:
        data = fh.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    w, h, depth, color, _, _, interlace = header
    assert depth == 8 and color in (2, 6) and interlace == 0, f"unsupported PNG {header}"
    bpp = 4 if color == 6 else 3
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[i:i + bpp]) + ((255,) if bpp == 3 else ())
                     for i in range(0, stride, bpp)])
        prev = line
    return w, h, rows


def render(args):
    if not check(args.rsvg and os.path.exists(args.rsvg),
                 f"rsvg-convert not found ({args.rsvg!r}): install librsvg2-bin "
                 "(scripts/bootstrap.sh)"):
        return
    os.makedirs(args.out, exist_ok=True)
    pictures = []
    for scene in planar_scenes(args.source):
        out = os.path.join(args.out, os.path.basename(scene).replace(".json", ".svg"))
        if draw_scene(args, scene, out) is not None:
            pictures.append(out)
    for cone in cone_files(args.source):
        out = os.path.join(args.out, os.path.basename(cone) + ".svg")
        if run([args.polycone, "plot", cone, "--svg", out]).returncode == 0:
            pictures.append(out)
    for svg in pictures:
        png = svg[:-4] + ".png"
        if run([args.rsvg, "--background-color=white", "-o", png, svg]).returncode != 0:
            continue
        w, h, rows = read_png(png)
        name = os.path.basename(png)
        declared = re.search(r'<svg[^>]*\bheight="([0-9.]+)"', open(svg, encoding="utf-8").read())
        want_h = round(float(declared.group(1))) if declared else -1
        check(w == 980 and h == want_h and h >= 660,
              f"{name}: rendered {w}x{h}, declared height {want_h} (the panel may only make it taller)")
        ink = sum(1 for row in rows for r, g, b, a in row if a > 0 and min(r, g, b) < 230)
        share = ink / (w * h)
        check(0.01 < share < 0.6, f"{name}: {share:.1%} of the pixels are not white")
        if name == "fig5.png":
            # The +x arrow (dark blue) and the force wedge and couple (dark red) are there.
            blue = sum(1 for row in rows for r, g, b, a in row if b > r + 60 and b > 90)
            red = sum(1 for row in rows for r, g, b, a in row if r > b + 60 and r > 90)
            check(blue > 200, f"fig5.png: {blue} blue pixels (the displacement arrow)")
            check(red > 200, f"fig5.png: {red} red pixels (the forces)")
        print(f"{name}: {w}x{h}, {share:.1%} ink")


def docs(args):
    """docs/NAME.svg is the picture of examples/scenes/NAME.json; docs/fig5.svg must exist."""
    os.makedirs(args.out, exist_ok=True)
    check(os.path.exists(os.path.join(args.source, "docs", "fig5.svg")), "docs/fig5.svg missing")
    scenes = os.path.join(args.source, "examples", "scenes")
    for f in sorted(os.listdir(os.path.join(args.source, "docs"))):
        scene = os.path.join(scenes, f.replace(".svg", ".json"))
        if not f.endswith(".svg") or not os.path.exists(scene):
            continue
        out = os.path.join(args.out, f)
        draw_scene(args, scene, out)
        with open(out) as a, open(os.path.join(args.source, "docs", f)) as b:
            check(a.read() == b.read(),
                  f"docs/{f} is stale: run `polycone analyze examples/scenes/"
                  f"{f.replace('.svg', '.json')} --svg docs/{f}`")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--polycone", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--rsvg", default="")
    ap.add_argument("mode", choices=["structure", "render", "docs"])
    args = ap.parse_args()
    {"structure": structure, "render": render, "docs": docs}[args.mode](args)
    for f in FAILURES:
        print("FAIL:", f)
    print(f"{args.mode}: {len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
