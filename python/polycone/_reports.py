"""Typed reports: the results of analyze, modes, epsilon_quality, resists, synth_grasp,
synth_fixture and assembly.

Each report is a dict of the CLI's JSON report (docs/FORMATS.md), so that everything a dict
does still works (``report["force_set"]``, ``json.dumps(report, default=str)``, equality with
json.loads of the CLI's output where the JSON has no fractions), and a typed record: its
keys are declared with their types (the class annotations here and in __init__.pyi), and read
as attributes (``report.force_set``; a declared key the report leaves out reads None; the key
"from" reads ``from_``). Numbers are exact and of one kind: integers are Python ints (of any
size), other rationals ``fractions.Fraction`` (never "p/q" strings; an integer is never a
Fraction); the few approximations
the reports document (epsilon, the angles of algebraic poses) are floats. A cone is a
ConeForms (its rays, lines, faces and equalities as Rows, with ``as_array()``; ``.cone()``
builds the polycone.Cone). Every report pickles and compares equal to its copy.
"""
from __future__ import annotations

import re
from fractions import Fraction
from typing import Any, ClassVar, Dict, Iterator, List, Optional, Tuple, Union

from ._results import Rows

Number = Union[int, Fraction]

_INTEGER = re.compile(r"-?[0-9]+\Z")
_RATIONAL = re.compile(r"-?[0-9]+/[0-9]+\Z")

# Keys whose values are names (of parts, axes, contacts), never numbers, however they look.
_NAME_KEYS = frozenset(
    {"name", "names", "axes", "parts", "moving", "rest", "remove", "from", "insert", "into", "blocked", "space",
     "decided_by", "force_closure_decided_by", "friction_model", "model", "kind", "combine"}
)


def exact(value: Any, key: Optional[str] = None) -> Any:
    """A report's value with its numbers exact and of one kind: an integer is an int (also
    when written as a decimal string, past 64 bits, or given as a Fraction), any other
    rational a Fraction (also when written "p/q"); names (under _NAME_KEYS) untouched."""
    if key in _NAME_KEYS:
        return value
    if isinstance(value, Fraction):
        return value.numerator if value.denominator == 1 else value
    if isinstance(value, str):
        if _INTEGER.match(value):
            return int(value)
        if _RATIONAL.match(value):
            return Fraction(value)
        return value
    if isinstance(value, list):
        return [exact(v) for v in value]
    if isinstance(value, dict):
        return {k: exact(v, k) for k, v in value.items()}
    return value


def _plain(value: Any) -> Any:
    if isinstance(value, Rows):
        return [list(r) for r in value]
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


class Report(dict):
    """The base of the typed reports: a dict whose declared keys (the class annotations) are
    also read as attributes."""

    __slots__ = ()
    # the attribute -> the report's key, where the key is not a Python identifier
    _KEY_OF: ClassVar[Dict[str, str]] = {}
    # the key -> how its JSON value becomes the report's value (default: exact())
    _CONVERT: ClassVar[Dict[str, Any]] = {}

    @classmethod
    def from_json(cls, d: Dict[str, Any]) -> Any:
        """The report of the CLI's JSON object `d` (json.loads of its --json output)."""
        r = cls()
        for k, v in d.items():
            convert = cls._CONVERT.get(k)
            r[k] = convert(v) if convert is not None and v is not None else exact(v, k)
        return r

    @classmethod
    def declared_keys(cls) -> Tuple[str, ...]:
        """The keys this report type declares (a report may lack optional ones, and a newer
        library may add others)."""
        out: List[str] = []
        for c in reversed(cls.__mro__):
            for name in vars(c).get("__annotations__", {}):
                if not name.startswith("_") and name not in out:
                    out.append(name)
        return tuple(cls._KEY_OF.get(n, n) for n in out)

    def __getattr__(self, name: str) -> Any:
        key = self._KEY_OF.get(name, name)
        if key in self:
            return self[key]
        if key in self.declared_keys():
            return None
        raise AttributeError(f"{type(self).__name__} has no key {key!r} (its keys: {', '.join(self)})")

    def to_dict(self) -> Dict[str, Any]:
        """The report as plain dicts and lists (exact numbers kept: ints and Fractions)."""
        return _plain(self)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({dict.__repr__(self)})"

    def __reduce__(self) -> Any:
        return (_rebuild, (type(self), dict(self)))


def _rebuild(cls: Any, items: Dict[str, Any]) -> Any:
    r = cls()
    r.update(items)
    return r


