"""The porebox Python package against the command line: scenes, refusals, runs, the
byte-for-byte equality of their files, the series as numpy arrays, the interrupt.

Run by ctest (tests/CMakeLists.txt) with Debian's python3 -m pytest; POREBOX_BINARY
names the command line, POREBOX_SOURCE_DIR the repository.
"""
import json
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import porebox
from outputs_compared import BINARY, SMALL, assert_same_outputs, cli_run, interrupt_when, series_written, small_scene


def test_version_is_the_command_lines():
    said = subprocess.run([BINARY, "version"], capture_output=True, text=True, check=True).stdout
    assert porebox.__version__ in said


def test_scene_load_set_and_the_resolved_dict():
    s = porebox.Scene.load(SMALL)
    with open(SMALL, encoding="utf-8") as f:
        raw = json.load(f)
    d = s.to_dict()
    assert d["name"] == raw["name"] == s.name
    assert "dt" in json.dumps(d["time"])  # defaults resolved: keys the file does not name
    s.set("shear.axial_strain_end", 0.004).set("consolidation.sigma3", 150e3)
    d = s.to_dict()
    assert d["shear"]["axial_strain_end"] == 0.004
    assert d["consolidation"]["sigma3"] == 150e3
    # The same as the command line's `porebox check --set ...` prints.
    said = subprocess.run(
        [BINARY, "check", SMALL, "--set", "shear.axial_strain_end=0.004", "--set", "consolidation.sigma3=150000.0"],
        capture_output=True, text=True, check=True).stdout
    printed = json.loads(said[said.index("{"):])
    d.pop("porebox", None)
    printed.pop("porebox", None)
    assert printed == d


def test_settings_that_hold_only_together_are_set_at_once():
    s = porebox.Scene.load(SMALL)
    with pytest.raises(porebox.SceneError) as e:
        s.set("shear.method", "drained")  # the scene's fluid is not for a drained test
    assert "/fluid" in str(e.value)
    s.set({"shear.method": "drained", "fluid": None})
    d = s.to_dict()
    assert d["shear"]["method"] == "drained" and "fluid" not in d


def test_scene_from_dict():
    with open(SMALL, encoding="utf-8") as f:
        raw = json.load(f)
    s = porebox.Scene.from_dict(raw)
    assert s.file == "<dict>"
    assert s.to_dict()["grains"]["count"] == raw["grains"]["count"]


@pytest.mark.parametrize("path,value,where", [
    ("grains.count", -5, "/grains/count"),
    ("grains.cuont", 10, "cuont"),
    ("shear.axial_strain_end", "far", "/shear/axial_strain_end"),
    ("fluid.cells_x", 0, "/fluid/cells_x"),
])
def test_refused_settings_raise_scene_error_naming_file_and_path(path, value, where):
    s = porebox.Scene.load(SMALL)
    before = s.to_dict()
    with pytest.raises(porebox.SceneError) as e:
        s.set(path, value)
    assert isinstance(e.value, ValueError)
    assert SMALL in str(e.value)
    assert where in str(e.value)
    assert s.to_dict() == before  # a refused setting leaves the scene as it was


def test_bad_scenes_from_dicts_and_files():
    with pytest.raises(porebox.SceneError) as e:
        porebox.Scene.from_dict({"grains": {"count": "many"}})
    assert "<dict>" in str(e.value) and "/grains/count" in str(e.value)
    with pytest.raises(porebox.SceneError) as e:
        porebox.Scene.load("/nowhere/scene.json")
    assert "/nowhere/scene.json" in str(e.value)
    with pytest.raises(TypeError):
        porebox.Scene([1, 2])


def test_a_run_writes_what_the_command_line_writes(tmp_path):
    r = porebox.run(small_scene(), out=tmp_path / "py")
    cli_run(tmp_path / "cli")
    assert r.status == "completed"
    assert sorted(os.path.relpath(f, tmp_path / "py") for f in r.files) == sorted(
        os.path.relpath(os.path.join(d, f), tmp_path / "cli") for d, _, fs in os.walk(tmp_path / "cli") for f in fs)
    assert_same_outputs(tmp_path / "py", tmp_path / "cli")


def test_the_series_as_numpy_arrays(tmp_path):
    r = porebox.run(small_scene(), out=tmp_path / "r")
    with open(tmp_path / "r" / "series.csv", encoding="utf-8") as f:
        header = f.readline().strip().split(",")
        rows = [line for line in f if line.strip()]
    assert list(r.series) == header
    for name, col in r.series.items():
        assert isinstance(col, np.ndarray) and col.dtype == float and len(col) == len(rows), name
    assert r.series["axial_strain"][-1] == pytest.approx(r.summary["axial_strain_final"], rel=1e-12)
    assert r.series["deviator_Pa"] == pytest.approx(r.series["sigma1_Pa"] - r.series["sigma3_Pa"], rel=1e-9, abs=1e-6)
    assert os.path.join(str(tmp_path / "r"), "summary.json") in r.files


def test_a_run_into_a_directory_in_use_raises(tmp_path):
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "keep.txt").write_text("mine")
    with pytest.raises(porebox.RunError) as e:
        porebox.run(small_scene(), out=tmp_path / "busy")
    assert "busy" in str(e.value)
    assert (tmp_path / "busy" / "keep.txt").read_text() == "mine"


def interrupt_while_shearing(scene, out):
    """Runs scene into out and sends SIGINT once its shear has written a few rows."""
    interrupt_when(series_written(out), lambda: porebox.run(scene, out=out))


def test_resume_continues_an_interrupted_run_to_the_uninterrupted_ones_series(tmp_path):
    scene = porebox.Scene.load(SMALL).set("shear.axial_strain_end", 0.01)
    with pytest.raises(KeyboardInterrupt):
        interrupt_while_shearing(scene, tmp_path / "stopped")
    r = porebox.resume(tmp_path / "stopped")
    whole = porebox.run(scene, out=tmp_path / "whole")
    assert r.status == whole.status == "completed"
    assert (tmp_path / "stopped" / "series.csv").read_bytes() == (tmp_path / "whole" / "series.csv").read_bytes()
    assert r.summary["resumed_from_step"] > 0


def test_resume_without_a_checkpoint_raises_naming_it(tmp_path):
    porebox.run(small_scene(), out=tmp_path / "done")  # completed: its checkpoint is gone
    with pytest.raises(porebox.RunError) as e:
        porebox.resume(tmp_path / "done")
    assert "checkpoint" in str(e.value) and "done" in str(e.value)
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "scene.json").write_text("{}")
    (tmp_path / "bad" / "checkpoint.pbox").write_bytes(b"not a checkpoint")
    with pytest.raises(porebox.RunError) as e:
        porebox.resume(tmp_path / "bad")
    assert "checkpoint.pbox" in str(e.value)


def test_ctrl_c_stops_the_run_after_its_step_and_raises_keyboard_interrupt(tmp_path):
    scene = porebox.Scene.load(SMALL).set("shear.axial_strain_end", 0.5)
    out = tmp_path / "long"
    with pytest.raises(KeyboardInterrupt) as e:  # SIGINT while the run holds no GIL
        interrupt_while_shearing(scene, out)
    assert "porebox resume" in str(e.value)
    with open(out / "summary.json", encoding="utf-8") as f:
        assert json.load(f)["status"] == "interrupted"
    assert (out / "checkpoint.pbox").exists()
    # Python's own handler is back at the system's level: the next Ctrl-C is Python's.
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        threading.Event().wait(2.0)
