"""The module and the CLI give the same answers: `polycone analyze --json` and `cwc` on every
example scene, `convert` (exact and --float), `info --json` and `dual` on every example cone
file (and the CLI tests' cone files)."""
import json
import re
import subprocess
from fractions import Fraction

import pytest

import polycone
from polycone import Cone, Scene

from conftest import CDD_FILES, CLI, SCENES, SOURCE_DIR, cli_report

CLI_FILES = sorted((SOURCE_DIR / "tests" / "cli" / "cones").glob("*.*")) + sorted(
    (SOURCE_DIR / "tests" / "cli" / "good").glob("*.*"))
# an LP file (maximize/minimize) is answered by `polycone convert` alone (FORMATS.md 4)
LP_FILES = [p for p in CLI_FILES if re.search(r"^\s*(maximize|minimize)\b", p.read_text(), re.M)]
CONE_FILES = CDD_FILES + [p for p in CLI_FILES if p not in LP_FILES]
INTEGER = re.compile(r"-?[0-9]+\Z")


def ints(x):
    """The CLI writes integers past 64 bits as strings inside vectors (and pieces.total)."""
    if isinstance(x, list):
        return [int(v) if isinstance(v, str) and INTEGER.match(v) else ints(v) for v in x]
    if isinstance(x, dict):
        out = {k: ints(v) for k, v in x.items()}
        if isinstance(out.get("pieces"), dict) and isinstance(out["pieces"]["total"], str):
            out["pieces"]["total"] = int(out["pieces"]["total"])
        return out
    return x


def test_lp_files_are_refused_by_the_module_naming_the_objective():
    assert len(LP_FILES) >= 3
    for path in LP_FILES:
        with pytest.raises(ValueError, match=r"maximize|minimize"):
            polycone.convert(path)


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_analyze_agrees_with_cli(path):
    want = ints(cli_report(path))
    assert polycone.analyze(path) == want
    assert polycone.analyze(str(path)) == want
    assert polycone.analyze(Scene.from_file(path)) == want
    with open(path) as f:
        assert polycone.analyze(json.load(f, parse_float=Fraction)) == want
    assert polycone.form_closure(path).closed == want["form_closure"]
    assert polycone.force_closure(path).closed == want["force_closure"]


def test_big_integers_in_reports_are_ints(tmp_path):
    # a contact point with a 30-digit coordinate makes contact vectors past 64 bits
    big = 10**30 + 7
    d = {"polycone": 1, "space": "planar",
         "contacts": [{"point": [str(big), 1], "normal": [0, 1]}, {"point": [0, 0], "normal": [1, 0]}]}
    path = tmp_path / "big.json"
    path.write_text(json.dumps(d))
    raw = cli_report(path)
    got = polycone.analyze(d)
    assert got == ints(raw) and got == polycone.analyze(path)
    text = json.dumps(raw)
    assert '"' + str(big) + '"' in text  # the CLI quotes it ...
    flat = json.dumps(got)
    assert str(big) in flat and '"' + str(big) + '"' not in flat  # ... the module gives an int


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_cwc_agrees_with_cli(path, cli):
    cone = polycone.cwc(path)
    assert polycone.write_cdd(cone, form="face") == cli("cwc", path)
    spanned = polycone.parse_cdd(cli("cwc", path, "--span")).to_cone()
    assert spanned == cone


@pytest.mark.parametrize("path", CONE_FILES, ids=lambda p: p.name)
def test_convert_agrees_with_cli(path, cli):
    assert polycone.convert(path).to_string() == cli("convert", path)
    assert polycone.convert(path, float=True).to_string() == cli("convert", path, "--float")
    # the matrix as read, written back, converts the same
    m = polycone.read_cdd_matrix(path)
    assert polycone.convert(polycone.parse_cdd(m.to_string())).to_string() == cli("convert", path)
    # every method and thread count: the same answer, as the CLI's
    assert polycone.convert(path, method="dd", threads=2).to_string() == cli(
        "convert", path, "--method", "dd", "--threads", "2")
    assert polycone.convert(path, method="dd").to_string() == cli("convert", path)
    assert polycone.convert(path, method="rs").to_string() == cli(
        "convert", path, "--method", "rs")
    assert polycone.convert(path, method="rs").to_string() == cli("convert", path)


def test_convert_rejects_bad_method_and_threads():
    path = CONE_FILES[0]
    with pytest.raises(polycone.InputError, match="method"):
        polycone.convert(path, method="rs2")
    with pytest.raises(polycone.InputError, match="threads"):
        polycone.convert(path, threads=0)


@pytest.mark.parametrize("path", CONE_FILES, ids=lambda p: p.name)
def test_info_and_dual_agree_with_cli(path, cli):
    try:
        cone = polycone.read_cdd(path)
    except polycone.InputError as e:
        assert "expected a cone" in str(e)
        r = subprocess.run([CLI, "info", str(path)], capture_output=True, text=True)
        assert r.returncode == 2 and "expected a cone" in r.stderr
        return
    info = json.loads(cli("info", path, "--json"))
    assert info["ambient_dimension"] == cone.dim
    assert info["dimension"] == cone.dimension
    assert info["lineality_dimension"] == len(cone.lineality_space)
    assert info["pointed"] == cone.is_pointed
    assert info["extreme_rays"] == len(cone.rays) and info["facets"] == len(cone.faces)
    assert info["implicit_equalities"] == len(cone.equalities)
    assert ints(info["relative_interior_point"]) == cone.relative_interior_point
    assert ints(info["cone"]) == {"rays": cone.rays, "lines": cone.lines, "faces": cone.faces,
                                  "equalities": cone.equalities}
    dual = polycone.parse_cdd(cli("dual", path)).to_cone()
    assert dual == cone.polar()
    # the polar of an H file's cone is written as a V file, and the other way around
    form = "span" if polycone.read_cdd_matrix(path).representation == "H" else "face"
    assert polycone.write_cdd(cone.polar(), form=form) == cli("dual", path, "--minimal")
