"""Scenes from Python: a scene file or a dict, read and checked by porebox's own C++."""
import json
import os

import numpy as np

from . import _porebox

#: A scene refused: the command line's message (file, JSON path, expected, found).
SceneError = _porebox.SceneError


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


def _plain(v):
    """A numpy value as JSON's: arrays as (nested) lists, scalars as numbers."""
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    raise TypeError(f"a scene value is a number, string, bool, list or dict (or numpy's), not {type(v).__name__}")
