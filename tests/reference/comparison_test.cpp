// Family comparison on synthetic series: angle wrapping, nearest-time
// matching, the outlier rule, the floor, verdicts and the writers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "reference/comparison.hpp"

using sixdof::TimeHistory;
using namespace sixdof::reference;
using V = SignalComparison::Verdict;

namespace {

// Times t0, t0+dt, ... up to t1 (inclusive); optionally rounded to float like SIM05.
std::vector<double> times(double t1, double dt, bool single_precision = false) {
  std::vector<double> t;
  const long n = std::lround(t1 / dt);
  for (long i = 0; i <= n; ++i) {
    const double v = static_cast<double>(i) * dt;
    t.push_back(single_precision ? static_cast<double>(static_cast<float>(v)) : v);
  }
  return t;
}

TimeHistory history(const std::vector<double>& t,
                    const std::map<std::string, std::function<double(double)>>& signals) {
  TimeHistory th;
  th.time_s = t;
  for (const auto& [name, f] : signals) {
    th.names.push_back(name);
    th.units.push_back(name.find("_deg") != std::string::npos ? "deg" : "ft");
    std::vector<double> c;
    for (double ti : t) c.push_back(f(ti));
    th.columns.push_back(c);
  }
  return th;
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

// A falling body seen by five tools: slopes e_i differ slightly (all agree at
// t = 0, as real ICs do). SIM05 is 0.01 s with float stamps. SIM06 reports 0
// at t = 0, like SIM06's trueAirspeed in cases 7 and 8.
double base(double t) { return 30000.0 - 16.0 * t * t; }
const std::map<std::string, double> kSlope = {
    {"01", 0.0}, {"02", 1e-3}, {"03", -2e-3}, {"05", 1.5e-3}, {"06", 0.5e-3}};
constexpr double kW = (1.5e-3 - (-2e-3)) * 10.0;  // SIM05 vs SIM03 at t = 10

std::function<double(double)> member(const std::string& id) {
  const double e = kSlope.at(id);
  if (id == "06") return [e](double t) { return t == 0.0 ? 0.0 : base(t) + e * t; };
  return [e](double t) { return base(t) + e * t; };
}

std::vector<std::pair<std::string, TimeHistory>> family() {
  std::vector<std::pair<std::string, TimeHistory>> sims;
  for (const char* id : {"01", "02", "03", "06"})
    sims.emplace_back(id, history(times(10, 0.1), {{"altitudeMsl_ft", member(id)}}));
  sims.emplace_back("05", history(times(10, 0.01, true), {{"altitudeMsl_ft", member("05")}}));
  return sims;
}

}  // namespace

TEST(ReferenceAngles, WrapAroundDifference) {
  EXPECT_DOUBLE_EQ(std::abs(difference(179.0, -179.0, 360.0)), 2.0);
  EXPECT_DOUBLE_EQ(difference(179.0, -179.0, 360.0), -2.0);
  EXPECT_DOUBLE_EQ(difference(-179.0, 179.0, 360.0), 2.0);
  EXPECT_DOUBLE_EQ(difference(10.0, 350.0, 360.0), 20.0);
  EXPECT_DOUBLE_EQ(difference(180.0, 0.0, 360.0), -180.0);  // [-180, 180)
  EXPECT_DOUBLE_EQ(difference(720.5, 0.25, 360.0), 0.25);
  EXPECT_EQ(difference(30.0 + 1e-12, 30.0, 360.0), (30.0 + 1e-12) - 30.0);  // small: exact
  EXPECT_NEAR(difference(3.1, -3.1, wrap_period("rad")), 6.2 - 2 * std::numbers::pi, 1e-15);
  EXPECT_DOUBLE_EQ(difference(179.0, -179.0, wrap_period("deg_s")), 358.0);  // rates don't wrap
  EXPECT_EQ(wrap_period("deg"), 360.0);
  EXPECT_EQ(wrap_period("ft"), 0.0);
}

TEST(ReferenceAlignment, NearestIndicesWithJitterAndGaps) {
  const std::vector<double> fine = times(0.3, 0.01, true);  // float stamps, 31 samples
  const std::vector<double> at = {0.0, 0.1, 0.2, 0.3, 0.35, 5.0};
  const std::vector<long> idx = nearest_indices(at, fine, 0.04);
  EXPECT_EQ(idx, (std::vector<long>{0, 10, 20, 30, -1, -1}));
  EXPECT_EQ(nearest_indices(at, {}, 1.0), std::vector<long>(6, -1));
  // Drifted last stamp of SIM06 still matches 30.
  EXPECT_EQ(nearest_indices({29.9, 30.0}, {29.9, 30.00000000001368}, 0.05),
            (std::vector<long>{0, 1}));
  EXPECT_NEAR(record_interval(fine), 0.01, 1e-6);
  EXPECT_EQ(record_interval({1.0}), 0.0);
}

TEST(ReferenceAlignment, SampleAt) {
  const TimeHistory th = history(times(1, 0.1), {{"x_ft", [](double t) { return 10 * t; }}});
  EXPECT_DOUBLE_EQ(*sample_at(th, 0, 0.5000001, 0.05), 5.0);
  EXPECT_DOUBLE_EQ(*sample_at(th, 0, 0.46, 0.05), 5.0);
  EXPECT_DOUBLE_EQ(*sample_at(th, 0, 0.44, 0.05), 4.0);
  EXPECT_FALSE(sample_at(th, 0, 1.2, 0.05).has_value());
  EXPECT_FALSE(sample_at(th, 1, 0.5, 0.05).has_value());
  EXPECT_DOUBLE_EQ(*sample_at(th, 0, -0.01, 0.05), 0.0);
}

TEST(ReferenceFamilyRule, OutlierIsExcludedAndDoesNotWidenTheFamily) {
  const auto sims = family();
  const CaseComparison cc = compare_case("syn", TimeHistory{}, sims);
  ASSERT_TRUE(cc.has_reference);
  const SignalComparison& sc = signal(cc, "altitudeMsl_ft");
  EXPECT_EQ(sc.verdict, V::NotRecorded);
  EXPECT_FALSE(sim(sc, "06").agreeing);
  for (const char* id : {"01", "02", "03", "05"}) EXPECT_TRUE(sim(sc, id).agreeing) << id;
  EXPECT_NEAR(sim(sc, "06").dev_from_median, 30000.0, 1e-9);
  // Grid: 0.1 s over 0..10 (SIM05's 0.01 s samples picked by nearest time).
  EXPECT_EQ(sc.grid_points, 101u);
  EXPECT_NEAR(sc.family_spread, kW, 1e-9);
  EXPECT_EQ(sc.spread_pair, "03/05");
  EXPECT_NEAR(sc.t_at_spread, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(sc.tolerance, std::max(sc.family_spread, sc.floor));
  EXPECT_NEAR(sc.floor, 1e-9 * 30000.0 + 1e-12, 1e-15);
}

TEST(ReferenceFamilyRule, OursEqualToOneSimIsInside) {
  const auto sims = family();
  for (const auto& [id, th] : sims) {
    const CaseComparison cc = compare_case("syn", th, sims);
    const SignalComparison& sc = signal(cc, "altitudeMsl_ft");
    if (id == "06") {
      // Equal to the outlier: ~30000 ft off the family at t = 0.
      EXPECT_EQ(sc.verdict, V::Outside);
      EXPECT_EQ(sim(sc, "06").max_abs_dev, 0.0);
      continue;
    }
    EXPECT_EQ(sc.verdict, V::Inside) << id;
    EXPECT_EQ(sc.nearest_sim, id);
    EXPECT_EQ(sc.nearest_dev, 0.0) << id;
    EXPECT_TRUE(cc.all_inside());
  }
}

TEST(ReferenceFamilyRule, OursBetweenMembersIsInsideAndBeyondTwiceTheSpreadIsOutside) {
  const auto sims = family();
  auto shifted = [](const std::string& id, double k) {
    const auto f = member(id);
    return history(times(10, 0.1), {{"altitudeMsl_ft", [f, k](double t) { return f(t) + k * t / 10.0; }}});
  };
  // Half a spread above SIM01 at t = 10: between SIM01 and SIM05.
  EXPECT_EQ(signal(compare_case("syn", shifted("01", 0.5 * kW), sims), "altitudeMsl_ft").verdict,
            V::Inside);
  for (const char* id : {"01", "02", "03", "05"}) {
    // ours = SIM + 2W (constant offset) and SIM - 2W: outside on both sides.
    for (double sign : {+1.0, -1.0}) {
      const auto f = member(id);
      const TimeHistory ours = history(
          times(10, 0.1), {{"altitudeMsl_ft", [f, sign](double t) { return f(t) + sign * 2 * kW; }}});
      const SignalComparison sc = signal(compare_case("syn", ours, sims), "altitudeMsl_ft");
      EXPECT_EQ(sc.verdict, V::Outside) << id << " " << sign;
      EXPECT_GE(sc.nearest_dev, 2 * kW - 1e-9) << id;  // all members agree at t = 0
      EXPECT_NE(sc.nearest_sim, "06");                 // the outlier is never "nearest"
    }
  }
}

TEST(ReferenceFamilyRule, MaxDeviationTimeIsReported) {
  const auto sims = family();
  const TimeHistory ours = history(times(10, 0.1), {{"altitudeMsl_ft", [](double t) {
                                     return base(t) + (std::abs(t - 4.2) < 1e-9 ? 1.0 : 0.0);
                                   }}});
  const SignalComparison sc = signal(compare_case("syn", ours, sims), "altitudeMsl_ft");
  EXPECT_NEAR(sim(sc, "01").max_abs_dev, 1.0, 1e-9);
  EXPECT_NEAR(sim(sc, "01").t_at_max, 4.2, 1e-9);
  EXPECT_EQ(sc.verdict, V::Outside);
}

TEST(ReferenceFamilyRule, AnglesAcrossTheDateLine) {
  // Yaw drifting through +-180 deg, published wrapped; tiny differences.
  auto yaw = [](double e) {
    return [e](double t) {
      const double raw = 179.9 + 0.05 * t + e * t;
      return raw - 360.0 * std::floor((raw + 180.0) / 360.0);
    };
  };
  std::vector<std::pair<std::string, TimeHistory>> sims;
  sims.emplace_back("01", history(times(10, 0.1), {{"eulerAngle_deg_Yaw", yaw(0.0)}}));
  sims.emplace_back("02", history(times(10, 0.1), {{"eulerAngle_deg_Yaw", yaw(1e-6)}}));
  sims.emplace_back("04", history(times(10, 0.1), {{"eulerAngle_deg_Yaw", yaw(-1e-6)}}));
  // Ours unwrapped (values above 180): same angles.
  const TimeHistory ours = history(times(10, 0.1), {{"eulerAngle_deg_Yaw", [](double t) {
                                     return 179.9 + 0.05 * t;
                                   }}});
  const SignalComparison sc = signal(compare_case("syn", ours, sims), "eulerAngle_deg_Yaw");
  EXPECT_NEAR(sc.family_spread, 2e-5, 1e-9);
  for (const auto& s : sc.sims) EXPECT_TRUE(s.agreeing);
  EXPECT_EQ(sc.verdict, V::Inside);
  EXPECT_LT(sc.nearest_dev, 1e-9);
}

TEST(ReferenceFamilyRule, AngleMedianIsTakenAcrossTheWrap) {
  // Four SIMs within 4e-4 deg of 180, published on both sides of the wrap,
  // and one 10 deg off. A median of the raw numbers would be the outlier's.
  std::vector<std::pair<std::string, TimeHistory>> sims;
  const std::vector<std::pair<const char*, double>> yaw = {
      {"01", 180.0 - 1e-4}, {"02", -180.0 + 1e-4}, {"04", 180.0 - 2e-4}, {"05", -180.0 + 2e-4},
      {"06", 170.0}};
  for (const auto& [id, v] : yaw)
    sims.emplace_back(id, history(times(1, 0.1), {{"eulerAngle_deg_Yaw", [v = v](double) { return v; }}}));
  const SignalComparison sc = signal(compare_case("syn", TimeHistory{}, sims), "eulerAngle_deg_Yaw");
  EXPECT_FALSE(sim(sc, "06").agreeing);
  EXPECT_NEAR(sim(sc, "06").dev_from_median, 10.0, 1e-3);
  EXPECT_NEAR(sc.family_spread, 4e-4, 1e-9);
}

TEST(ReferenceFamilyRule, FloorForIdenticallyZeroAndForLargeValues) {
  std::vector<std::pair<std::string, TimeHistory>> sims;
  for (const char* id : {"01", "04", "05"})
    sims.emplace_back(id, history(times(5, 0.1), {{"eulerAngle_deg_Roll", [](double) { return 0.0; }},
                                                  {"gePosition_ft_X", [](double) { return 2.0e7; }}}));
  auto ours = [](double roll, double dx) {
    return history(times(5, 0.1), {{"eulerAngle_deg_Roll", [roll](double) { return roll; }},
                                   {"gePosition_ft_X", [dx](double) { return 2.0e7 + dx; }}});
  };
  CaseComparison cc = compare_case("syn", ours(1e-13, 0.015), sims);
  EXPECT_EQ(signal(cc, "eulerAngle_deg_Roll").family_spread, 0.0);
  EXPECT_DOUBLE_EQ(signal(cc, "eulerAngle_deg_Roll").tolerance, 1e-12);
  EXPECT_EQ(signal(cc, "eulerAngle_deg_Roll").verdict, V::Inside);
  EXPECT_NEAR(signal(cc, "gePosition_ft_X").tolerance, 0.02, 1e-9);  // 1e-9 * 2e7
  EXPECT_EQ(signal(cc, "gePosition_ft_X").verdict, V::Inside);
  cc = compare_case("syn", ours(1e-11, 0.025), sims);
  EXPECT_EQ(signal(cc, "eulerAngle_deg_Roll").verdict, V::Outside);
  EXPECT_EQ(signal(cc, "gePosition_ft_X").verdict, V::Outside);
}

TEST(ReferenceFamilyRule, ThreeSimsWithTwoIdenticalExcludeTheThirdAboveTheFloor) {
  std::vector<std::pair<std::string, TimeHistory>> sims;
  sims.emplace_back("02", history(times(1, 0.1), {{"x_ft", [](double t) { return t; }}}));
  sims.emplace_back("04", history(times(1, 0.1), {{"x_ft", [](double t) { return t; }}}));
  sims.emplace_back("05", history(times(1, 0.1), {{"x_ft", [](double t) { return t + 1e-6; }}}));
  sims.emplace_back("06", history(times(1, 0.1), {{"y_ft", [](double t) { return t; }}}));
  const CaseComparison cc = compare_case("syn", TimeHistory{}, sims);
  const SignalComparison& x = signal(cc, "x_ft");
  EXPECT_FALSE(sim(x, "05").agreeing);  // D = 1e-6 > 10 * median(D) = 0 and > floor
  EXPECT_EQ(x.family_spread, 0.0);
  // Below the floor nobody is excluded.
  sims[2].second.columns[0] = sims[0].second.columns[0];
  sims[2].second.columns[0][3] += 1e-13;
  EXPECT_TRUE(sim(signal(compare_case("syn", TimeHistory{}, sims), "x_ft"), "05").agreeing);
}

TEST(ReferenceFamilyRule, TwoSimsAlwaysFormAFamily) {
  std::vector<std::pair<std::string, TimeHistory>> sims;
  sims.emplace_back("02", history(times(1, 0.1), {{"x_ft", [](double t) { return t; }}}));
  sims.emplace_back("04", history(times(1, 0.1), {{"x_ft", [](double t) { return 3 * t; }}}));
  const SignalComparison sc = signal(compare_case("syn", sims[0].second, sims), "x_ft");
  EXPECT_TRUE(sim(sc, "04").agreeing);
  EXPECT_DOUBLE_EQ(sc.family_spread, 2.0);
  EXPECT_EQ(sc.verdict, V::Inside);
}

TEST(ReferenceFamilyRule, SingleSimAndNotRecordedCountNeitherWay) {
  std::vector<std::pair<std::string, TimeHistory>> sims;
  sims.emplace_back("04", history(times(1, 0.1), {{"a_ft", [](double t) { return t; }},
                                                  {"b_ft", [](double t) { return 2 * t; }},
                                                  {"c_ft", [](double t) { return 3 * t; }}}));
  sims.emplace_back("05", history(times(1, 0.1), {{"a_ft", [](double t) { return t; }},
                                                  {"c_ft", [](double t) { return 3 * t; }}}));
  const TimeHistory ours = history(times(1, 0.1), {{"a_ft", [](double t) { return t; }},
                                                   {"b_ft", [](double t) { return 2 * t + 5; }}});
  const CaseComparison cc = compare_case("syn", ours, sims);
  ASSERT_EQ(cc.signals.size(), 3u);
  EXPECT_EQ(signal(cc, "a_ft").verdict, V::Inside);
  const SignalComparison& b = signal(cc, "b_ft");
  EXPECT_EQ(b.verdict, V::NoFamily);
  EXPECT_EQ(b.nearest_sim, "04");
  EXPECT_DOUBLE_EQ(b.nearest_dev, 5.0);
  EXPECT_TRUE(std::isnan(b.family_spread));
  const SignalComparison& c = signal(cc, "c_ft");
  EXPECT_EQ(c.verdict, V::NotRecorded);
  EXPECT_EQ(c.family_spread, 0.0);
  EXPECT_EQ(cc.count(V::Inside), 1u);
  EXPECT_EQ(cc.count(V::NoFamily), 1u);
  EXPECT_EQ(cc.count(V::NotRecorded), 1u);
  EXPECT_TRUE(cc.all_inside());
  EXPECT_FALSE(compare_case("syn", TimeHistory{}, sims).all_inside());  // nothing inside
}

TEST(ReferenceFamilyRule, NoReference) {
  const CaseComparison cc = compare_case("10", TimeHistory{}, {});
  EXPECT_FALSE(cc.has_reference);
  EXPECT_TRUE(cc.signals.empty());
  EXPECT_FALSE(cc.all_inside());
}

TEST(ReferenceFamilyRule, OursTooShortOrNotFiniteIsOutside) {
  const auto sims = family();
  TimeHistory short_run = history(times(5, 0.1), {{"altitudeMsl_ft", member("01")}});
  SignalComparison sc = signal(compare_case("syn", short_run, sims), "altitudeMsl_ft");
  EXPECT_EQ(sc.uncovered, 50u);
  EXPECT_EQ(sc.nearest_dev, 0.0);  // where it exists it is exact ...
  EXPECT_EQ(sc.verdict, V::Outside);  // ... but half the reference is missing

  TimeHistory blown = history(times(10, 0.1), {{"altitudeMsl_ft", member("01")}});
  blown.columns[0][70] = std::numeric_limits<double>::quiet_NaN();
  sc = signal(compare_case("syn", blown, sims), "altitudeMsl_ft");
  EXPECT_EQ(sc.verdict, V::Outside);
  EXPECT_TRUE(std::isinf(sc.nearest_dev));
  EXPECT_NEAR(sim(sc, "01").t_at_max, 7.0, 1e-9);
}

TEST(ReferenceFamilyRule, RejectsNonIncreasingTime) {
  auto sims = family();
  sims[0].second.time_s[5] = sims[0].second.time_s[4];
  EXPECT_THROW(compare_case("syn", TimeHistory{}, sims), std::invalid_argument);
}

TEST(ReferenceWriters, SummaryCsvRoundTripsAndCoversEverySim) {
  const auto sims = family();
  const TimeHistory ours = history(times(10, 0.1), {{"altitudeMsl_ft", [](double t) {
                                     return base(t) + 1.0 / 3.0;
                                   }}});
  const std::vector<CaseComparison> cases = {compare_case("syn", ours, sims),
                                             compare_case("10", TimeHistory{}, {})};
  std::ostringstream os;
  write_summary_csv(os, cases);
  std::istringstream is(os.str());
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line,
            "case,signal,unit,sim,max_abs_dev,t_at_max,agreeing,nearest_sim,nearest_dev,"
            "family_spread,tolerance,verdict,floor,dev_from_median,grid_points,uncovered");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(is, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (!line.empty() && line.back() == ',') f.push_back("");
    ASSERT_EQ(f.size(), 16u) << line;
    rows.push_back(f);
  }
  ASSERT_EQ(rows.size(), 6u);  // five SIMs + the no-reference case
  const SignalComparison& sc = cases[0].signals[0];
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(rows[i][0], "syn");
    EXPECT_EQ(rows[i][3], sc.sims[i].sim);
    EXPECT_EQ(std::stod(rows[i][4]), sc.sims[i].max_abs_dev);  // shortest round trip
    EXPECT_EQ(rows[i][6], sc.sims[i].agreeing ? "1" : "0");
    EXPECT_EQ(rows[i][11], "outside");
    EXPECT_EQ(std::stod(rows[i][10]), sc.tolerance);
  }
  EXPECT_EQ(rows[5][0], "10");
  EXPECT_EQ(rows[5][11], "no reference");
}

TEST(ReferenceWriters, TableShowsDeviationsMarksOutliersAndVerdicts) {
  const auto sims = family();
  std::ostringstream os;
  print_comparison_table(os, {compare_case("syn", sims[1].second, sims),
                              compare_case("10", TimeHistory{}, {})});
  const std::string s = os.str();
  EXPECT_NE(s.find("Case syn: inside 1, outside 0"), std::string::npos) << s;
  EXPECT_NE(s.find("altitudeMsl_ft"), std::string::npos);
  EXPECT_NE(s.find("|d-SIM05|"), std::string::npos);
  EXPECT_NE(s.find("e+04*"), std::string::npos) << s;  // SIM06's 30000 ft, flagged
  EXPECT_NE(s.find("SIM02"), std::string::npos);
  EXPECT_NE(s.find("Case 10: no reference"), std::string::npos);
}
