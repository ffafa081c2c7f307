"""Polytopes and polyhedra, exact, in the vocabulary of pypoman and Drake.

    import numpy as np, polycone
    A = np.array([[1, 0], [0, 1], [-1, -1]]); b = np.array([1, 1, 0])
    V = polycone.vertices(A, b)              # pypoman: compute_polytope_vertices(A, b)
    A2, b2 = polycone.halfspaces(V)          # pypoman: compute_polytope_halfspaces(V)
    P = polycone.Polyhedron.from_halfspaces(A, b)   # Drake: HPolyhedron(A, b)
    P.vertices(), P.contains([0.2, 0.2]), P.chebyshev_center()

A set is {x | A x <= b, Aeq x = beq} (halfspaces) or conv(V) + cone(R) + lin(L) (vertices,
rays, lines); either form is converted to the other exactly (the double description of
the homogenized cone {(x, t) | A x - b t <= 0, t >= 0}, as cddlib does). docs/PYTHON.md maps
pycddlib's, pypoman's and Drake's calls to these.

Numbers. Ints, Fractions, Decimals and strings ("3/2") are exact. Floats are read as their
users mean them, by the `tolerance=` every function takes (default DEFAULT_TOLERANCE,
1e-9, relative):
  - within one scope (all the points of V; one row of [A | b]; one vector) the floats that
    lie within tolerance * (the scope's largest magnitude) of one another, chained, are one
    value, the shortest decimal of the group's middle member: 0.1 is 1/10, 2.0 is 2, and
    copies of a point that differ by rounding noise are one point;
  - the computation is then exact;
  - points of the answer that lie within tolerance * (the largest coordinate) of one
    another, and ray directions within tolerance, are reported once (one of them, exact).
tolerance=0 (or None) reads every float as its exact binary value and merges nothing (a float V ->
H -> V round trip then keeps every rounding error as a vertex). rationalize= instead reads
floats as Cone.from_face does ("decimal", a positive int N for the closest fraction with
denominator <= N, or "exact"), with nothing merged. Exact inputs never depend on
`tolerance`: they give identical results with any value of it.

Results are numpy arrays: float64 (each entry correctly rounded from the exact answer)
when an input held a float, else object arrays of exact numbers, each an int when it is an
integer and a fractions.Fraction otherwise (the module's one exact type, as in the
reports); exact=True or exact=False asks for one or the other. In float results each row of
A (and Aeq) is scaled to max |A[i, j]| = 1; exact rows are primitive integer vectors (ints),
canonical.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, List, Optional, Sequence, Tuple

from . import _polycone

#: The relative tolerance floats are read with (see the module's docstring).
DEFAULT_TOLERANCE = 1e-9

_MAX_RAYS = 1_000_000

__all__ = [
    "DEFAULT_TOLERANCE",
    "HPolyhedron",
    "LinprogResult",
    "Polyhedron",
    "Polytope",
    "VPolytope",
    "chebyshev_center",
    "compute_polytope_halfspaces",
    "compute_polytope_vertices",
    "contains",
    "convex_hull",
    "generators",
    "halfspaces",
    "intersect",
    "is_empty",
    "linprog",
    "minkowski_sum",
    "project",
    "project_polytope",
    "vertices",
]


def _np() -> Any:
    try:
        import numpy
    except ImportError as e:  # pragma: no cover - numpy is a dependency of these functions
        raise ImportError("polycone's polytope functions need numpy (Debian: python3-numpy)") from e
    return numpy


def _objects(items: Any, count: int) -> Any:
    # a 1-D object array; np.fromiter (numpy >= 1.23) is far faster than np.array here, which
    # asks every Fraction whether it is a sequence
    np = _np()
    try:
        return np.fromiter(items, dtype=object, count=count)
    except (ValueError, TypeError):  # older numpy: no object dtype in fromiter
        out = np.empty(count, dtype=object)
        for i, x in enumerate(items):
            out[i] = x
        return out


def _array(rows: List[List[Any]], cols: int, as_float: bool) -> Any:
    np = _np()
    if not rows:
        return np.empty((0, cols), dtype=float if as_float else object)
    if as_float:
        return np.array(rows, dtype=float)
    return _objects(itertools.chain.from_iterable(rows), len(rows) * cols).reshape(len(rows), cols)


def _vector(values: List[Any], as_float: bool) -> Any:
    np = _np()
    if not values:
        return np.empty(0, dtype=float if as_float else object)
    if as_float:
        return np.array(values, dtype=float)
    return _objects(values, len(values))


def _as_float(exact: Optional[bool], saw_float: bool) -> bool:
    if exact is None:
        return saw_float
    if not isinstance(exact, bool):
        raise TypeError("exact: expected None, True or False, got %r" % (exact,))
    return not exact


def _rows_key(rows: Sequence[Sequence[int]]) -> Tuple[Tuple[int, ...], ...]:
    return tuple(tuple(r) for r in rows)


class Polyhedron:
    """A convex polyhedron of R^n, exact: {x | A x <= b, Aeq x = beq} or
    conv(V) + cone(R) + lin(L). Build one with Polyhedron.from_halfspaces or
    Polyhedron.from_vertices (Drake's HPolyhedron(A, b) and VPolytope(V) are the same); the
    form it lacks is computed on first use and kept. Immutable; pickles; `==` compares the
    sets. Polytope is the same class (a bounded polyhedron is a polytope: is_bounded()).

    Floats given to from_halfspaces / from_vertices are read with `tolerance` (the module's
    docstring); results come as float arrays when the input held floats, else as exact
    arrays (ints and Fractions), unless exact= says otherwise (per call, or per object).
    """

    __slots__ = ("_n", "_h", "_hmin", "_v", "_vmin", "_float", "_tol")

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        raise TypeError(
            "Polyhedron: build one with Polyhedron.from_halfspaces(A, b) or "
            "Polyhedron.from_vertices(V) (or HPolyhedron(A, b), VPolytope(V))"
        )

    @classmethod
    def _make(cls, n: int, h: Any, v: Any, as_float: bool, tol: float) -> "Polyhedron":
        p = object.__new__(cls)
        object.__setattr__(p, "_n", n)
        object.__setattr__(p, "_h", h)  # (rows, equalities): homogenized integer rows, or None
        object.__setattr__(p, "_hmin", None)  # (rows, equalities), minimal and canonical
        object.__setattr__(p, "_v", v)  # (generators, lines) as given, or None
        object.__setattr__(p, "_vmin", None)  # (generators, lines), minimal and canonical
        object.__setattr__(p, "_float", as_float)
        object.__setattr__(p, "_tol", tol)
        return p

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("Polyhedron is immutable")

    @classmethod
    def from_halfspaces(
        cls,
        A: Any,
        b: Any,
        Aeq: Any = None,
        beq: Any = None,
        *,
        dim: Optional[int] = None,
        tolerance: Optional[float] = DEFAULT_TOLERANCE,
        rationalize: Any = None,
        exact: Optional[bool] = None,
    ) -> "Polyhedron":
        """{x | A x <= b, Aeq x = beq}. A: (m, n) array or list of rows; b: m numbers. No rows
        at all is R^n (give dim=). Floats: see the module's docstring."""
        n, rows, eqs, saw = _polycone._poly_read_h(A, b, Aeq, beq, dim, tolerance, rationalize)
        tol = _merge_tol(saw, tolerance, rationalize)
        return cls._make(n, (rows, eqs), None, _as_float(exact, saw), tol)

    @classmethod
    def from_vertices(
        cls,
        V: Any,
        rays: Any = None,
        lines: Any = None,
        *,
        dim: Optional[int] = None,
        tolerance: Optional[float] = DEFAULT_TOLERANCE,
        rationalize: Any = None,
        exact: Optional[bool] = None,
    ) -> "Polyhedron":
        """conv(V) + cone(rays) + lin(lines): V one point per row (k, n). No point at all is the
        empty set (give dim=)."""
        n, gens, lns, saw = _polycone._poly_read_v(V, rays, lines, dim, tolerance, rationalize)
        tol = _merge_tol(saw, tolerance, rationalize)
        return cls._make(n, None, (gens, lns), _as_float(exact, saw), tol)

    # ---- the forms ----
    def _H(self) -> Tuple[List[List[int]], List[List[int]]]:
        # halfspaces of the set, minimal or not
        if self._h is None:
            gens, lns = self._v
            h = _polycone._poly_v_to_h(self._n, gens, lns, _MAX_RAYS)
            object.__setattr__(self, "_h", h)
            object.__setattr__(self, "_hmin", h)
        return self._h

    def _Hmin(self) -> Tuple[List[List[int]], List[List[int]]]:
        if self._hmin is None:
            if self._h is None:
                self._H()
            else:
                gens, lns = self._V()
                object.__setattr__(self, "_hmin", _polycone._poly_v_to_h(self._n, gens, lns, _MAX_RAYS))
        return self._hmin

    def _G(self) -> Tuple[List[List[int]], List[List[int]]]:
        # generators of the set, minimal or not
        if self._v is not None:
            return self._v
        return self._V()

    def _V(self) -> Tuple[List[List[int]], List[List[int]]]:
        if self._vmin is None:
            rows, eqs = self._H()
            object.__setattr__(self, "_vmin", _polycone._poly_h_to_v(self._n, rows, eqs, _MAX_RAYS, self._tol))
        return self._vmin

    def _out(self, exact: Optional[bool]) -> bool:
        return self._float if exact is None else _as_float(exact, False)

    @property
    def dim(self) -> int:
        """The ambient dimension n (the set lies in R^n)."""
        return self._n

    def ambient_dimension(self) -> int:
        """Drake's name for dim."""
        return self._n

    def halfspaces(self, *, exact: Optional[bool] = None, equalities: bool = False) -> Tuple[Any, ...]:
        """(A, b) with the set = {x | A x <= b}: one row per facet, each equality as two rows.
        With equalities=True: (A, b, Aeq, beq), facets and a basis of the equalities apart.
        The empty set is {x | 0 x <= -1}."""
        rows, eqs = self._Hmin()
        f = self._out(exact)
        A, b, Aeq, beq = _polycone._poly_rows(self._n, rows, eqs, f)
        return _rows_arrays(self._n, A, b, Aeq, beq, f, equalities)

    def A(self, *, exact: Optional[bool] = None) -> Any:
        """Drake's A(): the A of halfspaces()."""
        return self.halfspaces(exact=exact)[0]

    def b(self, *, exact: Optional[bool] = None) -> Any:
        """Drake's b(): the b of halfspaces()."""
        return self.halfspaces(exact=exact)[1]

    def generators(self, *, exact: Optional[bool] = None) -> Tuple[Any, Any, Any]:
        """(V, R, L): the set = conv(V) + cone(R) + lin(L), minimal. With lines, the points are
        the minimal faces' points orthogonal to the lines. The empty set has none."""
        gens, lns = self._V()
        f = self._out(exact)
        P, R, L = _polycone._poly_points(self._n, gens, lns, f)
        return _array(P, self._n, f), _array(R, self._n, f), _array(L, self._n, f)

    def vertices(self, *, exact: Optional[bool] = None) -> Any:
        """The vertices, one per row, sorted. Raises InputError for an unbounded set (use
        generators(), which gives its rays and lines too)."""
        V, R, L = self.generators(exact=exact)
        if len(R) or len(L):
            raise _polycone.InputError(
                "vertices: the set is unbounded (%d rays, %d lines): use generators() for its "
                "points, rays and lines" % (len(R), len(L))
            )
        return V

    def rays(self, *, exact: Optional[bool] = None) -> Any:
        return self.generators(exact=exact)[1]

    def lines(self, *, exact: Optional[bool] = None) -> Any:
        return self.generators(exact=exact)[2]

    # ---- questions ----
    def is_empty(self) -> bool:
        """Is the set empty? An exact LP (no conversion) when the set is held by halfspaces."""
        if self._v is not None:
            return not any(g[-1] > 0 for g in self._v[0])
        rows, eqs = self._h
        status, _, _ = _polycone._poly_chebyshev(self._n, rows, eqs, 0, False)
        return status == "infeasible"

    def is_bounded(self) -> bool:
        """Is the set bounded (a polytope)? The empty set is."""
        gens, lns = self._V()
        return not lns and all(g[-1] > 0 for g in gens)

    def contains(self, x: Any, *, tolerance: Optional[float] = DEFAULT_TOLERANCE, rationalize: Any = None) -> bool:
        """Is the point x in the set? Exact for exact x and an exact set; when x or the set was
        given in floats, each row may be violated by tolerance * (|a|_1 |x|_inf + |b|)."""
        rows, eqs = self._H()
        return bool(_polycone._poly_contains(self._n, rows, eqs, x, tolerance, rationalize, self._tol > 0))

    def __contains__(self, x: Any) -> bool:
        return self.contains(x)

    def chebyshev_center(self, *, norm: Any = 2, exact: Optional[bool] = None) -> Tuple[Any, Any]:
        """(centre, radius) of a largest ball inside the set, by an exact LP:
        maximize r subject to a_i . x + r N_i <= b_i, r >= 0, where N_i bounds the norm dual to
        `norm` of the row a_i. norm=2 (Euclidean balls): N_i is ||a_i||_2 rounded up to a
        multiple of 2^-32 of the primitive integer row (exact when that is a multiple), so the
        ball B(centre, radius) lies inside the set exactly and radius is within a relative
        2^-32 of the true Chebyshev radius. norm="inf" (cubes: N_i = ||a_i||_1) and norm=1
        (cross-polytopes: N_i = ||a_i||_inf) are exact. A set of lower dimension has radius 0.
        Raises InputError for an empty set and for one holding balls of any radius."""
        codes = {2: 2, "2": 2, "inf": 0, float("inf"): 0, 1: 1, "1": 1}
        if isinstance(norm, bool) or norm not in codes:
            raise _polycone.InputError("norm: expected 2, 1 or \"inf\", got %r" % (norm,))
        rows, eqs = self._H()
        f = self._out(exact)
        status, centre, radius = _polycone._poly_chebyshev(self._n, rows, eqs, codes[norm], f)
        if status == "infeasible":
            raise _polycone.InputError("chebyshev_center: the set is empty")
        if status == "unbounded":
            raise _polycone.InputError("chebyshev_center: the set holds balls of any radius (it is unbounded)")
        return _vector(centre, f), radius

    def linprog(self, c: Any, *, maximize: bool = False, tolerance: Optional[float] = DEFAULT_TOLERANCE,
                rationalize: Any = None, exact: Optional[bool] = None) -> "LinprogResult":
        """Minimizes (or maximizes) c . x over the set, exactly (see polycone.linprog)."""
        rows, eqs = self._H()
        n = self._n
        A = [r[:n] for r in rows]
        b = [-r[n] for r in rows]
        Aeq = [r[:n] for r in eqs]
        beq = [-r[n] for r in eqs]
        if exact is None:
            exact = not (self._float or _has_float(c))
        return linprog(c, A, b, Aeq, beq, bounds=(None, None), maximize=maximize, tolerance=tolerance,
                       rationalize=rationalize, exact=exact)

    # ---- operations ----
    def intersect(self, other: "Polyhedron") -> "Polyhedron":
        """The intersection (the halfspaces of both)."""
        _same_dim(self, other, "intersect")
        r1, e1 = self._H()
        r2, e2 = other._H()
        return Polyhedron._make(self._n, (r1 + r2, e1 + e2), None, self._float or other._float,
                                max(self._tol, other._tol))

    def convex_hull(self, other: "Polyhedron") -> "Polyhedron":
        """The closed convex hull of the union (the generators of both)."""
        _same_dim(self, other, "convex_hull")
        g1, l1 = self._G()
        g2, l2 = other._G()
        if not any(g[-1] > 0 for g in g1):
            return other
        if not any(g[-1] > 0 for g in g2):
            return self
        return Polyhedron._make(self._n, None, (g1 + g2, l1 + l2), self._float or other._float,
                                max(self._tol, other._tol))

    def minkowski_sum(self, other: "Polyhedron") -> "Polyhedron":
        """{x + y | x in self, y in other}: the sums of the points, the rays and lines of both."""
        _same_dim(self, other, "minkowski_sum")
        n = self._n
        g1, l1 = self._G()
        g2, l2 = other._G()
        p1 = [g for g in g1 if g[-1] > 0]
        p2 = [g for g in g2 if g[-1] > 0]
        f, tol = self._float or other._float, max(self._tol, other._tol)
        if not p1 or not p2:
            return Polyhedron._make(n, None, ([], []), f, tol)
        gens = [[p[k] * q[n] + q[k] * p[n] for k in range(n)] + [p[n] * q[n]] for p in p1 for q in p2]
        gens += [g for g in g1 + g2 if g[-1] == 0]
        return Polyhedron._make(n, None, (gens, l1 + l2), f, tol)

    def affine_image(self, E: Any, f: Any = None, *, tolerance: Optional[float] = DEFAULT_TOLERANCE,
                     rationalize: Any = None) -> "Polyhedron":
        """{E x + f | x in the set}: E an (m, n) matrix, f m numbers (0 when None)."""
        gens, lns = self._G()
        m, g, l, saw = _polycone._poly_image(self._n, gens, lns, E, f, tolerance, rationalize)
        tol = max(self._tol, _merge_tol(saw, tolerance, rationalize))
        return Polyhedron._make(m, None, (g, l), self._float or saw, tol)

    def project(self, coordinates: Sequence[int]) -> "Polyhedron":
        """The image under x -> (x_k for k in coordinates), 0-based."""
        coords = list(coordinates)
        for k in coords:
            if isinstance(k, bool) or not isinstance(k, int) or not 0 <= k < self._n:
                raise _polycone.InputError("coordinates: %r is not an index from 0 to %d" % (k, self._n - 1))
        E = [[1 if j == k else 0 for j in range(self._n)] for k in coords]
        return self.affine_image(E)

    # Drake's names
    def IsEmpty(self) -> bool:
        return self.is_empty()

    def IsBounded(self) -> bool:
        return self.is_bounded()

    def PointInSet(self, x: Any, tol: float = 0.0) -> bool:
        return self.contains(x, tolerance=tol if tol else DEFAULT_TOLERANCE)

    def ChebyshevCenter(self) -> Any:
        return self.chebyshev_center()[0]

    def Intersection(self, other: "Polyhedron") -> "Polyhedron":
        return self.intersect(other)

    def MinkowskiSum(self, other: "Polyhedron") -> "Polyhedron":
        return self.minkowski_sum(other)

    # ---- comparisons, pickling ----
    def _canonical(self) -> Tuple[Any, Any]:
        gens, lns = self._V()
        if not any(g[-1] > 0 for g in gens):
            return (), ()
        return tuple(sorted(_rows_key(gens))), _rows_key(lns)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Polyhedron):
            return NotImplemented
        return self._n == other._n and self._canonical() == other._canonical()

    def __hash__(self) -> int:
        return hash((self._n, self._canonical()))

    def __reduce__(self) -> Any:
        return (_rebuild, (self._n, self._h, self._v if self._h is None else None, self._float, self._tol))

    def __repr__(self) -> str:
        parts = []
        if self._v is not None:
            pts = sum(1 for g in self._v[0] if g[-1] > 0)
            parts.append("%d points, %d rays, %d lines" % (pts, len(self._v[0]) - pts, len(self._v[1])))
        if self._h is not None:
            parts.append("%d inequalities, %d equalities" % (len(self._h[0]), len(self._h[1])))
        return "<polycone.Polyhedron in R^%d: %s>" % (self._n, "; ".join(parts))


