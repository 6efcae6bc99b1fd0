"""Joint torques and joint-axis reaction forces (JARF) of the 12-joint biped from its URDF, held still in a
crouch and moving along a sinusoid, by the recursive DeNOC inverse dynamics; forward dynamics recovers the
accelerations. Frame W, SI units (torques N m, JARF N).

Run: PYTHONPATH=build/python python3 examples/python/biped_torques.py [PATH.urdf]
"""
import os
import sys

import numpy as np

import poise

DEFAULT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "models",
                       "biped12", "Biped_12DOF_210923.urdf")


def main(path):
    model = poise.Model.from_urdf(path, allow_unphysical_inertia=True)  # CAD inertias break the triangle rule
    print(f"{model.name}: {model.nv} joints, moving mass {model.total_mass:.5f} kg")
    q = np.zeros(model.nv)
    hold = poise.inverse_dynamics(model, q, np.zeros(model.nv), np.zeros(model.nv))
    print(f"{'joint':24s} {'tau hold [N m]':>15s} {'JARF [N]':>10s}")
    for name, tau, f in zip(model.joint_names, hold.tau, hold.jarf):
        print(f"{name:24s} {tau:15.6f} {f:10.4f}")
    # a 1 Hz sinusoid of amplitude 0.3 rad on every joint, at t = 0.1 s
    w, t, a = 2 * np.pi, 0.1, 0.3
    q, qd, qdd = a * np.sin(w * t) * np.ones(model.nv), a * w * np.cos(w * t) * np.ones(model.nv), \
        -a * w * w * np.sin(w * t) * np.ones(model.nv)
    moving = poise.inverse_dynamics(model, q, qd, qdd)
    back = poise.forward_dynamics(model, q, qd, moving.tau)
    print(f"moving: max |tau| {np.abs(moving.tau).max():.6f} N m; forward dynamics recovers qdd to "
          f"{np.abs(back - qdd).max():.2e} rad/s^2")
    I = poise.generalized_inertia(model, q)
    print(f"GIM {I.shape}, condition number {np.linalg.cond(I):.3g}")


if __name__ == "__main__":
    p = sys.argv[1] if len(sys.argv) > 1 else DEFAULT
    if not os.path.exists(p):
        p = "/work/shared/models/biped12/Biped_12DOF_210923.urdf"
    main(p)
