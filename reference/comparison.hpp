// Comparison of one simulation ("ours") against the NESC reference family of
// a check case: per signal, is ours inside the spread of the SIMs that agree
// with each other? The method (grid, outlier rule, floor, verdicts) is
// specified in docs/comparison.md; this header is its implementation.
//
// Units: every deviation, spread, floor and tolerance is in the unit of the
// signal as named by its suffix (ft, deg, ...); times are seconds. Angles
// (unit "deg" or "rad") are differenced modulo one turn.
#pragma once
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/recording/time_history.hpp"

namespace sixdof::reference {

// ---- angles ---------------------------------------------------------------

// Period of the signal's unit if it is an angle that wraps: 360 for "deg",
// 2*pi for "rad", 0 (no wrapping) otherwise. Rates ("deg_s") do not wrap.
double wrap_period(std::string_view unit);

// a - b, wrapped into [-period/2, period/2) when period > 0.
// E.g. difference(179, -179, 360) == -2.
double difference(double a, double b, double period);

// ---- time alignment -------------------------------------------------------

// Typical spacing of a time column: median of the successive differences
// (robust to SIM05's single-precision jitter); 0 for fewer than 2 samples.
double record_interval(const std::vector<double>& time_s);

// For each time in `at`, the index in `from` of the nearest time, or -1 when
// that nearest time is more than max_gap away. Both vectors must be
// increasing. O(|at| + |from|).
std::vector<long> nearest_indices(const std::vector<double>& at,
                                  const std::vector<double>& from, double max_gap);

// Value of column `col` at the sample nearest to t, or nullopt if no sample
// lies within max_gap of t (or col is out of range). No interpolation: SIM
// records are matched sample to sample.
std::optional<double> sample_at(const TimeHistory& th, long col, double t, double max_gap);

// ---- comparison -----------------------------------------------------------

// The numerical resolution floor F of docs/comparison.md §4.5 for values of
// magnitude up to max_abs: 1e-9 * max_abs + 1e-12 (print precision of the
// SIM files, double arithmetic over a run; the absolute part for ~0 signals).
double resolution_floor(double max_abs);

struct SimDeviation {
  std::string sim;            // "01".."06"
  double max_abs_dev;         // max over the grid of |ours - SIM|; NaN if ours lacks the signal
  double t_at_max;            // grid time of that maximum [s]; NaN if not computed
  bool agreeing;              // member of the family (passed the outlier rule)
  double dev_from_median;     // D_i = max over the grid of |SIM - pointwise median|
};

struct SignalComparison {
  enum class Verdict { Inside, Outside, NoFamily, NotRecorded };

  std::string signal;
  std::string unit;
  std::vector<SimDeviation> sims;  // every SIM publishing the signal, by SIM number
  double family_spread;            // W; NaN without a family (fewer than 2 agreeing SIMs)
  double floor;                    // F = 1e-9 * max|x| over agreeing SIMs + 1e-12
  double tolerance;                // T = max(W, F); NaN without a family
  std::string nearest_sim;         // agreeing SIM closest to ours (any SIM if no family)
  double nearest_dev;              // its max_abs_dev
  Verdict verdict;
  double t_at_spread;              // grid time where W is reached [s]
  std::string spread_pair;         // the two SIMs that define W, e.g. "01/05"
  std::size_t grid_points;         // times on the common comparison grid
  std::size_t uncovered;           // grid times ours has no sample for (forces Outside)
};

// "inside", "outside", "single SIM", "not recorded".
const char* to_string(SignalComparison::Verdict v);

struct CaseComparison {
  std::string case_id;
  std::vector<std::string> sim_ids;         // SIMs of the case, sorted
  std::vector<SignalComparison> signals;    // every signal any SIM publishes
  bool has_reference = false;               // at least one SIM record

  std::size_t count(SignalComparison::Verdict v) const;
  // True iff there is a reference, at least one signal is Inside and none is
  // Outside. NoFamily and NotRecorded count neither way.
  bool all_inside() const;
  // The signal farthest from the family relative to its tolerance (largest
  // nearest_dev / tolerance > 0), or nullptr when there is none.
  const SignalComparison* worst() const;
};

// Compares `ours` with the SIM records of one case (pairs of SIM number and
// record, as from load_reference_sims). Signals are those of the SIM records,
// in order of first appearance over the SIMs sorted by number; extra signals
// of ours are ignored. `sims` empty -> has_reference = false, no signals.
// Throws std::invalid_argument if a time column is not increasing or a
// column length differs from its time column.
CaseComparison compare_case(const std::string& case_id, const TimeHistory& ours,
                            const std::vector<std::pair<std::string, TimeHistory>>& sims);

// The family of one signal on its comparison grid (docs/comparison.md §2-4),
// as compare_case sees it; the report plots it. Empty time_s if no SIM
// publishes the signal or the SIMs share no grid time.
struct FamilySeries {
  std::string signal, unit;
  double grid_interval_s = 0.0;               // Δ, the coarsest record interval
  std::vector<double> time_s;                 // the grid G
  std::vector<std::string> sims;              // SIMs publishing the signal, by number
  std::vector<std::vector<double>> values;    // values[j][g] = SIM j at grid time g
  std::vector<std::vector<double>> stamps;    // the SIM's own time stamp of that sample
  std::vector<double> median;                 // pointwise median m(t_g): the consensus
  std::vector<bool> agreeing;                 // passed the outlier rule (in the family)
  std::vector<double> dev_from_median;        // D_j
};
FamilySeries family_series(const std::string& signal,
                           const std::vector<std::pair<std::string, TimeHistory>>& sims);

// One row per (case, signal, SIM); a case without reference gets one row with
// verdict "no reference". Columns (documented in docs/comparison.md):
// case,signal,unit,sim,max_abs_dev,t_at_max,agreeing,nearest_sim,nearest_dev,
// family_spread,tolerance,verdict,floor,dev_from_median,grid_points,uncovered
// Numbers are shortest round-trip decimal; undefined values are empty.
void write_summary_csv(std::ostream& out, const std::vector<CaseComparison>& cases);

// Human-readable table: per case, one line per signal with ours' max
// deviation from each SIM ('*' marks a SIM outside the family), W, T, the
// nearest agreeing SIM and the verdict; then the verdict counts.
void print_comparison_table(std::ostream& out, const std::vector<CaseComparison>& cases);

}  // namespace sixdof::reference