Polyhedron.__module__ = "polycone"
#: A bounded polyhedron is a polytope: the same class.
Polytope = Polyhedron


def _rebuild(n: int, h: Any, v: Any, as_float: bool, tol: float) -> Polyhedron:
    return Polyhedron._make(n, h, v, as_float, tol)


def HPolyhedron(A: Any, b: Any, **kwargs: Any) -> Polyhedron:
    """Drake's HPolyhedron(A, b): Polyhedron.from_halfspaces(A, b)."""
    return Polyhedron.from_halfspaces(A, b, **kwargs)


def VPolytope(vertices: Any, **kwargs: Any) -> Polyhedron:
    """Drake's VPolytope(vertices): note Drake's convention, one vertex per COLUMN (an (n, k)
    matrix); Polyhedron.from_vertices takes one per row."""
    np = _np()
    return Polyhedron.from_vertices(np.asarray(vertices).T, **kwargs)


def _merge_tol(saw_float: bool, tolerance: Any, rationalize: Any) -> float:
    if not saw_float or rationalize is not None or tolerance is None:
        return 0.0
    return float(tolerance)


def _has_float(x: Any) -> bool:
    np = _np()
    if isinstance(x, np.ndarray):
        return x.dtype.kind == "f" or (x.dtype.kind == "O" and any(isinstance(y, float) for y in x.flat))
    if isinstance(x, float):
        return True
    if isinstance(x, (list, tuple)):
        return any(_has_float(y) for y in x)
    return False


