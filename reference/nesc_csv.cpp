#include "reference/nesc_csv.hpp"

#include "core/math/units.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>

namespace sixdof::reference {

namespace fs = std::filesystem;

CsvError::CsvError(const fs::path& file, std::size_t line, const std::string& problem)
    : std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + problem),
      file_(file),
      line_(line),
      problem_(problem) {}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Shortens a cell for an error message so a garbage line cannot flood it.
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  out.append(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  out += "'";
  return out;
}

// Splits the text into lines without copying; strips a trailing '\r'.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = stop + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }
  std::string_view rest() const {
    return pos_ < text_.size() ? text_.substr(pos_) : std::string_view{};
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

bool only_blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; });
}

// Does a header name name the time column?
bool is_time_name(std::string_view name, const NescCsvOptions& options) {
  if (name == "time") return true;
  if (!options.any_time_spelling) return false;
  auto lower_equals = [&](std::string_view want) {
    return name.size() == want.size() &&
           std::equal(name.begin(), name.end(), want.begin(), [](char a, char b) {
             return std::tolower(static_cast<unsigned char>(a)) == b;
           });
  };
  return lower_equals("time") || lower_equals("time_s");
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CsvError(file, 0, "cannot open file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw CsvError(file, 0, "cannot determine file size");
  in.seekg(0, std::ios::beg);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(text.data(), size)) throw CsvError(file, 0, "read failed");
  return text;
}

}  // namespace

NescCsvRead parse_nesc_csv(std::string_view text, const fs::path& source,
                           const NescCsvOptions& options) {
  if (only_blank(text)) throw CsvError(source, 1, "empty file");

  LineCursor cursor(text);
  std::string_view line;
  cursor.next(line);

  // Header: field index -> destination (time, ignored repeat, k = column k).
  constexpr long kTime = NescCsvRead::kTimeField, kIgnored = NescCsvRead::kRepeatField;
  NescCsvRead read;
  TimeHistory& th = read.history;
  std::vector<long>& dest = read.fields;
  bool have_time = false;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    const std::string_view name =
        trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (name.empty())
      throw CsvError(source, 1, "empty column name in header (field " +
                                    std::to_string(dest.size() + 1) + ")");
    const std::string n(name);
    read.header.push_back(n);
    if (is_time_name(n, options)) {
      dest.push_back(have_time ? kIgnored : kTime);
      have_time = true;
    } else if (th.find(n) >= 0) {
      dest.push_back(kIgnored);  // SIM05's repeated feVelocity_ft_s_Z: keep the first
    } else {
      dest.push_back(static_cast<long>(th.names.size()));
      th.names.push_back(n);
      th.units.push_back(unit_from_name(n));
    }
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (!have_time)
    throw CsvError(source, 1,
                   options.any_time_spelling
                       ? "missing 'time' column in header (accepted: time, Time, TIME, time_s in any case)"
                       : "missing 'time' column in header");
  const std::size_t nfields = dest.size();

  // One row per remaining '\n' at most: reserve once, no reallocation.
  const std::string_view body = cursor.rest();
  const std::size_t max_rows =
      static_cast<std::size_t>(std::count(body.begin(), body.end(), '\n')) + 1;
  th.time_s.reserve(max_rows);
  th.columns.assign(th.names.size(), {});
  for (auto& c : th.columns) c.reserve(max_rows);

  while (cursor.next(line)) {
    const std::size_t lineno = cursor.number();
    if (trim(line).empty()) {
      if (only_blank(cursor.rest())) break;  // trailing blank lines are fine
      throw CsvError(source, lineno, "blank line inside the data");
    }
    std::size_t field = 0;
    const char* p = line.data();
    const char* const end = line.data() + line.size();
    for (;;) {
      const char* comma = static_cast<const char*>(std::memchr(p, ',', end - p));
      const char* cell_end = comma ? comma : end;
      if (field >= nfields)
        throw CsvError(source, lineno,
                       "ragged row: more than " + std::to_string(nfields) +
                           " fields (header has " + std::to_string(nfields) + ")");
      const std::string_view raw(p, cell_end - p);
      std::string_view cell = trim(raw);
      if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size() ||
          !std::isfinite(v)) {
        // Built only on failure: the happy path allocates nothing per cell.
        const std::string where =
            "field " + std::to_string(field + 1) + " (" +
            (dest[field] >= 0 ? th.names[dest[field]]
             : dest[field] == kTime ? std::string("time") : std::string("repeated column")) +
            ")";
        if (cell.empty()) throw CsvError(source, lineno, "empty cell in " + where);
        if (ec == std::errc::result_out_of_range)
          throw CsvError(source, lineno,
                         "value out of double range in " + where + ": " + quoted(raw));
        if (ec != std::errc() || ptr != cell.data() + cell.size())
          throw CsvError(source, lineno, "non-numeric cell in " + where + ": " + quoted(raw));
        throw CsvError(source, lineno, "non-finite value in " + where + ": " + quoted(raw));
      }
      if (dest[field] == kTime) {
        if (!th.time_s.empty() && !(v > th.time_s.back()))
          throw CsvError(source, lineno, "time " + std::string(cell) +
                                             " does not increase (previous row has " +
                                             std::to_string(th.time_s.back()) + ")");
        th.time_s.push_back(v);
      } else if (dest[field] >= 0) {
        th.columns[dest[field]].push_back(v);
      }
      ++field;
      if (!comma) break;
      p = comma + 1;
    }
    if (field != nfields)
      throw CsvError(source, lineno,
                     "ragged row: " + std::to_string(field) + " fields, header has " +
                         std::to_string(nfields));
  }
  if (th.time_s.empty()) throw CsvError(source, 2, "no data rows after the header");
  return read;
}

