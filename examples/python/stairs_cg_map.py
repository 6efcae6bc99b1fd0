"""CG map of the stairs scene (examples/stairs.json) from the NumPy classifier, drawn with matplotlib.

Every pixel is one CG classified exactly (at the float's binary value) against the stability region
computed once; the contacts come from poise.contacts. Frame W, metres.

Run: PYTHONPATH=build/python python3 examples/python/stairs_cg_map.py [OUT.png]
"""
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import poise  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main(out):
    scene = poise.read_scene(os.path.join(HERE, "..", "stairs.json"))
    xs, ys = np.linspace(-1.0, 2.0, 601), np.linspace(-0.5, 2.5, 601)
    X, Y = np.meshgrid(xs, ys)
    t = time.perf_counter()
    v = poise.classify(scene, np.column_stack([X.ravel(), Y.ravel()])).reshape(X.shape)
    dt = time.perf_counter() - t
    colours = ["#dddddd", "#e8a0a0", "#f0d060", "#80c080"]  # none, unstable, critical, stable
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.pcolormesh(X, Y, v, cmap=mcolors.ListedColormap(colours), vmin=-0.5, vmax=3.5, shading="auto")
    for c in poise.contacts(scene):
        x, y = (float(p) for p in c["point"])
        ax.plot(x, y, "k^", ms=9)
        ax.annotate(c["id"], (x, y), textcoords="offset points", xytext=(6, -12))
    ax.plot([-1, 0.5, 0.5, 2], [0, 0, 1, 1], "k-", lw=1)  # the treads of the two feet
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in colours]
    ax.legend(handles, [poise.Verdict(i).text for i in range(4)], loc="upper left")
    ax.set(xlabel="x_G [m]", ylabel="y_G [m]", aspect="equal",
           title=f"{scene.name}\n{v.size} CGs classified in {dt:.2f} s")
    fig.savefig(out, dpi=100, bbox_inches="tight")
    print(f"{out}: {v.size} CGs in {dt:.3f} s, stable {int((v == poise.Verdict.STABLE).sum())}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "stairs_cg_map.png")
