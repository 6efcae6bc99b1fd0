"""Push recovery binding against `poise push --json` (the C++ result) on the bundled experiments."""
import glob
import os

import numpy as np
import pytest

import poise
from conftest import SOURCE_DIR

SPECS = sorted(glob.glob(os.path.join(SOURCE_DIR, "examples", "push", "*.json")))[:2]
pytestmark = pytest.mark.skipif(not poise.has_push, reason="built without the sim module")


@pytest.mark.parametrize("spec", SPECS, ids=os.path.basename)
def test_push_matches_cli(cli, spec):
    rc, out, err = cli("push", spec, "--json")
    assert rc in (0, 1), err
    r = poise.push(spec)
    assert r.recovered == out["recovered"] == (rc == 0)
    assert r.controller == out["controller"] and r.stance == out["stance"]
    # the CLI rounds its JSON to 1e-9
    assert r.peak_com_excursion == pytest.approx(out["peak_com_excursion_m"], abs=1e-9)
    assert r.min_vzmp_margin == pytest.approx(out["min_vzmp_margin_m"], abs=1e-9)
    assert r.impulse == pytest.approx(out["impulse_Ns"], abs=1e-9)
    if not r.recovered:
        assert r.fall_reason == out["fell"]["reason"]
        assert r.fall_time == pytest.approx(out["fell"]["time_s"], abs=1e-9)
    assert r.p_WG.shape == (len(r.t), 3) and len(r.t) > 10
    # the peak excursion is the largest horizontal CoM distance from its position at the push start
    # (independent recomputation from the logged samples)
    start = np.searchsorted(r.t, 1.0 - 1e-9)
    d = np.linalg.norm(r.p_WG[start:, :2] - r.p_WG[start, :2], axis=1)
    assert d.max() == pytest.approx(r.peak_com_excursion, abs=2e-3)


def test_push_errors():
    with pytest.raises(poise.InputError) as info:
        poise.push('{"format": "poise-push/0"}')
    assert info.value.path == "format"
    with pytest.raises(poise.InvalidArgument):
        poise.push(SPECS[0], controller="pid")
