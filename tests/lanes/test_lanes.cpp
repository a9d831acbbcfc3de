// The lane path (core/lanes/, batch/lane_packs):
//   - daveml::LaneProgram against Model::evaluate on every slot, bit for bit
//     (it performs the same IEEE operations in the same order), with random
//     inputs that make the lanes take different branches and table cells;
//   - the lane kernels' derivative against the scalar one, in every US 1976
//     layer;
//   - packs of cases 1-10 x euler/rk2/rk3/rk4/abm4 with dispersed initial
//     conditions, aero and inertia constants, against simulate(), on every
//     ISA of this CPU (the contract: expect_pack_equals_scalar);
//   - a pack with a failing lane gives the scalar statuses and histories;
//   - a Monte-Carlo batch gives the scalar store's statuses and, within the
//     contract, its histories.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <random>
#include <sstream>

#include "batch/batch_runner.hpp"
#include "batch/batch_store.hpp"
#include "batch/lane_packs.hpp"
#include "core/lanes/atmospheric_pack.hpp"
#include "core/scenario/run.hpp"
#include "core/vehicle/daveml/model.hpp"
#include "reference/catalog.hpp"
#include "sweeps/variant_spec.hpp"
#include "tests/support/catalog.hpp"
#include "tests/support/history_difference.hpp"

using namespace sixdof;
namespace fs = std::filesystem;

namespace {

using sixdof::test::catalog;
using sixdof::test::history_difference;
using sixdof::test::HistoryDifference;

// Equal bit patterns (so NaN == NaN and +0 != -0 are judged as stored).
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

::testing::AssertionResult same_history(const TimeHistory& a, const TimeHistory& b) {
  if (a.names != b.names) return ::testing::AssertionFailure() << "signal names differ";
  if (a.time_s != b.time_s) return ::testing::AssertionFailure() << "record times differ";
  if (a.columns.size() != b.columns.size()) return ::testing::AssertionFailure() << "column counts differ";
  for (std::size_t k = 0; k < a.columns.size(); ++k) {
    if (a.columns[k].size() != b.columns[k].size()) return ::testing::AssertionFailure() << a.names[k] << ": lengths differ";
    for (std::size_t i = 0; i < a.columns[k].size(); ++i)
      if (!same_bits(a.columns[k][i], b.columns[k][i]))
        return ::testing::AssertionFailure() << a.names[k] << " at t = " << a.time_s[i] << ": "
                                             << a.columns[k][i] << " vs " << b.columns[k][i];
  }
  return ::testing::AssertionSuccess();
}

// --- daveml::LaneProgram ----------------------------------------------------

// Every lane's every slot against the scalar evaluator of that lane's model.
void expect_lanes_match_scalar(const std::vector<daveml::Model>& models, int trials, bool same_inputs_in_all_lanes) {
  const daveml::LaneProgram program(models);
  const std::size_t w = models.size(), n = models.front().workspace_size();
  std::mt19937_64 rng(7);
  // Inputs over [-4, 8] with exact small integers and halves mixed in, so
  // conditionals go both ways and lookups land on breakpoints and outside.
  std::uniform_real_distribution<double> u(-4.0, 8.0);
  auto draw = [&] { return rng() % 4 == 0 ? std::round(2.0 * u(rng)) / 2.0 : u(rng); };
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<std::vector<double>> scalar_ws(w);
    std::vector<double> lane_ws = program.make_workspace();
    std::vector<double> shared;
    for (std::size_t j = 0; j < models.front().inputs().size(); ++j) shared.push_back(draw());
    for (std::size_t l = 0; l < w; ++l) {
      scalar_ws[l] = models[l].make_workspace();
      std::size_t j = 0;
      for (int slot : models[l].inputs()) {
        const double x = same_inputs_in_all_lanes ? shared[j++] : draw();
        scalar_ws[l][static_cast<std::size_t>(slot)] = x;
        lane_ws[static_cast<std::size_t>(slot) * w + l] = x;
      }
      models[l].evaluate(scalar_ws[l]);
    }
    program.evaluate(lane_ws);
    for (std::size_t l = 0; l < w; ++l)
      for (std::size_t k = 0; k < n; ++k)
        ASSERT_TRUE(same_bits(scalar_ws[l][k], lane_ws[k * w + l]))
            << models[l].file() << " lane " << l << " of " << w << ", slot " << k << " ("
            << (k < static_cast<std::size_t>(models[l].variable_count()) ? models[l].varID(static_cast<int>(k)) : "")
            << "), trial " << trial << ": " << scalar_ws[l][k] << " vs " << lane_ws[k * w + l];
  }
}

