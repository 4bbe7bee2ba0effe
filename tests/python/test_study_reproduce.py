"""porebox.study and porebox.reproduce against `porebox study` and `porebox reproduce`:
the same files with the same contents (wall times aside), their tables as numpy arrays,
and their refusals as Python exceptions with the command line's messages."""
import json
import subprocess

import pytest

import porebox
from outputs_compared import BINARY, SMALL, TIMINGS, files_under

TERZAGHI = {
    "name": "terzaghi_py",
    "kind": "terzaghi",
    "base": {"steps": 2000},
    "curves": [{"label": "grid", "vary": {"cells_x": [1, 1], "cells_y": [6, 12]}}],
}


def without_timings(x):
    if isinstance(x, dict):
        return {k: without_timings(v) for k, v in x.items() if k not in TIMINGS}
    if isinstance(x, list):
        return [without_timings(v) for v in x]
    return x


def test_a_study_writes_what_the_command_line_writes(tmp_path):
    file = tmp_path / "terzaghi.json"
    file.write_text(json.dumps(TERZAGHI))
    r = porebox.study(file, out=tmp_path / "py")
    subprocess.run([BINARY, "study", str(file), "--out", str(tmp_path / "cli"), "--quiet"], check=True,
                   capture_output=True)
    assert r.ok and files_under(tmp_path / "py") == files_under(tmp_path / "cli")
    with open(tmp_path / "cli" / "study.json", encoding="utf-8") as f:
        assert without_timings(r.study) == without_timings(json.load(f))
    assert list(r.table["id"]) == ["c0v0", "c0v1"]
    errors = r.table["pressure_rms_error"]
    assert errors.dtype == float and errors[1] < errors[0] / 2.5  # second order in space, as the study checks


def test_reproduce_writes_what_the_command_line_writes(tmp_path):
    """Nine reduced tests sharing one specimen (a few seconds), both ways."""
    with open(SMALL, encoding="utf-8") as f:
        base = json.load(f)
    (tmp_path / "scenes").mkdir()
    for n in range(1, 10):
        s = json.loads(json.dumps(base))
        s["name"] = f"tiny{n}"
        s["shear"]["axial_strain_end"] = 0.001
        (tmp_path / "scenes" / f"test{n}_tiny.json").write_text(json.dumps(s))
    r = porebox.reproduce(out=tmp_path / "py", scenes=tmp_path / "scenes", jobs=2)
    subprocess.run([BINARY, "reproduce", "--scenes", str(tmp_path / "scenes"), "--out", str(tmp_path / "cli"),
                    "--jobs", "2", "--quiet"], check=True, capture_output=True)
    assert r.ok and files_under(tmp_path / "py") == files_under(tmp_path / "cli")
    with open(tmp_path / "cli" / "report.json", encoding="utf-8") as f:
        assert without_timings(r.report) == without_timings(json.load(f))
    for n in range(1, 10):
        name = f"tiny{n}/series.csv"
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_refusals_raise_with_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(dict(TERZAGHI, curves=[{"label": "a", "vary": {"cels_x": [2]}}])))
    with pytest.raises(porebox.SceneError) as e:
        porebox.study(bad, out=tmp_path / "out")
    assert str(bad) in str(e.value) and "cels_x" in str(e.value)
    with pytest.raises(porebox.SceneError, match="name"):
        porebox.study(tmp_path / "nowhere.json")
    with pytest.raises(porebox.RunError, match="--seeds needs a whole number"):
        porebox.reproduce(out=tmp_path / "r", seeds=500)
    good = tmp_path / "good.json"
    good.write_text(json.dumps(TERZAGHI))
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "keep.txt").write_text("mine")
    with pytest.raises(porebox.RunError, match="busy"):
        porebox.study(good, out=tmp_path / "busy")
    assert (tmp_path / "busy" / "keep.txt").read_text() == "mine"
