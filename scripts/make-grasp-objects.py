#!/usr/bin/env python3
"""Writes grasp-synthesis test objects as float meshes (OFF) and synthesis scenes on them
(issue 29, item 9): icospheres, ellipsoids, a torus, a mug with a handle and a drill-like
handle. Python 3's standard library only.

  scripts/make-grasp-objects.py OUTDIR [--set bench|examples] [--digits D]

--set bench (the default) writes the benchmark's objects: the icospheres of 80, 320 and
1,280 triangles, an ellipsoid, a torus, a drill-like handle and a mug of about 10^4
triangles, each with scenes of candidates at face points (friction 1/2):

  icosphere80_faces40.json      40 face centres            (RESULTS 20)
  icosphere320_faces500.json    500 face points            (the 30 s target)
  mug_faces2000.json            2,000 face points          (the --sample target)
  ellipsoid_faces200.json, torus_faces300.json, drill_faces300.json

--set examples writes the small objects committed under examples/synthesis/objects/, whose
candidates are chosen so that classical results give the answer (tests/synthesis/
test_grasp_objects.cpp checks them):

  sphere_feet*.json   candidates at the exact feet of the perpendiculars from the centre
                      onto faces of an icosphere: every contact line passes through the
                      centre, so frictionless fingers never close (no torque about it);
                      with friction, two hard fingers never close, two soft ones close as
                      Nguyen's antipodal condition says
  torus_axis*.json, mug_axis*.json
                      candidates where the face normal's line meets the axis of revolution
                      (z): no force has a moment about z, so frictionless fingers never
                      close; the mug's handle breaks that symmetry (mug_handle*.json)
  ellipsoid*.json, drill*.json
                      face centres, with friction: two soft fingers close as Nguyen's
                      condition says, two hard ones never

Every mesh is a closed, outward oriented, self-intersection free triangle mesh; coordinates
are written with D decimals (default: the shortest decimal of each double, `repr`; the
examples use 6, as OBJ exporters write, so that the exact candidate points computed here
lie on the faces the reader builds).
"""
import argparse
import json
import math
import os
from fractions import Fraction


# ---------------------------------------------------------------------------------------------
# meshes: (vertices as float triples, triangles as index triples, outward by construction)


def icosphere(subdivisions, scale=(1.0, 1.0, 1.0)):
    t = (1 + math.sqrt(5)) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
             (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]

    def unit(p):
        r = math.sqrt(sum(x * x for x in p))
        return tuple(x / r for x in p)

    verts = [unit(v) for v in verts]
    for _ in range(subdivisions):
        mids = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in mids:
                verts.append(unit(tuple((x + y) / 2 for x, y in zip(verts[a], verts[b]))))
                mids[key] = len(verts) - 1
            return mids[key]

        nf = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = nf
    verts = [tuple(x * s for x, s in zip(v, scale)) for v in verts]
    return verts, faces


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


class Builder:
    """Triangles oriented by an outward direction given with each."""

    def __init__(self):
        self.verts = []
        self.faces = []

    def vertex(self, p):
        self.verts.append(tuple(float(x) for x in p))
        return len(self.verts) - 1

    def tri(self, a, b, c, outward):
        n = cross(sub(self.verts[b], self.verts[a]), sub(self.verts[c], self.verts[a]))
        self.faces.append((a, b, c) if dot(n, outward) > 0 else (a, c, b))

    def quad(self, a, b, c, d, outward):  # a b c d around
        self.tri(a, b, c, outward)
        self.tri(a, c, d, outward)


def torus(big, small, around, tube):
    b = Builder()
    idx = [[b.vertex(((big + small * math.cos(2 * math.pi * j / tube)) *
                      math.cos(2 * math.pi * i / around),
                      (big + small * math.cos(2 * math.pi * j / tube)) *
                      math.sin(2 * math.pi * i / around),
                      small * math.sin(2 * math.pi * j / tube)))
            for j in range(tube)] for i in range(around)]
    for i in range(around):
        for j in range(tube):
            i1, j1 = (i + 1) % around, (j + 1) % tube
            a, bb, c, d = idx[i][j], idx[i1][j], idx[i1][j1], idx[i][j1]
            mid = 2 * math.pi * (i + 0.5) / around
            centre = (big * math.cos(mid), big * math.sin(mid), 0)
            pts = [b.verts[k] for k in (a, bb, c, d)]
            face_mid = tuple(sum(p[k] for p in pts) / 4 for k in range(3))
            b.quad(a, bb, c, d, sub(face_mid, centre))
    return b.verts, b.faces


