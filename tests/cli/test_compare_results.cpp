// `sixdof compare --results DIR` end to end on results written the way other
// tools write them: a JSBSim-style file name and time column, SI columns,
// the NESC case naming (and its ambiguity), a missing or unmatched folder, and
// the columns that cannot be used. Every results file is made here from a
// sixdof run's own CSV (no NASA data is copied).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../reliability/reliability_support.hpp"
#include "core/math/units.hpp"
#include "reference/nesc_csv.hpp"

namespace {

namespace fs = std::filesystem;
using namespace sixdof::reliability;
namespace units = sixdof::units;

const std::string kDataOpt = "--data " + kData.string();

std::vector<std::string> split(const std::string& line, char sep = ',') {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, sep);) out.push_back(c);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out = split(text, '\n');
  if (!out.empty() && out.back().empty()) out.pop_back();  // the final line end
  return out;
}

std::string shortest(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// summary.csv as (case, signal, sim) -> fields.
struct SummaryRow {
  std::string unit, max_abs_dev, family_spread, tolerance, verdict, floor;
};
std::map<std::string, SummaryRow> summary_rows(const fs::path& file) {
  std::map<std::string, SummaryRow> out;
  const std::vector<std::string> ls = lines(read_text(file));
  EXPECT_FALSE(ls.empty()) << file;
  for (std::size_t i = 1; i < ls.size(); ++i) {
    const std::vector<std::string> f = split(ls[i]);
    if (f.size() != 16) {
      ADD_FAILURE() << file << ": " << ls[i];
      continue;
    }
    out[f[0] + "|" + f[1] + "|" + f[3]] = {f[2], f[4], f[9], f[10], f[11], f[12]};
  }
  return out;
}

// The sixdof runs every test starts from: OUT/atmos-01.csv, OUT/atmos-02.csv,
// and the direct comparison of atmos-02 (OUT/direct/summary.csv).
class CompareResults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(scratch("compare_results"));
    const Outcome run = run_cli("run atmos-01 atmos-02 -q -o " + (*root_ / "run").string() + " " + kDataOpt);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const Outcome direct = run_cli("compare atmos-02 -q -o " + (*root_ / "direct").string() + " " + kDataOpt);
    ASSERT_EQ(direct.exit_code, 0) << direct.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static fs::path root() { return *root_; }
  static std::string run_csv(const std::string& id) { return read_text(*root_ / "run" / (id + ".csv")); }
  static fs::path dir(const std::string& name) {
    fs::create_directories(*root_ / name);
    return *root_ / name;
  }

 private:
  static fs::path* root_;
};
fs::path* CompareResults::root_ = nullptr;

// (a) JSBSim's check-case scripts write Atmos_02_JSBSim.csv with a "Time" column.
TEST_F(CompareResults, JsbsimStyleFileIsJudgedOnEverySignalItRecords) {
  const fs::path results = dir("jsbsim");
  write_text(results / "Atmos_02_JSBSim.csv", replaced(run_csv("atmos-02"), "time,", "Time,"));
  const fs::path out = root() / "jsbsim_out";
  const Outcome o = run_cli("compare atmos-02 --results " + results.string() + " -o " + out.string() + " " + kDataOpt);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("atmos-02: " + (results / "Atmos_02_JSBSim.csv").string() +
                          ": time column 'Time'; 36 of 36 columns used\n"),
            std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("not used"), std::string::npos) << o.output;
  const std::map<std::string, SummaryRow> rows = summary_rows(out / "summary.csv");
  ASSERT_GT(rows.size(), 100u);  // case 2: five SIMs, ~30 signals each
  const std::vector<std::string> ours = split(lines(run_csv("atmos-02")).front());
  for (const auto& [key, row] : rows) {
    EXPECT_TRUE(row.verdict == "inside" || row.verdict == "outside" || row.verdict == "single SIM") << key << " " << row.verdict;
    const std::string signal = split(key, '|')[1];
    EXPECT_NE(std::find(ours.begin(), ours.end(), signal), ours.end()) << signal;
  }
  // The file holds sixdof's run bit for bit (shortest round-trip digits):
  // the same summary as comparing the run itself.
  EXPECT_EQ(read_text(out / "summary.csv"), read_text(root() / "direct" / "summary.csv"));
}

