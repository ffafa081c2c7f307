"""The result types of polycone's decisions and analyses, and Rows.

Each result is true in a boolean context exactly when its question is answered "yes", and
carries the certificate of its answer: vectors as lists of Python ints, coefficients as
Fractions, lists of vectors as Rows.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Any, List, Optional, Sequence

if TYPE_CHECKING:  # pragma: no cover
    from . import Cone, ConeUnion


class Rows(list):
    """A list of integer vectors (lists of Python ints) in R^dim.

    It is a plain list in every other respect (``cone.rays == [[1, 0, 0]]``); ``dim`` is
    kept so that an empty list still knows its dimension, and ``as_array()`` gives a float
    view for numpy code.
    """

    __slots__ = ("dim",)

    def __init__(self, rows: Sequence[Sequence[int]] = (), dim: Optional[int] = None):
        super().__init__(rows)
        self.dim = dim if dim is not None else (len(self[0]) if self else 0)

    def as_array(self, dtype: Any = float) -> Any:
        """The rows as a numpy array of shape (len(self), dim), float64 by default; each
        entry is correctly rounded (an int past the range of a double raises OverflowError).
        ``dtype=object`` keeps the exact ints."""
        import numpy

        if dtype is object:
            out = numpy.empty((len(self), self.dim), dtype=object)
            for i, row in enumerate(self):
                out[i, :] = row
            return out
        return numpy.array([[float(x) for x in row] for row in self], dtype=dtype).reshape(len(self), self.dim)

    # repr is the plain list's: print(cone.rays) shows [[1, 0, 0]]

    def __reduce__(self):
        return (Rows, (list(self), self.dim))


@dataclass(slots=True)
class NonzeroResult:
    """NONZERO: does the cone hold an element other than 0?

    nonzero: the answer. element: a nonzero element (when nonzero).
    When the cone is {0}: Gordan's certificate, positive ints ``multipliers`` y_i on
    ``rows`` a_i and ints ``equality_multipliers`` z_j on ``equality_rows`` e_j with
    sum y_i a_i + sum z_j e_j = 0, the rows having rank n: no x other than 0 satisfies them.
    """

    nonzero: bool
    element: List[int]
    rows: Rows
    multipliers: List[int]
    equality_rows: Rows
    equality_multipliers: List[int]

    def __bool__(self) -> bool:
        return self.nonzero


@dataclass(slots=True)
class ElementResult:
    """ELEMENT: is the vector in the cone?

    contains: the answer. When decided on a span form, the generators ``rays`` and
    ``lines`` and Fraction coefficients with
    vector = sum ray_coefficients[i] rays[i] + sum line_coefficients[j] lines[j],
    every ray coefficient >= 0 (when decided on a face form these are empty: every row
    holds). When not contained: ``separating``, a face vector a of the cone (a . x <= 0 on
    the cone) with a . vector > 0.
    """

    contains: bool
    rays: Rows
    lines: Rows
    ray_coefficients: List[Fraction]
    line_coefficients: List[Fraction]
    separating: List[int]

    def __bool__(self) -> bool:
        return self.contains


@dataclass(slots=True)
class SubsetResult:
    """SUBSET: is A contained in B? When not: ``witness``, an element of A, and
    ``separating``, a face vector of B with separating . witness > 0."""

    subset: bool
    witness: List[int]
    separating: List[int]

    def __bool__(self) -> bool:
        return self.subset


@dataclass(slots=True)
class EqualResult:
    """A = B? When not: ``a_not_in_b`` says which inclusion fails (True: A is not in B,
    False: B is not in A), and ``counterexample`` is that inclusion's SubsetResult."""

    equal: bool
    a_not_in_b: bool
    counterexample: Optional[SubsetResult]

    def __bool__(self) -> bool:
        return self.equal


