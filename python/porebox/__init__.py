"""porebox from Python: scenes, runs and their results (docs/python.md).

The scene is read, checked and run by the same C++ code as the command line
(``_porebox``); a run through Python writes the same files as ``porebox run``.
"""
import atexit
import csv
import json
import os
import weakref

import numpy as np

from . import _porebox

__version__ = _porebox.__version__
__all__ = ["Scene", "SceneError", "RunError", "SimulationError", "Result", "StudyResult", "ReproduceResult",
           "Simulation", "run", "resume", "study", "reproduce", "__version__"]

# The command line study() and reproduce() start for each of their tests.
_porebox.set_binary(os.environ.get("POREBOX_BINARY") or _porebox.built_binary)

#: A scene refused: the command line's message (file, JSON path, expected, found).
SceneError = _porebox.SceneError


class RunError(RuntimeError):
    """A run that could not start or write (an output directory in use, a file missing)."""


class SimulationError(RuntimeError):
    """A Simulation asked for what it cannot give now: arrays before its first step or
    after it finished, a step from inside a callback."""


class Scene:
    """A porebox scene: its JSON, where it came from, and the settings changed on it.

    Paths inside a scene (``specimen.file``) are relative to the working directory, as
    on the command line.
    """

    def __init__(self, data, file="<dict>", _text=None):
        if not isinstance(data, dict):
            raise TypeError(f"a scene is a dict of settings, not {type(data).__name__}")
        self._text = _text if _text is not None else json.dumps(data, default=_plain)
        self._file = str(file)
        self._overrides = []
        self._resolve()  # refuses a bad scene now, not at run time

    @classmethod
    def load(cls, path):
        """The scene in the JSON file at ``path``."""
        path = os.fspath(path)
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise SceneError(f"{path}: a readable scene file ({e.strerror})") from None
        return cls({}, file=path, _text=text)

    @classmethod
    def from_dict(cls, d):
        """A scene from a dict shaped as a scene file."""
        return cls(d)

    @property
    def file(self):
        return self._file

    @property
    def name(self):
        return self.to_dict()["name"]

    def set(self, path, value=None):
        """Sets a key by the path ``--set`` takes: ``set("shear.axial_strain_end", 0.2)``,
        or several that only hold together, checked at once:
        ``set({"shear.method": "drained", "fluid": None})`` (None removes a component).
        Returns the scene; a refused setting leaves it as it was."""
        settings = path if isinstance(path, dict) else {path: value}
        added = []
        for p, v in settings.items():
            if not isinstance(p, str) or not p:
                raise TypeError("a key path like 'consolidation.sigma3'")
            added.append(f"{p}={json.dumps(v, default=_plain)}")
        self._overrides.extend(added)
        try:
            self._resolve()
        except SceneError:
            del self._overrides[len(self._overrides) - len(added):]
            raise
        return self

    def to_dict(self):
        """Every key with its value after defaults and the settings changed (scene.json's)."""
        return json.loads(self._resolve())

    def _resolve(self):
        return _porebox.resolve(self._text, self._file, self._overrides)

    def __repr__(self):
        return f"porebox.Scene({self._file!r}, {len(self._overrides)} settings changed)"


class Result:
    """A finished run: ``status`` (completed, unstable, interrupted, failed), ``summary``
    (summary.json as a dict), ``series`` (series.csv: a numpy array per column),
    ``files`` (every path it wrote, sorted), ``out`` (its directory) and ``log`` (what it
    said)."""

    def __init__(self, out, code, log):
        self.out = out
        self.exit_code = code
        self.log = log
        self.summary = _read_json(os.path.join(out, "summary.json"))
        self.status = self.summary.get("status", "failed")
        self.series = _read_table(os.path.join(out, "series.csv"))
        self.files = _files_under(out)

    def series_frame(self):
        """The series as a pandas DataFrame (pandas installed)."""
        import pandas

        return pandas.DataFrame(self.series)

    def __repr__(self):
        return f"porebox.Result({self.status!r}, {self.out!r})"


def run(scene, out=None, force=False, progress=False):
    """Runs a scene (a Scene or a scene file's path) into ``out`` (default runs/<name>),
    as ``porebox run`` does. Returns a Result; an unstable run returns one too, with its
    outputs. Ctrl-C stops the run after its current step (a checkpoint while shearing)
    and raises KeyboardInterrupt."""
    if not isinstance(scene, Scene):
        scene = Scene.load(scene)
    out = os.fspath(out) if out is not None else os.path.join("runs", scene.name)
    code, said, errors = _porebox.run(scene._text, scene._file, scene._overrides, out, bool(force), bool(progress))
    if code == _porebox.EXIT_BAD_INPUT and not os.path.exists(os.path.join(out, "summary.json")):
        raise RunError(errors.strip() or f"porebox: the run into {out} could not start")
    if code in _porebox.EXIT_INTERRUPTED:
        raise KeyboardInterrupt(f"porebox: run interrupted; outputs so far in {out}" + (
            f"; continue with: porebox resume {out}" if os.path.exists(os.path.join(out, "checkpoint.pbox")) else ""))
    return Result(out, code, said + errors)