std::vector<daveml::Model> copies(const fs::path& file, std::size_t w) {
  return std::vector<daveml::Model>(w, daveml::Model::load(file));
}

const fs::path kFixtures = SIXDOF_TEST_FIXTURES_DIR;
const fs::path kModels = fs::path(SIXDOF_TEST_DATA_DIR) / "models";

TEST(LaneProgram, EveryLaneEqualsTheScalarEvaluatorBitForBit) {
  const std::vector<fs::path> files = {kFixtures / "daveml" / "mathml.dml", kFixtures / "daveml" / "tables.dml",
                                       kModels / "atmospheric_simple" / "brick_aero.dml",
                                       kModels / "F16_package" / "F16_S119_source" / "F16_aero.dml",
                                       kModels / "F16_package" / "F16_S119_source" / "F16_control.dml"};
  // 4 and 8: the unrolled evaluator (and its lane-by-lane finish when a
  // conditional diverges); 3: a width that always runs lane by lane.
  for (const fs::path& f : files)
    for (std::size_t w : {4u, 8u, 3u}) {
      SCOPED_TRACE(f.string() + " W=" + std::to_string(w));
      expect_lanes_match_scalar(copies(f, w), 200, false);
      expect_lanes_match_scalar(copies(f, w), 50, true);  // no divergence: the lane evaluator to the end
    }
}

TEST(LaneProgram, LanesCarryTheirOwnConstants) {
  const fs::path f = kModels / "atmospheric_simple" / "brick_aero.dml";
  std::vector<daveml::Model> models;
  for (double cmq : {-1.0, -0.5, -2.0, 0.25})
    models.push_back(daveml::Model::load(f, {{{"CMQ_DAMPING", cmq}, {"CD", 0.01 - 0.001 * cmq}}}));
  expect_lanes_match_scalar(models, 100, false);
  expect_lanes_match_scalar(models, 20, true);
}

TEST(LaneProgram, RejectsProgramsThatDiffer) {
  const std::vector<daveml::Model> mixed = {
      daveml::Model::load(kModels / "atmospheric_simple" / "brick_aero.dml"),
      daveml::Model::load(kModels / "atmospheric_simple" / "cannonball_aero.dml")};
  EXPECT_THROW(daveml::LaneProgram{mixed}, daveml::ModelError);
  EXPECT_THROW(daveml::LaneProgram{std::vector<daveml::Model>{}}, daveml::ModelError);
}

// --- packs of the sphere and brick cases --------------------------------------

struct Lanes {
  std::vector<Scenario> scenarios;
  std::vector<Vehicle> vehicles;
  RunSettings settings;
  std::vector<const Scenario*> sp;
  std::vector<const Vehicle*> vp;
};

