// _sixdof: the C++ library as the `sixdof` Python package sees it
// (python/sixdof/__init__.py wraps it; docs/python.md). Thin on purpose:
// every function calls what the CLI's command calls (cli/), returns plain
// values (str, float, lists, dicts, NumPy arrays) and leaves the Python
// shapes (Result, Store, DataFrame) to the Python layer.
//
// The GIL is released around every call into the library, so runs in
// Python threads proceed in parallel. Library errors become the exception
// classes registered below, with the message the CLI prints after
// "sixdof: error: ".
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "batch/batch_runner.hpp"
#include "batch/batch_store.hpp"
#include "batch/case_runner.hpp"
#include "core/scenario/flight_kind.hpp"
#include "core/scenario/initial_report.hpp"
#include "core/scenario/run.hpp"
#include "io/atomic_file.hpp"
#include "outputs/initial_conditions_writer.hpp"
#include "reference/catalog.hpp"
#include "reference/comparison.hpp"
#include "reference/data_dir.hpp"
#include "reference/initial_state_reader.hpp"
#include "reference/nearest_name.hpp"
#include "reference/nesc_csv.hpp"
#include "reference/tool_results.hpp"
#include "sweeps/grid_axes.hpp"
#include "sweeps/variant_options.hpp"
#include "sweeps/variant_spec.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace sixdof;

namespace {

// What messages call a spec given as a Python dict (python/sixdof/_spec.py
// writes it as TOML text; its line numbers are that text's).
constexpr const char* kDictSpecLabel = "<dict spec>";

// ---- keyword options ------------------------------------------------------

// The keyword arguments of one call, taken by name; whatever is left at the
// end is an unknown option (ValueError naming it and the nearest valid one,
// as the CLI names an unknown --option).
class Options {
 public:
  Options(std::string function, py::dict kwargs) : function_(std::move(function)), kwargs_(std::move(kwargs)) {}

  std::optional<py::object> take(const std::string& name) {
    known_.push_back(name);
    if (!kwargs_.contains(name)) return std::nullopt;
    py::object v = kwargs_[py::str(name)];
    taken_.push_back(name);
    if (v.is_none()) return std::nullopt;  // None: the default, as an option not given
    return v;
  }
  // A str or an os.PathLike (paths), never a number or a list.
  std::optional<std::string> text(const std::string& name) {
    const auto v = take(name);
    if (!v) return std::nullopt;
    if (py::isinstance<py::str>(*v)) return v->cast<std::string>();
    if (py::hasattr(*v, "__fspath__")) return py::module_::import("os").attr("fspath")(*v).cast<std::string>();
    throw py::type_error(function_ + ": option '" + name + "' must be a str, not " +
                         std::string(py::str(v->get_type().attr("__name__"))));
  }
  std::optional<long> integer(const std::string& name) {
    const auto v = take(name);
    if (!v) return std::nullopt;
    if (py::isinstance<py::bool_>(*v) || !py::isinstance(*v, py::module_::import("numbers").attr("Integral")))
      throw py::type_error(function_ + ": option '" + name + "' must be an integer");
    return v->cast<long>();
  }
  bool flag(const std::string& name) {
    const auto v = take(name);
    if (!v) return false;
    if (!py::isinstance<py::bool_>(*v)) throw py::type_error(function_ + ": option '" + name + "' must be True or False");
    return v->cast<bool>();
  }

  const std::string& function() const { return function_; }

  // Unknown options: one ValueError naming every one of them.
  void finish() const {
    std::vector<std::string> unknown;
    for (const auto& item : kwargs_) {
      const std::string k = py::str(item.first);
      if (std::find(taken_.begin(), taken_.end(), k) == taken_.end()) unknown.push_back(k);
    }
    if (unknown.empty()) return;
    std::string all, message;
    for (const std::string& k : known_) all += (all.empty() ? "" : ", ") + k;
    for (const std::string& k : unknown)
      message += std::string(message.empty() ? "" : "; ") + "unknown option '" + k + "'" +
                 reference::did_you_mean(k, known_);
    throw py::value_error(function_ + ": " + message + " (options: " + all + ")");
  }

