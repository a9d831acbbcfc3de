// The sixdof executable end to end: the command contract (files written) and
// bad input (one clear message naming the file and the problem, non-zero exit).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/history_difference.hpp"
#include "../support/shell.hpp"
#include "batch/batch_store.hpp"
#include "outputs/hdf5_store.hpp"
#include "reference/nesc_csv.hpp"

namespace fs = std::filesystem;

namespace {

using sixdof::test::Outcome;
using sixdof::test::run_cli;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sixdof_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

const std::string kData = std::string("--data ") + SIXDOF_TEST_DATA_DIR;
const std::string kFixtures = SIXDOF_TEST_FIXTURES_DIR;

}  // namespace

TEST(Cli, CasesListsAllFortyThreeDefinitions) {
  const Outcome o = run_cli("cases -q");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* id : {"atmos-01", "atmos-13p1", "atmos-17", "orbit-01", "orbit-03A", "orbit-09D", "orbit-full"})
    EXPECT_NE(o.output.find(id), std::string::npos) << id;
}

TEST(Cli, RunWritesNescCsvAndHdf5) {
  const fs::path out = fresh_dir("run");
  const Outcome o = run_cli("run atmos-01 atmos-10 -q " + kData + " -o " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* id : {"atmos-01", "atmos-10"}) {
    const sixdof::TimeHistory csv = sixdof::reference::read_nesc_csv(out / (std::string(id) + ".csv"));
    EXPECT_EQ(csv.rows(), 301u);
    EXPECT_GE(csv.find("eiPosition_ft_X"), 0);
    EXPECT_GE(csv.find("trueAirspeed_nmi_h"), 0);
    const sixdof::TimeHistory h5 = sixdof::read_time_history_h5(out / (std::string(id) + ".h5"));
    ASSERT_EQ(h5.rows(), csv.rows());
    // Both files carry the same numbers: the CSV prints shortest round-trip digits.
    const long k = h5.find("altitudeMsl_ft");
    ASSERT_GE(k, 0);
    EXPECT_EQ(h5.columns[static_cast<std::size_t>(k)], csv.columns[static_cast<std::size_t>(csv.find("altitudeMsl_ft"))]);
    EXPECT_EQ(h5.units[static_cast<std::size_t>(k)], "ft");
  }
  fs::remove_all(out);
}

TEST(Cli, CheckWritesSummary) {
  const fs::path out = fresh_dir("check");
  const Outcome o = run_cli("check --all -q " + kData + " -o " + out.string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  // The known F-16 deviations (tests/cases) make --require-inside fail: exit 3.
  EXPECT_NE(o.output.find("outside: "), std::string::npos) << o.output;
  EXPECT_TRUE(fs::exists(out / "summary.csv"));
  EXPECT_TRUE(fs::exists(out / "check.h5"));
  EXPECT_TRUE(fs::exists(out / "atmos-09.csv"));
  EXPECT_FALSE(fs::exists(out / "atmos-09.h5"));  // every case is in check.h5
  fs::remove_all(out);
}

TEST(Cli, UnknownCaseIdIsOneClearError) {
  const Outcome o = run_cli("run atmos-99 -o /tmp/unused " + kData);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("unknown case id 'atmos-99'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("atmos-09"), std::string::npos) << "lists the known ids";
}

TEST(Cli, MissingDataDirectoryNamesItAndItsSource) {
  const Outcome o = run_cli("run atmos-01 -o /tmp/unused --data /no/such/nesc");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("/no/such/nesc"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("--data"), std::string::npos) << o.output;
}

TEST(Cli, NotYetRunnableCaseSaysWhy) {
  const Outcome o = run_cli("run atmos-01 -o /tmp/unused " + kData + " --cases " + kFixtures + "/cases_bad/not_runnable");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("fixture: a case defined but not runnable"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("not runnable yet"), std::string::npos) << o.output;
}

TEST(Cli, MalformedScenarioNamesFileAndLine) {
  const Outcome o = run_cli("cases --cases " + kFixtures + "/cases_bad/syntax");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("cases_bad/syntax/atmos-01.toml:18"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("not valid TOML"), std::string::npos) << o.output;
}

TEST(Cli, UnknownScenarioKeyIsRejectedNotIgnored) {
  const Outcome o = run_cli("cases --cases " + kFixtures + "/cases_bad/unknown_key");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("atmos-01.toml:45"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("unknown key 'altitude_ft' in [initial]"), std::string::npos) << o.output;
}

TEST(Cli, MissingModelFileFailsTheCaseAndNamesTheFile) {
  const fs::path out = fresh_dir("missing_model");
  const Outcome o = run_cli("run atmos-01 " + kData + " --cases " + kFixtures + "/cases_bad/missing_model -o " + out.string());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.output.find("no_such_aero.dml"), std::string::npos) << o.output;
  // The failure is stored with the case, not lost.
  const auto attrs = sixdof::read_root_attributes_h5(out / "atmos-01.h5");
  bool has_status = false;
  for (const auto& [k, v] : attrs)
    if (k == "status") has_status = v.find("no_such_aero.dml") != std::string::npos;
  EXPECT_TRUE(has_status);
  fs::remove_all(out);
}

TEST(Cli, BadOptionValueIsOneClearError) {
  const Outcome o = run_cli("run atmos-01 -o /tmp/unused " + kData + " --atmosphere table-0m");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("atmosphere form 'table-0m'"), std::string::npos) << o.output;
}

