"""polycone: exact polyhedral convex cones for the kinematics and statics of manipulation.

Cones (face form face{a} = {x | a . x <= 0}, span form span{u} + lin{l}), their polar,
intersection, convex sum and projection, and the decisions NONZERO, ELEMENT, SUBSET and
equality with certificates; cdd files; scenes of contacts and their analyses (form and
force closure, the admissible displacement and force sets, hybrid control, the contact
wrench cone). Every answer is exact: vectors come out as lists of Python ints, rationals
as fractions.Fraction. See help(polycone.Cone), help(polycone.analyze).

A pycddlib-like interface is in polycone.cdd.
"""
from __future__ import annotations

import contextlib
import json as _json
import os as _os
import re as _re
import threading as _threading
from fractions import Fraction
from typing import Any, Callable, Dict, Iterator, Optional, Union

from ._results import (
    CddMatrix,
    ClosureCertificate,
    DisplacementSet,
    ElementResult,
    EqualResult,
    FormClosure,
    ForceClosure,
    NonzeroResult,
    Piece,
    Rows,
    SubsetResult,
)
from ._reports import (
    Analysis,
    AssemblyPlan,
    Balance,
    ConeForms,
    ContactForce,
    Fixture,
    FixtureSynthesis,
    Grasp,
    GraspSynthesis,
    Mode,
    Modes,
    Motion,
    Quality,
    Report,
    Resistance,
    Step,
    exact as _exact,
)
from . import _polycone

_polycone._register_types(
    Fraction=Fraction,
    Rows=Rows,
    NonzeroResult=NonzeroResult,
    ElementResult=ElementResult,
    SubsetResult=SubsetResult,
    EqualResult=EqualResult,
    ClosureCertificate=ClosureCertificate,
    FormClosure=FormClosure,
    ForceClosure=ForceClosure,
    Piece=Piece,
    DisplacementSet=DisplacementSet,
    CddMatrix=CddMatrix,
)

from ._polycone import (  # noqa: E402
    Cone,
    InputError,
    LimitError,
    MissingFileError,
    ParseError,
    Scene,
    admissible_displacements,
    admissible_forces,
    clear_stop_request,
    clear_time_limit,
    contact_vector,
    contact_wrench_cone,
    force_closure,
    form_closure,
    is_form_closed,
    read_cdd,
    request_stop,
    scene_svg,
    set_time_limit,
    time_limit_seconds,
    write_cdd,
)
from ._union import ConeUnion  # noqa: E402
from . import _pictures  # noqa: E402  (_repr_html_ and _repr_svg_: the viewer of --html)
_pictures.install(Scene, Cone, (Analysis, Modes, AssemblyPlan, GraspSynthesis))

__version__: str = _polycone.__version__

#: The contact wrench cone (polycone cwc); the same function as contact_wrench_cone.
cwc = contact_wrench_cone

_INTEGER = _re.compile(r"-?[0-9]+\Z")

#: A progress callback: progress(stage, done, expected), expected 0 when unknown.
ProgressCallback = Callable[[str, int, int], Any]

_PROGRESS_DOC = """
    time_limit: seconds this call may run (LimitError past them), besides any deadline of
    set_time_limit. progress: a callable progress(stage, done, expected) called from the
    calling thread about five times a second while the computation runs (without the GIL):
    the stage's name ("conversion", "grasp synthesis", "fixture search", "contact modes",
    "assembly: pairs of parts", ...), the items done (increasing within a stage) and the
    items expected (0: unknown). An exception raised by progress stops the computation and
    is raised by this call."""