// W Monte-Carlo samples of a case through the sweep machinery (the deltas a
// batch would draw), materialized like the batch does.
Lanes dispersed(const std::string& id, const std::string& integrator, double step_s, long w) {
  sweeps::VariantSpec spec;
  spec.name = "lanes-test";
  spec.cases = {id};
  spec.values(sweeps::GridAxisId::Integrator) = {integrator};
  spec.values(sweeps::GridAxisId::Step) = {sweeps::grid_number_text(step_s)};
  spec.samples = w;
  spec.seed = 2026;
  const bool brick = catalog().find(id).aero_model.find("brick") != std::string::npos;
  auto add = [&](const std::string& p, double sigma) {
    sweeps::Dispersion d;
    d.parameter = p;
    d.sigma = sigma;
    spec.dispersions.push_back(d);
  };
  add("initial.velocity_ned_ft_s.E", 10.0);
  add("initial.altitude_msl_ft", 50.0);
  add("initial.euler_deg.pitch", 2.0);
  add("initial.body_rate_deg_s.q", 1.0);
  add("aero.CD", brick ? 0.001 : 0.01);
  if (brick) add("aero.CMQ_DAMPING", 0.1);
  add("inertia.XMASS", 0.01);
  sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR);
  Lanes lanes;
  for (const sweeps::Variant& v : sweeps::expand(spec)) {
    auto [s, rs] = sweeps::materialize(spec, v, catalog().find(id), SIXDOF_TEST_DATA_DIR);
    lanes.settings = resolved_settings(s, rs);
    lanes.vehicles.push_back(load_vehicle(s, SIXDOF_TEST_DATA_DIR));
    lanes.scenarios.push_back(std::move(s));
  }
  for (std::size_t l = 0; l < lanes.scenarios.size(); ++l) {
    lanes.sp.push_back(&lanes.scenarios[l]);
    lanes.vp.push_back(&lanes.vehicles[l]);
  }
  return lanes;
}

// How far the scalar run of a lane moves when its initial body rate changes
// by one ulp (the largest over the three axes): the run's own amplification
// of a rounding-sized change.
double one_ulp_sensitivity(const Scenario& scenario, const Vehicle& vehicle, const RunSettings& settings,
                           const TimeHistory& reference) {
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) {
    Scenario s = scenario;
    s.initial.w_B_rad_s[k] = std::nextafter(s.initial.w_B_rad_s[k], 1e300);
    worst = std::max(worst, history_difference(simulate(s, vehicle, settings).history, reference).relative);
  }
  return worst;
}

// The contract of core/lanes/atmospheric_pack.hpp. Every lane within 1e-12
// of its scalar run, relative to the scale of each signal's vector. A lane
// whose scalar run amplifies rounding (the tumbling brick, intermediate-axis
// instability) may differ by up to 30 times its one-ulp sensitivity: the
// lane path changes the rounding of every derivative evaluation, not of one
// initial value (measured ratio up to 8 on the lanes below; 30 keeps the
// bound about four times above that without reaching the size of a
// formula error, which shows up at 1e-6 and above). Every ISA the CPU has
// runs the pack (their results differ in the last bits through libmvec's
// pow/exp variants, so each is held to the contract).
void expect_pack_equals_scalar(const Lanes& lanes) {
  std::vector<RunResult> alone;
  for (std::size_t l = 0; l < lanes.sp.size(); ++l) {
    alone.push_back(simulate(*lanes.sp[l], *lanes.vp[l], lanes.settings));
    // ok: the pack itself runs (a failing lane would send the whole pack back to the scalar path).
    ASSERT_TRUE(alone.back().ok) << alone.back().status;
  }
  std::vector<double> bound(alone.size(), -1.0);  // 30x the one-ulp sensitivity, computed when needed
  for (lanes::LaneIsa isa : lanes::supported_lane_isas()) {
    SCOPED_TRACE(lanes::lane_isa_name(isa));
    const std::vector<RunResult> packed = lanes::simulate_pack(lanes.sp, lanes.vp, lanes.settings, isa);
    ASSERT_EQ(packed.size(), lanes.sp.size());
    for (std::size_t l = 0; l < packed.size(); ++l) {
      EXPECT_EQ(packed[l].status, alone[l].status);
      const HistoryDifference d = history_difference(packed[l].history, alone[l].history);
      if (d.relative <= 1e-12) continue;
      if (bound[l] < 0.0)
        bound[l] = 30.0 * one_ulp_sensitivity(*lanes.sp[l], *lanes.vp[l], lanes.settings, alone[l].history);
      EXPECT_LE(d.relative, bound[l]) << "lane " << l << ": " << d.where;
    }
  }
}

