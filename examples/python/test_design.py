"""A user's pytest suite certifying a design with poise (the Python twin of examples/consumer): the stance
of examples/consumer/stance.json must be stable for every CG of the design's CG uncertainty box, nominal and
on a terrain variant. The expected answers follow from the theory (statics.md §4.6): point-like feet on
horizontal treads with moderate friction are stable for CGs strictly between the feet (0 < x_G < 0.2 here)
and tip over outside.

Run: PYTHONPATH=build/python python3 -m pytest examples/python/test_design.py
"""
import copy
import json
import os

import poise

HERE = os.path.dirname(os.path.abspath(__file__))
STANCE = os.path.join(HERE, "..", "consumer", "stance.json")


def design():
    # decimals kept as text: the file's 0.05 is 1/20 exactly, never the float 0.05
    return json.load(open(STANCE), parse_float=str)


def test_stable_over_the_cg_box_nominal_and_on_a_higher_step():
    nominal = poise.scene_from_dict(design(), "stance.json")
    assert poise.check(nominal, ("0.1", "0.8"))["stability"] == "stable"
    box = ("0.05", "0.7", "0.15", "0.9")  # x_min, y_min, x_max, y_max [m]
    assert poise.certify(nominal, box)["certified"]

    higher = copy.deepcopy(design())  # terrain variant: the toe on a step 5 cm higher
    higher["name"] = "higher step"
    higher["contacts"][1]["point"] = ["0.2", "0.15"]
    c = poise.certify([nominal, poise.scene_from_dict(higher, "higher.json")], box)
    assert c["certified"], c["explanation"]


def test_a_box_reaching_past_the_toe_is_not_certified():
    nominal = poise.scene_from_dict(design(), "stance.json")
    box = ("0.1", "0.7", "0.25", "0.9")
    c = poise.certify(nominal, box)
    assert not c["certified"]
    x, y = c["counterexample"]["cg"]  # exact Fractions inside the box
    assert poise.exact("0.1") <= x <= poise.exact("0.25") and poise.exact("0.7") <= y <= poise.exact("0.9")
    assert c["counterexample"]["stability"] != "stable"
    assert poise.check(nominal, (x, y))["stability"] == c["counterexample"]["stability"]