 private:
  std::string function_;
  py::dict kwargs_;
  std::vector<std::string> known_, taken_;
};

// Where the data and the catalog are: data=, cases= (the CLI's --data,
// --cases), else $SIXDOF_DATA / $SIXDOF_CASES, else the build's defaults.
struct Place {
  std::optional<std::string> data, cases;
  explicit Place(Options& o) : data(o.text("data")), cases(o.text("cases")) {}
  reference::Catalog catalog() const {
    return reference::Catalog::load(reference::resolve_cases_dir(cases, SIXDOF_CASES_DIR));
  }
  fs::path data_dir() const { return reference::resolve_data_dir(data, SIXDOF_DEFAULT_DATA_DIR); }
};

// The CLI's run options (--integrator, --step, ...): one keyword per grid
// axis that has a run option, named by the axis's key (integrator, step_s,
// atmosphere, ...: sweeps/grid_axes.hpp), plus stop_outside_tables.
struct RunChoice {
  sweeps::GridPoint grid;
  bool stop_outside_tables = false;
  RunSettings settings() const { return sweeps::run_settings(grid, stop_outside_tables); }
  // An option the case's kind does not use is refused, as the CLI refuses
  // it for a case it names ("--trim-definition X: why"), named by keyword.
  void refuse_unhonoured(const Scenario& s) const {
    for (const sweeps::GridAxis& axis : sweeps::kGridAxes) {
      if (!axis.run_option) continue;
      const std::string why = sweeps::unhonoured(s, axis, grid[axis.id]);
      if (!why.empty()) throw std::invalid_argument(std::string(axis.key) + " " + grid[axis.id] + ": " + why);
    }
  }
};

RunChoice run_choice(Options& o) {
  RunChoice r;
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes) {
    if (!axis.run_option) continue;
    const auto v = o.take(axis.key);
    if (!v) continue;
    std::string text;
    if (py::isinstance<py::str>(*v)) {
      text = v->cast<std::string>();
    } else if (!py::isinstance<py::bool_>(*v) && py::isinstance(*v, py::module_::import("numbers").attr("Real"))) {
      text = sweeps::grid_number_text(v->cast<double>());  // step_s=0.01, control_law=0.02, ...
    } else {
      throw py::type_error(std::string("option '") + axis.key + "' must be a str or a number");
    }
    try {
      r.grid[axis.id] = sweeps::canonical_value(axis, text);  // the CLI's check of --integrator, --step, ...
    } catch (const std::invalid_argument& e) {
      // Named as the CLI names it ("run: --step: step '-1': must be ..."), by the keyword.
      throw std::invalid_argument(o.function() + ": " + axis.key + ": " + e.what());
    }
  }
  r.stop_outside_tables = o.flag("stop_outside_tables");
  return r;
}

// The choices as run: each run axis's value (the text the CLI takes), the
// step resolved to the case's own when not given [s].
py::dict settings_dict(const RunChoice& r, const Scenario& s, const RunSettings& requested) {
  py::dict d;
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes)
    if (axis.run_option) d[axis.key] = r.grid[axis.id];
  d["step_s"] = resolved_settings(s, requested).step_s;
  d["stop_outside_tables"] = r.stop_outside_tables;
  d["description"] = sweeps::describe(requested);
  return d;
}

// ---- values ----------------------------------------------------------------

