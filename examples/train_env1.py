"""Train on environment 1 from Python, evaluate the learned policy, and plot the value surface
(matplotlib, if installed) with the learned paths over it.

    PYTHONPATH=build/python /usr/bin/python3 examples/train_env1.py [OUT.png]
"""
import sys

import numpy as np

import rbfnav

run = rbfnav.train("env1", preset="mapping", epochs=50, seed=1)
print(run, f"in {run.seconds:.2f} s; learning steps per epoch, last 5:", run.metrics["learning_steps"][-5:])

summary = rbfnav.evaluate(run.model, starts=100, seed=1000)
print(f"greedy evaluation: success {summary['success_rate']:.2f}, path ratio {summary['mean_path_ratio']:.3f}")

# V on a grid, through the truncated SIMD path: one call for every point.
x_lo, y_lo, x_hi, y_hi = run.model.map.bounds
xs, ys = np.meshgrid(np.linspace(x_lo, x_hi, 201), np.linspace(y_lo, y_hi, 201))
v = run.model.value(np.column_stack([xs.ravel(), ys.ravel()])).reshape(xs.shape)
v[run.model.map.blocked(np.column_stack([xs.ravel(), ys.ravel()])).reshape(xs.shape)] = np.nan
print(f"V over the free space: {np.nanmin(v):.2f} .. {np.nanmax(v):.2f}")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed (apt-get install python3-matplotlib): no figure")
    sys.exit(0)
fig, ax = plt.subplots(figsize=(6, 6))
im = ax.imshow(v, origin="lower", extent=(x_lo, x_hi, y_lo, y_hi), cmap="viridis")
for r in summary["rollouts"][:10]:
    ax.plot(r["path"][:, 0], r["path"][:, 1], color="white", linewidth=0.8)
ax.plot(*run.model.map.target, "r*", markersize=12)
fig.colorbar(im, ax=ax, label="V(x)")
ax.set_title("env1: learned V and 10 greedy rollouts")
out = sys.argv[1] if len(sys.argv) > 1 else "env1_value.png"
fig.savefig(out, dpi=120)
print("wrote", out)
