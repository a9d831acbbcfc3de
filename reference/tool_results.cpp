#include "reference/tool_results.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "core/recording/orbital_signals.hpp"
#include "core/recording/signals.hpp"
#include "io/csv.hpp"
#include "reference/comparison.hpp"

namespace sixdof::reference {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "atmos-02" -> "Atmos_02", "orbit-07C" -> "Orbit_07C": the NESC file stem.
std::string nesc_stem(const std::string& case_id) {
  std::string s = case_id;
  if (const std::size_t dash = s.find('-'); dash != std::string::npos) s[dash] = '_';
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// Signal names (without unit and axis) sixdof records in any case: a column
// of another signal is "unknown" rather than "not in this case's family".
const std::set<std::string>& sixdof_signals() {
  static const std::set<std::string> names = [] {
    OrbitalSignalLayout every;
    every.density = every.temperature = true;
    std::set<std::string> out;
    for (const TimeHistory& h : {make_nesc_atmospheric_history(), make_orbital_history(every)})
      for (const std::string& n : h.names) out.emplace(split_signal_name(n).signal);
    return out;
  }();
  return names;
}

// Why a name without a recognised unit suffix cannot be used.
std::string unit_problem(std::string_view name) {
  std::string_view stem = name;
  if (const std::size_t last = stem.rfind('_'); last != std::string_view::npos) {
    const std::string_view axis = stem.substr(last + 1);
    for (std::string_view a : {"X", "Y", "Z", "Roll", "Pitch", "Yaw", "L", "M", "N"})
      if (axis == a) stem = stem.substr(0, last);
  }
  const std::size_t last = stem.rfind('_');
  if (last == std::string_view::npos || last == 0)
    return "no unit suffix (names are <signal>_<unit>[_<axis>])";
  return "unknown unit suffix '" + std::string(stem.substr(last + 1)) + "'";
}

struct FamilyColumn {
  std::string name, unit;
  std::string signal, axis;  // of split_signal_name(name)
};

// Every column of the case's SIM records, first appearance over the SIMs in
// their order (as compare_case takes its signals).
std::vector<FamilyColumn> family_columns(const std::vector<std::pair<std::string, TimeHistory>>& sims) {
  std::vector<FamilyColumn> out;
  for (const auto& [sim, th] : sims)
    for (std::size_t k = 0; k < th.names.size(); ++k) {
      // The name copied: clang before 16 cannot capture a structured binding.
      const std::string& name = th.names[k];
      const bool seen = std::any_of(out.begin(), out.end(), [&](const FamilyColumn& f) { return f.name == name; });
      if (seen) continue;
      const SignalName parts = split_signal_name(th.names[k]);
      out.push_back({th.names[k], k < th.units.size() ? th.units[k] : std::string(parts.unit),
                     std::string(parts.signal), std::string(parts.axis)});
    }
  return out;
}

}  // namespace

bool is_results_file_for(std::string_view file_name, const std::string& case_id) {
  const std::string name = lower(file_name);
  if (name.size() <= 4 || name.compare(name.size() - 4, 4, ".csv") != 0) return false;
  const std::string stem = name.substr(0, name.size() - 4);
  for (const std::string& want : {lower(case_id), lower(nesc_stem(case_id))}) {
    if (stem == want) return true;
    if (stem.size() > want.size() && stem.compare(0, want.size(), want) == 0 &&
        (stem[want.size()] == '_' || stem[want.size()] == '-' || stem[want.size()] == '.'))
      return true;
  }
  return false;
}

std::string results_file_names(const std::string& case_id) {
  return case_id + ".csv or " + nesc_stem(case_id) + "[_*].csv";
}

std::vector<CaseResultsFiles> find_results_files(const fs::path& dir, const std::vector<std::string>& case_ids) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw std::runtime_error(dir.string() + ": results folder does not exist");
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir.string() + ": not a folder (--results takes a folder of CSV files)");
  std::vector<fs::path> files;
  fs::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    std::error_code fec;
    if (it->is_regular_file(fec)) files.push_back(it->path());
  }
  if (ec) throw std::runtime_error(dir.string() + ": cannot list the results folder: " + ec.message());
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename().string() < b.filename().string(); });

  std::vector<CaseResultsFiles> out;
  bool any = false;
  for (const std::string& id : case_ids) {
    CaseResultsFiles c{id, {}};
    for (const fs::path& f : files)
      if (is_results_file_for(f.filename().string(), id)) c.files.push_back(f);
    any = any || !c.files.empty();
    out.push_back(std::move(c));
  }
  if (!any) {
    std::string looked_for;
    constexpr std::size_t kListed = 3;  // --all would list forty
    for (std::size_t i = 0; i < case_ids.size() && i < kListed; ++i)
      looked_for += (i ? "; " : "") + results_file_names(case_ids[i]);
    if (case_ids.size() > kListed) looked_for += "; ... (" + std::to_string(case_ids.size()) + " cases)";
    throw std::runtime_error(dir.string() + ": no results file for any requested case (looked for " + looked_for +
                             "; names compare without regard to case; subfolders are not searched)");
  }
  return out;
}

