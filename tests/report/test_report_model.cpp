// The report model (outputs/report_model.hpp) and the axis labels
// (outputs/signal_labels.hpp) without a browser: what the overview says,
// which signals are summarised instead of plotted, and how a sweep is shown.
// The wheel behaviour in a real browser: Report.WheelScrollsThePage* below.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "../support/shell.hpp"
#include "io/csv.hpp"
#include "outputs/html_report.hpp"
#include "outputs/report_model.hpp"
#include "outputs/signal_labels.hpp"
#include "sweeps/explain.hpp"

namespace fs = std::filesystem;
using namespace sixdof;

namespace {

TimeHistory one_signal(const std::string& name, const std::string& unit, const std::vector<double>& t,
                       const std::vector<double>& x) {
  TimeHistory th;
  th.names = {name};
  th.units = {unit};
  th.time_s = t;
  th.columns = {x};
  return th;
}

using sixdof::test::fresh_temp_dir;

}  // namespace

TEST(ReportLabels, QuantityAndUnitFromS119Names) {
  using report::axis_label;
  EXPECT_EQ(axis_label("altitudeMsl_ft"), "altitude MSL [ft]");
  EXPECT_EQ(axis_label("time"), "time [s]");
  EXPECT_EQ(axis_label("eiPosition_m_X"), "inertial position X [m]");
  EXPECT_EQ(axis_label("bodyAngularRateWrtEi_rad_s_Roll"), "body roll rate wrt inertial [rad/s]");
  EXPECT_EQ(axis_label("bodyAngularRateWrtEi_deg_s_Yaw"), "body yaw rate wrt inertial [deg/s]");
  EXPECT_EQ(axis_label("eulerAngle_deg_Pitch"), "pitch angle [deg]");
  EXPECT_EQ(axis_label("trueAirspeed_nmi_h"), "true airspeed [nmi/h]");
  EXPECT_EQ(axis_label("airDensity_slug_ft3"), "air density [slug/ft³]");
  EXPECT_EQ(axis_label("localGravity_ft_s2"), "local gravity [ft/s²]");
  EXPECT_EQ(axis_label("ambientTemperature_dgR"), "ambient temperature [°R]");
  EXPECT_EQ(axis_label("feVelocity_ft_s_X"), "north velocity wrt Earth [ft/s]");
  EXPECT_EQ(axis_label("feVelocity_ft_s_Z"), "down velocity wrt Earth [ft/s]");
  EXPECT_EQ(axis_label("aero_bodyForce_lbf_Y"), "aerodynamic body force Y [lbf]");
  EXPECT_EQ(axis_label("aero_bodyMoment_ftlbf_N"), "aerodynamic yawing moment [ft·lbf]");
  EXPECT_EQ(axis_label("altitudeRateWrtMsl_ft_min"), "climb rate [ft/min]");
  EXPECT_EQ(axis_label("mach"), "Mach number");
  // Not in the table: the camelCase split, then the unit suffix.
  EXPECT_EQ(axis_label("gimbalAngleRate_deg_s"), "gimbal angle rate [deg/s]");
  EXPECT_EQ(axis_label("thrustVector_lbf_Z"), "thrust vector Z [lbf]");
  // A suffix that is no unit stays part of the name, split too.
  EXPECT_EQ(axis_label("inverse_flattening"), "inverse flattening");
  EXPECT_EQ(report::signal_label("semiMajorAxis_m").quantity, "semi-major axis");
  EXPECT_EQ(report::signal_label("semiMajorAxis_m").unit, "m");
}

TEST(ReportModel, SignalsBelowTheResolutionFloorAreOneLine) {
  // Case 9's latitude: 1e-18 deg of rounding off the equator.
  const std::vector<double> lat{0.0, 1e-18, -2e-18, 3e-19};
  const report::Resolution r = report::resolution_of({&lat});
  EXPECT_FALSE(r.resolved());
  EXPECT_DOUBLE_EQ(r.floor, reference::resolution_floor(2e-18));  // the floor of max |value|
  const std::string line = report::unresolved_line("latitude_deg", "deg", r, "sixdof and every SIM");
  EXPECT_EQ(line.rfind("geodetic latitude [deg]: 0 deg for sixdof and every SIM to within the resolution floor 1e-12 deg", 0),
            0u)
      << line;
  // A constant far from 0: the floor scales with the magnitude (1e-9 of it).
  const std::vector<double> alt{30000.0, 30000.0 + 1e-6}, alt2{30000.0 + 2e-5};
  EXPECT_FALSE(report::resolution_of({&alt, &alt2}).resolved());
  const std::vector<double> alt3{30000.0 + 1e-4};  // 1e-4 > 3e-5 + 1e-12
  EXPECT_TRUE(report::resolution_of({&alt, &alt3}).resolved());
  EXPECT_EQ(report::max_abs({{1.0, -3.0, std::nan("")}, {2.0}}), 3.0);
}

