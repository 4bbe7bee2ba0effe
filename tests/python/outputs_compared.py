"""What the Python tests share: where the command line and the scenes are, and a run's
files compared with another's (timings aside)."""
import json
import os
import signal
import subprocess
import threading

import porebox

SOURCE = os.environ.get("POREBOX_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("POREBOX_BINARY", os.path.join(SOURCE, "build", "porebox"))
SMALL = os.path.join(SOURCE, "scenes", "verify", "undrained_small.json")
# What differs between two runs of one scene: the clocks and the memory.
TIMINGS = {"wall_time_s", "shear_wall_time_s", "ns_per_particle_step", "peak_memory_MB"}


def small_scene(strain_end=0.003):
    return porebox.Scene.load(SMALL).set("shear.axial_strain_end", strain_end)


def cli_run(out, strain_end=0.003):
    """The small scene run by the command line into out."""
    subprocess.run([BINARY, "run", SMALL, "--set", f"shear.axial_strain_end={strain_end}", "--out", str(out),
                    "--quiet"], check=True, capture_output=True)


def files_under(d):
    return sorted(os.path.relpath(os.path.join(r, f), d) for r, _, fs in os.walk(d) for f in fs)


def assert_same_outputs(a_dir, b_dir):
    """Every file of the two runs the same, byte for byte; summary.json less its timings;
    PNGs only present (gnuplot's rendering; the data they draw is compared)."""
    names = files_under(a_dir)
    assert names == files_under(b_dir)
    for name in names:
        a, b = (a_dir / name).read_bytes(), (b_dir / name).read_bytes()
        if name == "summary.json":
            ja, jb = json.loads(a), json.loads(b)
            for k in TIMINGS:
                ja.pop(k, None), jb.pop(k, None)
            assert ja == jb
        elif not name.endswith(".png"):
            assert a == b, name


def interrupt_when(ready, go):
    """Calls go() and sends this process SIGINT from another thread once ready() holds."""
    def interrupt():
        for _ in range(600):
            if ready():
                os.kill(os.getpid(), signal.SIGINT)
                return
            threading.Event().wait(0.05)
    t = threading.Thread(target=interrupt)
    t.start()
    try:
        return go()
    finally:
        t.join()


def series_written(out, size=2000):
    """Whether out/series.csv has grown past size bytes (the shear is under way)."""
    return lambda: (out / "series.csv").exists() and (out / "series.csv").stat().st_size > size


def without_timings(x):
    """A JSON value less its wall times and memory, at any depth."""
    if isinstance(x, dict):
        return {k: without_timings(v) for k, v in x.items() if k not in TIMINGS}
    if isinstance(x, list):
        return [without_timings(v) for v in x]
    return x