def _same_dim(p: Polyhedron, q: Polyhedron, what: str) -> None:
    if not isinstance(q, Polyhedron):
        raise TypeError("%s: expected a Polyhedron, got %s" % (what, type(q).__name__))
    if p._n != q._n:
        raise _polycone.InputError("%s: the sets live in R^%d and R^%d" % (what, p._n, q._n))


def _set_of(P: Any, what: str, **kw: Any) -> Polyhedron:
    if isinstance(P, Polyhedron):
        return P
    if isinstance(P, tuple) and len(P) in (2, 4):
        return Polyhedron.from_halfspaces(*P, **kw)
    raise TypeError("%s: expected a Polyhedron or a tuple (A, b) or (A, b, Aeq, beq), got %s" % (what, type(P).__name__))


# ---- functions ----

def _points(A: Any, b: Any, Aeq: Any, beq: Any, dim: Any, tolerance: Any, rationalize: Any,
            exact: Any, max_rays: int) -> Tuple[Any, Any, Any]:
    n, (P, R, L), f = _polycone._poly_vertices(A, b, Aeq, beq, dim, tolerance, rationalize, exact, max_rays)
    return _array(P, n, f), _array(R, n, f), _array(L, n, f)


def vertices(A: Any, b: Any, Aeq: Any = None, beq: Any = None, *, tolerance: Optional[float] = DEFAULT_TOLERANCE,
             rationalize: Any = None, exact: Optional[bool] = None, dim: Optional[int] = None,
             max_rays: int = _MAX_RAYS) -> Any:
    """The vertices of the polytope {x | A x <= b, Aeq x = beq}, one per row (sorted): an array
    of shape (k, n), k = 0 for the empty set. pypoman's compute_polytope_vertices(A, b).
    Raises InputError when the set is unbounded (generators() gives its rays and lines), and
    LimitError when the conversion holds more than max_rays rays at a step."""
    V, R, L = _points(A, b, Aeq, beq, dim, tolerance, rationalize, exact, max_rays)
    if len(R) or len(L):
        raise _polycone.InputError(
            "vertices: the set is unbounded (%d rays, %d lines): use generators() for its "
            "points, rays and lines" % (len(R), len(L)))
    return V


