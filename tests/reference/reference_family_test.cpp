// The family rule on the real NESC records: leave-one-in sanity (a SIM fed
// as "ours" is inside wherever it belongs to the family), perturbed copies
// that must fail, and the documented one-tool outliers.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "reference/comparison.hpp"
#include "reference/nesc_csv.hpp"

namespace fs = std::filesystem;
using sixdof::TimeHistory;
using namespace sixdof::reference;
using V = SignalComparison::Verdict;

namespace {

const fs::path kData = SIXDOF_TEST_DATA_DIR;
using Sims = std::vector<std::pair<std::string, TimeHistory>>;

Sims load(const std::string& folder) {
  Sims sims = load_reference_sims(kData, folder);
  if (sims.empty()) ADD_FAILURE() << "no reference files for " << folder << " under " << kData;
  return sims;
}

const TimeHistory& sim_record(const Sims& sims, const std::string& id) {
  for (const auto& [s, th] : sims)
    if (s == id) return th;
  throw std::runtime_error("no SIM " + id);
}

const SignalComparison& signal(const CaseComparison& cc, const std::string& name) {
  for (const auto& s : cc.signals)
    if (s.signal == name) return s;
  throw std::runtime_error("no signal " + name);
}

const SimDeviation& sim(const SignalComparison& sc, const std::string& id) {
  for (const auto& s : sc.sims)
    if (s.sim == id) return s;
  throw std::runtime_error("no sim " + id);
}

const std::vector<std::string> kCases1to9 = {
    "case_01_DroppedSphere",          "case_02_TumblingBrickNoDamping",
    "case_03_TumblingBrickDamping",   "case_04_DroppedSphereRoundNonRotation",
    "case_05_DroppedSphereRoundRotation", "case_06_DroppedSphereEllipsoidalNoWind",
    "case_07_DroppedSphereSteadyWind", "case_08_DroppedSphere2DWindShear",
    "case_09_EastwardCannonball"};

}  // namespace

TEST(ReferenceData, Case01Sim05AsOursIsInsideOnEverySignal) {
  const Sims sims = load("case_01_DroppedSphere");
  const CaseComparison cc = compare_case("01", sim_record(sims, "05"), sims);
  ASSERT_EQ(cc.signals.size(), 36u);  // SIM05's layout covers every signal of the case
  for (const auto& sc : cc.signals) {
    EXPECT_EQ(sc.verdict, V::Inside) << sc.signal << " nearest SIM" << sc.nearest_sim << " dev "
                                     << sc.nearest_dev << " T " << sc.tolerance;
    EXPECT_EQ(sc.nearest_dev, 0.0) << sc.signal;  // nearest is SIM05 itself
    EXPECT_EQ(sc.grid_points, 301u) << sc.signal;
  }
  EXPECT_TRUE(cc.all_inside());
}

TEST(ReferenceData, Case01AltitudePlusOneFootIsOutside) {
  const Sims sims = load("case_01_DroppedSphere");
  TimeHistory ours = sim_record(sims, "05");
  const long alt = ours.find("altitudeMsl_ft");
  ASSERT_GE(alt, 0);
  for (double& v : ours.columns[alt]) v += 1.0;
  const CaseComparison cc = compare_case("01", ours, sims);
  const SignalComparison& a = signal(cc, "altitudeMsl_ft");
  EXPECT_EQ(a.verdict, V::Outside);
  EXPECT_LT(a.tolerance, 0.1);
  EXPECT_GT(a.nearest_dev, 1.0 - a.tolerance);
  EXPECT_EQ(cc.count(V::Outside), 1u);
  EXPECT_FALSE(cc.all_inside());
}

TEST(ReferenceData, Case01Sim05PlusTwiceTheToleranceIsOutsideOnEverySignal) {
  const Sims sims = load("case_01_DroppedSphere");
  const TimeHistory& s5 = sim_record(sims, "05");
  const CaseComparison baseline = compare_case("01", s5, sims);
  for (const auto& sc : baseline.signals) {
    for (double sign : {+1.0, -1.0}) {
      TimeHistory ours = s5;
      for (double& v : ours.columns[ours.find(sc.signal)]) v += sign * 2.0 * sc.tolerance;
      const SignalComparison out = signal(compare_case("01", ours, sims), sc.signal);
      EXPECT_EQ(out.verdict, V::Outside)
          << sc.signal << " sign " << sign << " T " << sc.tolerance << " dev " << out.nearest_dev;
    }
  }
}

