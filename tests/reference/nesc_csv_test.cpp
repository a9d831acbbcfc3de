// NESC CSV reader: real reference files (layouts, SIM05 quirks, speed) and
// malformed fixtures (each error names file and line).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "reference/nesc_csv.hpp"

namespace fs = std::filesystem;
using sixdof::TimeHistory;
using namespace sixdof::reference;

namespace {

const fs::path kData = SIXDOF_TEST_DATA_DIR;
const fs::path kFixtures = fs::path(SIXDOF_TEST_FIXTURES_DIR) / "reference";

fs::path case_file(const std::string& folder, const std::string& file) {
  return kData / "atmospheric" / folder / file;
}

// Cells of one line of a file, split by hand (independent of the reader).
std::vector<std::string> raw_line(const fs::path& file, std::size_t line_index) {
  std::ifstream in(file);
  std::string line;
  for (std::size_t i = 0; i <= line_index; ++i) std::getline(in, line);
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  return cells;
}

}  // namespace

TEST(ReferenceCsv, DataDirectoryIsPresent) {
  ASSERT_TRUE(fs::is_directory(kData / "atmospheric")) << kData;
}

TEST(ReferenceCsv, Sim05DuplicateColumnKeptOnce) {
  const fs::path f = case_file("case_01_DroppedSphere", "Atmos_01_sim_05.csv");
  const TimeHistory th = read_nesc_csv(f);
  const std::vector<std::string> header = raw_line(f, 0);
  ASSERT_EQ(header.size(), 38u);
  ASSERT_EQ(header.back(), "feVelocity_ft_s_Z");
  // 38 fields - time - the repeat = 36 signals, each name once.
  EXPECT_EQ(th.names.size(), 36u);
  EXPECT_EQ(std::count(th.names.begin(), th.names.end(), "feVelocity_ft_s_Z"), 1);
  EXPECT_EQ(th.rows(), 3001u);
  // The kept column is the first one (file field 13), checked on the last row.
  const std::vector<std::string> last = raw_line(f, 3001);
  EXPECT_EQ(th.columns[th.find("feVelocity_ft_s_Z")].back(), std::strtod(last[12].c_str(), nullptr));
}

TEST(ReferenceCsv, ColumnsAreLookedUpByNameNotPosition) {
  // Every cell of the first and last data rows equals strtod of the raw text
  // under the same header name, for each of the six layouts.
  for (const char* file : {"Atmos_01_sim_01.csv", "Atmos_01_sim_02.csv", "Atmos_01_sim_03.csv",
                           "Atmos_01_sim_04.csv", "Atmos_01_sim_05.csv", "Atmos_01_sim_06.csv"}) {
    const fs::path f = case_file("case_01_DroppedSphere", file);
    const TimeHistory th = read_nesc_csv(f);
    const std::vector<std::string> header = raw_line(f, 0);
    for (std::size_t row : {std::size_t{0}, th.rows() - 1}) {
      const std::vector<std::string> cells = raw_line(f, row + 1);
      ASSERT_EQ(cells.size(), header.size()) << file;
      EXPECT_EQ(th.time_s[row], std::strtod(cells[0].c_str(), nullptr)) << file;
      for (std::size_t k = 1; k < header.size(); ++k) {
        const long col = th.find(header[k]);
        ASSERT_GE(col, 0) << file << " " << header[k];
        if (std::find(header.begin(), header.begin() + k, header[k]) != header.begin() + k)
          continue;  // the repeat
        const double expect = std::strtod(cells[k].c_str(), nullptr);
        const double got = th.columns[col][row];
        EXPECT_EQ(got, expect) << file << " " << header[k];
        EXPECT_EQ(std::signbit(got), std::signbit(expect)) << file << " " << header[k];  // -0.0
      }
    }
  }
}

