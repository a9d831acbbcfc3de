"""Bad input: one exception of a sixdof.Error kind, with the CLI's message."""
import pytest

import sixdof
from conftest import cli_error, run_cli


def test_unknown_case_is_the_cli_message(cli, tmp_path):
    with pytest.raises(sixdof.ScenarioError) as e:
        sixdof.run("atmos-99")
    assert isinstance(e.value, ValueError) and isinstance(e.value, sixdof.Error)
    assert str(e.value) == cli_error(run_cli(cli, "run", "atmos-99", "-o", tmp_path, check=False))
    assert "did you mean" in str(e.value)


def test_bad_option_value_is_the_cli_message(cli, tmp_path):
    # The CLI names the option ("run: --step: <why> (sixdof run --help)"), the module the keyword.
    for key, value, option in [("integrator", "rk5", "--integrator"), ("atmosphere", "tabel-1000m", "--atmosphere"),
                               ("step_s", -0.01, "--step"), ("gravity_direction", "radial", "--gravity-direction"),
                               ("control_law", "sometimes", "--control-law")]:
        with pytest.raises(sixdof.InputError) as e:
            sixdof.run("atmos-09", **{key: value})
        p = run_cli(cli, "run", "atmos-09", "-o", tmp_path, option, value, check=False)
        assert p.returncode == 2
        prefix = f"run: {key}: "
        assert str(e.value).startswith(prefix), str(e.value)
        why = str(e.value)[len(prefix):]
        assert cli_error(p) == f"run: {option}: {why} (sixdof run --help)"


def test_an_option_the_case_does_not_use_is_refused(cli, tmp_path):
    # Case 9 is no aircraft: a trim definition would change nothing.
    with pytest.raises(sixdof.InputError) as e:
        sixdof.run("atmos-09", trim_definition="zero-inertial-rate")
    p = run_cli(cli, "run", "atmos-09", "-o", tmp_path, "--trim-definition", "zero-inertial-rate", check=False)
    assert p.returncode == 2
    assert cli_error(p) == str(e.value).replace("trim_definition", "--trim-definition", 1)


def test_unknown_options_are_named():
    with pytest.raises(ValueError) as e:
        sixdof.run("atmos-09", integrater="rk4", stepsize=0.01)
    message = str(e.value)
    assert "unknown option 'integrater' (did you mean 'integrator'?)" in message
    assert "unknown option 'stepsize'" in message
    with pytest.raises(ValueError, match="unknown option 'thread'"):
        sixdof.mc({"cases": ["atmos-09"]}, "x.h5", thread=2)
    with pytest.raises(TypeError, match="option 'step_s' must be a str or a number"):
        sixdof.run("atmos-09", step_s=[0.01])
    with pytest.raises(TypeError, match="option 'ic' must be a str"):
        sixdof.run("atmos-09", ic=3)


def test_missing_data_directory(cli, tmp_path):
    missing = tmp_path / "no-such-dir"
    with pytest.raises(sixdof.DataDirError) as e:
        sixdof.run("atmos-09", data=missing)
    assert isinstance(e.value, FileNotFoundError)
    assert str(e.value) == cli_error(run_cli(cli, "run", "atmos-09", "-o", tmp_path, "--data", missing, check=False))


def test_spec_errors_are_the_cli_messages(cli, tmp_path):
    spec = {"cases": ["atmos-09"], "monte_carlo": {"samples": 4, "seed": 1,
            "dispersion": [{"parameter": "initial.no_such_number", "distribution": "normal", "sigma": 1.0}]}}
    with pytest.raises(sixdof.SpecError) as e:
        sixdof.mc(spec, tmp_path / "x.h5")
    spec_file = tmp_path / "spec.toml"
    spec_file.write_text(sixdof.spec_toml(spec))
    p = run_cli(cli, "mc", spec_file, "-o", tmp_path / "y.h5", "-q", check=False)
    # The same message, naming the dict where the CLI names the file.
    assert str(e.value) == cli_error(p).replace(str(spec_file), sixdof._sixdof.dict_spec_label)
    with pytest.raises(sixdof.InputError, match="mc: the spec has no \\[monte_carlo\\] section"):
        sixdof.mc({"cases": ["atmos-09"]}, tmp_path / "z.h5")
    with pytest.raises(TypeError, match="spec must be a TOML path or a dict"):
        sixdof.sweep(["atmos-09"], tmp_path / "z.h5")


def test_not_a_store(cli, tmp_path):
    bad = tmp_path / "not-a-store.h5"
    bad.write_text("hello")
    with pytest.raises(sixdof.StoreError) as e:
        sixdof.open_store(bad)
    assert isinstance(e.value, OSError)
    assert str(e.value) == cli_error(run_cli(cli, "export", bad, "--variant", 0, "-o", tmp_path / "v.csv", check=False))
