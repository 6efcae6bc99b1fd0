"""Exactness across the boundary: Fractions out, int/Fraction/Decimal/decimal strings in exactly, floats
refused with a message that names the trap (0.1 as a float is not 1/10)."""
import decimal
import fractions
import os

import pytest

import poise
from conftest import SOURCE_DIR

F = fractions.Fraction
STAIRS = os.path.join(SOURCE_DIR, "examples", "stairs.json")


def test_exact_inputs():
    assert poise.exact("0.1") == F(1, 10)
    assert poise.exact("-2/7") == F(-2, 7)
    assert poise.exact("2.5E+2") == 250
    assert poise.exact(decimal.Decimal("0.1")) == F(1, 10)
    assert poise.exact(F(1, 3)) == F(1, 3)
    assert poise.exact(10 ** 40 + 1) == 10 ** 40 + 1
    # a float's binary value, when asked for explicitly, is kept exactly
    assert poise.exact(F(0.1)) == F(3602879701896397, 36028797018963968) != F(1, 10)


def test_float_is_refused_naming_the_trap():
    with pytest.raises(poise.InexactInputError) as info:
        poise.check(STAIRS, (0.1, "0.8"))
    msg = str(info.value)
    assert "cg[0]" in msg and "0.1000000000000000055511151231257827" in msg and "'0.1'" in msg
    assert isinstance(info.value, TypeError)
    with pytest.raises(poise.InexactInputError) as info:
        poise.scene(contacts=[{"point": [0, 0], "normal": [0, 1], "friction": 0.4,
                               "body": {"shape": "corner"}, "ground": {"shape": "line"}}])
    assert "contacts[0].friction" in str(info.value)
    for bad in (float("nan"), decimal.Decimal("NaN"), "0.5.1", "1/0", True, None):
        with pytest.raises((poise.InexactInputError, poise.InvalidArgument)):
            poise.exact(bad)


@pytest.mark.parametrize("x,y", [(F(1, 3), F(2, 3)), (F(-10 ** 30 - 1, 7), F(5, 10 ** 25)),
                                 ("0.1", decimal.Decimal("0.8")), (0, 1)])
def test_fraction_round_trip_through_check(x, y):
    r = poise.check(STAIRS, (x, y))
    assert r["cg"] == [poise.exact(x), poise.exact(y)]
    assert all(type(v) is F for v in r["cg"])
    assert r["cg_decimal"] == [float(poise.exact(x)), float(poise.exact(y))]


def test_exact_results_are_fractions_floats_are_named_decimal():
    r = poise.check(STAIRS, ("1/2", "4/5"))
    assert type(r["margins"]["strip_margin_squared"]) is F
    assert type(r["margins"]["strip_margin_decimal"]) is float
    for c in r["contacts"]:
        assert all(type(v) is F for v in c["force"])
        assert all(type(v) is float for v in c["force_decimal"])
    # witness forces balance the weight and the applied push exactly (statics.md: sum f_i + F + W = 0);
    # stairs.json: weight m g = 9.81 N down, push 981/500 N along +x
    fx = sum(c["force"][0] for c in r["contacts"])
    fy = sum(c["force"][1] for c in r["contacts"])
    assert (fx, fy) == (-F(981, 500), F(981, 100))


def test_decimal_text_is_the_decimal():
    # the same friction given as the decimal string, the Fraction and the Decimal: one scene
    base = {"point": [0, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}}
    got = [poise.contacts(poise.scene(contacts=[dict(base, friction=mu)]))[0]["friction"]
           for mu in ("0.1", F(1, 10), decimal.Decimal("0.1"), "1/10")]
    assert got == [F(1, 10)] * 4


def test_every_public_function_is_documented():
    for name in poise.__all__:
        obj = getattr(poise, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 40, name
    # help(poise.check) names the frame, the units and the float trap
    assert "[m, W]" in poise.check.__doc__ and "Floats are refused" in poise.check.__doc__
