// The check cases against the published NESC data: every runnable case with
// reference time histories must be inside the family on every compared
// signal (rule in docs/comparison.md, not tuned here). Cases whose data is
// withheld must still run to the end and record every sample.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/catalog.hpp"
#include "reference/comparison.hpp"
#include "reference/nesc_csv.hpp"
#include "core/scenario/run.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;

namespace {

using sixdof::test::catalog;

std::vector<std::string> runnable_ids() {
  std::vector<std::string> ids;
  for (const Scenario* s : catalog().runnable()) ids.push_back(s->id);
  return ids;
}

class CheckCase : public ::testing::TestWithParam<std::string> {};

// Signals known to be outside the family, each explained in its case file
// and in the issue notes. They stay "outside" in every report; here they
// must not get worse than the excess measured when they were found (the
// ratio), and every other signal must be inside. A listed signal that comes
// inside fails the test too, so the list cannot go stale.
struct KnownOutside {
  const char* case_id;
  const char* signal;
  double max_ratio;  // nearest deviation / tolerance when recorded, rounded up
  const char* why;
};
constexpr KnownOutside kKnownOutside[] = {
    // The SIMs' gas constants are not the standard's (docs/results.md, "F-16
    // cases"): R = a^2/(1.4 T) is 1716.5592 (SIM 5, from the rounded English
    // sea-level constants), 1716.5616 (SIM 4) and 1716.5589 ft^2/(s^2 R)
    // (SIM 2) against the standard's 1716.5631. Inside with
    // --atmosphere equations+english-sea-level (tests/cases/test_f16_variants.cpp).
    {"atmos-11", "speedOfSound_ft_s", 1.15, "the standard's gas constant; the F-16 SIMs' are 0.9e-6 to 2.4e-6 lower"},
    {"atmos-13p2", "airDensity_slug_ft3", 1.15, "same gas-constant difference as atmos-11"},
};

const KnownOutside* known_outside(const std::string& id, const std::string& signal) {
  for (const KnownOutside& k : kKnownOutside)
    if (id == k.case_id && signal == k.signal) return &k;
  return nullptr;
}

}  // namespace

TEST_P(CheckCase, RunsAndIsInsideTheFamily) {
  const Scenario& s = catalog().find(GetParam());
  const RunResult run = run_scenario(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(run.ok) << run.status;
  ASSERT_EQ(run.history.rows(), static_cast<std::size_t>(std::lround(s.duration_s / s.record_interval_s)) + 1);

  // No NESC time histories exist for the orbital cases (no nesc_folder): running to
  // the end and recording every sample is what can be checked here; their physics
  // is verified independently in tests/orbital/.
  if (!s.nesc_folder) {
    RecordProperty("comparison", "no reference data; the run itself is checked above");
    return;
  }
  const auto sims = reference::load_reference_sims(SIXDOF_TEST_DATA_DIR, *s.nesc_folder);
  const reference::CaseComparison cmp = reference::compare_case(s.id, run.history, sims);
  if (!cmp.has_reference) {
    RecordProperty("comparison", "reference data withheld; the run itself is checked above");
    return;
  }
  // With a single complete SIM (case 17: only SIM 06) no signal has a family
  // (docs/comparison.md): the rule gives no verdict, and neither does this test.
  using V = reference::SignalComparison::Verdict;
  if (cmp.count(V::Inside) + cmp.count(V::Outside) == 0) {
    RecordProperty("comparison", "one complete SIM only, no family to be inside; see docs/case17.md");
    return;
  }
  for (const auto& sig : cmp.signals) {
    if (const KnownOutside* k = known_outside(s.id, sig.signal)) {
      EXPECT_EQ(sig.verdict, V::Outside) << s.id << " " << sig.signal << " is inside now: remove it from kKnownOutside";
      EXPECT_LE(sig.nearest_dev / sig.tolerance, k->max_ratio) << s.id << " " << sig.signal << " (" << k->why << ")";
      continue;
    }
    EXPECT_NE(sig.verdict, reference::SignalComparison::Verdict::Outside)
        << s.id << " " << sig.signal << ": nearest SIM " << sig.nearest_sim << " deviates " << sig.nearest_dev
        << " " << sig.unit << " > tolerance " << sig.tolerance << " (family spread " << sig.family_spread << ")";
    EXPECT_NE(sig.verdict, reference::SignalComparison::Verdict::NotRecorded) << s.id << " " << sig.signal;
  }
}

INSTANTIATE_TEST_SUITE_P(Nesc, CheckCase, ::testing::ValuesIn(runnable_ids()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });
