"""Dynamics and gait bindings against the C++ results printed by the CLI (`poise dynamics --json`,
`poise walk --json`), and against identities that do not use the bound function (forward dynamics inverts
inverse dynamics; tau = I qdd + h + gamma)."""
import os

import numpy as np
import pytest

import poise
from conftest import BIPED12, SOURCE_DIR

MODELS = [os.path.join(SOURCE_DIR, "examples", "models", f) for f in ("planar_2r.json", "rr_a.json", "arm7.json")]
if os.path.exists(BIPED12):
    MODELS.append(BIPED12)


def fmt(v):
    return ",".join(repr(float(x)) for x in v)


@pytest.mark.parametrize("path", MODELS, ids=os.path.basename)
def test_inverse_and_forward_dynamics_match_cli(cli, path):
    # the biped12 CAD export breaks the inertia triangle inequality; both routes accept it explicitly
    m = poise.Model.from_file(path, allow_unphysical_inertia=True)
    rng = np.random.default_rng(7)
    q, qd, qdd = (rng.uniform(-1, 1, m.nv) for _ in range(3))
    rc, out, err = cli("dynamics", path, "--allow-unphysical-inertia", "--q", fmt(q), "--qd", fmt(qd), "--qdd", fmt(qdd), "--json")
    assert rc == 0, err
    r = poise.inverse_dynamics(m, q, qd, qdd)
    np.testing.assert_allclose(r.tau, out["tau"], rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(r.jarf, out["jarf"], rtol=1e-14, atol=1e-14)
    rc, out, err = cli("dynamics", path, "--allow-unphysical-inertia", "--q", fmt(q), "--qd", fmt(qd), "--tau", fmt(r.tau), "--json")
    assert rc == 0, err
    acc = poise.forward_dynamics(m, q, qd, r.tau)
    np.testing.assert_allclose(acc, out["qdd"], rtol=1e-14, atol=1e-14)
    # forward dynamics inverts inverse dynamics (two different recursions)
    np.testing.assert_allclose(acc, qdd, rtol=1e-8, atol=1e-8)
    # tau = I(q) qdd + (tau at qdd = 0): the GIM by composite bodies against the RNEA
    I = poise.generalized_inertia(m, q)
    bias = poise.inverse_dynamics(m, q, qd, np.zeros(m.nv)).tau
    np.testing.assert_allclose(I @ qdd + bias, r.tau, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(I, I.T, atol=1e-12)
    g, _ = poise.gravity_torque(m, q)
    np.testing.assert_allclose(g, poise.inverse_dynamics(m, q, np.zeros(m.nv), np.zeros(m.nv)).tau, atol=1e-12)


@pytest.mark.skipif(not os.path.exists(BIPED12), reason="biped12 URDF not available")
def test_biped_urdf_model():
    m = poise.Model.from_urdf(BIPED12, allow_unphysical_inertia=True)
    assert m.nv == 12 and len(m.joint_names) == 12
    f = poise.Model.from_urdf(BIPED12, floating_base=True, allow_unphysical_inertia=True)
    assert f.nv == 18 and f.num_floating == 6
    # the same moving mass either way (fixed joints merged, base included when floating)
    assert f.total_mass >= m.total_mass > 0


@pytest.mark.parametrize("spec", ["level.json", "compass.json", "simplest.json"])
def test_walk_matches_cli(cli, spec):
    path = os.path.join(SOURCE_DIR, "examples", "walkers", spec)
    rc, out, err = cli("walk", path, "--steps", "4", "--json")
    w = poise.walk(path, steps=4)
    assert w.fell == out["fell"] and w.fall_reason == out["fall_reason"]
    assert len(w.steps) == len(out["steps"])
    for a, b in zip(w.steps, out["steps"]):
        assert a["time"] == pytest.approx(b["time"], rel=1e-13, abs=1e-13)
        assert a["length"] == pytest.approx(b["length"], rel=1e-13, abs=1e-13)
        np.testing.assert_allclose(a["contact"], b["contact"], rtol=1e-13, atol=1e-13)
    assert w.contacts.shape == (len(w.steps), 2) or w.contacts.shape[1] == 2


def test_limit_cycle_matches_cli(cli):
    path = os.path.join(SOURCE_DIR, "examples", "walkers", "simplest.json")
    rc, out, err = cli("walk", path, "--steps", "2", "--limit-cycle", "--json")
    lc = poise.limit_cycle(path)
    ref = out["limit_cycle"]
    assert lc.converged == ref["converged"] and lc.stable == ref["stable"]
    assert lc.period == pytest.approx(ref["period"], rel=1e-12)
    np.testing.assert_allclose(np.abs(lc.floquet), [f["abs"] for f in ref["floquet"]], rtol=1e-9, atol=1e-12)
    assert lc.floquet.dtype == np.complex128
    # the fixed point: one more step returns to it (the residual the Newton iteration reports)
    assert lc.residual < 1e-9