// One derivative evaluation of the kernels against AtmosphericFlight's, for
// eight sphere states spread over the US 1976 layers (-4 km to 84 km: the
// pow and the exp forms of the pressure), latitudes, headings and attitudes,
// at t = 0 and at t = 1000 s (Earth turned by 4.2 deg). Each component of
// r', v', q', w' may differ by 1e-14 of its 3- or 4-vector's size (about 45
// ulp: the roundings in which the two formulations differ, Bowring on
// (cos, sin) pairs vs atan2/sin/cos, libmvec's pow vs glibc's) plus 4 times
// the scalar derivative's own change for a one-ulp move of the position: the
// geodetic height is a difference of Earth-radius-sized numbers, so its
// rounding (~1e-9 m) reaches the density and the drag (measured: the
// kernels' difference is 1.01 times that change at most). A formula error,
// such as a dropped J2 term (1e-3 of g) or a wrong layer, is 1e-6 or more.
// The same for the model variants a sweep selects: geocentric-radial and
// inverse-square gravitation, the English sea-level constants, a tabular
// atmosphere (the per-lane scalar fallback), a steady and a sheared wind,
// and lanes above 86 km (the per-lane scalar part of the standard) mixed
// with lanes below.
constexpr double kLayerAltitudes_m[8] = {-4000.0, 5000.0, 15000.0, 25000.0, 40000.0, 49000.0, 60000.0, 84000.0};
void expect_kernel_derivatives_equal_scalar(Lanes& lanes, const double (&altitudes_m)[8] = kLayerAltitudes_m) {
  for (int l = 0; l < 8; ++l) {
    InitialConditions& ic = lanes.scenarios[static_cast<std::size_t>(l)].initial;
    ic.position.h_m = altitudes_m[l];
    ic.position.lat_rad = (-80.0 + 20.0 * l) * std::numbers::pi / 180.0;
    ic.attitude_BN.yaw_rad = 0.7 * l;
    ic.attitude_BN.roll_rad = 0.3 * l;
    ic.w_B_rad_s = Vector3(0.01 * l, -0.02, 0.03);
  }
  for (lanes::LaneIsa isa : lanes::supported_lane_isas()) {
    for (double t : {0.0, 1000.0}) {
      SCOPED_TRACE(std::string(lanes::lane_isa_name(isa)) + " t = " + std::to_string(t));
      const std::vector<State13> packed = lanes::pack_derivatives(lanes.sp, lanes.vp, lanes.settings, 1, isa, t);
      for (int l = 0; l < 8; ++l) {
        AtmosphericFlight f(*lanes.sp[static_cast<std::size_t>(l)], *lanes.vp[static_cast<std::size_t>(l)],
                            lanes.settings);
        State13 d;
        const State13 x0 = f.initial_state();
        f(t, x0, d);
        // The scalar derivative's own change when the position moves by one
        // ulp per component (the geodetic height, a difference of numbers of
        // Earth-radius size, carries it into the density and the drag).
        State13 ulp_change = State13::Zero();
        for (int i = 0; i < 3; ++i) {
          State13 x1 = x0, d1;
          x1(i) = std::nextafter(x1(i), 1e300);
          f(t, x1, d1);
          ulp_change = ulp_change.cwiseMax((d1 - d).cwiseAbs());
        }
        for (auto [from, n] : {std::pair{0, 3}, {3, 3}, {6, 4}, {10, 3}}) {
          const double scale = d.segment(from, n).norm();
          for (int k = from; k < from + n; ++k) {
            const double diff = std::abs(packed[static_cast<std::size_t>(l)](k) - d(k));
            EXPECT_LE(diff, 1e-14 * scale + 4.0 * ulp_change(k))
                << "lane " << l << " (h " << altitudes_m[l] << " m) component " << k << ": "
                << packed[static_cast<std::size_t>(l)](k) << " vs " << d(k);
          }
        }
      }
    }
  }
}

TEST(LaneKernels, DerivativeEqualsTheScalarOneInEveryLayer) {
  Lanes lanes = dispersed("atmos-09", "rk4", 0.01, 8);
  expect_kernel_derivatives_equal_scalar(lanes);
}

