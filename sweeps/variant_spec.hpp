// The variant spec: which cases, the cartesian grid of implementation
// choices, and the Monte-Carlo dispersions (docs/batch.md). Read from a TOML
// file or built from command-line options; expanded into a flat, ordered list
// of variants, each of which can be rebuilt alone from (spec, index).
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario/simulation.hpp"
#include "sweeps/grid_axes.hpp"
#include "sweeps/variant.hpp"

namespace sixdof::reference {
class Catalog;
}

namespace sixdof::sweeps {

struct SpecError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "si": exact SI conversions, omega 7.292115e-5 rad/s (what the NESC tools used).
// "spreadsheet": the workbook's 3.28084 ft/m for the Earth's size (radius and
// GM scaled by 3.28084 * 0.3048) and omega 0.004178073 deg/s (CASES.md §0).
enum class ConstantsSet { Si, Spreadsheet };
ConstantsSet parse_constants_set(const std::string& text);
std::string constants_set_name(ConstantsSet c);
void apply_constants_set(Scenario& scenario, ConstantsSet set);

struct Dispersion {
  enum class Kind { Normal, Uniform, TruncatedNormal };
  // A number of the case's scenario file by its TOML path, vector components
  // by axis name ("initial.euler_deg.pitch", "trim.altitude_msl_ft",
  // "propulsion.stage1_thrust_N", "environment.wind_ned_ft_s.E"), or a
  // constant of one of its DAVE-ML models ("aero.CD", "inertia.XMASS",
  // "prop.<varID>", "control.<varID>"). Deltas in the file's unit.
  std::string parameter;
  Kind kind = Kind::Normal;
  double sigma = 0.0;        // Normal, TruncatedNormal (in the parameter's unit)
  double low = 0.0, high = 0.0;  // Uniform bounds of the perturbation
  double limit_sigma = 3.0;  // TruncatedNormal: |delta| <= limit_sigma * sigma
};

struct VariantSpec {
  std::string name;
  std::string source_text;                 // the spec as given (stored with the results)
  std::vector<std::string> cases;          // case ids, expanded from "all"
  // The grid: the values of each axis of kGridAxes (grid_axes.hpp), as text;
  // an axis the spec does not name holds its default alone.
  std::array<std::vector<std::string>, kGridAxisCount> grid = default_grid();
  std::vector<std::string>& values(GridAxisId id) { return grid[static_cast<std::size_t>(id)]; }
  const std::vector<std::string>& values(GridAxisId id) const { return grid[static_cast<std::size_t>(id)]; }
  static std::array<std::vector<std::string>, kGridAxisCount> default_grid();
  ErrorControl error_control;
  // Top-level `stop_outside_tables = true`: RunSettings::stop_outside_tables for every variant.
  bool stop_outside_tables = false;
  // Top-level `record = [signal names]` and `record_interval_s`: what the
  // store keeps of each variant (empty / 0: every signal at the case's own
  // record interval). The interval must be a whole multiple of each case's.
  std::vector<std::string> record;
  double record_interval_s = 0.0;
  // Monte-Carlo: samples = 0 means no dispersion (one run per grid point).
  long samples = 0;
  std::uint64_t seed = 0;
  std::vector<Dispersion> dispersions;
};

// Reads a spec file; cases "all" means every runnable case of the catalog.
// Validated (validate) before it is returned.
VariantSpec read_variant_spec(const std::filesystem::path& file, const reference::Catalog& catalog,
                              const std::filesystem::path& data_dir);
// The same from text already read (the Python module's dict specs): as if
// `file` held it (messages name it; the name defaults to its stem).
VariantSpec read_variant_spec_text(const std::filesystem::path& file, std::string text,
                                   const reference::Catalog& catalog, const std::filesystem::path& data_dir);
// Checks every value of a spec, read or built in code (CLI options): each
// grid value is one the case's kind honours (flight_kind.hpp) and each
// dispersion names a number that the case's flight uses, a scenario number
// (Scenario::parameters) or a constant of one of its DAVE-ML models (read
// from <data_dir>/models to check the varID). SpecError naming the case and
// the parameter otherwise.
void validate(const VariantSpec& spec, const reference::Catalog& catalog, const std::filesystem::path& data_dir);

// Memory a batch holds per variant while it runs, whatever its histories
// (the expanded Variant, the store's row, status and message, the summary
// line): measured 2.0 kB from the peak memory of the case 9 Monte-Carlo at
// 10,000 and 100,000 samples (162 and 341 MB; docs/performance.md).
inline constexpr double kBytesPerVariant = 2000.0;
// Records of the case between two records the store keeps (spec.record_interval_s
// over the case's record interval); 0 when that is not a whole number.
std::size_t record_stride(const VariantSpec& spec, const Scenario& s);

// How many variants validate() accepts: a quarter of this machine's memory.
double max_variants_for_this_machine();

// Order: case, then the grid axes in kGridAxes' order, then the sample (the
// last varies fastest). Deterministic.
std::vector<Variant> expand(const VariantSpec& spec);

// The perturbation of dispersion j for a sample: a pure function of
// (seed, sample, j).
double draw_delta(const VariantSpec& spec, std::size_t j, long sample);

// The scenario and settings one variant runs with. Scenario numbers are
// applied by reading the case file again with the sample's values
// (reference::load_scenario_with); model constants (aero.X, inertia.X, ...)
// become DAVE-ML overrides of the nominal value read from the model file (so
// data_dir is needed).
std::pair<Scenario, RunSettings> materialize(const VariantSpec& spec, const Variant& v, const Scenario& nominal,
                                             const std::filesystem::path& data_dir);

// The dispersions of v (non-zero deltas) that an initial-state file
// (`sixdof ic`, `run --ic`) cannot carry: everything but the case's initial
// conditions (model constants, environment, trim point, propulsion, events,
// ...). Empty: the file reproduces the variant's run.
// The nominal value a dispersion's delta is added to, for one case: a
// scenario number in the case file's units, or a model constant as the case
// uses it (its override, else the DAVE-ML file's value); for a number the
// case inserts (a wind it lacks), the reader's default. NaN for a parameter
// the case does not know.
double nominal_value(const std::string& parameter, const Scenario& nominal, const std::filesystem::path& data_dir);

// The variant `sixdof ic --spec` shows: index `variant` when given, else
// Monte-Carlo sample `sample` (without: the first variant) of case_id; it
// must be of case_id. std::invalid_argument naming spec_label otherwise.
Variant select_variant(const VariantSpec& spec, const std::string& spec_label, const std::string& case_id,
                       std::optional<long> sample, std::optional<std::size_t> variant);

std::vector<std::string> beyond_initial_state(const VariantSpec& spec, const Variant& v);

}  // namespace sixdof::sweeps
