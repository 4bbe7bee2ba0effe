"""porebox.study against `porebox study`: the same files and contents (wall times
aside), the table as numpy arrays, refusals as Python exceptions with the command line's
messages; a study stopped part way (SIGKILL, SIGINT) and resumed ends with the
uninterrupted study's outputs, and only results that still stand are kept."""
import json
import os
import shutil
import signal
import subprocess
import time

import pytest

import porebox
from outputs_compared import BINARY, SMALL, files_under, without_timings

TERZAGHI = {
    "name": "terzaghi_py",
    "kind": "terzaghi",
    "base": {"steps": 2000},
    "curves": [{"label": "grid", "vary": {"cells_x": [1, 1], "cells_y": [6, 12]}}],
}
VARIANTS = ("c0v0", "c0v1", "c0v2", "c0v3")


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


def test_refusals_raise_with_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(dict(TERZAGHI, curves=[{"label": "a", "vary": {"cels_x": [2]}}])))
    with pytest.raises(porebox.SceneError) as e:
        porebox.study(bad, out=tmp_path / "out")
    assert str(bad) in str(e.value) and "cels_x" in str(e.value)
    with pytest.raises(porebox.SceneError, match="nowhere.json.*a readable study file"):
        porebox.study(tmp_path / "nowhere.json")  # the command line's refusal, as out defaults from the file
    good = tmp_path / "good.json"
    good.write_text(json.dumps(TERZAGHI))
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "keep.txt").write_text("mine")
    with pytest.raises(porebox.RunError, match="busy"):
        porebox.study(good, out=tmp_path / "busy")
    assert (tmp_path / "busy" / "keep.txt").read_text() == "mine"


@pytest.fixture(scope="module")
def shears(tmp_path_factory):
    """Four short shears of the small coupled scene from one shared specimen: the study
    file and its uninterrupted run."""
    d = tmp_path_factory.mktemp("shears")
    file = d / "shears.json"
    file.write_text(json.dumps({
        "name": "shears", "kind": "scene",
        "base": {"scene": SMALL, "set": {"fluid.cells_x": 3}},
        "curves": [{"label": "end", "vary": {"shear.axial_strain_end": [0.002, 0.003, 0.004, 0.005]}}]}))
    subprocess.run([BINARY, "study", str(file), "--out", str(d / "whole"), "--quiet"], check=True, capture_output=True)
    return file, d / "whole"


def study_outputs(out):
    with open(out / "study.json", encoding="utf-8") as f:
        study = without_timings(json.load(f))
    with open(out / "study.csv", encoding="utf-8") as f:
        rows = [line.split(",") for line in f.read().splitlines()]
    wall = rows[0].index("wall_time_s")
    return study, [r[:wall] + r[wall + 1:] for r in rows]


@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGINT])
def test_a_study_stopped_part_way_resumes_to_the_uninterrupted_outputs(tmp_path, shears, how):
    """Stopped once the first variant's result is written and the second is shearing:
    SIGKILL (the shearing variant's last periodic checkpoint stays) or SIGINT (it
    checkpoints as it stops); either way it goes on from there, not from the start."""
    file, whole = shears
    stopped = tmp_path / "stopped"
    study = subprocess.Popen([BINARY, "study", str(file), "--out", str(stopped), "--jobs", "1", "--quiet",
                              "--checkpoint-every", "200"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    checkpoint = stopped / "variants" / "c0v1" / "checkpoint.pbox"  # the second variant 200 steps into its shear
    deadline = time.time() + 300
    while not checkpoint.exists() and time.time() < deadline and study.poll() is None:
        time.sleep(0.005)
    assert study.poll() is None, "the study ended before it could be stopped"
    os.killpg(study.pid, how)
    study.wait()
    assert (stopped / "variants" / "c0v0" / "result.json").exists()
    assert not (stopped / "variants" / "c0v3" / "result.json").exists()
    assert checkpoint.exists()
    resumed = subprocess.run([BINARY, "study", str(file), "--out", str(stopped), "--resume", "--quiet"],
                             capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    assert "1 of 4 variants kept" in resumed.stdout or "2 of 4 variants kept" in resumed.stdout
    assert study_outputs(stopped) == study_outputs(whole)
    with open(stopped / "variants" / "c0v1" / "summary.json", encoding="utf-8") as f:
        assert json.load(f)["resumed_from_step"] > 0  # continued from its checkpoint, not run again
    for v in VARIANTS:
        name = f"variants/{v}/series.csv"
        assert (stopped / name).read_bytes() == (whole / name).read_bytes(), name


def test_resume_keeps_only_results_that_stand(tmp_path, shears):
    file, whole = shears
    out = tmp_path / "done"
    shutil.copytree(whole, out)
    # A result whose run was of another scene, and one whose summary says otherwise, run again.
    scene = out / "variants" / "c0v2" / "scene.json"
    scene.write_text(scene.read_text().replace('"axial_strain_end": 0.004', '"axial_strain_end": 0.0041'))
    summary = out / "variants" / "c0v3" / "summary.json"
    summary.write_text(summary.read_text().replace('"status": "completed"', '"status": "interrupted"'))
    again = subprocess.run([BINARY, "study", str(file), "--out", str(out), "--resume", "--emit-jobs"],
                           capture_output=True, text=True, check=True)
    assert "2 of 4 variants kept" in again.stdout
    jobs = (out / "jobs.txt").read_text().splitlines()
    assert [j.split("'--variant' ")[1].split()[0].strip("'") for j in jobs] == ["c0v2", "c0v3"]
    missing = subprocess.run([BINARY, "study", str(file), "--out", str(tmp_path / "empty"), "--resume"],
                             capture_output=True, text=True)
    assert missing.returncode == 2 and "no study to continue" in missing.stderr
