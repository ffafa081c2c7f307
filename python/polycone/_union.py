"""polycone.ConeUnion: a finite union of cones (section 5 of the paper)."""
from __future__ import annotations

from typing import Any, Iterable, Iterator, List, Optional, Tuple

from . import _polycone
from ._polycone import Cone
from ._results import NonzeroResult


class ConeUnion:
    """A finite union A_1 u ... u A_N of cones of R^dim, such as the admissible displacement
    set of a body with convex-vertex ("any") contacts. It is not a cone in general, but its
    polar is: (A_1 u ... u A_N)* = (A_1 + ... + A_N)* (eq. 30-31). Immutable."""

    __slots__ = ("_pieces", "_dim")

    def __init__(self, pieces: Iterable[Cone] = (), *, dim: Optional[int] = None):
        self._pieces: Tuple[Cone, ...] = tuple(pieces)
        for p in self._pieces:
            if not isinstance(p, Cone):
                raise TypeError(f"ConeUnion: expected Cone pieces, got {type(p).__name__}")
        if dim is None:
            if not self._pieces:
                raise _polycone.InputError("ConeUnion: no pieces, so the dimension is unknown: give dim=")
            dim = self._pieces[0].dim
        self._dim = int(dim)
        for k, p in enumerate(self._pieces):
            if p.dim != self._dim:
                raise _polycone.InputError(f"ConeUnion: piece {k} lives in R^{p.dim}, the union in R^{self._dim}")

    @property
    def dim(self) -> int:
        """The ambient dimension."""
        return self._dim

    @property
    def pieces(self) -> Tuple[Cone, ...]:
        return self._pieces

    def __len__(self) -> int:
        return len(self._pieces)

    def __iter__(self) -> Iterator[Cone]:
        return iter(self._pieces)

    def __getitem__(self, k: int) -> Cone:
        return self._pieces[k]

    def __repr__(self) -> str:
        return f"<polycone.ConeUnion of {len(self._pieces)} cones in R^{self._dim}>"

    def united(self, other: "ConeUnion") -> "ConeUnion":
        """X u Y."""
        return ConeUnion(self._pieces + tuple(other), dim=self._dim)

    def intersected(self, cone: Cone) -> "ConeUnion":
        """(A_1 u ... u A_N) n C = (A_1 n C) u ... u (A_N n C)."""
        return ConeUnion([p.intersection(cone) for p in self._pieces], dim=self._dim)

    def __eq__(self, other: object) -> bool:
        """The same pieces in the same order (and the same dimension): equality of the
        representation, as a pickle round trip keeps it (not of the sets: use
        simplified() on both, or compare polars, for that)."""
        if not isinstance(other, ConeUnion):
            return NotImplemented
        return self._dim == other._dim and self._pieces == other._pieces

    def __hash__(self) -> int:
        return hash((self._dim, self._pieces))

    def is_zero(self, method: str = "auto") -> Tuple[bool, Optional[int], Optional[NonzeroResult]]:
        """Is every piece {0}? Returns (zero, k, certificate): when not, piece k holds the
        nonzero element of the NonzeroResult `certificate`."""
        return _polycone._union_is_zero(self._pieces, self._dim, method)

    def find_piece_containing(self, vector: Any, method: str = "auto", *, rationalize: Any = None,
                              tolerance: Optional[float] = None) -> Optional[int]:
        """The index of the first piece holding the vector, or None."""
        return _polycone._union_find(self._pieces, self._dim, vector, method, rationalize, tolerance)

    def contains(self, vector: Any, method: str = "auto", *, rationalize: Any = None,
                 tolerance: Optional[float] = None) -> bool:
        """Is the vector in some piece?"""
        return self.find_piece_containing(vector, method, rationalize=rationalize, tolerance=tolerance) is not None

    def __contains__(self, vector: Any) -> bool:
        return self.contains(vector)

    def polar(self) -> Cone:
        """(A_1 u ... u A_N)* = (A_1 + ... + A_N)* (eq. 30-31), a cone."""
        return _polycone._union_polar(self._pieces, self._dim)

    def convex_hull(self) -> Cone:
        """The smallest cone holding the union: A_1 + ... + A_N."""
        return _polycone._union_convex_hull(self._pieces, self._dim)

    def essential_pieces(self, method: str = "auto") -> List[int]:
        """The indices of the pieces that simplified() keeps, in order."""
        return _polycone._union_essential(self._pieces, self._dim, method)

    def simplified(self, method: str = "auto") -> "ConeUnion":
        """The same union with the {0} pieces dropped, and each piece contained in another
        dropped (of equal pieces the first is kept)."""
        return ConeUnion([self._pieces[k] for k in self.essential_pieces(method)], dim=self._dim)