TEST(ReferenceCsv, HeaderLayoutsPerSimAreIdenticalAcrossCases) {
  // INVENTORY.md: H1..H6 have 31, 27, 22, 32, 38 (one repeat) and 37 fields.
  const std::map<std::string, std::size_t> signals_per_sim = {
      {"01", 30}, {"02", 26}, {"03", 21}, {"04", 31}, {"05", 36}, {"06", 36}};
  std::map<std::string, std::vector<std::string>> layout;
  std::size_t files = 0;
  for (const auto& folder : fs::directory_iterator(kData / "atmospheric")) {
    for (const SimFile& sf : find_sim_files(kData, folder.path().filename().string())) {
      const TimeHistory th = read_nesc_csv(sf.file);
      ++files;
      ASSERT_TRUE(signals_per_sim.count(sf.sim)) << sf.file;
      EXPECT_EQ(th.names.size(), signals_per_sim.at(sf.sim)) << sf.file;
      auto [it, inserted] = layout.emplace(sf.sim, th.names);
      if (!inserted) {
        EXPECT_EQ(th.names, it->second) << sf.file;
      }
      for (std::size_t k = 0; k < th.names.size(); ++k)
        EXPECT_FALSE(th.units[k].empty()) << sf.file << " " << th.names[k];
      for (const auto& c : th.columns) ASSERT_EQ(c.size(), th.rows()) << sf.file;
    }
  }
  EXPECT_GE(files, 60u);
}

TEST(ReferenceCsv, Sim05TimeIsSinglePrecisionSim06EndsWithDrift) {
  const TimeHistory s5 = read_nesc_csv(case_file("case_01_DroppedSphere", "Atmos_01_sim_05.csv"));
  std::size_t not_decimal = 0;
  for (double t : s5.time_s) {
    EXPECT_EQ(t, static_cast<double>(static_cast<float>(t)));  // exactly a float
    if (t != std::round(t * 100.0) / 100.0) ++not_decimal;
  }
  EXPECT_GT(not_decimal, 1000u);  // e.g. 0.009999999776482582, not 0.01
  const TimeHistory s6 = read_nesc_csv(case_file("case_01_DroppedSphere", "Atmos_01_sim_06.csv"));
  EXPECT_NE(s6.time_s.back(), 30.0);
  EXPECT_NEAR(s6.time_s.back(), 30.0, 1e-9);
}

// The largest reference file reads whole; its speed is a benchmark matter
// (tests never assert wall-clock times).
TEST(ReferenceCsv, ReadsLargeFile) {
  const fs::path f = case_file("case_03_TumblingBrickDamping", "Atmos_03_sim_05.csv");  // 2.1 MB
  const TimeHistory th = read_nesc_csv(f);
  ASSERT_EQ(th.rows(), 3001u);
  EXPECT_EQ(th.time_s.front(), 0.0);
  EXPECT_NEAR(th.time_s.back(), 30.0, 1e-6);  // SIM 05 keeps time in single precision
  for (std::size_t i = 1; i < th.rows(); ++i) ASSERT_GT(th.time_s[i], th.time_s[i - 1]) << "row " << i;
}

TEST(ReferenceCsv, UnitsFromNameSuffix) {
  const std::map<std::string, std::string> expect = {
      {"time", "s"},
      {"mach", "nd"},
      {"gePosition_ft_X", "ft"},
      {"feVelocity_ft_s_Z", "ft_s"},
      {"localGravity_ft_s2", "ft_s2"},
      {"altitudeMsl_ft", "ft"},
      {"longitude_deg", "deg"},
      {"eulerAngle_deg_Yaw", "deg"},
      {"bodyAngularRateWrtEi_deg_s_Roll", "deg_s"},
      {"altitudeRateWrtMsl_ft_min", "ft_min"},
      {"airDensity_slug_ft3", "slug_ft3"},
      {"ambientPressure_lbf_ft2", "lbf_ft2"},
      {"dynamicPressure_lbf_ft2", "lbf_ft2"},
      {"ambientTemperature_dgR", "dgR"},
      {"aero_bodyForce_lbf_Y", "lbf"},
      {"aero_bodyMoment_ftlbf_N", "ftlbf"},  // axis N, not newtons
      {"aero_bodyMoment_ftlbf_M", "ftlbf"},
      {"trueAirspeed_nmi_h", "nmi_h"},
      {"eiPosition_m_X", "m"},
      {"eiVelocity_m_s_Y", "m_s"},
      {"eiAccel_m_s2_Z", "m_s2"},
      {"eulerAngleWrtEi_rad_Pitch", "rad"},
      {"bodyAngularRateWrtEi_rad_s_Yaw", "rad_s"},
      {"gast_rad", "rad"},
      {"airDensity_kg_m3", "kg_m3"},
      {"ambientTemperature_dgK", "dgK"},
      {"thrust_N", "N"},
      {"somethingElse", ""},
      {"ft", ""},
  };
  for (const auto& [name, unit] : expect) EXPECT_EQ(unit_from_name(name), unit) << name;
}

