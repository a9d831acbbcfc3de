// Attribution of inter-tool differences (`sixdof explain`, docs/explain.md).
//
// For one check case: run sixdof's baseline B and a set of implementation
// choices around it (atmosphere tables, gravity direction, gravitation
// without J2, the workbook's constants, recording lag, integrator and step,
// trim definition), then for every published SIM and signal find the choice
// or combination of choices c whose change delta_c = run_c - B best
// reproduces the SIM's deviation d = SIM - B:
//   residual            = RMS(d - delta_c)          [unit of the signal]
//   fraction_explained  = 1 - residual / RMS(d)     (signed; 1 = all of it)
// A deviation at the level of the SIM file's printed precision is reported
// as "no significant difference", never attributed.
//
// Units: every deviation and residual is in the unit of the signal as its
// NESC name says (ft, deg, slug_ft3, ...); times in seconds; angles are
// differenced modulo one turn (reference::difference).
#pragma once
#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/recording/time_history.hpp"
#include "core/scenario/simulation.hpp"

namespace sixdof::sweeps {

// One implementation choice, applied on top of the baseline's scenario and
// settings. `apply` returns false when the choice cannot be combined with
// what is already applied (a lag that is not a whole number of steps).
struct Choice {
  std::string factor;  // "atmosphere", "gravity", "constants", "lag", "integrator", "trim": one choice per factor
  std::string key;     // the CLI option that reproduces it, e.g. "--atmosphere table-1000m"
  std::string words;   // for a reader, e.g. "atmosphere table, 1000 m breakpoints"
  std::function<bool(Scenario&, RunSettings&)> apply;
};

// The choices swept around `baseline` for this scenario (trim definitions
// only for aircraft cases; the baseline's own value of a factor is left out).
// `baseline.step_s` must be the resolved step (step_from_scenario = false).
std::vector<Choice> candidate_choices(const Scenario& scenario, const RunSettings& baseline);

// ---- the arithmetic (closed form, tests/explain) ---------------------------

struct Attribution {
  double rms_deviation = 0.0;       // RMS(d)
  double residual = 0.0;            // RMS(d - delta)
  double fraction_explained = 0.0;  // 1 - residual / RMS(d); NaN when RMS(d) = 0
};
// d and delta of equal length (std::invalid_argument otherwise); empty -> all NaN.
Attribution attribute(std::span<const double> d, std::span<const double> delta);

// RMS over the samples of one unit in the last printed digit, with the
// printed precision P taken as the most significant digits any sample of the
// column shows in its shortest round-trip form (the files were written with
// a fixed number of digits; trailing zeros are not printed). A value
// m * 10^e printed with P digits has quantum 10^(e - P + 1).
double print_quantum_rms(std::span<const double> values);

// ---- per case ---------------------------------------------------------------

struct SignalExplanation {
  std::string signal, unit;
  bool significant = false;         // RMS(d) > noise_floor
  double rms_deviation = 0.0;       // RMS(SIM - B) over the aligned samples
  double noise_floor = 0.0;         // max(print quantum RMS, 1e-9 max|x| + 1e-12)
  std::vector<std::size_t> choice;  // candidate indices of the best combination found (empty: none tried)
  bool named = false;               // the combination passes the naming rule (docs/explain.md)
  std::string explanation;          // words; "no significant difference", "not explained ..." otherwise
  double fraction_explained = 0.0;  // signed, of the best combination found; NaN when not significant
  double residual = 0.0;            // RMS(d - delta) of that combination; RMS(d) when not significant
  std::vector<double> time_s, deviation, explained;  // d(t) and delta_c(t) on the aligned samples
};

struct SimExplanation {
  std::string sim;                        // "01".."06"
  std::vector<SignalExplanation> signals; // signals both the SIM and sixdof record
  std::string summary;                    // the named explanations with their signal counts
  std::size_t significant_signals = 0;
  // Over the significant signals: with r_k = residual_k / RMS(d_k) for a
  // named signal and 1 otherwise, residual = sqrt(mean r_k^2) (dimensionless)
  // and fraction_explained = 1 - residual. NaN without a significant signal.
  double fraction_explained = 0.0, residual = 0.0;
};

struct CaseExplanation {
  std::string case_id;
  bool explained = false;      // false: skipped, `note` says why
  std::string note;
  std::string baseline;        // describe() of the baseline settings
  std::vector<std::string> choice_words;  // the candidates tried, in index order
  std::vector<SimExplanation> sims;
  std::size_t runs = 0;        // simulations run (baseline + singles + combinations)
  double wall_s = 0.0;
};

struct ExplainOptions {
  // A combination is named when it removes at least this fraction of RMS(d).
  double name_fraction = 0.5;
  // SIM level: a further choice joins the SIM's combination when it lowers
  // the mean of (residual_k / RMS(d_k))^2 over the n significant signals by
  // at least min_signals_gain / n: it removes at least the equivalent of one
  // whole signal's deviation.
  double min_signals_gain = 1.0;
  // Signal level: a recording lag joins the SIM's combination for one signal
  // when it removes at least this fraction of RMS(d) more, and more than the
  // noise floor.
  double lag_gain = 0.1;
  std::size_t max_choices = 3;
};

// Runs the baseline (sixdof's defaults: RK4 at the case's step, US 1976
// equations, full J2 gravity vector, SI constants, hold-local-level trim, no
// lag), every candidate choice and the greedy combinations (in parallel,
// oneTBB) and attributes every SIM's deviation. A failed baseline (model
// file, trim, numerics) gives explained = false with the reason as the note;
// a failed or non-combinable candidate run is left out of the attribution.
CaseExplanation explain_case(const Scenario& scenario, const std::vector<std::pair<std::string, TimeHistory>>& sims,
                             const std::filesystem::path& data_dir, const ExplainOptions& options = {});

// A case that is not attributed (no reference data, a single tool's end
// states, not runnable): one row with the reason.
CaseExplanation skipped_case(const std::string& case_id, const std::string& note);

// case,sim,signal,explanation,fraction_explained,residual (docs/explain.md):
// per case and SIM one row with signal "all" (the summary), then one row per
// signal; a skipped case gets one row with sim "-" and the reason.
// fraction_explained is clamped at 0 (the signed value is in explain.h5) and
// empty when there is no significant difference; fields with a comma or
// quote are quoted (RFC 4180); numbers in shortest round-trip form.
void write_explain_csv(std::ostream& out, const std::vector<CaseExplanation>& cases);

// One row of explain.csv as read back (`sixdof report` shows them): text
// fields as written, the numbers as their text (empty when undefined).
struct ExplanationRow {
  std::string case_id, sim, signal, explanation, fraction_explained, residual;
};
inline constexpr const char* kExplainCsvHeader = "case,sim,signal,explanation,fraction_explained,residual";
// Reads a file written by write_explain_csv; throws std::invalid_argument
// naming the file and line for a missing file, another header or a row that
// does not have six fields.
std::vector<ExplanationRow> read_explain_csv(const std::filesystem::path& file);

}  // namespace sixdof::sweeps
