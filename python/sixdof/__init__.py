"""sixdof from Python: the NASA NESC 6-DOF check cases, sweeps and
Monte-Carlo batches, with the results as NumPy arrays (docs/python.md).

Every function calls the C++ library directly (no subprocess), with the GIL
released while it computes. The options are the CLI's, spelt as Python
names (``--step`` is ``step_s``, ``--gravity-direction`` is
``gravity_direction``); an unknown one is a ValueError naming it. Library
errors arrive as ``sixdof.Error`` subclasses (each also the builtin it is a
kind of: ``ScenarioError`` and ``SpecError`` are ValueErrors, ``StoreError``
an OSError) carrying the message the CLI prints after ``sixdof: error:``.

Units: signals carry their unit in their NESC name (``altitudeMsl_ft``,
``eulerAngle_deg_Roll``, ``bodyAngularRateWrtEi_deg_s_Roll``) and in
``Result.units``; times are seconds.

Where the data is: ``data=DIR`` (the CLI's ``--data``), else
``$SIXDOF_DATA``, else the build's default (``../shared/nesc`` next to the
checkout); the catalog: ``cases=DIR``, else ``$SIXDOF_CASES``, else the
source tree's ``reference/cases``.
"""
import json
import os
import warnings
from collections.abc import Mapping

import numpy as np

from . import _sixdof
from ._sixdof import DataDirError, Error, InputError, IoError, ScenarioError, SpecError, StoreError
from ._spec import spec_toml
from ._tables import from_csv as _from_csv
from ._tables import table as _table

__version__ = _sixdof.version
git_revision = _sixdof.git_revision

__all__ = [
    "cases", "run", "ic", "compare", "sweep", "mc", "open_store", "spec_toml", "Result", "Store", "Signal",
    "Error", "InputError", "ScenarioError", "SpecError", "DataDirError", "StoreError", "IoError",
]


def cases(**options):
    """The scenario catalog: one dict per case, sorted by id, with ``id``,
    ``title``, ``kind`` ("atmospheric", "aircraft", "rocket", "orbital"),
    ``verifies`` (what the case verifies), ``runnable`` (bool) and
    ``not_runnable_reason``. Options: ``cases`` (catalog directory)."""
    return _sixdof.cases(**options)


class Result(Mapping):
    """One recorded run: a mapping from signal name (NESC names, the unit in
    the name: ``altitudeMsl_ft``) to a float64 array over ``time``; the keys
    are the columns of the run's NESC CSV, ``time`` first.

    Attributes:
      case: the case id.
      time: record times [s] (``result["time"]``).
      units: dict signal name -> unit ("ft", "deg", "deg_s", ...; "s" for time).
      ok: False when the run failed (what was recorded before is kept).
      status: "ok" or why the run failed (the CLI's .h5 ``status``).
      settings: the implementation choices as run: each run option's value
        as the CLI takes it (integrator, atmosphere, ...), step_s [s] (the
        case's own step when not given), stop_outside_tables, and
        ``description`` (the CLI's one line).
      initial_conditions: the initial state in every frame with the
        constants (as ``sixdof ic --format json``), or None when it cannot
        be built (``initial_conditions_error`` says why).
      interval: (start, end) of the library call on ``time.monotonic()``'s
        clock [s]; the GIL is released in between.
    """

    def __init__(self, raw, case=None, settings=None):
        self._signals = list(raw["names"])
        self.time = raw["time"]
        # "time" first, as in the NESC CSV files (and `sixdof run`'s).
        self._names = ["time"] + self._signals
        self._columns = dict(zip(self._names, [self.time] + list(raw["columns"])))
        self.units = dict(zip(self._names, ["s"] + list(raw["units"])))
        self.case = raw.get("case", case)
        self.ok = raw.get("ok", True)
        self.status = raw.get("status", "ok")
        self.settings = raw.get("settings", settings)
        text = raw.get("initial_conditions_json", "")
        self.initial_conditions = json.loads(text) if text else None
        self.initial_conditions_error = raw.get("initial_conditions_error", "")
        self.interval = raw.get("interval")

    def __getitem__(self, name):
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"{self.case}: no signal {name!r} (signals: {', '.join(self._names)})") from None

    def __iter__(self):
        return iter(self._names)

    def __len__(self):
        return len(self._names)

    def __repr__(self):
        return f"<sixdof.Result {self.case}: {self.status}, {len(self._signals)} signals x {len(self.time)} records>"

    def _history(self):
        return {"names": self._signals, "units": [self.units[n] for n in self._signals], "time": self.time,
                "columns": [self._columns[n] for n in self._signals]}


