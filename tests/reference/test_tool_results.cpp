// Another tool's results (reference/tool_results.hpp): which file holds a
// case, the time-column spellings, unit suffixes and their conversion into
// the family's units, and the reason for every column that is not used.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#include "core/math/units.hpp"
#include "reference/tool_results.hpp"

namespace fs = std::filesystem;
using sixdof::TimeHistory;
using namespace sixdof::reference;
namespace units = sixdof::units;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sixdof_tool_results_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void touch(const fs::path& f) { std::ofstream(f) << "time,x_ft\n0,1\n"; }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// A two-SIM family of four signals, 0..1 s every 0.5 s.
std::vector<std::pair<std::string, TimeHistory>> family() {
  TimeHistory th;
  th.time_s = {0.0, 0.5, 1.0};
  th.names = {"altitudeMsl_ft", "eulerAngle_deg_Yaw", "mach", "ambientTemperature_dgR"};
  th.units = {"ft", "deg", "nd", "dgR"};
  th.columns = {{1000.0, 990.0, 960.0}, {10.0, 20.0, 30.0}, {0.5, 0.6, 0.7}, {518.67, 518.0, 517.0}};
  return {{"01", th}, {"02", th}};
}

const ColumnUse& use_of(const ToolResults& r, const std::string& column) {
  for (const ColumnUse& u : r.columns)
    if (u.column == column) return u;
  throw std::runtime_error("no column " + column);
}

const std::vector<double>& values(const ToolResults& r, const std::string& signal) {
  const long k = r.history.find(signal);
  if (k < 0) throw std::runtime_error("no signal " + signal);
  return r.history.columns[static_cast<std::size_t>(k)];
}

ToolResults map_text(const std::string& text, const std::vector<std::pair<std::string, TimeHistory>>& sims) {
  NescCsvOptions o;
  o.any_time_spelling = true;
  return map_to_family("atmos-02", "results.csv", parse_nesc_csv(text, "results.csv", o), sims);
}

}  // namespace

TEST(ToolResultsNaming, CaseIdOrNescNameWithoutRegardToCase) {
  for (const char* name : {"atmos-02.csv", "ATMOS-02.CSV", "Atmos_02.csv", "atmos_02.csv", "Atmos_02_JSBSim.csv",
                           "atmos-02_run1.csv", "Atmos_02-run1.csv", "Atmos_02.run1.csv"})
    EXPECT_TRUE(is_results_file_for(name, "atmos-02")) << name;
  for (const char* name : {"Atmos_020.csv", "Atmos_2.csv", "Atmos_02x.csv", "Atmos_02.txt", "Atmos_02_JSBSim.csv.bak",
                           "atmos-02", ".csv", "Atmos_01_JSBSim.csv", "case_02_TumblingBrick.csv", "Atmos_02csv"})
    EXPECT_FALSE(is_results_file_for(name, "atmos-02")) << name;
  EXPECT_TRUE(is_results_file_for("Orbit_07C_tool.csv", "orbit-07C"));
  EXPECT_TRUE(is_results_file_for("orbit_07c.csv", "orbit-07C"));
  EXPECT_FALSE(is_results_file_for("Orbit_07C_tool.csv", "orbit-07D"));
  EXPECT_FALSE(is_results_file_for("Orbit_07.csv", "orbit-07C"));
  EXPECT_TRUE(is_results_file_for("Atmos_13p1_sim_B.csv", "atmos-13p1"));
  EXPECT_FALSE(is_results_file_for("Atmos_13p1_sim_B.csv", "atmos-13p2"));
  EXPECT_EQ(results_file_names("orbit-07C"), "orbit-07C.csv or Orbit_07C[_*].csv");
}