def _with_budget(
    progress: Optional[ProgressCallback],
    time_limit: Optional[float],
    fn: Any,
    *args: Any,
    limits: Optional[Dict[str, int]] = None,
) -> Any:
    # fn(*args) under a budget of its own (time_limit=; limits: option keys -> values, the
    # limits that are no argument of fn), its progress reported to `progress` from this
    # thread while fn runs in a worker thread (fn releases the GIL).
    limits = {k: v for k, v in (limits or {}).items() if v is not None}
    if progress is None and time_limit is None and not limits:
        return fn(*args)
    if progress is not None and not callable(progress):
        raise TypeError("progress: expected a callable progress(stage, done, expected), got %r" % (progress,))
    budget = _polycone._Budget()
    if time_limit is not None:
        budget.set_time_limit(time_limit)
    for key, value in limits.items():
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise InputError("%s: expected a positive int, got %r" % (key, value))
        budget.set_limit(key, value)
    if progress is None:
        return budget.run(fn, *args)
    box: Dict[str, Any] = {}

    def work() -> None:
        try:
            box["value"] = budget.run(fn, *args)
        except BaseException as e:  # raised in this thread below
            box["error"] = e

    worker = _threading.Thread(target=work, name="polycone", daemon=True)
    worker.start()
    last = None
    try:
        while True:
            worker.join(0.2)
            if not worker.is_alive():
                break
            now = budget.progress()
            if now[0] is not None and now != last:
                last = now
                progress(*now)
    except BaseException:
        budget.request_stop()
        worker.join()
        raise
    if "error" in box:
        raise box["error"]
    return box["value"]


def _floats_read(document: Any, tolerance: Optional[float]) -> Any:
    # A dict (a scene, an assembly) with its floats read with `tolerance` (Scene.from_dict's
    # reading: per list of numbers), as exact numbers; anything else, or tolerance=None, as is.
    if tolerance is None or not isinstance(document, dict):
        return document
    return _json.loads(_polycone._dict_json(document, None, tolerance), parse_float=Fraction)


def analyze(
    scene: Union[Scene, Dict[str, Any], str, "_os.PathLike[str]"],
    *,
    max_pieces: int = 100000,
    friction_model: str = "coulomb",
    max_friction_edges: int = 256,
    time_limit: Optional[float] = None,
    progress: Optional[ProgressCallback] = None,
    tolerance: Optional[float] = None,
) -> Analysis:
    """Everything the paper asks of a scene: the report of ``polycone analyze --json``, typed.

    scene: a Scene, a dict in the scene file format (docs/FORMATS.md section 2), or a path.
    Returns an Analysis: a dataclass whose fields are the report's keys (``a.force_set``),
    also read as a Mapping (``a["force_set"]``). The keys are those of docs/FORMATS.md
    section 3: ``dof``, ``form_closure``,
    ``accessible``, ``displacement_set`` (a list of cones), ``force_set`` (a cone),
    ``detachable``, ``pieces``, ``form_closure_certificate``, ``translational_directions``,
    ``hybrid_control``, ``force_closure`` and its certificate. A cone is the dict
    {"rays", "lines", "faces", "equalities"} of its minimal forms, a ConeForms (``.cone()``
    is the Cone). Every integer is a Python int, however large. The report is the CLI's: the
    same scene gives a report equal to json.loads of ``polycone analyze SCENE --json``, but
    with ints where the JSON holds integers past 64 bits as strings.

    tolerance: how a dict's floats are read (None: exactly; a number: as Scene.from_dict's
    tolerance=, docs/PYTHON.md); the same in modes, assembly, synth_grasp, synth_fixture,
    epsilon_quality and resists.

    Raises InputError for a bad scene, LimitError past max_pieces tree nodes (or the time
    limit). Runs without the GIL: analyses in several threads run in parallel.
    """
    scene = _floats_read(scene, tolerance)
    text = _with_budget(progress, time_limit, _polycone._analyze_json, scene, max_pieces, friction_model, max_friction_edges)
    return _pictures.attach(Analysis.from_json(_json.loads(text)), "scene", scene, text)


