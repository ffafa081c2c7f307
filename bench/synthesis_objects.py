#!/usr/bin/env python3
"""Writes the grasp-synthesis test objects as float meshes (issue 29): an icosphere of
20 * 4^s triangles as an OFF file of doubles, and synthesis scenes on it with candidates at
the first N face centres or at its vertices.

  bench/synthesis_objects.py OUTDIR [--subdivisions S] [--face-candidates N ...]
                             [--vertex-candidates] [--friction MU]
"""
import argparse
import importlib.util
import json
import os
import pathlib


def _objects_script():
    """scripts/make-grasp-objects.py, which makes the project's test objects: this script
    writes the benchmark's sphere scenes on its icosphere."""
    path = pathlib.Path(__file__).resolve().parent.parent / "scripts" / "make-grasp-objects.py"
    spec = importlib.util.spec_from_file_location("make_grasp_objects", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def icosphere(subdivisions):
    return _objects_script().icosphere(subdivisions)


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
