"""The verbs from Python: run, resume, study and reproduce, as the command line runs
them (the same C++ functions, options and messages)."""
import os

from . import _porebox
from .results import ReproduceResult, Result, StudyResult
from .scene import Scene

#: A run, study or reproduce refused before it starts (options that do not go together,
#: an output directory in use, a run that cannot be resumed): the command line's message.
RunError = _porebox.RunError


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


def study(file, out=None, jobs=0, force=False, progress=False, emit_jobs=False, collect=None, variant=None,
          resume=False, checkpoint_every=0):
    """Runs the study in ``file`` as ``porebox study`` does (its options by the same
    names: ``collect`` a directory, ``variant`` an id, ``resume`` to continue a study
    stopped in ``out``, ``checkpoint_every`` the steps between a variant's checkpoints,
    0 for the command line's default; out defaults to runs/study_<name>). Returns a
    StudyResult; a refused study file raises SceneError, refused options or an output
    directory in use RunError, Ctrl-C KeyboardInterrupt."""
    o = _porebox.StudyOptions()
    o.file = os.fspath(file)
    o.out_dir = os.fspath(out) if out is not None else _porebox.study_dir(o.file)
    o.jobs, o.force, o.progress, o.emit_jobs, o.resume = int(jobs), bool(force), bool(progress), bool(emit_jobs), \
        bool(resume)
    o.collect_dir = os.fspath(collect) if collect is not None else ""
    o.variant = variant or ""
    if checkpoint_every:
        o.checkpoint_every = int(checkpoint_every)
    code, said, errors = _porebox.study(o)
    where = o.collect_dir or o.out_dir
    _raise_if_interrupted(code, where)
    return StudyResult(where, code, said + errors)


def reproduce(out=None, scenes=None, jobs=0, seeds=1, quick=False, force=False, progress=False, report_only=False,
              grains=0, resume=False, checkpoint_every=0):
    """Runs Table 6 as ``porebox reproduce`` does (its options by the same names;
    ``scenes`` the directory of the nine test<N>_*.json, default scenes/paper;
    ``grains`` test 1's grain count; ``resume`` to continue a reproduce stopped in
    ``out``; ``checkpoint_every`` the steps between a test's checkpoints, 0 for the
    command line's default; out defaults to runs/reproduce, runs/reproduce_quick or
    runs/reproduce_g<grains>). Returns a ReproduceResult; a refused scene raises
    SceneError, refused options RunError, Ctrl-C KeyboardInterrupt."""
    o = _porebox.ReproduceOptions()
    o.out_dir = os.fspath(out) if out is not None else _porebox.reproduce_dir(bool(quick), int(grains))
    if scenes is not None:
        o.scenes_dir = os.fspath(scenes)
    o.jobs, o.seeds, o.quick, o.force, o.progress = int(jobs), int(seeds), bool(quick), bool(force), bool(progress)
    o.report_only, o.grains, o.resume = bool(report_only), int(grains), bool(resume)
    if checkpoint_every:
        o.checkpoint_every = int(checkpoint_every)
    code, said, errors = _porebox.reproduce(o)
    _raise_if_interrupted(code, o.out_dir)
    return ReproduceResult(o.out_dir, code, said + errors)


def _raise_if_interrupted(code, out):
    if code in _porebox.EXIT_INTERRUPTED:
        raise KeyboardInterrupt(f"porebox: interrupted; outputs so far in {out}")
