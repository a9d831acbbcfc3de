"""sixdof.run, ic and compare give the CLI's numbers, bit for bit."""
import json

import numpy as np
import pytest

import sixdof
from conftest import assert_bitwise_equal, read_nesc_csv, run_cli


def check_same_as_cli(cli, tmp_path, case, options, cli_args):
    r = sixdof.run(case, **options)
    run_cli(cli, "run", case, "-o", tmp_path, "-q", *cli_args)
    expected = read_nesc_csv(tmp_path / f"{case}.csv")
    assert r.ok, r.status
    assert list(r) == list(expected)  # the same signals, in the CSV's order
    for name, column in expected.items():
        assert_bitwise_equal(r[name], column, f"{case} {name}")
    assert_bitwise_equal(r.time, expected["time"], f"{case} time")
    assert r.units["time"] == "s"
    return r


def test_run_is_the_cli_run(cli, tmp_path):
    r = check_same_as_cli(cli, tmp_path, "atmos-09", {}, [])
    assert r.settings["integrator"] == "rk4" and r.settings["step_s"] == 0.005  # the case's own step
    assert r.units["altitudeMsl_ft"] == "ft"
    assert r.status == "ok"
    # The initial conditions the CLI writes next to the CSV (its .ic.toml), here as the JSON of `sixdof ic`.
    ic_json = run_cli(cli, "ic", "atmos-09", "--format", "json").stdout
    assert r.initial_conditions == json.loads(ic_json)


def test_run_options_are_the_cli_options(cli, tmp_path):
    check_same_as_cli(cli, tmp_path, "atmos-09",
                      {"integrator": "dp54", "step_s": 0.01, "atmosphere": "table-1000m"},
                      ["--integrator", "dp54", "--step", "0.01", "--atmosphere", "table-1000m"])


def test_aircraft_run_is_the_cli_run(cli, tmp_path):
    # The F-16 (trimmed at the start, DAVE-ML models), with a control-law option.
    check_same_as_cli(cli, tmp_path, "atmos-11", {"control_law": "continuous"}, ["--control-law", "continuous"])


def test_run_from_an_initial_conditions_file(cli, tmp_path):
    base = sixdof.run("atmos-10")
    ic_file = tmp_path / "s.ic.toml"
    ic_file.write_text(sixdof.ic("atmos-10", format="toml"))
    again = sixdof.run("atmos-10", ic=ic_file)
    for name in base:
        assert_bitwise_equal(again[name], base[name], name)  # the CLI's promise for run --ic


def test_ic_is_the_cli_ic(cli):
    for fmt in ("table", "toml", "json"):
        assert sixdof.ic("atmos-11", format=fmt) == run_cli(cli, "ic", "atmos-11", "--format", fmt).stdout
    spec = "sweeps/examples/atmos-09-mc.toml"
    from conftest import ROOT
    text = run_cli(cli, "ic", "atmos-09", "--spec", ROOT / spec, "--sample", 17, "--format", "json").stdout
    with pytest.warns(UserWarning, match="variant 17 also changes aero.CD, inertia.XMASS"):  # the CLI's note
        assert sixdof.ic("atmos-09", spec=ROOT / spec, sample=17) == json.loads(text)


def test_cases_is_the_catalog(cli):
    cases = sixdof.cases()
    lines = run_cli(cli, "cases", "-q").stdout.splitlines()
    assert [c["id"] for c in cases] == [l.split()[0] for l in lines]
    assert [c["runnable"] for c in cases] == [l.split()[1] == "runnable" for l in lines]
    kinds = {c["id"]: c["kind"] for c in cases}
    assert kinds["atmos-09"] == "atmospheric" and kinds["atmos-11"] == "aircraft"
    assert kinds["atmos-17"] == "rocket" and kinds["orbit-02"] == "orbital"


def read_summary(path):
    import csv
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text != "" else float("nan")


@pytest.mark.parametrize("case", ["atmos-09", "atmos-11"])
def test_compare_is_the_cli_compare(cli, tmp_path, case):
    records = sixdof.compare(case, sixdof.run(case))
    run_cli(cli, "compare", case, "-o", tmp_path, "-q")
    rows = read_summary(tmp_path / "summary.csv")  # one row per (signal, SIM)
    assert {r["signal"] for r in rows} == {r["signal"] for r in records}
    by_signal = {r["signal"]: r for r in records}
    for row in rows:
        rec = by_signal[row["signal"]]
        assert row["verdict"] == rec["verdict"]
        for key in ("family_spread", "tolerance", "floor", "nearest_dev"):
            assert_bitwise_equal(number(row[key]), rec[key], f"{row['signal']} {key}")
        assert_bitwise_equal(number(row["max_abs_dev"]), rec["deviation"][row["sim"]], f"{row['signal']} SIM {row['sim']}")
    # The CLI's CSV of the same run, read back as another tool's results, is judged the same way.
    run_cli(cli, "run", case, "-o", tmp_path, "-q")
    again = sixdof.compare(case, tmp_path / f"{case}.csv")
    assert [r["verdict"] for r in again] == [r["verdict"] for r in records]
    for a, b in zip(again, records):
        assert_bitwise_equal(a["nearest_dev"], b["nearest_dev"], a["signal"])


def test_done_when_line(cli, tmp_path):
    # The "done when": sixdof.run('atmos-09')['altitudeMsl_ft'][-1] prints the CLI's value.
    import subprocess, sys, os
    out = subprocess.run([sys.executable, "-c", "import sixdof; print(sixdof.run('atmos-09')['altitudeMsl_ft'][-1])"],
                         capture_output=True, text=True, check=True, env=os.environ).stdout.strip()
    run_cli(cli, "run", "atmos-09", "-o", tmp_path, "-q")
    with open(tmp_path / "atmos-09.csv") as f:
        header, *rows = f.read().splitlines()
    last = rows[-1].split(",")[header.split(",").index("altitudeMsl_ft")]
    assert float(out) == float(last) and out == repr(float(last))
