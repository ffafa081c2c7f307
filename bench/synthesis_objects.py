#!/usr/bin/env python3
"""Writes the grasp-synthesis test objects as float meshes (issue 29): an icosphere of
20 * 4^s triangles as an OFF file of doubles, and synthesis scenes on it with candidates at
the first N face centres or at its vertices.

  bench/synthesis_objects.py OUTDIR [--subdivisions S] [--face-candidates N ...]
                             [--vertex-candidates] [--friction MU]
"""
import argparse
import json
import math
import os


def icosphere(subdivisions):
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
    return verts, faces


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--subdivisions", type=int, default=1)
    ap.add_argument("--face-candidates", type=int, nargs="*", default=[16, 40])
    ap.add_argument("--friction", default="1/2")
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    verts, faces = icosphere(args.subdivisions)
    name = "icosphere%d" % len(faces)
    off = os.path.join(args.outdir, name + ".off")
    with open(off, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
        for v in verts:
            f.write("%r %r %r\n" % v)
        for a, b, c in faces:
            f.write("3 %d %d %d\n" % (a, b, c))
    for n in args.face_candidates:
        # face centres, spread over the sphere: every (len(faces) / n)-th face
        step = len(faces) / n
        pts = []
        for k in range(n):
            a, b, c = faces[int(k * step)]
            pts.append([(verts[a][i] + verts[b][i] + verts[c][i]) / 3 for i in range(3)])
        scene = {"polycone": 1, "name": "%s, %d face centres, friction %s" % (name, n, args.friction),
                 "space": "spatial", "object": {"mesh": name + ".off"},
                 "friction": args.friction, "candidates": [{"point": p} for p in pts]}
        with open(os.path.join(args.outdir, "%s_faces%d.json" % (name, n)), "w") as f:
            json.dump(scene, f, indent=1)
    scene = {"polycone": 1, "name": "%s, its %d vertices, frictionless" % (name, len(verts)),
             "space": "spatial", "object": {"mesh": name + ".off"},
             "candidates": [{"point": list(v)} for v in verts]}
    with open(os.path.join(args.outdir, "%s_vertices.json" % name), "w") as f:
        json.dump(scene, f, indent=1)


if __name__ == "__main__":
    main()
