"""polycone.cdd: pycddlib's interface (versions 2 and 3) on polycone's exact code, so that
code written for pycddlib ports by changing an import.

    import polycone.cdd as cdd          # instead of: import cdd
    mat = cdd.matrix_from_array(numpy.hstack([b[:, None], -A]), rep_type=cdd.RepType.INEQUALITY)
    poly = cdd.polyhedron_from_matrix(mat)
    gen = cdd.copy_generators(poly)     # a Matrix: rows (t, v), t = 1 a vertex, 0 a ray
    V = numpy.array(gen.array)          # gen.lin_set: the rows that are lines

The mapping of pycddlib's, pypoman's and Drake's calls to polycone's is docs/PYTHON.md.

pycddlib 3 (polycone.cdd for float matrices, polycone.cdd.gmp for Fractions): the enums
RepType, RowOrderType, LPObjType, LPSolverType, LPStatusType; Matrix (array, lin_set,
rep_type, obj_type, obj_func; pickles), matrix_from_array, matrix_copy, matrix_append_to,
matrix_rank, matrix_adjacency, matrix_weak_adjacency, matrix_canonicalize,
matrix_canonicalize_linearity, matrix_redundancy_remove, redundant, s_redundant,
implicit_linearity, redundant_rows, s_redundant_rows, implicit_linearity_rows; LinProg,
linprog_from_array, linprog_from_matrix, linprog_solve; polyhedron_from_matrix and
copy_input, copy_output, copy_inequalities, copy_generators, copy_adjacency, copy_incidence,
copy_input_adjacency, copy_input_incidence; fourier_elimination, block_elimination.
pycddlib 2: Matrix(rows, linear=False, number_type=None) with row_size, col_size, extend(),
copy(), canonicalize(), indexing; Polyhedron(mat) with get_inequalities(), get_generators().

The differences that matter:
- Every computation is exact, whatever the number type (a float is read as the double it
  is: 0.1 is the double nearest 1/10). The number type only says how results are given:
  polycone.cdd gives floats (each correctly rounded from the exact answer), polycone.cdd.gmp
  Fractions. So cddlib's float-only failures ("numerical inconsistency") never happen.
- A conversion (polyhedron_from_matrix, Polyhedron) is minimal: no redundant rows, one row
  per vertex, ray or facet, a basis of the lines or equalities. polyhedron_from_matrix
  lists them in the order of cddlib's double description for its row_order (LEX_MIN by
  default; MAX_INDEX, MIN_INDEX, LEX_MAX, MIN_CUTOFF, MAX_CUTOFF; MIX_CUTOFF on most
  inputs), scaled as cddlib scales them, from a model of that algorithm checked against
  cddlib (it agreed on 99-100% of random small inputs, the misses with parallel rows).
  Where the model and polycone's exact answer differ as sets (never seen), for
  RANDOM_ROW, and for inputs too large for the Python model (rows times output rows
  squared above 3e6, or its work budget spent), polycone's canonical order is used.
  Incidences and adjacencies follow the order given.
- An LP's optimal solution is an optimal vertex (the variables that the constraints leave
  undetermined set to 0); the dual solution lists the rows with a nonzero multiplier in
  row order, where cddlib lists its final basis in its pivoting order.
"""
from __future__ import annotations

import enum
import math
from fractions import Fraction
from numbers import Integral
from typing import Any, Callable, FrozenSet, Iterable, Iterator, List, Optional, Sequence, Set, Tuple, Union

from .. import _polycone
from .._results import CddMatrix

# ----------------------------------------------------------------------------------------
# enums (cddlib's values)


class RepType(enum.IntEnum):
    """The representation of a Matrix: UNSPECIFIED, INEQUALITY (H: rows b A meaning
    b + A x >= 0) or GENERATOR (V: rows 0 u are rays, 1 v points)."""

    UNSPECIFIED = 0
    INEQUALITY = 1
    GENERATOR = 2


class RowOrderType(enum.IntEnum):
    """cddlib's row orders for its double description. Accepted by polyhedron_from_matrix;
    polycone's conversion does not depend on them."""

    MAX_INDEX = 0
    MIN_INDEX = 1
    MIN_CUTOFF = 2
    MAX_CUTOFF = 3
    MIX_CUTOFF = 4
    LEX_MIN = 5
    LEX_MAX = 6
    RANDOM_ROW = 7


class LPObjType(enum.IntEnum):
    """A linear program's objective: NONE, MAX or MIN."""

    NONE = 0
    MAX = 1
    MIN = 2


class LPSolverType(enum.IntEnum):
    """cddlib's LP solvers (recorded; polycone's exact simplex answers either way)."""

    CRISS_CROSS = 0
    DUAL_SIMPLEX = 1


class LPStatusType(enum.IntEnum):
    """The status of a LinProg: UNDECIDED before linprog_solve, then OPTIMAL, INCONSISTENT
    (no feasible point), DUAL_INCONSISTENT (unbounded), STRUC_DUAL_INCONSISTENT (the
    objective is not a combination of the constraints' rows: unbounded, or infeasible, as
    the constraints alone show)."""

    UNDECIDED = 0
    OPTIMAL = 1
    INCONSISTENT = 2
    DUAL_INCONSISTENT = 3
    STRUC_INCONSISTENT = 4
    STRUC_DUAL_INCONSISTENT = 5
    UNBOUNDED = 6
    DUAL_UNBOUNDED = 7


class NumberType(str, enum.Enum):
    FLOAT = "float"
    FRACTION = "fraction"


# ----------------------------------------------------------------------------------------
# numbers


def _is_float(x: Any) -> bool:
    return isinstance(x, float) or type(x).__name__ in ("float16", "float32", "float64", "longdouble", "float128")


def _number_type_of(rows: Sequence[Sequence[Any]]) -> str:
    # pycddlib 2: "float" as soon as one entry is a float, else "fraction"
    for row in rows:
        for x in row:
            if _is_float(x):
                return "float"
    return "fraction"


def _entry(x: Any, number_type: str) -> Any:
    # pycddlib 2's Matrix: floats, or ints and Fractions
    if number_type == "float":
        return float(x) if not isinstance(x, str) else float(Fraction(x))
    if isinstance(x, bool):
        raise _polycone.InputError(f"expected a number, got the bool {x!r}")
    if isinstance(x, Integral):
        return int(x)
    f = Fraction(x) if not _is_float(x) else Fraction(float(x))
    return int(f) if f.denominator == 1 else f


def _float_entry(x: Any) -> float:
    # pycddlib 3's cdd: any real number (int, float, Fraction, numpy scalars), as a double
    if isinstance(x, (str, bytes)) or not hasattr(x, "__float__"):
        raise TypeError(f"must be real number, not {type(x).__name__}")
    return float(x)


def _gmp_entry(x: Any) -> Fraction:
    # pycddlib 3's cdd.gmp: anything with numerator and denominator (int, Fraction, numpy
    # integers, gmpy2's mpz and mpq); floats are refused as pycddlib refuses them
    num, den = x.numerator, x.denominator
    return Fraction(int(num), int(den))


def _exact(x: Any) -> Fraction:
    return x if isinstance(x, Fraction) else Fraction(x)


def _rows_of(array: Any) -> List[List[Any]]:
    return [list(r) for r in array]


# ----------------------------------------------------------------------------------------
# Matrix