def drill_handle(height, rings, around):
    """A pistol grip: an elliptic section with finger grooves, raked forward, capped."""
    b = Builder()
    rows = []
    for i in range(rings + 1):
        z = height * i / rings
        rake = 0.25 * z
        semi_x = 1.6 + 0.18 * math.sin(3 * 2 * math.pi * z / height) + 0.1 * z / height
        semi_y = 1.1
        rows.append([b.vertex((rake + semi_x * math.cos(2 * math.pi * j / around),
                               semi_y * math.sin(2 * math.pi * j / around), z))
                     for j in range(around)])
    for i in range(rings):
        axis = (0.25 * height * (i + 0.5) / rings, 0, height * (i + 0.5) / rings)
        for j in range(around):
            j1 = (j + 1) % around
            pts = [b.verts[k] for k in (rows[i][j], rows[i][j1], rows[i + 1][j1], rows[i + 1][j])]
            face_mid = tuple(sum(p[k] for p in pts) / 4 for k in range(3))
            out = sub(face_mid, axis)
            b.quad(rows[i][j], rows[i][j1], rows[i + 1][j1], rows[i + 1][j], (out[0], out[1], 0))
    for i, up in ((0, -1), (rings, 1)):
        c = b.vertex((0.25 * height * i / rings, 0, height * i / rings))
        for j in range(around):
            b.tri(c, rows[i][j], rows[i][(j + 1) % around], (0, 0, up))
    return b.verts, b.faces


