"""A scene run stage by stage or step by step from Python, the assembly read between."""
import atexit
import os
import weakref

import numpy as np

from . import _porebox
from .results import Result
from .scene import Scene
from .verbs import RunError


class SimulationError(RuntimeError):
    """A Simulation asked for what it cannot give now: arrays before its first step or
    after it finished, a step from inside a callback."""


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


def _count(n, what):
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise TypeError(f"{what}: a whole number of steps >= 1, not {n!r}")
    return int(n)


