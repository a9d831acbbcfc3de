"""sweep and mc from dict specs store what the CLI stores from the same
spec as a file, bit for bit, and the store reads back as arrays."""
import csv

import numpy as np
import pytest

import sixdof
from conftest import assert_bitwise_equal, read_nesc_csv, run_cli

SWEEP = {
    "name": "py-sweep",
    "cases": ["atmos-09"],
    "grid": {"integrator": ["rk4", "euler", "dp54"], "step_s": [0.01, 0.005]},
    "error_control": {"rtol": 1e-9, "atol": 1e-9},
}

MC = {
    "name": "py-mc",
    "cases": ["atmos-09"],
    "monte_carlo": {
        "samples": 24,
        "seed": 7,
        "dispersion": [
            {"parameter": "initial.velocity_ned_ft_s.N", "distribution": "normal", "sigma": 5.0},
            {"parameter": "initial.euler_deg.pitch", "distribution": "uniform", "low": -1.0, "high": 1.0},
        ],
    },
}


def assert_same_stores(a, b):
    assert a.cases == b.cases
    va, vb = a.variants, b.variants
    assert list(va) == list(vb)
    for column in va:
        if np.asarray(va[column]).dtype.kind == "f":
            assert_bitwise_equal(va[column], vb[column], column)
        else:
            assert list(va[column]) == list(vb[column]), column
    for case in a.cases:
        assert a.signals(case) == b.signals(case)
        for name in a.signals(case):
            sa, sb = a.signal(case, name), b.signal(case, name)
            assert sa.unit == sb.unit
            assert_bitwise_equal(sa.values, sb.values, f"{case} {name}")


def batch_pair(cli, tmp_path, command, spec, **options):
    ours = getattr(sixdof, command)(spec, tmp_path / "py.h5", threads=2, **options)
    spec_file = tmp_path / "spec.toml"
    spec_file.write_text(sixdof.spec_toml(spec))
    run_cli(cli, command, spec_file, "-o", tmp_path / "cli.h5", "-q", "--threads", 2)
    return ours, sixdof.open_store(tmp_path / "cli.h5", frame=False)


def test_sweep_from_a_dict(cli, tmp_path):
    ours, theirs = batch_pair(cli, tmp_path, "sweep", SWEEP)
    assert ours.report["variants"] == 6 and ours.report["ok"] == 6
    assert ours.complete and ours.spec_toml == theirs.spec_toml
    assert_same_stores(sixdof.open_store(ours.path, frame=False), theirs)
    v = ours.variants if isinstance(ours.variants, dict) else {k: ours.variants[k].to_numpy() for k in ours.variants}
    assert list(v["integrator"]) == ["rk4", "rk4", "euler", "euler", "dp54", "dp54"]
    assert_bitwise_equal(v["step_s"], [0.01, 0.005] * 3, "step_s")
    # A variant's history is `sixdof run` with the variant's settings.
    alt = ours.signal("atmos-09", "altitudeMsl_ft")
    assert alt.unit == "ft" and alt.values.shape == (6, len(alt.time))
    euler = sixdof.run("atmos-09", integrator="euler", step_s=0.005)
    assert_bitwise_equal(alt.values[3], euler["altitudeMsl_ft"], "euler 0.005 altitude")
    assert_bitwise_equal(ours.history(3)["altitudeMsl_ft"], euler["altitudeMsl_ft"], "history(3)")
    # The summary table is the CLI's summary CSV.
    summary = sixdof.open_store(ours.path, frame=False).summary()
    with open(tmp_path / "py.summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["integrator"] for r in rows] == list(summary["integrator"])


def test_mc_from_a_dict(cli, tmp_path):
    ours, theirs = batch_pair(cli, tmp_path, "mc", MC)
    assert ours.report["variants"] == 24 and ours.report["failed"] == 0
    store = sixdof.open_store(ours.path, frame=False)
    assert_same_stores(store, theirs)
    assert sorted(store.dispersion_parameters) == ["initial.euler_deg.pitch", "initial.velocity_ned_ft_s.N"]
    v = store.variants
    assert list(v["sample"]) == list(range(24))
    d = v["dispersed/initial.euler_deg.pitch"]
    assert ((-1.0 <= d) & (d <= 1.0)).all() and np.unique(d).size == 24
    # stats() is the stats CSV the batch wrote (same text, parsed).
    stats = store.stats()
    cli_stats = sixdof._tables.from_csv(open(tmp_path / "py.stats.csv").read(), frame=False)
    for column in cli_stats:
        if cli_stats[column].dtype.kind == "f":
            assert_bitwise_equal(stats[column], cli_stats[column], column)
        else:
            assert list(stats[column]) == list(cli_stats[column])
    # And the statistics are those of the stored samples (numpy's type-7 percentiles, the same definition).
    alt = store.signal("atmos-09", "altitudeMsl_ft").values
    rows = (stats["signal"] == "altitudeMsl_ft") & (stats["time_s"] == store.signal("atmos-09", "altitudeMsl_ft").time[-1])
    assert rows.sum() == 1
    # Summation order and the interpolation formula differ: n rounding errors at most.
    rtol = len(alt) * np.finfo(float).eps
    np.testing.assert_allclose(stats["mean"][rows], alt[:, -1].mean(), rtol=rtol)
    for p in (1, 50, 99):
        np.testing.assert_allclose(stats[f"p{p:02d}"][rows], np.percentile(alt[:, -1], p), rtol=rtol)
    # One sample again alone: the same numbers.
    again = sixdof.mc(MC, tmp_path / "one.h5", sample=5)
    assert_bitwise_equal(again.signal("atmos-09", "altitudeMsl_ft").values[0], alt[5], "sample 5")


def test_open_store_tables(tmp_path):
    store = sixdof.mc(MC, tmp_path / "mc.h5")
    if sixdof._tables.have_pandas():
        import pandas
        assert isinstance(store.variants, pandas.DataFrame)
    else:
        assert isinstance(store.variants, dict)
        with pytest.raises(ImportError, match="pandas"):
            sixdof.open_store(store.path, frame=True).variants
    assert isinstance(sixdof.open_store(store.path, frame=False).variants, dict)
    with pytest.raises(sixdof.StoreError):
        store.signal("atmos-10", "altitudeMsl_ft")  # a case the store does not hold