def run(case, **options):
    """Runs one case as ``sixdof run CASE`` does (bit for bit the same
    numbers as its CSV and .h5) and returns a ``Result``.

    Options (the CLI's run options, named by their grid axis,
    sweeps/grid_axes.hpp; a str as the CLI takes it, or a number):
      integrator: "euler", "rk2", "rk3", "rk4" (default), "abm4", "dp54",
        "rkf78".
      step_s: integration step [s] (initial step of dp54/rkf78); default 0,
        the case's own (0.005 s atmospheric, 1 s orbital).
      atmosphere: "equations" (default), "table-1000m", "table-<step>m",
        "table:<metres,...>", with the CLI's "+..." suffixes.
      gravity_direction: "full" (default) or "geocentric".
      recording_lag_frames: recording lag in integration frames (default 0).
      upper_atmosphere: the air above 86 km (case 17): "standard",
        "vacuum", "isothermal".
      trim_definition: "hold-local-level" (default),
        "follow-earth-curvature-pitch", "zero-inertial-rate".
      control_law: "step" (default), "continuous" or a frame [s].
      inertia_rate_term: case 17: "omitted" (default), "half", "full".
      stop_outside_tables: bool.
      ic: path of an initial-conditions file (``sixdof ic --format toml``,
        every run's ``<case>.ic.toml``) to start from (the CLI's ``--ic``).
      data, cases: data and catalog directories.
    A run that fails numerically returns ``ok=False`` with its status; bad
    input (unknown case or option value) raises.
    """
    return Result(_sixdof.run(case, **options))


def ic(case, spec=None, sample=None, variant=None, format="dict", **options):
    """The initial state of a case in every frame (geodetic, ECEF, ECI, NED,
    body; SI and English units with S-119 names) and the constants that
    enter it, as ``sixdof ic`` prints it.

    spec (a spec file path or dict), sample (Monte-Carlo sample index) or
    variant (index in the store): that variant's initial state, with the
    same draws as the batch. format: "dict" (default, the JSON parsed),
    "json", "toml" or "table" (text). Other options as ``run``.
    """
    kwargs = dict(options, sample=sample, variant=variant)
    if format != "dict":
        kwargs["format"] = format
    if spec is not None:
        if isinstance(spec, Mapping):
            kwargs["spec_text"] = spec_toml(spec)
        else:
            kwargs["spec_file"] = spec
    out = _sixdof.ic(case, **kwargs)
    if out["note"]:
        warnings.warn(out["note"], stacklevel=2)
    return json.loads(out["text"]) if format == "dict" else out["text"]


def compare(case, result_or_path, **options):
    """Compares a run with the NESC reference family of its case, as
    ``sixdof compare`` does (docs/comparison.md).

    result_or_path: a ``Result`` (``run``, ``Store.history``), or the path of
    a NESC-format CSV (sixdof's own or another tool's, SI or English units,
    as ``sixdof compare --results`` reads it).
    Returns one record (dict) per signal any SIM publishes: signal, unit,
    verdict ("inside", "outside", "single SIM", "not recorded"),
    family_spread W, floor F, tolerance T = max(W, F), nearest_sim,
    nearest_dev (all in the signal's unit), t_at_spread_s [s], spread_pair,
    grid_points, uncovered, ``deviation`` (dict SIM -> max |ours - SIM|) and
    ``sims`` (per SIM: max_abs_dev, t_at_max_s [s], agreeing,
    dev_from_median). A case without reference data gives no records.
    Options: data, cases.
    """
    if isinstance(result_or_path, Result):
        out = _sixdof.compare(case, result_or_path._history(), **options)
    elif isinstance(result_or_path, (str, os.PathLike)):
        out = _sixdof.compare(case, None, results_file=result_or_path, **options)
    else:
        raise TypeError(f"compare: expected a sixdof.Result or a CSV path, not {type(result_or_path).__name__}")
    for note in out["notes"]:
        warnings.warn(note, stacklevel=2)
    records = out["signals"]
    for r in records:
        r["case"] = out["case"]
        r["deviation"] = {s["sim"]: s["max_abs_dev"] for s in r["sims"]}
    return records


def _batch(command, spec, out, options):
    if isinstance(spec, Mapping):
        raw = _sixdof.run_batch(command, None, spec_toml(spec), os.fspath(out), **options)
    elif isinstance(spec, (str, os.PathLike)):
        raw = _sixdof.run_batch(command, os.fspath(spec), None, os.fspath(out), **options)
    else:
        raise TypeError(f"{command}: spec must be a TOML path or a dict, not {type(spec).__name__}")
    where = {k: options[k] for k in ("data", "cases") if k in options}
    return Store(raw["store"], report=raw, **where)