class ConeForms(Report):
    """A cone as a report writes it: its minimal span form (rays, lines) and face form (faces,
    equalities), each a Rows of primitive integer vectors (a key the report leaves out is
    None). ``cone()`` is the polycone.Cone."""

    rays: Optional[Rows]
    lines: Optional[Rows]
    faces: Optional[Rows]
    equalities: Optional[Rows]

    @classmethod
    def from_json(cls, d: Dict[str, Any]) -> "ConeForms":
        lists = {k: exact(v) for k, v in d.items()}
        dim = next((len(v[0]) for v in lists.values() if isinstance(v, list) and v and isinstance(v[0], list)), 0)
        r = cls()
        for k, v in lists.items():
            r[k] = Rows(v, dim) if k in ("rays", "lines", "faces", "equalities") else v
        return r

    @property
    def dim(self) -> int:
        """The dimension of the space (0 when every list is empty)."""
        return next((r.dim for r in self.values() if isinstance(r, Rows) and r.dim), 0)

    def cone(self, dim: Optional[int] = None) -> Any:
        """The cone as a polycone.Cone (dim: needed only when every list is empty)."""
        from . import Cone

        d = {k: v for k, v in self.items() if k in ("rays", "lines", "faces", "equalities")}
        return Cone.from_dict(d, dim=dim if dim is not None else (self.dim or None))


def _cone(v: Any) -> ConeForms:
    return ConeForms.from_json(v)


def _cones(v: Any) -> List[ConeForms]:
    return [ConeForms.from_json(c) for c in v]


def _list_of(cls: Any) -> Any:
    return lambda v: [cls.from_json(x) for x in v]


# ---- analyze ----


class Analysis(Report):
    """The report of ``polycone analyze --json`` (docs/FORMATS.md section 3)."""

    polycone: Optional[int]
    name: Optional[str]
    space: Optional[str]
    dof: Optional[int]
    axes: Optional[Dict[str, List[str]]]
    form_closure: Optional[bool]
    accessible: Optional[bool]
    detachable: Optional[bool]
    displacement_set: Optional[List[ConeForms]]
    force_set: Optional[ConeForms]
    pieces: Optional[Dict[str, int]]
    form_closure_certificate: Optional[Dict[str, Any]]
    translational_directions: Optional[List[ConeForms]]
    translational_source: Optional[List[int]]
    hybrid_control: Optional[Dict[str, Any]]
    friction: Optional[bool]
    force_closure: Optional[bool]
    friction_model: Optional[str]
    force_closure_decided_by: Optional[str]
    friction_edges: Optional[int]
    force_closure_margin: Optional[float]
    force_closure_certificate: Optional[Dict[str, Any]]

    _CONVERT = {
        "displacement_set": _cones,
        "force_set": _cone,
        "translational_directions": _cones,
        "hybrid_control": lambda v: {k: _cones(x) if k == "position_both_senses" else exact(x, k) for k, x in v.items()},
    }


# ---- modes ----


class Mode(Report):
    """One contact mode: the contacts kept (``contacting``) and left (``separating``), the
    sliding ones' senses, and an exact ``twist`` realizing it."""

    contacting: Optional[List[int]]
    separating: Optional[List[int]]
    sliding: Optional[Dict[str, Any]]
    twist: Optional[List[int]]


class Modes(Report):
    """The report of ``polycone modes --json`` (docs/FORMATS.md section 8)."""

    polycone: Optional[int]
    name: Optional[str]
    space: Optional[str]
    dof: Optional[int]
    axes: Optional[List[str]]
    friction: Optional[bool]
    counts: Optional[Dict[str, int]]
    contacts: Optional[List[Any]]
    modes: Optional[List[Mode]]

    _CONVERT = {"modes": _list_of(Mode)}


# ---- quality and resists ----


class Quality(Report):
    """The Ferrari-Canny epsilon of a grasp (``polycone quality --json``'s "quality"):
    ``epsilon`` a float, ``epsilon_squared`` exact (int or Fraction), the weakest facet exact."""

    closed: Optional[bool]
    epsilon: Optional[float]
    epsilon_squared: Optional[Number]
    exact: Optional[bool]
    error_bound: Optional[float]
    weakest_direction: Optional[List[float]]
    weakest_facet: Optional[List[Number]]
    weakest_choice: Optional[List[int]]
    centroid: Optional[List[Number]]
    torque_scale: Optional[float]
    torque_scale_squared: Optional[Number]
    facets: Optional[int]


class ContactForce(Report):
    """One generator of a balance: contact, normal and friction edge, the force and wrench
    d = [f; x cross f], and its exact multiplier (>= 0)."""

    contact: Optional[int]
    normal: Optional[int]
    edge: Optional[int]
    force: Optional[List[Number]]
    wrench: Optional[List[Number]]
    multiplier: Optional[Number]