def resume(out, progress=False):
    """Continues the stopped run in ``out`` from its checkpoint, as ``porebox resume``
    does: its outputs then equal those of the run had it not stopped. A missing or
    damaged checkpoint raises RunError naming it; Ctrl-C as in run()."""
    out = os.fspath(out)
    code, said, errors = _porebox.resume(out, bool(progress))
    if code == _porebox.EXIT_BAD_INPUT:
        raise RunError(errors.strip() or f"porebox: {out} cannot be resumed")
    if code in _porebox.EXIT_INTERRUPTED:
        raise KeyboardInterrupt(f"porebox: run interrupted again; continue with: porebox resume {out}")
    return Result(out, code, said + errors)


class StudyResult:
    """A study's outputs (docs/studies.md): ``study`` (study.json as a dict), ``table``
    (study.csv: a numpy array per column, text columns as str arrays), ``files``, ``out``,
    ``exit_code`` and ``log``. ``ok`` is whether every variant wrote its result."""

    def __init__(self, out, code, log):
        self.out, self.exit_code, self.log = out, code, log
        self.ok = code == 0
        self.study = _read_json(os.path.join(out, "study.json"))
        self.table = _read_table(os.path.join(out, "study.csv"))
        self.files = _files_under(out)

    def __repr__(self):
        return f"porebox.StudyResult({self.out!r}, exit {self.exit_code})"


class ReproduceResult:
    """Table 6 reproduced: ``report`` (report.json as a dict), ``files``, ``out``,
    ``exit_code`` and ``log``; each test's run is a directory of ``out``."""

    def __init__(self, out, code, log):
        self.out, self.exit_code, self.log = out, code, log
        self.ok = code == 0
        self.report = _read_json(os.path.join(out, "report.json"))
        self.files = _files_under(out)

    def __repr__(self):
        return f"porebox.ReproduceResult({self.out!r}, exit {self.exit_code})"


def study(file, out=None, jobs=0, force=False, progress=False, emit_jobs=False, collect=None, variant=None,
          resume=False, checkpoint_every=0):
    """Runs the study in ``file`` as ``porebox study`` does (its options by the same
    names: ``collect`` a directory, ``variant`` an id, ``resume`` to continue a study
    stopped in ``out``, ``checkpoint_every`` the steps between a variant's checkpoints,
    0 for the command line's default; out defaults to runs/study_<name>). Returns a StudyResult; a refused study file raises SceneError,
    an output directory in use RunError, Ctrl-C KeyboardInterrupt."""
    file = os.fspath(file)
    if out is None:
        out = _porebox.study_dir(file)  # the command line's default; a refused study file raises SceneError
    args = ["study", file, "--out", os.fspath(out)] + _options(
        jobs=jobs, force=force, progress=progress, emit_jobs=emit_jobs, collect=collect, variant=variant,
        resume=resume, checkpoint_every=checkpoint_every)
    code, said, errors = _porebox.verb(args, bool(progress))
    if code == _porebox.EXIT_BAD_INPUT:
        error = SceneError if file in errors and "--out" not in errors else RunError
        raise error((errors.strip() or f"porebox study: {file} refused").removeprefix("porebox study: "))
    _raise_if_interrupted(code, out)
    return StudyResult(os.fspath(out), code, said + errors)


def reproduce(out=None, scenes=None, jobs=0, seeds=1, quick=False, force=False, progress=False, report_only=False,
              grains=0, resume=False, checkpoint_every=0):
    """Runs Table 6 as ``porebox reproduce`` does (its options by the same names;
    ``scenes`` the directory of the nine test<N>_*.json, default scenes/paper;
    ``grains`` test 1's grain count; ``resume`` to continue a reproduce stopped in
    ``out``; ``checkpoint_every`` the steps between a test's checkpoints, 0 for the
    command line's default; out defaults to runs/reproduce, runs/reproduce_quick or
    runs/reproduce_g<grains>). Returns a ReproduceResult; refused options raise
    RunError, Ctrl-C KeyboardInterrupt."""
    out = os.fspath(out) if out is not None else _porebox.reproduce_dir(bool(quick), int(grains))
    args = ["reproduce", "--out", out] + _options(jobs=jobs, seeds=seeds if seeds != 1 else 0, quick=quick,
                                                   force=force, progress=progress, report_only=report_only,
                                                   scenes=scenes, grains=grains, resume=resume,
                                                   checkpoint_every=checkpoint_every)
    code, said, errors = _porebox.verb(args, bool(progress))
    if code == _porebox.EXIT_BAD_INPUT:
        raise RunError(errors.strip() or "porebox reproduce: refused")
    _raise_if_interrupted(code, out)
    return ReproduceResult(out, code, said + errors)


