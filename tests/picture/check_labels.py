#!/usr/bin/env python3
"""Label overlap in the planar pictures (issue 31): no two text boxes intersect, no
arrowhead covers a label, and every label lies inside the picture and inside the frame
(<rect>) of the panel that holds it.

The boxes are computed from the SVG's own geometry: each <text>'s x, y, font-size,
text-anchor and font-weight, with the advance widths of DejaVu Sans (the pictures' first
font; the table below, in em, from the font's published metrics, rounded up a little), its
ascent 0.76 em above the baseline and its descent 0.24 em below. An arrowhead is a filled
triangle path ("M a L b L c Z" with a fill colour), as svg_writer.cpp draws them.

  check_labels.py --polycone P --source S --out DIR        draws every planar example picture
                                                           (the examples and the README's
                                                           commands) and checks them
  check_labels.py --files a.svg b.svg ...                  checks the given pictures

Only the Python standard library is used.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"

# Advance widths of DejaVu Sans, in em.
_W = {}
for chars, w in (("il.,:;'|!", 0.28), ("jI", 0.30), ("ftr ()[]{}/\\·", 0.40),
                 ("s*\"", 0.53), ("czJ", 0.56), ("kvxyL-", 0.60), ("ε", 0.56),
                 ("abdeghnopquθ0123456789?$_#FTYPS", 0.64), ("EZBKXV", 0.70),
                 ("ACR", 0.71), ("UHND", 0.77), ("GOQ", 0.79), ("w", 0.82), ("M", 0.87),
                 ("m", 0.98), ("W", 0.99), ("+=<>≤≥±−≈~×^", 0.84), ("%", 0.95), ("&", 0.78),
                 ("@", 1.0), ("…", 1.0), ("→", 0.84)):
    for ch in chars:
        _W[ch] = w
ASCENT, DESCENT = 0.76, 0.24


def text_width(s, size, bold=False):
    w = sum(_W.get(ch, 0.66) for ch in s) * size
    return w * (1.1 if bold else 1.0)


def floats(s):
    return [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", s)]


class Box:
    def __init__(self, x0, y0, x1, y1, what):
        self.x0, self.y0, self.x1, self.y1, self.what = x0, y0, x1, y1, what

    def meets(self, o, slack=0.5):
        return (self.x0 < o.x1 - slack and o.x0 < self.x1 - slack and
                self.y0 < o.y1 - slack and o.y0 < self.y1 - slack)

    def inside(self, o, slack=0.5):
        return (self.x0 >= o.x0 - slack and self.x1 <= o.x1 + slack and
                self.y0 >= o.y0 - slack and self.y1 <= o.y1 + slack)

    def __repr__(self):
        return f"{self.what} [{self.x0:.0f},{self.y0:.0f} .. {self.x1:.0f},{self.y1:.0f}]"


def text_box(t):
    s = "".join(t.itertext())
    size = float(t.get("font-size", "16"))
    x, y = float(t.get("x", "0")), float(t.get("y", "0"))
    w = text_width(s, size, t.get("font-weight") == "bold")
    anchor = t.get("text-anchor", "start")
    x0 = x if anchor == "start" else x - w if anchor == "end" else x - w / 2
    # Leading spaces of an indented line hold no ink.
    lead = len(s) - len(s.lstrip(" "))
    x0 += text_width(" " * lead, size) if anchor == "start" else 0
    return Box(x0, y - ASCENT * size, x0 + w, y + DESCENT * size, repr(s))


def triangle_meets_box(tri, b):
    """Separating axes: the box's two axes and the triangle's three edge normals."""
    corners = [(b.x0, b.y0), (b.x1, b.y0), (b.x1, b.y1), (b.x0, b.y1)]
    if max(p[0] for p in tri) <= b.x0 or min(p[0] for p in tri) >= b.x1:
        return False
    if max(p[1] for p in tri) <= b.y0 or min(p[1] for p in tri) >= b.y1:
        return False
    for i in range(3):
        (ax, ay), (bx, by) = tri[i], tri[(i + 1) % 3]
        nx, ny = ay - by, bx - ax
        pt = [nx * p[0] + ny * p[1] for p in tri]
        pb = [nx * p[0] + ny * p[1] for p in corners]
        if max(pt) <= min(pb) + 1e-9 or max(pb) <= min(pt) + 1e-9:
            return False
    return True


def arrowheads(root):
    out = []
    for p in root.iter(SVG + "path"):
        fill = p.get("fill", "")
        if not fill or fill == "none" or fill.startswith("url("):
            continue
        d = p.get("d", "")
        if not re.fullmatch(r"M[^MLZ]+ L[^MLZ]+ L[^MLZ]+ Z", d.strip()):
            continue
        v = floats(d)
        tri = [(v[0], v[1]), (v[2], v[3]), (v[4], v[5])]
        # A head is small; a triangular part or wedge is not one.
        if max(abs(a[0] - b[0]) + abs(a[1] - b[1]) for a in tri for b in tri) <= 40:
            out.append(tri)
    return out


# The groups whose strokes are glyphs a label must keep off: the rotation arcs and the
# translation arrows, the normals, the friction cones, the couples and the force wedge, a
# grasp's fingers, a spatial step's arrow and a planar step's.
GLYPHS = ("displacement-ray", "displacement-line", "normal", "friction-cone", "force-couple",
          "force-wedge", "translation-cone", "finger", "motion", "direction-arrow")


def glyph_segments(root):
    out = []

    def walk(e, inside):
        cls = e.get("class", "").split()
        inside = inside or any(c in GLYPHS for c in cls)
        if inside and e.tag == SVG + "path":
            pts = [tuple(floats(m)) for m in re.findall(r"[ML]([^MLZ]+)", e.get("d", ""))]
            pts = [p for p in pts if len(p) == 2]
            if e.get("d", "").strip().endswith("Z") and pts:
                pts.append(pts[0])
            out.extend((a, b, cls or ["path"]) for a, b in zip(pts, pts[1:]))
        for c in e:
            walk(c, inside)
    walk(root, False)
    return out


def segment_meets_box(a, b, box, slack=1.0):
    """Liang-Barsky: does the segment a-b cross the box shrunk by `slack`?"""
    x0, y0, x1, y1 = box.x0 + slack, box.y0 + slack, box.x1 - slack, box.y1 - slack
    t0, t1 = 0.0, 1.0
    dx, dy = b[0] - a[0], b[1] - a[1]
    for p, q in ((-dx, a[0] - x0), (dx, x1 - a[0]), (-dy, a[1] - y0), (dy, y1 - a[1])):
        if p == 0:
            if q < 0:
                return False
        else:
            t = q / p
            if p < 0:
                t0 = max(t0, t)
            else:
                t1 = min(t1, t)
            if t0 > t1:
                return False
    return True


def frames(root):
    """The frame boxes of a picture: <rect fill="none"> with a stroke (panels and frames)."""
    out = []
    for r in root.iter(SVG + "rect"):
        if r.get("fill") == "none" and r.get("stroke") and r.get("width"):
            x, y = float(r.get("x", "0")), float(r.get("y", "0"))
            out.append(Box(x, y, x + float(r.get("width")), y + float(r.get("height")), "frame"))
    return out


def check_picture(path):
    """The list of problems of one picture (empty: none)."""
    root = ET.parse(path).getroot()
    name = os.path.basename(path)
    width, height = float(root.get("width")), float(root.get("height"))
    page = Box(0, 0, width, height, "the picture")
    texts = [t for t in root.iter(SVG + "text") if "".join(t.itertext()).strip()]
    boxes = [text_box(t) for t in texts]
    problems = []
    for i, a in enumerate(boxes):
        if not a.inside(page):
            problems.append(f"{name}: {a} outside the picture {width:.0f}x{height:.0f}")
        for b in boxes[i + 1:]:
            if a.meets(b):
                problems.append(f"{name}: {a} meets {b}")
    for tri in arrowheads(root):
        for b in boxes:
            if triangle_meets_box(tri, b):
                problems.append(f"{name}: an arrowhead at ({tri[0][0]:.0f}, {tri[0][1]:.0f}) "
                                f"covers {b}")
    segs = glyph_segments(root)
    for b in boxes:
        hit = next((s for s in segs if segment_meets_box(s[0], s[1], b)), None)
        if hit:
            problems.append(f"{name}: a glyph's stroke ({hit[0][0]:.0f}, {hit[0][1]:.0f})-"
                            f"({hit[1][0]:.0f}, {hit[1][1]:.0f}) crosses {b}")
    # A label that starts inside a frame must end inside it (the puzzle's clipped "righ").
    fr = frames(root)
    for b in boxes:
        for f in fr:
            x, y = (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2
            if f.x0 <= b.x0 <= f.x1 and f.y0 <= y <= f.y1 and not b.inside(f):
                problems.append(f"{name}: {b} crosses the border of its frame {f}")
    return problems


def planar_pictures(polycone, source, out):
    """Draws every planar picture of the examples and the README; returns their paths."""
    ex = os.path.join(source, "examples")
    jobs = []
    for sub in ("scenes", "geometry", "quality"):
        d = os.path.join(ex, sub)
        for f in sorted(os.listdir(d)):
            if not f.endswith(".json"):
                continue
            with open(os.path.join(d, f)) as fh:
                doc = json.load(fh)
            if doc.get("space") == "planar" and "candidates" not in doc:
                jobs.append((f"{sub}_{f[:-5]}", ["analyze", os.path.join(d, f)]))
    d = os.path.join(ex, "assembly")
    for f in sorted(os.listdir(d)):
        if f.endswith(".json"):
            with open(os.path.join(d, f)) as fh:
                if json.load(fh).get("space", "planar") == "planar":
                    jobs.append((f"assembly_{f[:-5]}", ["assembly", os.path.join(d, f)]))
    syn = os.path.join(ex, "synthesis")
    jobs.append(("synth_hexagon_friction", ["synth", "grasp", os.path.join(
        syn, "hexagon_friction.json"), "--fingers", "3"]))
    jobs.append(("synth_hexagon_friction_best4", ["synth", "grasp", os.path.join(
        syn, "hexagon_friction.json"), "--fingers", "3", "--best", "4"]))
    jobs.append(("synth_hexagon_friction_regions", ["synth", "grasp", os.path.join(
        syn, "hexagon_friction.json"), "--fingers", "3", "--best", "4", "--regions"]))
    jobs.append(("synth_fixture_l_plate", ["synth", "fixture", os.path.join(
        syn, "fixture_l_plate.json"), "--lattice", "1", "--locator-radius", "1/4"]))
    for f in sorted(os.listdir(os.path.join(ex, "data"))):
        jobs.append((f"plot_{f.replace('.', '_')}", ["plot", os.path.join(ex, "data", f)]))
    os.makedirs(out, exist_ok=True)
    paths, problems = [], []
    for name, cmd in jobs:
        svg = os.path.join(out, name + ".svg")
        p = subprocess.run([polycone] + cmd + ["--svg", svg], capture_output=True, text=True)
        if p.returncode != 0 or not os.path.exists(svg):
            problems.append(f"{' '.join(cmd)} --svg: exit {p.returncode}: {p.stderr.strip()}")
        else:
            paths.append(svg)
    for f in sorted(os.listdir(os.path.join(source, "docs"))):
        if f.endswith(".svg"):
            paths.append(os.path.join(source, "docs", f))
    return paths, problems


def self_test():
    """The checker itself finds what it must (two texts on top of each other, a head on a
    label, a label past its frame, a rotation arc through a label) and passes a clean
    picture."""
    t = '<text x="{}" y="{}" font-size="14">{}</text>'
    bad = [t.format(10, 20, "left finger") + t.format(60, 24, "R1"),
           t.format(10, 20, "right") + '<path d="M30 15 L22 10 L22 20 Z" fill="#000"/>',
           '<rect x="0" y="0" width="40" height="50" fill="none" stroke="#bbb"/>' +
           t.format(20, 20, "right"),
           '<g class="displacement-ray"><path d="M5 15 L60 15" stroke="#000" fill="none"/></g>' +
           t.format(10, 20, "groove 4")]
    good = t.format(10, 20, "left finger") + t.format(10, 44, "R1") + \
        '<path d="M150 15 L142 10 L142 20 Z" fill="#000"/>'
    tmp = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"check_labels_{os.getpid()}.svg")
    ok = True
    for body, want in [(b, True) for b in bad] + [(good, False)]:
        with open(tmp, "w") as fh:
            fh.write('<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100">' + body +
                     "</svg>")
        found = check_picture(tmp)
        if bool(found) != want:
            print(f"FAIL: self-test: {body}: {found or 'no problem found'}")
            ok = False
    os.remove(tmp)
    return ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--polycone")
    ap.add_argument("--source")
    ap.add_argument("--out")
    ap.add_argument("--files", nargs="*", default=[])
    args = ap.parse_args()
    failures = [] if self_test() else ["the checker's self-test"]
    paths = list(args.files)
    if args.polycone:
        drawn, problems = planar_pictures(args.polycone, args.source, args.out)
        paths += drawn
        failures += problems
    for p in paths:
        failures += check_picture(p)
    for f in failures:
        print("FAIL:", f)
    print(f"labels: {len(paths)} pictures, {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