TEST(ReportModel, CaseSectionSummarisesUnresolvedSignalsAndTheOverviewCountsVerdicts) {
  const fs::path dir = fresh_temp_dir("report_model");
  // A case file of our own, with two signals: altitude (resolved) and a
  // latitude at rounding level; no NESC data, so no SIMs.
  report::CaseRun run;
  run.case_id = "atmos-09";
  run.file = dir / "atmos-09.h5";
  TimeHistory th;
  th.names = {"altitudeMsl_ft", "latitude_deg"};
  th.units = {"ft", "deg"};
  th.time_s = {0.0, 1.0, 2.0};
  th.columns = {{30000.0, 29900.0, 29600.0}, {0.0, 1e-18, 2e-18}};
  run.ours = th;
  report::ReportInputs in;
  in.cases.push_back(run);
  in.explanations = {{"atmos-09", "01", "all", "atmosphere table (3 signals); not explained (2 signals); no significant difference (4 signals)", "0.9", "0.1"},
                     {"atmos-09", "02", "all", "not explained (5 signals)", "0", "1"},
                     {"atmos-09", "01", "airDensity_slug_ft3", "atmosphere table", "0.99", "1e-9"}};
  in.have_explanations = true;
  const reference::Catalog catalog = reference::Catalog::load(SIXDOF_TEST_CASES_DIR);
  report::ReportOptions opt;
  opt.out_dir = dir;
  const report::Report rep = report::build_report(in, catalog, opt);
  ASSERT_EQ(rep.sections.size(), 2u);
  EXPECT_EQ(rep.sections[0].id, "overview");
  const auto& ov = std::get<report::Table>(rep.sections[0].blocks.at(0));
  ASSERT_EQ(ov.rows.size(), 1u);
  EXPECT_EQ(ov.rows[0][0], "atmos-09");
  EXPECT_EQ(ov.rows[0][2], "none");  // no SIMs without the data directory
  // The named causes of each SIM's summary row; a SIM without one says so.
  EXPECT_EQ(ov.rows[0].back(), "SIM 01: atmosphere table (3 signals) | SIM 02: not explained");
  EXPECT_EQ(ov.row_link[0], "atmos-09");
  std::size_t plots = 0;
  std::string notes;
  for (const report::Block& b : rep.sections[1].blocks) {
    if (const auto* p = std::get_if<report::Plot>(&b)) {
      ++plots;
      EXPECT_EQ(p->y_label, "altitude MSL [ft]");
      EXPECT_EQ(p->x_label, "time [s]");
    }
    if (const auto* p = std::get_if<report::Paragraph>(&b); p && p->note) notes += p->text + "\n";
  }
  EXPECT_EQ(plots, 1u);  // the latitude is a line, not a plot
  EXPECT_NE(notes.find("geodetic latitude [deg]: 0 deg for sixdof to within the resolution floor"), std::string::npos)
      << notes;
  fs::remove_all(dir);
}

TEST(ReportModel, OverviewRowOfAComparison) {
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3};
  std::vector<std::pair<std::string, TimeHistory>> sims{
      {"01", one_signal("altitudeMsl_ft", "ft", t, {0.0, 1.0, 2.0, 3.0})},
      {"02", one_signal("altitudeMsl_ft", "ft", t, {0.0, 1.001, 2.001, 3.001})},
      {"03", one_signal("altitudeMsl_ft", "ft", t, {0.0, 0.999, 1.998, 2.997})}};
  const auto ours = one_signal("altitudeMsl_ft", "ft", t, {0.0, 1.5, 2.5, 3.5});  // far outside
  const reference::CaseComparison cmp = reference::compare_case("atmos-01", ours, sims);
  const std::vector<sweeps::ExplanationRow> ex{
      {"atmos-01", "02", "altitudeMsl_ft", "recording lag of 1 frame", "0.5", "1"},
      {"atmos-01", "02", "eulerAngle_deg_Roll", "recording lag of 1 frame", "0.93", "1"},
      {"atmos-01", "03", "altitudeMsl_ft", "not explained by the choices tried", "0.1", "1"}};
  const report::OverviewRow r = report::overview_row(cmp, "Dropped sphere", ex);
  EXPECT_EQ(r.sims, "01\u201303");
  EXPECT_EQ(r.inside, 0u);
  EXPECT_EQ(r.outside, 1u);
  EXPECT_EQ(r.worst_signal, "altitudeMsl_ft");
  EXPECT_GT(r.worst_ratio, 1.0);
  // Without summary rows: each named cause once, with its best signal.
  EXPECT_EQ(r.explanation, "SIM 02: recording lag of 1 frame (eulerAngle_deg_Roll, 93 %)");
  const report::Table tab = report::overview_table({r});
  EXPECT_EQ(tab.row_class[0], "outside");
  EXPECT_EQ(tab.rows[0][6], "altitude MSL [ft]");
}