TEST(LaneKernels, DerivativeEqualsTheScalarOneForEveryModelVariant) {
  auto variant = [](const char* what, auto change) {  // change(scenario, settings) for every lane
    SCOPED_TRACE(what);
    Lanes lanes = dispersed("atmos-09", "rk4", 0.01, 8);
    for (Scenario& s : lanes.scenarios) change(s, lanes.settings);
    expect_kernel_derivatives_equal_scalar(lanes);
  };
  variant("geocentric radial", [](Scenario&, RunSettings& rs) { rs.gravity_direction = GravityDirection::GeocentricRadial; });
  variant("inverse square", [](Scenario& s, RunSettings&) { s.gravitation = GravitationModel::InverseSquare; });
  variant("English sea level", [](Scenario&, RunSettings& rs) { rs.atmosphere = rs.atmosphere.with_sea_level(SeaLevelSet::EnglishHandbook); });
  variant("steady wind", [](Scenario& s, RunSettings&) {
    s.wind.kind = WindModel::Kind::Steady;
    s.wind.steady_N_m_s = Vector3(3.0, -12.0, 0.5);
  });
  variant("shear", [](Scenario& s, RunSettings&) {
    s.wind.kind = WindModel::Kind::LinearShear;
    s.wind.east_at_msl_m_s = -5.0;
    s.wind.east_per_m_1_s = 1e-3;
  });
  Lanes table = dispersed("atmos-09", "rk4", 0.01, 8);  // the NESC-style tables start at sea level
  table.settings.atmosphere = Atmosphere::table_uniform(1000.0);
  const double positive_m[8] = {100.0, 5000.0, 15500.0, 25000.0, 40000.0, 49000.0, 60000.0, 84000.0};
  expect_kernel_derivatives_equal_scalar(table, positive_m);
  Lanes high = dispersed("atmos-09", "rk4", 0.01, 8);
  const double mixed_m[8] = {100000.0, 5000.0, 87000.0, 25000.0, 150000.0, 49000.0, 86000.0, 300000.0};
  expect_kernel_derivatives_equal_scalar(high, mixed_m);
}

TEST(LanePack, Cases1To10EveryFixedStepIntegratorMatchScalarOnEveryIsa) {
  for (int c = 1; c <= 10; ++c) {
    const std::string id = (c < 10 ? "atmos-0" : "atmos-") + std::to_string(c);
    for (const char* integrator : {"euler", "rk2", "rk3", "rk4", "abm4"}) {
      SCOPED_TRACE(id + " " + integrator);
      // 0.02 s: 1500 steps of the 30 s cases keeps the test short.
      const Lanes lanes = dispersed(id, integrator, 0.02, 4);  // width 8: WidthsTwoAndEightAndTheCaseStep
      // The dispersion reached every lane.
      EXPECT_NE(lanes.scenarios[0].initial.v_EB_N_m_s, lanes.scenarios[1].initial.v_EB_N_m_s);
      expect_pack_equals_scalar(lanes);
    }
  }
}

TEST(LanePack, WidthsTwoAndEightAndTheCaseStep) {
  expect_pack_equals_scalar(dispersed("atmos-09", "rk4", 0.02, 2));
  expect_pack_equals_scalar(dispersed("atmos-02", "rk4", 0.02, 8));
  expect_pack_equals_scalar(dispersed("atmos-10", "rk4", 0.0, 4));  // the case's own 5 ms step
}