def modes(
    scene: Union[Scene, Dict[str, Any], str, "_os.PathLike[str]"],
    *,
    friction: bool = False,
    max_modes: int = 100000,
    max_pieces: int = 100000,
    time_limit: Optional[float] = None,
    progress: Optional[ProgressCallback] = None,
    tolerance: Optional[float] = None,
) -> Modes:
    """The contact modes of a scene: the report of ``polycone modes SCENE --json``, typed (Modes).

    scene: a Scene, a dict in the scene file format, or a path. ``report["modes"]`` lists
    every contacting/separating mode (a face of the admissible displacement cone), or with
    ``friction=True`` every sticking/sliding mode, each as {"contacting": [indices],
    "separating": [...], "sliding": {"i": "sticking" | "left" | "right" | [s1, s2]},
    "twist": [ints]}: the twist is an exact displacement that realizes the mode.
    ``report["counts"]`` has "contacting" (and "sliding" with friction). docs/FORMATS.md,
    "Contact modes", defines the keys, the tangent directions and the merge of "any" pieces.

    Raises InputError for a bad scene, LimitError past max_modes modes, max_pieces tree
    nodes, or the time limit. Runs without the GIL.
    """
    scene = _floats_read(scene, tolerance)
    text = _with_budget(progress, time_limit, _polycone._modes_json, scene, friction, max_modes, max_pieces)
    return _pictures.attach(Modes.from_json(_json.loads(text)), "modes", scene, text)


def answer(question: Union[Dict[str, Any], str], *, max_pieces: int = 100000) -> Dict[str, Any]:
    """One of ``polycone batch``'s questions answered, by the same code (docs/FORMATS.md,
    section 11): a scene (a dict with "polycone"), answered as ``analyze`` would, or
    {"question": "analyze" | "form_closure" | "force_closure" | "quality" | "resists" | "grasp"
    | "fixture" | "assembly", "scene": {...}, ...} with the question's keys ("wrench",
    "fingers", "best", "all", "lattice", "locator_radius"; "assembly": {...} for "assembly").
    Give it as a dict (numbers as every function takes them: floats exactly, "1/3" strings) or
    as its JSON text (decimals exactly as written). Returns the report
    batch writes for that line, without "line", as a dict.

    Raises InputError for a bad question or document, LimitError past max_pieces or the time
    limit. Runs without the GIL.
    """
    return _exact(_json.loads(_polycone._answer_question(question, max_pieces)))


def assembly(
    assembly: Union[Dict[str, Any], str, "_os.PathLike[str]"],
    *,
    arcs: bool = False,
    max_cells: int = 200000,
    max_pieces: int = 100000,
    max_convex_pieces: Optional[int] = None,
    time_limit: Optional[float] = None,
    progress: Optional[ProgressCallback] = None,
    tolerance: Optional[float] = None,
) -> AssemblyPlan:
    """Assembly planning: the report of ``polycone assembly FILE --json``, typed (AssemblyPlan).

    assembly: a dict in the assembly file format (docs/FORMATS.md section 9: "parts", each a
    shape with "name" and "fixed", or "shapes" for a part of several convex pieces), or a
    path. ``report["disassemblable"]`` and ``report["sequence"]`` (steps {"remove": [names],
    "from": [names], "direction": [ints]}) give the disassembly; ``report["motions"]`` the
    infinitesimal motions that separate each part; ``report["ndbg"]`` the cells of the
    non-directional blocking graph (with each cell's arcs when ``arcs=True``).

    Raises InputError for a bad assembly (overlapping parts included), LimitError past
    max_cells cells of an arrangement, max_convex_pieces convex pieces of a non-convex part
    (default: the library's, 4096) or the time limit. Runs without the GIL.
    """
    assembly = _floats_read(assembly, tolerance)
    text = _with_budget(
        progress, time_limit, _polycone._assembly_json, assembly, arcs, max_cells, max_pieces,
        limits={"max_convex_pieces": max_convex_pieces},
    )
    return _pictures.attach(AssemblyPlan.from_json(_json.loads(text)), "assembly", assembly, text)