def generators(A: Any, b: Any, Aeq: Any = None, beq: Any = None, *, tolerance: Optional[float] = DEFAULT_TOLERANCE,
               rationalize: Any = None, exact: Optional[bool] = None, dim: Optional[int] = None,
               max_rays: int = _MAX_RAYS) -> Tuple[Any, Any, Any]:
    """(V, R, L) of {x | A x <= b, Aeq x = beq} = conv(V) + cone(R) + lin(L), minimal: the
    points (sorted), the extreme rays and a basis of the lines. With lines, the points are
    those of the minimal faces orthogonal to the lines. The empty set has none."""
    return _points(A, b, Aeq, beq, dim, tolerance, rationalize, exact, max_rays)


def halfspaces(V: Any, rays: Any = None, lines: Any = None, *, tolerance: Optional[float] = DEFAULT_TOLERANCE,
               rationalize: Any = None, exact: Optional[bool] = None, dim: Optional[int] = None,
               equalities: bool = False, max_rays: int = _MAX_RAYS) -> Tuple[Any, ...]:
    """(A, b) with conv(V) + cone(rays) + lin(lines) = {x | A x <= b}: one row per facet, each
    equality of a lower-dimensional set as two rows (equalities=True: (A, b, Aeq, beq)).
    pypoman's compute_polytope_halfspaces(V)."""
    n, (A, b, Aeq, beq), f = _polycone._poly_halfspaces(V, rays, lines, dim, tolerance, rationalize, exact,
                                                         max_rays)
    return _rows_arrays(n, A, b, Aeq, beq, f, equalities)