def mug(around, rows_out, rows_in, rings, tube_steps, patch=(4, 2)):
    """A cup (outer wall, bottom, rim, inner wall and floor) with a handle: a tube from a
    patch of the outer wall low down to one high up, along a half circle in the plane y = 0
    (x > 0). Genus 1. The patches are `patch` = (columns, rows) of wall quads."""
    outer, inner, height, floor = 4.0, 3.6, 9.0, 0.6
    b = Builder()
    ang = [2 * math.pi * j / around for j in range(around)]
    # columns of the patches centred on angle 0
    pc, pr = patch
    cols = [(j - pc // 2) % around for j in range(pc)]
    low0 = int(rows_out * 0.22)
    high0 = int(rows_out * 0.78) - pr
    wall = [[b.vertex((outer * math.cos(a), outer * math.sin(a), height * i / rows_out))
             for a in ang] for i in range(rows_out + 1)]
    skip = set()
    for r0 in (low0, high0):
        for i in range(r0, r0 + pr):
            for j in cols:
                skip.add((i, j))
    for i in range(rows_out):
        for j in range(around):
            if (i, j) in skip:
                continue
            j1 = (j + 1) % around
            a = (ang[j] + ang[j1]) / 2 if j1 else (ang[j] + 2 * math.pi) / 2
            b.quad(wall[i][j], wall[i][j1], wall[i + 1][j1], wall[i + 1][j],
                   (math.cos(a), math.sin(a), 0))
    # the inside, from the rim down to the floor
    zs = [height - (height - floor) * i / rows_in for i in range(rows_in + 1)]
    inside = [[b.vertex((inner * math.cos(a), inner * math.sin(a), z)) for a in ang] for z in zs]
    for j in range(around):
        j1 = (j + 1) % around
        b.quad(wall[rows_out][j], wall[rows_out][j1], inside[0][j1], inside[0][j], (0, 0, 1))
        for i in range(rows_in):
            a = ang[j] + math.pi / around
            b.quad(inside[i][j], inside[i][j1], inside[i + 1][j1], inside[i + 1][j],
                   (-math.cos(a), -math.sin(a), 0))

    def disc(ring, z, radius, up):
        rs = [[b.vertex((radius * k / rings * math.cos(a), radius * k / rings * math.sin(a), z))
               for a in ang] for k in range(1, rings)] + [ring]
        c = b.vertex((0, 0, z))
        for j in range(around):
            j1 = (j + 1) % around
            b.tri(c, rs[0][j], rs[0][j1], (0, 0, up))
            for k in range(rings - 1):
                b.quad(rs[k][j], rs[k][j1], rs[k + 1][j1], rs[k + 1][j], (0, 0, up))

    disc(wall[0], 0.0, outer, -1)
    disc(inside[rows_in], floor, inner, 1)
    # the handle: the patches' boundary loops, joined by rings along the half circle
    def loop(r0):
        cs = cols + [(cols[-1] + 1) % around]
        ring = [wall[r0][j] for j in cs] + [wall[r0 + i][cs[-1]] for i in range(1, pr + 1)]
        ring += [wall[r0 + pr][j] for j in reversed(cs[:-1])]
        ring += [wall[r0 + i][cs[0]] for i in range(pr - 1, 0, -1)]
        return ring

    low, high = loop(low0), loop(high0)
    zl = height * (low0 + pr / 2) / rows_out
    zh = height * (high0 + pr / 2) / rows_out
    zc, rho = (zl + zh) / 2, (zh - zl) / 2
    offsets = [(b.verts[k][1], b.verts[k][2] - zl) for k in low]  # (along y, along z)
    # the high loop's vertex matching low[k]: the same column, the mirrored row
    by_pos = {(round(b.verts[k][1], 9), round(b.verts[k][2] - zh, 9)): k for k in high}
    high = [by_pos[(round(y, 9), round(-z, 9))] for y, z in offsets]
    rings_k = [low]
    for s in range(1, tube_steps):
        phi = -math.pi / 2 + math.pi * s / tube_steps
        centre = (outer + rho * math.cos(phi), 0.0, zc + rho * math.sin(phi))
        t = (-math.cos(phi), 0.0, -math.sin(phi))
        rings_k.append([b.vertex((centre[0] + oz * t[0], oy, centre[2] + oz * t[2]))
                        for oy, oz in offsets])
    rings_k.append(high)
    n = len(low)
    for s in range(tube_steps):
        phi = -math.pi / 2 + math.pi * (s + 0.5) / tube_steps
        centre = (outer + rho * math.cos(phi), 0.0, zc + rho * math.sin(phi))
        for k in range(n):
            k1 = (k + 1) % n
            q = [rings_k[s][k], rings_k[s][k1], rings_k[s + 1][k1], rings_k[s + 1][k]]
            pts = [b.verts[v] for v in q]
            face_mid = tuple(sum(p[i] for p in pts) / 4 for i in range(3))
            b.quad(*q, sub(face_mid, centre))
    return b.verts, b.faces


# ---------------------------------------------------------------------------------------------
# files


def text(x, digits):
    if digits is None:
        return repr(float(x))
    s = "%.*f" % (digits, x)
    return "0" if float(s) == 0 else s.rstrip("0").rstrip(".")


def write_off(path, verts, faces, digits):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
        for v in verts:
            f.write(" ".join(text(x, digits) for x in v) + "\n")
        for a, b, c in faces:
            f.write("3 %d %d %d\n" % (a, b, c))


def exact_vertices(verts, digits):
    """The vertices as the reader sees them: the decimals written, exactly."""
    return [tuple(Fraction(text(x, digits)) for x in v) for v in verts]


def fraction_text(q):
    return str(q.numerator) if q.denominator == 1 else "%d/%d" % (q.numerator, q.denominator)


def face_points(verts, faces, count):
    """`count` points inside faces spread over the mesh: the centres of every
    (faces / count)-th face; past one per face, also points at barycentric (2/3, 1/6, 1/6)
    and its turns, on faces spread the same way."""
    pts = []
    patterns = [(1 / 3, 1 / 3, 1 / 3), (2 / 3, 1 / 6, 1 / 6), (1 / 6, 2 / 3, 1 / 6),
                (1 / 6, 1 / 6, 2 / 3)]
    left, layer = count, 0
    while left > 0 and layer < len(patterns):
        take = min(left, len(faces))
        w = patterns[layer]
        for k in range(take):
            a, b, c = (verts[i] for i in faces[k * len(faces) // take])
            pts.append([w[0] * a[i] + w[1] * b[i] + w[2] * c[i] for i in range(3)])
        left -= take
        layer += 1
    return pts


def scene(name, mesh, points, friction=None, soft=None, exact=False):
    out = {"polycone": 1, "name": name, "space": "spatial", "object": {"mesh": mesh}}
    if friction is not None:
        out["friction"] = friction
    if soft is not None:
        out["soft"] = True
        out["torsion"] = soft
    if exact:
        out["candidates"] = [{"point": [fraction_text(x) for x in p]} for p in points]
    else:
        out["candidates"] = [{"point": [float(x) for x in p]} for p in points]
    return out


def write_json(path, obj):
    with open(path, "w") as f:
        json.dump(obj, f, indent=1)
        f.write("\n")


def foot_from_origin(tri):
    """The foot of the perpendicular from the origin onto the triangle's plane, exactly, if it
    lies strictly inside the triangle."""
    a, b, c = tri
    n = cross(sub(b, a), sub(c, a))
    lam = dot(n, a) / dot(n, n)
    p = tuple(lam * x for x in n)
    for u, v in ((a, b), (b, c), (c, a)):
        if dot(cross(sub(v, u), sub(p, u)), n) <= 0:
            return None
    return p


def meets_axis(tri):
    """A point strictly inside the triangle whose normal line meets the z axis: on the plane
    through the axis along the normal's horizontal part, p_x n_y - p_y n_x = 0 (exactly), the
    midpoint of where it crosses the triangle's edges."""
    a, b, c = tri
    n = cross(sub(b, a), sub(c, a))

    def g(p):
        return p[0] * n[1] - p[1] * n[0]

    hits = []
    for u, v in ((a, b), (b, c), (c, a)):
        gu, gv = g(u), g(v)
        if (gu < 0 < gv) or (gv < 0 < gu):
            t = gu / (gu - gv)
            hits.append(tuple(x + t * (y - x) for x, y in zip(u, v)))
        elif gu == 0:
            return None  # through a vertex: skip
    if len(hits) != 2:
        return None
    return tuple((x + y) / 2 for x, y in zip(*hits))


def spread(items, count):
    return [items[k * len(items) // count] for k in range(count)] if len(items) > count else items


def write_examples(out):
    d = 6
    # the sphere: the feet on 12 faces, six antipodal pairs (the icosphere is centrally
    # symmetric: -v is a vertex for every vertex v, with a face for every face)
    verts, faces = icosphere(1)
    write_off(os.path.join(out, "icosphere80.off"), verts, faces, d)
    ex = exact_vertices(verts, d)
    index = {v: i for i, v in enumerate(ex)}
    chosen, used = [], set()
    for k in range(0, len(faces), 3):
        if len(chosen) == 12:
            break
        f = faces[k]
        anti = frozenset(index[tuple(-x for x in ex[i])] for i in f)
        twin = [j for j, g in enumerate(faces) if frozenset(g) == anti]
        if not twin or k in used or twin[0] in used:
            continue
        for j in (k, twin[0]):
            p = foot_from_origin([ex[i] for i in faces[j]])
            assert p is not None
            chosen.append(p)
            used.add(j)
    write_json(os.path.join(out, "sphere_feet.json"),
               scene("icosphere of 80 triangles, 12 candidates whose contact lines pass "
                     "through the centre, frictionless: never closed", "icosphere80.off",
                     chosen, exact=True))
    write_json(os.path.join(out, "sphere_feet_friction.json"),
               scene("icosphere of 80 triangles, the same 12 candidates, friction 1/2: two hard "
                     "fingers never close", "icosphere80.off", chosen, friction="1/2",
                     exact=True))
    write_json(os.path.join(out, "sphere_feet_soft.json"),
               scene("icosphere of 80 triangles, the same 12 candidates, soft fingers with "
                     "friction 1/2: two close as Nguyen's antipodal condition says",
                     "icosphere80.off", chosen, friction="1/2", soft="1/10", exact=True))
    # the torus and the mug: points whose normal lines meet the axis
    verts, faces = torus(3.0, 1.0, 16, 8)
    write_off(os.path.join(out, "torus.off"), verts, faces, d)
    ex = exact_vertices(verts, d)
    pts = [p for p in (meets_axis([ex[i] for i in f]) for f in faces) if p is not None]
    write_json(os.path.join(out, "torus_axis.json"),
               scene("torus of %d triangles, 14 candidates whose normal lines meet its axis, "
                     "frictionless: never closed" % len(faces), "torus.off", spread(pts, 14),
                     exact=True))
    verts, faces = mug(24, 10, 6, 2, 6, patch=(2, 1))
    write_off(os.path.join(out, "mug.off"), verts, faces, d)
    ex = exact_vertices(verts, d)
    body = []
    for f in faces:
        tri = [ex[i] for i in f]
        if max(v[0] for v in tri) > Fraction(41, 10):
            continue  # the handle
        p = meets_axis(tri)
        if p is not None:
            body.append(p)
    write_json(os.path.join(out, "mug_axis.json"),
               scene("mug of %d triangles, 12 candidates on its body whose normal lines meet "
                     "its axis, frictionless: never closed" % len(faces), "mug.off",
                     spread(body, 12), exact=True))
    handle = [[float(x) for x in p] for p in face_points(ex, faces, len(faces))
              if p[0] > 4.4]
    write_json(os.path.join(out, "mug_faces.json"),
               scene("mug of %d triangles, 16 face centres (4 on the handle), soft fingers with friction 1/2"
                     % len(faces), "mug.off",
                     spread([p for p in face_points(ex, faces, len(faces)) if p[0] < 4.1], 12)
                     + spread(handle, 4), friction="1/2", soft="1/10"))
    # the ellipsoid and the drill handle: face centres, soft fingers with friction
    verts, faces = icosphere(1, (2.0, 1.5, 1.0))
    write_off(os.path.join(out, "ellipsoid.off"), verts, faces, d)
    ex = exact_vertices(verts, d)
    write_json(os.path.join(out, "ellipsoid_faces.json"),
               scene("ellipsoid 2 x 1.5 x 1 of 80 triangles, 16 face centres, soft fingers "
                     "with friction 1/2", "ellipsoid.off", face_points(ex, faces, 16),
                     friction="1/2", soft="1/10"))
    verts, faces = drill_handle(10.0, 10, 12)
    write_off(os.path.join(out, "drill.off"), verts, faces, d)
    ex = exact_vertices(verts, d)
    write_json(os.path.join(out, "drill_faces.json"),
               scene("drill-like handle of %d triangles, 16 face centres, soft fingers with "
                     "friction 1/2" % len(faces), "drill.off", face_points(ex, faces, 16),
                     friction="1/2", soft="1/10"))


def write_bench(out, digits):
    objects = {
        "icosphere80": icosphere(1),
        "icosphere320": icosphere(2),
        "icosphere1280": icosphere(3),
        "ellipsoid": icosphere(3, (2.0, 1.5, 1.0)),
        "torus": torus(3.0, 1.0, 48, 24),
        "drill": drill_handle(10.0, 40, 32),
        "mug": mug(84, 26, 16, 4, 48, patch=(6, 3)),
    }
    runs = [("icosphere80", 16), ("icosphere80", 40), ("icosphere320", 500),
            ("icosphere1280", 500), ("ellipsoid", 200), ("torus", 300), ("drill", 300),
            ("mug", 2000)]
    for name, (verts, faces) in objects.items():
        write_off(os.path.join(out, name + ".off"), verts, faces, digits)
    for name, count in runs:
        verts, faces = objects[name]
        write_json(os.path.join(out, "%s_faces%d.json" % (name, count)),
                   scene("%s (%d triangles), %d face points, friction 1/2"
                         % (name, len(faces), count), name + ".off",
                         face_points(verts, faces, count), friction="1/2"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--set", choices=["bench", "examples"], default="bench")
    ap.add_argument("--digits", type=int, default=None,
                    help="decimals of the mesh coordinates (default: each double's repr)")
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    if args.set == "examples":
        write_examples(args.outdir)
    else:
        write_bench(args.outdir, args.digits)


if __name__ == "__main__":
    main()
