#!/usr/bin/python3
"""One study point from Python: disks with rolling friction sheared in the
study's cell (gouge's Python module), and two measures the C++ programs do
not make: the particles' rotation field and the non-affine velocity field,
averaged over snapshots of the steady state and drawn with matplotlib.

  rotation:    w_i / gamma_dot relative to the mean rotation of simple shear,
               -1/2 (the vorticity of v_x = gamma_dot y is -gamma_dot);
  non-affine:  v_i - <v_x>(y_i) e_x, the velocity left once the measured mean
               profile (classes of one d in y) is removed, in gamma_dot d.

Usage (PYTHONPATH at gouge's build/python, or gouge installed):
  rotation_field.py [--particles 500] [--mu-r 0.1] [--strain 1.0] [--out rotation_field.png]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

import gouge  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--particles", type=int, default=500)
ap.add_argument("--mu-r", type=float, default=0.1)
ap.add_argument("--strain", type=float, default=1.0)
ap.add_argument("--seed", type=int, default=1)
ap.add_argument("--out", default="rotation_field.png")
a = ap.parse_args()

s = gouge.ShearCellSettings()
s.particles, s.strain, s.seed = a.particles, a.strain, a.seed
cell = gouge.ShearCell(s, shape="disk", mu_r=a.mu_r)
print(f"compacting {s.particles} disks ...", flush=True)
cell.compact()
cell.start_shear()
print(f"shearing to {s.strain} (dt {cell.dt:.4g}, shear rate {cell.shear_rate:.4g}) ...", flush=True)
cell.shear_to(0.5 * s.strain, lambda c: (print(f"  strain {c.strain:.3f}", flush=True), True)[1],
              every=max(1, int(0.05 / (cell.shear_rate * cell.dt))))

rate, snapshots, q_over_p = cell.shear_rate, [], []


def snapshot(c):
    """The rotation and non-affine velocity of every particle at this step."""
    x, v = c.positions, c.velocities
    classes = np.clip((x[:, 1] / 1.0).astype(int), 0, None)
    mean_vx = np.bincount(classes, weights=v[:, 0]) / np.maximum(np.bincount(classes), 1)
    snapshots.append((x.copy(), v[:, 2] / rate + 0.5, (v[:, 0] - mean_vx[classes]) / rate, v[:, 1] / rate))
    q_over_p.append(c.measure()["q_over_p"])
    return True


cell.shear_to(s.strain, snapshot, every=max(1, int(0.01 / (rate * cell.dt))))
rot = np.concatenate([r for _, r, _, _ in snapshots])
nax = np.concatenate([u for _, _, u, _ in snapshots])
nay = np.concatenate([w for _, _, _, w in snapshots])
qp = gouge.block_average(q_over_p)
print(f"{len(snapshots)} snapshots over strain [{0.5 * s.strain}, {s.strain}]: q/p {qp['mean']:.3f} +- {qp['sem']:.3f}")
print(f"rotation (w/gamma_dot + 1/2): mean {rot.mean():+.3f}, standard deviation {rot.std():.3f}")
print(f"non-affine velocity / (gamma_dot d): rms {np.sqrt(np.mean(nax**2 + nay**2)):.3f}")

x, r, ux, uy = snapshots[-1]
d = cell.diameters
fig, (left, right) = plt.subplots(1, 2, figsize=(12, 6))
lim = np.percentile(np.abs(r), 95)
patches = PatchCollection([Circle(p, 0.5 * di) for p, di in zip(x, d)], cmap="coolwarm")
patches.set_array(r)
patches.set_clim(-lim, lim)
left.add_collection(patches)
fig.colorbar(patches, ax=left, shrink=0.8, label="ω / γ̇ + 1/2 (rotation against simple shear's)")
right.add_collection(PatchCollection([Circle(p, 0.5 * di) for p, di in zip(x, d)], facecolor="0.9", edgecolor="0.6",
                                     linewidth=0.3))
right.quiver(x[:, 0], x[:, 1], ux, uy, np.hypot(ux, uy), cmap="viridis", scale=40 * np.sqrt(np.mean(ux**2 + uy**2)))
for ax, title in ((left, "particle rotations"), (right, "non-affine velocities (last snapshot)")):
    ax.set_xlim(0, cell.width)
    ax.set_ylim(0, cell.thickness)
    ax.set_aspect("equal")
    ax.set_title(f"{title}, γ = {cell.strain:.2f}")
fig.tight_layout()
fig.savefig(a.out, dpi=110)
print(f"wrote {a.out}")
