"""A pycddlib-like interface to polycone, so that pypoman-style code ports by changing an import.

    import polycone.cdd as cdd          # instead of: import cdd
    mat = cdd.Matrix(numpy.hstack([b[:, None], -A]), number_type="float")
    mat.rep_type = cdd.RepType.INEQUALITY
    poly = cdd.Polyhedron(mat)
    gen = poly.get_generators()         # a Matrix: rows (t, v), t = 1 a vertex, 0 a ray
    V = numpy.array(gen)                # gen.lin_set: the rows that are lines

Covered, from pycddlib 2.x: Matrix(rows, linear=False, number_type=None) with row_size,
col_size, lin_set, rep_type, number_type, indexing, len, iteration, extend(), copy(),
str() (cdd text); Polyhedron(mat) with rep_type, get_inequalities(), get_generators();
RepType. From pycddlib 3.x: matrix_from_array(), polyhedron_from_matrix(),
copy_inequalities(), copy_generators(), copy_input(), Matrix.array, and polycone.cdd.gmp
(the same functions, with Fraction entries).

The difference that matters: every conversion is exact, whatever the number type. The
number type only says how the results are given: "float" rows hold floats (each correctly
rounded from the exact answer), "fraction" rows hold ints and Fractions. Floats given as
input are read exactly (0.1 is the double nearest 1/10, as given). A converted matrix is
minimal (no redundant rows, one row per vertex, ray or facet, a basis of the lines or
equalities) and canonical; its rows come in polycone's order, not cddlib's.

Not covered: canonicalize() (use polycone.convert twice for a minimal form), LinProg, the
adjacency and incidence queries, and the float-only tolerances (there are none).
"""
from __future__ import annotations

import enum
from fractions import Fraction
from numbers import Integral
from typing import Any, FrozenSet, Iterable, Iterator, List, Optional, Sequence, Union

from .. import _polycone
from .._results import CddMatrix


class RepType(enum.IntEnum):
    """The representation of a Matrix: UNSPECIFIED, INEQUALITY (H: rows b -a meaning
    b - a.x >= 0) or GENERATOR (V: rows 0 u are rays, 1 v points)."""

    UNSPECIFIED = 0
    INEQUALITY = 1
    GENERATOR = 2


class NumberType(str, enum.Enum):
    FLOAT = "float"
    FRACTION = "fraction"


def _is_float(x: Any) -> bool:
    return isinstance(x, float) or type(x).__name__ in ("float16", "float32", "float64", "longdouble", "float128")


def _number_type_of(rows: Sequence[Sequence[Any]]) -> str:
    # pycddlib: "float" as soon as one entry is a float, else "fraction"
    for row in rows:
        for x in row:
            if _is_float(x):
                return "float"
    return "fraction"


def _entry(x: Any, number_type: str) -> Any:
    if number_type == "float":
        return float(x) if not isinstance(x, str) else float(Fraction(x))
    if isinstance(x, bool):
        raise _polycone.InputError(f"expected a number, got the bool {x!r}")
    if isinstance(x, Integral):
        return int(x)
    f = Fraction(x) if not _is_float(x) else Fraction(float(x))
    return int(f) if f.denominator == 1 else f


def _rows_of(array: Any) -> List[List[Any]]:
    rows = [list(r) for r in array]
    return rows