TEST(ReportModel, ExplainTableRoundTripsAndRejectsOtherFiles) {
  const fs::path dir = fresh_temp_dir("explain_rt");
  {
    std::ofstream o(dir / "e.csv");
    o << sweeps::kExplainCsvHeader << "\n" << "atmos-09,01,all," << io::csv_field("a, \"b\"") << ",0.5,\n";
  }
  const auto rows = sweeps::read_explain_csv(dir / "e.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].explanation, "a, \"b\"");
  EXPECT_EQ(rows[0].residual, "");
  std::ofstream(dir / "bad.csv") << "case,sim\n";
  EXPECT_THROW(sweeps::read_explain_csv(dir / "bad.csv"), std::invalid_argument);
  fs::remove_all(dir);
}

namespace {

// A 3 x 2 integrator x step sweep of one case with two signals: altitude
// (variants differ) and a latitude at rounding level.
struct Sweep {
  batch::CaseData data;
  std::vector<batch::StoredVariant> variants;
  std::map<std::size_t, report::VariantVerdict> verdicts;
};
Sweep make_sweep() {
  Sweep s;
  s.data.layout.case_id = "atmos-09";
  s.data.layout.signals = {"altitudeMsl_ft", "latitude_deg"};
  s.data.layout.units = {"ft", "deg"};
  s.data.layout.time_s = {0.0, 1.0, 2.0};
  s.data.values.resize(2);
  const char* integrators[] = {"euler", "rk2", "rk4"};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 2; ++k) {
      batch::StoredVariant v;
      v.row.case_id = "atmos-09";
      v.row.grid[sweeps::GridAxisId::Integrator] = integrators[i];
      v.row.grid[sweeps::GridAxisId::Step] = k == 0 ? "0.1" : "0.01";
      v.row.grid[sweeps::GridAxisId::Atmosphere] = "us1976";
      v.row.grid[sweeps::GridAxisId::GravityDirection] = "geodetic";
      v.row.grid[sweeps::GridAxisId::Constants] = "wgs84";
      v.status = batch::VariantStatus::Ok;
      const std::size_t index = s.variants.size();
      s.variants.push_back(v);
      s.data.variant_of_row.push_back(static_cast<std::int64_t>(index));
      const double err = 1.0 / static_cast<double>((i + 1) * (i + 1) * (k + 1));  // rk4 at 0.01 s best
      for (double t : s.data.layout.time_s) {
        s.data.values[0].push_back(30000.0 - 16.0 * t * t + err * t);
        s.data.values[1].push_back(1e-18 * t * static_cast<double>(index));
      }
      report::VariantVerdict vd;
      vd.status = "ok";
      vd.has_verdict = true;
      vd.inside = 10 + i;
      vd.outside = 2 - std::min<std::size_t>(2, i);
      vd.worst_signal = "altitudeMsl_ft";
      vd.worst_ratio = err;
      s.verdicts[index] = vd;
    }
  return s;
}

}  // namespace

