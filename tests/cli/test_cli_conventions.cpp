// The command line's conventions (docs/cli.md): every usage error is exit 2
// with exactly one "sixdof: error:" line that names the bad command or
// option and suggests the nearest valid one; --version carries the git
// revision; option lists in help come from the code's tables.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "../support/shell.hpp"
#include "core/integrators/steppers.hpp"
#include "core/trim/trim_definition.hpp"
#include "reference/nearest_name.hpp"

using sixdof::test::Outcome;
using sixdof::test::run_cli;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

void expect_usage_error(const std::string& args, const std::string& names, const std::string& suggestion = "") {
  const Outcome o = run_cli(args);
  EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.output;
  EXPECT_EQ(count(o.output, "sixdof: error: "), 1u) << args << "\n" << o.output;
  EXPECT_EQ(count(o.output, "error"), 1u) << "one error line only: " << args << "\n" << o.output;
  EXPECT_NE(o.output.find(names), std::string::npos) << args << "\n" << o.output;
  if (!suggestion.empty()) {
    EXPECT_NE(o.output.find("did you mean '" + suggestion + "'?"), std::string::npos) << args << "\n" << o.output;
  }
}

}  // namespace

TEST(CliConventions, UnknownCommandIsExitTwoWithTheNearestCommand) {
  expect_usage_error("runn atmos-01 -o /tmp/x", "unknown command 'runn'", "run");
  expect_usage_error("chek --all -o /tmp/x", "unknown command 'chek'", "check");
  expect_usage_error("frobnicate", "unknown command 'frobnicate'");  // nothing near: no suggestion
  EXPECT_EQ(run_cli("frobnicate").output.find("did you mean"), std::string::npos);
}

TEST(CliConventions, NoCommandIsExitTwoListingTheCommands) { expect_usage_error("", "commands: cases, run"); }

TEST(CliConventions, UnknownOptionIsExitTwoNamingTheCommandAndTheNearestOption) {
  expect_usage_error("run atmos-01 --integratr rk4 -o /tmp/x", "run: unknown option '--integratr'", "--integrator");
  expect_usage_error("check --all --requre-inside -o /tmp/x", "check: unknown option '--requre-inside'",
                     "--require-inside");
  expect_usage_error("sweep --case atmos-09 --step 0.01 -o /tmp/x.h5", "sweep: unknown option '--step'", "--steps");
}

TEST(CliConventions, MissingOrMalformedOptionValuesAreExitTwo) {
  expect_usage_error("run atmos-01", "run: --out is required");
  expect_usage_error("run atmos-01 --step abc -o /tmp/x", "run: --step: step 'abc' is not a finite number");
  expect_usage_error("run atmos-01 --trim-definition level -o /tmp/x", "run: --trim-definition: trim definition 'level'");
  expect_usage_error("sweep --case atmos-11 --control-laws step,often -o /tmp/x.h5", "sweep: --control-laws: control law 'often'");
  expect_usage_error("check -o /tmp/x", "check: give case ids or --all");
  expect_usage_error("check atmos-01 --all -o /tmp/x", "check: give case ids or --all");
}

TEST(CliConventions, UnknownCaseSuggestsTheNearestId) {
  expect_usage_error("check orbit-022 -o /tmp/x", "unknown case id 'orbit-022'", "orbit-02");
}

TEST(CliConventions, HelpAndVersionAreExitZero) {
  const Outcome v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find(std::string("(git ") + SIXDOF_GIT_REVISION_FOR_TESTS + ")"), std::string::npos) << v.output;
  EXPECT_EQ(run_cli("run --help").exit_code, 0);
}

// Help lists every value of the code's tables, not a copy that drifts.
TEST(CliConventions, HelpListsEveryIntegratorAndTrimDefinition) {
  const Outcome o = run_cli("run --help");
  for (const sixdof::IntegratorInfo& i : sixdof::kIntegrators)
    EXPECT_NE(o.output.find(std::string(i.name) + ": "), std::string::npos) << i.name;
  for (sixdof::TrimDefinition d : sixdof::kTrimDefinitions)
    EXPECT_NE(o.output.find(std::string(sixdof::trim_definition_name(d))), std::string::npos);
  const Outcome s = run_cli("sweep --help");
  EXPECT_NE(s.output.find(sixdof::integrator_names()), std::string::npos) << s.output;
}

TEST(NearestName, SuggestsOnlyLikelyTypos) {
  using sixdof::reference::edit_distance;
  using sixdof::reference::nearest_name;
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("run", "run"), 0u);
  EXPECT_EQ(nearest_name("runn", {"cases", "run", "ic"}), "run");
  EXPECT_EQ(nearest_name("--integratr", {"--integrator", "--step"}), "--integrator");
  EXPECT_FALSE(nearest_name("frobnicate", {"cases", "run", "ic"}).has_value());
  EXPECT_FALSE(nearest_name("x", {}).has_value());
}

// -q: only errors and the final summary line(s), for every command that runs cases.
TEST(CliConventions, QuietPrintsOnlyTheFinalSummary) {
  const std::string data = std::string(" --data ") + SIXDOF_TEST_DATA_DIR;
  const std::string out = "/tmp/sixdof_quiet_" + std::to_string(::getpid());
  const Outcome run = run_cli("run atmos-01 -q -o " + out + data);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(count(run.output, "\n"), 1u) << run.output;
  EXPECT_NE(run.output.find("1 case(s)"), std::string::npos) << run.output;
  const Outcome cmp = run_cli("compare atmos-01 -q" + data);
  EXPECT_EQ(cmp.exit_code, 0) << cmp.output;
  EXPECT_EQ(cmp.output.find("Case atmos-01"), std::string::npos) << cmp.output;
  EXPECT_NE(cmp.output.find("signals inside the family"), std::string::npos) << cmp.output;
  EXPECT_LE(count(cmp.output, "\n"), 2u) << cmp.output;
  const Outcome results = run_cli("compare atmos-01 -q --results " + out + data);
  EXPECT_EQ(results.exit_code, 0) << results.output;
  EXPECT_EQ(count(results.output, "\n"), 1u) << results.output;
  std::filesystem::remove_all(out);
}