py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::array_t<double> matrix(const std::vector<double>& v, std::size_t rows, std::size_t cols) {
  py::array_t<double> a({rows, cols});
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// A recorded history: names, units, time [s] and one array per signal.
py::dict history_dict(const TimeHistory& h) {
  py::dict d;
  d["names"] = h.names;
  d["units"] = h.units;
  d["time"] = array(h.time_s);
  py::list columns;
  for (const std::vector<double>& c : h.columns) columns.append(array(c));
  d["columns"] = columns;
  return d;
}

TimeHistory history_from(const py::dict& d) {
  TimeHistory h;
  h.names = d["names"].cast<std::vector<std::string>>();
  h.units = d["units"].cast<std::vector<std::string>>();
  h.time_s = d["time"].cast<std::vector<double>>();
  for (const py::handle c : d["columns"]) h.columns.push_back(c.cast<std::vector<double>>());
  return h;
}

// CLOCK_MONOTONIC, the clock of Python's time.monotonic(): when the library
// call started and ended, GIL released in between (tests/python: overlap).
double monotonic_s() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// ---- the functions ---------------------------------------------------------

py::list cases(py::kwargs kwargs) {
  Options o("cases", kwargs);
  const Place place(o);
  o.finish();
  const reference::Catalog catalog = place.catalog();
  py::list out;
  for (const Scenario& s : catalog.all()) {
    py::dict d;
    d["id"] = s.id;
    d["title"] = s.title;
    d["kind"] = std::string(kind_name(s.kind));
    d["verifies"] = s.verifies;
    d["runnable"] = s.runnable;
    d["not_runnable_reason"] = s.not_runnable_reason;
    out.append(d);
  }
  return out;
}

// A case as a run of it starts, checked in the CLI's order (catalog, case,
// data directory, settings, options the case does not use).
struct CaseSetup {
  reference::Catalog catalog;
  Scenario scenario;
  fs::path data_dir;
  RunSettings settings;
};

CaseSetup setup_case(const Place& place, const RunChoice& choice, const std::string& case_id) {
  CaseSetup c{place.catalog(), {}, {}, {}};
  c.scenario = c.catalog.find_runnable(case_id);
  c.data_dir = place.data_dir();
  c.settings = choice.settings();
  choice.refuse_unhonoured(c.scenario);
  return c;
}

py::dict run(const std::string& case_id, py::kwargs kwargs) {
  Options o("run", kwargs);
  const Place place(o);
  const RunChoice choice = run_choice(o);
  const std::optional<std::string> ic_file = o.text("ic");
  o.finish();
  batch::CaseRun run;
  std::string ic_json, ic_error;
  double started = 0.0, finished = 0.0;
  std::optional<CaseSetup> c;
  {
    py::gil_scoped_release release;
    started = monotonic_s();
    c = setup_case(place, choice, case_id);
    Scenario& scenario = c->scenario;
    const fs::path& data_dir = c->data_dir;
    // run --ic: start from the exact state of an initial-conditions file.
    if (ic_file) scenario.given_initial = reference::read_initial_state_file(*ic_file, scenario);
    run = batch::run_case(scenario, c->settings, data_dir);  // what `sixdof run` runs for each case
    try {
      ic_json = initial_conditions_text(initial_state_report(scenario, run.settings, data_dir),
                                        InitialConditionsFormat::Json);
    } catch (const std::exception& e) {
      ic_error = e.what();  // a failing trim fails the run the same way (its status says so)
    }
    finished = monotonic_s();
  }
  py::dict d = history_dict(run.result.history);
  d["case"] = case_id;
  d["ok"] = run.result.ok;
  d["status"] = run.result.status;
  d["settings"] = settings_dict(choice, c->scenario, run.settings);
  d["initial_conditions_json"] = ic_json;
  d["initial_conditions_error"] = ic_error;
  d["interval"] = py::make_tuple(started, finished);
  return d;
}

py::dict ic(const std::string& case_id, py::kwargs kwargs) {
  Options o("ic", kwargs);
  const Place place(o);
  const RunChoice choice = run_choice(o);
  const std::optional<std::string> spec_file = o.text("spec_file");
  const std::optional<std::string> spec_text = o.text("spec_text");
  const std::optional<long> sample = o.integer("sample");
  const std::optional<long> variant = o.integer("variant");
  const std::string format = o.text("format").value_or("json");
  o.finish();
  if ((sample || variant) && !spec_file && !spec_text)
    throw std::invalid_argument("ic: sample and variant select a variant of a spec: give spec=");
  if (variant && *variant < 0) throw std::invalid_argument("ic: variant must be >= 0");
  py::gil_scoped_release release;
  const InitialConditionsFormat f = initial_conditions_format_from_name(format);
  CaseSetup c = setup_case(place, choice, case_id);
  const reference::Catalog& catalog = c.catalog;
  const fs::path& data_dir = c.data_dir;
  Scenario& scenario = c.scenario;
  RunSettings& settings = c.settings;
  std::string note;
  if (spec_file || spec_text) {
    // The variant exactly as a batch of this spec runs it (same draws), as `sixdof ic --spec`.
    const std::string label = spec_file.value_or(kDictSpecLabel);
    const sweeps::VariantSpec spec = spec_file ? sweeps::read_variant_spec(*spec_file, catalog, data_dir)
                                               : sweeps::read_variant_spec_text(label, *spec_text, catalog, data_dir);
    const std::optional<std::size_t> index =
        variant ? std::optional<std::size_t>(static_cast<std::size_t>(*variant)) : std::nullopt;
    const sweeps::Variant chosen = sweeps::select_variant(spec, label, case_id, sample, index);
    std::tie(scenario, settings) = sweeps::materialize(spec, chosen, catalog.find(chosen.case_id), data_dir);
    for (const std::string& n : sweeps::beyond_initial_state(spec, chosen))
      note += (note.empty() ? label + ": variant " + std::to_string(chosen.index) + " also changes " : ", ") + n;
    if (!note.empty()) note += ", which an initial-state file does not carry";
  }
  const std::string text = initial_conditions_text(initial_state_report(scenario, settings, data_dir), f);
  py::gil_scoped_acquire acquire;
  py::dict d;
  d["text"] = text;
  d["note"] = note;
  return d;
}

py::dict signal_record(const reference::SignalComparison& s) {
  py::dict d;
  d["signal"] = s.signal;
  d["unit"] = s.unit;
  d["verdict"] = std::string(reference::to_string(s.verdict));
  d["family_spread"] = s.family_spread;
  d["floor"] = s.floor;
  d["tolerance"] = s.tolerance;
  d["nearest_sim"] = s.nearest_sim;
  d["nearest_dev"] = s.nearest_dev;
  d["t_at_spread_s"] = s.t_at_spread;
  d["spread_pair"] = s.spread_pair;
  d["grid_points"] = s.grid_points;
  d["uncovered"] = s.uncovered;
  py::list sims;
  for (const reference::SimDeviation& m : s.sims) {
    py::dict e;
    e["sim"] = m.sim;
    e["max_abs_dev"] = m.max_abs_dev;
    e["t_at_max_s"] = m.t_at_max;
    e["agreeing"] = m.agreeing;
    e["dev_from_median"] = m.dev_from_median;
    sims.append(e);
  }
  d["sims"] = sims;
  return d;
}

// `history` is a run's (history_dict) or None with `results_file`: another
// tool's NESC-format CSV, as `sixdof compare --results` reads it.
py::dict compare(const std::string& case_id, std::optional<py::dict> history, py::kwargs kwargs) {
  Options o("compare", kwargs);
  const Place place(o);
  const std::optional<std::string> results_file = o.text("results_file");
  o.finish();
  std::optional<TimeHistory> ours;
  if (history) ours = history_from(*history);
  reference::CaseComparison cmp;
  std::vector<std::string> notes;
  {
    py::gil_scoped_release release;
    const reference::Catalog catalog = place.catalog();
    const fs::path data_dir = place.data_dir();
    const Scenario& s = catalog.find(case_id);
    const auto sims = s.nesc_folder ? reference::load_reference_sims(data_dir, *s.nesc_folder)
                                    : std::vector<std::pair<std::string, TimeHistory>>{};
    if (!ours) {
      reference::ToolResults r = reference::read_tool_results(s.id, *results_file, sims);
      for (const reference::ColumnUse& u : r.unused())
        notes.push_back(r.file.string() + ": column '" + u.column + "' not used: " + u.reason);
      ours = std::move(r.history);
    }
    cmp = reference::compare_case(case_id, *ours, sims);
  }
  py::list signals;
  for (const reference::SignalComparison& s : cmp.signals) signals.append(signal_record(s));
  py::dict d;
  d["case"] = cmp.case_id;
  d["has_reference"] = cmp.has_reference;
  d["sims"] = cmp.sim_ids;
  d["signals"] = signals;
  d["notes"] = notes;
  return d;
}

// sweep / mc: runs in a thread of its own while this one, GIL released,
// looks for Ctrl-C (PyErr_CheckSignals runs Python's SIGINT handler, which
// raises KeyboardInterrupt) every 50 ms; then the batch is cancelled
// (BatchOptions::cancel), the chunks running are stored, and the
// KeyboardInterrupt goes on with a note saying how to resume.
py::dict run_batch(const std::string& command, std::optional<std::string> spec_file,
                   std::optional<std::string> spec_text, const std::string& out, py::kwargs kwargs) {
  Options o(command, kwargs);
  const Place place(o);
  batch::BatchOptions options;
  options.threads = static_cast<int>(o.integer("threads").value_or(0));
  options.resume = o.flag("resume");
  options.force = o.flag("force");
  if (o.flag("no_lanes")) options.lanes = 1;
  if (command == "mc") options.sample = o.integer("sample");
  options.quiet = !o.flag("progress");  // the CLI's progress display, on stderr
  o.finish();
  if (options.threads < 0) throw std::invalid_argument(command + ": threads must be >= 0");
  options.sixdof_version = SIXDOF_VERSION;
  options.git_revision = SIXDOF_GIT_REVISION;
  std::atomic<bool> cancel{false};
  options.cancel = &cancel;
  bool interrupted = false;
  std::future<batch::BatchReport> done;
  {
    py::gil_scoped_release release;
    done = std::async(std::launch::async, [&] {
      const reference::Catalog catalog = place.catalog();
      const fs::path data_dir = place.data_dir();
      const sweeps::VariantSpec spec =
          spec_file ? sweeps::read_variant_spec(*spec_file, catalog, data_dir)
                    : sweeps::read_variant_spec_text(kDictSpecLabel, *spec_text, catalog, data_dir);
      batch::require_batch_kind(spec, command);
      return batch::run_batch(spec, catalog, data_dir, out, options);
    });
    while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {  // the KeyboardInterrupt is now this thread's pending error
        interrupted = true;
        cancel = true;
        break;
      }
    }
    done.wait();
  }
  if (interrupted) {
    py::error_already_set e;  // takes the pending KeyboardInterrupt
    try {
      done.get();
    } catch (const batch::BatchCancelled& c) {
      e.value().attr("add_note")(std::string("sixdof: ") + c.what() + " (resume=True)");
    } catch (...) {
      // The batch ended otherwise (finished, or failed) as the interrupt came: the interrupt still wins.
    }
    throw e;
  }
  const batch::BatchReport r = done.get();
  py::dict d;
  d["variants"] = r.variants;
  d["ran"] = r.ran;
  d["ok"] = r.ok;
  d["failed"] = r.failed;
  d["in_lane_packs"] = r.in_lane_packs;
  d["wall_s"] = r.wall_s;
  d["store"] = r.store.string();
  d["summary_csv"] = r.summary_csv.string();
  d["stats_csv"] = r.stats_csv.string();
  return d;
}

