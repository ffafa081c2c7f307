"""batch's questions from Python (polycone.answer): the same code as `polycone batch`, so the
same reports as the functions that answer each question alone."""
import json
from pathlib import Path

import pytest

import polycone

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def scenes():
    return sorted((EXAMPLES / "scenes").glob("*.json"))


@pytest.mark.parametrize("path", scenes(), ids=lambda p: p.stem)
def test_a_scene_is_answered_as_analyze(path):
    scene = json.loads(path.read_text())
    assert polycone.answer(scene) == polycone.analyze(scene)
    assert polycone.answer({"question": "analyze", "scene": scene}) == polycone.analyze(scene)
    # as JSON text: decimals exactly as written, as analyze reads the file (the dict above
    # holds json.loads's floats, taken exactly: other numbers)
    assert polycone.answer(path.read_text()) == polycone.analyze(path)


@pytest.mark.parametrize("path", scenes(), ids=lambda p: p.stem)
def test_closure_questions_agree_with_the_functions(path):
    scene = json.loads(path.read_text())
    assert polycone.answer({"question": "form_closure", "scene": scene}) == {
        "form_closure": polycone.is_form_closed(scene)
    }
    fc = polycone.answer({"question": "force_closure", "scene": scene})
    assert fc["force_closure"] == polycone.force_closure(scene).closed
    q = polycone.answer({"question": "quality", "scene": scene})
    assert q["quality"]["epsilon"] == polycone.epsilon_quality(scene)["epsilon"]


def test_bad_questions_name_the_key():
    scene = json.loads((EXAMPLES / "scenes" / "fig5.json").read_text())
    with pytest.raises(polycone.InputError, match=r"question: unknown question 'anaylze'"):
        polycone.answer({"question": "anaylze", "scene": scene})
    with pytest.raises(polycone.InputError, match=r"did you mean 'wrench'\?"):
        polycone.answer({"question": "resists", "scene": scene, "wrnech": [0, -1, 0]})
    with pytest.raises(polycone.InputError, match=r"not a JSON object on one line"):
        polycone.answer("[1, 2")