def sweep(spec, out, **options):
    """Runs a grid spec (no [monte_carlo]) into the store ``out`` (HDF5) and
    its ``<store>.summary.csv``, as ``sixdof sweep SPEC -o OUT``; returns the
    ``Store``.

    spec: a spec file path, or a dict of the same structure (docs/batch.md).
    Options: threads (0: all cores), resume, force, no_lanes (as the CLI's
    flags), progress (the CLI's progress display on stderr; default off),
    data, cases.
    Ctrl-C (KeyboardInterrupt) stops the batch after the variants running
    are stored; the store stays resumable (``resume=True``, or the CLI's
    ``--resume`` with the same spec text: ``spec_toml(dict)``).
    """
    return _batch("sweep", spec, out, options)


def mc(spec, out, **options):
    """Runs a Monte-Carlo spec into the store ``out`` with
    ``<store>.summary.csv`` and ``<store>.stats.csv``, as ``sixdof mc``;
    returns the ``Store``. Options as ``sweep``, plus sample (re-run only
    that sample, the numbers of the full run)."""
    return _batch("mc", spec, out, options)


def open_store(path, frame=None, **options):
    """A batch store (``sweep``, ``mc``, ``check``), finished or still being
    filled (read through its journal). frame: tables as pandas DataFrames
    (True), dicts of arrays (False) or DataFrames when pandas is installed
    (None). Options: data, cases (for ``summary``)."""
    return Store(path, frame=frame, **options)


class Signal:
    """One signal of one case of a store: ``values`` [variant x time] (one
    row per variant of the case, ``variant`` gives each row's index; NaN
    where nothing is stored yet), ``time`` [s], ``unit``."""

    def __init__(self, raw, case, name):
        self.case, self.name = case, name
        self.values = raw["values"]
        self.unit = raw["unit"]
        self.time = raw["time"]
        self.variant = raw["variant"]

    def __array__(self, dtype=None):
        return self.values if dtype is None else self.values.astype(dtype)

    @property
    def shape(self):
        return self.values.shape

    def __repr__(self):
        return f"<sixdof.Signal {self.case} {self.name} [{self.unit}]: {self.values.shape[0]} variants x {self.values.shape[1]} times>"


class Store:
    """A batch store. Every read opens the file afresh, so a store that
    another process is filling (or resuming) shows what it holds now.

    report: what ``sweep``/``mc`` returned for the run that made it (dict:
    variants, ran, ok, failed, in_lane_packs, wall_s [s], store,
    summary_csv, stats_csv), None for ``open_store``.
    """

    def __init__(self, path, report=None, frame=None, **options):
        self.path = os.fspath(path)
        self.report = report
        self._frame = frame
        unknown = sorted(set(options) - {"data", "cases"})
        if unknown:
            raise ValueError(f"open_store: unknown option(s) {', '.join(map(repr, unknown))} (options: frame, data, cases)")
        self._options = options
        _sixdof.store_info(self.path)  # the store must open: StoreError naming it now, not later

    def _info(self):
        return _sixdof.store_info(self.path)

    @property
    def complete(self):
        """True once the batch finished (the store is assembled)."""
        return self._info()["complete"]

    @property
    def spec_toml(self):
        """The spec text the store was made from."""
        return self._info()["spec_toml"]

    @property
    def cases(self):
        return self._info()["cases"]

    @property
    def dispersion_parameters(self):
        return self._info()["dispersion_parameters"]

    @property
    def variants(self):
        """The variant table: per variant its case, integrator, step_s [s],
        atmosphere, gravity_direction, constants, recording_lag_frames,
        sample (-1: not Monte-Carlo), status ("pending", "ok", "failed"),
        message and, per dispersed parameter P, ``dispersed/P`` (the delta)
        and ``nominal/P`` (what it is added to), in P's unit."""
        return _table(self._info()["variants"], self._frame)

    def signals(self, case):
        """The signals stored for a case: dict name -> unit."""
        c = _sixdof.store_case(self.path, case)
        return dict(zip(c["signals"], c["units"]))

    def signal(self, case, name):
        """``Signal``: the [variant x time] values of one signal of a case,
        with its unit and record times."""
        return Signal(_sixdof.store_signal(self.path, case, name), case, name)

    def history(self, variant):
        """One variant's recorded history as a ``Result`` (``sixdof export``)."""
        return Result(_sixdof.store_history(self.path, int(variant)), case=f"variant {variant}")

    def stats(self):
        """Monte-Carlo statistics per grid point, signal and record time:
        samples, mean, std (sample standard deviation) and the 1/50/99
        percentiles, in the signal's unit (the table of ``<store>.stats.csv``,
        computed from the store as it is now)."""
        return _from_csv(_sixdof.store_stats_csv(self.path), self._frame)

    def summary(self):
        """Per variant the final state and the deviation from the NESC family
        (the table of ``<store>.summary.csv``)."""
        return _from_csv(_sixdof.store_summary_csv(self.path, **self._options), self._frame)

    def __repr__(self):
        return f"<sixdof.Store {self.path}>"