TEST(ReferenceCsv, GoodFixtureParsesEveryNumberForm) {
  const TimeHistory th = read_nesc_csv(kFixtures / "good_small.csv");
  ASSERT_EQ(th.rows(), 3u);  // trailing blank lines ignored
  ASSERT_EQ(th.names, (std::vector<std::string>{"altitudeMsl_ft", "eulerAngle_deg_Yaw",
                                                "feVelocity_ft_s_Z", "mach"}));
  EXPECT_EQ(th.units, (std::vector<std::string>{"ft", "deg", "ft_s", "nd"}));
  EXPECT_EQ(th.time_s[1], 0.009999999776482582);
  EXPECT_EQ(th.columns[0][0], 1.2345678901234567E7);
  EXPECT_EQ(th.columns[0][1], 12.5);  // "+12.5"
  EXPECT_EQ(th.columns[1][0], 0.0);
  EXPECT_TRUE(std::signbit(th.columns[1][0]));  // "-0.0"
  EXPECT_EQ(th.columns[1][1], -179.5);          // " -179.5 "
  EXPECT_EQ(th.columns[2][0], 1E-20);
  EXPECT_EQ(th.columns[2][1], -2.5E-3);  // the first feVelocity_ft_s_Z, not the repeat
  EXPECT_EQ(th.columns[2][2], 4.0);
}

TEST(ReferenceCsv, CrlfLineEndings) {
  const TimeHistory th = parse_nesc_csv("time,mach\r\n0,0.5\r\n0.1,0.25\r\n", "inline.csv");
  ASSERT_EQ(th.rows(), 2u);
  EXPECT_EQ(th.names, std::vector<std::string>{"mach"});
  EXPECT_EQ(th.columns[0][1], 0.25);
}

namespace {

struct BadCase {
  const char* file;
  std::size_t line;
  const char* words;  // must appear in the message
};

}  // namespace

class ReferenceCsvMalformed : public ::testing::TestWithParam<BadCase> {};

