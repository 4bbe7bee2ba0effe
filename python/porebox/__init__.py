"""porebox from Python: scenes, runs and their results (docs/python.md).

The scene is read, checked and run by the same C++ code as the command line
(``_porebox``); a run through Python writes the same files as ``porebox run``.
"""
import csv
import json
import os

import numpy as np

from . import _porebox

__version__ = _porebox.__version__
__all__ = ["Scene", "SceneError", "RunError", "Result", "run", "resume", "__version__"]

#: A scene refused: the command line's message (file, JSON path, expected, found).
SceneError = _porebox.SceneError


class RunError(RuntimeError):
    """A run that could not start or write (an output directory in use, a file missing)."""


class Scene:
    """A porebox scene: its JSON, where it came from, and the settings changed on it.

    Paths inside a scene (``specimen.file``) are relative to the working directory, as
    on the command line.
    """

    def __init__(self, data, file="<dict>", _text=None):
        if not isinstance(data, dict):
            raise TypeError(f"a scene is a dict of settings, not {type(data).__name__}")
        self._text = _text if _text is not None else json.dumps(data)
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
            added.append(f"{p}={json.dumps(v)}")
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
        self.series = _read_series(os.path.join(out, "series.csv"))
        self.files = sorted(
            os.path.join(root, f) for root, _, names in os.walk(out) for f in names
        )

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
    if code == 2 and not os.path.exists(os.path.join(out, "summary.json")):
        raise RunError(errors.strip() or f"porebox: the run into {out} could not start")
    if code in (130, 143):
        raise KeyboardInterrupt(f"porebox: run interrupted; outputs so far in {out}" + (
            f"; continue with: porebox resume {out}" if os.path.exists(os.path.join(out, "checkpoint.pbox")) else ""))
    return Result(out, code, said + errors)


def resume(out, progress=False):
    """Continues the stopped run in ``out`` from its checkpoint, as ``porebox resume``
    does: its outputs then equal those of the run had it not stopped. A missing or
    damaged checkpoint raises RunError naming it; Ctrl-C as in run()."""
    out = os.fspath(out)
    code, said, errors = _porebox.resume(out, bool(progress))
    if code == 2:
        raise RunError(errors.strip() or f"porebox: {out} cannot be resumed")
    if code in (130, 143):
        raise KeyboardInterrupt(f"porebox: run interrupted again; continue with: porebox resume {out}")
    return Result(out, code, said + errors)


def _read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def _read_series(path):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except OSError:
        return {}
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    data = np.array([[float(x) for x in r] for r in body], dtype=float).reshape(len(body), len(header))
    return {name: data[:, k].copy() for k, name in enumerate(header)}
