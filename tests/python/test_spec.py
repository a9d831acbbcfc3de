"""Dict specs written as TOML: every example spec read as a dict (tomllib)
and written back reads as the same dict, values bit for bit."""
import math
import tomllib

import pytest

from conftest import ROOT
from sixdof import spec_toml

EXAMPLES = sorted((ROOT / "sweeps" / "examples").glob("*.toml"))


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_specs_round_trip(path):
    spec = tomllib.loads(path.read_text())
    assert tomllib.loads(spec_toml(spec)) == spec


def test_values():
    spec = {"name": 'quote " and \\ and é', "x": 0.1, "tiny": 5e-324, "big": 1e300, "n": -3, "flag": True,
            "inf": math.inf, "list": [1.5, 2, "a"], "grid": {"step_s": [0.01, 1 / 3]},
            "monte_carlo": {"dispersion": [{"parameter": "a.b", "sigma": 2.0}, {"parameter": "c", "low": -1.0}]},
            "dotted key": 1}
    assert tomllib.loads(spec_toml(spec)) == spec
    with pytest.raises(TypeError, match="cannot write a set"):
        spec_toml({"cases": {"atmos-09"}})
    with pytest.raises(TypeError, match="expected a dict"):
        spec_toml(["atmos-09"])
