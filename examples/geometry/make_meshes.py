#!/usr/bin/env python3
"""Writes the mesh files of the peg-in-hole examples (run from this folder; the outputs are
committed, so this is only needed to change them):

  peg.obj, peg.stl (binary), peg_ascii.stl, peg.off  the peg [-1,1]^2 x [0,2], triangulated
  hole.obj, hole.stl (binary)                        a block [-3,3]^2 x [-1,2] with the square
                                                     hole [-1,1]^2 x [0,2] cut from its top

Faces are listed counter-clockwise seen from outside; every square face is cut along a
diagonal into two triangles, so polycone must merge them back into one face.
"""
import struct


def orient(face, verts, normal):
    """The face's vertices ordered so that their Newell normal points along `normal`."""
    nx = ny = nz = 0
    for i in range(len(face)):
        a, b = verts[face[i]], verts[face[(i + 1) % len(face)]]
        nx += (a[1] - b[1]) * (a[2] + b[2])
        ny += (a[2] - b[2]) * (a[0] + b[0])
        nz += (a[0] - b[0]) * (a[1] + b[1])
    return face if nx * normal[0] + ny * normal[1] + nz * normal[2] > 0 else face[::-1]


def box(lo, hi):
    v = [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]) for i in range(8)]
    faces = [([0, 1, 3, 2], (0, 0, -1)), ([4, 5, 7, 6], (0, 0, 1)), ([0, 1, 5, 4], (0, -1, 0)),
             ([2, 3, 7, 6], (0, 1, 0)), ([0, 2, 6, 4], (-1, 0, 0)), ([1, 3, 7, 5], (1, 0, 0))]
    return v, [orient(f, v, n) for f, n in faces]


def block_with_hole():
    v = []
    def add(p):
        v.append(p)
        return len(v) - 1
    ob = [add((x, y, -1)) for x, y in [(-3, -3), (3, -3), (3, 3), (-3, 3)]]
    ot = [add((x, y, 2)) for x, y in [(-3, -3), (3, -3), (3, 3), (-3, 3)]]
    ht = [add((x, y, 2)) for x, y in [(-1, -1), (1, -1), (1, 1), (-1, 1)]]
    hb = [add((x, y, 0)) for x, y in [(-1, -1), (1, -1), (1, 1), (-1, 1)]]
    faces = [(ob, (0, 0, -1)), (hb, (0, 0, 1))]
    sides = [(0, -1, 0), (1, 0, 0), (0, 1, 0), (-1, 0, 0)]
    for i in range(4):
        j = (i + 1) % 4
        faces.append(([ob[i], ob[j], ot[j], ot[i]], sides[i]))           # outer wall
        faces.append(([ot[i], ot[j], ht[j], ht[i]], (0, 0, 1)))          # top trapezoid
        faces.append(([ht[i], ht[j], hb[j], hb[i]], tuple(-c for c in sides[i])))  # hole wall
    return v, [orient(list(f), v, n) for f, n in faces]


def triangles(faces):
    return [[f[0], f[i], f[i + 1]] for f in faces for i in range(1, len(f) - 1)]


def write_obj(path, v, faces):
    with open(path, "w") as out:
        out.write("# written by make_meshes.py\n")
        for p in v:
            out.write("v %g %g %g\n" % p)
        for f in faces:
            out.write("f " + " ".join(str(i + 1) for i in f) + "\n")


def write_off(path, v, faces):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(v), len(faces)))
        for p in v:
            out.write("%g %g %g\n" % p)
        for f in faces:
            out.write("%d %s\n" % (len(f), " ".join(map(str, f))))


def write_stl_binary(path, v, tris):
    with open(path, "wb") as out:
        out.write(b"polycone example".ljust(80, b" "))
        out.write(struct.pack("<I", len(tris)))
        for t in tris:
            out.write(struct.pack("<3f", 0, 0, 0))
            for i in t:
                out.write(struct.pack("<3f", *v[i]))
            out.write(struct.pack("<H", 0))


def write_stl_ascii(path, v, tris):
    with open(path, "w") as out:
        out.write("solid peg\n")
        for t in tris:
            out.write("  facet normal 0 0 0\n    outer loop\n")
            for i in t:
                out.write("      vertex %g %g %g\n" % v[i])
            out.write("    endloop\n  endfacet\n")
        out.write("endsolid peg\n")


pv, pf = box((-1, -1, 0), (1, 1, 2))
write_obj("peg.obj", pv, triangles(pf))
write_stl_binary("peg.stl", pv, triangles(pf))
write_stl_ascii("peg_ascii.stl", pv, triangles(pf))
write_off("peg.off", pv, pf)
hv, hf = block_with_hole()
write_obj("hole.obj", hv, triangles(hf))
write_stl_binary("hole.stl", hv, triangles(hf))
