"""The NumPy classifier against per-point check: the same verdict for every CG, including CGs exactly on
region bounds (binary rationals chosen on the bound lines, where only the exact fallback can decide)."""
import fractions
import os

import numpy as np
import pytest

import poise
from conftest import example_scenes

SCENES = [s for s in example_scenes() if os.path.basename(s) in {
    "stairs.json", "stairs_a.json", "flat_feet.json", "incline_3_4.json", "v_groove.json", "rod_in_v.json",
    "disc_in_bowl.json", "rocking_stone.json", "floor_ceiling.json", "two_point_feet.json", "gripper.json",
    "t15c_stairs_force.json", "t15f_steep_stairs_mu3.json", "t15l_frictionless_v.json"}]


def bound_points(path):
    """CGs exactly on the equilibrium-region bounds s(G) = s_lo, s_hi (when the load is vertical, x = x_lo,
    x_hi, which are binary rationals for these scenes only by luck: keep those that are)."""
    r = poise.equilibrium_region(path)
    pts = []
    for k in ("x_lo", "x_hi"):
        x = r.get(k)
        if isinstance(x, fractions.Fraction) and fractions.Fraction(float(x)) == x:
            pts += [(float(x), y) for y in (-1.0, 0.0, 0.5, 1.0, 2.0)]
    return pts


@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_classify_matches_check(path):
    s = poise.read_scene(path)
    rng = np.random.default_rng(20261216)
    grid = np.array([(x, y) for x in np.linspace(-1.5, 2.0, 15) for y in np.linspace(-0.5, 2.5, 13)])
    pts = np.vstack([grid, rng.uniform(-2, 3, (60, 2)), np.array(bound_points(path) or np.zeros((0, 2)))])
    got = poise.classify(s, pts)
    assert got.dtype == np.int8 and got.shape == (len(pts),)
    for (x, y), v in zip(pts, got):
        # per-point check at the same exact binary value (Fraction(float) is exact)
        want = poise.check(s, (fractions.Fraction(x), fractions.Fraction(y)))["stability"]
        assert poise.Verdict(v).text == want, (x, y)
        assert poise.classify_exact(s, (fractions.Fraction(x), fractions.Fraction(y))) == v


def test_classify_covers_every_verdict_on_the_examples():
    seen = set()
    for path in SCENES:
        g = np.array([(x, y) for x in np.linspace(-2, 2, 41) for y in np.linspace(-1, 3, 41)])
        seen |= set(poise.classify(path, g).tolist())
    assert {0, 1, 3} <= seen


def test_classify_shapes():
    s = SCENES[0]
    assert poise.classify(s, np.zeros((0, 2))).shape == (0,)
    assert poise.classify(s, [0.0, 0.5]).shape == (1,)
    # non-contiguous and integer input is converted
    a = np.arange(20, dtype=np.int64).reshape(5, 4)[:, ::2]
    assert poise.classify(s, a).shape == (5,)