TEST(ReportModel, SweepShowsDeviationsFromTheBaselineWithSettingsOnce) {
  const Sweep s = make_sweep();
  std::vector<std::size_t> all{0, 1, 2, 3, 4, 5};
  // rk4 (10 + 2 inside, 0 outside) at 0.01 s (the smaller worst ratio).
  EXPECT_EQ(report::choose_baseline(all, s.variants, s.verdicts), 5u);
  const report::Section sec = report::sweep_section("sw.h5", s.data, s.variants, s.verdicts, {}, std::nullopt);
  EXPECT_EQ(sec.id, "sw-atmos-09");
  std::vector<const report::Plot*> plots;
  const report::Table* table = nullptr;
  std::string text;
  for (const report::Block& b : sec.blocks) {
    if (const auto* p = std::get_if<report::Plot>(&b)) plots.push_back(p);
    if (const auto* t = std::get_if<report::Table>(&b)) table = t;
    if (const auto* p = std::get_if<report::Paragraph>(&b)) text += p->text + "\n";
  }
  // The fixed settings once, the varied ones named.
  EXPECT_NE(text.find("Varied: integrator, step [s]. Fixed for every variant: atmosphere us1976, gravity geodetic, "
                      "constants wgs84; every other axis at its default."),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Baseline: variant 5 (integrator rk4, step [s] 0.01)"), std::string::npos) << text;
  // The latitude is a line; the altitude the 5 other variants' deviations.
  EXPECT_NE(text.find("geodetic latitude [deg]: 0 deg for every variant"), std::string::npos) << text;
  ASSERT_EQ(plots.size(), 2u);  // the deviations, linear and |deviation| on a log axis
  EXPECT_EQ(plots[0]->log_floor, 0.0);
  EXPECT_EQ(plots[1]->log_floor, reference::resolution_floor(30000.0));
  EXPECT_EQ(plots[1]->y_label, "|\u0394| altitude MSL [ft]");
  const report::Plot& p = *plots[0];
  EXPECT_EQ(p.y_label, "\u0394 altitude MSL [ft]");
  ASSERT_EQ(p.lines.size(), 5u);
  // Variant 0 (euler, 0.1 s) minus the baseline at t = 2 s: (1 - 1/18) * 2.
  EXPECT_NEAR(p.lines[0].y[2], (1.0 - 1.0 / 18.0) * 2.0, 1e-9);
  // Colour by integrator, dash by step.
  EXPECT_EQ(p.lines[0].color, p.lines[1].color);     // euler 0.1, euler 0.01
  EXPECT_NE(p.lines[0].dash, p.lines[1].dash);
  EXPECT_NE(p.lines[0].color, p.lines[2].color);     // euler, rk2
  EXPECT_EQ(p.lines[0].dash, p.lines[2].dash);       // both 0.1 s
  // The verdict table: one row per variant, the baseline marked.
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rows.size(), 6u);
  EXPECT_EQ(table->header, (std::vector<std::string>{"variant", "integrator", "step [s]", "status", "inside", "outside",
                                                     "worst signal", "deviation / tolerance"}));
  EXPECT_EQ(table->rows[5][0], "5 (baseline)");
  EXPECT_EQ(table->row_class[5], "baseline");
  EXPECT_EQ(table->row_class[0], "outside");
  // No successful variant: said, nothing plotted, no error.
  Sweep failed = s;
  for (auto& v : failed.variants) v.status = batch::VariantStatus::Failed;
  const report::Section none = report::sweep_section("sw.h5", failed.data, failed.variants, {}, {}, std::nullopt);
  ASSERT_EQ(none.blocks.size(), 1u);
  EXPECT_NE(std::get<report::Paragraph>(none.blocks[0]).text.find("none successful"), std::string::npos);
  // An asked-for baseline wins.
  const report::Section asked = report::sweep_section("sw.h5", s.data, s.variants, s.verdicts, {}, 0);
  for (const report::Block& b : asked.blocks)
    if (const auto* t = std::get_if<report::Table>(&b)) {
      EXPECT_EQ(t->rows[0][0], "0 (baseline)");
    }
}

TEST(ReportModel, VariantSummaryIsReadByColumnName) {
  const fs::path dir = fresh_temp_dir("summary_csv");
  std::ofstream(dir / "s.summary.csv")
      << "variant,case,integrator,step_s,atmosphere,gravity_direction,constants,recording_lag_frames,sample,status,"
         "message,final_altitudeMsl_ft,signals_inside,signals_outside,worst_signal,worst_deviation_over_tolerance\n"
         "0,atmos-09,rk4,0.01,a,g,c,0,-1,ok,,100,12,1,mach,3.5\n"
         "1,atmos-09,rk4,0.1,a,g,c,0,-1,failed,diverged; bad,nan,,,,\n";
  const auto v = report::read_variant_summary(dir / "s.summary.csv");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(v.at(0).has_verdict);
  EXPECT_EQ(v.at(0).inside, 12u);
  EXPECT_EQ(v.at(0).outside, 1u);
  EXPECT_EQ(v.at(0).worst_signal, "mach");
  EXPECT_DOUBLE_EQ(v.at(0).worst_ratio, 3.5);
  EXPECT_FALSE(v.at(1).has_verdict);
  EXPECT_EQ(v.at(1).status, "failed");
  std::ofstream(dir / "x.csv") << "a,b\n1,2\n";
  EXPECT_THROW(report::read_variant_summary(dir / "x.csv"), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(ReportModel, SeriesPaletteIsFixedAndCyclesWithDashes) {
  std::set<std::string> first;
  for (std::size_t k = 0; k < report::kSeriesColors; ++k) {
    first.insert(report::series_color(k));
    EXPECT_EQ(report::series_dash(k), "");
  }
  EXPECT_EQ(first.size(), static_cast<std::size_t>(report::kSeriesColors));
  EXPECT_EQ(report::series_color(0), "#4e79a7");  // Tableau 10
  EXPECT_EQ(report::series_color(10), report::series_color(0));
  EXPECT_NE(report::series_dash(10), "");
  EXPECT_NE(report::series_dash(20), report::series_dash(10));
}