TEST_P(ReferenceCsvMalformed, ErrorNamesFileLineAndProblem) {
  const BadCase& bc = GetParam();
  const fs::path f = kFixtures / bc.file;
  ASSERT_TRUE(fs::exists(f)) << f;
  try {
    read_nesc_csv(f);
    FAIL() << "no CsvError for " << f;
  } catch (const CsvError& e) {
    EXPECT_EQ(e.file(), f);
    EXPECT_EQ(e.line(), bc.line) << e.what();
    const std::string msg = e.what();
    EXPECT_NE(msg.find(f.string() + ":" + std::to_string(bc.line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(bc.words), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, ReferenceCsvMalformed,
    ::testing::Values(BadCase{"empty.csv", 1, "empty file"},
                      BadCase{"header_only.csv", 2, "no data rows"},
                      BadCase{"no_time.csv", 1, "missing 'time' column"},
                      BadCase{"ragged_short.csv", 4, "ragged row: 2 fields, header has 3"},
                      BadCase{"ragged_long.csv", 3, "ragged row"},
                      BadCase{"non_numeric.csv", 5, "non-numeric cell in field 2 (altitudeMsl_ft): 'abc'"},
                      BadCase{"empty_cell.csv", 3, "empty cell in field 2"},
                      BadCase{"nan_cell.csv", 3, "non-finite value"},
                      BadCase{"trailing_garbage.csv", 3, "non-numeric cell"},
                      BadCase{"time_not_increasing.csv", 4, "does not increase"},
                      BadCase{"blank_line_inside.csv", 3, "blank line"},
                      BadCase{"empty_name.csv", 1, "empty column name"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

TEST(ReferenceCsv, MissingFileIsCsvError) {
  const fs::path f = kFixtures / "does_not_exist.csv";
  try {
    read_nesc_csv(f);
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.csv"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(ReferenceCsv, FindSimFiles) {
  const std::vector<SimFile> c1 = find_sim_files(kData, "case_01_DroppedSphere");
  ASSERT_EQ(c1.size(), 6u);
  const std::vector<std::string> ids = {"01", "02", "03", "04", "05", "06"};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(c1[i].sim, ids[i]);
    EXPECT_EQ(c1[i].file.filename().string(), std::string("Atmos_01_sim_") + ids[i] + ".csv");
  }
  const std::vector<SimFile> c4 = find_sim_files(kData, "case_04_DroppedSphereRoundNonRotation");
  ASSERT_EQ(c4.size(), 4u);
  EXPECT_EQ(c4.front().sim, "02");

  // Case 17: only SIM06 is complete; SIM04/05 exist as sampled windows.
  const std::vector<SimFile> c17 = find_sim_files(kData, "case_17_TwoStageRocketToOrbit");
  ASSERT_EQ(c17.size(), 1u);
  EXPECT_EQ(c17[0].sim, "06");
  const std::vector<SimFile> s17 = find_sampled_sim_files(kData, "case_17_TwoStageRocketToOrbit");
  ASSERT_EQ(s17.size(), 2u);
  EXPECT_EQ(s17[0].sim, "04");
  EXPECT_EQ(s17[1].file.filename(), "Atmos_17_sim_05_sampled.csv");
  EXPECT_EQ(load_reference_sims(kData, "case_17_TwoStageRocketToOrbit").size(), 1u);
  const auto with_sampled = load_reference_sims(kData, "case_17_TwoStageRocketToOrbit", true);
  ASSERT_EQ(with_sampled.size(), 3u);
  EXPECT_EQ(with_sampled[0].first, "04");
  EXPECT_EQ(with_sampled[0].second.rows(), 169u);

  // Withheld or absent cases: no reference, no error.
  EXPECT_TRUE(find_sim_files(kData, "case_10_NorthwardCannonball").empty());
  EXPECT_TRUE(find_sim_files(kData, "case_99_Nothing").empty());
  EXPECT_TRUE(load_reference_sims(kData, "case_16_CircleEquatorDateLine").empty());
}

TEST(ReferenceCsv, FindSimFilesIgnoresStrayNames) {
  const fs::path dir =
      fs::temp_directory_path() / ("sixdof_ref_find_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "atmospheric" / "case_13p1_X");
  for (const char* n : {"Atmos_13p1_sim_02.csv", "Atmos_13p1_sim_05.csv", "Atmos_13p1_sim_5.csv",
                        "Atmos_13p2_sim_04.csv", "Atmos_13p1_sim_04_sampled.csv", "notes.txt",
                        "Atmos_13p1_sim_02.csv.bak"})
    std::ofstream(dir / "atmospheric" / "case_13p1_X" / n) << "time\n0\n";
  const std::vector<SimFile> files = find_sim_files(dir, "case_13p1_X");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].sim, "02");
  EXPECT_EQ(files[1].sim, "05");
  const std::vector<SimFile> sampled = find_sampled_sim_files(dir, "case_13p1_X");
  ASSERT_EQ(sampled.size(), 1u);
  EXPECT_EQ(sampled[0].sim, "04");
  fs::remove_all(dir);
}
