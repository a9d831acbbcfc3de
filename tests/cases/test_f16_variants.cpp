// The causes of the F-16 signals that were outside the SIM 4/SIM 5 family
// (issue 4, docs/results.md "F-16 cases"), each as a test that switches the
// cause on and off and asks the family rule (docs/comparison.md) for the verdict:
// - 13.1 eiVelocity_ft_s_Y, 13.4 eulerAngle_deg_Roll: the control law
//   evaluated continuously (in every Runge-Kutta stage) puts them outside;
//   sampled once per 5 ms step and held (the default, as SIM 4) inside.
// - 11 speedOfSound_ft_s, 13.2 airDensity_slug_ft3: the standard's gas
//   constant (the default) puts them outside; SIM 5's rounded English
//   sea-level constants inside.
#include <gtest/gtest.h>

#include <string>

#include "core/scenario/run.hpp"
#include "reference/catalog.hpp"
#include "reference/comparison.hpp"
#include "reference/nesc_csv.hpp"
#include "sweeps/variant_options.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;
using V = reference::SignalComparison::Verdict;

namespace {

using sixdof::test::catalog;

const reference::SignalComparison& signal_of(const reference::CaseComparison& c, const std::string& name) {
  for (const auto& s : c.signals)
    if (s.signal == name) return s;
  throw std::runtime_error("no signal " + name);
}

reference::CaseComparison compared(const std::string& id, const RunSettings& settings) {
  const Scenario& s = catalog().find(id);
  const RunResult run = run_scenario(s, settings, SIXDOF_TEST_DATA_DIR);
  EXPECT_TRUE(run.ok) << run.status;
  return reference::compare_case(s.id, run.history, reference::load_reference_sims(SIXDOF_TEST_DATA_DIR, *s.nesc_folder));
}

}  // namespace

TEST(F16Variants, ContinuousControlLawPutsTheTransientsOutside) {
  RunSettings cont;
  cont.control_law_continuous = true;
  for (const auto& [id, signal] : {std::pair{"atmos-13p1", "eiVelocity_ft_s_Y"}, {"atmos-13p4", "eulerAngle_deg_Roll"}}) {
    const auto sampled = compared(id, RunSettings{});
    const auto continuous = compared(id, cont);
    const auto& a = signal_of(sampled, signal);
    const auto& b = signal_of(continuous, signal);
    EXPECT_EQ(a.verdict, V::Inside) << id << " " << signal << ": " << a.nearest_dev << " > " << a.tolerance;
    EXPECT_EQ(b.verdict, V::Outside) << id << " " << signal << ": " << b.nearest_dev << " <= " << b.tolerance;
    // Sampled, sixdof follows SIM 4, whose transient it matches.
    EXPECT_EQ(a.nearest_sim, "04") << id << " " << signal;
    // Every other signal stays inside either way (none gets worse than outside).
    EXPECT_EQ(sampled.count(V::Outside), 0u) << id;
  }
}

TEST(F16Variants, EnglishSeaLevelConstantsPutTheGasConstantSignalsInside) {
  RunSettings english;
  english.atmosphere = sweeps::parse_atmosphere_form("equations+english-sea-level");
  for (const auto& [id, signal] : {std::pair{"atmos-11", "speedOfSound_ft_s"}, {"atmos-13p2", "airDensity_slug_ft3"}}) {
    const auto standard = compared(id, RunSettings{});
    const auto eng = compared(id, english);
    EXPECT_EQ(signal_of(standard, signal).verdict, V::Outside) << id << " " << signal;
    const auto& e = signal_of(eng, signal);
    EXPECT_EQ(e.verdict, V::Inside) << id << " " << signal << ": " << e.nearest_dev << " > " << e.tolerance;
    EXPECT_EQ(eng.count(V::Outside), 0u) << id;
  }
}
