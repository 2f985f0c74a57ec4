"""dqanim.factor and dqanim.design: the dicts of `dqanim factor --format json` and `dqanim design
--format json`, and their errors."""

import fractions
import json

import numpy as np
import pytest

import dqanim

EXAMPLE_6_24 = "tests/polynomial/data/example_6_24.json"


def coefficients_of(path):
    return json.loads("\n".join(line for line in open(path) if not line.lstrip().startswith("//")))[
        "coefficients"]


def test_factor_is_the_command_line_json(cli_json, source_dir):
    coefficients = np.array(coefficients_of(source_dir / EXAMPLE_6_24), dtype=float)
    got = dqanim.factor(coefficients)
    assert got == cli_json("factor", EXAMPLE_6_24, "--format", "json")
    assert got["degree"] == 2 and len(got["factorizations"]) == 2
    # Each factorization multiplies back to the monic polynomial: (t − H1)(t − H2) at t = 2.
    monic = [dqanim.DualQuaternion(c) for c in got["monic"]]
    at_two = monic[0] + 2.0 * monic[1] + 4.0 * monic[2]
    for f in got["factorizations"]:
        h1, h2 = (dqanim.DualQuaternion(h) for h in f["factors"])
        two = dqanim.DualQuaternion([2, 0, 0, 0, 0, 0, 0, 0])
        product = (two - h1) * (two - h2)
        np.testing.assert_allclose(np.asarray(product), np.asarray(at_two), atol=1e-12)


def test_factor_options_and_exact_fractions_as_the_command_line(cli_json, source_dir):
    coefficients = coefficients_of(source_dir / EXAMPLE_6_24)
    assert dqanim.factor(coefficients, order=[1, 0]) == cli_json(
        "factor", EXAMPLE_6_24, "--order", "1,0")
    assert dqanim.factor(coefficients, limit=1) == cli_json("factor", EXAMPLE_6_24, "--limit", "1")
    exact = dqanim.factor([[fractions.Fraction(c) for c in row] for row in coefficients],
                          exact=True)
    assert exact == cli_json("factor", EXAMPLE_6_24, "--exact")
    assert exact["exact"]["split"] is True
    # a path and a document give the same
    assert dqanim.factor(source_dir / EXAMPLE_6_24) == dqanim.factor({"coefficients": coefficients})


def test_factor_errors_name_the_location_and_the_kind():
    with pytest.raises(dqanim.Error, match=r"factor\(\): /coefficients/1/3: expected a number"):
        dqanim.factor([[1, 0, 0, 0, 0, 0, 0, 0], [1, 0, 0, True, 0, 0, 0, 0]])
    with pytest.raises(dqanim.Error, match="not a motion polynomial"):
        dqanim.factor([[0, 0, 0, 0, 1, 0, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0]])  # t + ε: off Study
    with pytest.raises(dqanim.Error, match="not finite"):
        dqanim.factor([[float("nan")] * 8, [1, 0, 0, 0, 0, 0, 0, 0]])
    with pytest.raises(dqanim.Error, match="limit: expected a positive number"):
        dqanim.factor(coefficients_of_translation(), limit=0)


def coefficients_of_translation():
    return [[0, 0, 0, 0, 0, 1, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0]]


def test_a_non_generic_polynomial_raises_not_generic_error(cli, tmp_path):
    # t + ε/2·i: a pure translation, linear, with no rotation factor (`dqanim factor` exits 3).
    coefficients = [[0, 0, 0, 0, 0, 0.5, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0]]
    with pytest.raises(dqanim.NotGenericError) as raised:
        dqanim.factor(coefficients)
    assert isinstance(raised.value, dqanim.Error)
    (tmp_path / "p.json").write_text(json.dumps({"coefficients": coefficients}))
    result = cli("factor", tmp_path / "p.json", check=False)
    assert result.returncode == 3
    assert str(raised.value) in result.stderr.decode().replace(str(tmp_path / "p.json"), "factor()")


def test_design_is_the_command_line_json_and_feeds_factor(cli_json, source_dir):
    path = "tests/polynomial/data/design_three_poses.json"
    got = dqanim.design(source_dir / path)
    assert got == cli_json("design", path)
    assert got["linkage"]["kind"] == "bennett"
    poses = [{"translation": [0, 0, 0]},
             {"translation": [1, 0, 0.5], "rotation": {"axis": [0, 0, 1], "angle_deg": 90}},
             np.array([0, 2, 0, 0, -1, 0, 1, -1])]
    assert dqanim.design(poses, parameters=[0, 1, None]) == got
    # design's polynomial is factor's input: the factorizations agree
    again = dqanim.factor(got["polynomial"])
    assert [f["order"] for f in again["factorizations"]] == [
        f["order"] for f in got["factorizations"]]


def test_design_exact_and_errors(cli_json):
    path = "tests/polynomial/data/design_four_rational_poses.json"
    assert dqanim.design(path, exact=True) == cli_json("design", path, "--exact")
    with pytest.raises(dqanim.Error, match=r"design\(\): /poses"):
        dqanim.design([[1, 0, 0, 0, 0, 0, 0, 0]] * 2)
