"""Every statics binding against the CLI's JSON on the bundled examples: the same fields and the same exact
values (the CLI is the oracle; the comparison in same_values.py does not use poise's own conversion)."""
import fractions
import os

import pytest

import poise
from conftest import SOURCE_DIR, example_scenes
from same_values import assert_same, count_fractions

SCENES = example_scenes()
# CGs asked of every scene besides its own `cg`: inside, on and off the usual supports [m, W]
CGS = [("0", "1/2"), ("1/3", "1"), ("-1/4", "2"), ("1/2", "4/5")]


def test_examples_found():
    assert len(SCENES) >= 30


@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_check_matches_cli(cli, path):
    s = poise.read_scene(path)
    for cg in CGS:
        rc, out, err = cli("check", path, "--json", "--cg", ",".join(cg))
        if rc == 2:  # bad input for this CG: the binding raises, naming the same problem
            with pytest.raises((poise.InputError, poise.InvalidArgument)):
                poise.check(s, cg)
            continue
        assert rc == 0, err
        py = poise.check(s, cg)
        assert_same(out, py)
        assert py["cg"] == [fractions.Fraction(cg[0]), fractions.Fraction(cg[1])]
        assert count_fractions(py) >= 2
    if s._core.has_cg():
        rc, out, _ = cli("check", path, "--json")
        if rc == 0:
            assert_same(out, poise.check(path))


@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_region_matches_cli(cli, path):
    rc, out, err = cli("region", path, "--json")
    assert rc == 0, err
    r = poise.region(path)
    assert_same(out, r)
    assert_same(out["equilibrium_region"], poise.equilibrium_region(path))
    assert_same(out["stability_region"], poise.stability_region(path))


@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_contacts_match_cli(cli, path):
    import json
    import subprocess
    from conftest import CLI
    text = subprocess.run([CLI, "contacts", path], capture_output=True, text=True, check=True).stdout
    assert_same(json.loads(text)["contacts"], poise.contacts(path))


@pytest.mark.parametrize("scenes,box", [
    (["stairs.json"], ("0", "0.7", "0.1", "0.9")),        # inside the strip: certified
    (["stairs.json"], ("-1", "0.7", "0.1", "0.9")),       # leaves the strip: counterexample
    (["stairs_a.json", "stairs_b.json"], ("0.4", "0.5", "0.5", "0.6")),
    (["incline_a.json", "incline_b.json"], ("-0.1", "0.2", "0.1", "0.3")),
    (["two_point_feet.json"], ("-1/3", "1", "1/3", "1")),  # a degenerate box (a segment)
])
def test_certify_matches_cli(cli, scenes, box):
    paths = [os.path.join(SOURCE_DIR, "examples", f) for f in scenes]
    rc, out, err = cli("certify", *paths, "--cg-box", ",".join(box), "--json")
    assert rc in (0, 1), err
    c = poise.certify(paths, box)
    assert_same(out, c)
    assert c["certified"] == (rc == 0)
    if not c["certified"] and "counterexample" in c:
        ce = c["counterexample"]["cg"]
        assert all(isinstance(v, fractions.Fraction) for v in ce)
        x_min, y_min, x_max, y_max = (fractions.Fraction(b) for b in box)
        assert x_min <= ce[0] <= x_max and y_min <= ce[1] <= y_max
        # the counterexample's verdict, asked again by check, is the one certify reports
        fail = paths[[os.path.basename(p) for p in paths].index(os.path.basename(c["failing_file"]))]
        assert poise.check(fail, ce)["stability"] == c["counterexample"]["stability"] != "stable"


def test_builders_as_python_calls_match_the_file():
    # the README's builder example (thesis stairs, case (b)) written as calls; the file examples/stairs_b.json
    # and the low-level contacts c1 (0, 0), c2 (1, 1), normals (0, 1) are the README's worked answer
    s = poise.scene(terrain=poise.stairs(rise=1, run=1, steps=1, origin=["-0.5", 0]),
                    feet=[poise.point_foot(id="c1", step=0, at="0.5", friction="0.4"),
                          poise.point_foot(id="c2", step=1, at="0.5", friction="0.41")])
    c = poise.contacts(s)
    assert [x["id"] for x in c] == ["c1", "c2"]
    assert c[0]["point"] == [0, 0] and c[1]["point"] == [1, 1]
    assert c[0]["normal"] == [0, 1] and c[1]["friction"] == fractions.Fraction(41, 100)
    low = poise.scene(contacts=[{"id": "c1", "point": [0, 0], "normal": [0, 1], "friction": "0.4",
                                 "body": {"shape": "corner"}, "ground": {"shape": "line"}},
                                {"id": "c2", "point": [1, 1], "normal": [0, 1], "friction": "0.41",
                                 "body": {"shape": "corner"}, "ground": {"shape": "line"}}])
    for cg in CGS:
        a, b = poise.check(s, cg), poise.check(low, cg)
        assert a["stability"] == b["stability"] and a["margins"] == b["margins"]


def test_flat_foot_and_incline_builders():
    s = poise.scene(terrain=poise.incline(rise=3, run=4),
                    feet=[poise.flat_foot(id="f", x=0, length=2, friction=1)])
    ids = [c["id"] for c in poise.contacts(s)]
    assert ids == ["f.heel", "f.toe"]
    # a flat sole of length 2 on the 3:4 slope: ends at centre -+ (4/5, 3/5) (|(4, 3)| = 5, exact)
    pts = [c["point"] for c in poise.contacts(s)]
    assert pts == [[fractions.Fraction(-4, 5), fractions.Fraction(-3, 5)],
                   [fractions.Fraction(4, 5), fractions.Fraction(3, 5)]]


def test_scene_from_dict_and_string_equal_the_file():
    import json
    path = os.path.join(SOURCE_DIR, "examples", "stairs.json")
    text = open(path).read()
    d = json.loads(text, parse_float=str)  # keep the decimals as written (exact)
    for s in (poise.scene_from_string(text), poise.scene_from_dict(d)):
        assert poise.contacts(s) == poise.contacts(path)
        assert poise.check(s, ("1/2", "4/5"))["margins"] == poise.check(path, ("1/2", "4/5"))["margins"]
