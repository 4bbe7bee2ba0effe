"""porebox.Simulation, the live assembly: stepped in pieces and with callbacks it writes
what the command line writes; its arrays against the series it writes and against
closed sums of their own; callbacks that end a stage; Ctrl-C and close(); every misuse a
Python exception naming it."""
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import porebox
from outputs_compared import SMALL, SOURCE, assert_same_outputs, cli_run, interrupt_when, series_written, small_scene


def read_series(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def test_stepped_in_pieces_with_callbacks_it_writes_what_the_command_line_writes(tmp_path):
    sim = porebox.Simulation(small_scene(), out=tmp_path / "live")
    looked = []

    def scribble(s):  # reads everything, then writes over the copies it was given
        b, c = s.bodies(), s.contacts()
        looked.append((s.stage, len(b["id"]), len(c["a"])))
        for arrays in (b, c):
            for v in arrays.values():
                if v.dtype.kind == "f":
                    v[...] = np.nan
        grid = s.pore_grid()
        if grid is not None:
            grid["u"][...] = 1e9

    sim.on_step(scribble, every=997)
    assert sim.step(3) and sim.where()["run_step"] == 3 and sim.stage == "generation"
    assert sim.step(250) and sim.where()["run_step"] == 253
    stages = [sim.stage]
    while sim.run_stage():
        stages.append(sim.stage)
        sim.step(10)
    r = sim.result
    assert stages == ["generation", "consolidation", "shear"]
    assert {s for s, _, _ in looked} == set(stages)
    assert r.status == "completed" and "stages_ended_by_callback" not in r.summary
    cli_run(tmp_path / "cli")
    assert_same_outputs(tmp_path / "live", tmp_path / "cli")


def test_the_live_measures_are_the_rows_the_series_writes(tmp_path):
    """At each step a row was written, the measures a callback read are that row (one
    function); contacts, void ratio, the top platen's load and the pore grid are then
    summed again from the arrays, an independent path."""
    seen = {}

    def keep(s):
        if s.stage != "shear":
            return
        m, bodies, contacts, grid = s.measures(), s.bodies(), s.contacts(), s.pore_grid()
        grains = bodies["kind"] == "grain"
        solid = np.sum(np.pi * bodies["radius"][grains] ** 2)
        walls = bodies["kind"] == "wall"
        top = bodies["id"][walls][np.argmax(bodies["position"][walls, 1])]
        on_top = contacts["a"] == top  # a is the wall in a wall contact; fn acts on the disk
        assert grid["u"].shape == grid["porosity"].shape == (6, 3)
        assert np.all((grid["porosity"] > 0) & (grid["porosity"] < 1))
        seen[int(m["step"])] = dict(
            measures=m, contacts=len(contacts["a"]),
            void_ratio=(m["width_m"] * m["height_m"] - solid) / solid,
            top_load=np.sum(contacts["normal_force"][on_top]), u=grid["u"].copy())

    sim = porebox.Simulation(small_scene(), out=tmp_path / "r")
    sim.on_step(keep, every=1)
    r = sim.run()
    header, rows = read_series(tmp_path / "r" / "series.csv")
    assert r.status == "completed" and len(rows) > 5
    for row in rows:
        got = seen[int(row[header.index("step")])]
        m = got["measures"]
        for name, value in zip(header, row):
            assert m[name] == value or (math.isnan(value) and math.isnan(m[name])), name
        assert m["mean_effective_stress_Pa"] == pytest.approx(0.5 * (m["sigma1_eff_Pa"] + m["sigma3_eff_Pa"]))
        assert got["contacts"] == m["contacts"]
        assert got["void_ratio"] == pytest.approx(m["void_ratio"], rel=1e-12)
        assert got["top_load"] == pytest.approx(m["top_wall_load_N"], rel=1e-9)
        u = got["u"]
        assert all(u[j, i] == m[f"u_r{j}_c{i}_Pa"] for j in range(6) for i in range(3))


def test_a_callback_ends_the_shear_as_its_own_end_would(tmp_path):
    def until_strain(s):
        return s.stage != "shear" or s.measures()["axial_strain"] < 0.001

    sim = porebox.Simulation(small_scene(), out=tmp_path / "r")
    sim.on_step(until_strain, every=10)
    r = sim.run()
    assert r.status == "completed" and r.summary["stop_reason"] == "callback"
    [ended] = r.summary["stages_ended_by_callback"]
    assert ended.startswith("shear at step ")
    strain, step = r.series["axial_strain"], r.series["step"]
    per_step = (strain[-2] - strain[0]) / (step[-2] - step[0])  # the platen moves at a constant speed
    # The first look at or past 0.001 ended it: within the 10 steps between looks, and
    # the step it ended at is the last row, as at the test's own end.
    assert 0.001 <= strain[-1] < 0.001 + 10.5 * per_step
    assert r.summary["axial_strain_final"] == strain[-1] and np.all(np.diff(strain) > 0)


def test_a_callback_limited_to_the_shear_never_meets_a_preparation_row(tmp_path):
    seen = []

    def until_strain(s):  # reads a shear column: a preparation row has none
        seen.append(s.stage)
        return s.measures()["axial_strain"] < 0.001

    sim = porebox.Simulation(small_scene(), out=tmp_path / "r")
    sim.on_step(until_strain, every=10, stage="shear")
    r = sim.run()
    assert r.status == "completed" and r.summary["stop_reason"] == "callback"
    assert seen and set(seen) == {"shear"}
    with pytest.raises(ValueError, match="stage 'shearing' is none of generation, consolidation, shear"):
        porebox.Simulation(small_scene(), out=tmp_path / "q").on_step(until_strain, stage="shearing")


def test_a_callback_ends_consolidation_and_the_shear_starts_there(tmp_path):
    def stop_at_200(s):
        if s.stage == "consolidation" and s.where()["stage_step"] == 200:
            s.stop_stage()

    sim = porebox.Simulation(small_scene(), out=tmp_path / "r")
    sim.on_step(stop_at_200, every=100)
    assert sim.run_stage() and sim.stage == "consolidation"
    assert sim.run_stage() and sim.stage == "shear"
    assert sim.where()["stage_step"] == 1
    r = sim.run()
    assert r.summary["stages_ended_by_callback"] == ["consolidation at step 200"]
    assert "callback" in r.summary["specimen_source"]
    header, rows = read_series(tmp_path / "r" / "preparation.csv")
    assert rows[-1][header.index("stage")] == 1


def test_a_callback_that_raises_fails_the_run_and_raises_its_exception(tmp_path):
    def broken(s):
        if s.stage == "consolidation":
            raise ValueError("my mistake")

    sim = porebox.Simulation(small_scene(), out=tmp_path / "r")
    sim.on_step(broken, every=50)
    with pytest.raises(ValueError, match="my mistake"):
        sim.run()
    assert sim.finished
    with open(tmp_path / "r" / "summary.json", encoding="utf-8") as f:
        summary = json.load(f)
    assert summary["status"] == "failed" and "ValueError" in summary["message"]
    for use in (sim.bodies, sim.contacts, sim.measures, sim.step, sim.run_stage):
        with pytest.raises(porebox.SimulationError, match="ended"):
            use()


def test_inside_a_callback_the_run_cannot_be_stepped_or_closed(tmp_path):
    refused = []

    def reentrant(s):
        for call in (s.step, s.run, s.close):
            try:
                call()
            except porebox.SimulationError as e:
                refused.append(str(e))
        return False

    sim = porebox.Simulation(small_scene(), out=tmp_path / "r")
    sim.on_step(reentrant, every=1000)
    sim.run()
    assert len(refused) >= 3 and all("callback" in m for m in refused)


def test_close_stops_the_shear_with_a_checkpoint_that_resumes_to_the_whole_run(tmp_path):
    sim = porebox.Simulation(small_scene(0.006), out=tmp_path / "r")
    sim.run_stage()
    sim.run_stage()
    assert sim.stage == "shear"
    sim.step(2000)
    r = sim.close()
    assert r.status == "interrupted" and (tmp_path / "r" / "checkpoint.pbox").exists()
    assert sim.close() is r or sim.close().status == "interrupted"  # closing twice does nothing more
    resumed = porebox.resume(tmp_path / "r")
    cli_run(tmp_path / "cli", 0.006)
    assert resumed.status == "completed"
    assert (tmp_path / "r" / "series.csv").read_bytes() == (tmp_path / "cli" / "series.csv").read_bytes()


def test_ctrl_c_while_stepping_stops_after_the_step_and_raises_keyboard_interrupt(tmp_path):
    out = tmp_path / "long"
    sim = porebox.Simulation(small_scene(0.5), out=out)
    with pytest.raises(KeyboardInterrupt) as e:
        interrupt_when(series_written(out), sim.run)
    assert "porebox.resume" in str(e.value) and sim.finished
    with open(out / "summary.json", encoding="utf-8") as f:
        assert json.load(f)["status"] == "interrupted"
    assert (out / "checkpoint.pbox").exists()


def test_misuse_raises_naming_what(tmp_path):
    sim = porebox.Simulation(small_scene(), out=tmp_path / "r")
    with pytest.raises(porebox.SimulationError, match="not at a step"):
        sim.bodies()
    with pytest.raises(porebox.SimulationError, match="not ended"):
        sim.result
    for bad in (0, -3, 2.5, "10", True):
        with pytest.raises(TypeError, match="every"):
            sim.on_step(lambda s: None, every=bad)
        with pytest.raises(TypeError, match="n:"):
            sim.step(bad)
    with pytest.raises(TypeError, match="on_step"):
        sim.on_step("not a function")
    with pytest.raises(porebox.SimulationError, match="callback"):
        sim.stop_stage()
    sim.close()  # never started: nothing to end
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "keep.txt").write_text("mine")
    with pytest.raises(porebox.RunError, match="busy"):
        porebox.Simulation(small_scene(), out=tmp_path / "busy").step()


