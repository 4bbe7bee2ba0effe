#!/usr/bin/python3
"""Three confining pressures on one scene: q and sin phi' against axial strain, into
sigma3_sweep.png. Run from the repository after tools/bootstrap (about 15 s):

    /usr/bin/python3 examples/sigma3_sweep.py [OUT_DIR]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt

import porebox

out = sys.argv[1] if len(sys.argv) > 1 else "runs/sigma3_sweep"
base = os.path.join(os.path.dirname(__file__), "..", "scenes", "verify", "undrained_small.json")

fig, (ax_q, ax_phi) = plt.subplots(1, 2, figsize=(11, 4.5))
for sigma3 in (50e3, 100e3, 200e3):
    scene = porebox.Scene.load(base).set({"shear.method": "drained", "fluid": None})
    scene.set("consolidation.sigma3", sigma3).set("shear.axial_strain_end", 0.05)
    r = porebox.run(scene, out=os.path.join(out, f"sigma3_{sigma3 / 1e3:.0f}kPa"), force=True)
    s = r.series
    label = f"sigma3' = {sigma3 / 1e3:.0f} kPa ({r.status}, peak sin phi' {r.summary['sin_phi_peak']:.3f})"
    ax_q.plot(100 * s["axial_strain"], s["deviator_Pa"] / 1e3, label=label)
    ax_phi.plot(100 * s["axial_strain"], s["sin_phi"], label=label)
ax_q.set(xlabel="axial strain (%)", ylabel="q (kPa)", title="deviator")
ax_phi.set(xlabel="axial strain (%)", ylabel="sin phi'", title="mobilised friction")
for ax in (ax_q, ax_phi):
    ax.grid(alpha=0.3)
ax_q.legend(fontsize=8)
fig.tight_layout()
png = os.path.join(out, "sigma3_sweep.png")
fig.savefig(png, dpi=120)
print(f"sigma3_sweep: {png}")