def _options(progress, **given):
    """Command-line options from keyword arguments: a true flag as --name, a value as
    --name VALUE (underscores as dashes); False, None and 0 left out."""
    args = [] if progress else ["--quiet"]
    for name, value in given.items():
        flag = "--" + name.replace("_", "-")
        if value is True:
            args.append(flag)
        elif value is not None and value is not False and not (isinstance(value, int) and value == 0):
            args += [flag, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]
    return args


def _raise_if_interrupted(code, out):
    if code in _porebox.EXIT_INTERRUPTED:
        raise KeyboardInterrupt(f"porebox: interrupted; outputs so far in {out}")


_STAGES = ("generation", "consolidation", "shear")


def _stages(stage):
    """on_step's stage: None (every stage), a stage's name or a list of them."""
    if stage is None:
        return None
    names = [stage] if isinstance(stage, str) else list(stage)
    for n in names:
        if n not in _STAGES:
            raise ValueError(f"on_step: stage {n!r} is none of {', '.join(_STAGES)}")
    return frozenset(names)


class Simulation:
    """A scene run stage by stage or step by step, the assembly read between (docs/python.md).

    It is ``porebox run`` on a thread of its own that waits at the observe phase of the
    step asked for: there the bodies, contacts, pore grid and measures are that step's
    (positions at the step's start, every force of the step on them). It writes the same
    files as ``porebox run`` into ``out``, byte for byte (timings aside). Every array is
    a copy made when asked; a callback reads the same, and can end the stage.
    """

    def __init__(self, scene, out=None, force=False, progress=False):
        if not isinstance(scene, Scene):
            scene = Scene.load(scene)
        self.scene = scene
        self.out = os.fspath(out) if out is not None else os.path.join("runs", scene.name)
        self._live = _porebox.Simulation(scene._text, scene._file, scene._overrides, self.out, bool(force),
                                         bool(progress))
        _open_simulations.add(self)
        self._callbacks = []  # (every, fn)
        self._in_callback = False
        self._stop = False
        self._result = None

    # --- going on ----------------------------------------------------------------
    def step(self, n=1):
        """Runs ``n`` more steps (across stages) and waits at the last one's observe
        phase. Returns True while it waits at a step, False once the run has ended."""
        n = _count(n, "n")
        return self._advance("steps", n)

    def run_stage(self):
        """Runs the rest of this stage (generation, consolidation, shear) and waits at
        the next one's first step; False when there is none (the run has ended)."""
        return self._advance("next_stage", 0)

    def run(self):
        """Runs to the end; returns the Result (as porebox.run's)."""
        self._advance("end", 0)
        return self.result

    def close(self):
        """Ends the run where it waits as Ctrl-C would: its outputs so far, a checkpoint
        while shearing (porebox.resume(out) continues it). Returns the Result; nothing
        happens to a run that has ended."""
        if self._in_callback:
            raise SimulationError("close() from inside a callback: return False to end the stage")
        self._live.close()
        return self.result if self._live.finished else None

    def on_step(self, fn, every=100, stage=None):
        """Calls ``fn(sim)`` at every ``every``-th step of each stage (or only of
        ``stage``: "generation", "consolidation", "shear", or a list of them), at its
        observe phase, while the run waits. ``fn`` returning False (or calling
        ``sim.stop_stage()``) ends the stage there: the shear then ends as at its own
        end (summary stop_reason "callback"), a preparation stage goes on to the next.
        An exception in ``fn`` fails the run (its outputs so far are kept) and is
        raised from the step() or run() that was going. Returns ``fn``."""
        if not callable(fn):
            raise TypeError(f"on_step: a function fn(sim), not {type(fn).__name__}")
        every = _count(every, "every")
        stages = _stages(stage)
        if self._in_callback:
            raise SimulationError("on_step() from inside a callback")
        self._callbacks.append((every, fn, stages))
        self._live.set_callback([e for e, _, _ in self._callbacks], self._dispatch)
        return fn

    def stop_stage(self):
        """From inside a callback: ends the stage at this step."""
        if not self._in_callback:
            raise SimulationError("stop_stage() is for a callback; between steps, close() ends the run")
        self._stop = True

    # --- where it is ---------------------------------------------------------------
    @property
    def started(self):
        return self._live.started

    @property
    def finished(self):
        return self._live.finished

    @property
    def stage(self):
        """"generation", "consolidation" or "shear"; None when not at a step."""
        return self._live.where()["stage"] if self._live.at_step else None

    def where(self):
        """The step it waits at: stage, stage_index, stage_step, run_step, time (s of
        the stage), dt (s)."""
        return self._at()._live.where()

    def measures(self):
        """The stage's measures of this step as a dict: in shear the row series.csv
        would have (its columns, with mean_effective_stress_Pa p'), in preparation
        preparation.csv's row with mean_effective_stress_Pa and deviator_Pa."""
        return self._at()._live.measures()

    def bodies(self):
        """Every body alive, as copies: id, kind ("grain", "bead", "wall"), radius (m,
        0 for walls), mass (kg per m), position and velocity (n x 2; m, m/s),
        angular_velocity (rad/s), force (n x 2, N per m: this step's total before
        damping) and torque (N m per m)."""
        return self._at()._live.bodies()

    def contacts(self):
        """This step's touching pairs sorted by (a, b), as copies: a, b (body ids; a the
        wall for a wall contact), normal (n x 2, unit, a to b), point (n x 2, m),
        normal_force and tangential_force (N per m, on b), overlap (m), sliding."""
        return self._at()._live.contacts()

    def pore_grid(self):
        """With a pore fluid (shear): x and y of the cell centres (m), u, porosity and
        permeability per cell (ny x nx, row 0 at the bottom; Pa, -, m/s), as copies;
        None otherwise."""
        return self._at()._live.pore_grid()

    @property
    def result(self):
        """The Result once the run has ended (else SimulationError)."""
        if not self._live.finished:
            raise SimulationError("the run has not ended: step(), run_stage() or run() it on, or close() it")
        if self._result is None:
            self._result = Result(self.out, self._live.exit_code, self._live.said + self._live.errors)
        return self._result

    # --- inside --------------------------------------------------------------------
    def _advance(self, until, n):
        if self._in_callback:
            raise SimulationError("step(), run_stage() and run() cannot be called from inside a callback")
        if self._live.finished:
            raise SimulationError(f"the run has ended ({self.result.status}); its outputs are in {self.out}")
        waiting = self._live.advance(until, n)
        if not waiting:
            code = self._live.exit_code
            if code == _porebox.EXIT_BAD_INPUT and not os.path.exists(os.path.join(self.out, "summary.json")):
                raise RunError(self._live.errors.strip() or f"porebox: the run into {self.out} could not start")
            if code in _porebox.EXIT_INTERRUPTED:
                raise KeyboardInterrupt(f"porebox: run interrupted; outputs so far in {self.out}" + (
                    f"; continue with porebox.resume({self.out!r})"
                    if os.path.exists(os.path.join(self.out, "checkpoint.pbox")) else ""))
        return waiting

    def _dispatch(self, stage_step):
        self._in_callback = True
        self._stop = False
        try:
            here = self.stage
            for every, fn, stages in self._callbacks:
                if stage_step % every == 0 and (stages is None or here in stages) and fn(self) is False:
                    self._stop = True
        finally:
            self._in_callback = False
        return not self._stop

    def _at(self):
        if self._live.at_step:
            return self
        if self._live.finished:
            raise SimulationError(f"the run has ended ({self.result.status}): no step to read; "
                                  f"its outputs are in {self.out}")
        raise SimulationError("not at a step yet: step(), run_stage() or run() first")

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        state = "ended" if self.finished else f"at {self.stage} step" if self._live.at_step else "not started"
        return f"porebox.Simulation({self.scene.name!r}, {state})"


# Simulations not yet ended: closed when Python exits (a run left waiting then ends as
# close() ends it, with its summary and a checkpoint while shearing, not cut off).
_open_simulations = weakref.WeakSet()


@atexit.register
def _close_open_simulations():
    for sim in list(_open_simulations):
        sim._live.close()


def _plain(v):
    """A numpy value as JSON's: arrays as (nested) lists, scalars as numbers."""
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    raise TypeError(f"a scene value is a number, string, bool, list or dict (or numpy's), not {type(v).__name__}")


def _count(n, what):
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise TypeError(f"{what}: a whole number of steps >= 1, not {n!r}")
    return int(n)


def _files_under(d):
    return sorted(os.path.join(root, f) for root, _, names in os.walk(d) for f in names)


def _read_table(path):
    """A CSV file as a numpy array per column: float where every value parses, else str."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except OSError:
        return {}
    if not rows:
        return {}
    table = {}
    for k, name in enumerate(rows[0]):
        column = [r[k] if k < len(r) else "" for r in rows[1:]]
        try:
            table[name] = np.array([float(x) if x != "" else np.nan for x in column], dtype=float)
        except ValueError:
            table[name] = np.array(column, dtype=str)
    return table


def _read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}