TEST(ReferenceData, EverySimIsInsideWhereItBelongsToTheFamily) {
  // Leave-one-in over cases 1-9 and every SIM, exercising all time-stamp
  // quirks (SIM05 float stamps at 0.01 s, SIM06 drift) as "ours".
  for (const std::string& folder : kCases1to9) {
    const Sims sims = load(folder);
    for (const auto& [id, record] : sims) {
      const CaseComparison cc = compare_case(folder, record, sims);
      for (const auto& sc : cc.signals) {
        const bool publishes = record.find(sc.signal) >= 0;
        if (!publishes) {
          EXPECT_EQ(sc.verdict, V::NotRecorded) << folder << " SIM" << id << " " << sc.signal;
          continue;
        }
        EXPECT_EQ(sim(sc, id).max_abs_dev, 0.0) << folder << " SIM" << id << " " << sc.signal;
        if (sim(sc, id).agreeing) {
          EXPECT_EQ(sc.verdict, V::Inside) << folder << " SIM" << id << " " << sc.signal;
        }
      }
    }
  }
}

TEST(ReferenceData, Sim06ZeroAirspeedAtStartDoesNotWidenWindCases) {
  // SIM06 reports trueAirspeed 0 at t = 0 in cases 7 and 8; the others give
  // the wind speed. The rule must drop SIM06 for that signal only.
  for (const char* folder : {"case_07_DroppedSphereSteadyWind", "case_08_DroppedSphere2DWindShear"}) {
    const Sims sims = load(folder);
    const CaseComparison cc = compare_case(folder, TimeHistory{}, sims);
    const SignalComparison& tas = signal(cc, "trueAirspeed_nmi_h");
    EXPECT_FALSE(sim(tas, "06").agreeing) << folder;
    EXPECT_GT(sim(tas, "06").dev_from_median, 10.0) << folder;  // knots
    EXPECT_LT(tas.family_spread, 0.1) << folder;
    EXPECT_TRUE(sim(signal(cc, "altitudeMsl_ft"), "06").agreeing) << folder;
  }
}

TEST(ReferenceData, Case04Sim02WithoutGravityOutputIsExcluded) {
  // SIM02 writes localGravity_ft_s2 = 0 throughout case 4 (about 32.1 elsewhere).
  const Sims sims = load("case_04_DroppedSphereRoundNonRotation");
  const CaseComparison cc = compare_case("04", TimeHistory{}, sims);
  const SignalComparison& g = signal(cc, "localGravity_ft_s2");
  EXPECT_FALSE(sim(g, "02").agreeing);
  EXPECT_LT(g.family_spread, 1e-6);
}

TEST(ReferenceData, F16CaseGridIsTheCommonTimeSpan) {
  // Case 13.1: SIM02/04 run 20 s, SIM05 60 s at jittered 0.1 s stamps.
  const Sims sims = load("case_13p1_SubsonicAltitudeChangeF16");
  const CaseComparison cc = compare_case("13p1", sim_record(sims, "05"), sims);
  const SignalComparison& a = signal(cc, "altitudeMsl_ft");
  EXPECT_EQ(a.grid_points, 201u);
  EXPECT_EQ(a.uncovered, 0u);
  EXPECT_EQ(a.verdict, V::Inside);
}

TEST(ReferenceData, Case17SampledWindowsFormAFamily) {
  const Sims sims = load_reference_sims(kData, "case_17_TwoStageRocketToOrbit", true);
  ASSERT_EQ(sims.size(), 3u);
  const CaseComparison cc = compare_case("17", sim_record(sims, "06"), sims);
  const SignalComparison& a = signal(cc, "altitudeMsl_ft");
  // Only the times present in both sampled windows and in SIM06.
  EXPECT_GT(a.grid_points, 20u);
  EXPECT_LT(a.grid_points, 100u);
  EXPECT_NE(a.verdict, V::NoFamily);
  // Without the sampled copies only SIM06 remains: no family.
  const CaseComparison alone =
      compare_case("17", sim_record(sims, "06"), load("case_17_TwoStageRocketToOrbit"));
  EXPECT_EQ(signal(alone, "altitudeMsl_ft").verdict, V::NoFamily);
  EXPECT_FALSE(alone.all_inside());
}
