"""porebox.study and porebox.reproduce against `porebox study` and `porebox reproduce`:
the same files with the same contents (wall times aside), their tables as numpy arrays,
and their refusals as Python exceptions with the command line's messages."""
import json
import os
import shutil
import signal
import subprocess
import time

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


def tiny_table(tmp_path):
    """Nine reduced tests (a few seconds in all) in tmp_path/scenes."""
    with open(SMALL, encoding="utf-8") as f:
        base = json.load(f)
    (tmp_path / "scenes").mkdir()
    for n in range(1, 10):
        s = json.loads(json.dumps(base))
        s["name"] = f"tiny{n}"
        s["shear"]["axial_strain_end"] = 0.001 + 0.0002 * n
        (tmp_path / "scenes" / f"test{n}_tiny.json").write_text(json.dumps(s))
    return tmp_path / "scenes"


def test_reproduce_writes_what_the_command_line_writes(tmp_path):
    tiny_table(tmp_path)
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


def shear_study(tmp_path):
    """Four short shears of the small coupled scene from one shared specimen."""
    file = tmp_path / "shears.json"
    file.write_text(json.dumps({
        "name": "shears", "kind": "scene",
        "base": {"scene": SMALL, "set": {"fluid.cells_x": 3}},
        "curves": [{"label": "end", "vary": {"shear.axial_strain_end": [0.002, 0.003, 0.004, 0.005]}}]}))
    return file


def study_outputs(out):
    with open(out / "study.json", encoding="utf-8") as f:
        study = without_timings(json.load(f))
    with open(out / "study.csv", encoding="utf-8") as f:
        rows = [line.split(",") for line in f.read().splitlines()]
    wall = rows[0].index("wall_time_s")
    return study, [r[:wall] + r[wall + 1:] for r in rows]


@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGINT])
def test_a_study_stopped_part_way_resumes_to_the_uninterrupted_outputs(tmp_path, how):
    """Stopped once the first variant's result is written and the second is shearing:
    SIGKILL (nothing saved by the run) or SIGINT (the shearing variant checkpoints)."""
    file = shear_study(tmp_path)
    stopped = tmp_path / "stopped"
    study = subprocess.Popen([BINARY, "study", str(file), "--out", str(stopped), "--jobs", "1", "--quiet"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    second = stopped / "variants" / "c0v1" / "series.csv"
    deadline = time.time() + 300
    while not (second.exists() and second.stat().st_size > 1500) and time.time() < deadline and study.poll() is None:
        time.sleep(0.02)
    assert study.poll() is None, "the study ended before it could be stopped"
    os.killpg(study.pid, how)
    study.wait()
    assert (stopped / "variants" / "c0v0" / "result.json").exists()
    assert not (stopped / "variants" / "c0v3" / "result.json").exists()
    if how == signal.SIGINT:
        assert (stopped / "variants" / "c0v1" / "checkpoint.pbox").exists()
    resumed = subprocess.run([BINARY, "study", str(file), "--out", str(stopped), "--resume", "--quiet"],
                             capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    assert "1 of 4 variants kept" in resumed.stdout or "2 of 4 variants kept" in resumed.stdout
    whole = tmp_path / "whole"
    subprocess.run([BINARY, "study", str(file), "--out", str(whole), "--quiet"], check=True, capture_output=True)
    assert study_outputs(stopped) == study_outputs(whole)
    if how == signal.SIGINT:  # continued from its checkpoint, not run again
        with open(stopped / "variants" / "c0v1" / "summary.json", encoding="utf-8") as f:
            assert json.load(f)["resumed_from_step"] > 0
    for v in ("c0v0", "c0v1", "c0v2", "c0v3"):
        name = f"variants/{v}/series.csv"
        assert (stopped / name).read_bytes() == (whole / name).read_bytes(), name


def test_resume_keeps_only_results_that_stand(tmp_path):
    file = shear_study(tmp_path)
    out = tmp_path / "done"
    subprocess.run([BINARY, "study", str(file), "--out", str(out), "--quiet"], check=True, capture_output=True)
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


def test_a_reproduce_killed_part_way_resumes_to_the_uninterrupted_outputs(tmp_path):
    scenes = tiny_table(tmp_path)
    stopped = tmp_path / "stopped"
    run = subprocess.Popen([BINARY, "reproduce", "--scenes", str(scenes), "--out", str(stopped), "--jobs", "1",
                            "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    done = lambda: sum((stopped / f"tiny{n}" / "summary.json").exists() for n in range(1, 10))
    deadline = time.time() + 300
    while done() < 3 and time.time() < deadline and run.poll() is None:
        time.sleep(0.02)
    assert run.poll() is None, "reproduce ended before it could be killed"
    os.killpg(run.pid, signal.SIGKILL)
    run.wait()
    kept = done()
    assert 3 <= kept < 9
    resumed = porebox.reproduce(out=stopped, scenes=scenes, jobs=2, resume=True)
    assert resumed.ok and f"{kept} of 9 tests kept" in resumed.log
    whole = porebox.reproduce(out=tmp_path / "whole", scenes=scenes, jobs=2)
    assert without_timings(resumed.report) == without_timings(whole.report)
    for n in range(1, 10):
        name = f"tiny{n}/series.csv"
        assert (stopped / name).read_bytes() == (tmp_path / "whole" / name).read_bytes(), name


def test_reproduce_emitted_as_jobs_and_collected_is_the_direct_run(tmp_path):
    """--emit-jobs, the commands run by GNU parallel two at a time (tests sharing a
    specimen start together and prepare it side by side), then --collect."""
    scenes = tiny_table(tmp_path)
    out = tmp_path / "jobs"
    subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--out", str(out), "--emit-jobs"], check=True,
                   capture_output=True)
    lines = (out / "jobs.txt").read_text().splitlines()
    assert len(lines) == 9
    with open(out / "jobs.txt", encoding="utf-8") as f:
        subprocess.run(["parallel", "--jobs", "2"], stdin=f, check=True, capture_output=True)
    collected = subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--collect", str(out), "--quiet"],
                               capture_output=True, text=True)
    assert collected.returncode == 0, collected.stderr
    direct = porebox.reproduce(out=tmp_path / "direct", scenes=scenes, jobs=2)
    with open(out / "report.json", encoding="utf-8") as f:
        assert without_timings(json.load(f)) == without_timings(direct.report)
    for n in range(1, 10):
        name = f"tiny{n}/series.csv"
        assert (out / name).read_bytes() == (tmp_path / "direct" / name).read_bytes(), name
    # One test lost: --collect names it and fails; --resume --emit-jobs gives its command alone.
    shutil.rmtree(out / "tiny4")
    lost = subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--collect", str(out), "--quiet"],
                          capture_output=True, text=True)
    assert lost.returncode == 1 and "tiny4" in lost.stderr
    subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--out", str(out), "--resume", "--emit-jobs"],
                   check=True, capture_output=True)
    [line] = (out / "jobs.txt").read_text().splitlines()
    assert "tiny4" in line
