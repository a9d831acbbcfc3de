"""The batch store read as an analyst reads it: h5py and nothing of sixdof.

Runs a small Monte-Carlo with the sixdof executable, then checks the layout
docs/batch.md describes: the status enum, numbers as numeric attributes,
strings as UTF-8, time and variant attached as dimension scales, chunked
shuffle + deflate signals that HDF5's own filters decode, and values equal
to what `sixdof export` writes for the same variant. Exit status 0 or an
assertion naming what differs.

usage: store_layout_h5py.py SIXDOF DATA_DIR CASES_DIR
"""
import csv
import math
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sixdof, data, cases = sys.argv[1:4]
with tempfile.TemporaryDirectory() as tmp:
    d = pathlib.Path(tmp)
    (d / "mc.toml").write_text(
        'name = "h5py"\ncases = ["atmos-09"]\n[grid]\nintegrator = ["rk4"]\nstep_s = [0.01]\n'
        '[monte_carlo]\nsamples = 12\nseed = 3\n[[monte_carlo.dispersion]]\n'
        'parameter = "initial.velocity_ned_ft_s.E"\ndistribution = "normal"\nsigma = 10.0\n')
    store = d / "mc.h5"
    subprocess.run([sixdof, "mc", str(d / "mc.toml"), "-o", str(store), "-q", "--threads", "2",
                    "--data", data, "--cases", cases], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([sixdof, "export", str(store), "--variant", "5", "-o", str(d / "v5.csv")], check=True,
                   stdout=subprocess.DEVNULL)
    with h5py.File(store, "r") as f:
        assert f.attrs["format"] == "sixdof-batch-2", f.attrs["format"]
        assert f.attrs["master_seed"].dtype == np.uint64 and f.attrs["master_seed"] == 3
        assert f.attrs["complete"] == 1
        assert isinstance(f.attrs["spec_toml"], str) and 'name = "h5py"' in f.attrs["spec_toml"]
        run = f["run"].attrs
        assert np.issubdtype(run["threads"].dtype, np.integer) and run["threads"] == 2
        assert np.issubdtype(run["wall_time_s"].dtype, np.floating) and run["wall_time_s"] > 0

        v = f["results/variants"]
        status = v["status"]
        assert h5py.check_enum_dtype(status.dtype) == {"pending": 0, "ok": 1, "failed": 2}, status.dtype
        assert list(status[()]) == [1] * 12
        assert [c.decode() if isinstance(c, bytes) else c for c in v["case"].asstr()[()]] == ["atmos-09"] * 12
        assert list(v["message"].asstr()[()]) == ["ok"] * 12
        assert v["step_s"].attrs["units"] == "s"
        assert list(v["sample"][()]) == list(range(12))
        delta = v["dispersed/initial.velocity_ned_ft_s.E"][()]
        assert delta.dtype == np.float64 and np.std(delta) > 1.0
        # Beside each delta, what it is added to: case 9's eastward launch velocity.
        nominal = v["nominal/initial.velocity_ned_ft_s.E"][()]
        assert np.all(nominal == nominal[0]) and nominal[0] > 100.0, nominal

        c = f["results/cases/atmos-09"]
        alt = c["signals/altitudeMsl_ft"]
        assert alt.shape == (12, c["time"].shape[0]), alt.shape
        assert alt.compression == "gzip" and alt.shuffle, (alt.compression, alt.shuffle)
        assert alt.chunks == (8, c["time"].shape[0]), alt.chunks
        assert alt.attrs["units"] == "ft"
        assert alt.dims[1][0].name.endswith("/time") and alt.dims[0][0].name.endswith("/variant")
        assert np.array_equal(alt.dims[1][0][()], c["time"][()])

        with open(d / "v5.csv") as fh:
            rows = list(csv.DictReader(fh))
        row = list(c["variant"][()]).index(5)
        for name in ("altitudeMsl_ft", "feVelocity_ft_s_Y", "eulerAngle_deg_Yaw"):
            from_h5 = c["signals/" + name][row, :]
            from_csv = np.array([float(r[name]) for r in rows])
            assert from_h5.shape == from_csv.shape, name
            # export writes 17 significant digits: the same doubles.
            assert np.array_equal(from_h5, from_csv), name
        assert not any(math.isnan(x) for x in alt[()].ravel())
print("store layout as h5py reads it: ok")