@dataclass(slots=True)
class ClosureCertificate:
    """A cut branch of the tree over the "any" contacts' choices: under ``choice`` (a normal
    index per "any" contact, a prefix), the ``rows`` (contact vectors or wrenches) with the
    positive ``multipliers`` sum to zero (with ``equality_multipliers`` on
    ``equality_rows``) and have full rank: they positively span the space."""

    choice: List[int]
    rows: Rows
    multipliers: List[int]
    equality_rows: Rows
    equality_multipliers: List[int]


@dataclass(slots=True)
class FormClosure:
    """Form closure (Table 1): ``closed`` when A = {0}.

    closed: one certificate per cut branch, together covering every choice.
    not closed: an ``escape`` motion dq != 0 of the piece ``escape_choice``.
    """

    closed: bool
    certificates: List[ClosureCertificate]
    escape: Optional[List[int]]
    escape_choice: Optional[List[int]]
    pieces_examined: int

    def __bool__(self) -> bool:
        return self.closed


@dataclass(slots=True)
class ForceClosure:
    """Force closure with friction. ``closed`` is None when the spatial Coulomb verdict is
    undetermined (``determined`` False: the grasp lies within ``margin`` of the boundary at
    ``friction_edges`` pyramid edges). closed: Gordan ``certificates`` on the contact
    wrenches; not closed: an ``unbalanced_wrench`` under ``unbalanced_choice``."""

    closed: Optional[bool]
    determined: bool
    certificates: List[ClosureCertificate]
    unbalanced_wrench: Optional[List[int]]
    unbalanced_choice: Optional[List[int]]
    choices_examined: int
    model: str
    decided_by: str
    friction_edges: int
    margin: float
    rounds: int

    def __bool__(self) -> bool:
        return bool(self.closed)


@dataclass(slots=True)
class Piece:
    """A piece A_n of the admissible displacement set: ``choice`` gives the normal index
    of each "any" contact, ``cone`` the piece."""

    choice: List[int]
    cone: "Cone"


@dataclass(slots=True)
class DisplacementSet:
    """The admissible displacement set A = A_1 u ... u A_N (eq. 7-8): the nonzero
    ``pieces``; ``pieces_examined`` tree nodes were tested, of ``pieces_total`` choices
    (an int of any size)."""

    dof: int
    pieces: List[Piece]
    pieces_examined: int
    pieces_total: int

    def as_union(self) -> "ConeUnion":
        """The union of the pieces."""
        from ._union import ConeUnion

        return ConeUnion([p.cone for p in self.pieces], dim=self.dof)


@dataclass
class CddMatrix:
    """A cdd matrix (.ine / .ext file), exact.

    representation: "H" (rows ``b -a`` meaning b - a . x >= 0) or "V" (rows ``0 u`` rays,
    ``1 v`` points). rows: lists of ints and Fractions, each of ``cols`` numbers.
    linearity: 0-based indices of the rows that are equalities (H) or lines (V).
    number_type: "integer", "rational" or "real" (how it is written).
    """

    representation: str
    rows: List[List[Any]]
    linearity: List[int]
    number_type: str = "rational"
    cols: Optional[int] = None

    def __post_init__(self) -> None:
        if self.cols is None and self.rows:
            self.cols = len(self.rows[0])

    def to_string(self) -> str:
        """The matrix in cdd format, as `polycone convert` writes it."""
        from . import _polycone

        return _polycone._cdd_to_string(self)

    def write(self, path: Any) -> None:
        """Writes the matrix to a file in cdd format."""
        with open(path, "w", encoding="ascii") as f:
            f.write(self.to_string())

    def to_cone(self, *, homogenize: bool = False, rationalize: Any = None, tolerance: Optional[float] = None) -> "Cone":
        """The cone of a homogeneous matrix (H: face form, V: span form), as read_cdd reads
        a file; homogenize=True gives the cone of a polyhedron's homogenization. Float rows
        are read as Cone.from_face reads them (rationalize=, tolerance=)."""
        from . import _polycone

        return _polycone._cone_of_matrix(self, homogenize, rationalize, tolerance)