// ---- stores ----------------------------------------------------------------

// Each call opens the store afresh: a store that a batch is still filling
// shows what its journal holds at that moment.
py::dict store_info(const std::string& path) {
  std::optional<batch::StoreReader> r;
  std::vector<batch::StoredVariant> variants;
  std::vector<std::string> params, ids;
  {
    py::gil_scoped_release release;
    r.emplace(path);
    variants = r->variants();
    params = r->dispersion_parameters();
    ids = r->case_ids();
  }
  // One column per grid axis, typed as the store's variant table types it.
  py::dict table;
  const std::size_t n = variants.size();
  py::list case_id, status, message;
  std::vector<long> sample(n);
  for (std::size_t i = 0; i < n; ++i) {
    case_id.append(variants[i].row.case_id);
    sample[i] = variants[i].row.sample;
    status.append(batch::to_string(variants[i].status));
    message.append(variants[i].message);
  }
  table["case"] = case_id;
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes) {
    const auto text = [&](std::size_t i) -> const std::string& { return variants[i].row.grid[axis.id]; };
    if (axis.column == sweeps::GridColumn::Text) {
      py::list values;
      for (std::size_t i = 0; i < n; ++i) values.append(text(i));
      table[axis.key] = values;
    } else if (axis.column == sweeps::GridColumn::Float64) {
      std::vector<double> values(n);
      for (std::size_t i = 0; i < n; ++i) values[i] = std::strtod(text(i).c_str(), nullptr);  // shortest round trip: exact
      table[axis.key] = array(values);
    } else {
      std::vector<long> values(n);
      for (std::size_t i = 0; i < n; ++i) values[i] = std::strtol(text(i).c_str(), nullptr, 10);
      table[axis.key] = py::array_t<long>(n, values.data());
    }
  }
  table["sample"] = py::array_t<long>(n, sample.data());
  table["status"] = status;
  table["message"] = message;
  for (std::size_t j = 0; j < params.size(); ++j) {
    std::vector<double> dispersed(n), nominal(n);
    for (std::size_t i = 0; i < n; ++i) {
      const sweeps::Variant& v = variants[i].row;
      dispersed[i] = j < v.deltas.size() ? v.deltas[j] : std::numeric_limits<double>::quiet_NaN();
      nominal[i] = j < v.nominals.size() ? v.nominals[j] : std::numeric_limits<double>::quiet_NaN();
    }
    table[py::str("dispersed/" + params[j])] = array(dispersed);
    table[py::str("nominal/" + params[j])] = array(nominal);
  }
  py::dict d;
  d["complete"] = r->complete();
  d["spec_toml"] = r->spec_toml();
  d["cases"] = ids;
  d["dispersion_parameters"] = params;
  d["variants"] = table;
  return d;
}

