"""Bad input raises poise.InputError carrying file, JSON path, expected and found, exactly as the reader
reports them (the cases and expected fields are those of tests/io/scene_reader.cpp), the CLI prints the same
message, and no input crashes the interpreter."""
import json
import os
import random
import subprocess
import sys
import tempfile

import numpy as np
import pytest

import poise
from conftest import CLI, SOURCE_DIR

NUM = "a number or a rational string \"a/b\""
CORNER_ON_LINE = '"body": {"shape": "corner"}, "ground": {"shape": "line"}'


def one_contact(fields, top=""):
    return '{"format": "poise-scene/1", ' + top + '"contacts": [{' + fields + '}]}'


# (text, JSON path, expected, found) from tests/io/scene_reader.cpp
CASES = [
    ("[1, 2]", "", "a JSON object (a poise-scene/1 document)", "an array"),
    ('{"contacts": []}', "format", '"poise-scene/1"', "missing"),
    ('{"format": "poise-scene/2", "contacts": []}', "format", '"poise-scene/1"', '"poise-scene/2"'),
    ('{"format": "poise-scene/1", "name": 3, "contacts": []}', "name", "a string", "3"),
    ('{"format": "poise-scene/1", "contacts": [{"point": [0, 0], "point": [1, 1]}]}', "contacts[0].point",
     "each key at most once in an object", 'a second "point"'),
    (one_contact('"point": [0, "abc"], "normal": [0, 1], ' + CORNER_ON_LINE), "contacts[0].point[1]", NUM, '"abc"'),
    (one_contact('"point": ["1/0", 0], "normal": [0, 1], ' + CORNER_ON_LINE), "contacts[0].point[0]", NUM, '"1/0"'),
    (one_contact('"point": [1e-999, 0], "normal": [0, 1], ' + CORNER_ON_LINE), "contacts[0].point[0]",
     "a number of at most 1000 significant digits and a decimal exponent within +-400", "1e-999"),
    (one_contact('"point": [0, 0], "normal": [0, 1], ' + CORNER_ON_LINE, '"mass": 0, '), "mass", "a number > 0", "0"),
    (one_contact('"point": [0, 0], "normal": [0, 0.0], ' + CORNER_ON_LINE), "contacts[0].normal",
     "a nonzero vector [nx, ny]", "[0, 0.0]"),
    (one_contact('"point": [0, 0], "normal": [0, 1], "body": {"shape": "circle"}, "ground": {"shape": "line"}'),
     "contacts[0].body.shape", '"corner", "line" or "arc"', '"circle"'),
]


@pytest.mark.parametrize("text,path,expected,found", CASES)
def test_reader_errors_carry_the_fields(text, path, expected, found):
    with pytest.raises(poise.InputError) as info:
        poise.scene_from_string(text, "bad.json")
    e = info.value
    assert isinstance(e, ValueError)
    assert (e.file, e.path, e.expected, e.found) == ("bad.json", path, expected, found)
    # the CLI reports the same message for the same file (exit status 2)
    with tempfile.TemporaryDirectory() as d:
        f = os.path.join(d, "bad.json")
        open(f, "w").write(text)
        p = subprocess.run([CLI, "check", f, "--cg", "0,0"], capture_output=True, text=True)
        assert p.returncode == 2
        with pytest.raises(poise.InputError) as info2:
            poise.read_scene(f)
        assert info2.value.file == f and str(info2.value) in p.stderr


def test_invalid_json_and_missing_file():
    with pytest.raises(poise.InputError) as info:
        poise.scene_from_string("{} x", "t.json")
    assert info.value.expected.startswith("valid JSON") or "JSON" in info.value.expected
    with pytest.raises(poise.InputError) as info:
        poise.read_scene("/nonexistent/scene.json")
    assert info.value.file == "/nonexistent/scene.json"


def test_builder_errors_name_the_path():
    with pytest.raises(poise.InputError) as info:
        poise.scene(terrain=poise.stairs(rise=1, run=1, steps=1), feet=[poise.point_foot(step=7)])
    assert info.value.path.startswith("feet[0]")


def test_walker_and_model_errors():
    with pytest.raises(poise.InputError) as info:
        poise.walk('{"format": "poise-walker/2"}')
    assert info.value.path == "format"
    with pytest.raises(poise.InputError) as info:
        poise.Model.from_urdf("/nonexistent/robot.urdf")
    assert info.value.file == "/nonexistent/robot.urdf"
    with pytest.raises(poise.InputError):
        poise.Model.from_dh_json('{"dh": "modified", "links": 3}')


def test_argument_errors():
    s = poise.read_scene(os.path.join(SOURCE_DIR, "examples", "stairs.json"))
    with pytest.raises(poise.InvalidArgument):
        poise.check(s, ("1", "2", "3"))
    with pytest.raises(poise.InvalidArgument):
        poise.certify(s, ("1", "0", "0", "1"))  # x_min > x_max
    with pytest.raises(ValueError):
        poise.classify(s, np.zeros((3, 3)))
    with pytest.raises(poise.InvalidArgument):
        poise.classify(s, np.array([[0.0, np.nan]]))
    with pytest.raises(poise.InvalidArgument):
        poise.certify([], (0, 0, 1, 1))
    m = poise.Model.from_file(os.path.join(SOURCE_DIR, "examples", "models", "planar_2r.json"))
    with pytest.raises(poise.InvalidArgument):
        poise.inverse_dynamics(m, [0], [0, 0], [0, 0])
    with pytest.raises(poise.InvalidArgument):
        poise.forward_dynamics(m, [0, np.inf], [0, 0], [0, 0])
    with pytest.raises(poise.InvalidArgument):
        poise.inverse_dynamics(m, [0, 0], [0, 0], [0, 0], floating_base=True)


def test_no_input_crashes_the_interpreter():
    # random mutations of the bundled scenes, in a child interpreter: it must end by itself with every
    # failure a Python exception (a crash would kill the child with a signal)
    code = r"""
import json, random, sys, glob, os
import numpy as np
import poise
random.seed(int(sys.argv[2]))
texts = [open(f).read() for f in sorted(glob.glob(os.path.join(sys.argv[1], "examples", "*.json")))]
junk = ["", "{", "null", "[]", "1e999", '"x"', "-0", "1/0", "{}", '{"a":' * 70, "\u00ff", "NaN"]
for i in range(300):
    t = random.choice(texts)
    k = random.randrange(len(t) + 1)
    t = t[:k] + random.choice(junk + [t[k:k + 5]]) + t[k + random.randrange(8):]
    try:
        s = poise.scene_from_string(t, "fuzz.json")
        poise.check(s, ("0", "1/2"))
        poise.classify(s, np.array([[0.0, 0.5], [1e300, -1e-300]]))
    except (ValueError, TypeError) as e:
        pass
for bad in [None, 3, [], {"contacts": 5}, object(), {"format": float("nan")}]:
    for f in (poise.check, poise.contacts, poise.region):
        try:
            f(bad)
        except (ValueError, TypeError):
            pass
print("ok")
"""
    p = subprocess.run([sys.executable, "-c", code, SOURCE_DIR, str(random.randrange(1 << 30))],
                       capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert p.returncode == 0, p.stderr[-2000:]
    assert p.stdout.strip() == "ok"