TEST(ToolResultsNaming, FilesOfTheFolderPerCaseSortedAndAmbiguityNamed) {
  const fs::path dir = scratch("find");
  touch(dir / "atmos-02.csv");
  touch(dir / "Atmos_02_JSBSim.csv");
  touch(dir / "Atmos_01_JSBSim.csv");
  touch(dir / "notes.txt");
  fs::create_directories(dir / "case_09");
  touch(dir / "case_09" / "Atmos_09_sim_01.csv");  // subfolders are not searched
  const std::vector<CaseResultsFiles> found = find_results_files(dir, {"atmos-01", "atmos-02", "atmos-09"});
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].case_id, "atmos-01");
  ASSERT_EQ(found[0].files.size(), 1u);
  EXPECT_EQ(found[0].files[0], dir / "Atmos_01_JSBSim.csv");
  ASSERT_EQ(found[1].files.size(), 2u);
  EXPECT_EQ(found[1].files[0].filename(), "Atmos_02_JSBSim.csv");  // byte order: 'A' < 'a'
  EXPECT_EQ(found[1].files[1].filename(), "atmos-02.csv");
  EXPECT_TRUE(found[2].files.empty());
  const std::string msg = ambiguity_message(dir, found[1]);
  EXPECT_NE(msg.find(dir.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 files hold results for case atmos-02 (Atmos_02_JSBSim.csv, atmos-02.csv)"), std::string::npos) << msg;
  fs::remove_all(dir);
}

TEST(ToolResultsNaming, MissingFolderOrNoMatchingFileIsAnErrorNamingTheFolder) {
  const fs::path dir = scratch("none");
  touch(dir / "Atmos_03.csv");
  const std::string none = error_of([&] { find_results_files(dir, {"atmos-01", "atmos-02"}); });
  EXPECT_NE(none.find(dir.string() + ": no results file for any requested case"), std::string::npos) << none;
  EXPECT_NE(none.find("atmos-01.csv or Atmos_01[_*].csv"), std::string::npos) << none;
  const std::string missing = error_of([&] { find_results_files(dir / "absent", {"atmos-01"}); });
  EXPECT_EQ(missing, (dir / "absent").string() + ": results folder does not exist");
  const std::string file = error_of([&] { find_results_files(dir / "Atmos_03.csv", {"atmos-03"}); });
  EXPECT_NE(file.find("not a folder"), std::string::npos) << file;
  fs::remove_all(dir);
}

TEST(ToolResultsUnits, SignalNamesSplitIntoSignalUnitAndAxis) {
  struct Expect {
    const char* name;
    const char* signal;
    const char* unit;
    const char* axis;
  };
  for (const Expect& e : {Expect{"feVelocity_ft_s_X", "feVelocity", "ft_s", "X"},
                          Expect{"aero_bodyMoment_ftlbf_N", "aero_bodyMoment", "ftlbf", "N"},
                          Expect{"aero_bodyMoment_N_m_N", "aero_bodyMoment", "N_m", "N"},
                          Expect{"aero_bodyForce_N_X", "aero_bodyForce", "N", "X"},
                          Expect{"altitudeMsl_m", "altitudeMsl", "m", ""},
                          Expect{"ambientPressure_psf", "ambientPressure", "psf", ""},
                          Expect{"ambientTemperature_R", "ambientTemperature", "R", ""},
                          Expect{"bodyAngularRateWrtEi_rad_s_Roll", "bodyAngularRateWrtEi", "rad_s", "Roll"},
                          Expect{"mach", "mach", "nd", ""}, Expect{"time", "time", "s", ""},
                          Expect{"altitudeMsl_furlong", "altitudeMsl_furlong", "", ""}}) {
    const SignalName s = split_signal_name(e.name);
    EXPECT_EQ(s.signal, e.signal) << e.name;
    EXPECT_EQ(s.unit, e.unit) << e.name;
    EXPECT_EQ(s.axis, e.axis) << e.name;
  }
}

TEST(ToolResultsUnits, ConversionUsesTheExactDefinitions) {
  auto conv = [](double v, const char* from, const char* to) {
    const UnitInfo* f = find_unit(from);
    const UnitInfo* t = find_unit(to);
    EXPECT_TRUE(f && t) << from << " " << to;
    return f && t ? convert_unit(v, *f, *t) : 0.0;
  };
  // One rounding from SI: the division by the exact definition itself.
  EXPECT_EQ(conv(1000.0, "m", "ft"), 1000.0 / 0.3048);
  EXPECT_EQ(conv(3.0, "ft", "m"), 3.0 * 0.3048);
  EXPECT_DOUBLE_EQ(conv(10.0, "N", "lbf"), 10.0 / (0.45359237 * 9.80665));
  EXPECT_DOUBLE_EQ(conv(1.0, "slug", "kg"), 0.45359237 * 9.80665 / 0.3048);
  EXPECT_DOUBLE_EQ(conv(288.15, "K", "dgR"), 288.15 * 1.8);  // a factor: Rankine and kelvin share their zero
  EXPECT_DOUBLE_EQ(conv(100.0, "Pa", "lbf_ft2"), 100.0 * 0.3048 * 0.3048 / (0.45359237 * 9.80665));
  EXPECT_DOUBLE_EQ(conv(1.0, "kg_m3", "slug_ft3"), 0.3048 * 0.3048 * 0.3048 / (0.45359237 * 9.80665 / 0.3048));
  EXPECT_DOUBLE_EQ(conv(1.0, "m_s", "ft_min"), 60.0 / 0.3048);
  EXPECT_DOUBLE_EQ(conv(1852.0 / 3600.0, "m_s", "nmi_h"), 1.0);
  EXPECT_DOUBLE_EQ(conv(units::kPi, "rad", "deg"), 180.0);
  EXPECT_DOUBLE_EQ(conv(1.0, "N_m", "ftlbf"), 1.0 / (0.45359237 * 9.80665 * 0.3048));
  // Units of the same size: the value itself, not a round trip through SI.
  const double v = 0.1234567890123456789;
  EXPECT_EQ(conv(v, "psf", "lbf_ft2"), v);
  EXPECT_EQ(conv(v, "ft", "ft"), v);
  EXPECT_EQ(find_unit("furlong"), nullptr);
  EXPECT_EQ(find_unit("n"), nullptr);  // case-sensitive: newton is N
  EXPECT_NE(find_unit("m")->quantity, find_unit("deg")->quantity);
}

TEST(ToolResultsRead, TimeSpellingsOfOtherToolsAreAcceptedOnlyWhenAsked) {
  for (const char* t : {"time", "Time", "TIME", "time_s", "Time_s"}) {
    const std::string text = std::string(t) + ",altitudeMsl_ft\n0,1\n0.5,2\n";
    NescCsvOptions o;
    o.any_time_spelling = true;
    const NescCsvRead r = parse_nesc_csv(text, "t.csv", o);
    EXPECT_EQ(r.history.time_s, (std::vector<double>{0.0, 0.5})) << t;
    EXPECT_EQ(r.history.names, std::vector<std::string>{"altitudeMsl_ft"}) << t;
    EXPECT_EQ(r.fields.front(), NescCsvRead::kTimeField) << t;
    if (std::string(t) != "time") {  // the NESC reader itself stays strict
      EXPECT_NE(error_of([&] { parse_nesc_csv(text, "t.csv"); }).find("missing 'time' column"), std::string::npos) << t;
    }
  }
  NescCsvOptions o;
  o.any_time_spelling = true;
  const std::string err = error_of([&] { parse_nesc_csv("times,x_ft\n0,1\n", "t.csv", o); });
  EXPECT_NE(err.find("t.csv:1: missing 'time' column in header (accepted: time, Time, TIME, time_s"), std::string::npos) << err;
}

TEST(ToolResultsRead, ColumnsAreConvertedIntoTheFamilysUnits) {
  const double alt_m[] = {304.8, 301.752, 292.608};
  std::ostringstream text;
  text << std::setprecision(17);  // round-trip digits: the file holds these doubles exactly
  text << "Time,altitudeMsl_m,eulerAngle_rad_Yaw,mach,ambientTemperature_K\n";
  for (int i = 0; i < 3; ++i)
    text << 0.5 * i << ',' << alt_m[i] << ',' << 0.1 * (i + 1) << ',' << 0.5 + 0.1 * i << ',' << 288.15 - i << '\n';
  const ToolResults r = map_text(text.str(), family());
  EXPECT_TRUE(r.has_family);
  EXPECT_TRUE(r.unused().empty());
  EXPECT_EQ(r.count_used(), 4u);
  EXPECT_EQ(r.count_converted(), 3u);  // mach is dimensionless in both
  EXPECT_EQ(r.history.names,
            (std::vector<std::string>{"altitudeMsl_ft", "eulerAngle_deg_Yaw", "mach", "ambientTemperature_dgR"}));
  EXPECT_EQ(r.history.units, (std::vector<std::string>{"ft", "deg", "nd", "dgR"}));
  EXPECT_EQ(r.history.time_s, (std::vector<double>{0.0, 0.5, 1.0}));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(values(r, "altitudeMsl_ft")[i], alt_m[i] / units::kFtToM);
    EXPECT_EQ(values(r, "eulerAngle_deg_Yaw")[i], 0.1 * (i + 1) / units::kDegToRad);
    EXPECT_EQ(values(r, "mach")[i], 0.5 + 0.1 * i);
    EXPECT_DOUBLE_EQ(values(r, "ambientTemperature_dgR")[i], (288.15 - i) * 1.8);
  }
  EXPECT_EQ(use_of(r, "Time").signal, "time");
  EXPECT_EQ(use_of(r, "altitudeMsl_m").signal, "altitudeMsl_ft");
  EXPECT_EQ(use_of(r, "altitudeMsl_m").from_unit, "m");
  EXPECT_EQ(use_of(r, "altitudeMsl_m").to_unit, "ft");
  EXPECT_FALSE(use_of(r, "mach").converted());
  const std::string line = describe(r);
  EXPECT_NE(line.find("time column 'Time'; 4 of 4 columns used (3 converted: m -> ft, rad -> deg, K -> dgR)"),
            std::string::npos)
      << line;
}

