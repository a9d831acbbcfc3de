"""The worked example of docs/python.md (examples/python/): it runs, and
the observed orders it fits are the integrators' nominal orders within 0.2
(the convergence criterion of the C++ stepper tests)."""
import importlib.util

from conftest import ROOT

spec = importlib.util.spec_from_file_location("example", ROOT / "examples" / "python" / "f16_dispersion_and_order.py")
example = importlib.util.module_from_spec(spec)
spec.loader.exec_module(example)

NOMINAL = {"euler": 1, "rk2": 2, "rk3": 3, "rk4": 4}


def test_observed_orders(tmp_path):
    orders = example.observed_orders(str(tmp_path), threads=0)
    assert set(orders) == set(NOMINAL)
    for name, order in orders.items():
        assert abs(order - NOMINAL[name]) < 0.2, (name, order)


def test_f16_dispersion_runs(tmp_path):
    example.f16_dispersion(str(tmp_path), samples=8, threads=0)
    assert (tmp_path / "f16-mc.h5").exists()
