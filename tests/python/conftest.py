"""Shared fixtures of the Python module's tests (run by ctest, Python.*).

ctest sets PYTHONPATH to build/python and SIXDOF_CLI to the sixdof
executable of the same build: the module's numbers are checked against the
CLI's own output files, not against values written down here.
"""
import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import sixdof

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SIXDOF_CLI", str(ROOT / "build" / "sixdof"))
    if not Path(path).is_file():
        pytest.fail(f"the sixdof executable {path} is missing (set SIXDOF_CLI)")
    return path


def run_cli(cli, *args, check=True):
    """The CLI's exit code, stdout and stderr."""
    p = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"sixdof {' '.join(map(str, args))} exited {p.returncode}:\n{p.stderr}")
    return p


def read_nesc_csv(path):
    """A NESC CSV as written by sixdof: header, then shortest round-trip
    numbers, so float() gives back the exact doubles."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    values = np.array([[float(x) for x in r] for r in rows[1:]], dtype=np.float64)
    return {name: values[:, k] for k, name in enumerate(header)}


def cli_error(p):
    """The message of the CLI's one error line."""
    lines = [l for l in p.stderr.splitlines() if l.startswith("sixdof: error: ")]
    assert len(lines) == 1, p.stderr
    return lines[0][len("sixdof: error: "):]


def assert_bitwise_equal(a, b, what):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    assert a.shape == b.shape, f"{what}: shapes {a.shape} and {b.shape}"
    # Bit patterns, so that NaN equals NaN and -0 differs from +0.
    same = a.view(np.uint64) == b.view(np.uint64)
    if not same.all():
        i = np.argwhere(~same)[0]
        raise AssertionError(f"{what}: first difference at {tuple(i)}: {a[tuple(i)]!r} vs {b[tuple(i)]!r}")