TEST(LanePack, AFailingLaneGetsItsScalarStatusAndTheOthersTheirResults) {
  Lanes lanes = dispersed("atmos-09", "rk4", 0.02, 4);
  // Lane 2 starts 4.9 km below sea level going down at 1 km/s: it leaves the
  // US 1976 range (-5 km) within the first second.
  lanes.scenarios[2].initial.position.h_m = -4900.0;
  lanes.scenarios[2].initial.v_EB_N_m_s = Vector3(0.0, 0.0, 1000.0);
  const std::vector<RunResult> packed = lanes::simulate_pack(lanes.sp, lanes.vp, lanes.settings);
  for (std::size_t l = 0; l < packed.size(); ++l) {
    const RunResult alone = simulate(*lanes.sp[l], *lanes.vp[l], lanes.settings);
    EXPECT_EQ(alone.ok, l != 2) << alone.status;
    EXPECT_EQ(packed[l].ok, alone.ok);
    EXPECT_EQ(packed[l].status, alone.status);
    EXPECT_LE(history_difference(packed[l].history, alone.history).relative, 1e-12) << "lane " << l;
    EXPECT_TRUE(same_history(packed[l].history, lanes::simulate_alone(*lanes.sp[l], *lanes.vp[l], lanes.settings).history))
        << "lane " << l;
  }
}

// What makes a batch store independent of the grouping: a variant gets the
// same bits in a pack of 8, in a pack of 4 with other variants, and alone.
TEST(LanePack, AVariantsBitsDoNotDependOnItsPack) {
  const Lanes eight = dispersed("atmos-09", "rk4", 0.02, 8);
  for (lanes::LaneIsa isa : lanes::supported_lane_isas()) {
    SCOPED_TRACE(lanes::lane_isa_name(isa));
    const std::vector<RunResult> in8 = lanes::simulate_pack(eight.sp, eight.vp, eight.settings, isa);
    const std::vector<const Scenario*> sp4(eight.sp.begin() + 4, eight.sp.end());
    const std::vector<const Vehicle*> vp4(eight.vp.begin() + 4, eight.vp.end());
    const std::vector<RunResult> in4 = lanes::simulate_pack(sp4, vp4, eight.settings, isa);
    for (std::size_t l = 4; l < 8; ++l) {
      EXPECT_TRUE(same_history(in8[l].history, in4[l - 4].history)) << "lane " << l;
      EXPECT_TRUE(same_history(in8[l].history, lanes::simulate_alone(*eight.sp[l], *eight.vp[l], eight.settings, isa).history))
          << "lane " << l;
    }
  }
}

TEST(LanePack, EligibilityKeepsAdaptiveLagAndOtherFlightsScalar) {
  RunSettings rs;
  EXPECT_TRUE(lanes::lane_eligible(catalog().find("atmos-09"), rs));
  rs.integrator = IntegratorKind::DormandPrince54;
  EXPECT_FALSE(lanes::lane_eligible(catalog().find("atmos-09"), rs));
  rs.integrator = IntegratorKind::Rk4;
  rs.recording_lag_steps = 1;
  EXPECT_FALSE(lanes::lane_eligible(catalog().find("atmos-09"), rs));
  rs.recording_lag_steps = 0;
  EXPECT_FALSE(lanes::lane_eligible(catalog().find("atmos-11"), rs));  // F-16
  EXPECT_FALSE(lanes::lane_eligible(catalog().find("orbit-01"), rs));
  EXPECT_FALSE(lanes::lane_compatible(catalog().find("atmos-09"), catalog().find("atmos-10")));
  // A pack of two different cases is refused, not run.
  Lanes a = dispersed("atmos-09", "rk4", 0.02, 2), b = dispersed("atmos-02", "rk4", 0.02, 2);
  const std::vector<const Scenario*> sp = {a.sp[0], b.sp[0]};
  const std::vector<const Vehicle*> vp = {a.vp[0], b.vp[0]};
  EXPECT_THROW(lanes::simulate_pack(sp, vp, a.settings), std::invalid_argument);
}

// --- the batch engine -----------------------------------------------------------