// (b) The same run in SI units: every English column converted by the test
// with the exact definitions, written with shortest round-trip digits.
TEST_F(CompareResults, SiUnitCopyGetsTheVerdictsAndDeviationsOfTheEnglishOne) {
  struct ToSi {
    const char* english;
    const char* si;
    double factor;
    bool divide;  // si = english / factor (K = R / 1.8), else english * factor
  };
  const std::array<ToSi, 12> table{{
      {"ft", "m", units::kFtToM, false},
      {"ft_s", "m_s", units::kFtToM, false},
      {"ft_s2", "m_s2", units::kFtToM, false},
      {"ft_min", "m_s", units::kFtPerMinToMPerS, false},
      {"nmi_h", "m_s", units::kKnotToMPerS, false},
      {"deg", "rad", units::kDegToRad, false},
      {"deg_s", "rad_s", units::kDegToRad, false},
      {"slug_ft3", "kg_m3", units::kSlugPerFt3ToKgPerM3, false},
      {"lbf_ft2", "Pa", units::kLbfPerFt2ToPa, false},
      {"lbf", "N", units::kLbfToN, false},
      {"ftlbf", "N_m", units::kFtLbfToNm, false},
      {"dgR", "K", units::kRankinePerKelvin, true},
  }};
  const sixdof::TimeHistory en = sixdof::reference::read_nesc_csv(root() / "run" / "atmos-02.csv");
  // name -> (SI name, factor); by hand, not by the library's name parser.
  std::vector<std::string> si_names;
  std::vector<const ToSi*> conversions;  // nullptr: kept (mach)
  for (const std::string& n : en.names) {
    std::string si = n;
    const ToSi* conversion = nullptr;
    for (const ToSi& t : table)
      for (const char* axis : {"", "_X", "_Y", "_Z", "_Roll", "_Pitch", "_Yaw", "_L", "_M", "_N"}) {
        const std::string suffix = std::string("_").append(t.english).append(axis);
        if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) {
          si = n.substr(0, n.size() - suffix.size()) + "_" + t.si + axis;
          conversion = &t;
        }
      }
    EXPECT_TRUE(si != n || n == "mach") << n;  // every column but Mach changes its unit
    si_names.push_back(si);
    conversions.push_back(conversion);
  }
  std::string text = "time_s";
  for (const std::string& n : si_names) text += "," + n;
  text += "\n";
  for (std::size_t i = 0; i < en.rows(); ++i) {
    text += shortest(en.time_s[i]);
    for (std::size_t k = 0; k < en.names.size(); ++k) {
      text += ',';
      const double v = en.columns[k][i];
      const ToSi* c = conversions[k];
      text += shortest(!c ? v : c->divide ? v / c->factor : v * c->factor);
    }
    text += "\n";
  }
  const fs::path results = dir("si");
  write_text(results / "atmos-02.csv", text);
  const fs::path out = root() / "si_out";
  const Outcome o = run_cli("compare atmos-02 --results " + results.string() + " -o " + out.string() + " " + kDataOpt);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("time column 'time_s'; 36 of 36 columns used (35 converted: m -> ft, "), std::string::npos)
      << o.output;

  // Tolerance on each deviation. The CSV digits add nothing (sixdof and this
  // test print shortest round-trip, strtod reads the same double back); the
  // arithmetic does: the test's multiplication, the reader's division and, for
  // dgR and the derived factors, the rounding of the factor, at most 3
  // roundings of u = 2^-53 relative to |x| <= M (the signal's largest
  // magnitude); the difference |ours - SIM| adds one rounding of u relative to
  // each of the two deviations. So |dev_si - dev_en| <= 3uM + 2uD < 4u(M + D).
  const double u = std::ldexp(1.0, -53);
  std::map<std::string, double> max_abs;
  for (std::size_t k = 0; k < en.names.size(); ++k)
    for (double v : en.columns[k]) max_abs[en.names[k]] = std::max(max_abs[en.names[k]], std::abs(v));
  const std::map<std::string, SummaryRow> en_rows = summary_rows(root() / "direct" / "summary.csv");
  const std::map<std::string, SummaryRow> si_rows = summary_rows(out / "summary.csv");
  ASSERT_EQ(si_rows.size(), en_rows.size());
  int differing = 0;
  for (const auto& [key, e] : en_rows) {
    SCOPED_TRACE(key);
    ASSERT_EQ(si_rows.count(key), 1u);
    const SummaryRow& s = si_rows.at(key);
    EXPECT_EQ(s.verdict, e.verdict);
    EXPECT_EQ(s.unit, e.unit);  // judged in the family's (English) unit
    EXPECT_EQ(s.family_spread, e.family_spread);  // from the SIM files alone
    EXPECT_EQ(s.tolerance, e.tolerance);
    EXPECT_EQ(s.floor, e.floor);
    const double de = std::stod(e.max_abs_dev), ds = std::stod(s.max_abs_dev);
    EXPECT_LE(std::abs(ds - de), 4.0 * u * (max_abs[split(key, '|')[1]] + de)) << de << " vs " << ds;
    differing += ds != de;
  }
  EXPECT_GT(differing, 0);  // the conversion did happen (rounding shows somewhere)
}

