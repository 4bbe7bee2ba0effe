"""tools/compare_reports on two made-up reports whose answers follow by hand: a mean that
moves beyond twice the standard error of its difference and one that does not, the
pooled spread's ratio, and the seeds a margin within noise needs."""
import json
import math
import os
import subprocess

import pytest

SOURCE = os.environ.get("POREBOX_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL = os.path.join(SOURCE, "tools", "compare_reports")


def report(seeds, peak, peak_sd, margin, se):
    test = {"test": 1, "status": "completed",
            "mean": {"sin_phi_peak": peak, "void_ratio_initial": 0.2},
            "sd": {"sin_phi_peak": peak_sd, "void_ratio_initial": 0.001}}
    obs = {"observation": "Undrained (test 1): e nearly constant.", "verdict": "within noise",
           "margins": [{"margin": margin, "standard_error": se}]}
    return {"realisation_count": seeds, "significance_standard_errors": 2.0, "tests": [test], "observations": [obs], "observations_reproduced": 0,
            "observations_within_noise": 1, "observations_evaluated": 1, "wall_time_s": 1.0}


def compare(tmp_path, a, b):
    for name, r in (("a.json", a), ("b.json", b)):
        (tmp_path / name).write_text(json.dumps(r))
    out = subprocess.run(["/usr/bin/python3", TOOL, str(tmp_path / "a.json"), str(tmp_path / "b.json"), "small",
                          "large"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out.stdout


def line_of(text, start, section=None):
    """The one line that starts with `start`: in the list under the heading that starts
    with `section`, or anywhere."""
    blocks = text.split("\n\n")
    if section is not None:
        blocks = [blocks[i + 1] for i, b in enumerate(blocks[:-1]) if b.lstrip().startswith(section)]
    [line] = [l for b in blocks for l in b.splitlines() if l.startswith(start)]
    return line


def test_a_mean_moves_only_beyond_twice_its_standard_error(tmp_path):
    # se of the difference: sqrt(0.02^2/4 + 0.01^2/4) = 0.01118; 2 se = 0.02236.
    moved = compare(tmp_path, report(4, 0.400, 0.02, 1, 1), report(4, 0.423, 0.01, 1, 1))
    assert "test 1 +0.0230 (se 0.0112)" in line_of(moved, "- peak:", "Means that move")
    kept = compare(tmp_path, report(4, 0.400, 0.02, 1, 1), report(4, 0.422, 0.01, 1, 1))
    assert line_of(kept, "- peak:", "Means that move") == "- peak: none"


def test_the_spread_ratio_is_the_pooled_sds(tmp_path):
    out = compare(tmp_path, report(4, 0.4, 0.02, 1, 1), report(4, 0.4, 0.005, 1, 1))
    assert line_of(out, "- peak:", "Spread pooled").endswith("0.0200 -> 0.0050, 0.25x")


@pytest.mark.parametrize("margin,se,seeds", [(1.0, 1.0, 20), (0.3, 0.2, 5 * (0.4 / 0.3) ** 2), (-0.3, 0.3, 20)])
def test_seeds_to_decide_scale_the_standard_error_as_one_over_root_seeds(tmp_path, margin, se, seeds):
    out = compare(tmp_path, report(4, 0.4, 0.01, 1, 1), report(5, 0.4, 0.01, margin, se))
    row = line_of(out, "| Undrained (test 1): e nearly constant |")
    assert row.endswith(f"| {math.ceil(seeds)} |")


def test_one_realisation_is_refused(tmp_path):
    (tmp_path / "a.json").write_text(json.dumps(report(1, 0.4, 0.0, 1, 1)))
    out = subprocess.run(["/usr/bin/python3", TOOL, str(tmp_path / "a.json"), str(tmp_path / "a.json")],
                         capture_output=True, text=True)
    assert out.returncode != 0 and "one realisation" in out.stderr
