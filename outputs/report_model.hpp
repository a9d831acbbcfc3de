// What the HTML report says (docs/report.md), independent of how it is
// drawn (outputs/html_report.hpp) and of the command line (cli/): the
// overview, one section per case run, per sweep store and per Monte-Carlo
// store, and which signals are plotted or summarised in a line.
//
// Resolution: a signal is plotted only where the files resolve it. Its
// resolution floor is reference::resolution_floor(max |value|) = 1e-9 of its
// magnitude + 1e-12 (docs/comparison.md §4.5: the SIM files' print
// precision and double rounding over a run). A signal whose values (sixdof
// and every SIM pooled) spread by no more than that floor is constant to
// the files' resolution (latitude 1e-18 deg off the equator of case 9): one
// line, no plot. A signal that varies but whose every difference (each SIM
// and sixdof from the consensus; each sweep variant from the baseline) is
// within the floor gets its curves and a line instead of a difference plot.
#pragma once
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "batch/batch_store.hpp"
#include "core/recording/time_history.hpp"
#include "outputs/hdf5_store.hpp"
#include "outputs/html_report.hpp"
#include "reference/catalog.hpp"
#include "reference/comparison.hpp"
#include "sweeps/explain.hpp"

namespace sixdof::report {

struct CaseRun {  // one <case>.h5 of sixdof run -o DIR, or one variant of a check's check.h5
  std::string case_id;
  std::filesystem::path file;
  RootAttributes attributes;  // at least run_settings and status
  TimeHistory ours;
  std::optional<std::size_t> variant;  // its variant in `file` when that is a check store
};

// One line of a check's checks.csv (reference::write_independent_checks_csv,
// docs/comparison.md §10): a check with its verdict "pass" or "fail", an
// "error" line, or a "not checked" line naming an effect in `quantity`.
struct IndependentCheckRow {
  std::string case_id, check, quantity;
  double value = 0.0, tolerance = 0.0;  // NaN where the file has none
  std::string unit, verdict, tolerance_source, note;
};
// Throws std::invalid_argument naming the file (and line) for a file that is
// not one.
std::vector<IndependentCheckRow> read_checks_csv(const std::filesystem::path& csv);

struct ReportInputs {
  std::vector<CaseRun> cases;  // in catalog order
  std::vector<std::filesystem::path> stores;
  std::vector<sweeps::ExplanationRow> explanations;
  bool have_explanations = false;  // an explain table was given (even an empty one)
  std::vector<IndependentCheckRow> checks;  // the orbital cases' checks.csv
};

// Sorts the command line's inputs: a directory contributes every *.h5 (case
// file, check store or batch store), explain.csv and checks.csv in it; a .h5
// and a .csv are taken as they are (a check store, kind "check", as its
// cases, one per variant; a file named checks.csv as the independent checks). Throws std::invalid_argument naming the input that is none of these.
ReportInputs gather_report_inputs(const std::vector<std::string>& paths, const reference::Catalog& catalog);

struct ReportOptions {
  std::optional<std::filesystem::path> data_dir;  // NESC data; none: sixdof's runs only
  std::vector<std::string> signals;               // empty: the default selection
  std::size_t resamples = 200;                    // bootstrap resamples of the sensitivity bars
  std::filesystem::path out_dir;                  // where summaries missing beside a store are written
  std::string provenance;                         // "sixdof 1.0 (abc123)"
  std::optional<std::size_t> sweep_baseline;      // variant index; default: choose_baseline
};

Report build_report(const ReportInputs& inputs, const reference::Catalog& catalog, const ReportOptions& options);

// ---- the pieces, for tests ------------------------------------------------

// The signals plotted for a case (docs/report.md): `wanted` (or the default
// list) where recorded, plus the signal each distinct cause of the case's
// explanation rows explains best (at most four); a case recording none of
// the defaults gets its first six.
std::vector<std::string> plotted_signals(const std::vector<std::string>& available, const std::vector<std::string>& wanted,
                                         const std::vector<sweeps::ExplanationRow>& explanations,
                                         const std::string& case_id);

// The spread (max - min) of the finite values of some series against the
// resolution floor of their magnitude.
struct Resolution {
  double max_abs = 0.0, low = 0.0, high = 0.0, floor = 0.0;
  double spread() const { return high - low; }
  bool resolved() const { return spread() > floor; }
};
Resolution resolution_of(const std::vector<const std::vector<double>*>& series);
// Largest |d| of the differences, finite ones only (0 for none).
double max_abs(const std::vector<std::vector<double>>& differences);
// One line for a signal not plotted: "geodetic latitude [deg]: 0 to within
// the resolution floor 1e-12 deg (values spread by 2.1e-18)".
// The unit is the label's ("deg/s"), else `stored_unit`.
std::string unresolved_line(const std::string& signal, const std::string& stored_unit, const Resolution& r,
                            const std::string& whose);

struct OverviewRow {
  std::string case_id, title, sims;  // sims: "01–03, 05" or "none"
  bool has_reference = false;
  std::size_t inside = 0, outside = 0, no_family = 0;
  std::string worst_signal;          // "" without a tolerance anywhere
  double worst_ratio = 0.0;          // its deviation / tolerance
  std::string explanation;           // in words, "" without explanation rows
  // The independent checks (orbital cases, checks.csv): counts and the worst
  // check by value / tolerance.
  bool has_checks = false;
  std::size_t checks_passed = 0, checks_failed = 0;
  std::string worst_check;
  double worst_check_ratio = 0.0;
};
// Adds `case_id`'s rows of `checks` to its overview row.
void add_checks(OverviewRow& row, const std::vector<IndependentCheckRow>& checks);
OverviewRow overview_row(const reference::CaseComparison& cmp, const std::string& title,
                         const std::vector<sweeps::ExplanationRow>& explanations);
Table overview_table(const std::vector<OverviewRow>& rows);
// The case's explanation in words: per SIM its summary row (signal "all"),
// else each named cause once with the signal it explains best.
std::string explanation_in_words(const std::vector<sweeps::ExplanationRow>& rows, const std::string& case_id);

// ---- sweeps ---------------------------------------------------------------

// A variant's line of <store>.summary.csv (batch/batch_runner.hpp): the
// verdict counts and the worst signal, for grid variants of cases with NESC
// data (has_verdict false otherwise).
struct VariantVerdict {
  std::string status;
  bool has_verdict = false;
  std::size_t inside = 0, outside = 0;
  std::string worst_signal;
  double worst_ratio = 0.0;
};
// By variant index; columns found by their header names. Throws
// std::invalid_argument for a file without the variant and status columns.
std::map<std::size_t, VariantVerdict> read_variant_summary(const std::filesystem::path& csv);

// The grid settings a sweep varies, and those it keeps (listed once).
struct SweepAxes {
  std::vector<std::string> varied;                  // setting names ("integrator", "step [s]")
  std::vector<std::string> fixed;                   // the settings not varied and not at their default
  std::vector<std::string> fixed_values;            // the value of each fixed setting
  std::vector<std::vector<std::string>> values;     // per varied setting, its distinct values in order
};
SweepAxes sweep_axes(const std::vector<batch::VariantRow>& rows);
std::vector<std::string> grid_values(const batch::VariantRow& r);  // in the order of kGridSettings
extern const std::vector<std::string> kGridSettings;

// The baseline the sweep's deviations are taken from: the successful variant
// with the most signals inside the NESC family and the fewest outside (one
// the family accepts), then the most accurate integration (the highest
// integrator order, then the smallest step), then the smallest worst
// deviation / tolerance, then the first. Variants without verdicts rank
// after those with. `variants` are store indices.
std::size_t choose_baseline(const std::vector<std::size_t>& variants, const std::vector<batch::StoredVariant>& all,
                            const std::map<std::size_t, VariantVerdict>& verdicts);

// One sweep store's case: settings, verdict table, deviation plots.
Section sweep_section(const std::string& store_name, const batch::CaseData& data,
                      const std::vector<batch::StoredVariant>& variants,
                      const std::map<std::size_t, VariantVerdict>& verdicts, const std::vector<std::string>& wanted,
                      std::optional<std::size_t> baseline);

}  // namespace sixdof::report
