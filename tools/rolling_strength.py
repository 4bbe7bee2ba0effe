#!/usr/bin/python3
"""Strength against rolling resistance (docs/sand.md), from a study of kind
critical_state whose curves shear at several grains.contact.rolling_friction
(scenes/sand/rolling_sweep.json): per curve and mu_r, over the seeds, the mean and
standard error of e0, sin phi' at the peak, sin phi'_cs by the boundary and by the
contacts, e at the critical-state window, the shares of contacts sliding and at the
rolling cap, and how many tests reached the critical state by shear.critical_state.
Prints a markdown table and, with --figure PNG, draws sin phi' against mu_r.

Usage: /usr/bin/python3 tools/rolling_strength.py STUDY_OUT [--figure PNG]
"""
import glob
import json
import math
import os
import statistics
import sys

KEYS = [("void_ratio_initial", "e0"), ("sin_phi_peak", "sin phi' peak"),
        ("sin_phi_critical", "sin phi'_cs boundary"), ("sin_phi_contacts_critical", "sin phi'_cs contacts"),
        ("void_ratio_critical", "e_cs"), ("sliding_fraction_critical", "sliding"),
        ("rolling_cap_fraction_critical", "at rolling cap")]


def mean_se(xs):
    xs = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    if not xs:
        return float("nan"), float("nan"), 0
    m = statistics.mean(xs)
    se = statistics.stdev(xs) / math.sqrt(len(xs)) if len(xs) > 1 else float("nan")
    return m, se, len(xs)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    out = argv[1]
    figure = argv[argv.index("--figure") + 1] if "--figure" in argv else None
    groups = {}
    for f in sorted(glob.glob(os.path.join(out, "variants", "*", "summary.json"))):
        d = os.path.dirname(f)
        curve = os.path.basename(d).split("v")[0]
        scene = json.load(open(os.path.join(d, "scene.json")))
        summary = json.load(open(f))
        if summary.get("status") != "completed":
            print(f"left out {d}: {summary.get('status')}", file=sys.stderr)
            continue
        mu_r = scene["grains"]["contact"].get("rolling_friction", 0.0)
        groups.setdefault((curve, mu_r), []).append(summary)
    labels = {"c0": "dense", "c1": "loose"}
    print("| curve | mu_r | runs | " + " | ".join(k[1] for k in KEYS) + " | reached |")
    print("|---|---|---|" + "---|" * len(KEYS) + "---|")
    table = {}
    for (curve, mu_r), runs in sorted(groups.items()):
        cells = []
        for key, _ in KEYS:
            m, se, n = mean_se([r.get(key) for r in runs])
            table[(curve, mu_r, key)] = (m, se)
            cells.append(f"{m:.3f} +- {se:.3f}" if n > 1 else f"{m:.3f}")
        reached = sum(1 for r in runs if r.get("critical_state_reached"))
        print(f"| {labels.get(curve, curve)} | {mu_r:g} | {len(runs)} | " + " | ".join(cells) + f" | {reached}/{len(runs)} |")
    if figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        styles = {"sin_phi_peak": ("peak", "^"), "sin_phi_critical": ("cs, boundary", "o"),
                  "sin_phi_contacts_critical": ("cs, contacts", "s")}
        for curve in sorted({c for c, _ in groups}):
            murs = sorted(m for c, m in groups if c == curve)
            for key, (name, marker) in styles.items():
                ys = [table[(curve, m, key)] for m in murs]
                ax.errorbar(murs, [y[0] for y in ys], yerr=[0 if math.isnan(y[1]) else y[1] for y in ys],
                            marker=marker, capsize=3, label=f"{labels.get(curve, curve)}, {name}",
                            linestyle="-" if curve == "c0" else "--")
        ax.axhline(math.sin(math.radians(31.1)), color="grey", lw=1)
        ax.text(0.0, math.sin(math.radians(31.1)) + 0.005, "Toyoura sand, phi'_cs 31.1 deg", color="grey", fontsize=8)
        ax.set_xlabel("rolling friction mu_r")
        ax.set_ylabel("sin phi'")
        ax.legend(fontsize=7, ncol=2)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(figure, dpi=110)


if __name__ == "__main__":
    main(sys.argv)