def test_numpy_values_in_a_scene_and_an_array_of_the_wrong_shape(tmp_path):
    s = small_scene().set("gravity", np.array([0.0, -9.81]))
    assert s.to_dict()["gravity"] == [0.0, -9.81]
    s.set("grains.count", np.int64(200))
    assert s.to_dict()["grains"]["count"] == 200
    with pytest.raises(porebox.SceneError) as e:
        s.set("gravity", np.zeros((2, 2)))
    assert "gravity" in str(e.value)
    assert s.to_dict()["gravity"] == [0.0, -9.81]  # refused: left as it was


def test_the_live_assembly_example_runs_and_its_callback_ends_the_shear(tmp_path):
    pytest.importorskip("matplotlib")
    example = os.path.join(SOURCE, "examples", "live_assembly.py")
    done = subprocess.run([sys.executable, example, str(tmp_path / "ex")], capture_output=True, text=True,
                          env=dict(os.environ, PYTHONPATH=os.path.dirname(porebox.__path__[0])))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "ex" / "live_assembly.png").stat().st_size > 10000
    with open(tmp_path / "ex" / "summary.json", encoding="utf-8") as f:
        summary = json.load(f)
    # The scene goes to 8%; its specimen (one seed, deterministic) softens 10% off its peak q at 1.2%.
    assert summary["stop_reason"] == "callback" and summary["axial_strain_final"] < 0.08


def test_a_simulation_left_waiting_when_python_exits_is_closed_not_cut_off(tmp_path):
    script = (f"import porebox\n"
              f"sim = porebox.Simulation({SMALL!r}, out={str(tmp_path / 'left')!r})\n"
              f"sim.run_stage(); sim.run_stage(); sim.step(100)\n"
              f"assert sim.stage == 'shear'\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, PYTHONPATH=os.path.dirname(porebox.__path__[0])))
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "left" / "summary.json", encoding="utf-8") as f:
        assert json.load(f)["status"] == "interrupted"
    assert (tmp_path / "left" / "checkpoint.pbox").exists()
