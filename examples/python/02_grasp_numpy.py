"""A grasp check from numpy arrays: which sets of fingertip contacts on a box hold it?

The candidate contact points and their normals (pointing from the box into the fingers)
are float arrays, read exactly. polycone.form_closed_batch answers many candidate sets at once,
exactly, in threads; form_closure gives the certificate of one answer, checked here with
numpy.

    PYTHONPATH=build/python python3 examples/python/02_grasp_numpy.py
"""
import itertools

import numpy as np

import polycone

# A 2 x 1 box (planar); candidate fingertip points on its boundary and the outward normals there.
points = np.array([[-1.0, 0.25], [-1.0, -0.25], [1.0, 0.25], [1.0, -0.25], [-0.5, 0.5], [0.5, 0.5],
                   [-0.5, -0.5], [0.5, -0.5]])
normals = np.array([[-1.0, 0], [-1, 0], [1, 0], [1, 0], [0, 1], [0, 1], [0, -1], [0, -1]])

# d = [n; x cross n] for every candidate, as exact integers
rows = np.array([polycone.contact_vector("planar", p, n) for p, n in zip(points, normals)])

# every 4-finger grasp, decided at once (the fewest frictionless points that can hold a planar part)
grasps = list(itertools.combinations(range(len(points)), 4))
closed = polycone.form_closed_batch(np.stack([rows[list(g)] for g in grasps]))
holding = [g for g, c in zip(grasps, closed) if c]
print(f"{len(holding)} of {len(grasps)} four-finger grasps hold the box, e.g. {holding[:3]}")

# One of them through the full analysis, with Gordan's certificate: positive multipliers
# y with sum y_i d_i = 0 on rows of rank 3, so no motion dq != 0 has d_i . dq <= 0 for all i.
best = holding[0]
scene = polycone.Scene.from_arrays(points[list(best)], normals[list(best)])
fc = polycone.form_closure(scene)
cert = fc.certificates[0]
combo = np.array(cert.multipliers) @ np.array(cert.rows)
print("form closure:", fc.closed, " multipliers", cert.multipliers, " sum y_i d_i =", combo.tolist())

# And one that fails, with its escape motion
loose = next(g for g, c in zip(grasps, closed) if not c)
fc = polycone.form_closure(polycone.Scene.from_arrays(points[list(loose)], normals[list(loose)]))
print(f"grasp {loose}: escape dq = {fc.escape}, d . dq =", (rows[list(loose)] @ np.array(fc.escape)).tolist())

assert holding and fc.closed is False and (rows[list(loose)] @ np.array(fc.escape) <= 0).all()
assert combo.tolist() == [0, 0, 0] and all(y > 0 for y in cert.multipliers)