std::string ambiguity_message(const fs::path& dir, const CaseResultsFiles& found) {
  std::string names;
  for (const fs::path& f : found.files) names += (names.empty() ? "" : ", ") + f.filename().string();
  return dir.string() + ": " + std::to_string(found.files.size()) + " files hold results for case " + found.case_id +
         " (" + names + "); keep one or move the others out";
}

std::size_t ToolResults::count_used() const {
  return static_cast<std::size_t>(
      std::count_if(columns.begin(), columns.end(), [](const ColumnUse& u) { return u.used() && u.signal != "time"; }));
}

std::size_t ToolResults::count_converted() const {
  return static_cast<std::size_t>(std::count_if(columns.begin(), columns.end(), [](const ColumnUse& u) { return u.converted(); }));
}

std::vector<ColumnUse> ToolResults::unused() const {
  std::vector<ColumnUse> out;
  std::copy_if(columns.begin(), columns.end(), std::back_inserter(out), [](const ColumnUse& u) { return !u.used(); });
  return out;
}

ToolResults map_to_family(const std::string& case_id, const fs::path& file, NescCsvRead read,
                          const std::vector<std::pair<std::string, TimeHistory>>& sims) {
  ToolResults r;
  r.case_id = case_id;
  r.file = file;
  r.has_family = !sims.empty();
  const std::vector<FamilyColumn> family = family_columns(sims);
  const TimeHistory& in = read.history;

  // A usable column: header field, its column in `in`, the family column, units.
  struct Candidate {
    std::size_t field;
    std::size_t column;
    std::size_t family;
    const UnitInfo* from;  // nullptr with `to`: copied as written (same name as the family's)
    const UnitInfo* to;
  };
  std::vector<Candidate> candidates;
  std::string time_column;
  r.columns.resize(read.header.size());
  for (std::size_t i = 0; i < read.header.size(); ++i) {
    ColumnUse& u = r.columns[i];
    u.column = read.header[i];
    const long dest = read.fields[i];
    if (dest == NescCsvRead::kTimeField) {
      u.signal = "time";
      u.from_unit = u.to_unit = "s";
      time_column = u.column;
      continue;
    }
    if (dest == NescCsvRead::kRepeatField) {
      const bool repeat_of_column = in.find(u.column) >= 0;
      u.reason = repeat_of_column ? "repeated column name: the first '" + u.column + "' is used"
                                  : "a second time column: '" + time_column + "' is used";
      continue;
    }
    const SignalName parts = split_signal_name(u.column);
    u.from_unit = std::string(parts.unit);
    if (!r.has_family) {  // nothing to map onto: kept as written, judged by nobody
      u.signal = u.column;
      u.to_unit = u.from_unit;
      continue;
    }
    const auto exact = std::find_if(family.begin(), family.end(), [&](const FamilyColumn& f) { return f.name == u.column; });
    if (exact != family.end()) {
      const UnitInfo* unit = find_unit(exact->unit);
      candidates.push_back({i, static_cast<std::size_t>(dest), static_cast<std::size_t>(exact - family.begin()), unit, unit});
      continue;
    }
    if (parts.unit.empty()) {
      u.reason = unit_problem(u.column);
      continue;
    }
    const auto same = std::find_if(family.begin(), family.end(), [&](const FamilyColumn& f) {
      return f.signal == parts.signal && f.axis == parts.axis;
    });
    const std::string signal = std::string(parts.signal) + (parts.axis.empty() ? "" : " " + std::string(parts.axis));
    if (same == family.end()) {
      const bool known = sixdof_signals().count(std::string(parts.signal)) > 0 ||
                         std::any_of(family.begin(), family.end(), [&](const FamilyColumn& f) { return f.signal == parts.signal; });
      u.reason = known ? "signal " + signal + " is not in the reference family of " + case_id + " (no SIM records it)"
                       : "unknown signal name '" + std::string(parts.signal) +
                             "' (not in the case's SIM files nor among the signals sixdof records)";
      continue;
    }
    const UnitInfo* from = find_unit(parts.unit);
    const UnitInfo* to = find_unit(same->unit);
    if (!to) {
      u.reason = "the family's column " + same->name + " has a unit sixdof cannot convert to ('" + same->unit + "')";
      continue;
    }
    if (from->quantity != to->quantity) {
      u.reason = "unit '" + u.from_unit + "' (" + to_string(from->quantity) + ") cannot be converted to '" + same->unit +
                 "' (" + to_string(to->quantity) + ") of " + same->name;
      continue;
    }
    candidates.push_back({i, static_cast<std::size_t>(dest), static_cast<std::size_t>(same - family.begin()), from, to});
  }

  // One column per family signal: the one already in the family's unit (no
  // rounding added), else the first in the file.
  auto in_family_unit = [&](const Candidate& c) {
    return r.columns[c.field].from_unit == family[c.family].unit || c.from == c.to;
  };
  for (const Candidate& c : candidates) {
    const Candidate* chosen = nullptr;
    for (const Candidate& d : candidates)
      if (d.family == c.family && in_family_unit(d)) {
        chosen = &d;
        break;
      }
    const bool by_unit = chosen != nullptr;
    if (!chosen)
      chosen = &*std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& d) { return d.family == c.family; });
    const FamilyColumn& f = family[c.family];
    ColumnUse& u = r.columns[c.field];
    if (chosen != &c) {
      u.reason = "duplicate of " + f.name + " after conversion to " + f.unit + ": '" + r.columns[chosen->field].column +
                 "' is used (" + (by_unit ? "already in " + f.unit : std::string("first in the file")) + ")";
      continue;
    }
    u.signal = f.name;
    u.to_unit = f.unit;
    if (!c.from) u.from_unit = f.unit;  // same name as the family's: taken as its unit
    r.history.names.push_back(f.name);
    r.history.units.push_back(f.unit);
    std::vector<double> values = in.columns[c.column];
    if (c.from && c.to && c.from != c.to)
      for (double& v : values) v = convert_unit(v, *c.from, *c.to);
    r.history.columns.push_back(std::move(values));
  }
  if (!r.has_family) {
    r.history = std::move(read.history);
    return r;
  }
  r.history.time_s = std::move(read.history.time_s);
  return r;
}

