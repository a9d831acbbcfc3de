// `sixdof explain` end to end: the files it writes, their agreement, skipped
// cases, and bad input (exit 2 with a message naming the problem).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/shell.hpp"
#include "outputs/hdf5_store.hpp"

namespace {

namespace fs = std::filesystem;

using sixdof::test::Outcome;
constexpr auto sixdof = &::sixdof::test::run_cli;

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

const std::string kData = std::string("--data ") + SIXDOF_TEST_DATA_DIR;

TEST(ExplainCli, WritesTableAndStoreAndListsSkippedCases) {
  const fs::path out = fs::temp_directory_path() / ("sixdof_explain_cli_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const Outcome o = sixdof("explain atmos-04 atmos-10 orbit-01 -q " + kData + " -o " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::vector<std::string> csv = lines(out / "explain.csv");
  ASSERT_GE(csv.size(), 3u);
  EXPECT_EQ(csv[0], "case,sim,signal,explanation,fraction_explained,residual");
  std::size_t attributed = 0;
  bool skipped10 = false, skipped_orbit = false;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    if (csv[i].rfind("atmos-04,", 0) == 0) ++attributed;
    skipped10 |= csv[i] == "atmos-10,-,-,skipped: no reference data,,";
    skipped_orbit |= csv[i].rfind("orbit-01,-,-,\"skipped: orbital", 0) == 0;  // quoted: the reason has commas
  }
  EXPECT_TRUE(skipped10);
  EXPECT_TRUE(skipped_orbit);
  // The store holds the same rows as the CSV (skipped cases only in /cases).
  const sixdof::H5Group table = sixdof::read_group_h5(out / "explain.h5", "table");
  ASSERT_FALSE(table.columns.empty());
  EXPECT_EQ(table.columns[0].name, "case");
  EXPECT_EQ(table.columns[0].text.size(), attributed);
  EXPECT_EQ(sixdof::read_group_h5(out / "explain.h5", "cases").columns[0].text,
            (std::vector<std::string>{"atmos-04", "atmos-10", "orbit-01"}));
  const sixdof::H5Group series = sixdof::read_group_h5(out / "explain.h5", "series/atmos-04/02/altitudeMsl_ft");
  ASSERT_EQ(series.columns.size(), 3u);
  EXPECT_EQ(series.columns[0].numbers.size(), series.columns[1].numbers.size());
  fs::remove_all(out);
}

TEST(ExplainCli, BadInputExitsTwoNamingTheProblem) {
  const fs::path out = fs::temp_directory_path() / ("sixdof_explain_bad_" + std::to_string(::getpid()));
  Outcome o = sixdof("explain atmos-99 -q " + kData + " -o " + out.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("atmos-99"), std::string::npos) << o.output;
  o = sixdof("explain -q " + kData + " -o " + out.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--all"), std::string::npos) << o.output;
  o = sixdof("explain atmos-04 -q --data /nonexistent/nesc -o " + out.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("/nonexistent/nesc"), std::string::npos) << o.output;
  fs::remove_all(out);
}

}  // namespace
