#!/usr/bin/env python3
"""Writes the assembly corpus of issue 28: real-looking parts as OBJ meshes and assembly files.

  python3 scripts/make-corpus.py OUTDIR [--only NAME ...] [--segments N ...] [--rotate W,X,Y,Z]

NAME is one of (default: all of them but `boxes` and `bad`):

  peg-blind, peg-through  a round peg (a prism of a regular n-gon) in a blind / a through hole
                          of the same n-gon, n from --segments (default 48 256 1024)
  shaft-bearing           a shaft with a shoulder in a bearing (a tube)
  gears                   two gears meshing on two shafts in a housing, with a lid
  burr3                   a three-piece burr held by its z stick: no piece alone comes out,
                          the other two together do
  burr6                   a six-piece burr of notched 2x2x6 sticks whose key slides out first
  bracket                 an L bracket with filleted edges, its tongue in a slot of a plate
  sphere                  a noisy scan-like sphere of 10,000 triangles resting on a plate
  boxes                   two boxes of 101,568 triangles each, one on the other (benchmark)
  bad                     four bad meshes (open, non-manifold edge, inverted, self-intersecting)

Everything is deterministic and exact: coordinates lie on a grid of 1e-6 (the n-gons' corners
are cos and sin rounded to it, and the polygons checked strictly convex exactly), written as
exact decimals, so that a peg and its hole share the very same n-gon and touch along the
wall. Each mesh is checked closed and consistently oriented (every directed edge once, its
reverse once) before it is written; the burrs are checked by a voxel sweep test along the six
axis directions (see check_burr). --rotate applies the rotation of the quaternion
(W, X, Y, Z) to every coordinate (W^2 + X^2 + Y^2 + Z^2 must be 2^a 5^b, so that the rotated
coordinates are exact decimals too), for the invariance tests.

Faces are written counter-clockwise seen from outside; curved or holed faces are written as
several coplanar polygons (triangles, convex quads), which polycone merges back into one face.
"""
import argparse
import json
import math
import os
import sys
from fractions import Fraction

G = 10**6  # grid units per unit length: coordinates are integers of 1e-6


def sround(x):
    """x rounded to the nearest integer, halves away from zero (symmetric about 0)."""
    r = math.floor(abs(x) + 0.5)
    return r if x >= 0 else -r


def units(x):
    """A length given in units (an int, or a decimal string) as grid integers, exactly."""
    f = Fraction(x) * G
    assert f.denominator == 1, x
    return int(f)


def decimal(v):
    """The exact decimal text of v / G (v an int or a Fraction whose denominator is 2^a 5^b)."""
    f = Fraction(v) / G
    k = 0
    while (f * 10**k).denominator != 1:
        k += 1
        assert k < 40, v
    n = int(f * 10**k)
    sign = "-" if n < 0 else ""
    s = str(abs(n)).rjust(k + 1, "0")
    if k == 0:
        return sign + s
    whole, frac = s[:-k], s[-k:].rstrip("0")
    return sign + whole + ("." + frac if frac else "")


# ----------------------------------------------------------------------------------------
# Planar helpers (integer coordinates)