ToolResults read_tool_results(const std::string& case_id, const fs::path& file,
                              const std::vector<std::pair<std::string, TimeHistory>>& sims) {
  NescCsvOptions options;
  options.any_time_spelling = true;
  return map_to_family(case_id, file, read_nesc_csv(file, options), sims);
}

std::string describe(const ToolResults& r) {
  std::ostringstream o;
  const std::size_t data_columns = r.columns.size() - 1;  // the time column is always there
  o << r.file.string() << ": ";
  if (!r.has_family) {
    o << "no reference records for " << r.case_id << ": its " << data_columns << " columns are not checked";
    return o.str();
  }
  const auto time = std::find_if(r.columns.begin(), r.columns.end(), [](const ColumnUse& u) { return u.signal == "time"; });
  o << "time column '" << time->column << "'; " << r.count_used() << " of " << data_columns << " columns used";
  if (const std::size_t n = r.count_converted()) {
    std::vector<std::string> pairs;
    for (const ColumnUse& u : r.columns)
      if (u.converted()) {
        const std::string p = u.from_unit + " -> " + u.to_unit;
        if (std::find(pairs.begin(), pairs.end(), p) == pairs.end()) pairs.push_back(p);
      }
    o << " (" << n << " converted:";
    for (std::size_t k = 0; k < pairs.size(); ++k) o << (k ? ", " : " ") << pairs[k];
    o << ")";
  }
  if (const std::size_t n = r.columns.size() - 1 - r.count_used()) o << ", " << n << " not used";
  return o.str();
}

void write_results_columns_csv(std::ostream& out, const std::vector<ToolResults>& files) {
  out << "case,file,column,signal,from_unit,to_unit,reason\n";
  for (const ToolResults& r : files)
    for (const ColumnUse& u : r.columns)
      out << io::csv_field(r.case_id) << ',' << io::csv_field(r.file.string()) << ',' << io::csv_field(u.column) << ','
          << io::csv_field(u.signal) << ',' << io::csv_field(u.from_unit) << ',' << io::csv_field(u.to_unit) << ','
          << io::csv_field(u.reason) << '\n';
}

}  // namespace sixdof::reference
