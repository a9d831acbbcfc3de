// Tests of the DAVE-ML reader/compiler (core/vehicle/daveml): the embedded
// NESC check cases, hand computations on the NESC brick/cannonball models,
// table and MathML semantics on our own fixtures (tests/fixtures/daveml),
// malformed input, units, concurrency and a speed sanity check.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "core/vehicle/daveml/model.hpp"

namespace {

namespace fs = std::filesystem;
using sixdof::daveml::LoadOptions;
using sixdof::daveml::Model;
using sixdof::daveml::ModelError;
using sixdof::daveml::unit_to_si;
using sixdof::daveml::UnitError;

fs::path nesc(const std::string& rel) { return fs::path(SIXDOF_TEST_DATA_DIR) / "models" / rel; }
fs::path fixture(const std::string& name) { return fs::path(SIXDOF_TEST_FIXTURES_DIR) / "daveml" / name; }

// A model plus one workspace, addressed by varID.
struct Eval {
  explicit Eval(const fs::path& file, const LoadOptions& opt = {}) : m(Model::load(file, opt)), ws(m.make_workspace()) {}
  Eval& set(const char* id, double v) {
    ws[static_cast<std::size_t>(m.require(id))] = v;
    return *this;
  }
  double get(const char* id) const { return ws[static_cast<std::size_t>(m.require(id))]; }
  double run(const char* id) {
    m.evaluate(ws);
    return get(id);
  }
  Model m;
  std::vector<double> ws;
};

// Loading (and, if it loads, running the check data of) file must throw a
// ModelError whose message contains every one of parts.
void expect_model_error(const fs::path& file, const std::vector<std::string>& parts, const LoadOptions& opt = {}) {
  SCOPED_TRACE(file.string());
  try {
    const Model m = Model::load(file, opt);
    (void)m.run_check_data();
    ADD_FAILURE() << "no ModelError for " << file;
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

// ---------------------------------------------------------------------------
// NESC check cases

struct NescFile {
  const char* path;
  std::size_t shots, outputs, internals;  // expected checkData content (DAVEML.md §5)
};

const NescFile kNescFiles[] = {
    {"F16_package/F16_S119_source/F16_aero.dml", 16, 144, 800},
    {"F16_package/F16_S119_source/F16_prop.dml", 9, 54, 39},
    {"F16_package/F16_S119_source/F16_control.dml", 0, 0, 0},
    {"F16_package/F16_S119_source/F16_gnc.dml", 0, 0, 0},
    {"F16_package/F16_S119_source/F16_inertia.dml", 0, 0, 0},
    {"two-stage_package/twostage_aero.dml", 0, 0, 0},
    {"two-stage_package/twostage_inertia.dml", 0, 0, 0},
    {"two-stage_package/twostage_prop.dml", 0, 0, 0},
    {"atmospheric_simple/brick_aero.dml", 0, 0, 0},
    {"atmospheric_simple/brick_inertia.dml", 0, 0, 0},
    {"atmospheric_simple/cannonball_aero.dml", 0, 0, 0},
    {"atmospheric_simple/cannonball_inertia.dml", 0, 0, 0},
    {"orbital/orbital_cylinder_inertia.dml", 0, 0, 0},
    {"orbital/orbital_station_inertia.dml", 0, 0, 0},
};

TEST(DavemlNesc, EveryStaticShotPasses) {
  std::size_t total_shots = 0;
  for (const NescFile& f : kNescFiles) {
    SCOPED_TRACE(f.path);
    const Model m = Model::load(nesc(f.path));
    EXPECT_EQ(m.static_shot_count(), f.shots);
    const auto results = m.run_check_data();
    std::size_t outputs = 0, internals = 0, failed = 0;
    std::vector<std::string> shots;
    for (const auto& r : results) {
      (r.internal_value ? internals : outputs) += 1;
      if (!r.pass) {
        ++failed;
        ADD_FAILURE() << r.shot << " / " << r.signal << ": expected " << r.expected << ", got " << r.actual
                      << " (tol " << r.tolerance << ")";
      }
      if (shots.empty() || shots.back() != r.shot) shots.push_back(r.shot);
    }
    EXPECT_EQ(outputs, f.outputs);
    EXPECT_EQ(internals, f.internals);
    EXPECT_EQ(shots.size(), f.shots);
    total_shots += f.shots;
    if (f.shots > 0)
      std::cout << "[daveml] " << f.path << ": " << shots.size() << " staticShots, " << outputs - 0
                << " checkOutputs, " << internals << " internalValues, " << failed << " failed\n";
  }
  EXPECT_EQ(total_shots, 25u);
}

TEST(DavemlNesc, SphereInertiaHasNonNumericInitialValue) {
  // orbital_sphere_inertia.dml literally says initialValue="(2/5)&#960;".
  expect_model_error(nesc("orbital/orbital_sphere_inertia.dml"),
                     {"orbital_sphere_inertia.dml:39:", "varID=\"XIXX\"", "initialValue", "(2/5)"});
  // With the three moments overridden (by varID or name) it loads, and the overrides are used.
  LoadOptions opt;
  const double i = 2.0 / (5.0 * std::numbers::pi);  // the intended 2/(5 pi) kg m^2 (CASES.md §2)
  opt.overrides = {{"XIXX", i}, {"XIYY", i}, {"bodyMomentOfInertia_Yaw", i}};
  Eval e(nesc("orbital/orbital_sphere_inertia.dml"), opt);
  EXPECT_DOUBLE_EQ(e.run("XIXX"), i);
  EXPECT_DOUBLE_EQ(e.get("XIZZ"), i);
  EXPECT_DOUBLE_EQ(e.get("XMASS"), 1.0);
}

TEST(DavemlNesc, BrickAeroRateDamping) {
  Eval e(nesc("atmospheric_simple/brick_aero.dml"));
  EXPECT_EQ(e.m.name(), "Example brick aerodynamic model");
  const double b = 0.33333, c = 0.66667;  // BSPAN, CBAR
  const double V = 120.0, p = 0.3, q = -0.2, r = 0.1;
  e.set("trueAirspeed", V).set("PB", p).set("QB", q).set("RB", r);
  e.m.evaluate(e.ws);
  // Cl = Clp*pb/2V + Clr*rb/2V with Clp = -1, Clr = 0; Cm = Cmq*qc/2V; Cn = Cnp*pb/2V + Cnr*rb/2V.
  EXPECT_NEAR(e.get("Cl"), -1.0 * p * b / (2 * V) + 0.0 * r * b / (2 * V), 1e-15);
  EXPECT_NEAR(e.get("Cm"), -1.0 * q * c / (2 * V), 1e-15);
  EXPECT_NEAR(e.get("Cn"), 0.0 * p * b / (2 * V) - 1.0 * r * b / (2 * V), 1e-15);
  EXPECT_DOUBLE_EQ(e.get("CD"), 0.01);
  EXPECT_DOUBLE_EQ(e.get("referenceWingArea"), 0.22222);

  // VRW has minValue 0.5: b/(2V) uses 0.5 for any smaller airspeed, and the
  // input slot itself holds the limited value afterwards.
  e.set("VRW", 0.1).set("PB", p);
  e.m.evaluate(e.ws);
  EXPECT_DOUBLE_EQ(e.get("VRW"), 0.5);
  EXPECT_NEAR(e.get("Cl"), -p * b / (2 * 0.5), 1e-15);
  e.set("VRW", -30.0);
  EXPECT_NEAR(e.run("Cl"), -p * b / (2 * 0.5), 1e-15);

  // Case-sensitive IDs (P14): CL is the lift constant, Cl the rolling moment.
  EXPECT_NE(e.m.find("CL"), e.m.find("Cl"));
  EXPECT_DOUBLE_EQ(e.get("CL"), 0.0);

  // Interface flags.
  const std::vector<std::string> inputs = {"VRW", "PB", "QB", "RB"};
  ASSERT_EQ(e.m.inputs().size(), inputs.size());
  for (std::size_t k = 0; k < inputs.size(); ++k) EXPECT_EQ(e.m.varID(e.m.inputs()[k]), inputs[k]);
  EXPECT_TRUE(e.m.is_output(e.m.require("Cl")));
  EXPECT_TRUE(e.m.is_output(e.m.require("SWING")));  // flagged constant
  EXPECT_FALSE(e.m.is_output(e.m.require("PBO2V")));  // computed but used by Cl
  EXPECT_FALSE(e.m.is_output(e.m.require("CLP_DAMPING")));
  EXPECT_TRUE(e.m.is_std_aiaa(e.m.require("VRW")));
}

TEST(DavemlNesc, CannonballConstants) {
  Eval e(nesc("atmospheric_simple/cannonball_aero.dml"));
  EXPECT_TRUE(e.m.inputs().empty());
  EXPECT_EQ(e.m.outputs().size(), 7u);
  EXPECT_DOUBLE_EQ(e.run("referenceWingArea"), 0.1963495);
  EXPECT_DOUBLE_EQ(e.get("totalCoefficientOfDrag"), 0.1);
  for (const char* id : {"CL", "CY", "Cl", "Cm", "Cn"}) EXPECT_DOUBLE_EQ(e.get(id), 0.0) << id;
  EXPECT_EQ(e.m.units(e.m.require("SWING")), "ft2");
  // A caller scribbling over a constant cannot change the model.
  e.set("CD", 123.0);
  EXPECT_DOUBLE_EQ(e.run("CD"), 0.1);
}

TEST(DavemlNesc, Overrides) {
  LoadOptions opt;
  opt.overrides = {{"CD", 0.0}};
  EXPECT_DOUBLE_EQ(Eval(nesc("atmospheric_simple/brick_aero.dml"), opt).run("CD"), 0.0);
  opt.overrides = {{"totalCoefficientOfDrag", 0.47}, {"CLP_DAMPING", -2.0}};  // by name, and a damping constant
  Eval e(nesc("atmospheric_simple/brick_aero.dml"), opt);
  e.set("VRW", 10.0).set("PB", 1.0);
  EXPECT_DOUBLE_EQ(e.run("CD"), 0.47);
  EXPECT_NEAR(e.get("Cl"), -2.0 * 0.33333 / 20.0, 1e-15);
  // The original file is untouched by another load.
  EXPECT_DOUBLE_EQ(Eval(nesc("atmospheric_simple/brick_aero.dml")).run("CD"), 0.01);

  opt.overrides = {{"NO_SUCH_VAR", 1.0}};
  expect_model_error(nesc("atmospheric_simple/brick_aero.dml"), {"brick_aero.dml", "NO_SUCH_VAR"}, opt);
  opt.overrides = {{"Cl", 1.0}};  // computed: overriding would be silently ignored
  expect_model_error(nesc("atmospheric_simple/brick_aero.dml"), {"brick_aero.dml", "Cl", "computed"}, opt);
}

TEST(DavemlNesc, TwoStageInertiaUnflaggedInputsAndLimits) {
  Eval e(nesc("two-stage_package/twostage_inertia.dml"));
  for (const char* id : {"stagedFlag", "stg1fuelUsed", "stg2fuelUsed"}) EXPECT_TRUE(e.m.is_input(e.m.require(id))) << id;
  EXPECT_EQ(e.m.inputs().size(), 3u);
  e.set("stagedFlag", 0).set("stg1fuelUsed", 0).set("stg2fuelUsed", 0);
  EXPECT_DOUBLE_EQ(e.run("XMASS"), 314000.0);
  e.set("stg1fuelUsed", 90000.0);
  EXPECT_DOUBLE_EQ(e.run("XMASS"), 224000.0);
  e.set("stg1fuelUsed", 500000.0);  // more than the tank: fraction limited at 0
  EXPECT_DOUBLE_EQ(e.run("stg1fuelFrac"), 0.0);
  EXPECT_DOUBLE_EQ(e.get("XMASS"), 134000.0);
  e.set("stagedFlag", 1).set("stg2fuelUsed", 0);
  EXPECT_DOUBLE_EQ(e.run("XMASS"), 99000.0);
}

TEST(DavemlNesc, F16ControlForwardReferencesAndDefaults) {
  // thetaCmd uses trimmedTheta, defined later in the file (P5).
  Eval e(nesc("F16_package/F16_S119_source/F16_control.dml"));
  const int thr = e.m.require("throttleTrim");
  EXPECT_TRUE(e.m.is_input(thr));
  EXPECT_NE(e.ws[static_cast<std::size_t>(thr)], 0.0);  // non-zero default input (P7)
  e.m.evaluate(e.ws);
  for (int s : e.m.outputs()) EXPECT_TRUE(std::isfinite(e.ws[static_cast<std::size_t>(s)])) << e.m.varID(s);
}

TEST(DavemlModel, LookupAndErrors) {
  const Model m = Model::load(nesc("F16_package/F16_S119_source/F16_aero.dml"));
  const int vt = m.find("vt");
  ASSERT_GE(vt, 0);
  EXPECT_EQ(m.find("trueAirspeed"), vt);  // by name when no varID matches
  EXPECT_EQ(m.varID(vt), "vt");
  EXPECT_EQ(m.var_name(vt), "trueAirspeed");
  EXPECT_EQ(m.units(vt), "ft_s");
  EXPECT_TRUE(m.is_input(vt));
  EXPECT_EQ(m.find("bogus"), -1);
  try {
    (void)m.require("bogusVariable");
    ADD_FAILURE();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("F16_aero.dml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("bogusVariable"), std::string::npos);
  }
  std::vector<double> small(3);
  EXPECT_THROW(m.evaluate(small), std::invalid_argument);
  EXPECT_THROW((void)m.units(-1), std::out_of_range);

  Model empty;  // default: usable, empty
  EXPECT_EQ(empty.variable_count(), 0);
  std::vector<double> ws = empty.make_workspace();
  empty.evaluate(ws);
  empty = m;  // cheap shared copy
  EXPECT_EQ(empty.find("vt"), vt);
}

// ---------------------------------------------------------------------------
// Tables (fixture: tables.dml)

TEST(DavemlTables, OneDimensionalModes) {
  Eval e(fixture("tables.dml"));
  struct Row {
    double x, lin, both, disc, floor, ceil;
  };
  // DAVEML.md §2.9 worked example (breakpoints 1 3 4 6 7.5, values 2 6 5 7 1.5).
  const Row rows[] = {
      {0, 2, 0, 2, 2, 2},          {1, 2, 2, 2, 2, 2},          {2, 4, 4, 6, 2, 6},
      {2.5, 5, 5, 6, 2, 6},        {3, 6, 6, 6, 6, 6},          {3.5, 5.5, 5.5, 5, 6, 5},
      {5, 6, 6, 7, 5, 7},          {6.75, 4.25, 4.25, 1.5, 7, 1.5}, {7.5, 1.5, 1.5, 1.5, 1.5, 1.5},
      {9, 1.5, -4.0, 1.5, 1.5, 1.5},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(r.x);
    e.set("x", r.x);
    EXPECT_NEAR(e.run("f_lin"), r.lin, 1e-12);
    EXPECT_NEAR(e.get("f_both"), r.both, 1e-12);
    EXPECT_NEAR(e.get("f_simple"), r.both, 1e-12);  // independentVarPts form, extrapolate both
    EXPECT_DOUBLE_EQ(e.get("f_disc"), r.disc);
    EXPECT_DOUBLE_EQ(e.get("f_floor"), r.floor);
    EXPECT_DOUBLE_EQ(e.get("f_ceil"), r.ceil);
  }
  // One-sided extrapolation.
  e.set("x", 0.0);
  EXPECT_NEAR(e.run("f_emin"), 0.0, 1e-12);
  EXPECT_NEAR(e.get("f_emax"), 2.0, 1e-12);
  e.set("x", 9.0);
  EXPECT_NEAR(e.run("f_emin"), 1.5, 1e-12);
  EXPECT_NEAR(e.get("f_emax"), -4.0, 1e-12);
  // min/max bound the extrapolation: x clamped to [0.5, 8] first.
  e.set("x", 0.0);
  EXPECT_NEAR(e.run("f_bounded"), 2.0 + 2.0 * (0.5 - 1.0), 1e-12);
  e.set("x", 9.0);
  EXPECT_NEAR(e.run("f_bounded"), 1.5 - 11.0 / 3.0 * 0.5, 1e-12);
  // NaN in, NaN out (not a held end value).
  e.set("x", std::nan(""));
  EXPECT_TRUE(std::isnan(e.run("f_lin")));
  EXPECT_TRUE(std::isnan(e.get("f_disc")));
}

TEST(DavemlTables, VariableLimitsAroundTables) {
  Eval e(fixture("tables.dml"));
  // Input xlim has minValue 2 / maxValue 5; its table extrapolates, so only
  // the variable limits hold it.
  e.set("xlim", 0.0);
  EXPECT_NEAR(e.run("f_xlim"), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.get("xlim"), 2.0);
  e.set("xlim", 9.0);
  EXPECT_NEAR(e.run("f_xlim"), 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.get("xlim"), 5.0);
  // Output f_outlim = lin(x) limited to [3, 6.5].
  e.set("x", 1.0);
  EXPECT_DOUBLE_EQ(e.run("f_outlim"), 3.0);
  e.set("x", 6.0);
  EXPECT_DOUBLE_EQ(e.run("f_outlim"), 6.5);
  e.set("x", 2.5);
  EXPECT_NEAR(e.run("f_outlim"), 5.0, 1e-12);
}

TEST(DavemlTables, TwoDimensionalLastBreakpointFastest) {
  Eval e(fixture("tables.dml"));
  struct Row {
    double x2, y2, g;
  };
  // Data rows are x2 = 0, 1, 2; columns y2 = 0, 10.
  const Row rows[] = {
      {0, 0, 1},     {0, 10, 2},     {1, 0, 3},       {1, 10, 5},  {2, 0, 4}, {2, 10, 8},
      {0.5, 5, 2.75}, {1.5, 2.5, 4.25}, {3, -5, 4},   {-1, 20, 2}, {1, 5, 4},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(testing::Message() << r.x2 << ", " << r.y2);
    e.set("x2", r.x2).set("y2", r.y2);
    EXPECT_NEAR(e.run("g"), r.g, 1e-12);
    EXPECT_NEAR(e.get("g_simple"), r.g, 1e-12);
  }
}

TEST(DavemlTables, ThreeDimensional) {
  Eval e(fixture("tables.dml"));
  auto h = [](double a, double b, double c) {
    return 1 + 2 * a + 3 * b + 5 * c + 7 * a * b + 11 * b * c + 13 * a * c + 17 * a * b * c;
  };
  struct Row {
    double a, b, c, expect;
  };
  const Row rows[] = {
      {0.3, 1.7, 0.6, h(0.3, 1.7, 0.6)},
      {1.0, 2.0, 1.0, h(1, 2, 1)},
      {0.25, 0.5, 0.75, h(0.25, 0.5, 0.75)},
      {0.3, 2.5, 0.6, h(0.3, 2.0, 0.6)},   // b held at its last breakpoint
      {-1.0, 1.2, 0.6, h(0.0, 1.2, 0.6)},  // a held at its first
      {0.3, 1.7, 1.5, h(0.3, 1.7, 1.5)},   // c extrapolated (h is linear in c)
      {0.3, 0.4, -0.5, h(0.3, 0.4, -0.5)},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(testing::Message() << r.a << ", " << r.b << ", " << r.c);
    e.set("a", r.a).set("b", r.b).set("c", r.c);
    EXPECT_NEAR(e.run("h"), r.expect, 1e-12);
  }
}

// ---------------------------------------------------------------------------
// MathML (fixture: mathml.dml)

TEST(DavemlMathml, ArithmeticAndFunctions) {
  Eval e(fixture("mathml.dml"));
  e.set("a", 2).set("b", 3).set("c", 4);
  e.m.evaluate(e.ws);
  const double a = 2, b = 3, c = 4;
  EXPECT_DOUBLE_EQ(e.get("plus4"), a + b + c + 1);
  EXPECT_DOUBLE_EQ(e.get("times3"), a * b * c);
  EXPECT_DOUBLE_EQ(e.get("neg"), -a);
  EXPECT_DOUBLE_EQ(e.get("sub"), a - b);
  EXPECT_DOUBLE_EQ(e.get("div"), a / b);
  EXPECT_DOUBLE_EQ(e.get("pow"), 8.0);
  EXPECT_DOUBLE_EQ(e.get("sqrt_root"), std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(e.get("cube_root"), -2.0);
  EXPECT_DOUBLE_EQ(e.get("sqrt_ext"), 4.0);
  EXPECT_DOUBLE_EQ(e.get("absv"), 3.0);
  EXPECT_DOUBLE_EQ(e.get("expv"), std::exp(a));
  EXPECT_DOUBLE_EQ(e.get("lnv"), std::log(a));
  EXPECT_DOUBLE_EQ(e.get("log10v"), 3.0);
  EXPECT_DOUBLE_EQ(e.get("log2v"), 3.0);
  EXPECT_DOUBLE_EQ(e.get("floorv"), -6.0);
  EXPECT_DOUBLE_EQ(e.get("ceilv"), -5.0);
  EXPECT_DOUBLE_EQ(e.get("remv"), -1.0);   // -7 = -3*2 + (-1), MathML truncation
  EXPECT_DOUBLE_EQ(e.get("quotv"), -3.0);
  EXPECT_DOUBLE_EQ(e.get("minv"), 2.0);
  EXPECT_DOUBLE_EQ(e.get("maxv"), 4.0);
  EXPECT_DOUBLE_EQ(e.get("sinv"), std::sin(a));
  EXPECT_DOUBLE_EQ(e.get("cosv"), std::cos(a));
  EXPECT_DOUBLE_EQ(e.get("tanv"), std::tan(a));
  EXPECT_DOUBLE_EQ(e.get("sinhv"), std::sinh(a));
  EXPECT_DOUBLE_EQ(e.get("coshv"), std::cosh(a));
  EXPECT_DOUBLE_EQ(e.get("tanhv"), std::tanh(a));
  EXPECT_DOUBLE_EQ(e.get("arcsinv"), std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(e.get("arccosv"), std::numbers::pi / 3);
  EXPECT_DOUBLE_EQ(e.get("arctanv"), std::atan(0.5));
  EXPECT_DOUBLE_EQ(e.get("atan2v"), std::atan2(b, c));  // markup order: (y, x)
  EXPECT_DOUBLE_EQ(e.get("piv"), 2 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(e.get("ev"), std::numbers::e);
  EXPECT_DOUBLE_EQ(e.get("truev"), 2.0);
  EXPECT_DOUBLE_EQ(e.get("cn_enot"), 1500.0);
  EXPECT_DOUBLE_EQ(e.get("cn_rational"), 0.25);
  EXPECT_DOUBLE_EQ(e.get("cn_hex"), 255.0);
  EXPECT_DOUBLE_EQ(e.get("cn_plus"), 5.5);
  EXPECT_DOUBLE_EQ(e.get("cn_dot"), -0.099);
  EXPECT_DOUBLE_EQ(e.get("cn_const"), std::numbers::pi);
  EXPECT_DOUBLE_EQ(e.get("ci_padded"), a);
  EXPECT_DOUBLE_EQ(e.get("nons"), a + 1);      // <math> without namespace
  EXPECT_DOUBLE_EQ(e.get("prefixed"), 3 * a);  // m: prefixed MathML
  EXPECT_DOUBLE_EQ(e.get("later"), a + 2.5);
  EXPECT_DOUBLE_EQ(e.get("uses_later"), 2 * (a + 2.5));  // forward reference
}

TEST(DavemlMathml, PiecewiseAndRelations) {
  Eval e(fixture("mathml.dml"));
  for (double a : {-1.0, 0.0, 2.0}) {
    e.set("a", a);
    EXPECT_DOUBLE_EQ(e.run("sign_a"), a < 0 ? -1.0 : a > 0 ? 1.0 : 0.0) << a;
  }
  e.set("a", 2).set("b", 3);
  EXPECT_DOUBLE_EQ(e.run("bare_pw"), 2.0);
  e.set("a", 5);
  EXPECT_DOUBLE_EQ(e.run("bare_pw"), 3.0);
  // No piece true and no otherwise: NaN rather than a made-up value.
  e.set("a", 2);
  EXPECT_TRUE(std::isnan(e.run("no_other")));
  e.set("a", 200);
  EXPECT_DOUBLE_EQ(e.run("no_other"), 42.0);
  // Nested piecewise wrapping into +-180.
  const std::pair<double, double> wraps[] = {{190, -170}, {-190, 170}, {100, 100}, {-180, -180}, {540, 180}};
  for (const auto& [in, out] : wraps) {
    e.set("c", in);
    EXPECT_DOUBLE_EQ(e.run("wrap180"), out) << in;
  }

  struct Rel {
    double a, b, eq, neq, lt, leq, gt, geq;
  };
  for (const Rel& r : {Rel{2, 3, 0, 1, 1, 1, 0, 0}, Rel{3, 3, 1, 0, 0, 1, 0, 1}, Rel{4, 3, 0, 1, 0, 0, 1, 1}}) {
    SCOPED_TRACE(testing::Message() << r.a << " vs " << r.b);
    e.set("a", r.a).set("b", r.b);
    e.m.evaluate(e.ws);
    EXPECT_EQ(e.get("rel_eq"), r.eq);
    EXPECT_EQ(e.get("rel_neq"), r.neq);
    EXPECT_EQ(e.get("rel_lt"), r.lt);
    EXPECT_EQ(e.get("rel_leq"), r.leq);
    EXPECT_EQ(e.get("rel_gt"), r.gt);
    EXPECT_EQ(e.get("rel_geq"), r.geq);
  }
  e.set("a", 2).set("b", 3).set("c", 4);
  EXPECT_EQ(e.run("chain_lt"), 1.0);
  e.set("c", 2.5);
  EXPECT_EQ(e.run("chain_lt"), 0.0);  // 2 < 3 but not 3 < 2.5

  struct Logic {
    double a, b, land, lor, lxor, lnot;
  };
  for (const Logic& l : {Logic{2, 3, 1, 1, 0, 0}, Logic{2, -1, 0, 1, 1, 0}, Logic{-2, -1, 0, 0, 0, 1}}) {
    SCOPED_TRACE(testing::Message() << l.a << ", " << l.b);
    e.set("a", l.a).set("b", l.b);
    e.m.evaluate(e.ws);
    EXPECT_EQ(e.get("log_and"), l.land);
    EXPECT_EQ(e.get("log_or"), l.lor);
    EXPECT_EQ(e.get("log_xor"), l.lxor);
    EXPECT_EQ(e.get("log_not"), l.lnot);
  }
  e.set("a", 2).set("b", 3).set("c", 4);
  EXPECT_EQ(e.run("log_and3"), 1.0);
  e.set("c", 0);
  EXPECT_EQ(e.run("log_and3"), 0.0);
}

TEST(DavemlMathml, LimitsDefaultsOutputsAndCheckData) {
  Eval e(fixture("mathml.dml"));
  EXPECT_EQ(e.m.name(), "mathml fixture");
  EXPECT_DOUBLE_EQ(e.get("a"), 1.5);  // input default from initialValue
  EXPECT_DOUBLE_EQ(e.get("b"), 0.0);
  for (const auto& [a, lim] : {std::pair{2.0, 5.0}, {-1.0, -5.0}, {0.3, 3.0}}) {
    e.set("a", a);
    EXPECT_NEAR(e.run("limited"), lim, 1e-12) << a;
    EXPECT_NEAR(e.get("uses_limited"), lim, 1e-12) << "consumers see the limited value";
  }
  e.set("lim_in", 3.0);
  EXPECT_DOUBLE_EQ(e.run("uses_lim_in"), 1.0);
  EXPECT_EQ(e.m.units(e.m.require("lim_in")), "deg");

  EXPECT_TRUE(e.m.is_output(e.m.require("limited")));       // isOutput although used
  EXPECT_TRUE(e.m.is_output(e.m.require("uses_limited")));  // computed, unused
  EXPECT_FALSE(e.m.is_output(e.m.require("later")));        // computed, used by uses_later
  EXPECT_FALSE(e.m.is_output(e.m.require("k")));            // unflagged constant
  EXPECT_FALSE(e.m.is_input(e.m.require("k")));

  LoadOptions opt;
  opt.overrides = {{"a", 7.0}, {"k", 1.0}};  // input default and constant
  Eval o(fixture("mathml.dml"), opt);
  EXPECT_DOUBLE_EQ(o.get("a"), 7.0);
  EXPECT_DOUBLE_EQ(o.run("later"), 8.0);

  const auto results = e.m.run_check_data();
  ASSERT_EQ(results.size(), 6u);
  std::size_t failures = 0;
  for (const auto& r : results) {
    if (r.shot == "shot one") {
      EXPECT_TRUE(r.pass) << r.signal;
    }
    if (!r.pass) {
      ++failures;
      EXPECT_EQ(r.shot, "defaults and a wrong expectation");
      EXPECT_EQ(r.signal, "uses_later");
      EXPECT_DOUBLE_EQ(r.actual, 8.0);
      EXPECT_DOUBLE_EQ(r.expected, 7.5);
    }
  }
  EXPECT_EQ(failures, 1u);
  EXPECT_TRUE(results[2].internal_value);  // internalValues, by varID
  EXPECT_EQ(results[2].signal, "later");
}

// ---------------------------------------------------------------------------
// Malformed input

TEST(DavemlErrors, MissingFileAndNotXml) {
  expect_model_error(fixture("no_such_file.dml"), {"no_such_file.dml", "cannot open"});
  expect_model_error(fixture("bad_not_xml.dml"), {"bad_not_xml.dml:6:", "not a well-formed XML"});
  expect_model_error(fixture("bad_root.dml"), {"bad_root.dml:3:", "<model>", "DAVEfunc"});
}

TEST(DavemlErrors, References) {
  expect_model_error(fixture("bad_unknown_ci.dml"), {"bad_unknown_ci.dml:7:", "<ci>", "variable 'y'", "nosuchVar"});
  expect_model_error(fixture("bad_cycle.dml"), {"bad_cycle.dml", "dependency cycle", "p -> q -> r -> p"});
  expect_model_error(fixture("bad_function_input.dml"), {"bad_function_input.dml:8:", "independentVarRef", "ghost"});
  expect_model_error(fixture("bad_duplicate.dml"), {"bad_duplicate.dml:6:", "duplicate varID 'x'"});
  expect_model_error(fixture("bad_input_calc.dml"), {"bad_input_calc.dml", "varID=\"x\"", "input", "calculation"});
}

TEST(DavemlErrors, ValuesAndTables) {
  expect_model_error(fixture("bad_initial_value.dml"),
                     {"bad_initial_value.dml:5:", "massKg", "initialValue '12,5'", "not a number"});
  expect_model_error(fixture("bad_table_size.dml"),
                     {"bad_table_size.dml:17:", "<dataTable>", "w_table", "5 values", "U_PTS(3) x V_PTS(2)", "require 6"});
  expect_model_error(fixture("bad_breakpoints.dml"), {"bad_breakpoints.dml", "DOWN_PTS", "strictly increasing"});
  expect_model_error(fixture("bad_spline.dml"), {"bad_spline.dml", "independentVarPts", "cubicSpline"});
  expect_model_error(fixture("bad_ungridded.dml"), {"bad_ungridded.dml", "ungriddedTableRef", "not supported"});
}

TEST(DavemlErrors, MathAndCheckData) {
  expect_model_error(fixture("bad_operator.dml"), {"bad_operator.dml:7:", "factorial", "variable 'y'"});
  expect_model_error(fixture("bad_arity.dml"), {"bad_arity.dml", "<divide>", "takes 2", "found 3", "'ratio'"});
  expect_model_error(fixture("bad_check_units.dml"), {"bad_check_units.dml", "units mismatch", "speed", "m_s"});
  expect_model_error(fixture("bad_check_signal.dml"), {"bad_check_signal.dml", "missing output", "notThere"});
}

// ---------------------------------------------------------------------------
// Units

TEST(DavemlUnits, EveryNescUnitsString) {
  const double ft = 0.3048, lbf = 4.4482216152605, deg = std::numbers::pi / 180, slug = lbf / ft;
  const double kt = 1852.0 / 3600.0;
  const std::pair<const char*, double> cases[] = {
      {"N", 1},          {"_deg", 1 / deg},      {"_rad", 1},         {"deg", deg},
      {"deg_deg", 1},    {"deg_ft", deg / ft},   {"deg_rad", deg},    {"frac", 1},
      {"ft", ft},        {"ft2", ft * ft},       {"ft_d", ft / deg},  {"ft_s", ft},
      {"ftlbf", ft * lbf}, {"h_nmi", 3600 / 1852.0}, {"kg", 1},       {"kg_s", 1},
      {"kgm", 1},        {"kgm2", 1},            {"lb", lbf},         {"lbf", lbf},
      {"m", 1},          {"m2", 1},              {"nd", 1},           {"nim_h", kt},
      {"nmi_h", kt},     {"pct", 0.01},          {"rad_s", 1},        {"s_r", 1},
      {"s_rad", 1},      {"sec", 1},             {"slug", slug},      {"slugft2", slug * ft * ft},
      // Other common S-119 strings.
      {"ft_s2", ft},     {"dgR", 5.0 / 9.0},     {"kt", kt},          {"percent", 0.01},
      {"%", 0.01},       {"lbm", 0.45359237},    {"Nm", 1},           {"s", 1},
      {"deg_s", deg},    {"rad", 1},             {"", 1},             {"m_s2", 1},
      {"f_s", ft},       {"K", 1},               {"min", 60},         {"psf", lbf / (ft * ft)},
  };
  for (const auto& [u, scale] : cases) {
    const auto c = unit_to_si(u);
    EXPECT_NEAR(c.scale, scale, 1e-12 * scale) << "'" << u << "'";
    EXPECT_EQ(c.offset, 0.0) << u;
  }
  EXPECT_NEAR(unit_to_si("slugft2").scale, 1.3558179483314, 1e-12);
  EXPECT_NEAR(unit_to_si("slug").scale, 14.593902937206, 1e-11);
  const auto c = unit_to_si("dgC");
  EXPECT_DOUBLE_EQ(c.scale * 15.0 + c.offset, 288.15);
  const auto f = unit_to_si("dgF");
  EXPECT_NEAR(f.scale * 59.0 + f.offset, 288.15, 1e-12);

  for (const char* bad : {"furlong", "ft_", "ft__s", "dgC_s", "ft-"}) {
    try {
      (void)unit_to_si(bad);
      ADD_FAILURE() << bad;
    } catch (const UnitError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }

  // Every units string used by a loadable NESC model converts.
  for (const NescFile& nf : kNescFiles) {
    const Model m = Model::load(nesc(nf.path));
    for (int s = 0; s < m.variable_count(); ++s) EXPECT_NO_THROW((void)unit_to_si(m.units(s))) << nf.path << " " << m.units(s);
  }
  const Model orbital = Model::load(nesc("orbital/orbital_station_inertia.dml"));
  EXPECT_EQ(orbital.units(orbital.require("XIXX")), "kgm");  // kg*m^2 despite the spelling
  EXPECT_EQ(unit_to_si("kgm").scale, 1.0);
}

// ---------------------------------------------------------------------------
// Concurrency and speed

// F16_aero inputs (slots resolved once), set to a flight condition scaled by k.
struct F16Inputs {
  explicit F16Inputs(const Model& m) {
    for (std::size_t i = 0; i < ids.size(); ++i) slots[i] = static_cast<std::size_t>(m.require(ids[i]));
  }
  void set(std::vector<double>& ws, double k) const {
    for (std::size_t i = 0; i < ids.size(); ++i) ws[slots[i]] = base[i] * k;
  }
  static constexpr std::array<const char*, 9> ids = {"vt", "alpha", "beta", "p", "q", "r", "el", "ail", "rdr"};
  static constexpr std::array<double, 9> base = {500, 10, -5, 0.2, -0.1, 0.05, -5, 10, -8};
  std::array<std::size_t, 9> slots{};
};

TEST(DavemlModel, ConcurrentEvaluationMatchesSerial) {
  const Model m = Model::load(nesc("F16_package/F16_S119_source/F16_aero.dml"));
  const F16Inputs in(m);
  const int n_cases = 64;
  std::vector<std::vector<double>> serial(n_cases);
  for (int i = 0; i < n_cases; ++i) {
    serial[static_cast<std::size_t>(i)] = m.make_workspace();
    in.set(serial[static_cast<std::size_t>(i)], 0.1 + 0.03 * i);
    m.evaluate(serial[static_cast<std::size_t>(i)]);
  }
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      std::vector<double> ws = m.make_workspace();
      for (int rep = 0; rep < 200; ++rep)
        for (int i = t; i < n_cases; i += 4) {
          in.set(ws, 0.1 + 0.03 * i);
          m.evaluate(ws);
          for (int s : m.outputs())
            if (ws[static_cast<std::size_t>(s)] != serial[static_cast<std::size_t>(i)][static_cast<std::size_t>(s)])
              ++mismatches[static_cast<std::size_t>(t)];
        }
    });
  for (auto& th : threads) th.join();
  for (int mm : mismatches) EXPECT_EQ(mm, 0);
}

}  // namespace