py::dict store_signal(const std::string& path, const std::string& case_id, const std::string& name) {
  std::vector<double> values;
  batch::CaseRows rows;
  {
    py::gil_scoped_release release;
    const batch::StoreReader r(path);
    rows = r.case_rows(case_id);
    values = r.signal(case_id, name);
  }
  const auto at = std::find(rows.layout.signals.begin(), rows.layout.signals.end(), name);
  py::dict d;
  d["values"] = matrix(values, rows.variant_of_row.size(), rows.layout.time_s.size());
  d["unit"] = at == rows.layout.signals.end() ? std::string() : rows.layout.units[at - rows.layout.signals.begin()];
  d["time"] = array(rows.layout.time_s);
  d["variant"] = py::array_t<std::int64_t>(rows.variant_of_row.size(), rows.variant_of_row.data());
  return d;
}

py::dict store_case(const std::string& path, const std::string& case_id) {
  batch::CaseRows rows;
  {
    py::gil_scoped_release release;
    rows = batch::StoreReader(path).case_rows(case_id);
  }
  py::dict d;
  d["signals"] = rows.layout.signals;
  d["units"] = rows.layout.units;
  d["time"] = array(rows.layout.time_s);
  d["variant"] = py::array_t<std::int64_t>(rows.variant_of_row.size(), rows.variant_of_row.data());
  return d;
}