def _rows_arrays(n: int, A: Any, b: Any, Aeq: Any, beq: Any, f: bool, equalities: bool) -> Tuple[Any, ...]:
    if equalities:
        return _array(A, n, f), _vector(b, f), _array(Aeq, n, f), _vector(beq, f)
    if Aeq:
        A = A + Aeq + [[-x for x in r] for r in Aeq]
        b = b + beq + [-x for x in beq]
    return _array(A, n, f), _vector(b, f)


def project(A: Any, b: Any, E: Any, f: Any = None, *, Aeq: Any = None, beq: Any = None,
            tolerance: Optional[float] = DEFAULT_TOLERANCE, rationalize: Any = None,
            exact: Optional[bool] = None, equalities: bool = False) -> Tuple[Any, ...]:
    """(A', b'): the halfspaces of {E x + f | A x <= b, Aeq x = beq} (f = 0 when None)."""
    P = Polyhedron.from_halfspaces(A, b, Aeq, beq, tolerance=tolerance, rationalize=rationalize, exact=exact)
    Q = P.affine_image(E, f, tolerance=tolerance, rationalize=rationalize)
    if exact is not None:
        return Q.halfspaces(exact=exact, equalities=equalities)
    return Q.halfspaces(equalities=equalities)


def project_polytope(proj: Tuple[Any, Any], ineq: Tuple[Any, Any], eq: Optional[Tuple[Any, Any]] = None,
                     method: Optional[str] = None, **kwargs: Any) -> List[Any]:
    """pypoman's project_polytope((E, f), (A, b), eq=(C, d)): the vertices of
    {E x + f | A x <= b, C x = d}, as a list of 1-D arrays. `method` is accepted and
    ignored (the answer is exact whatever it says)."""
    E, f = proj
    A, b = ineq
    C, d = eq if eq is not None else (None, None)
    tol = kwargs.pop("tolerance", DEFAULT_TOLERANCE)
    rat = kwargs.pop("rationalize", None)
    exact = kwargs.pop("exact", None)
    if kwargs:
        raise TypeError("project_polytope: unexpected arguments %s" % ", ".join(sorted(kwargs)))
    P = Polyhedron.from_halfspaces(A, b, C, d, tolerance=tol, rationalize=rat, exact=exact)
    return list(P.affine_image(E, f, tolerance=tol, rationalize=rat).vertices())