def assembly_svg(
    assembly: Union[Dict[str, Any], str, "_os.PathLike[str]"],
    *,
    max_cells: int = 200000,
    max_pieces: int = 100000,
) -> str:
    """The picture ``polycone assembly --svg`` draws of a planar disassembly, as SVG text."""
    return _polycone._assembly_svg(assembly, max_cells, max_pieces)


def synth_grasp(
    scene: Union[Dict[str, Any], str, "_os.PathLike[str]"],
    fingers: int,
    *,
    best: Optional[int] = 1,
    threads: int = 0,
    max_subsets: int = 200000000,
    max_pieces: int = 100000,
    time_limit: Optional[float] = None,
    progress: Optional[ProgressCallback] = None,
    tolerance: Optional[float] = None,
    regions: bool = False,
    region_steps: int = 8,
    max_region_grasps: int = 100,
    friction_model: str = "pyramid",
    max_friction_edges: int = 256,
) -> GraspSynthesis:
    """Grasp synthesis: the report of ``polycone synth grasp SCENE --fingers K --json``, typed.

    scene: a dict in the synthesis scene format (an "object" and "candidates": a list of
    {"point": [...]}, or {"spacing": s}; docs/FORMATS.md section 11), or a path. ``best=N``
    keeps the N best grasps by the Ferrari-Canny epsilon; ``best=None`` reports every K-subset
    that holds (``--all``). ``report["grasps"]`` lists {"candidates": [indices], "points",
    "quality", "quality_squared" (exact), "quality_exact"}, best first; ``report["subsets"]``
    counts what was decided and pruned. threads=0: one per core (the same answer).
    regions=True (the CLI's --regions, docs/FORMATS.md section 11) adds each reported
    grasp's independent contact regions ("regions", on a grid of region_steps; for at most
    max_region_grasps grasps, LimitError past it). friction_model="coulomb" (the CLI's
    --friction-model coulomb; spatial friction) also closes the subsets the inscribed
    pyramids miss but the true Coulomb cones hold, counted in report["coulomb"] (at most
    max_friction_edges pyramid edges per contact; past it a subset is undetermined, not
    closed); the default "pyramid" decides on the inscribed pyramids.

    Raises InputError for a bad scene or too many fingers, LimitError past max_subsets
    subsets or the time limit. Runs without the GIL.
    """
    scene = _floats_read(scene, tolerance)
    text = _with_budget(
        progress, time_limit, _polycone._grasps_json, scene, fingers, 0 if best is None else best, threads, max_subsets, max_pieces,
        regions, region_steps, max_region_grasps, friction_model, max_friction_edges,
    )
    return _pictures.attach(GraspSynthesis.from_json(_json.loads(text)), "grasps", scene, text)


def synth_fixture(
    scene: Union[Dict[str, Any], str, "_os.PathLike[str]"],
    lattice: Any,
    *,
    locator_radius: Any = 0,
    max_fixtures: int = 100000,
    max_triples: int = 2000000000,
    max_holes: int = 4000000,
    time_limit: Optional[float] = None,
    progress: Optional[ProgressCallback] = None,
    tolerance: Optional[float] = None,
) -> FixtureSynthesis:
    """Fixture synthesis: the report of ``polycone synth fixture SCENE --lattice PITCH
    --locator-radius R --json``, typed (FixtureSynthesis).

    scene: a dict in the fixture scene format (a planar "object", a polygon or a box;
    docs/FORMATS.md section 12), or a path. lattice and locator_radius: numbers (int,
    Fraction, decimal string or float, read as its decimal). ``report["fixtures"]`` lists
    every design of three lattice locators and a clamp that holds the part in form closure,
    best first: {"pose": {"translation", "rotation"}, "locators": [[i, j] x 3], "edges",
    "contacts" (the clamp's last), "clamp_segment", "clamp_parameter", "quality", ...}.
    Exact numbers come back as ints and Fractions, the others (algebraic poses) as floats.

    Raises InputError for a bad scene or lengths, LimitError past max_fixtures designs,
    max_triples triples of lattice holes, max_holes holes near the part, or the time limit.
    Runs without the GIL.
    """
    scene = _floats_read(scene, tolerance)
    text = _with_budget(
        progress, time_limit, _polycone._fixtures_json, scene, str(lattice), str(locator_radius), max_fixtures,
        max_triples, max_holes,
    )
    return FixtureSynthesis.from_json(_json.loads(text))


