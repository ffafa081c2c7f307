"""pycddlib 3.x's cdd.gmp: the functions of polycone.cdd with exact entries (ints and
Fractions) in the matrices they make. Every conversion is exact in both."""
from __future__ import annotations

from typing import Any, Iterable

from . import (  # noqa: F401
    Matrix,
    Polyhedron,
    RepType,
    copy_generators,
    copy_inequalities,
    copy_input,
    polyhedron_from_matrix,
)


def matrix_from_array(array: Any, lin_set: Iterable[int] = (), rep_type: RepType = RepType.UNSPECIFIED,
                      obj_type: Any = None, obj_func: Any = None) -> Matrix:
    """A Matrix of exact entries (ints, Fractions; floats are read exactly)."""
    if obj_func is not None:
        raise NotImplementedError("polycone.cdd covers no linear programs (obj_func)")
    m = Matrix(array, number_type="fraction")
    m.lin_set = lin_set
    m.rep_type = RepType(rep_type)
    return m