compute_polytope_vertices = vertices
compute_polytope_halfspaces = halfspaces


def intersect(*sets: Polyhedron) -> Polyhedron:
    """The intersection of polyhedra (at least one)."""
    if not sets:
        raise TypeError("intersect: expected at least one Polyhedron")
    out = _set_of(sets[0], "intersect")
    for s in sets[1:]:
        out = out.intersect(_set_of(s, "intersect"))
    return out


def convex_hull(*sets: Any, tolerance: Optional[float] = DEFAULT_TOLERANCE, rationalize: Any = None,
                exact: Optional[bool] = None) -> Polyhedron:
    """The closed convex hull of polyhedra and point arrays (each an array of points, one per
    row): convex_hull(V) is Polyhedron.from_vertices(V)."""
    if not sets:
        raise TypeError("convex_hull: expected at least one Polyhedron or array of points")
    ps = [s if isinstance(s, Polyhedron) else
          Polyhedron.from_vertices(s, tolerance=tolerance, rationalize=rationalize, exact=exact) for s in sets]
    out = ps[0]
    for p in ps[1:]:
        out = out.convex_hull(p)
    return out


def minkowski_sum(*sets: Any, tolerance: Optional[float] = DEFAULT_TOLERANCE, rationalize: Any = None,
                  exact: Optional[bool] = None) -> Polyhedron:
    """{x + y + ...}: the Minkowski sum of polyhedra and point arrays (as convex_hull)."""
    if not sets:
        raise TypeError("minkowski_sum: expected at least one Polyhedron or array of points")
    ps = [s if isinstance(s, Polyhedron) else
          Polyhedron.from_vertices(s, tolerance=tolerance, rationalize=rationalize, exact=exact) for s in sets]
    out = ps[0]
    for p in ps[1:]:
        out = out.minkowski_sum(p)
    return out