def fixture_svg(
    scene: Union[Dict[str, Any], str, "_os.PathLike[str]"],
    lattice: Any,
    *,
    locator_radius: Any = 0,
    frames: int = 6,
    max_fixtures: int = 100000,
) -> str:
    """The picture ``polycone synth fixture --svg`` draws (the best `frames` fixtures), as SVG text."""
    return _polycone._fixtures_svg(scene, str(lattice), str(locator_radius), max_fixtures, frames)


def epsilon_quality(
    scene: Union[Scene, Dict[str, Any], str, "_os.PathLike[str]"],
    *,
    max_pieces: int = 100000,
    friction_model: str = "coulomb",
    max_friction_edges: int = 256,
    tolerance: Optional[float] = None,
) -> Quality:
    return Quality.from_json(
        _polycone.epsilon_quality(
            _floats_read(scene, tolerance), max_pieces=max_pieces, friction_model=friction_model, max_friction_edges=max_friction_edges
        )
    )


def resists(
    scene: Union[Scene, Dict[str, Any], str, "_os.PathLike[str]"],
    wrench: Any,
    *,
    max_pieces: int = 100000,
    friction_model: str = "coulomb",
    max_friction_edges: int = 256,
    rationalize: Any = None,
    tolerance: Optional[float] = None,
) -> Resistance:
    return Resistance.from_json(
        _polycone.resists(
            _floats_read(scene, tolerance),
            wrench,
            max_pieces=max_pieces,
            friction_model=friction_model,
            max_friction_edges=max_friction_edges,
            rationalize=rationalize,
            tolerance=tolerance,
        )
    )


def form_closed_batch(sets: Any, n: Optional[int] = None, *, threads: Optional[int] = None, rationalize: Any = None,
                      tolerance: Optional[float] = None) -> Any:
    answers = _polycone.form_closed_batch(sets, n, threads=threads, rationalize=rationalize, tolerance=tolerance)
    if type(sets).__module__ == "numpy" and type(sets).__name__ == "ndarray":
        import numpy

        return numpy.array(answers, dtype=bool)
    return answers


epsilon_quality.__doc__ = (_polycone.epsilon_quality.__doc__ or "").split("\n", 1)[-1].strip().replace(
    "as `polycone quality --json` reports it:\na dict with", "as `polycone quality --json` reports it:\na Quality with"
)
resists.__doc__ = (_polycone.resists.__doc__ or "").split("\n", 1)[-1].strip().replace(
    "A dict: `resists`", "A Resistance (true when it resists): `resists`"
)
form_closed_batch.__doc__ = (_polycone.form_closed_batch.__doc__ or "").split("\n", 1)[-1].strip().replace(
    "in order, as a list of bools.", "in order, as a list of bools (a numpy bool array when sets is a numpy array)."
)


def read_cdd_matrix(path: Union[str, "_os.PathLike[str]"]) -> CddMatrix:
    """Reads a cdd file (.ine or .ext) as it is: a CddMatrix of exact numbers."""
    return _polycone._read_cdd_matrix(path)


def parse_cdd(text: str, source: str = "<string>") -> CddMatrix:
    """Reads cdd text as a CddMatrix; `source` names it in messages."""
    return _polycone._parse_cdd(text, source)


