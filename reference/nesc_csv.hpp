// Reader for the NESC 2015 check-case time-history CSVs
// (atmospheric/case_<id>_<name>/Atmos_<id>_sim_<nn>.csv).
//
// Format: one header row of column names "<S-119 signal>_<unit>[_<axis>]",
// then one row of numbers per sample; "time" is in seconds. Columns are looked
// up by name; each SIM has its own column set. The result holds time in
// TimeHistory::time_s and every other column (not "time") in names/columns,
// in file order. Units are inferred from the name suffix (unit_from_name).
// Values are kept exactly as printed (no unit conversion).
#pragma once
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/recording/time_history.hpp"

namespace sixdof::reference {

// Malformed CSV. what() = "<file>:<line>: <problem>"; line is 1-based
// (1 = header), 0 for file-level problems such as "cannot open".
class CsvError : public std::runtime_error {
 public:
  CsvError(const std::filesystem::path& file, std::size_t line, const std::string& problem);
  const std::filesystem::path& file() const { return file_; }
  std::size_t line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path file_;
  std::size_t line_;
  std::string problem_;
};

// How the header is read. The NESC files name their time column exactly
// "time"; other tools write "Time" (JSBSim), "TIME" or the unit-suffixed
// S-119 form "time_s".
struct NescCsvOptions {
  bool any_time_spelling = false;  // true: time, Time, TIME, time_s (any case) name the time column
};

// A parse with what the header held beyond the history.
struct NescCsvRead {
  static constexpr long kTimeField = -1;    // the time column
  static constexpr long kRepeatField = -2;  // ignored: a repeat of the time column or of a column
  TimeHistory history;
  std::vector<std::string> header;  // every header name (trimmed), file order
  std::vector<long> fields;         // per header field: its column in history, kTimeField or kRepeatField
};

// Reads a whole file. Rules:
// - header: comma-separated names, surrounding blanks trimmed; a name must be
//   non-empty; a repeated name is ignored (its cells must still be numeric;
//   SIM05 repeats feVelocity_ft_s_Z as its last column with identical values);
//   a "time" column is required (or another spelling, NescCsvOptions);
// - every data row has exactly as many fields as the header ("ragged row");
// - cells are finite decimal numbers (std::from_chars, so 2.0955646325459316E7,
//   -0.0, 1E-20; a leading '+' and surrounding blanks are accepted);
// - time strictly increases; at least one data row; CRLF is accepted;
//   blank lines are allowed only at the end of the file.
// Throws CsvError naming file, line and problem.
TimeHistory read_nesc_csv(const std::filesystem::path& file);

// Same, from text already in memory; `source` is used in error messages only.
TimeHistory parse_nesc_csv(std::string_view text, const std::filesystem::path& source);

// The same rules, with the header read as `options` say.
NescCsvRead read_nesc_csv(const std::filesystem::path& file, const NescCsvOptions& options);
NescCsvRead parse_nesc_csv(std::string_view text, const std::filesystem::path& source,
                           const NescCsvOptions& options);

// A column name "<signal>_<unit>[_<axis>]" in its parts, e.g.
// "feVelocity_ft_s_X" -> {"feVelocity", "ft_s", "X"}, "altitudeMsl_m" ->
// {"altitudeMsl", "m", ""}, "time" -> {"time", "s", ""}, "mach" -> {"mach",
// "nd", ""}. A name without a known unit suffix: {name, "", ""}.
struct SignalName {
  std::string_view signal, unit, axis;
};
SignalName split_signal_name(std::string_view name);

// What a unit suffix measures; conversion is allowed within one quantity.
enum class Quantity {
  Time, Length, Speed, Acceleration, Angle, AngularRate, AngularAcceleration, Mass, Force,
  Moment, Pressure, Density, Inertia, Temperature, GravitationalParameter, Dimensionless
};
const char* to_string(Quantity q);  // "length", "speed", ...

// A unit suffix sixdof knows: those of the NESC files (English), of sixdof's
// own orbital records (SI) and their counterparts in the other system.
// si_per_unit: the value in SI of one unit (1 ft = 0.3048 m), from the
// exact definitions in core/math/units.hpp.
struct UnitInfo {
  std::string_view suffix;
  Quantity quantity;
  double si_per_unit;
};
// nullptr for an unknown suffix. Case-sensitive ("N" newton, "Pa" pascal).
const UnitInfo* find_unit(std::string_view suffix);

// `value` in unit `from` expressed in unit `to` (same quantity): the value
// itself, bit for bit, when both have the same size (ft vs ft, lbf_ft2 vs
// psf), else (value * from.si_per_unit) / to.si_per_unit, one rounding when
// `from` is SI. Temperatures are kelvin/rankine only, so a factor suffices.
double convert_unit(double value, const UnitInfo& from, const UnitInfo& to);

// Unit string from a column name (split_signal_name(name).unit): the unit
// token(s) before an optional axis suffix (X Y Z Roll Pitch Yaw L M N), e.g.
// "feVelocity_ft_s_X" -> "ft_s", "aero_bodyMoment_ftlbf_N" -> "ftlbf",
// "eiVelocity_m_s_X" -> "m_s"; "time" -> "s", "mach" -> "nd". Unknown suffix -> "".
std::string unit_from_name(std::string_view name);

// One reference file of a case. sim is the two-digit SIM number ("01".."06").
struct SimFile {
  std::string sim;
  std::filesystem::path file;
};

// Complete reference files Atmos_<id>_sim_<nn>.csv of one case, sorted by SIM.
// nesc_folder is the folder name under <data_dir>/atmospheric, e.g.
// "case_09_EastwardCannonball"; <id> must match the folder's id ("09") when
// the folder is named case_<id>_*. A missing folder gives an empty list (the
// case then has no reference), not an error.
std::vector<SimFile> find_sim_files(const std::filesystem::path& data_dir,
                                    const std::string& nesc_folder);

// The partial copies Atmos_<id>_sim_<nn>_sampled.csv (case 17: short windows
// of the SIM04/05 records, values verbatim), sorted by SIM.
std::vector<SimFile> find_sampled_sim_files(const std::filesystem::path& data_dir,
                                            const std::string& nesc_folder);

// Reads every file of find_sim_files; with include_sampled, also the sampled
// file of each SIM that has no complete file. Result sorted by SIM; the pair
// is (sim, history), the input shape of compare_case.
std::vector<std::pair<std::string, TimeHistory>> load_reference_sims(
    const std::filesystem::path& data_dir, const std::string& nesc_folder,
    bool include_sampled = false);

}  // namespace sixdof::reference