def contains(P: Any, x: Any, *, tolerance: Optional[float] = DEFAULT_TOLERANCE, rationalize: Any = None) -> bool:
    """Is x in P (a Polyhedron or a tuple (A, b))? See Polyhedron.contains."""
    return _set_of(P, "contains", tolerance=tolerance, rationalize=rationalize).contains(
        x, tolerance=tolerance, rationalize=rationalize)


def is_empty(A: Any, b: Any = None, Aeq: Any = None, beq: Any = None, *,
             tolerance: Optional[float] = DEFAULT_TOLERANCE, rationalize: Any = None,
             dim: Optional[int] = None) -> bool:
    """Is {x | A x <= b, Aeq x = beq} empty (A may be a Polyhedron)? One exact LP."""
    if isinstance(A, Polyhedron):
        return A.is_empty()
    return Polyhedron.from_halfspaces(A, b, Aeq, beq, dim=dim, tolerance=tolerance,
                                      rationalize=rationalize).is_empty()


def chebyshev_center(A: Any, b: Any = None, Aeq: Any = None, beq: Any = None, *, norm: Any = 2,
                     tolerance: Optional[float] = DEFAULT_TOLERANCE, rationalize: Any = None,
                     exact: Optional[bool] = None) -> Tuple[Any, Any]:
    """(centre, radius) of a largest ball in {x | A x <= b} (A may be a Polyhedron); see
    Polyhedron.chebyshev_center for the exact meaning with the Euclidean norm."""
    P = A if isinstance(A, Polyhedron) else Polyhedron.from_halfspaces(
        A, b, Aeq, beq, tolerance=tolerance, rationalize=rationalize, exact=exact)
    return P.chebyshev_center(norm=norm, exact=exact)