class Matrix:
    """A cdd matrix: an array [b A] of rows, the rows in lin_set being equalities (H) or
    lines (V), with a rep_type and an optional objective (obj_type, obj_func).

    H-representation: the points x with 0 <= b_i + A_i x (= for i in lin_set).
    V-representation: the convex hull of the points v with rows (1, v) (any row (t, v) with
    t > 0 is the point v / t), plus the cone of the rays u with rows (0, u), plus the span
    of the lin_set rows.
    pycddlib 3 makes it with matrix_from_array; Matrix(rows, linear, number_type) is
    pycddlib 2's constructor."""

    def __init__(self, rows: Iterable[Sequence[Any]], linear: bool = False, number_type: Optional[str] = None,
                 *, tolerance: Optional[float] = None):
        if tolerance is not None:
            _polycone._exact_vector([], tolerance=tolerance, name="tolerance")  # checks it
        self._tolerance = tolerance
        rows = _rows_of(rows)
        if number_type is None:
            number_type = _number_type_of(rows)
        number_type = str(getattr(number_type, "value", number_type))
        if number_type not in ("float", "fraction"):
            raise _polycone.InputError(f"number_type: expected 'float' or 'fraction', got {number_type!r}")
        self._number_type = number_type
        self._convert: Callable[[Any], Any] = None  # type: ignore[assignment]
        self._rows: List[tuple] = []
        self._col_size: Optional[int] = None
        self._lin_set: FrozenSet[int] = frozenset()
        self._rep_type: RepType = RepType.UNSPECIFIED
        self._obj_type: LPObjType = LPObjType.NONE
        self._obj_func: Optional[tuple] = None
        self._gmp = False  # pycddlib 3's cdd.gmp: every entry a Fraction
        self.extend(rows, linear)

    def _value(self, x: Fraction) -> Any:
        """An exact result as this matrix's number type."""
        if self._number_type == "float":
            return float(x)
        if self._gmp:
            return Fraction(x)
        return int(x) if x.denominator == 1 else x

    def _new(self) -> "Matrix":
        m = Matrix([], number_type=self._number_type, tolerance=self._tolerance)
        m._gmp = self._gmp
        return m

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
        """The rows of linearity: equalities (H) or lines (V)."""
        return self._lin_set

    @lin_set.setter
    def lin_set(self, value: Iterable[int]) -> None:
        s = frozenset(int(i) for i in value)
        for i in s:
            if not 0 <= i < len(self._rows):
                raise IndexError(f"lin_set: row {i} out of range ({len(self._rows)} rows)")
        self._lin_set = s

    @property
    def rep_type(self) -> RepType:
        """INEQUALITY (H), GENERATOR (V) or UNSPECIFIED."""
        return self._rep_type

    @rep_type.setter
    def rep_type(self, value: Any) -> None:
        self._rep_type = RepType(value)

    def extend(self, rows: Iterable[Sequence[Any]], linear: bool = False) -> None:
        """Appends rows (as equalities or lines when linear)."""
        start = len(self._rows)
        conv = (lambda x: _entry(x, self._number_type)) if self._convert is None else self._convert
        for k, row in enumerate(_rows_of(rows)):
            if self._col_size is None:
                self._col_size = len(row)
            if len(row) != self._col_size:
                raise _polycone.InputError(f"rows[{k}]: expected {self._col_size} numbers, got {len(row)}")
            self._rows.append(tuple(conv(x) for x in row))
        if linear:
            self._lin_set = self._lin_set | frozenset(range(start, len(self._rows)))

    def copy(self) -> "Matrix":
        m = self._new()
        m._convert = self._convert
        m._rows, m._col_size, m._lin_set, m._rep_type = list(self._rows), self._col_size, self._lin_set, self._rep_type
        m._obj_type, m._obj_func = self._obj_type, self._obj_func
        return m

    def canonicalize(self) -> Tuple[FrozenSet[int], FrozenSet[int]]:
        """pycddlib 2: matrix_canonicalize in place; returns (implicit linearities,
        redundant rows), as frozensets of the original row indices."""
        lin, red, _ = matrix_canonicalize(self)
        return frozenset(lin), frozenset(red)

    def __len__(self) -> int:
        return len(self._rows)

    def __getitem__(self, key: Union[int, slice]) -> Any:
        if isinstance(key, slice):
            return tuple(self._rows[key])
        return self._rows[key]

    def __iter__(self) -> Iterator[tuple]:
        return iter(self._rows)

    def __str__(self) -> str:
        if self._number_type == "float" and not self._gmp and self._convert is not None:
            return _float_text(self)
        return _polycone._cdd_to_string(self._to_polycone("H" if self._rep_type != RepType.GENERATOR else "V"))

    def __repr__(self) -> str:
        return f"<polycone.cdd.Matrix {self.row_size}x{self.col_size} {self._number_type} {self._rep_type.name}>"

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["_convert"] = None if self._convert is None else ("gmp" if self._gmp else "float")
        return state

    def __setstate__(self, state: dict) -> None:
        conv = state.pop("_convert")
        self.__dict__.update(state)
        self._convert = None if conv is None else (_gmp_entry if conv == "gmp" else _float_entry)

    # --- pycddlib 3.x ---
    @property
    def array(self) -> List[List[Any]]:
        """The rows [b A], as lists."""
        return [list(r) for r in self._rows]

    @property
    def obj_type(self) -> LPObjType:
        """The objective: NONE, MAX or MIN (for linprog_from_matrix)."""
        return self._obj_type

    @obj_type.setter
    def obj_type(self, value: Any) -> None:
        self._obj_type = LPObjType(value)

    @property
    def obj_func(self) -> List[Any]:
        """The objective function gamma + c.x as the row [gamma c] (zeros by default)."""
        if self._obj_func is None:
            return [self._value(Fraction(0)) for _ in range(self.col_size)]
        return list(self._obj_func)

    @obj_func.setter
    def obj_func(self, value: Sequence[Any]) -> None:
        value = list(value)
        if len(value) != self.col_size:
            raise ValueError("objective function does not match matrix column size")
        conv = self._convert or (lambda x: _entry(x, self._number_type))
        self._obj_func = tuple(conv(x) for x in value)

    # --- polycone ---
    def _exact_rows(self) -> List[List[Fraction]]:
        if self._tolerance is None or self._number_type != "float":
            return [[_exact(x) for x in r] for r in self._rows]
        # floats as users mean them: each row read as Cone.from_face reads one (docs/PYTHON.md)
        return [[Fraction(x) for x in _polycone._exact_vector(list(r), tolerance=self._tolerance, name=f"rows[{i}]")]
                for i, r in enumerate(self._rows)]

    def _to_polycone(self, representation: str) -> CddMatrix:
        number_type = "real" if self._number_type == "float" else "rational"
        return CddMatrix(representation, [list(r) for r in self._rows], sorted(self._lin_set), number_type,
                         self._col_size)

    def _set_exact(self, rows: Sequence[Sequence[Fraction]], lin_set: Iterable[int], col_size: Optional[int] = None) -> None:
        self._rows = [tuple(self._value(_exact(x)) for x in r) for r in rows]
        if col_size is not None:
            self._col_size = col_size
        self._lin_set = frozenset(lin_set)

    @classmethod
    def _from_polycone(cls, m: CddMatrix, like: "Matrix") -> "Matrix":
        out = like._new()
        out._convert = like._convert
        out._col_size = m.cols
        out._set_exact(m.rows, m.linearity)
        out._rep_type = RepType.INEQUALITY if m.representation == "H" else RepType.GENERATOR
        return out


def _float_text(mat: Matrix) -> str:
    # cddlib's text of a real matrix: integers as " %2d", others as " % .9E"
    lines = []
    if mat.rep_type == RepType.INEQUALITY:
        lines.append("H-representation")
    elif mat.rep_type == RepType.GENERATOR:
        lines.append("V-representation")
    if mat.lin_set:
        lines.append("linearity %d %s" % (len(mat.lin_set), " ".join(str(i + 1) for i in sorted(mat.lin_set))))
    lines.append("begin")
    lines.append(" %d %d real" % (mat.row_size, mat.col_size))

    def number(x: float) -> str:
        if x == int(x) and abs(x) < 2**63:
            return " %2d" % int(x)
        return " % .9E" % x

    for row in mat._rows:
        lines.append("".join(number(x) for x in row))
    lines.append("end")
    return "\n".join(lines)


class Polyhedron:
    """The polyhedron of a Matrix whose rep_type is INEQUALITY or GENERATOR; the other
    representation is computed exactly (and minimal) when made."""

    def __init__(self, mat: Matrix):
        if mat.rep_type not in (RepType.INEQUALITY, RepType.GENERATOR):
            raise _polycone.InputError("Polyhedron: set the matrix's rep_type to RepType.INEQUALITY or RepType.GENERATOR")
        if mat.col_size == 0:
            raise _polycone.InputError("Polyhedron: the matrix has no columns")
        self._input = mat.copy()
        self._other: Optional[Matrix] = None

    @property
    def rep_type(self) -> RepType:
        """The representation of the input."""
        return self._input.rep_type

    def _converted(self) -> Matrix:
        if self._other is None:
            self._out_exact: List[List[Fraction]] = []
            if self._input.col_size == 0:
                out = self._input._new()
                out._convert = self._input._convert
                out._col_size = 0
                out.rep_type = RepType.GENERATOR if self._input.rep_type == RepType.INEQUALITY else RepType.INEQUALITY
                self._other = out
            else:
                std = _standard_lines(self._input)
                out = _polycone._convert(std, False, 1_000_000, None)
                if len(std.linearity) < len(self._input.lin_set):
                    out = _without_trivial_rows(out)
                out = _in_cdd_order(self._input, getattr(self, "_row_order", RowOrderType.LEX_MIN), out)
                self._other = Matrix._from_polycone(out, self._input)
                self._out_exact = [[Fraction(x) for x in r] for r in out.rows]
        return self._other

    def get_inequalities(self) -> Matrix:
        """The H-representation: the input when it is one, else the minimal facets (rows
        b A) and equalities (lin_set) of the generators' hull."""
        return self._input.copy() if self._input.rep_type == RepType.INEQUALITY else self._converted().copy()

    def get_generators(self) -> Matrix:
        """The V-representation: the input when it is one, else the vertices (rows 1 v),
        extreme rays (0 u) and a basis of the lines (lin_set) of the inequalities' set."""
        return self._input.copy() if self._input.rep_type == RepType.GENERATOR else self._converted().copy()

    def __repr__(self) -> str:
        return f"<polycone.cdd.Polyhedron from a {self._input.rep_type.name} matrix>"


def _standard_lines(mat: Matrix) -> CddMatrix:
    """mat for polycone's conversion. A V line (t, v) with t != 0 (pycddlib's "nonstandard"
    V-representation: the line through v / t) becomes the point v / t, and t / s of it is
    taken off every other generator (s, w) so that they have first entry 0: the same
    polyhedron."""
    rows = mat._exact_rows()
    lin = set(mat.lin_set)
    if mat.rep_type == RepType.GENERATOR:
        line = next((i for i in sorted(lin) if rows[i][0] != 0), None)
        if line is not None:
            L = rows[line]
            for i in range(len(rows)):
                if i != line:
                    f = rows[i][0] / L[0]
                    rows[i] = [a - f * b for a, b in zip(rows[i], L)]
            rows[line] = [Fraction(1)] + [x / L[0] for x in L[1:]]
            lin.discard(line)
    rep = "H" if mat.rep_type == RepType.INEQUALITY else "V"
    return CddMatrix(rep, rows, sorted(lin), "rational", mat.col_size)


