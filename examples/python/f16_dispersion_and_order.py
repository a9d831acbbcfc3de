#!/usr/bin/python3
"""Two studies from Python (docs/python.md):

1. A Monte-Carlo of the F-16's altitude capture (case 13.1) from a dict
   spec: the dispersion of the altitude over time as percentiles, and a plot
   of it (matplotlib, when installed).
2. A sweep of the fixed-step integrators over four step sizes on case 2
   (the tumbling brick): the observed order of each, fitted from the
   end-state errors against an rk4 run at a step 25 times smaller.

Run from the checkout after building (cmake --build build):
    PYTHONPATH=build/python /usr/bin/python3 examples/python/f16_dispersion_and_order.py -o out/py
"""
import argparse
import os

import numpy as np

import sixdof

# The spec of sweeps/examples/atmos-13p1-mc.toml as a dict (fewer samples by default).
F16_MC = {
    "name": "atmos-13p1-mc-python",
    "cases": ["atmos-13p1"],
    "grid": {"integrator": ["rk4"], "step_s": [0.005]},
    "monte_carlo": {
        "samples": 100,
        "seed": 20150913,
        "dispersion": [
            {"parameter": "trim.true_airspeed_ft_s", "distribution": "normal", "sigma": 10.0},
            {"parameter": "trim.altitude_msl_ft", "distribution": "normal", "sigma": 200.0},
            {"parameter": "trim.heading_deg", "distribution": "uniform", "low": -5.0, "high": 5.0},
            {"parameter": "inertia.XMASS", "distribution": "normal", "sigma": 15.0},
            {"parameter": "aero.sref", "distribution": "truncated-normal", "sigma": 3.0, "limit_sigma": 3.0},
            {"parameter": "environment.wind_ned_ft_s.N", "distribution": "normal", "sigma": 10.0},
            {"parameter": "environment.wind_ned_ft_s.E", "distribution": "normal", "sigma": 10.0},
        ],
    },
}

INTEGRATORS = ["euler", "rk2", "rk3", "rk4"]
STEPS_S = [0.1, 0.05, 0.025, 0.0125]  # each divides the case's record interval (0.1 s)
REFERENCE_STEP_S = 0.0005             # rk4's error there is (1/25)^4 ~ 3e-6 of its error at 0.0125 s


def f16_dispersion(out_dir, samples, threads):
    spec = dict(F16_MC, monte_carlo=dict(F16_MC["monte_carlo"], samples=samples))
    # A rerun replaces the store it made before (force, the CLI's --force).
    store = sixdof.mc(spec, os.path.join(out_dir, "f16-mc.h5"), threads=threads, force=True)
    print(f"F-16 Monte-Carlo: {store.report['ok']} of {store.report['variants']} samples ok, "
          f"{store.report['wall_s']:.1f} s")
    alt = store.signal("atmos-13p1", "altitudeMsl_ft")  # [sample x time], ft
    ok = np.asarray(store.variants["status"])[alt.variant] == "ok"
    p01, p50, p99 = np.percentile(alt.values[ok], [1, 50, 99], axis=0)
    print(f"  altitude at {alt.time[-1]:g} s [{alt.unit}]: p01 {p01[-1]:.2f}, median {p50[-1]:.2f}, p99 {p99[-1]:.2f}")
    # The store's own statistics (what <store>.stats.csv holds) say the same.
    stats = store.stats()
    rows = (np.asarray(stats["signal"]) == "altitudeMsl_ft") & (np.asarray(stats["time_s"]) == alt.time[-1])
    print(f"  stats.csv at the end: p01 {np.asarray(stats['p01'])[rows][0]:.2f}, "
          f"median {np.asarray(stats['p50'])[rows][0]:.2f}, p99 {np.asarray(stats['p99'])[rows][0]:.2f}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("  (no matplotlib: Debian python3-matplotlib draws the plot)")
        return
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(alt.time, alt.values[ok].T, color="0.8", lw=0.5)
    ax.fill_between(alt.time, p01, p99, color="tab:blue", alpha=0.3, label="1-99 %")
    ax.plot(alt.time, p50, color="tab:blue", label="median")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"altitude MSL [{alt.unit}]")
    ax.set_title(f"F-16 altitude capture (case 13.1), {ok.sum()} dispersed samples")
    ax.legend()
    png = os.path.join(out_dir, "f16-altitude-dispersion.png")
    fig.savefig(png, dpi=120, bbox_inches="tight")
    print(f"  plot: {png}")


def observed_orders(out_dir, threads):
    spec = {"name": "atmos-02-order", "cases": ["atmos-02"],
            "grid": {"integrator": INTEGRATORS, "step_s": STEPS_S}}
    store = sixdof.sweep(spec, os.path.join(out_dir, "atmos-02-order.h5"), threads=threads, force=True)
    # End state: the body rates of the tumbling brick (torque-free, so they
    # do not depend on the position: its rounding, ~1e-8 ft of 2e7 ft, would
    # hide rk4's error at the small steps).
    names = ["bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch", "bodyAngularRateWrtEi_deg_s_Yaw"]
    reference = sixdof.run("atmos-02", integrator="rk4", step_s=REFERENCE_STEP_S)
    ref = np.array([reference[n][-1] for n in names])
    end = np.stack([store.signal("atmos-02", n).values[:, -1] for n in names], axis=1)  # [variant x 3], deg/s
    variants = store.variants
    integrator = np.asarray(variants["integrator"])
    step = np.asarray(variants["step_s"])
    print("\nObserved order on case 2 (end-state body-rate error vs step; reference rk4 at "
          f"{REFERENCE_STEP_S} s):")
    orders = {}
    for name in INTEGRATORS:
        rows = np.flatnonzero(integrator == name)
        err = np.linalg.norm(end[rows] - ref, axis=1)
        # Least squares on log(err) = p log(h) + c.
        order, _ = np.polyfit(np.log(step[rows]), np.log(err), 1)
        print(f"  {name:6s} errors " + ", ".join(f"{e:.2e}" for e in err) + f" deg/s  -> order {order:.2f}")
        orders[name] = order
    return orders


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--out", default="out/python", help="output directory (stores, plot)")
    ap.add_argument("--samples", type=int, default=100, help="F-16 Monte-Carlo samples")
    ap.add_argument("--threads", type=int, default=0, help="worker threads (0: all cores)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    f16_dispersion(args.out, args.samples, args.threads)
    observed_orders(args.out, args.threads)


if __name__ == "__main__":
    main()