_STATUS = {"optimal": 0, "infeasible": 2, "unbounded": 3}
_MESSAGES = {
    "optimal": "Optimization terminated successfully (exact).",
    "infeasible": "The problem is infeasible (exact Farkas certificate in `certificate`).",
    "unbounded": "The problem is unbounded (exact direction in `certificate`).",
}


def _eq(a: Any, b: Any) -> bool:
    np = _np()
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.shape == b.shape and \
            a.dtype == b.dtype and bool(np.all(a == b))
    return bool(a == b)


@dataclass(frozen=True, eq=False)
class LinprogResult:
    """The answer of polycone.linprog, named as scipy.optimize.linprog's OptimizeResult: status
    (0 optimal, 2 infeasible, 3 unbounded), success, x (a minimizer; for unbounded, a feasible
    point), fun (c . x, exact: an int or a Fraction unless floats were given; None unless optimal),
    message; the multipliers as scipy's marginals (d fun / d b, for the rows of A_ub, A_eq
    and the lower and upper bounds: ineqlin, eqlin, lower, upper); certificate: for an
    infeasible problem the Farkas multipliers (the same order: A_ub, lower, upper, A_eq),
    for an unbounded one a direction d with A_ub d <= 0, A_eq d = 0 within the bounds and
    c . d < 0 (> 0 when maximizing). Every claim is checked exactly before it is returned."""

    status: int
    success: bool
    x: Any
    fun: Any
    message: str
    ineqlin: Any = None
    eqlin: Any = None
    lower: Any = None
    upper: Any = None
    certificate: Any = None
    status_name: str = field(default="optimal")

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, LinprogResult):
            return NotImplemented
        return all(_eq(getattr(self, k), getattr(other, k)) for k in self.__dataclass_fields__)

    def __hash__(self) -> int:
        return hash((self.status, str(self.fun)))


LinprogResult.__module__ = "polycone"


def _bounds(bounds: Any, n: int) -> Tuple[List[Any], List[Any]]:
    if bounds is None:
        return [None] * n, [None] * n
    if isinstance(bounds, tuple) and len(bounds) == 2 and not isinstance(bounds[0], (tuple, list)):
        return [bounds[0]] * n, [bounds[1]] * n
    bs = list(bounds)
    if len(bs) != n:
        raise _polycone.InputError("bounds: expected one (lower, upper) pair per variable (%d), got %d" % (n, len(bs)))
    lo, hi = [], []
    for j, pair in enumerate(bs):
        if pair is None:
            lo.append(None), hi.append(None)
            continue
        if len(pair) != 2:
            raise _polycone.InputError("bounds[%d]: expected a pair (lower, upper)" % j)
        lo.append(pair[0]), hi.append(pair[1])
    return lo, hi


def linprog(c: Any, A_ub: Any = None, b_ub: Any = None, A_eq: Any = None, b_eq: Any = None,
            bounds: Any = (0, None), *, maximize: bool = False,
            tolerance: Optional[float] = DEFAULT_TOLERANCE, rationalize: Any = None,
            exact: Optional[bool] = None) -> LinprogResult:
    """Minimizes c . x subject to A_ub x <= b_ub, A_eq x = b_eq and the bounds, exactly:
    scipy.optimize.linprog's arguments and defaults (bounds=(0, None): x >= 0; None: x free;
    or one (lower, upper) pair per variable, None for no bound). maximize=True maximizes
    instead. The exact simplex (a float simplex guesses the basis, exact rationals confirm
    it), every answer certified. Returns a LinprogResult."""
    np = _np()
    n = len(np.asarray(c, dtype=object).reshape(-1))
    lo, hi = _bounds(bounds, n)
    (name, x, fun, y_ub, y_eq, y_lo, y_hi, ray, as_float) = _polycone._poly_linprog(
        c, A_ub, b_ub, A_eq, b_eq, lo, hi, bool(maximize), tolerance, rationalize, exact if exact is None else (not exact))
    cert = None
    if name == "infeasible":
        cert = _vector(y_ub + y_lo + y_hi + y_eq, as_float)
    elif name == "unbounded":
        cert = _vector(ray, as_float)
    ok = name == "optimal"
    return LinprogResult(
        status=_STATUS[name], success=ok, x=_vector(x, as_float), fun=fun, message=_MESSAGES[name],
        ineqlin=_vector(y_ub, as_float) if ok else None,
        eqlin=_vector(y_eq, as_float) if ok else None,
        lower=_vector(y_lo, as_float) if ok else None,
        upper=_vector(y_hi, as_float) if ok else None,
        certificate=cert, status_name=name)