class Matrix:
    """A cdd matrix: rows of col_size numbers, the rows in lin_set being equalities (H) or
    lines (V). As pycddlib's Matrix; see the module's docstring for what is covered."""

    def __init__(self, rows: Iterable[Sequence[Any]], linear: bool = False, number_type: Optional[str] = None):
        rows = _rows_of(rows)
        if number_type is None:
            number_type = _number_type_of(rows)
        number_type = str(getattr(number_type, "value", number_type))
        if number_type not in ("float", "fraction"):
            raise _polycone.InputError(f"number_type: expected 'float' or 'fraction', got {number_type!r}")
        self._number_type = number_type
        self._rows: List[tuple] = []
        self._col_size: Optional[int] = None
        self._lin_set: FrozenSet[int] = frozenset()
        self.rep_type: RepType = RepType.UNSPECIFIED
        self.extend(rows, linear)

    # --- pycddlib 2.x ---
    @property
    def row_size(self) -> int:
        return len(self._rows)

    @property
    def col_size(self) -> int:
        return self._col_size or 0

    @property
    def number_type(self) -> str:
        return self._number_type

    @property
    def lin_set(self) -> FrozenSet[int]:
        return self._lin_set

    @lin_set.setter
    def lin_set(self, value: Iterable[int]) -> None:
        s = frozenset(int(i) for i in value)
        for i in s:
            if not 0 <= i < len(self._rows):
                raise IndexError(f"lin_set: row {i} out of range ({len(self._rows)} rows)")
        self._lin_set = s

    def extend(self, rows: Iterable[Sequence[Any]], linear: bool = False) -> None:
        """Appends rows (as equalities or lines when linear)."""
        start = len(self._rows)
        for k, row in enumerate(_rows_of(rows)):
            if self._col_size is None:
                self._col_size = len(row)
            if len(row) != self._col_size:
                raise _polycone.InputError(f"rows[{k}]: expected {self._col_size} numbers, got {len(row)}")
            self._rows.append(tuple(_entry(x, self._number_type) for x in row))
        if linear:
            self._lin_set = self._lin_set | frozenset(range(start, len(self._rows)))

    def copy(self) -> "Matrix":
        m = Matrix([], number_type=self._number_type)
        m._rows, m._col_size, m._lin_set, m.rep_type = list(self._rows), self._col_size, self._lin_set, self.rep_type
        return m

    def canonicalize(self) -> Any:
        raise NotImplementedError(
            "polycone.cdd does not cover Matrix.canonicalize(); a minimal form of the same set is "
            "polycone.convert(polycone.convert(m)) on a polycone.CddMatrix")

    def __len__(self) -> int:
        return len(self._rows)

    def __getitem__(self, key: Union[int, slice]) -> Any:
        if isinstance(key, slice):
            return tuple(self._rows[key])
        return self._rows[key]

    def __iter__(self) -> Iterator[tuple]:
        return iter(self._rows)

    def __str__(self) -> str:
        return _polycone._cdd_to_string(self._to_polycone("H" if self.rep_type != RepType.GENERATOR else "V"))

    def __repr__(self) -> str:
        return f"<polycone.cdd.Matrix {self.row_size}x{self.col_size} {self._number_type} {self.rep_type.name}>"

    # --- pycddlib 3.x ---
    @property
    def array(self) -> List[List[Any]]:
        """The rows as lists."""
        return [list(r) for r in self._rows]

    # --- polycone ---
    def _to_polycone(self, representation: str) -> CddMatrix:
        number_type = "real" if self._number_type == "float" else "rational"
        return CddMatrix(representation, [list(r) for r in self._rows], sorted(self._lin_set), number_type,
                         self._col_size)

    @classmethod
    def _from_polycone(cls, m: CddMatrix, number_type: str) -> "Matrix":
        out = Matrix([], number_type=number_type)
        out._col_size = m.cols
        out._rows = [tuple(_entry(x, number_type) for x in r) for r in m.rows]
        out._lin_set = frozenset(m.linearity)
        out.rep_type = RepType.INEQUALITY if m.representation == "H" else RepType.GENERATOR
        return out


class Polyhedron:
    """The polyhedron of a Matrix whose rep_type is INEQUALITY or GENERATOR; the other
    representation is computed exactly on first use."""

    def __init__(self, mat: Matrix):
        if mat.rep_type not in (RepType.INEQUALITY, RepType.GENERATOR):
            raise _polycone.InputError("Polyhedron: set the matrix's rep_type to RepType.INEQUALITY or RepType.GENERATOR")
        if mat.col_size == 0:
            raise _polycone.InputError("Polyhedron: the matrix has no columns")
        self._input = mat.copy()
        self._other: Optional[Matrix] = None

    @property
    def rep_type(self) -> RepType:
        return self._input.rep_type

    def _converted(self) -> Matrix:
        if self._other is None:
            rep = "H" if self._input.rep_type == RepType.INEQUALITY else "V"
            out = _polycone._convert(self._input._to_polycone(rep), False, 1_000_000, None)
            self._other = Matrix._from_polycone(out, self._input.number_type)
        return self._other

    def get_inequalities(self) -> Matrix:
        """The H-representation: the input when it is one, else the minimal facets (rows
        b -a) and equalities (lin_set) of the generators' hull."""
        return self._input.copy() if self._input.rep_type == RepType.INEQUALITY else self._converted().copy()

    def get_generators(self) -> Matrix:
        """The V-representation: the input when it is one, else the vertices (rows 1 v),
        extreme rays (0 u) and a basis of the lines (lin_set) of the inequalities' set."""
        return self._input.copy() if self._input.rep_type == RepType.GENERATOR else self._converted().copy()

    def __repr__(self) -> str:
        return f"<polycone.cdd.Polyhedron from a {self._input.rep_type.name} matrix>"


# --- pycddlib 3.x functions ---


def matrix_from_array(array: Any, lin_set: Iterable[int] = (), rep_type: RepType = RepType.UNSPECIFIED,
                      obj_type: Any = None, obj_func: Any = None) -> Matrix:
    """A Matrix of floats from rows (a list of lists or a 2-D numpy array)."""
    if obj_func is not None:
        raise NotImplementedError("polycone.cdd covers no linear programs (obj_func)")
    m = Matrix(array, number_type=_NUMBER_TYPE)
    m.lin_set = lin_set
    m.rep_type = RepType(rep_type)
    return m


def polyhedron_from_matrix(mat: Matrix, row_order: Any = None) -> Polyhedron:
    """The Polyhedron of a Matrix (row_order is ignored: the answer does not depend on it)."""
    return Polyhedron(mat)


def copy_inequalities(poly: Polyhedron) -> Matrix:
    return poly.get_inequalities()


def copy_generators(poly: Polyhedron) -> Matrix:
    return poly.get_generators()


def copy_input(poly: Polyhedron) -> Matrix:
    return poly._input.copy()


_NUMBER_TYPE = "float"

__all__ = [
    "Matrix",
    "NumberType",
    "Polyhedron",
    "RepType",
    "copy_generators",
    "copy_inequalities",
    "copy_input",
    "matrix_from_array",
    "polyhedron_from_matrix",
]