class Balance(Report):
    """The contact forces balancing the wrench under one ``choice`` of the "any" contacts."""

    choice: Optional[List[int]]
    forces: Optional[List[ContactForce]]

    _CONVERT = {"forces": _list_of(ContactForce)}


class Resistance(Report):
    """Do the contacts resist the wrench? When yes, ``balances``; when no, a ``twist`` under
    the failing ``choice`` and ``coulomb`` (the no holds for the true Coulomb cones)."""

    resists: Optional[bool]
    decided_by: Optional[str]
    balances: Optional[List[Balance]]
    twist: Optional[List[int]]
    choice: Optional[List[int]]
    coulomb: Optional[bool]

    _CONVERT = {"balances": _list_of(Balance)}


# ---- synthesis ----


class Grasp(Report):
    """One grasp found: the ``candidates`` used (indices), their ``points``, the epsilon
    ``quality`` (a float) and ``quality_squared`` (exact)."""

    candidates: Optional[List[int]]
    points: Optional[List[List[Number]]]
    quality: Optional[float]
    quality_squared: Optional[Number]
    quality_exact: Optional[bool]
    regions: Optional[List[Dict[str, Any]]]
    regions_exact: Optional[bool]


class GraspSynthesis(Report):
    """The report of ``polycone synth grasp --json`` (docs/FORMATS.md section 11)."""

    polycone: Optional[int]
    name: Optional[str]
    space: Optional[str]
    fingers: Optional[int]
    friction: Optional[bool]
    candidates: Optional[List[Any]]
    subsets: Optional[Dict[str, int]]
    grasps: Optional[List[Grasp]]
    region_steps: Optional[int]

    _CONVERT = {"grasps": _list_of(Grasp)}


class Fixture(Report):
    """One fixture design: the part's ``pose``, three lattice ``locators`` and the clamp,
    the edges they touch, the ``contacts`` (the clamp's last) and the epsilon quality."""

    pose: Optional[Dict[str, Any]]
    locators: Optional[List[List[int]]]
    edges: Optional[List[int]]
    locator_edges: Optional[List[int]]
    contacts: Optional[List[Any]]
    clamp_segment: Optional[List[Any]]
    clamp_parameter: Optional[Number]
    quality: Optional[float]
    quality_squared: Optional[Number]
    exact: Optional[bool]


class FixtureSynthesis(Report):
    """The report of ``polycone synth fixture --json`` (docs/FORMATS.md section 12)."""

    polycone: Optional[int]
    name: Optional[str]
    space: Optional[str]
    lattice: Optional[Number]
    locator_radius: Optional[Number]
    edges: Optional[int]
    searched: Optional[Dict[str, int]]
    fixtures: Optional[List[Fixture]]

    _CONVERT = {"fixtures": _list_of(Fixture)}


# ---- assembly ----


class Motion(Report):
    """The infinitesimal motions of the parts ``moving`` against the ``rest``."""

    moving: Optional[List[str]]
    rest: Optional[List[str]]
    contacts: Optional[int]
    accessible: Optional[bool]
    displacement_set: Optional[List[ConeForms]]
    translations: Optional[List[ConeForms]]

    _CONVERT = {"displacement_set": _cones, "translations": _cones}


class Step(Report):
    """A disassembly step: the parts removed (``remove``), those they leave (``from_``: the
    report's key "from") and the ``direction``; or an assembly step (``insert``, ``into``)."""

    remove: Optional[List[str]]
    from_: Optional[List[str]]
    insert: Optional[List[str]]
    into: Optional[List[str]]
    direction: Optional[List[int]]

    _KEY_OF = {"from_": "from"}


class AssemblyPlan(Report):
    """The report of ``polycone assembly --json`` (docs/FORMATS.md section 9)."""

    polycone: Optional[int]
    name: Optional[str]
    space: Optional[str]
    parts: Optional[List[Dict[str, Any]]]
    touching: Optional[List[Dict[str, Any]]]
    motions: Optional[List[Motion]]
    ndbg: Optional[Dict[str, Any]]
    disassemblable: Optional[bool]
    sequence: Optional[List[Step]]
    blocked: Optional[List[Any]]
    direction_changes: Optional[int]
    assembly_sequence: Optional[List[Step]]

    _CONVERT = {"motions": _list_of(Motion), "sequence": _list_of(Step), "assembly_sequence": _list_of(Step)}


REPORTS = (ConeForms, Analysis, Mode, Modes, Quality, ContactForce, Balance, Resistance, Grasp, GraspSynthesis,
           Fixture, FixtureSynthesis, Motion, Step, AssemblyPlan)