def _without_trivial_rows(h: CddMatrix) -> CddMatrix:
    """h without its inequalities that read c x_0 >= 0 modulo its equalities (the face at
    infinity of the cone _standard_lines made: no constraint on the polyhedron; the line
    through a point, as pycddlib reads it, has no such face)."""
    rows = [[Fraction(x) for x in r] for r in h.rows]
    eqs = [rows[i] for i in h.linearity]
    e0 = [Fraction(1)] + [Fraction(0)] * (h.cols - 1)
    base = _rank(eqs + [e0])
    keep = [i for i in range(len(rows)) if i in h.linearity or _rank(eqs + [e0, rows[i]]) > base]
    lin = [k for k, i in enumerate(keep) if i in h.linearity]
    return CddMatrix(h.representation, [h.rows[i] for i in keep], lin, h.number_type, h.cols)


def _echelon(vs: Sequence[Sequence[Fraction]]) -> List[Tuple[int, List[Fraction]]]:
    """(pivot column, row) pairs of a reduced echelon basis of the span of vs."""
    basis: List[Tuple[int, List[Fraction]]] = []
    for v in vs:
        r = _reduced(v, basis)
        p = next((j for j, x in enumerate(r) if x != 0), None)
        if p is None:
            continue
        r = [x / r[p] for x in r]
        basis = [(q, [a - b[p] * c for a, c in zip(b, r)] if b[p] != 0 else b) for q, b in basis]
        basis.append((p, r))
    return basis


def _reduced(v: Sequence[Fraction], basis: List[Tuple[int, List[Fraction]]]) -> List[Fraction]:
    """v minus the combination of the echelon basis that zeroes its pivot columns."""
    r = list(v)
    for p, b in basis:
        if r[p] != 0:
            f = r[p]
            r = [a - f * c for a, c in zip(r, b)]
    return r


def _direction(v: Sequence[Fraction]) -> Tuple[Fraction, ...]:
    m = next(abs(x) for x in v if x != 0)
    return tuple(x / m for x in v)


def _in_cdd_order(mat: Matrix, row_order: Any, out: CddMatrix) -> CddMatrix:
    """out (polycone's exact minimal conversion of mat) in cddlib's order and scaling, as the
    model above gives them, when the model's rows are out's rows up to positive scaling
    (the trivial row e0 aside) and its lines or equalities span the same space; else out."""
    rep = "H" if mat.rep_type == RepType.INEQUALITY else "V"
    return _ordered_as_cdd(mat._exact_rows(), mat.lin_set, rep, int(row_order), out)


def _ordered_as_cdd(rows: List[List[Fraction]], lin_set: Iterable[int], rep: str, kind: int,
                    out: CddMatrix) -> CddMatrix:
    """_in_cdd_order on the exact rows of an H or V matrix."""
    if kind == RowOrderType.RANDOM_ROW or not rows or len(rows) * len(out.rows) ** 2 > _DD_MAX_SIZE:
        return out
    try:
        got, got_lin = _dd_output(rows, lin_set, rep, kind)
    except (ValueError, StopIteration, ZeroDivisionError):
        return out
    ours = [[Fraction(x) for x in r] for r in out.rows]
    e0 = (Fraction(1),) + (Fraction(0),) * (len(rows[0]) - 1)

    a = [got[i] for i in got_lin]
    b = [ours[i] for i in out.linearity]
    if not (_rank(a) == _rank(b) == _rank(a + b)):
        return out
    span = _echelon(a)
    trivial = tuple(_reduced(e0, span))

    def directions(vs: List[List[Fraction]], lin: Iterable[int]) -> Set[Tuple[Fraction, ...]]:
        # the rows outside lin modulo the span of lin, up to positive scaling, e0 aside
        skip = set(lin)
        out_set = set()
        for i, v in enumerate(vs):
            r = tuple(_reduced(v, span))
            if i not in skip and any(r) and r != trivial:
                out_set.add(_direction(r))
        return out_set - ({_direction(trivial)} if any(trivial) else set())

    if directions(got, got_lin) != directions(ours, out.linearity):
        return out
    return CddMatrix(out.representation, got, sorted(got_lin), out.number_type, out.cols)


class _Polyhedron3(Polyhedron):
    # pycddlib 3's Polyhedron: made by polyhedron_from_matrix (an empty matrix allowed)
    def __init__(self, mat: Matrix):  # noqa: D107 (no super().__init__: its checks differ)
        self._input = mat.copy()
        self._other = None


# ----------------------------------------------------------------------------------------
# cddlib's output order: a model of its double description (Fukuda and Prodon, "Double
# description method revisited"; the row orders of cddlib's reference manual), written from
# that description and checked against cddlib as a test-only oracle on random inputs. It only
# orders (and scales, as cddlib does: a vertex with x0 = 1, a ray or inequality divided by
# its smallest nonzero absolute entry) the exact minimal output of polycone's conversion;
# when the two differ as sets, or the input is too large for this Python model (a size
# bound and a budget of work), polycone's own order is kept.

_DD_INF = 1 << 60
_DD_BUDGET = 600_000  # the model's work (ray visits) before it gives up: polycone's order is used
_DD_MAX_SIZE = 3_000_000  # rows x output rows^2 above which the model is not tried


class _DDTooBig(ValueError):
    pass


def _dd_int_rows(rows):
    """Each row times the positive lcm of its denominators: integer rows with the same signs
    on every vector, so the same double description."""
    out = []
    for r in rows:
        m = 1
        for x in r:
            m = m * x.denominator // math.gcd(m, x.denominator)
        out.append([int(x * m) for x in r])
    return out