// (c) Which file holds a case.
TEST_F(CompareResults, FilesAreFoundByTheNescCaseNamingAndAmbiguityIsAnError) {
  const fs::path named = dir("named");
  write_text(named / "ATMOS_01_mytool.csv", run_csv("atmos-01"));
  const fs::path out = root() / "named_out";
  const Outcome o = run_cli("compare atmos-01 atmos-02 --results " + named.string() + " -o " + out.string() + " " + kDataOpt);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("sixdof: " + named.string() + ": no results file for case atmos-02 (atmos-02.csv or Atmos_02[_*].csv), skipped"),
            std::string::npos)
      << o.output;
  EXPECT_NE(read_text(out / "summary.csv").find("\natmos-01,"), std::string::npos);

  const fs::path two = dir("ambiguous");
  write_text(two / "atmos-01.csv", run_csv("atmos-01"));
  write_text(two / "atmos-02.csv", run_csv("atmos-02"));
  write_text(two / "Atmos_02_JSBSim.csv", replaced(run_csv("atmos-02"), "time,", "Time,"));
  const fs::path out2 = root() / "ambiguous_out";
  const Outcome a = run_cli("compare atmos-01 atmos-02 --results " + two.string() + " -o " + out2.string() + " " + kDataOpt);
  expect_one_clear_error(a, 2, {two.string(), "2 files hold results for case atmos-02 (Atmos_02_JSBSim.csv, atmos-02.csv)"});
  const std::string summary = read_text(out2 / "summary.csv");
  EXPECT_NE(summary.find("\natmos-01,"), std::string::npos) << summary;  // the other case is still compared
  EXPECT_EQ(summary.find("\natmos-02,"), std::string::npos) << summary;
}

// (d) Nothing to compare is bad input, not an empty success.
TEST_F(CompareResults, MissingFolderOrNoMatchingFileIsOneErrorNamingTheFolder) {
  const fs::path absent = root() / "absent";
  expect_one_clear_error(run_cli("compare atmos-01 --results " + absent.string() + " " + kDataOpt), 2,
                         {"sixdof: error: " + absent.string() + ": results folder does not exist"});
  const fs::path other = dir("other");
  write_text(other / "Atmos_03_tool.csv", run_csv("atmos-01"));
  write_text(other / "notes.txt", "results of case 1 are elsewhere\n");
  const Outcome o = run_cli("compare atmos-01 atmos-02 --results " + other.string() + " -o " + (root() / "other_out").string() +
                            " " + kDataOpt);
  expect_one_clear_error(o, 2, {"sixdof: error: " + other.string() + ": no results file for any requested case",
                                "atmos-01.csv or Atmos_01[_*].csv"});
  EXPECT_EQ(o.output.find("skipped"), std::string::npos) << o.output;  // the error says it all
}

// (e) Columns that cannot be used are listed with the reason, on stderr and
// in OUT/results_columns.csv; they change nothing else.
TEST_F(CompareResults, UnusableColumnsAreListedWithTheirReason) {
  const std::vector<std::string> rows = lines(run_csv("atmos-02"));
  const std::vector<std::string> header = split(rows.front());
  const std::size_t alt = static_cast<std::size_t>(std::find(header.begin(), header.end(), "altitudeMsl_ft") - header.begin());
  ASSERT_LT(alt, header.size());
  std::string text = rows.front() + ",altitudeMsl_m,foo_furlong,eiAccel_m_s2_X,altitudemsl_ft\n";
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double alt_ft = std::stod(split(rows[i])[alt]);
    text += rows[i] + "," + shortest(alt_ft * units::kFtToM) + ",1,2,3\n";
  }
  const fs::path results = dir("unusable");
  const fs::path file = results / "Atmos_02_tool.csv";
  write_text(file, text);
  const fs::path out = root() / "unusable_out";
  const Outcome o = run_cli("compare atmos-02 --results " + results.string() + " -o " + out.string() + " " + kDataOpt);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string prefix = "sixdof: " + file.string() + ": column '";
  for (const std::string& line :
       {prefix + "altitudeMsl_m' not used: duplicate of altitudeMsl_ft after conversion to ft: 'altitudeMsl_ft' is used (already in ft)",
        prefix + "foo_furlong' not used: unknown unit suffix 'furlong'",
        prefix + "eiAccel_m_s2_X' not used: signal eiAccel X is not in the reference family of atmos-02 (no SIM records it)",
        prefix + "altitudemsl_ft' not used: unknown signal name 'altitudemsl'"})
    EXPECT_NE(o.output.find(line), std::string::npos) << line << "\n" << o.output;
  EXPECT_NE(o.output.find("36 of 40 columns used, 4 not used"), std::string::npos) << o.output;
  const std::string columns = read_text(out / "results_columns.csv");
  EXPECT_EQ(count(columns, "\n"), 42) << columns;  // header, time, 40 columns
  EXPECT_NE(columns.find("atmos-02," + file.string() + ",foo_furlong,,,,unknown unit suffix 'furlong'\n"), std::string::npos)
      << columns;
  EXPECT_NE(columns.find("atmos-02," + file.string() + ",altitudeMsl_ft,altitudeMsl_ft,ft,ft,\n"), std::string::npos) << columns;
  // The extra columns change no verdict and no deviation.
  EXPECT_EQ(read_text(out / "summary.csv"), read_text(root() / "direct" / "summary.csv"));
}

}  // namespace
