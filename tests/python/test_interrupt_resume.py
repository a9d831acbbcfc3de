"""Ctrl-C stops a batch run from Python and leaves a resumable store; the
store reads while another process (the CLI) resumes it; the finished store
equals an uninterrupted run's, bit for bit."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import sixdof
from conftest import assert_bitwise_equal, run_cli

# F-16 samples run one at a time on the scalar path (trimmed again each):
# slow enough per sample that the interrupt and the reads land mid-batch.
SPEC = {
    "name": "py-interrupt",
    "cases": ["atmos-13p1"],
    "monte_carlo": {
        "samples": 24,
        "seed": 20150913,
        "dispersion": [
            {"parameter": "trim.true_airspeed_ft_s", "distribution": "normal", "sigma": 10.0},
            {"parameter": "environment.wind_ned_ft_s.N", "distribution": "normal", "sigma": 10.0},
        ],
    },
}
DEADLINE_S = 300  # a guard against a hung child only


def stored(path):
    """(variants stored, variants) of the store as it is now, None before it exists."""
    try:
        status = sixdof.open_store(path, frame=False).variants["status"]
    except sixdof.StoreError:
        return None
    return int((status != "pending").sum()), len(status)


def wait_for(predicate, what):
    t0 = time.monotonic()
    while not predicate():
        if time.monotonic() - t0 > DEADLINE_S:
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.02)


def test_interrupt_then_resume_while_reading(cli, tmp_path):
    store = tmp_path / "mc.h5"
    child = subprocess.Popen(
        [sys.executable, "-c", f"import sixdof; sixdof.mc({SPEC!r}, {str(store)!r}, threads=1)"],
        stderr=subprocess.PIPE, text=True, env=os.environ)
    wait_for(lambda: (stored(store) or (0, 0))[0] >= 2 or child.poll() is not None, "two stored variants")
    assert child.poll() is None, "the batch finished before it could be interrupted:\n" + child.stderr.read()
    child.send_signal(signal.SIGINT)
    _, err = child.communicate(timeout=DEADLINE_S)
    assert child.returncode != 0
    assert "KeyboardInterrupt" in err and "resume" in err, err
    done, n = stored(store)
    assert 2 <= done < n and not sixdof.open_store(store).complete

    # The CLI resumes it from the same spec text; meanwhile the store is read.
    spec_file = tmp_path / "spec.toml"
    spec_file.write_text(sixdof.spec_toml(SPEC))
    resume = subprocess.Popen([cli, "mc", spec_file, "-o", store, "--resume", "-q", "--threads", "1"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen = []
    while resume.poll() is None:
        try:
            s = sixdof.open_store(store, frame=False)
            complete = s.complete
            status = s.variants["status"]
            # Read after the statuses: a variant stored then is stored now, with its whole record.
            altitude = s.signal("atmos-13p1", "altitudeMsl_ft")
        except sixdof.StoreError as e:
            # Only the instant of assembly (the finished file renamed over
            # the store, then the journal removed) may catch a reader between
            # the two; any other failure to read is a failure.
            assert "journal" in str(e), e
            continue
        done_rows = (status != "pending")[altitude.variant]
        assert np.isfinite(altitude.values[done_rows]).all()
        seen.append((int(done_rows.sum()), complete))
        time.sleep(0.05)
    assert resume.returncode == 0, resume.stderr.read()
    counts = [c for c, _ in seen]
    assert counts == sorted(counts) and counts[0] >= done
    print("reads during the resume:", len(seen), "stored at each:", counts)
    assert any(not complete for _, complete in seen), "no read happened while the resume ran"
    final = sixdof.open_store(store, frame=False)
    assert final.complete and (final.variants["status"] == "ok").all()

    # The same numbers as a batch that was never interrupted.
    whole = sixdof.open_store(sixdof.mc(SPEC, tmp_path / "whole.h5").path, frame=False)
    for name in final.signals("atmos-13p1"):
        assert_bitwise_equal(final.signal("atmos-13p1", name).values, whole.signal("atmos-13p1", name).values, name)
