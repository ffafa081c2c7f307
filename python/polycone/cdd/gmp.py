"""pycddlib 3's cdd.gmp: polycone.cdd's functions on matrices of Fractions (the entries
anything with numerator and denominator: int, Fraction, numpy integers, gmpy2's mpq).
Every computation is exact in both modules. The mapping of pycddlib's calls to polycone's
is docs/PYTHON.md."""
from __future__ import annotations

from typing import Any, Iterable, Optional, Sequence

from . import (  # noqa: F401
    LinProg,
    LPObjType,
    LPSolverType,
    LPStatusType,
    Matrix,
    Polyhedron,
    RepType,
    RowOrderType,
    _linprog,
    _matrix_from_array,
    block_elimination,
    copy_adjacency,
    copy_generators,
    copy_incidence,
    copy_inequalities,
    copy_input,
    copy_input_adjacency,
    copy_input_incidence,
    copy_output,
    fourier_elimination,
    implicit_linearity,
    implicit_linearity_rows,
    linprog_from_matrix,
    linprog_solve,
    matrix_adjacency,
    matrix_append_to,
    matrix_canonicalize,
    matrix_canonicalize_linearity,
    matrix_copy,
    matrix_rank,
    matrix_redundancy_remove,
    matrix_weak_adjacency,
    polyhedron_from_matrix,
    redundant,
    redundant_rows,
    s_redundant,
    s_redundant_rows,
)


def matrix_from_array(array: Any, lin_set: Iterable[int] = (), rep_type: RepType = RepType.UNSPECIFIED,
                      obj_type: LPObjType = LPObjType.NONE, obj_func: Optional[Sequence[Any]] = None) -> Matrix:
    """A Matrix of Fractions from rows [b A]; an entry without numerator and denominator
    (a float, a str) raises AttributeError, as in pycddlib."""
    return _matrix_from_array(array, lin_set, rep_type, obj_type, obj_func, True)


def linprog_from_array(array: Any, obj_type: LPObjType) -> LinProg:
    """A LinProg of Fractions from the array [[b A], ..., [gamma c]]."""
    like = _matrix_from_array([], (), RepType.UNSPECIFIED, LPObjType.NONE, None, True)
    return _linprog(array, obj_type, like)


__all__ = [
    "block_elimination",
    "copy_adjacency",
    "copy_generators",
    "copy_incidence",
    "copy_inequalities",
    "copy_input",
    "copy_input_adjacency",
    "copy_input_incidence",
    "copy_output",
    "fourier_elimination",
    "implicit_linearity",
    "implicit_linearity_rows",
    "LinProg",
    "linprog_from_array",
    "linprog_from_matrix",
    "linprog_solve",
    "LPObjType",
    "LPSolverType",
    "LPStatusType",
    "Matrix",
    "matrix_adjacency",
    "matrix_append_to",
    "matrix_canonicalize",
    "matrix_canonicalize_linearity",
    "matrix_copy",
    "matrix_from_array",
    "matrix_rank",
    "matrix_redundancy_remove",
    "matrix_weak_adjacency",
    "Polyhedron",
    "polyhedron_from_matrix",
    "redundant",
    "redundant_rows",
    "RepType",
    "RowOrderType",
    "s_redundant",
    "s_redundant_rows",
]
