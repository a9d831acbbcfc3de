// Another tool's results for the NESC check cases, read as tools write them
// (`sixdof compare --results DIR`, docs/comparison.md §9): a case's file is
// found by the NESC case naming, its time column may be spelled Time/TIME/
// time_s, and each column is converted by the unit suffix of its name into
// the unit the case's reference family (the SIM files) uses for that signal.
// Every column that cannot be used is kept with the reason.
#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/recording/time_history.hpp"
#include "reference/nesc_csv.hpp"

namespace sixdof::reference {

// ---- finding a case's file ------------------------------------------------

// Does a file name (no folder) hold case `case_id`'s results? Compared
// without regard to case: "<id>.csv" ("atmos-02.csv") or the NESC name of
// the case, "<Kind>_<number>" ("Atmos_02", "Orbit_07C", "Atmos_13p1"),
// alone or followed by '_', '-' or '.' and more, then ".csv"
// ("Atmos_02_JSBSim.csv", as JSBSim's NESC check-case scripts write it).
// The separator keeps "Atmos_13p1" from matching a case "atmos-13".
bool is_results_file_for(std::string_view file_name, const std::string& case_id);

// "atmos-02.csv or Atmos_02[_*].csv": the names is_results_file_for accepts.
std::string results_file_names(const std::string& case_id);

struct CaseResultsFiles {
  std::string case_id;
  std::vector<std::filesystem::path> files;  // matches sorted by name: none = skipped, one = used, more = ambiguous
};

// The matching files directly in `dir` (subfolders are not searched) for
// each case, in the order of case_ids. Throws std::runtime_error naming the
// folder when it does not exist, is not a folder or cannot be listed, or
// when no file in it matches any of the cases (the message says which names
// were looked for).
std::vector<CaseResultsFiles> find_results_files(const std::filesystem::path& dir,
                                                 const std::vector<std::string>& case_ids);

// "<dir>: 2 files hold results for case atmos-02 (Atmos_02_JSBSim.csv,
// atmos-02.csv); keep one or move the others out". The case is not compared.
std::string ambiguity_message(const std::filesystem::path& dir, const CaseResultsFiles& found);

// ---- reading a file into the family's units ---------------------------------

// What became of one header column of a results file.
struct ColumnUse {
  std::string column;     // header name as written
  std::string signal;     // reference column it is used as ("time" for the time column); empty = not used
  std::string from_unit;  // unit suffix of `column` ("m"), empty if none was recognised
  std::string to_unit;    // unit of `signal` in the family ("ft"); equal to from_unit = not converted
  std::string reason;     // why it is not used; empty when used

  bool used() const { return reason.empty(); }
  bool converted() const { return used() && from_unit != to_unit; }
};

struct ToolResults {
  std::string case_id;
  std::filesystem::path file;
  // Names and units of the reference family, values in those units, in the
  // file's column order; what compare_case takes as "ours".
  TimeHistory history;
  std::vector<ColumnUse> columns;  // every header field, file order
  bool has_family = true;          // false: the case has no reference records; columns kept as written

  std::size_t count_used() const;       // data columns used (not the time column)
  std::size_t count_converted() const;
  std::vector<ColumnUse> unused() const;
};

// Maps a parsed results file onto the reference family of its case (the SIM
// records, as load_reference_sims returns them). A column is used as the
// family's column of the same name, else as the one with the same signal and
// axis ("altitudeMsl_m" -> "altitudeMsl_ft"), converted (convert_unit). Not
// used, with the reason: no known unit suffix; a signal name neither the
// family nor sixdof's records know; a signal this case's family lacks; a unit
// of another quantity than the family's; a repeated header name or second
// time column; a second column for the same family signal (the one already
// in the family's unit is used, else the first in the file). Without a family
// (sims empty) nothing can be judged: the columns are kept as written.
ToolResults map_to_family(const std::string& case_id, const std::filesystem::path& file,
                          NescCsvRead read,
                          const std::vector<std::pair<std::string, TimeHistory>>& sims);

// read_nesc_csv(file, any time spelling), then map_to_family. Throws CsvError
// for a malformed file.
ToolResults read_tool_results(const std::string& case_id, const std::filesystem::path& file,
                              const std::vector<std::pair<std::string, TimeHistory>>& sims);

// One line for the run's log: "<file>: time column 'Time'; 30 columns used
// (12 converted: m -> ft, rad -> deg), 2 not used" (or "no reference records:
// 30 columns not checked").
std::string describe(const ToolResults& r);

// One row per header column of every file:
// case,file,column,signal,from_unit,to_unit,reason
// (signal empty and reason given for a column not used).
void write_results_columns_csv(std::ostream& out, const std::vector<ToolResults>& files);

}  // namespace sixdof::reference
