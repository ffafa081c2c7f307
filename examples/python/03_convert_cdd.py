"""Converting a cdd file: the cube's H-representation to its 8 vertices, exactly, as
`polycone convert` does; then the same with the pycddlib-like shim and numpy.

    PYTHONPATH=build/python python3 examples/python/03_convert_cdd.py
"""
from pathlib import Path

import numpy as np

import polycone
import polycone.cdd as cdd

path = Path(__file__).resolve().parents[1] / "data" / "cube3.ine"
v = polycone.convert(path)  # a CddMatrix, the V-representation
print(v.to_string(), end="")
vertices = [row[1:] for row in v.rows if row[0] == 1]
print(len(vertices), "vertices")

# pycddlib-style, from numpy: A x <= b as the rows [b, -A]
A = np.vstack([np.eye(3), -np.eye(3)])
b = np.ones(6)
mat = cdd.Matrix(np.hstack([b[:, None], -A]), number_type="float")
mat.rep_type = cdd.RepType.INEQUALITY
gen = cdd.Polyhedron(mat).get_generators()
V = np.array(gen)
print("shim: vertices\n", V[:, 1:])

assert len(vertices) == 8 and sorted(map(tuple, V[:, 1:].tolist())) == sorted(map(tuple, vertices))