TimeHistory parse_nesc_csv(std::string_view text, const fs::path& source) {
  return parse_nesc_csv(text, source, NescCsvOptions{}).history;
}

NescCsvRead read_nesc_csv(const fs::path& file, const NescCsvOptions& options) {
  return parse_nesc_csv(file_text(file), file, options);
}

TimeHistory read_nesc_csv(const fs::path& file) { return read_nesc_csv(file, NescCsvOptions{}).history; }

namespace {

using namespace units;
using Q = Quantity;

// Every unit suffix the reader recognises. English units of the atmospheric
// files, SI units of the orbital records, and each one's counterpart.
constexpr std::array<UnitInfo, 37> kUnits{{
    {"s", Q::Time, 1.0},
    {"ft", Q::Length, kFtToM},
    {"m", Q::Length, 1.0},
    {"km", Q::Length, kKmToM},
    {"ft_s", Q::Speed, kFtToM},
    {"ft_min", Q::Speed, kFtPerMinToMPerS},
    {"nmi_h", Q::Speed, kKnotToMPerS},
    {"m_s", Q::Speed, 1.0},
    {"km_s", Q::Speed, kKmToM},
    {"ft_s2", Q::Acceleration, kFtToM},
    {"m_s2", Q::Acceleration, 1.0},
    {"deg", Q::Angle, kDegToRad},
    {"rad", Q::Angle, 1.0},
    {"deg_s", Q::AngularRate, kDegToRad},
    {"rad_s", Q::AngularRate, 1.0},
    {"deg_s2", Q::AngularAcceleration, kDegToRad},
    {"rad_s2", Q::AngularAcceleration, 1.0},
    {"slug", Q::Mass, kSlugToKg},
    {"kg", Q::Mass, 1.0},
    {"lbf", Q::Force, kLbfToN},
    {"N", Q::Force, 1.0},
    {"ftlbf", Q::Moment, kFtLbfToNm},
    {"Nm", Q::Moment, 1.0},
    {"N_m", Q::Moment, 1.0},
    {"lbf_ft2", Q::Pressure, kLbfPerFt2ToPa},
    {"psf", Q::Pressure, kLbfPerFt2ToPa},
    {"Pa", Q::Pressure, 1.0},
    {"slug_ft3", Q::Density, kSlugPerFt3ToKgPerM3},
    {"kg_m3", Q::Density, 1.0},
    {"slug_ft2", Q::Inertia, kSlugFt2ToKgM2},
    {"kg_m2", Q::Inertia, 1.0},
    // Kelvin and Rankine share their zero: a factor converts them.
    {"dgK", Q::Temperature, 1.0},
    {"K", Q::Temperature, 1.0},
    {"dgR", Q::Temperature, 1.0 / kRankinePerKelvin},
    {"R", Q::Temperature, 1.0 / kRankinePerKelvin},
    {"m3_s2", Q::GravitationalParameter, 1.0},
    {"nd", Q::Dimensionless, 1.0},
}};

constexpr std::array<std::string_view, 9> kAxes = {"X", "Y", "Z", "Roll", "Pitch", "Yaw", "L", "M", "N"};

// The unit = the last one or two '_' tokens of `stem`, longest first ("ft_s"
// before "s"); at least one token must remain in front as the signal name.
std::string_view unit_suffix(std::string_view stem) {
  const std::size_t last = stem.rfind('_');
  if (last == std::string_view::npos || last == 0) return {};
  const std::size_t prev = stem.rfind('_', last - 1);
  if (prev != std::string_view::npos && prev > 0) {
    const std::string_view two = stem.substr(prev + 1);
    if (find_unit(two)) return two;
  }
  const std::string_view one = stem.substr(last + 1);
  if (find_unit(one)) return one;
  return {};
}

}  // namespace

const UnitInfo* find_unit(std::string_view suffix) {
  for (const UnitInfo& u : kUnits)
    if (u.suffix == suffix) return &u;
  return nullptr;
}