def _dd_primitive(v):
    g = 0
    for x in v:
        g = math.gcd(g, x)
    return v if g <= 1 else [x // g for x in v]


def _dd_idot(u, v):
    return sum(a * b for a, b in zip(u, v) if a and b)


def _dd_scaled(v):
    """v divided by its smallest nonzero absolute entry, as cddlib scales a new ray."""
    m = min((abs(x) for x in v if x != 0), default=None)
    return [Fraction(x) for x in v] if m is None else [Fraction(x, m) for x in v]


def _dd_row_order(rows, kind):
    """The rows in cddlib's order (its reference manual): MAX_INDEX from the last row,
    MIN_INDEX from the first, LEX_MIN (default) and LEX_MAX lexicographically."""
    idx = list(range(len(rows)))
    if kind == RowOrderType.MAX_INDEX:
        return idx[::-1]
    if kind == RowOrderType.MIN_INDEX:
        return idx
    if kind == RowOrderType.LEX_MAX:
        return sorted(idx, key=lambda i: (tuple(rows[i]), -i), reverse=True)
    return sorted(idx, key=lambda i: (tuple(rows[i]), i))


def _dd_basis(rows, order, d):
    """The first rows in `order` each independent of those before, with their pivot columns
    (the first column not yet used where the reduced row is nonzero), sorted by column."""
    reduced, used, out = [], set(), []
    for i in order:
        r = [Fraction(x) for x in rows[i]]
        for p, q in reduced:
            if r[p] != 0:
                f = r[p] / q[p]
                r = [a - f * b for a, b in zip(r, q)]
        p = next((j for j in range(d) if j not in used and r[j] != 0), None)
        if p is None:
            continue
        reduced.append((p, r))
        used.add(p)
        out.append((i, p))
        if len(out) == d:
            break
    if len(out) < d:
        raise ValueError("not full rank")
    out.sort(key=lambda t: t[1])
    return out


def _dd_solve(M, rhs):
    n = len(M)
    T = [[Fraction(x) for x in M[i]] + [Fraction(rhs[i])] for i in range(n)]
    for c in range(n):
        pr = next(i for i in range(c, n) if T[i][c] != 0)
        T[c], T[pr] = T[pr], T[c]
        for i in range(n):
            if i != c and T[i][c] != 0:
                f = T[i][c] / T[c][c]
                T[i] = [a - f * b for a, b in zip(T[i], T[c])]
    return [T[i][n] / T[i][i] for i in range(n)]


def _dd_initial(rows, basis, eqs):
    """The initial simplicial cone's rays (primitive integer vectors), one per basis row
    (positive on it, zero on the others), in pivot column order; those of equality rows
    left out."""
    B = [rows[i] for i, _ in basis]
    d = len(B)
    out = []
    for t, (i, _) in enumerate(basis):
        if i in eqs:
            continue
        x = _dd_solve(B, [int(k == t) for k in range(d)])
        m = 1
        for y in x:
            m = m * y.denominator // math.gcd(m, y.denominator)
        out.append(_dd_primitive([int(y * m) for y in x]))
    return out


def _dd_rays(rows, kind, eq=()):
    """The extreme rays of the pointed cone {z : rows . z >= 0, = 0 for eq} (rows of full
    column rank), as primitive integer vectors in the order of cddlib's double description
    for the row order kind. Raises ValueError when too large for this model."""
    rows = _dd_int_rows(rows)
    if kind in (RowOrderType.MIN_CUTOFF, RowOrderType.MAX_CUTOFF, RowOrderType.MIX_CUTOFF):
        return _dd_dynamic(rows, kind, set(eq))
    return _dd_ordered(rows, kind, set(eq))


class _DDWork:
    def __init__(self):
        self.left = _DD_BUDGET

    def spend(self, n):
        self.left -= n
        if self.left < 0:
            raise _DDTooBig("too large for the order model")


def _dd_adjacent(z1, z2, zs, d, work):
    """Combinatorial adjacency: the common zero set (bit mask) has at least d - 2 rows and
    lies in no other ray's zero set."""
    c = z1 & z2
    if bin(c).count("1") < d - 2:
        return False
    work.spend(len(zs))
    n = 0
    for z in zs:
        if c & ~z == 0:
            n += 1
            if n > 2:
                return False
    return True


def _dd_dynamic(rows, kind, eqs):
    # Cutoff orders: the next row is the one cutting off the fewest (MIN_CUTOFF) or most
    # (MAX_CUTOFF) rays, the two alternating for MIX_CUTOFF, ties to the lowest index; the
    # new rays from every adjacent pair (combinatorial test), appended after the kept rays.
    d = len(rows[0])
    work = _DDWork()
    base = _dd_row_order(rows, RowOrderType.LEX_MIN)
    order = [i for i in base if i in eqs] + [i for i in base if i not in eqs]
    basis = _dd_basis(rows, order, d)
    rays = _dd_initial(rows, basis, eqs)
    added = [i for i, _ in basis]
    zs = [sum(1 << j for j in added if _dd_idot(rows[j], r) == 0) for r in rays]
    rest = [i for i in order if i not in set(added)]
    step = 0
    while rest:
        work.spend(len(rays) * len(rest))
        counts = [(sum(1 for r in rays if _dd_idot(rows[i], r) < 0), i) for i in rest]
        if kind == RowOrderType.MIN_CUTOFF or (kind == RowOrderType.MIX_CUTOFF and step % 2 == 0):
            c, i = min(counts, key=lambda t: (t[0], t[1]))
        else:
            c, i = max(counts, key=lambda t: (t[0], -t[1]))
        step += 1
        rest.remove(i)
        vals = [_dd_idot(rows[i], r) for r in rays]
        bit = 1 << i
        if c == 0:
            zs = [z | bit if v == 0 else z for z, v in zip(zs, vals)]
            continue
        pos = [k for k in range(len(rays)) if vals[k] > 0]
        neg = [k for k in range(len(rays)) if vals[k] < 0]
        new, newz = [], []
        for q in neg[::-1]:
            for p in pos:
                if not _dd_adjacent(zs[p], zs[q], zs, d, work):
                    continue
                v = _dd_primitive([vals[p] * b - vals[q] * a for a, b in zip(rays[p], rays[q])])
                new.append(v)
                newz.append(sum(1 << j for j in added if _dd_idot(rows[j], v) == 0) | bit)
        keep = [k for k in range(len(rays)) if vals[k] >= 0]
        rays = [rays[k] for k in keep] + new
        zs = [zs[k] | (bit if vals[k] == 0 else 0) for k in keep] + newz
        added.append(i)
    return rays


def _dd_ordered(rows, kind, eqs):
    # Pre-ordered rows (Fukuda and Prodon's edge lists): each adjacent pair of rays is kept
    # in the list of the first later row that separates them, and the new rays of a row
    # come from its list. After a row the rays are: those positive on it (in reverse),
    # the new ones, those on its hyperplane. A row cutting nothing is skipped, its reversal
    # of the rays showing at the next row that cuts (the first row is always processed).
    # The pairs on a row's hyperplane are tested in the order of the first later row each
    # ray violates, and pairs of rays both on it are registered again there.
    d = len(rows[0])
    work = _DDWork()
    order = _dd_row_order(rows, kind)
    order = [i for i in order if i in eqs] + [i for i in order if i not in eqs]
    basis = _dd_basis(rows, order, d)
    bset = {i for i, _ in basis}
    seq = [i for i in order if i not in bset]
    added = [i for i, _ in basis]

    class Ray:
        __slots__ = ("v", "first", "z")

    def make(v, z):
        r = Ray()
        r.v = v
        r.z = z
        work.spend(len(seq))
        r.first = next((k for k, i in enumerate(seq) if _dd_idot(rows[i], v) < 0), _DD_INF)
        return r

    rays = [make(v, sum(1 << j for j in added if _dd_idot(rows[j], v) == 0)) for v in _dd_initial(rows, basis, eqs)]
    edges = [[] for _ in seq]

    def add_edge(r1, r2):
        if r1.first != r2.first and min(r1.first, r2.first) != _DD_INF:
            edges[min(r1.first, r2.first)].append((r1, r2))

    for a in range(len(rays)):
        for b in range(a + 1, len(rays)):
            add_edge(rays[a], rays[b])
    pending = []
    for k, i in enumerate(seq):
        row = rows[i]
        bit = 1 << i
        work.spend(len(rays))
        vals = {id(r): _dd_idot(row, r.v) for r in rays}
        for r in rays:
            if vals[id(r)] == 0:
                r.z |= bit
        added.append(i)
        if k > 0 and not any(v < 0 for v in vals.values()):
            pending.append(row)
            continue
        for prow in pending:
            pv = {id(r): _dd_idot(prow, r.v) for r in rays}
            rays = [r for r in rays if pv[id(r)] > 0][::-1] + [r for r in rays if pv[id(r)] == 0]
        pending = []
        pos = [r for r in rays if vals[id(r)] > 0]
        zero = [r for r in rays if vals[id(r)] == 0]
        new = []
        for r1, r2 in edges[k]:
            v1, v2 = vals[id(r1)], vals[id(r2)]
            if v1 < 0:
                r1, r2, v1, v2 = r2, r1, v2, v1
            if v1 > 0 > v2:
                nv = _dd_primitive([v1 * b - v2 * a for a, b in zip(r1.v, r2.v)])
                work.spend(len(added))
                new.append((make(nv, sum(1 << j for j in added if _dd_idot(rows[j], nv) == 0)), r1))
        edges[k] = []
        newr = [n for n, _ in new]
        rays = pos[::-1] + newr + zero
        zs = [r.z for r in rays]
        for n, p in reversed(new):
            if _dd_adjacent(p.z, n.z, zs, d, work):
                add_edge(p, n)
        on = {id(r) for r in zero}
        for f in range(k + 1, len(edges)):
            if edges[f]:
                edges[f] = [e for e in edges[f] if not (id(e[0]) in on and id(e[1]) in on)]
        hyp = sorted(newr + zero, key=lambda r: r.first)
        for a in range(len(hyp)):
            for b in range(a + 1, len(hyp)):
                if _dd_adjacent(hyp[a].z, hyp[b].z, zs, d, work):
                    add_edge(hyp[a], hyp[b])
    return [r.v for r in rays]


def _dd_independent_cols(rows, ncols):
    """The first independent columns of rows, in column order."""
    red, out = [], []
    m = len(rows)
    for j in range(ncols):
        c = [rows[i][j] for i in range(m)]
        for p, q in red:
            if c[p] != 0:
                f = c[p] / q[p]
                c = [a - f * b for a, b in zip(c, q)]
        p = next((i for i in range(m) if c[i] != 0), None)
        if p is not None:
            red.append((p, c))
            out.append(j)
    return out


def _dd_lines(rows, S, ncols):
    """A basis of the lineality space {z : rows . z = 0}: for each column j not in S, the z
    with z_j = 1, zero on the other such columns."""
    out = []
    n = len(S)
    for j in range(ncols):
        if j in S:
            continue
        T = [[r[c] for c in S] + [-r[j]] for r in rows]
        piv, rr = [], 0
        for c in range(n):
            pr = next((i for i in range(rr, len(T)) if T[i][c] != 0), None)
            if pr is None:
                continue
            T[rr], T[pr] = T[pr], T[rr]
            for i in range(len(T)):
                if i != rr and T[i][c] != 0:
                    f = T[i][c] / T[rr][c]
                    T[i] = [a - f * b for a, b in zip(T[i], T[rr])]
            piv.append(c)
            rr += 1
        x = [Fraction(0)] * ncols
        x[j] = Fraction(1)
        for i, c in enumerate(piv):
            x[S[c]] = T[i][n] / T[i][c]
        out.append(x)
    return out


def _dd_cone(rows, eq, kind):
    """(rays, lines) of {z : rows . z >= 0, = 0 for eq}: the double description on the
    first independent columns, the lineality space after it."""
    ncols = len(rows[0])
    S = _dd_independent_cols(rows, ncols)
    lines = _dd_lines(rows, S, ncols)
    if not S:
        return [], lines
    full = []
    for v in _dd_rays([[r[c] for c in S] for r in rows], kind, eq):
        x = [0] * ncols
        for k, c in enumerate(S):
            x[c] = v[k]
        full.append(_dd_scaled(x))
    return full, lines


def _dd_output(rows, lin, rep, kind):
    """(rows, lin_set) of cddlib's output for an H or V matrix (the model): an H input gets
    the row x0 >= 0 when some b is nonzero (a homogeneous one is a cone in the other
    columns); vertices are scaled to x0 = 1; lines and equalities come last."""
    rows = [[Fraction(x) for x in r] for r in rows]
    n = len(rows[0])
    hom = all(r[0] == 0 for r in rows)
    if rep == "H" and not hom:
        M = rows + [[Fraction(1)] + [Fraction(0)] * (n - 1)]
    else:
        M = [r[1:] for r in rows] if hom else rows
    rays, lines = _dd_cone(M, sorted(lin), kind)
    if hom:
        rays = [[Fraction(0)] + r for r in rays]
        lines = [[Fraction(0)] + r for r in lines]
    if rep == "H":
        rays = [[x / r[0] for x in r] if r[0] else r for r in rays]
        if hom and not rays:
            rays = [[Fraction(int(j == 0)) for j in range(n)]]
        if not hom and not any(r[0] > 0 for r in rays):
            return [], set()
    return rays + lines, set(range(len(rays), len(rays) + len(lines)))


# ----------------------------------------------------------------------------------------
# exact linear algebra on lists of Fractions


def _dot(u: Sequence[Fraction], v: Sequence[Fraction]) -> Fraction:
    return sum((a * b for a, b in zip(u, v)), Fraction(0))


def _row_basis(rows: Sequence[Sequence[Fraction]], cols: Sequence[int], order: Iterable[int]) -> Tuple[List[int], List[int]]:
    """Gaussian elimination over the rows in `order`, restricted to the columns `cols`:
    each row independent of the rows before it is kept, its pivot the first of `cols`
    (in order) where its reduced entry is nonzero. Returns (basis rows, pivot columns)."""
    reduced: List[Tuple[int, List[Fraction]]] = []  # (pivot column, reduced row)
    basis_rows: List[int] = []
    pivots: List[int] = []
    for i in order:
        r = [Fraction(rows[i][j]) for j in range(len(rows[i]))]
        for p, q in reduced:
            if r[p] != 0:
                f = r[p] / q[p]
                r = [a - f * b for a, b in zip(r, q)]
        p = next((j for j in cols if r[j] != 0), None)
        if p is None:
            continue
        reduced.append((p, r))
        basis_rows.append(i)
        pivots.append(p)
    return basis_rows, pivots


def _independent_columns(rows: Sequence[Sequence[Fraction]], cols: Sequence[int]) -> List[int]:
    """The columns (of `cols`, in order) each independent of the ones before it."""
    if not rows:
        return []
    transposed = [[rows[i][j] for i in range(len(rows))] for j in range(len(rows[0]))]
    kept, _ = _row_basis(transposed, range(len(rows)), cols)
    return kept


def _rank(rows: Sequence[Sequence[Fraction]]) -> int:
    if not rows:
        return 0
    return len(_row_basis(rows, range(len(rows[0])), range(len(rows)))[0])


def _normalized(v: Sequence[Fraction]) -> List[Fraction]:
    """v divided by its smallest nonzero absolute entry (cddlib's scaling of new rows)."""
    m = min((abs(x) for x in v if x != 0), default=None)
    return list(v) if m is None else [x / m for x in v]


# ----------------------------------------------------------------------------------------
# the exact LP (polycone's simplex, io::solve_cdd_lp)


class _LP:
    def __init__(self, status: str, x: List[Fraction], value: Fraction, y: List[Fraction]):
        self.status, self.x, self.value, self.y = status, x, value, y


def _solve(rows: Sequence[Sequence[Fraction]], lin: Iterable[int], objective: Sequence[Fraction], maximize: bool,
           variables: Optional[Sequence[int]] = None) -> _LP:
    """Optimizes objective[0] + objective[1:].x subject to rows (b + a.x >= 0, = 0 in lin).
    Only the variables listed (1-based columns) are free; the others are 0. x has every
    variable."""
    n = len(objective)
    cols = [0] + list(range(1, n) if variables is None else variables)
    sub = [[r[j] for j in cols] for r in rows]
    status, x, value, y, _ = _polycone._cdd_lp(sub, sorted(lin), [objective[j] for j in cols], maximize)
    full = [Fraction(0)] * (n - 1)
    for k, j in enumerate(cols[1:]):
        if x:
            full[j - 1] = Fraction(x[k])
    return _LP(status, full, Fraction(value), [Fraction(t) for t in y])


def _vertex_solve(rows: Sequence[Sequence[Fraction]], lin: Iterable[int], objective: Sequence[Fraction],
                  maximize: bool) -> _LP:
    """_solve with the variables the rows leave undetermined set to 0: those whose column
    depends on the columns before it, so that the optimum found is a vertex."""
    n = len(objective)
    variables = _independent_columns(rows, range(1, n)) if rows else []
    return _solve(rows, lin, objective, maximize, variables)


# ----------------------------------------------------------------------------------------
# row checks: redundancy, strong redundancy, implicit linearity


def _check_row(mat: Matrix, row: int) -> None:
    if mat.rep_type not in (RepType.INEQUALITY, RepType.GENERATOR):
        raise ValueError("rep_type must be INEQUALITY or GENERATOR")
    if row in mat.lin_set:
        raise ValueError("row must not be in lin_set")
    if not 0 <= row < mat.row_size:
        raise IndexError("row out of range")


def _system(mat: Matrix) -> Tuple[List[List[Fraction]], bool]:
    """The rows as LP constraints: H rows b + A x >= 0 as they are; a V row g becomes the
    constraint g . (z_0, z) >= 0 on a halfspace z_0 + z.x >= 0, its variables all columns
    (a 0 column prepended)."""
    rows = mat._exact_rows()
    if mat.rep_type == RepType.GENERATOR:
        return [[Fraction(0)] + r for r in rows], True
    return rows, False


def _min_row(mat: Matrix, row: int, others: Iterable[int], bound: bool) -> _LP:
    """Minimizes row `row` over the other rows' set (others >= 0, lin_set = 0); bound adds
    row >= -1 so that the minimum exists."""
    rows, _ = _system(mat)
    cons = [rows[j] for j in others]
    lin = [k for k, j in enumerate(others) if j in mat.lin_set]
    if bound:
        r = list(rows[row])
        r[0] += 1
        cons.append(r)
    return _vertex_solve(cons, lin, rows[row], False)


def _certificate(mat: Matrix, x: Sequence[Fraction]) -> List[Any]:
    return [mat._value(t) for t in x]


def _redundant_exact(mat: Matrix, row: int, rows_in: Iterable[int]) -> Optional[List[Fraction]]:
    others = [j for j in rows_in if j != row]
    r = _min_row(mat, row, others, True)
    if r.status != "optimal" or r.value >= 0:
        return None
    return r.x


def redundant(mat: Matrix, row: int) -> Optional[List[Any]]:
    """A certificate that `row` is not redundant in mat, else None (it is redundant: its
    removal does not change the polyhedron).

    H: a point x satisfying every other row and violating `row`. V: a halfspace
    (z_0, z) holding every other generator (z_0 t + z.v >= 0 for a row (t, v); = 0 for
    lines) but not the generator `row`. The certificate given minimizes the row's value
    subject to that value >= -1 (the variables the rows leave undetermined set to 0)."""
    _check_row(mat, row)
    x = _redundant_exact(mat, row, range(mat.row_size))
    return None if x is None else _certificate(mat, x)


def s_redundant(mat: Matrix, row: int) -> Optional[List[Any]]:
    """A certificate that `row` is not strongly redundant, else None.

    H: strongly redundant when every point of the polyhedron satisfies the row strictly;
    the certificate is a point of the other rows' set where the row is 0. V: strongly
    redundant when the generator is in the relative interior of the others' hull; the
    certificate is a halfspace holding the other generators with the generator on or
    outside its boundary."""
    _check_row(mat, row)
    others = [j for j in range(mat.row_size) if j != row]
    if mat.rep_type == RepType.INEQUALITY:
        # the least value of the row >= 0 over the other rows' set: 0 at the certificate
        rows, _ = _system(mat)
        cons = [rows[j] for j in others] + [rows[row]]
        lin = [k for k, j in enumerate(others) if j in mat.lin_set]
        r = _vertex_solve(cons, lin, rows[row], False)
        if r.status != "optimal" or r.value > 0:
            return None
        return _certificate(mat, r.x)
    x = _redundant_exact(mat, row, range(mat.row_size))
    if x is not None:
        return _certificate(mat, x)
    # redundant: on the relative boundary when some halfspace holds every generator, the
    # generator on its boundary and some other strictly inside
    rows, _ = _system(mat)
    cons = [rows[j] for j in others]
    lin = [k for k, j in enumerate(others) if j in mat.lin_set]
    cons.append(rows[row])
    lin.append(len(cons) - 1)
    total = [sum((rows[j][c] for j in others if j not in mat.lin_set), Fraction(0)) for c in range(len(rows[row]))]
    for j in others:  # each value <= 1 keeps the sum bounded
        if j not in mat.lin_set:
            cons.append([Fraction(1) - rows[j][0]] + [-t for t in rows[j][1:]])
    r = _vertex_solve(cons, lin, total, True)
    if r.status == "optimal" and r.value > 0:
        return _certificate(mat, r.x)
    return None


def implicit_linearity(mat: Matrix, row: int) -> Optional[List[Any]]:
    """A certificate that `row` is not implicitly linear, else None (it is: adding it to
    lin_set does not change the polyhedron). H: a point of the polyhedron satisfying the
    row strictly. V: a halfspace holding every generator, the generator `row` strictly."""
    _check_row(mat, row)
    rows, _ = _system(mat)
    lin = sorted(mat.lin_set)
    r = list(rows[row])
    res = _vertex_solve(rows, lin, r, True)
    if res.status == "unbounded":  # a point where the row's value is 1
        res = _vertex_solve(rows + [[Fraction(1) - r[0]] + [-t for t in r[1:]]], lin, r, True)
    if res.status != "optimal" or res.value <= 0:
        return None
    return _certificate(mat, res.x)


def _redundant_set(mat: Matrix) -> Set[int]:
    # from the last row to the first, each redundant row removed before the next is tested
    kept = list(range(mat.row_size))
    out: Set[int] = set()
    for i in reversed(range(mat.row_size)):
        if i in mat.lin_set:
            continue
        if _redundant_exact(mat, i, kept) is None:
            out.add(i)
            kept.remove(i)
    return out


def redundant_rows(mat: Matrix) -> Set[int]:
    """The rows (not in lin_set) that are redundant: tested from the last row to the first,
    each redundant row being removed before the next is tested (of two equal rows, the
    later one is the redundant one)."""
    _check_rep(mat)
    return _redundant_set(mat)


def s_redundant_rows(mat: Matrix) -> Set[int]:
    """The rows (not in lin_set) that are strongly redundant."""
    _check_rep(mat)
    return {i for i in range(mat.row_size) if i not in mat.lin_set and s_redundant(mat, i) is None}


def implicit_linearity_rows(mat: Matrix) -> Set[int]:
    """The rows (not in lin_set) that are implicitly linear."""
    _check_rep(mat)
    return {i for i in range(mat.row_size) if i not in mat.lin_set and implicit_linearity(mat, i) is None}


def _check_rep(mat: Matrix) -> None:
    if mat.rep_type not in (RepType.INEQUALITY, RepType.GENERATOR):
        raise ValueError("rep_type must be INEQUALITY or GENERATOR")


# ----------------------------------------------------------------------------------------
# canonical forms


def _feasible(mat: Matrix) -> bool:
    rows, _ = _system(mat)
    if not rows:
        return True
    n = len(rows[0])
    return _vertex_solve(rows, sorted(mat.lin_set), [Fraction(0)] * n, True).status == "optimal"


def _canonicalize_linearity(mat: Matrix) -> Tuple[Set[int], List[Optional[int]]]:
    m = mat.row_size
    if mat.rep_type == RepType.INEQUALITY and not _feasible(mat):
        return set(), list(range(m))
    implicit = implicit_linearity_rows(mat)
    lin = sorted(set(mat.lin_set) | implicit)
    rows = mat._exact_rows()
    basis, _ = _row_basis(rows, range(mat.col_size), lin)
    newpos: List[Optional[int]] = [None] * m
    order = basis + [i for i in range(m) if i not in lin]
    for k, i in enumerate(order):
        newpos[i] = k
    mat._set_exact([rows[i] for i in order], range(len(basis)))
    return implicit, newpos


def _redundancy_remove(mat: Matrix) -> Tuple[Set[int], List[Optional[int]]]:
    red = _redundant_set(mat)
    rows = mat._exact_rows()
    keep = [i for i in range(mat.row_size) if i not in red]
    newpos: List[Optional[int]] = [None] * mat.row_size
    for k, i in enumerate(keep):
        newpos[i] = k
    lin = [newpos[i] for i in mat.lin_set]
    mat._set_exact([rows[i] for i in keep], lin)
    return red, newpos


def _check_specified(mat: Matrix) -> None:
    if mat.rep_type == RepType.UNSPECIFIED:
        raise ValueError("rep_type unspecified")


def matrix_canonicalize(mat: Matrix) -> Tuple[Set[int], Set[int], List[Optional[int]]]:
    """Makes mat canonical in place: matrix_canonicalize_linearity, then
    matrix_redundancy_remove. Returns (implicit linearities, redundant rows, new positions)
    in the original row indices, new positions None for removed rows. A system whose
    equalities and inequalities have no solution is left as it is."""
    _check_specified(mat)
    m = mat.row_size
    if mat.rep_type == RepType.INEQUALITY and not _feasible(mat):
        return set(), set(), list(range(m))
    implicit, pos1 = _canonicalize_linearity(mat)
    red1, pos2 = _redundancy_remove(mat)
    back = {p: i for i, p in enumerate(pos1) if p is not None}
    red = {back[k] for k in red1}
    newpos = [None if pos1[i] is None else pos2[pos1[i]] for i in range(m)]
    return implicit, red, newpos


def matrix_canonicalize_linearity(mat: Matrix) -> Tuple[Set[int], List[Optional[int]]]:
    """Adds the implicit linearities to lin_set and keeps a basis of the linearity rows
    (the first independent ones), placed first; the other rows follow in their order.
    Returns (implicit linearities, new positions)."""
    _check_specified(mat)
    return _canonicalize_linearity(mat)


def matrix_redundancy_remove(mat: Matrix) -> Tuple[Set[int], List[Optional[int]]]:
    """Removes the redundant rows outside lin_set (as redundant_rows finds them); returns
    (redundant rows, new positions)."""
    _check_specified(mat)
    return _redundancy_remove(mat)


# ----------------------------------------------------------------------------------------
# rank and adjacency of a matrix (by linear algebra and LPs, no conversion)


def matrix_rank(mat: Matrix, ignored_rows: Iterable[int] = (), ignored_cols: Iterable[int] = ()) -> Tuple[Set[int], Set[int], int]:
    """(row basis, column basis, rank) of the array without ignored_rows and ignored_cols:
    the rows each independent of the rows before them, and the pivot columns of
    elimination over those rows (each row's first column with a nonzero reduced entry)."""
    ir, ic = set(ignored_rows), set(ignored_cols)
    rows = mat._exact_rows()
    cols = [j for j in range(mat.col_size) if j not in ic]
    basis, pivots = _row_basis(rows, cols, [i for i in range(mat.row_size) if i not in ir])
    return set(basis), set(pivots), len(basis)


def _face_dim(rows: List[List[Fraction]], lin: Set[int], tight: Iterable[int]) -> int:
    """The dimension of the face {z : rows . z >= 0, = 0 for lin and tight} of a cone: its
    implicit equalities found by LPs maximizing the sum of the rows not yet seen positive
    (each bounded by 1). Each LP with a positive optimum shows at least one more row
    positive somewhere on the face; the rows never shown positive are 0 on all of it."""
    eq = set(lin) | set(tight)
    n = len(rows[0])
    cons = [[Fraction(0)] + r for r in rows]
    unknown = [k for k in range(len(rows)) if k not in eq]
    while unknown:
        bounds = [[Fraction(1)] + [-t for t in rows[k]] for k in unknown]
        total = [Fraction(0)] + [sum((rows[k][c] for k in unknown), Fraction(0)) for c in range(n)]
        res = _solve(cons + bounds, sorted(eq), total, True)
        if res.status != "optimal" or res.value <= 0:
            break
        z = res.x
        unknown = [k for k in unknown if _dot(rows[k], z) == 0]
    return n - _rank([rows[k] for k in sorted(eq) + unknown])


def _homogeneous_adjacency(mat: Matrix, weak: bool) -> List[Set[int]]:
    _check_rep(mat)
    rows = mat._exact_rows()
    m = len(rows)
    out: List[Set[int]] = [set() for _ in range(m)]
    if m == 0:
        return out
    lin = set(mat.lin_set)
    if weak:
        # H: a point of the polyhedron on both rows; V: a proper face holding both
        system, _ = _system(mat)
        for i in range(m):
            for j in range(i + 1, m):
                if i in lin or j in lin:
                    continue
                eq = sorted(lin | {i, j})
                if mat.rep_type == RepType.INEQUALITY:
                    ok = _vertex_solve(system, eq, [Fraction(0)] * len(system[0]), True).status == "optimal"
                else:
                    free = [k for k in range(m) if k not in lin and k not in (i, j)]
                    bounds = [[Fraction(1)] + [-t for t in system[k][1:]] for k in free]
                    total = [Fraction(0)] + [sum((system[k][c] for k in free), Fraction(0)) for c in range(1, len(system[0]))]
                    res = _vertex_solve(system + bounds, eq, total, True)
                    ok = res.status == "optimal" and res.value > 0
                if ok:
                    out[i].add(j)
                    out[j].add(i)
        return out
    # the cone {z : rows . z >= 0} (with z_0 >= 0 for an inhomogeneous H matrix): rows i, j
    # adjacent when both are facets (extreme generators) and their common face has
    # dimension two less than the cone
    cone = list(rows)
    if mat.rep_type == RepType.INEQUALITY and any(r[0] != 0 for r in rows):
        cone.append([Fraction(1)] + [Fraction(0)] * (mat.col_size - 1))
    full = _face_dim(cone, lin, ())
    facet = [i not in lin and _face_dim(cone, lin, (i,)) == full - 1 for i in range(m)]
    for i in range(m):
        for j in range(i + 1, m):
            if facet[i] and facet[j] and _face_dim(cone, lin, (i, j)) == full - 2:
                out[i].add(j)
                out[j].add(i)
    return out


def _with_equality(mat: Matrix, i: int) -> Matrix:
    m = mat.copy()
    m._lin_set = mat.lin_set | {i}
    return m


def _lp_adjacency(mat: Matrix, weak: bool) -> List[Set[int]]:
    """Row j is adjacent to row i when it is not redundant in the system with row i made an
    equality (the redundant rows removed from the last to the first, as redundant_rows
    does); weakly adjacent when its least value there (the system without row j) is <= 0,
    or that system has no solution. On a matrix without redundant rows these are the
    facets sharing a ridge and the facets meeting."""
    _check_rep(mat)
    m = mat.row_size
    out: List[Set[int]] = [set() for _ in range(m)]
    for i in range(m):
        if i in mat.lin_set:
            continue
        mi = _with_equality(mat, i)
        if weak:
            for j in range(m):
                if j != i and j not in mat.lin_set:
                    r = _min_row(mi, j, [k for k in range(m) if k != j], True)
                    if r.status != "optimal" or r.value <= 0:
                        out[i].add(j)
        else:
            red = _redundant_set(mi)
            out[i] = {j for j in range(m) if j != i and j not in red and j not in mat.lin_set}
    return out


def matrix_adjacency(mat: Matrix) -> List[Set[int]]:
    """For each row, the rows adjacent to it, by LPs alone: H, two facets sharing a ridge
    (a face of dimension one less); V, two vertices or rays on an edge. As pycddlib says,
    mat should have no redundant rows (matrix_canonicalize first); on redundant rows the
    answer is cddlib's: row j is adjacent to row i when it is not redundant in the system
    with row i made an equality or line (the redundant rows removed from the last to the
    first, as redundant_rows does), so the relation need not be symmetric."""
    return _lp_adjacency(mat, False)


def matrix_weak_adjacency(mat: Matrix) -> List[Set[int]]:
    """For each row, the rows weakly adjacent to it: H, two inequalities tight together at
    some point of the polyhedron; V, two generators on a common proper face. mat should
    have no redundant rows; on redundant H rows the answer is cddlib's: row j is weakly
    adjacent to row i when its least value over the system without it, row i made an
    equality, is <= 0, or that system has no solution."""
    if mat.rep_type == RepType.GENERATOR:
        return _homogeneous_adjacency(mat, True)
    return _lp_adjacency(mat, True)


# ----------------------------------------------------------------------------------------
# making and combining matrices


def _conv_for(gmp: bool) -> Callable[[Any], Any]:
    return _gmp_entry if gmp else _float_entry


def _array_shape(array: Any) -> List[List[Any]]:
    rows = _rows_of(array)
    if rows:
        n = len(rows[0])
        for k, r in enumerate(rows):
            if len(r) != n:
                raise ValueError(f"rows have different lengths (row 0 has {n} entries, row {k} has {len(r)})")
    return rows


def _matrix_from_array(array: Any, lin_set: Iterable[int], rep_type: Any, obj_type: Any, obj_func: Any,
                       gmp: bool, tolerance: Optional[float] = None) -> Matrix:
    rows = _array_shape(array)
    m = Matrix([], number_type="fraction" if gmp else "float", tolerance=tolerance)
    m._gmp = gmp
    m._convert = _conv_for(gmp)
    m._col_size = len(rows[0]) if rows else 0
    m.extend(rows)
    m.lin_set = lin_set
    m.rep_type = RepType(rep_type)
    m.obj_type = LPObjType(obj_type)
    if obj_func is not None:
        m.obj_func = obj_func
    return m


def matrix_from_array(array: Any, lin_set: Iterable[int] = (), rep_type: RepType = RepType.UNSPECIFIED,
                      obj_type: LPObjType = LPObjType.NONE, obj_func: Optional[Sequence[Any]] = None,
                      *, tolerance: Optional[float] = None) -> Matrix:
    """A Matrix of floats from rows [b A] (a list of lists or a 2-D numpy array); rows of
    different lengths raise ValueError, an entry that is no real number TypeError.

    tolerance= (polycone's, not pycddlib's; default None) is how every computation on the
    matrix reads its floats: None, each float's exact binary value (as pycddlib's exact
    mode would); a number, each row read as Cone.from_face(..., tolerance=) reads one, so
    0.1 is 1/10 (docs/PYTHON.md). The matrix keeps and shows the floats it was given."""
    return _matrix_from_array(array, lin_set, rep_type, obj_type, obj_func, False, tolerance)


def matrix_copy(mat: Matrix) -> Matrix:
    """A copy of mat."""
    return mat.copy()


def matrix_append_to(mat1: Matrix, mat2: Matrix) -> None:
    """Appends mat2's rows to mat1 (its lin_set rows into mat1's lin_set); ValueError if the
    column sizes differ."""
    if mat1.col_size != mat2.col_size and mat1.row_size and mat2.row_size:
        raise ValueError("cannot append because column sizes differ")
    start = mat1.row_size
    if mat1._col_size is None or mat1.row_size == 0:
        mat1._col_size = mat2.col_size
    mat1._rows.extend(tuple(mat1._value(_exact(x)) for x in r) for r in mat2._rows)
    mat1._lin_set = mat1._lin_set | frozenset(start + i for i in mat2.lin_set)


# ----------------------------------------------------------------------------------------
# linear programs


class LinProg:
    """A linear program: maximize or minimize gamma + c.x subject to 0 <= b + A x, stored as
    the array [[b A], ..., [gamma c]] (the objective the last row). linprog_solve solves it
    exactly."""

    def __init__(self, array: List[tuple], obj_type: LPObjType, like: Matrix):
        self._array = array
        self._obj_type = LPObjType(obj_type)
        self._like = like
        self._status = LPStatusType.UNDECIDED
        self._solver = LPSolverType.DUAL_SIMPLEX
        n = len(array[0]) if array else 0
        self._value = Fraction(0)
        self._primal = [Fraction(0)] * max(n - 1, 0)
        self._dual: List[Tuple[int, Fraction]] = []

    @property
    def array(self) -> List[List[Any]]:
        """The constraints [b A] then the objective [gamma c] as the last row."""
        return [list(r) for r in self._array]

    @property
    def obj_type(self) -> LPObjType:
        return self._obj_type

    @obj_type.setter
    def obj_type(self, value: Any) -> None:
        self._obj_type = LPObjType(value)

    @property
    def solver(self) -> LPSolverType:
        """The solver asked for at the last linprog_solve."""
        return self._solver

    @property
    def status(self) -> LPStatusType:
        return self._status

    @property
    def obj_value(self) -> Any:
        """The optimal value (after linprog_solve; 0 before)."""
        return self._like._value(self._value)

    @property
    def primal_solution(self) -> List[Any]:
        """An optimal x (after linprog_solve; zeros before): a vertex, the variables the
        constraints leave undetermined set to 0."""
        return [self._like._value(t) for t in self._primal]

    @property
    def dual_solution(self) -> List[Tuple[int, Any]]:
        """(row, multiplier) pairs of an optimal dual solution y, for the rows with y != 0,
        in row order: c = -sum y_i A_i, gamma + sum y_i b_i the optimal value, y >= 0 when
        maximizing, <= 0 when minimizing."""
        return [(i, self._like._value(t)) for i, t in self._dual]

    def __reduce__(self):
        return (_linprog_from_state, (self.array, self._obj_type, self._like._gmp))

    def __repr__(self) -> str:
        return f"<polycone.cdd.LinProg {self._obj_type.name} {self._status.name}>"


def _linprog_from_state(array: Any, obj_type: Any, gmp: bool) -> LinProg:
    like = _matrix_from_array([], (), RepType.UNSPECIFIED, LPObjType.NONE, None, gmp)
    return _linprog(array, obj_type, like)


def _linprog(array: Any, obj_type: Any, like: Matrix) -> LinProg:
    if LPObjType(obj_type) not in (LPObjType.MAX, LPObjType.MIN):
        raise ValueError("obj_type must be MIN or MAX")
    rows = _array_shape(array)
    conv = like._convert or (lambda x: _entry(x, like._number_type))
    return LinProg([tuple(conv(x) for x in r) for r in rows], obj_type, like)


def linprog_from_array(array: Any, obj_type: LPObjType) -> LinProg:
    """A LinProg from the array [[b A], ..., [gamma c]]: constraints 0 <= b + A x, the
    objective gamma + c.x in the last row; obj_type MAX or MIN (else ValueError)."""
    like = _matrix_from_array([], (), RepType.UNSPECIFIED, LPObjType.NONE, None, False)
    return _linprog(array, obj_type, like)


def linprog_from_matrix(mat: Matrix) -> LinProg:
    """The LP of an H matrix with obj_type MAX or MIN: its rows, then each lin_set row
    negated (an equality as two inequalities), then obj_func."""
    if mat.obj_type not in (LPObjType.MAX, LPObjType.MIN):
        raise ValueError("obj_type must be MIN or MAX")
    if mat.rep_type != RepType.INEQUALITY:
        raise ValueError("rep_type must be INEQUALITY")
    rows = list(mat._rows) + [tuple(-x for x in mat._rows[i]) for i in sorted(mat.lin_set)]
    rows.append(tuple(mat.obj_func))
    return LinProg(rows, mat.obj_type, mat)


def linprog_solve(lp: LinProg, solver: LPSolverType = LPSolverType.DUAL_SIMPLEX) -> None:
    """Solves lp exactly; sets status, obj_value, primal_solution and dual_solution."""
    lp._solver = LPSolverType(solver)
    rows = [[_exact(x) for x in r] for r in lp._array]
    if not rows:
        raise ValueError("the LP has no objective row")
    objective, cons = rows[-1], rows[:-1]
    n = len(objective)
    maximize = lp._obj_type == LPObjType.MAX
    lp._value, lp._primal, lp._dual = Fraction(0), [Fraction(0)] * (n - 1), []
    variables = _independent_columns(cons, range(1, n)) if cons else []
    # the objective must be a combination of the constraints' rows (else the dual has no
    # solution, whatever the right-hand sides)
    if _rank([r[1:] for r in cons] + [objective[1:]]) > _rank([r[1:] for r in cons]):
        lp._status = LPStatusType.STRUC_DUAL_INCONSISTENT
        return
    res = _solve(cons, (), objective, maximize, variables)
    if res.status == "optimal":
        lp._status = LPStatusType.OPTIMAL
        lp._value, lp._primal = res.value, res.x
        lp._dual = [(i, y) for i, y in enumerate(res.y) if y != 0]
    elif res.status == "infeasible":
        lp._status = LPStatusType.INCONSISTENT
    else:
        lp._status = LPStatusType.DUAL_INCONSISTENT


# ----------------------------------------------------------------------------------------
# polyhedra


def polyhedron_from_matrix(mat: Matrix, row_order: Optional[RowOrderType] = None) -> Polyhedron:
    """The polyhedron of mat (rep_type INEQUALITY or GENERATOR, else ValueError), its other
    representation computed exactly and minimal, in the order cddlib's double description
    gives for row_order (a RowOrderType; LEX_MIN by default), as the module's docstring says."""
    if mat.rep_type not in (RepType.INEQUALITY, RepType.GENERATOR):
        raise ValueError("rep_type must be INEQUALITY or GENERATOR")
    if row_order is not None:
        RowOrderType(row_order)
    poly = _Polyhedron3(mat)
    poly._row_order = RowOrderType.LEX_MIN if row_order is None else RowOrderType(row_order)
    poly._converted()
    return poly


def copy_input(poly: Polyhedron) -> Matrix:
    """The matrix the polyhedron was made from."""
    return poly._input.copy()


def copy_output(poly: Polyhedron) -> Matrix:
    """The other representation: generators of an H input, inequalities of a V input."""
    return poly._converted().copy()


def copy_inequalities(poly: Polyhedron) -> Matrix:
    """An H-representation: the input when it is one, else the minimal one computed."""
    return poly.get_inequalities()


def copy_generators(poly: Polyhedron) -> Matrix:
    """A V-representation: the input when it is one, else the minimal one computed."""
    return poly.get_generators()


def _pairing(poly: Polyhedron) -> Tuple[List[List[Fraction]], Set[int], List[List[Fraction]], Set[int]]:
    """(input vectors, their linearity, output vectors, their linearity) in homogeneous
    coordinates, paired by the dot product (0 = incident). An inhomogeneous H input gets
    the row x_0 >= 0 last, as cddlib adds it."""
    inp = poly._input._exact_rows()
    out_m = poly._converted()
    out = poly._out_exact
    if poly._input.rep_type == RepType.INEQUALITY and any(r[0] != 0 for r in inp):
        inp = inp + [[Fraction(1)] + [Fraction(0)] * (poly._input.col_size - 1)]
    return inp, set(poly._input.lin_set), out, set(out_m.lin_set)


def _incidence(a: List[List[Fraction]], b: List[List[Fraction]]) -> List[Set[int]]:
    return [{j for j, v in enumerate(b) if _dot(u, v) == 0} for u in a]


def _adjacency(a: List[List[Fraction]], a_lin: Set[int], b: List[List[Fraction]]) -> List[Set[int]]:
    # elements of a (not linear) adjacent: the b's incident to both span one dimension less
    # than those incident to each, which span one less than all of b (a facet, a vertex)
    inc = _incidence(a, b)
    full = _rank(b)
    ranks = [_rank([b[k] for k in s]) for s in inc]
    extreme = [i not in a_lin and ranks[i] == full - 1 for i in range(len(a))]
    out: List[Set[int]] = [set() for _ in a]
    for i in range(len(a)):
        for j in range(i + 1, len(a)):
            if extreme[i] and extreme[j] and inc[i] != inc[j]:
                common = inc[i] & inc[j]
                if _rank([b[k] for k in common]) == full - 2:
                    out[i].add(j)
                    out[j].add(i)
    return out


def copy_incidence(poly: Polyhedron) -> List[Set[int]]:
    """For each output row (vertex or ray of an H input, inequality of a V input), the input
    rows incident to it (an inhomogeneous H input's added row x_0 >= 0 is the last index)."""
    inp, _, out, _ = _pairing(poly)
    return _incidence(out, inp)


def copy_input_incidence(poly: Polyhedron) -> List[Set[int]]:
    """For each input row (and an inhomogeneous H input's added row x_0 >= 0, last), the
    output rows incident to it."""
    inp, _, out, _ = _pairing(poly)
    return _incidence(inp, out)


def copy_adjacency(poly: Polyhedron) -> List[Set[int]]:
    """For each output row, the output rows adjacent to it (H input: vertices and rays on an
    edge; V input: facets sharing a ridge)."""
    inp, _, out, out_lin = _pairing(poly)
    return _adjacency(out, out_lin, inp)


def copy_input_adjacency(poly: Polyhedron) -> List[Set[int]]:
    """For each input row (and an inhomogeneous H input's added row), the input rows adjacent
    to it (H: facets sharing a ridge; V: vertices and rays on an edge); rows that are no
    facet (vertex) have none."""
    inp, inp_lin, out, _ = _pairing(poly)
    return _adjacency(inp, inp_lin, out)


# ----------------------------------------------------------------------------------------
# elimination


def fourier_elimination(mat: Matrix) -> Matrix:
    """Eliminates the last variable of an H matrix by Fourier-Motzkin: the rows without it,
    then each pair (positive, negative coefficient) combined to cancel it, scaled by its
    smallest nonzero absolute entry. Equalities raise RuntimeError (use block_elimination).
    The result may hold redundant rows."""
    if mat.rep_type != RepType.INEQUALITY:
        raise ValueError("rep_type must be INEQUALITY")
    if mat.lin_set:
        raise RuntimeError("fourier_elimination cannot handle linearity (equalities): write each as two "
                           "inequalities, or use block_elimination")
    rows = mat._exact_rows()
    n = mat.col_size
    if n < 2:
        raise ValueError("fourier_elimination: the matrix has no variable to eliminate")
    zero = [r[:-1] for r in rows if r[-1] == 0]
    pos = [r for r in rows if r[-1] > 0]
    neg = [r for r in rows if r[-1] < 0]
    new = [_normalized([p[k] * -q[-1] + q[k] * p[-1] for k in range(n - 1)]) for p in pos for q in neg]
    out = mat._new()
    out._convert = mat._convert
    out._col_size = n - 1
    out._set_exact(zero + new, ())
    out.rep_type = RepType.INEQUALITY
    return out


def block_elimination(mat: Matrix, col_set: Iterable[int]) -> Matrix:
    """Eliminates the variables col_set (column indices, 1 .. col_size-1) of an H matrix: the
    projection onto the other variables, through the extreme rays y of the dual cone
    {y : y_i >= 0 off lin_set, sum_i y_i A_i,j = 0 for j in col_set} (each scaled by its
    smallest nonzero absolute entry); each ray y gives the row y [b A] without col_set,
    each line of that cone an equality. The result may hold redundant rows."""
    if mat.rep_type != RepType.INEQUALITY:
        raise ValueError("rep_type must be INEQUALITY")
    cols = sorted(set(int(j) for j in col_set))
    n = mat.col_size
    for j in cols:
        if not 0 < j < n:
            raise ValueError(f"col_set: column {j} out of range (1 to {n - 1})")
    rows = mat._exact_rows()
    m = len(rows)
    keep = [j for j in range(n) if j not in cols]
    # the dual cone in R^m, as an H matrix of a cone: y_i >= 0 and the column equations
    h = [[Fraction(0)] + [Fraction(int(k == i)) for k in range(m)] for i in range(m) if i not in mat.lin_set]
    lin = list(range(len(h), len(h) + len(cols)))
    h += [[Fraction(0)] + [rows[i][j] for i in range(m)] for j in cols]
    out = mat._new()
    out._convert = mat._convert
    out._col_size = len(keep)
    out.rep_type = RepType.INEQUALITY
    if not h:
        out._set_exact([], ())
        return out
    gens = _polycone._convert(CddMatrix("H", h, lin, "rational", m + 1), False, 1_000_000, None)
    gens = _ordered_as_cdd(h, lin, "H", RowOrderType.LEX_MIN, gens)  # cddlib's order of the rays y
    new_rows, new_lin = [], []
    for k, g in enumerate(gens.rows):
        y = _normalized([Fraction(t) for t in g[1:]])
        if all(t == 0 for t in y):
            continue
        r = [sum((y[i] * rows[i][j] for i in range(m)), Fraction(0)) for j in keep]
        if k in gens.linearity:
            new_lin.append(len(new_rows))
        new_rows.append(r)
    out._set_exact(new_rows, new_lin)
    return out


__all__ = [
    "LinProg",
    "LPObjType",
    "LPSolverType",
    "LPStatusType",
    "Matrix",
    "NumberType",
    "Polyhedron",
    "RepType",
    "RowOrderType",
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
    "linprog_from_array",
    "linprog_from_matrix",
    "linprog_solve",
    "matrix_adjacency",
    "matrix_append_to",
    "matrix_canonicalize",
    "matrix_canonicalize_linearity",
    "matrix_copy",
    "matrix_from_array",
    "matrix_rank",
    "matrix_redundancy_remove",
    "matrix_weak_adjacency",
    "polyhedron_from_matrix",
    "redundant",
    "redundant_rows",
    "s_redundant",
    "s_redundant_rows",
]
