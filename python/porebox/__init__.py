"""porebox from Python: scenes, runs and their results (docs/python.md).

The scene is read, checked and run by the same C++ code as the command line
(``_porebox``); a run through Python writes the same files as ``porebox run``.
Modules by concern: ``scene`` (Scene), ``verbs`` (run, resume, study, reproduce),
``simulation`` (Simulation), ``results`` (what the runs wrote, read back).
"""
import os

from . import _porebox
from .results import ReproduceResult, Result, StudyResult
from .scene import Scene, SceneError
from .simulation import Simulation, SimulationError
from .verbs import RunError, reproduce, resume, run, study

__version__ = _porebox.__version__
__all__ = ["Scene", "SceneError", "RunError", "SimulationError", "Result", "StudyResult", "ReproduceResult",
           "Simulation", "run", "resume", "study", "reproduce", "__version__"]

# The command line study() and reproduce() start for each of their tests.
_porebox.set_binary(os.environ.get("POREBOX_BINARY") or _porebox.built_binary)
