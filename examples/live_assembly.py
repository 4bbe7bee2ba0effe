#!/usr/bin/python3
"""A specimen stepped from Python: prepared and consolidated stage by stage, its grains
read as numpy arrays, the shear watched by a callback that ends it once q has fallen 10%
below its peak, and a picture of the grains coloured by their contact-force sum into
live_assembly.png. Run from the repository after tools/bootstrap (about 30 s):

    /usr/bin/python3 examples/live_assembly.py [OUT_DIR]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle

import porebox

out = sys.argv[1] if len(sys.argv) > 1 else "runs/live_assembly"
base = os.path.join(os.path.dirname(__file__), "..", "scenes", "verify", "undrained_small.json")
scene = porebox.Scene.load(base).set("shear.axial_strain_end", 0.08)
sim = porebox.Simulation(scene, out=out, force=True)

# Preparation, a stage at a time: each run_stage() waits at the next stage's first step.
while sim.run_stage():
    m = sim.measures()
    print(f"{sim.stage} begins at run step {sim.where()['run_step']}: e = {m['void_ratio']:.4f}, "
          f"p' = {m['mean_effective_stress_Pa'] / 1e3:.1f} kPa")
    if sim.stage == "shear":
        break

peak = {"q": 0.0}


def softening(s):
    """Ends the shear once q has fallen 10% below its peak (past 1% axial strain)."""
    m = s.measures()
    peak["q"] = max(peak["q"], m["deviator_Pa"])
    if m["axial_strain"] > 0.01 and m["deviator_Pa"] < 0.9 * peak["q"]:
        print(f"softened at {100 * m['axial_strain']:.2f}%: q {m['deviator_Pa'] / 1e3:.0f} kPa "
              f"after a peak of {peak['q'] / 1e3:.0f} kPa")
        return False  # ends the stage here; the shear's outputs are written as at its end
    return True


sim.on_step(softening, every=200)
sim.step(5000)  # a look at the assembly part way
b, c = sim.bodies(), sim.contacts()
grains = b["kind"] == "grain"
force_on = np.zeros(len(b["id"]))
index = {i: k for k, i in enumerate(b["id"])}
for a_id, b_id, fn in zip(c["a"], c["b"], c["normal_force"]):
    force_on[index[a_id]] += abs(fn)
    force_on[index[b_id]] += abs(fn)
m = sim.measures()
print(f"shear step {sim.where()['stage_step']}: {grains.sum()} grains, {len(c['a'])} contacts, "
      f"{c['sliding'].mean():.1%} sliding, axial strain {100 * m['axial_strain']:.2f}%, "
      f"mean pore pressure {m['pore_pressure_Pa'] / 1e3:.1f} kPa")

fig, ax = plt.subplots(figsize=(4.5, 8))
disks = PatchCollection([Circle(p, r) for p, r in zip(b["position"][grains], b["radius"][grains])], cmap="viridis")
disks.set_array(force_on[grains])
ax.add_collection(disks)
ax.set_aspect("equal")
ax.autoscale_view()
fig.colorbar(disks, ax=ax, label="sum of |normal contact force| (N/m)")
ax.set_title(f"axial strain {100 * m['axial_strain']:.2f}%")
os.makedirs(out, exist_ok=True)
png = os.path.join(out, "live_assembly.png")
fig.savefig(png, dpi=110)

r = sim.run()  # the rest, until the callback ends the shear or it reaches 8%
print(f"live_assembly: {r.status} ({r.summary.get('stop_reason', 'axial strain end')}) at "
      f"{100 * r.summary['axial_strain_final']:.2f}%; {png}; outputs in {out}")
