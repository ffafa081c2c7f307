"""progress= and time_limit= of the long functions (a budget of one call, core/budget.hpp), and
the library's option keys spelt as keyword arguments in messages."""
import time

import pytest

import polycone
from polycone import InputError, LimitError

from conftest import SOURCE_DIR


def cyclic(n, d):
    """The cyclic polytope C(n, d)'s vertices as a CddMatrix: a conversion of seconds for
    C(60, 8) (minutes: cut short here), of a fraction of a second for small ones."""
    rows = [" ".join(["1"] + [str(i**k) for k in range(1, d + 1)]) for i in range(1, n + 1)]
    text = "V-representation\nbegin\n%d %d integer\n%s\nend\n" % (n, d + 1, "\n".join(rows))
    return polycone.parse_cdd(text, "cyclic")


class Enough(Exception):
    pass


def test_progress_is_called_with_increasing_counts_and_raising_stops_the_run():
    calls = []

    def progress(stage, done, expected):
        calls.append((stage, done, expected))
        if len(calls) >= 4:
            raise Enough("seen enough")

    start = time.monotonic()
    with pytest.raises(Enough):
        polycone.convert(cyclic(60, 8), method="dd", progress=progress)
    seconds = time.monotonic() - start
    assert len(calls) == 4
    assert all(stage == "conversion" for stage, _, _ in calls), calls
    assert all(0 <= done <= expected for _, done, expected in calls), calls
    dones = [done for _, done, _ in calls]
    assert dones == sorted(dones) and dones[0] < dones[-1], calls  # increasing
    # C(60, 8) takes minutes; the callback stopped it within a few calls (about 5 a second)
    assert seconds < 30, seconds


def test_progress_leaves_the_answer_unchanged():
    calls = []
    matrix = cyclic(30, 6)
    with_progress = polycone.convert(matrix, progress=lambda *a: calls.append(a))
    assert with_progress.to_string() == polycone.convert(matrix).to_string()
    for stage, done, expected in calls:
        assert isinstance(stage, str) and 0 <= done and expected >= 0
    with pytest.raises(TypeError, match="progress"):
        polycone.convert(matrix, progress=42)


def test_time_limit_of_one_call():
    start = time.monotonic()
    with pytest.raises(LimitError, match=r"time limit of 0\.3 s; raise it \(time_limit=SECONDS\)"):
        polycone.convert(cyclic(60, 8), time_limit=0.3)
    assert time.monotonic() - start < 20
    assert polycone.time_limit_seconds() == 0  # the process's deadline is untouched
    with pytest.raises(InputError, match=r"^time_limit=: expected a positive number"):
        polycone.convert(cyclic(10, 4), time_limit=-1)
    # with progress too: the same error
    with pytest.raises(LimitError, match="time_limit=SECONDS"):
        polycone.convert(cyclic(60, 8), time_limit=0.3, progress=lambda *a: None)


def test_the_process_stop_request_stops_a_call_with_its_own_budget():
    polycone.request_stop()
    try:
        with pytest.raises(KeyboardInterrupt):
            polycone.convert(cyclic(40, 8), time_limit=100)
    finally:
        polycone.clear_stop_request()


def test_grasp_synthesis_reports_its_subsets():
    calls = []
    hexagon = SOURCE_DIR / "examples" / "synthesis" / "hexagon.json"
    plain = polycone.synth_grasp(hexagon, 4, best=None, threads=2)
    assert polycone.synth_grasp(hexagon, 4, best=None, threads=2, progress=lambda *a: calls.append(a)) == plain
    for stage, done, expected in calls:
        assert stage in ("grasp synthesis", "conversion") and done <= expected or expected == 0


def test_limit_messages_spell_keyword_arguments():
    with pytest.raises(LimitError, match=r"raise the limit \(max_rays=\) if memory allows"):
        polycone.convert(cyclic(20, 6), max_rays=5, method="dd")
    block = SOURCE_DIR / "examples" / "scenes" / "box_on_table.json"
    if block.exists():
        with pytest.raises(LimitError, match=r"raise the limit \(max_modes=\) to go on"):
            polycone.modes(block, friction=True, max_modes=2)