def convert(
    matrix: Union[CddMatrix, str, "_os.PathLike[str]"],
    *,
    float: bool = False,
    max_rays: int = 1_000_000,
    rationalize: Any = None,
    tolerance: Optional[float] = None,
    method: str = "auto",
    threads: int = 1,
    time_limit: Optional[float] = None,
    progress: Optional[ProgressCallback] = None,
) -> CddMatrix:
    """The other representation of a cdd matrix (H -> V or V -> H), minimal and canonical:
    what ``polycone convert`` writes (``convert(path).to_string()`` is the CLI's output).

    matrix: a CddMatrix or the path of a cdd file. Polytopes and polyhedra are converted
    through homogenization, as cddlib does. float=True computes in doubles (the CLI's
    --float), exact otherwise. Raises LimitError past max_rays rays at a step.
    method="auto" lets exact LPs answer first where they pay (the cone {0}, rows proved
    redundant) and falls back to reverse search when the double description's intermediate
    cones outgrow max_rays; "dd" runs the double description alone, "rs" reverse search
    alone (memory for the answer only); threads splits a large step's adjacency tests.
    The CLI's --method and --threads: the answer is the same for each.
    """
    if not isinstance(matrix, CddMatrix):
        matrix = read_cdd_matrix(matrix)
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise InputError("threads: expected a positive int, got %r" % (threads,))
    return _with_budget(progress, time_limit, _polycone._convert, matrix, float, max_rays, rationalize, method, threads,
                        tolerance)


for _f in (analyze, modes, assembly, synth_grasp, synth_fixture, convert):
    _f.__doc__ = (_f.__doc__ or "").rstrip() + "\n" + _PROGRESS_DOC + "\n    "
del _f


@contextlib.contextmanager
def time_limit(seconds: float) -> Iterator[None]:
    """Within the block, computations past `seconds` raise LimitError; the deadline is
    removed on leaving it. The deadline is process-wide (all threads share it)."""
    set_time_limit(seconds)
    try:
        yield
    finally:
        clear_time_limit()


def as_array(vectors: Any, dtype: Any = float) -> Any:
    """Exact vectors (lists of ints or Fractions, Rows, a vector) as a numpy float array,
    each entry correctly rounded."""
    import numpy

    def conv(v: Any) -> Any:
        return [conv(x) for x in v] if isinstance(v, (list, tuple)) else v.__float__()

    if isinstance(vectors, Rows):
        return vectors.as_array(dtype)
    return numpy.array(conv(vectors), dtype=dtype)


from . import cdd  # noqa: E402  (the pycddlib-like shim; needs the names above)

__all__ = [
    "CddMatrix",
    "ClosureCertificate",
    "Cone",
    "ConeUnion",
    "DisplacementSet",
    "ElementResult",
    "EqualResult",
    "FormClosure",
    "ForceClosure",
    "InputError",
    "LimitError",
    "MissingFileError",
    "Report",
    "ConeForms",
    "Analysis",
    "Modes",
    "Mode",
    "Quality",
    "Resistance",
    "Balance",
    "ContactForce",
    "GraspSynthesis",
    "Grasp",
    "FixtureSynthesis",
    "Fixture",
    "AssemblyPlan",
    "Motion",
    "Step",
    "NonzeroResult",
    "ParseError",
    "Piece",
    "Rows",
    "Scene",
    "SubsetResult",
    "admissible_displacements",
    "admissible_forces",
    "analyze",
    "answer",
    "as_array",
    "assembly",
    "assembly_svg",
    "synth_grasp",
    "synth_fixture",
    "fixture_svg",
    "cdd",
    "clear_stop_request",
    "clear_time_limit",
    "contact_vector",
    "contact_wrench_cone",
    "convert",
    "cwc",
    "epsilon_quality",
    "force_closure",
    "form_closed_batch",
    "form_closure",
    "is_form_closed",
    "modes",
    "parse_cdd",
    "read_cdd",
    "read_cdd_matrix",
    "request_stop",
    "resists",
    "scene_svg",
    "set_time_limit",
    "time_limit",
    "time_limit_seconds",
    "write_cdd",
]

from .polytope import *  # noqa: E402,F401,F403  (polytopes and polyhedra: polytope.py)
__all__ += polytope.__all__  # noqa: F405