TEST(Cli, DavemlCheckRunsEveryStaticShotOfTheF16Files) {
  const std::string dir = std::string(SIXDOF_TEST_DATA_DIR) + "/models/F16_package/F16_S119_source/";
  for (const char* f : {"F16_aero.dml", "F16_prop.dml", "F16_inertia.dml", "F16_control.dml", "F16_gnc.dml"}) {
    const Outcome o = run_cli("daveml-check -q " + dir + f);
    EXPECT_EQ(o.exit_code, 0) << f << "\n" << o.output;
    EXPECT_NE(o.output.find(", 0 failed"), std::string::npos) << f << "\n" << o.output;
  }
  const Outcome missing = run_cli("daveml-check /no/such/model.dml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/no/such/model.dml"), std::string::npos) << missing.output;
}

TEST(Cli, TrimPrintsTheThreeDefinitionsAndSimFivesPitch) {
  const Outcome o = run_cli("trim atmos-11 " + kData);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* d : {"zero-inertial-rate", "follow-earth-curvature-pitch", "hold-local-level"})
    EXPECT_NE(o.output.find(std::string("definition ") + d), std::string::npos) << d;
  // The pitch of the last block (hold-local-level, SIM 5's definition) is
  // within issue 4's 0.001 deg of SIM 5's trimmed 2.6389261 deg (its t = 0 row).
  const std::size_t block = o.output.find("definition hold-local-level");
  const std::size_t at = o.output.find("pitch", block);
  ASSERT_NE(at, std::string::npos);
  const double pitch_deg = std::stod(o.output.substr(o.output.find_first_of("0123456789-", at + 5)));
  EXPECT_NEAR(pitch_deg, 2.6389261150480663, 0.001);
  const Outcome bad = run_cli("trim atmos-09 " + kData);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("not an aircraft case"), std::string::npos) << bad.output;
}

TEST(Cli, McRunsLanePacksByDefaultAndNoLanesAgreesToTheLaneContract) {
  const fs::path d = fresh_dir("lanes");
  fs::create_directories(d);
  std::ofstream(d / "s.toml") << "name = \"cli-lanes\"\ncases = [\"atmos-09\"]\n[grid]\nintegrator = [\"rk4\"]\n"
                                 "step_s = [0.05]\n[monte_carlo]\nsamples = 9\nseed = 5\n[[monte_carlo.dispersion]]\n"
                                 "parameter = \"initial.velocity_ned_ft_s.E\"\ndistribution = \"normal\"\nsigma = 10.0\n";
  const Outcome a = run_cli("mc " + (d / "s.toml").string() + " -q " + kData + " -o " + (d / "a.h5").string());
  const Outcome b =
      run_cli("mc " + (d / "s.toml").string() + " -q --no-lanes " + kData + " -o " + (d / "b.h5").string());
  EXPECT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(b.exit_code, 0) << b.output;
  // Sample 0 runs first (it fixes the store layout); samples 1-8 make one pack of 8.
  EXPECT_NE(a.output.find("8 in lane packs"), std::string::npos) << a.output;
  EXPECT_NE(b.output.find("0 in lane packs"), std::string::npos) << b.output;
  for (std::size_t v = 0; v < 9; ++v) {
    const sixdof::test::HistoryDifference h = sixdof::test::history_difference(
        sixdof::batch::read_variant_history(d / "a.h5", v), sixdof::batch::read_variant_history(d / "b.h5", v));
    EXPECT_LE(h.relative, 1e-12) << "variant " << v << ": " << h.where;
  }
  fs::remove_all(d);
}