TEST(LanePacks, PlanCoversEveryVariantOncePackingOnlyCompatibleOnes) {
  sweeps::VariantSpec spec;
  spec.cases = {"atmos-09", "atmos-11"};
  spec.values(sweeps::GridAxisId::Integrator) = {"rk4", "dp54"};
  spec.samples = 10;
  spec.seed = 1;
  const std::vector<sweeps::Variant> variants = sweeps::expand(spec);
  std::vector<std::size_t> all(variants.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const auto units = batch::plan_work_units(variants, all, catalog(), 4);
  std::vector<int> seen(variants.size(), 0);
  std::size_t packs = 0;
  for (const auto& u : units) {
    for (std::size_t i : u) ++seen[i];
    if (u.size() == 1) continue;
    ++packs;
    ASSERT_EQ(u.size(), 4u);
    for (std::size_t i : u) {
      EXPECT_EQ(variants[i].case_id, "atmos-09");
      EXPECT_EQ(variants[i].grid[sweeps::GridAxisId::Integrator], "rk4");
    }
  }
  EXPECT_EQ(seen, std::vector<int>(variants.size(), 1));
  EXPECT_EQ(packs, 2u);  // 10 rk4 samples of case 9: two packs of 4, two alone
  EXPECT_EQ(batch::plan_work_units(variants, all, catalog(), 1).size(), variants.size());
}

TEST(LanePacks, MonteCarloStoreMatchesTheScalarStore) {
  const fs::path d = fs::temp_directory_path() / ("sixdof_lanes_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  // rk4 and euler packs of cases 9 and 6 plus adaptive dp54 variants (scalar),
  // 9 samples: packs of 4 and a remainder alone; one sample fails (below the
  // 1000 m table's range, which starts at sea level). The table sends the
  // atmosphere through the per-lane scalar call of the pack.
  const std::string text = R"(name = "lanes"
cases = ["atmos-09", "atmos-06"]
[grid]
integrator = ["rk4", "euler", "dp54"]
step_s = [0.05]
atmosphere = ["table-1000m"]
[monte_carlo]
samples = 9
seed = 3
[[monte_carlo.dispersion]]
parameter = "initial.velocity_ned_ft_s.E"
distribution = "normal"
sigma = 10.0
[[monte_carlo.dispersion]]
parameter = "initial.altitude_msl_ft"
distribution = "uniform"
low = -40.0
high = 160.0
[[monte_carlo.dispersion]]
parameter = "aero.CD"
distribution = "normal"
sigma = 0.001
)";
  std::ofstream(d / "lanes.toml") << text;
  const sweeps::VariantSpec spec = sweeps::read_variant_spec(d / "lanes.toml", catalog(), SIXDOF_TEST_DATA_DIR);
  batch::BatchOptions with, without;
  with.quiet = without.quiet = true;
  with.threads = without.threads = 2;
  with.lanes = 4;
  without.lanes = 1;
  const batch::BatchReport a = batch::run_batch(spec, catalog(), SIXDOF_TEST_DATA_DIR, d / "lanes.h5", with);
  const batch::BatchReport b = batch::run_batch(spec, catalog(), SIXDOF_TEST_DATA_DIR, d / "scalar.h5", without);
  EXPECT_GT(a.failed, 0u);  // the failure path is part of what is compared
  EXPECT_LT(a.failed, a.variants);
  EXPECT_EQ(a.failed, b.failed);
  // Packs form inside a store chunk (8 rows of a case, batch::rows_per_chunk):
  // per case rows 0-7 (rk4) give two packs of 4, rows 9-15 (euler) one pack
  // and 3 alone; rows 8, 16-17 (grid points split by a chunk boundary) and
  // dp54 run alone.
  EXPECT_EQ(a.in_lane_packs, 24u);
  EXPECT_EQ(b.in_lane_packs, 0u);
  // The same statuses and messages; every history within the lane contract.
  const auto va = batch::read_variants(d / "lanes.h5"), vb = batch::read_variants(d / "scalar.h5");
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i) {
    EXPECT_EQ(va[i].status, vb[i].status) << "variant " << i;
    EXPECT_EQ(va[i].message, vb[i].message) << "variant " << i;
    const HistoryDifference h =
        history_difference(batch::read_variant_history(d / "lanes.h5", i), batch::read_variant_history(d / "scalar.h5", i));
    EXPECT_LE(h.relative, 1e-12) << "variant " << i << ": " << h.where;
  }
  fs::remove_all(d);
}

}  // namespace