def orient(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def ngon(n, radius, phase=0.0, centre=(0, 0)):
    """A regular n-gon of the given radius (grid units) about centre, counter-clockwise, its
    corners rounded to the grid; checked strictly convex, exactly."""
    pts = [(centre[0] + sround(radius * math.cos(phase + 2 * math.pi * k / n)),
            centre[1] + sround(radius * math.sin(phase + 2 * math.pi * k / n))) for k in range(n)]
    for k in range(n):
        assert orient(pts[k], pts[(k + 1) % n], pts[(k + 2) % n]) > 0, "n-gon not convex"
    return pts


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def zipper(outer, inner, centre):
    """Triangles (counter-clockwise) tiling the ring between two counter-clockwise loops
    around centre, inner inside outer: the loops' vertices merged by angle about centre,
    a step along the other loop where the angle's choice would give a triangle that is not
    counter-clockwise. Every triangle is positively oriented and the boundary of their sum is
    the two loops, so they tile the ring (the covering degree is the winding number: 1 in the
    ring, 0 in the hole and outside)."""
    def ang(p):
        return math.atan2(p[1] - centre[1], p[0] - centre[0])

    def unrolled(loop):
        s = min(range(len(loop)), key=lambda i: ang(loop[i]) % (2 * math.pi))
        seq = loop[s:] + loop[:s]
        a = [ang(p) % (2 * math.pi) for p in seq]
        for i in range(1, len(a)):
            while a[i] < a[i - 1]:
                a[i] += 2 * math.pi
        return seq + [seq[0]], a + [a[0] + 2 * math.pi]

    o, oa = unrolled(outer)
    i, ia = unrolled(inner)
    tris = []
    a = b = 0
    while a < len(outer) or b < len(inner):
        step_outer = (o[a], o[a + 1], i[b]) if a < len(outer) else None
        step_inner = (o[a], i[b + 1], i[b]) if b < len(inner) else None
        ok_outer = step_outer is not None and orient(*step_outer) > 0
        ok_inner = step_inner is not None and orient(*step_inner) > 0
        assert ok_outer or ok_inner, "no counter-clockwise ring triangle"
        if ok_outer and (not ok_inner or oa[a + 1] <= ia[b + 1]):
            tris.append(list(step_outer))
            a += 1
        else:
            tris.append(list(step_inner))
            b += 1
    return tris


def ear_clip(poly):
    """Triangles of a simple counter-clockwise polygon (exact ear clipping)."""
    idx = list(range(len(poly)))
    tris = []

    def inside(p, a, b, c):
        return orient(a, b, p) >= 0 and orient(b, c, p) >= 0 and orient(c, a, p) >= 0

    while len(idx) > 3:
        for k in range(len(idx)):
            a, b, c = poly[idx[k - 1]], poly[idx[k]], poly[idx[(k + 1) % len(idx)]]
            if orient(a, b, c) <= 0:
                continue
            if any(inside(poly[j], a, b, c) for j in idx if poly[j] not in (a, b, c)):
                continue
            tris.append([a, b, c])
            del idx[k]
            break
        else:
            raise AssertionError("no ear: the polygon is not simple")
    tris.append([poly[j] for j in idx])
    return tris


def convex(poly):
    n = len(poly)
    return all(orient(poly[k], poly[(k + 1) % n], poly[(k + 2) % n]) > 0 for k in range(n))


def tiles_of(poly):
    return [poly] if convex(poly) else ear_clip(poly)


def sat_disjoint(p, q):
    """Interiors of convex counter-clockwise polygons p and q disjoint (separating axis)."""
    for poly in (p, q):
        for k in range(len(poly)):
            a, b = poly[k], poly[(k + 1) % len(poly)]
            n = (b[1] - a[1], a[0] - b[0])  # outward
            pm = max(n[0] * x + n[1] * y for x, y in poly)
            other = q if poly is p else p
            if min(n[0] * x + n[1] * y for x, y in other) >= pm:
                return True
    return False


def fan(poly, centre):
    """The triangles (centre, v_k, v_k+1) of a polygon star-shaped about centre, checked."""
    tris = [[centre, poly[k], poly[(k + 1) % len(poly)]] for k in range(len(poly))]
    assert all(orient(*t) > 0 for t in tris), "not star-shaped about its centre"
    return tris


# ----------------------------------------------------------------------------------------
# Meshes


class Mesh:
    def __init__(self, name):
        self.name = name
        self.vertices = []
        self.index = {}
        self.faces = []

    def vertex(self, p):
        p = tuple(p)
        if p not in self.index:
            self.index[p] = len(self.vertices)
            self.vertices.append(p)
        return self.index[p]

    def face(self, pts):
        self.faces.append([self.vertex(p) for p in pts])

    def cap(self, tiles, z, up):
        for t in tiles:
            pts = [(x, y, z) for x, y in t]
            self.face(pts if up else pts[::-1])

    def walls(self, loop, z0, z1, outward=True):
        for k in range(len(loop)):
            a, b = loop[k], loop[(k + 1) % len(loop)]
            q = [(a[0], a[1], z0), (b[0], b[1], z0), (b[0], b[1], z1), (a[0], a[1], z1)]
            self.face(q if outward else q[::-1])

    def check(self):
        """Closed, consistently oriented, no T-junction: each directed edge once, its reverse
        once; every face planar with a nonzero normal."""
        edges = {}
        for f in self.faces:
            for k in range(len(f)):
                e = (f[k], f[(k + 1) % len(f)])
                assert e not in edges, "%s: edge %s twice the same way" % (self.name, e)
                edges[e] = True
        for (a, b) in edges:
            assert (b, a) in edges, "%s: edge %d-%d has no twin" % (self.name, a, b)
        for f in self.faces:
            p = [self.vertices[i] for i in f]
            n = newell(p)
            assert n != (0, 0, 0), self.name
            d0 = dot(n, p[0])
            assert all(dot(n, x) == d0 for x in p), "%s: a face is not planar" % self.name

    def write(self, path, rotation=None):
        self.check()
        with open(path, "w") as out:
            out.write("# %s: written by scripts/make-corpus.py (%d vertices, %d faces)\n"
                      % (self.name, len(self.vertices), len(self.faces)))
            for p in self.vertices:
                if rotation:
                    p = rotate(rotation, p)
                out.write("v %s %s %s\n" % tuple(decimal(c) for c in p))
            for f in self.faces:
                out.write("f " + " ".join(str(i + 1) for i in f) + "\n")


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def newell(p):
    n = [0, 0, 0]
    for k in range(len(p)):
        a, b = p[k], p[(k + 1) % len(p)]
        n[0] += (a[1] - b[1]) * (a[2] + b[2])
        n[1] += (a[2] - b[2]) * (a[0] + b[0])
        n[2] += (a[0] - b[0]) * (a[1] + b[1])
    return tuple(n)


def rotation_matrix(q):
    w, x, y, z = q
    n = w * w + x * x + y * y + z * z
    m = n
    while m % 2 == 0:
        m //= 2
    while m % 5 == 0:
        m //= 5
    if m != 1:
        sys.exit("make-corpus.py: --rotate: |q|^2 = %d is not 2^a 5^b: the rotated "
                 "coordinates would not be decimals" % n)
    r = [[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]]
    return [[Fraction(c, n) for c in row] for row in r]


def rotate(r, p):
    return tuple(sum(r[i][j] * p[j] for j in range(3)) for i in range(3))


def prism(name, outer, z0, z1, holes=(), tiles=None):
    """The prism over a polygon (with holes, given with the tiles of its region) from z0 to z1."""
    m = Mesh(name)
    tiles = tiles if tiles is not None else tiles_of(outer)
    m.cap(tiles, z0, False)
    m.cap(tiles, z1, True)
    m.walls(outer, z0, z1)
    for h in holes:
        m.walls(h, z0, z1, outward=False)
    return m


def block_with_hole(name, outer, hole, centre, z_bottom, z_top, z_floor=None):
    """A block over the convex polygon `outer` with the convex `hole` cut from its top down to
    z_floor (a blind hole), or through it when z_floor is None."""
    m = Mesh(name)
    ring = zipper(outer, hole, centre)
    m.cap(ring, z_top, True)
    if z_floor is None:
        m.cap(ring, z_bottom, False)
        m.walls(outer, z_bottom, z_top)
        m.walls(hole, z_bottom, z_top, outward=False)
    else:
        m.cap([outer], z_bottom, False)
        m.walls(outer, z_bottom, z_top)
        m.walls(hole, z_floor, z_top, outward=False)
        m.cap([hole], z_floor, True)
    return m


def stack(name, layers, centre):
    """A solid of stacked prisms [(convex polygon, z0, z1), ...], bottom up, each polygon
    inside or around the next and all around centre (a stepped shaft, a lid with a plug)."""
    m = Mesh(name)
    m.cap([layers[0][0]], layers[0][1], False)
    for k, (poly, z0, z1) in enumerate(layers):
        m.walls(poly, z0, z1)
        if k + 1 < len(layers):
            nxt = layers[k + 1][0]
            assert layers[k + 1][1] == z1
            if area2(nxt) > area2(poly):
                m.cap(zipper(nxt, poly, centre), z1, False)   # a shoulder's underside
            else:
                m.cap(zipper(poly, nxt, centre), z1, True)    # a step up
    m.cap([layers[-1][0]], layers[-1][2], True)
    return m


def area2(poly):
    return sum(poly[k][0] * poly[(k + 1) % len(poly)][1] - poly[(k + 1) % len(poly)][0] * poly[k][1]
               for k in range(len(poly)))


def box(name, lo, hi):
    return prism(name, rect(lo[0], lo[1], hi[0], hi[1]), lo[2], hi[2])


def assembly(name, parts, tolerance=None):
    doc = {"polycone": 1, "name": name, "space": "spatial", "parts": parts}
    if tolerance is not None:
        doc["tolerance"] = tolerance
    return doc


class Out:
    """Writes the meshes and the assembly files of one run into a folder."""

    def __init__(self, folder, rotation):
        self.folder = folder
        self.rotation = rotation
        os.makedirs(folder, exist_ok=True)

    def mesh(self, m):
        path = m.name + ".obj"
        m.write(os.path.join(self.folder, path), self.rotation)
        return path

    def assembly(self, file, doc):
        with open(os.path.join(self.folder, file + ".json"), "w") as out:
            out.write(json_text(doc))


def json_text(doc):
    """The assembly file, one part a line."""
    head = {k: v for k, v in doc.items() if k != "parts"}
    text = json.dumps(head, indent=2)[:-2] + ',\n  "parts": [\n'
    text += ",\n".join("    " + json.dumps(p) for p in doc["parts"])
    return text + "\n  ]\n}\n"


# ----------------------------------------------------------------------------------------
# The corpus


def peg(out, n, through):
    """A round peg in a hole of the same n-gon (radius 1) in a block [-2, 2]^2 x [-1, 2].

    Blind: the hole goes down to z = 0 and the peg [0, 3] rests on its floor.  Through: the
    hole goes through and the peg [-2, 3] sticks out at both ends."""
    hole = ngon(n, G)
    kind = "through" if through else "blind"
    block = block_with_hole("block-%s-%d" % (kind, n), rect(-2 * G, -2 * G, 2 * G, 2 * G), hole,
                            (0, 0), -G, 2 * G, None if through else 0)
    pegm = prism("peg-%s-%d" % (kind, n), hole, -2 * G if through else 0, 3 * G)
    out.assembly("peg-%s-%d" % (kind, n), assembly(
        "a round peg in a %s hole, both the same %d-gon" % (kind, n),
        [{"name": "block", "fixed": True, "mesh": out.mesh(block)},
         {"name": "peg", "mesh": out.mesh(pegm)}]))


def shaft_bearing(out):
    """A bearing (a tube, fixed) and a shaft through its bore with a shoulder resting on its
    top face: the shaft leaves upwards only."""
    n = 48
    bore = ngon(n, G)
    tube = block_with_hole("bearing", ngon(n, units("2.5"), math.pi / n), bore, (0, 0), 0, 2 * G)
    shaft = stack("shaft", [(bore, -G, 2 * G), (ngon(n, units("1.5")), 2 * G, units("2.5")),
                            (bore, units("2.5"), 4 * G)], (0, 0))
    out.assembly("shaft-bearing", assembly(
        "a shaft with a shoulder in a bearing", [
            {"name": "bearing", "fixed": True, "mesh": out.mesh(tube)},
            {"name": "shaft", "mesh": out.mesh(shaft)}]))


def gear_outline(teeth, root, tip, centre, tooth_at):
    """A gear's outline (counter-clockwise): `teeth` trapezoidal teeth between the radii root
    and tip, a tooth centred at angle tooth_at (0 or pi); each tooth 55% of the pitch wide at
    the root, 30% at the tip. Mirror-symmetric about the x axis exactly (a corner at angle -t
    is the mirror of the one at t), so that the gears' faces meet exactly. Also the root
    polygon (its convex hub) and the teeth (convex quadrilaterals)."""
    pitch = 2 * math.pi / teeth
    ar, at = 0.55 * pitch / 2, 0.30 * pitch / 2

    def corner(t, r):
        t = math.remainder(t, 2 * math.pi)
        x, y = sround(r * math.cos(abs(t))), sround(r * math.sin(abs(t)))
        return (centre[0] + x, centre[1] + (y if t >= 0 else -y))

    outline, hub, tooth_quads = [], [], []
    for k in range(teeth):
        c = tooth_at + k * pitch
        q = [corner(c - ar, root), corner(c - at, tip), corner(c + at, tip), corner(c + ar, root)]
        outline += q
        hub += [q[0], q[3]]
        tooth_quads.append(q)
    return outline, hub, tooth_quads


def gear_mesh(name, teeth, root, tip, centre, tooth_at, bore, z0, z1):
    outline, hub, quads = gear_outline(teeth, root, tip, centre, tooth_at)
    assert convex(hub) and all(convex(q) for q in quads)
    tiles = zipper(hub, bore, centre) + quads
    return prism(name, outline, z0, z1, holes=[bore], tiles=tiles), outline


def gears(out):
    """A housing (a box with a pocket, fixed) holding two shafts in blind holes in its floor,
    a gear on each (12 and 18 teeth, meshing: a tooth of B sits in a gap of A, its tip face on
    A's root face), each gear resting on its shaft's collar, and a lid whose plug fits the
    pocket's mouth. The shafts' collars sit on the floor."""
    ra, rb = 2 * G, 3 * G                    # root radii; tips 1/2 further out
    # A's teeth at pi/12 + k pi/6 leave a gap at angle 0, whose root face is at the x of its
    # first tooth's first root corner; B's tooth at angle pi has its tip face there:
    _, _, quads_a = gear_outline(12, ra, ra + G // 2, (0, 0), math.pi / 12)
    root_x = quads_a[0][0][0]
    _, _, quads_b0 = gear_outline(18, rb, rb + G // 2, (0, 0), math.pi)
    tip_x = -quads_b0[0][1][0]                                 # B's tip face at x = -tip_x
    d = root_x + tip_x                                         # B's centre (d, 0)
    ca, cb = (0, 0), (d, 0)
    r_shaft, r_collar = G // 2, units("0.8")
    z_floor, z_hole, z_collar, z_gear, z_shaft = G, G // 2, units("1.3"), units("2.3"), units("2.8")
    z_top, z_lid = units("3.5"), 4 * G
    bore_a, bore_b = ngon(24, r_shaft, 0, ca), ngon(24, r_shaft, 0, cb)
    gear_a, outline_a = gear_mesh("gear-a", 12, ra, ra + G // 2, ca, math.pi / 12, bore_a,
                                  z_collar, z_gear)
    gear_b, outline_b = gear_mesh("gear-b", 18, rb, rb + G // 2, cb, math.pi, bore_b,
                                  z_collar, z_gear)
    # The gears touch but do not overlap: their outlines' fans, pairwise, exactly.
    fa, fb = fan(outline_a, ca), fan(outline_b, cb)
    assert all(sat_disjoint(s, t) for s in fa for t in fb), "the gears overlap"
    shaft_a = stack("shaft-a", [(bore_a, z_hole, z_floor), (ngon(24, r_collar, 0, ca), z_floor,
                                 z_collar), (bore_a, z_collar, z_shaft)], ca)
    shaft_b = stack("shaft-b", [(bore_b, z_hole, z_floor), (ngon(24, r_collar, 0, cb), z_floor,
                                 z_collar), (bore_b, z_collar, z_shaft)], cb)
    # The housing: outside [-4, 10.5] x [-5, 5] x [0, 3.5], the pocket [-3, 9.5] x [-4, 4] down
    # to the floor at z = 1, its floor cut at x = 2.5 into two rings around the shafts' holes.
    x0, x1, xs, y0 = -3 * G, units("9.5"), units("2.5"), 4 * G
    assert d + rb + G // 2 < x1 and -(ra + G // 2) > x0 and rb + G // 2 < y0
    outer = rect(-4 * G, -5 * G, units("10.5"), 5 * G)
    mouth = [(x0, -y0), (xs, -y0), (x1, -y0), (x1, y0), (xs, y0), (x0, y0)]
    h = Mesh("housing")
    h.cap([outer], 0, False)
    h.walls(outer, 0, z_top)
    h.cap(zipper(outer, mouth, (xs, 0)), z_top, True)
    h.walls(mouth, z_floor, z_top, outward=False)
    h.cap(zipper(rect(x0, -y0, xs, y0), bore_a, ca), z_floor, True)
    h.cap(zipper(rect(xs, -y0, x1, y0), bore_b, cb), z_floor, True)
    for bore in (bore_a, bore_b):
        h.walls(bore, z_hole, z_floor, outward=False)
        h.cap([bore], z_hole, True)
    lid = stack("lid", [(rect(x0, -y0, x1, y0), 3 * G, z_top), (outer, z_top, z_lid)], (xs, 0))
    out.assembly("gears", assembly(
        "a gear pair on two shafts in a housing with a lid", [
            {"name": "housing", "fixed": True, "mesh": out.mesh(h)},
            {"name": "lid", "mesh": out.mesh(lid)},
            {"name": "gear A", "mesh": out.mesh(gear_a)},
            {"name": "gear B", "mesh": out.mesh(gear_b)},
            {"name": "shaft A", "mesh": out.mesh(shaft_a)},
            {"name": "shaft B", "mesh": out.mesh(shaft_b)}]))


# --- voxel burrs: unit cubes [i, i+1] x [j, j+1] x [k, k+1] ---------------------------------

AXES = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]


def add3(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def stick(axis, a, b):
    """A 2x2x6 stick along `axis` (0 x, 1 y, 2 z) through the cells a x b across it."""
    cells = set()
    for t in range(-3, 3):
        for u in a:
            for w in b:
                cells.add((t, u, w) if axis == 0 else (u, t, w) if axis == 1 else (u, w, t))
    return cells


def voxel_mesh(name, cells, size=G):
    """The boundary of a union of unit cubes, as unit squares (outward)."""
    m = Mesh(name)
    for c in sorted(cells):
        for d in AXES:
            if add3(c, d) in cells:
                continue
            a = next(i for i in range(3) if d[i] != 0)
            u, v = (a + 1) % 3, (a + 2) % 3   # e_u x e_v = e_a
            corner = list(c)
            if d[a] > 0:
                corner[a] += 1
            quad = []
            for du, dv in [(0, 0), (1, 0), (1, 1), (0, 1)]:
                p = list(corner)
                p[u] += du
                p[v] += dv
                quad.append(tuple(x * size for x in p))
            m.face(quad if d[a] > 0 else quad[::-1])
    return m


def face_connected(cells):
    cells = set(cells)
    start = next(iter(cells))
    seen, todo = {start}, [start]
    while todo:
        c = todo.pop()
        for d in AXES:
            e = add3(c, d)
            if e in cells and e not in seen:
                seen.add(e)
                todo.append(e)
    return len(seen) == len(cells)


def well_composed(cells):
    """No two cubes of the piece meet only along an edge or at a corner without a face path
    around it: in every 2x2x2 block the full and the empty cells are each face-connected (so
    that the surface is a manifold)."""
    xs = range(min(c[0] for c in cells), max(c[0] for c in cells) + 2)
    ys = range(min(c[1] for c in cells), max(c[1] for c in cells) + 2)
    zs = range(min(c[2] for c in cells), max(c[2] for c in cells) + 2)
    for x in xs:
        for y in ys:
            for z in zs:
                block = [(x - 1 + i, y - 1 + j, z - 1 + k) for i in (0, 1) for j in (0, 1)
                         for k in (0, 1)]
                for group in ([c for c in block if c in cells], [c for c in block if c not in cells]):
                    if group and not face_connected(group):
                        return False
    return True


def sweep_free(s, t, d):
    """Cells s translated along the axis direction d to infinity never meet the interior of
    cells t: for unit cubes, exactly when no cell of t is a cell of s moved k d, k >= 1."""
    reach = max(abs(x) for c in s | t for x in c) * 2 + 2
    for c in s:
        p = c
        for _ in range(reach):
            p = add3(p, d)
            if p in t:
                return False
    return True


def stuck(s, t):
    """Cells s cannot leave cells t by any translation: the face contacts allow translations
    along one axis at most (in both senses at most), and along it the sweep is blocked.
    None when the contacts leave a wider cone (not decided here)."""
    normals = {d for c in s for d in AXES if add3(c, d) in t}
    open_axes = [a for a in range(3)
                 if not (tuple(int(i == a) for i in range(3)) in normals
                         and tuple(-int(i == a) for i in range(3)) in normals)]
    if any(sweep_free(s, t, d) for d in AXES):
        return False
    return True if len(open_axes) <= 1 else None


def free_axes(s, t):
    return [d for d in AXES if sweep_free(s, t, d)]


def check_burr(name, pieces, fixed, singles_stuck, first):
    """The burr's design, checked by voxel sweeps along the six axis directions: every piece
    one face-connected, well-composed body; the pieces disjoint; each of singles_stuck
    provably unable to leave the rest (stuck()); `first` (a set of pieces) free along some
    axis; and, from there, a complete disassembly by single translations along axes (greedy:
    a removable set stays removable when the others shrink). Returns the axis directions
    along which `first` leaves and the number of steps."""
    cells = [c for p in pieces.values() for c in p]
    assert len(cells) == len(set(cells)), "%s: pieces overlap" % name
    for p, c in pieces.items():
        assert face_connected(c) and well_composed(c), "%s: piece %s" % (name, p)
    everything = set(cells)
    for p in singles_stuck:
        assert stuck(pieces[p], everything - pieces[p]) is True, "%s: %s can move" % (name, p)
    s = set().union(*(pieces[p] for p in first))
    dirs = free_axes(s, everything - s)
    assert dirs, "%s: %s cannot leave" % (name, first)

    def split(group):
        """Steps to take a group apart (None when stuck along the axes)."""
        movable = [p for p in group if p not in fixed]
        if len(group) <= 1 or not movable:
            return 0
        import itertools
        for k in range(1, len(group)):
            for sub in itertools.combinations(group, k):
                if any(p in fixed for p in sub):
                    continue
                rest = [p for p in group if p not in sub]
                a = set().union(*(pieces[p] for p in sub))
                b = set().union(*(pieces[p] for p in rest))
                if free_axes(a, b):
                    x, y = split(list(sub)), split(rest)
                    return None if x is None or y is None else 1 + x + y
        return None

    rest = [p for p in pieces if p not in first]
    tail = split(list(first)), split(rest)
    assert None not in tail, "%s: no complete disassembly after %s" % (name, first)
    return dirs, 1 + tail[0] + tail[1]


BURR3 = {  # three sticks of the six-piece burr's X1, Y1, Z1 places; the z stick is held
    "x stick": ("x", stick(0, (-1, 0), (0, 1)), [(-1, 0, 0), (-1, 0, 1), (0, -1, 0), (0, 0, 0),
                                                 (0, 0, 1), (1, -1, 0)]),
    "y stick": ("y", stick(1, (0, 1), (-1, 0)), [(0, 0, -1), (0, 1, -1), (0, 1, 0), (1, 0, 0)]),
    "z stick": ("z", stick(2, (-1, 0), (0, 1)), []),
}

# The six-piece burr: sticks along x (split in z), y (split in x), z (split in y), each 2x2x6,
# the key (x1) unnotched; the notches, cells taken from each stick, found by a search of
# assignments of the shared cells and checked by check_burr.
BURR6 = {
    "key": stick(0, (-1, 0), (0, 1)),
    "x2": stick(0, (-1, 0), (-2, -1)),
    "y1": stick(1, (0, 1), (-1, 0)),
    "y2": stick(1, (-2, -1), (-1, 0)),
    "z1": stick(2, (-1, 0), (0, 1)),
    "z2": stick(2, (-1, 0), (-2, -1)),
}
BURR6_NOTCHES = {
    "x2": [(-2, -1, -1), (-2, 0, -1), (-1, -1, -1), (-1, 0, -1), (0, -1, -2), (0, -1, -1),
           (1, -1, -1), (1, 0, -1)],
    "y1": [(0, -2, -1), (0, -2, 0), (0, -1, 0), (0, 0, -1), (0, 0, 0), (1, -1, 0), (1, 0, 0)],
    "y2": [(-2, -1, 0), (-2, 0, 0), (-1, -2, -1), (-1, -1, -1), (-1, -1, 0), (-1, 0, -1),
           (-1, 0, 0), (-1, 1, -1), (-1, 1, 0)],
    "z1": [(-1, 0, -2), (-1, 0, -1), (-1, 0, 0), (-1, 0, 1), (0, 0, -2), (0, 0, -1), (0, 0, 0),
           (0, 0, 1), (0, 1, -1), (0, 1, 0)],
    "z2": [(-1, -2, -1), (-1, -2, 0), (-1, -1, -2), (-1, -1, -1), (-1, -1, 0), (-1, -1, 1),
           (0, -1, -2), (0, -1, -1), (0, -1, 0), (0, -1, 1)],
}


def burr3_pieces():
    pieces = {}
    taken = {c for _, _, cs in BURR3.values() for c in cs}
    owner = {c: n for n, (_, _, cs) in BURR3.items() for c in cs}
    for n, (_, cells, _) in BURR3.items():
        pieces[n] = {c for c in cells if c not in taken or owner[c] == n}
    return pieces


def burr6_pieces():
    return {n: c - set(map(tuple, BURR6_NOTCHES.get(n, []))) for n, c in BURR6.items()}


def burr3(out):
    """Three notched 2x2x6 sticks crossing (x, y, z), the z stick held fixed: neither the x
    nor the y stick leaves alone; together they do; then they come apart."""
    pieces = burr3_pieces()
    dirs, steps = check_burr("burr3", pieces, {"z stick"}, ["x stick", "y stick"],
                             ["x stick", "y stick"])
    assert steps == 2
    parts = [{"name": "z stick", "fixed": True}, {"name": "x stick"}, {"name": "y stick"}]
    for p in parts:
        p["mesh"] = out.mesh(voxel_mesh("burr3-" + p["name"].split()[0], pieces[p["name"]]))
    out.assembly("burr3", assembly(
        "an interlocking three-piece burr held by its z stick", parts))
    return dirs


def burr6(out):
    """A six-piece burr: the key slides out first, then the rest comes apart, one translation
    a step (5 steps)."""
    pieces = burr6_pieces()
    dirs, steps = check_burr("burr6", pieces, set(), [p for p in pieces if p != "key"], ["key"])
    assert steps == 5
    parts = [{"name": n, "mesh": out.mesh(voxel_mesh("burr6-" + n, c))} for n, c in pieces.items()]
    out.assembly("burr6", assembly("a six-piece burr whose key slides out first", parts))
    return dirs


def fillet(c, d1, d2, radius, segments):
    """The arc replacing corner c (edges along unit axis directions d1 in, d2 out)."""
    centre = (c[0] - radius * d1[0] + radius * d2[0], c[1] - radius * d1[1] + radius * d2[1])
    t1 = (c[0] - radius * d1[0], c[1] - radius * d1[1])
    t2 = (c[0] + radius * d2[0], c[1] + radius * d2[1])
    a1 = math.atan2(t1[1] - centre[1], t1[0] - centre[0])
    a2 = math.atan2(t2[1] - centre[1], t2[0] - centre[0])
    da = math.remainder(a2 - a1, 2 * math.pi)
    pts = [t1]
    for k in range(1, segments):
        a = a1 + da * k / segments
        pts.append((centre[0] + sround(radius * math.cos(a)), centre[1] + sround(radius * math.sin(a))))
    return pts + [t2]


def bracket(out):
    """An L bracket (profile in the xz plane, 4 wide along y) with six filleted corners, its
    tongue [0, 1] x [-2, 2] x [-1/2, 0] in a slot of the same size in a plate: it leaves
    upwards only."""
    u = G // 10
    corners = [  # the profile, counter-clockwise in (x, z), in tenths; True: filleted
        ((0, -5), False), ((10, -5), False), ((10, 0), False), ((40, 0), True), ((40, 6), True),
        ((-4, 6), True), ((-4, 40), True), ((-10, 40), True), ((-10, 0), True), ((0, 0), False)]
    pts = [(x * u, z * u) for (x, z), _ in corners]
    profile = []
    for k, ((_, f), p) in enumerate(zip(corners, pts)):
        if not f:
            profile.append(p)
            continue
        a, b = pts[k - 1], pts[(k + 1) % len(pts)]
        d1 = tuple((p[i] - a[i]) // max(abs(p[0] - a[0]), abs(p[1] - a[1])) for i in range(2))
        d2 = tuple((b[i] - p[i]) // max(abs(b[0] - p[0]), abs(b[1] - p[1])) for i in range(2))
        profile += fillet(p, d1, d2, 3 * u if k in (5, 8) else 2 * u, 32)
    local = prism("bracket", profile, -2 * G, 2 * G)
    # (x, z) profile and w across: the rotation (u, v, w) -> (u, -w, v)
    m = Mesh("bracket")
    for f in local.faces:
        m.face([(p[0], -p[2], p[1]) for p in (local.vertices[i] for i in f)])
    plate = block_with_hole("plate", rect(-3 * G, -3 * G, 6 * G, 3 * G),
                            rect(0, -2 * G, G, 2 * G), (G // 2, 0), -G, 0, -G // 2)
    out.assembly("bracket", assembly(
        "a filleted L bracket with its tongue in a slot of a plate", [
            {"name": "plate", "fixed": True, "mesh": out.mesh(plate)},
            {"name": "bracket", "mesh": out.mesh(m)}]))
    return len(m.faces)


def noise(i, j):
    """A deterministic pseudo-random number in [-1, 1] (an integer hash of i and j)."""
    h = (i * 73856093 ^ j * 19349663 ^ 0x5bd1e995) & 0xFFFFFFFF
    for _ in range(3):
        h = ((h ^ (h >> 15)) * 0x2c1b3c6d) & 0xFFFFFFFF
    return h / 0x7FFFFFFF - 1.0


def sphere(out):
    """A scan-like sphere: radius 2, 50 rings of 100 points each and two poles (10,000
    triangles), every point's radius off by up to 1% (deterministic noise); its lowest pole,
    at the largest radius, on a plate's top face z = 0 (every other point higher)."""
    rings, per, r, eps = 50, 100, 2 * G, 0.01
    cz = sround(r * (1 + eps))
    m = Mesh("sphere")
    south, north = (0, 0, 0), (0, 0, 2 * cz)
    grid = []
    for j in range(rings):
        polar = math.pi * (j + 1) / (rings + 1)   # from the north pole down
        row = []
        for i in range(per):
            az = 2 * math.pi * i / per
            rho = r * (1 + eps * noise(i, j))
            p = (sround(rho * math.sin(polar) * math.cos(az)), sround(rho * math.sin(polar) * math.sin(az)),
                 cz + sround(rho * math.cos(polar)))
            assert p[2] > 0
            row.append(p)
        grid.append(row)
    for i in range(per):
        k = (i + 1) % per
        m.face([north, grid[0][i], grid[0][k]])
        m.face([south, grid[-1][k], grid[-1][i]])
        for j in range(rings - 1):
            a, b, c, d = grid[j][i], grid[j][k], grid[j + 1][k], grid[j + 1][i]
            m.face([a, d, c])
            m.face([a, c, b])
    plate = box("sphere-plate", (-3 * G, -3 * G, -G // 2), (3 * G, 3 * G, 0))
    out.assembly("sphere", assembly(
        "a noisy scanned sphere of 10,000 triangles on a plate", [
            {"name": "plate", "fixed": True, "mesh": out.mesh(plate)},
            {"name": "sphere", "mesh": out.mesh(m)}]))
    return len(m.faces)


def fine_box(name, lo, hi, n):
    """A box with each face cut into an n x n grid of squares, each into two triangles."""
    m = Mesh(name)

    def at(a, side, i, j):
        p = [0, 0, 0]
        p[a] = hi[a] if side else lo[a]
        for axis, t in (((a + 1) % 3, i), ((a + 2) % 3, j)):
            p[axis] = lo[axis] + (hi[axis] - lo[axis]) * t // n
        return tuple(p)

    for a in range(3):
        for side in (0, 1):
            for i in range(n):
                for j in range(n):
                    t1 = [at(a, side, i, j), at(a, side, i + 1, j), at(a, side, i + 1, j + 1)]
                    t2 = [at(a, side, i, j), at(a, side, i + 1, j + 1), at(a, side, i, j + 1)]
                    if not side:
                        t1, t2 = t1[::-1], t2[::-1]
                    m.face(t1)
                    m.face(t2)
    return m


def boxes(out, n=92):
    """Two boxes of 12 n^2 triangles each (101,568 for n = 92), one resting on the other."""
    base = fine_box("box-base", (0, 0, -G), (G, G, 0), n)
    top = fine_box("box-top", (0, 0, 0), (G, G, G), n)
    out.assembly("boxes", assembly(
        "two boxes of %d triangles each, one on the other" % (12 * n * n), [
            {"name": "base", "fixed": True, "mesh": out.mesh(base)},
            {"name": "top", "mesh": out.mesh(top)}]))


def bad(out):
    """Four bad meshes, each in an assembly on a good base:
      bad-open: a cube without its top face (its first bad edge is the top face's edge 4-5)
      bad-nonmanifold: two cubes sharing the edge x = y = 1 (four faces at that edge)
      bad-inverted: a cube with every face turned inwards (consistent, but inside out)
      bad-selfintersecting: two cubes in one file, interpenetrating"""
    base = box("bad-base", (-2 * G, -2 * G, -G), (2 * G, 2 * G, 0))
    cube = box("cube", (0, 0, 0), (G, G, G))

    def raw(name, faces, vertices):
        m = Mesh(name)
        m.vertices, m.faces = vertices, faces
        return m

    def write_raw(m):
        path = m.name + ".obj"
        with open(os.path.join(out.folder, path), "w") as f:
            f.write("# %s: written by scripts/make-corpus.py, bad on purpose\n" % m.name)
            for p in m.vertices:
                p = rotate(out.rotation, p) if out.rotation else p
                f.write("v %s %s %s\n" % tuple(decimal(c) for c in p))
            for face in m.faces:
                f.write("f " + " ".join(str(i + 1) for i in face) + "\n")
        return path

    cases = {
        "bad-open": raw("bad-open", [f for f in cube.faces if newell(
            [cube.vertices[i] for i in f])[2] <= 0], cube.vertices),
        "bad-inverted": raw("bad-inverted", [f[::-1] for f in cube.faces], cube.vertices),
    }
    two = box("two", (0, 0, 0), (G, G, G))
    other = box("other", (G, G, 0), (2 * G, 2 * G, G))
    off = len(two.vertices)
    cases["bad-nonmanifold"] = raw("bad-nonmanifold", two.faces + [
        [i + off for i in f] for f in other.faces], two.vertices + other.vertices)
    third = box("third", (G // 2, G // 2, G // 2), (3 * G // 2, 3 * G // 2, 3 * G // 2))
    off = len(two.vertices)
    cases["bad-selfintersecting"] = raw("bad-selfintersecting", two.faces + [
        [i + off for i in f] for f in third.faces], two.vertices + third.vertices)
    for name, m in cases.items():
        out.assembly(name, assembly("a bad mesh: " + name[4:], [
            {"name": "base", "fixed": True, "mesh": out.mesh(base)},
            {"name": "part", "mesh": write_raw(m)}]))


NAMES = ["peg-blind", "peg-through", "shaft-bearing", "gears", "burr3", "burr6", "bracket",
         "sphere", "boxes", "bad"]
DEFAULT = [n for n in NAMES if n not in ("boxes", "bad")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--only", action="append", choices=NAMES, help="write only these (repeatable)")
    ap.add_argument("--segments", action="append", type=int,
                    help="the pegs' n-gons (repeatable; default 48 256 1024)")
    ap.add_argument("--rotate", help="W,X,Y,Z: rotate every coordinate by this quaternion")
    args = ap.parse_args()
    rotation = rotation_matrix([int(c) for c in args.rotate.split(",")]) if args.rotate else None
    out = Out(args.outdir, rotation)
    for name in args.only or DEFAULT:
        if name in ("peg-blind", "peg-through"):
            for n in args.segments or [48, 256, 1024]:
                if n < 3:
                    sys.exit("make-corpus.py: --segments %d: a polygon needs 3 or more" % n)
                peg(out, n, name == "peg-through")
        elif name == "shaft-bearing":
            shaft_bearing(out)
        elif name == "gears":
            gears(out)
        elif name == "burr3":
            burr3(out)
        elif name == "burr6":
            burr6(out)
        elif name == "bracket":
            bracket(out)
        elif name == "sphere":
            sphere(out)
        elif name == "boxes":
            boxes(out)
        elif name == "bad":
            bad(out)


if __name__ == "__main__":
    main()
