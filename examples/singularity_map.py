"""A singularity map in ten lines: σ_min of L over a horizontal slice, the analytic cylinder on top."""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import vsing

points = np.array([[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]])   # object points (m)
m = vsing.sweep(points, slice="z=0.5", extent=(-0.3, 0.3, -0.3, 0.3), resolution=201, fields=["sigma_min"])
cyl = vsing.singularity_cylinder(points)
plt.imshow(np.log10(m.grid("sigma_min")), origin="lower", extent=(-0.3, 0.3, -0.3, 0.3), cmap="viridis")
plt.colorbar(label="log10 σ_min(L)")
plt.gca().add_patch(plt.Circle(cyl.centre[:2], cyl.radius, fill=False, color="w", ls="--"))
plt.title("camera centres at z = 0.5 m, looking at the centroid")
plt.savefig(sys.argv[1] if len(sys.argv) > 1 else "singularity_map.png", dpi=120)
print(f"min sigma_min {m.summary['min_sigma_min']['value']:.3g} at {m.summary['min_sigma_min']['position']}")
