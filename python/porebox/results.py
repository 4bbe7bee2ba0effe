"""What a run, a study and a reproduce wrote, read back: summaries and reports as dicts,
tables as a numpy array per column."""
import csv
import json
import os

import numpy as np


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
