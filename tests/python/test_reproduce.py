"""porebox.reproduce against `porebox reproduce` on nine reduced tests (a few seconds
each way): the same files and contents (wall times aside); killed part way and resumed,
or emitted as jobs, run by GNU parallel and collected, it ends with the direct run's
report and series; refusals as Python exceptions with the command line's message."""
import json
import os
import shutil
import signal
import subprocess
import time

import pytest

import porebox
from outputs_compared import BINARY, SMALL, files_under, without_timings

TESTS = range(1, 10)


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    """The nine reduced scenes (test<N>_tiny.json), all on one specimen file as the paper's
    tests 6-9 share test 1's (prepared once), and their direct run from Python."""
    d = tmp_path_factory.mktemp("table")
    with open(SMALL, encoding="utf-8") as f:
        base = json.load(f)
    (d / "scenes").mkdir()
    for n in TESTS:
        s = json.loads(json.dumps(base))
        s["name"] = f"tiny{n}"
        s["shear"]["axial_strain_end"] = 0.001 + 0.0002 * n
        s["specimen"] = {"file": "tiny.specimen"}
        (d / "scenes" / f"test{n}_tiny.json").write_text(json.dumps(s))
    direct = porebox.reproduce(out=d / "direct", scenes=d / "scenes", jobs=2)
    assert direct.ok
    return d / "scenes", direct


def assert_same_as(out, direct):
    with open(out / "report.json", encoding="utf-8") as f:
        assert without_timings(json.load(f)) == without_timings(direct.report)
    for n in TESTS:
        name = f"tiny{n}/series.csv"
        assert (out / name).read_bytes() == open(os.path.join(direct.out, name), "rb").read(), name


def test_reproduce_writes_what_the_command_line_writes(tmp_path, table):
    scenes, direct = table
    subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--out", str(tmp_path / "cli"), "--jobs", "2",
                    "--quiet"], check=True, capture_output=True)
    assert files_under(direct.out) == files_under(tmp_path / "cli")
    assert_same_as(tmp_path / "cli", direct)


def test_a_reproduce_killed_part_way_resumes_to_the_uninterrupted_outputs(tmp_path, table):
    scenes, direct = table
    stopped = tmp_path / "stopped"
    run = subprocess.Popen([BINARY, "reproduce", "--scenes", str(scenes), "--out", str(stopped), "--jobs", "1",
                            "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    done = lambda: sum((stopped / f"tiny{n}" / "summary.json").exists() for n in TESTS)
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
    assert_same_as(stopped, direct)


def test_reproduce_emitted_as_jobs_and_collected_is_the_direct_run(tmp_path, table):
    """--emit-jobs, the commands run by GNU parallel two at a time (tests sharing a
    specimen start together and prepare it side by side), then --collect."""
    scenes, direct = table
    out = tmp_path / "jobs"
    subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--out", str(out), "--emit-jobs"], check=True,
                   capture_output=True)
    assert len((out / "jobs.txt").read_text().splitlines()) == 9
    with open(out / "jobs.txt", encoding="utf-8") as f:
        subprocess.run(["parallel", "--jobs", "2"], stdin=f, check=True, capture_output=True)
    collected = subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--collect", str(out), "--quiet"],
                               capture_output=True, text=True)
    assert collected.returncode == 0, collected.stderr
    assert_same_as(out, direct)
    # One test lost: --collect names it and fails; --resume --emit-jobs gives its command alone.
    shutil.rmtree(out / "tiny4")
    lost = subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--collect", str(out), "--quiet"],
                          capture_output=True, text=True)
    assert lost.returncode == 1 and "tiny4" in lost.stderr
    subprocess.run([BINARY, "reproduce", "--scenes", str(scenes), "--out", str(out), "--resume", "--emit-jobs"],
                   check=True, capture_output=True)
    [line] = (out / "jobs.txt").read_text().splitlines()
    assert "tiny4" in line


def test_refused_options_raise_run_error_from_the_options_check(tmp_path):
    # The options are checked in C++ (check_reproduce_options), the same check the
    # command line's options meet after it has parsed them.
    with pytest.raises(porebox.RunError, match=r"seeds in \[1, 100\], not 500"):
        porebox.reproduce(out=tmp_path / "r", seeds=500)
    with pytest.raises(porebox.RunError, match="--quick and --grains"):
        porebox.reproduce(out=tmp_path / "r", quick=True, grains=4912)
    with pytest.raises(porebox.RunError, match="jobs 0 .the default. or in"):
        porebox.reproduce(out=tmp_path / "r", jobs=-1)
    assert not (tmp_path / "r").exists()  # refused before anything is written
    cli = subprocess.run([BINARY, "reproduce", "--quick", "--grains", "4912", "--out", str(tmp_path / "c")],
                         capture_output=True, text=True)
    assert cli.returncode == 2 and "porebox reproduce: --quick and --grains" in cli.stderr
