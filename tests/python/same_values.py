"""Comparison of a binding result with the CLI's JSON, written independently of poise's own conversion:
every CLI string is either the same text or an exact rational equal to the binding's Fraction; every CLI
number is the same float; lists and keys match one to one."""
import fractions
import re

_RATIONAL = re.compile(r"^-?[0-9]+(/[0-9]+)?$")


def assert_same(cli, py, path="$"):
    if isinstance(cli, dict):
        assert isinstance(py, dict), f"{path}: dict expected, got {type(py).__name__}"
        assert set(cli) == set(py), f"{path}: keys differ: {set(cli) ^ set(py)}"
        for k in cli:
            assert_same(cli[k], py[k], f"{path}.{k}")
    elif isinstance(cli, list):
        assert isinstance(py, list) and len(cli) == len(py), f"{path}: list differs"
        for i, (a, b) in enumerate(zip(cli, py)):
            assert_same(a, b, f"{path}[{i}]")
    elif isinstance(cli, str):
        if isinstance(py, fractions.Fraction):
            assert _RATIONAL.match(cli), f"{path}: {cli!r} became a Fraction"
            assert py == fractions.Fraction(cli), f"{path}: {py} != {cli}"
        else:
            assert py == cli, f"{path}: {py!r} != {cli!r}"
    elif isinstance(cli, bool) or cli is None:
        assert py is cli, f"{path}: {py!r} is not {cli!r}"
    else:
        assert type(py) in (int, float) and py == cli, f"{path}: {py!r} != {cli!r}"


def count_fractions(x):
    if isinstance(x, dict):
        return sum(count_fractions(v) for v in x.values())
    if isinstance(x, list):
        return sum(count_fractions(v) for v in x)
    return isinstance(x, fractions.Fraction)