const char* to_string(Quantity q) {
  switch (q) {
    case Q::Time: return "time";
    case Q::Length: return "length";
    case Q::Speed: return "speed";
    case Q::Acceleration: return "acceleration";
    case Q::Angle: return "angle";
    case Q::AngularRate: return "angular rate";
    case Q::AngularAcceleration: return "angular acceleration";
    case Q::Mass: return "mass";
    case Q::Force: return "force";
    case Q::Moment: return "moment";
    case Q::Pressure: return "pressure";
    case Q::Density: return "density";
    case Q::Inertia: return "moment of inertia";
    case Q::Temperature: return "temperature";
    case Q::GravitationalParameter: return "gravitational parameter";
    case Q::Dimensionless: return "dimensionless";
  }
  return "?";
}

double convert_unit(double value, const UnitInfo& from, const UnitInfo& to) {
  if (from.si_per_unit == to.si_per_unit) return value;
  return value * from.si_per_unit / to.si_per_unit;
}

SignalName split_signal_name(std::string_view name) {
  if (name == "time") return {name, "s", {}};
  if (name == "mach") return {name, "nd", {}};
  // Prefer "<unit>_<axis>" so that the axis N of "aero_bodyMoment_ftlbf_N" is
  // not read as newtons; fall back to the whole name ("thrust_N").
  if (const std::size_t last = name.rfind('_'); last != std::string_view::npos) {
    const std::string_view axis = name.substr(last + 1);
    if (std::find(kAxes.begin(), kAxes.end(), axis) != kAxes.end()) {
      const std::string_view stem = name.substr(0, last);
      const std::string_view u = unit_suffix(stem);
      if (!u.empty()) return {stem.substr(0, stem.size() - u.size() - 1), u, axis};
    }
  }
  const std::string_view u = unit_suffix(name);
  if (u.empty()) return {name, {}, {}};
  return {name.substr(0, name.size() - u.size() - 1), u, {}};
}

std::string unit_from_name(std::string_view name) { return std::string(split_signal_name(name).unit); }

namespace {

// "case_09_EastwardCannonball" -> "09"; "" if the folder is not named so.
std::string folder_case_id(const std::string& folder) {
  if (folder.rfind("case_", 0) != 0) return {};
  const std::size_t end = folder.find('_', 5);
  return folder.substr(5, end == std::string::npos ? std::string::npos : end - 5);
}

std::vector<SimFile> list_sim_files(const fs::path& data_dir, const std::string& folder,
                                    bool sampled) {
  std::vector<SimFile> out;
  const fs::path dir = data_dir / "atmospheric" / folder;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  const std::string id = folder_case_id(folder);
  const std::string suffix = sampled ? "_sampled.csv" : ".csv";
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const std::string name = entry.path().filename().string();
    // Atmos_<id>_sim_<nn><suffix>, nn = two digits.
    if (name.rfind("Atmos_", 0) != 0 || name.size() < suffix.size() + 14) continue;
    if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string stem = name.substr(0, name.size() - suffix.size());
    if (!sampled && stem.size() >= 8 && stem.compare(stem.size() - 8, 8, "_sampled") == 0)
      continue;
    const std::size_t sim_pos = stem.rfind("_sim_");
    if (sim_pos == std::string::npos || sim_pos <= 6) continue;
    const std::string nn = stem.substr(sim_pos + 5);
    if (nn.size() != 2 || !std::isdigit(static_cast<unsigned char>(nn[0])) ||
        !std::isdigit(static_cast<unsigned char>(nn[1])))
      continue;
    const std::string file_id = stem.substr(6, sim_pos - 6);
    if (!id.empty() && file_id != id) continue;
    out.push_back({nn, entry.path()});
  }
  std::sort(out.begin(), out.end(),
            [](const SimFile& a, const SimFile& b) { return a.sim < b.sim; });
  return out;
}

}  // namespace

std::vector<SimFile> find_sim_files(const fs::path& data_dir, const std::string& nesc_folder) {
  return list_sim_files(data_dir, nesc_folder, false);
}

std::vector<SimFile> find_sampled_sim_files(const fs::path& data_dir,
                                            const std::string& nesc_folder) {
  return list_sim_files(data_dir, nesc_folder, true);
}

std::vector<std::pair<std::string, TimeHistory>> load_reference_sims(
    const fs::path& data_dir, const std::string& nesc_folder, bool include_sampled) {
  std::vector<SimFile> files = find_sim_files(data_dir, nesc_folder);
  if (include_sampled) {
    for (const SimFile& s : find_sampled_sim_files(data_dir, nesc_folder)) {
      const bool have_full = std::any_of(files.begin(), files.end(),
                                         [&](const SimFile& f) { return f.sim == s.sim; });
      if (!have_full) files.push_back(s);
    }
    std::sort(files.begin(), files.end(),
              [](const SimFile& a, const SimFile& b) { return a.sim < b.sim; });
  }
  std::vector<std::pair<std::string, TimeHistory>> out;
  out.reserve(files.size());
  for (const SimFile& f : files) out.emplace_back(f.sim, read_nesc_csv(f.file));
  return out;
}

}  // namespace sixdof::reference