TEST(ToolResultsRead, EveryUnusableColumnHasItsReason) {
  const std::string text =
      "time,altitudeMsl_m,altitudeMsl_ft,foo_furlong,alpha,bogusSignal_ft,eiPosition_ft_X,eulerAngle_m_Yaw,mach,"
      "mach,TIME,ambientTemperature_K,ambientTemperature_R\n"
      "0,1,2,3,4,5,6,7,8,9,10,11,12\n";
  const ToolResults r = map_text(text, family());
  auto reason = [&](const std::string& c) { return use_of(r, c).reason; };
  auto contains = [](const std::string& s, const std::string& part) {
    return ::testing::AssertionResult(s.find(part) != std::string::npos) << "'" << part << "' not in '" << s << "'";
  };
  // The one already in the family's unit wins, wherever it stands.
  EXPECT_TRUE(use_of(r, "altitudeMsl_ft").used());
  EXPECT_TRUE(contains(reason("altitudeMsl_m"),
                       "duplicate of altitudeMsl_ft after conversion to ft: 'altitudeMsl_ft' is used (already in ft)"));
  // Neither in the family's unit: the first in the file.
  EXPECT_TRUE(use_of(r, "ambientTemperature_K").used());
  EXPECT_TRUE(contains(reason("ambientTemperature_R"), "'ambientTemperature_K' is used (first in the file)"));
  EXPECT_TRUE(contains(reason("foo_furlong"), "unknown unit suffix 'furlong'"));
  EXPECT_TRUE(contains(reason("alpha"), "no unit suffix"));
  EXPECT_TRUE(contains(reason("bogusSignal_ft"), "unknown signal name 'bogusSignal'"));
  EXPECT_TRUE(contains(reason("eiPosition_ft_X"), "signal eiPosition X is not in the reference family of atmos-02"));
  EXPECT_TRUE(contains(reason("eulerAngle_m_Yaw"), "unit 'm' (length) cannot be converted to 'deg' (angle) of eulerAngle_deg_Yaw"));
  EXPECT_TRUE(contains(reason("TIME"), "a second time column: 'time' is used"));
  // The repeat (second field of the name) is the one not used.
  const auto second_mach = std::find_if(r.columns.rbegin(), r.columns.rend(), [](const ColumnUse& u) { return u.column == "mach"; });
  EXPECT_TRUE(contains(second_mach->reason, "repeated column name: the first 'mach' is used"));
  EXPECT_EQ(r.unused().size(), 9u);
  EXPECT_EQ(r.history.names, (std::vector<std::string>{"altitudeMsl_ft", "mach", "ambientTemperature_dgR"}));
  EXPECT_EQ(values(r, "altitudeMsl_ft")[0], 2.0);
  EXPECT_EQ(values(r, "mach")[0], 8.0);

  std::ostringstream csv;
  write_results_columns_csv(csv, {r});
  const std::string out = csv.str();
  EXPECT_EQ(out.substr(0, out.find('\n')), "case,file,column,signal,from_unit,to_unit,reason");
  EXPECT_NE(out.find("atmos-02,results.csv,altitudeMsl_m,,m,,duplicate of altitudeMsl_ft"), std::string::npos) << out;
  EXPECT_NE(out.find("atmos-02,results.csv,altitudeMsl_ft,altitudeMsl_ft,ft,ft,\n"), std::string::npos) << out;
  EXPECT_NE(out.find("atmos-02,results.csv,time,time,s,s,\n"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 14);  // header + 13 fields
}

TEST(ToolResultsRead, WithoutReferenceRecordsTheColumnsAreKeptAsWritten) {
  const ToolResults r = map_text("time_s,gePosition_m_X,whatever\n0,1,2\n60,3,4\n", {});
  EXPECT_FALSE(r.has_family);
  EXPECT_TRUE(r.unused().empty());
  EXPECT_EQ(r.history.names, (std::vector<std::string>{"gePosition_m_X", "whatever"}));
  EXPECT_EQ(r.history.time_s, (std::vector<double>{0.0, 60.0}));
  EXPECT_NE(describe(r).find("no reference records for atmos-02: its 2 columns are not checked"), std::string::npos) << describe(r);
}