py::dict store_history(const std::string& path, std::size_t variant) {
  TimeHistory h;
  {
    py::gil_scoped_release release;
    h = batch::read_variant_history(path, variant);
  }
  return history_dict(h);
}

// The CSV texts `sixdof mc` / `sweep` write next to the store, computed
// from the store as it is now.
std::string store_stats_csv(const std::string& path) {
  py::gil_scoped_release release;
  const batch::StoreReader r(path);
  return batch::monte_carlo_statistics_csv(r, nullptr);
}

std::string store_summary_csv(const std::string& path, py::kwargs kwargs) {
  Options o("summary", kwargs);
  const Place place(o);
  o.finish();
  py::gil_scoped_release release;
  const batch::StoreReader r(path);
  return batch::variant_summary_csv(r, place.data_dir(), place.catalog(), nullptr);
}

}  // namespace

PYBIND11_MODULE(_sixdof, m) {
  m.doc() = "sixdof's C++ library (use the `sixdof` package, not this module)";
  m.attr("version") = SIXDOF_VERSION;
  m.attr("git_revision") = SIXDOF_GIT_REVISION;
  m.attr("dict_spec_label") = kDictSpecLabel;

  // sixdof.Error and its kinds: the library's error types, each also the
  // builtin it is a kind of (an unknown case is a ValueError, a store that
  // cannot be read an OSError).
  static py::exception<std::exception> error(m, "Error", PyExc_Exception);
  error.attr("__module__") = "sixdof";  // as the package shows it (sixdof.Error)
  auto kind = [&](const char* name, PyObject* builtin) {
    py::tuple bases = py::make_tuple(error, py::handle(builtin));
    return py::reinterpret_steal<py::object>(
        PyErr_NewException(("sixdof." + std::string(name)).c_str(), bases.ptr(), nullptr));
  };
  static py::object input_error = kind("InputError", PyExc_ValueError);
  static py::object scenario_error = kind("ScenarioError", PyExc_ValueError);
  static py::object spec_error = kind("SpecError", PyExc_ValueError);
  static py::object data_dir_error = kind("DataDirError", PyExc_FileNotFoundError);
  static py::object store_error = kind("StoreError", PyExc_OSError);
  static py::object io_error = kind("IoError", PyExc_OSError);
  m.attr("InputError") = input_error;
  m.attr("ScenarioError") = scenario_error;
  m.attr("SpecError") = spec_error;
  m.attr("DataDirError") = data_dir_error;
  m.attr("StoreError") = store_error;
  m.attr("IoError") = io_error;
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](const py::object& type, const std::exception& e) { PyErr_SetString(type.ptr(), e.what()); };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;  // a Python exception on its way (pybind11 restores it)
    } catch (const py::builtin_exception&) {
      throw;  // py::value_error, py::type_error: pybind11's own translation
    } catch (const sweeps::SpecError& e) {
      raise(spec_error, e);
    } catch (const reference::ScenarioError& e) {
      raise(scenario_error, e);
    } catch (const reference::DataDirError& e) {
      raise(data_dir_error, e);
    } catch (const batch::StoreError& e) {
      raise(store_error, e);
    } catch (const io::IoError& e) {
      raise(io_error, e);
    } catch (const std::invalid_argument& e) {
      raise(input_error, e);
    } catch (const std::exception& e) {
      raise(error, e);
    }
  });

  m.def("cases", &cases);
  m.def("run", &run, py::arg("case"));
  m.def("ic", &ic, py::arg("case"));
  m.def("compare", &compare, py::arg("case"), py::arg("history"));
  m.def("run_batch", &run_batch, py::arg("command"), py::arg("spec_file"), py::arg("spec_text"), py::arg("out"));
  m.def("store_info", &store_info, py::arg("path"));
  m.def("store_signal", &store_signal, py::arg("path"), py::arg("case"), py::arg("name"));
  m.def("store_case", &store_case, py::arg("path"), py::arg("case"));
  m.def("store_history", &store_history, py::arg("path"), py::arg("variant"));
  m.def("store_stats_csv", &store_stats_csv, py::arg("path"));
  m.def("store_summary_csv", &store_summary_csv, py::arg("path"));
}
