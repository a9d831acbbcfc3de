// Initial conditions (sixdof ic): the printed block reads back to the same
// run bit for bit, and the t = 0 state agrees with three independent
// sources: the SIMs' own t = 0 rows, the NESC workbook's initial-condition
// sheet (its own formulas, its own constants) and JEOD's t = 0 attitude and
// rate for orbital 9A and 10A.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../support/shell.hpp"
#include "../orbital/orbital_test_support.hpp"
#include "core/math/units.hpp"
#include "core/scenario/initial_report.hpp"
#include "core/scenario/run.hpp"
#include "outputs/hdf5_store.hpp"
#include "outputs/initial_conditions_writer.hpp"
#include "reference/catalog.hpp"
#include "reference/initial_state_reader.hpp"
#include "reference/nesc_csv.hpp"
#include "sweeps/variant_spec.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;
using namespace sixdof::units;
namespace fs = std::filesystem;

namespace {

using sixdof::test::catalog;

std::vector<std::string> ids(bool atmospheric_only) {
  std::vector<std::string> out;
  for (const Scenario* s : catalog().runnable())
    if (!atmospheric_only || s->category == "atmospheric") out.push_back(s->id);
  return out;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sixdof_ic_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// ---------------------------------------------------------------------------
// Round trip: print the block, read it back as the scenario's initial
// state, run: every recorded value has the same bits as the normal run.

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, PrintedBlockReproducesTheRunBitForBit) {
  const Scenario& nominal = catalog().find(GetParam());
  const RunSettings settings;
  const InitialStateReport report = initial_state_report(nominal, settings, SIXDOF_TEST_DATA_DIR);
  const fs::path file = scratch("rt") / (nominal.id + ".ic.toml");
  write_initial_conditions_toml(file, report);

  Scenario given = nominal;
  given.given_initial = reference::read_initial_state_file(file, nominal);
  for (int i = 0; i < 13; ++i) ASSERT_TRUE(same_bits(given.given_initial->x[i], report.x[i])) << "state component " << i;

  const RunResult a = run_scenario(nominal, settings, SIXDOF_TEST_DATA_DIR);
  const RunResult b = run_scenario(given, settings, SIXDOF_TEST_DATA_DIR);
  ASSERT_EQ(a.ok, b.ok) << a.status << " / " << b.status;
  ASSERT_EQ(a.history.rows(), b.history.rows());
  ASSERT_EQ(a.history.names, b.history.names);
  ASSERT_GT(a.history.rows(), 1u);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.history.columns.size(); ++k)
    for (std::size_t i = 0; i < a.history.rows(); ++i)
      if (!same_bits(a.history.columns[k][i], b.history.columns[k][i]) && !(std::isnan(a.history.columns[k][i]) && std::isnan(b.history.columns[k][i])))
        ++differing;
  EXPECT_EQ(differing, 0u) << "values that differ between the normal run and the run from the printed block";

  // The report of the given state is the same report, line for line, except
  // the F-16's "solved" line (given, not solved by Newton iterations).
  auto without_solved = [](std::string t) {
    if (const auto a = t.find("\nsolved = "); a != std::string::npos) t.erase(a, t.find('\n', a + 1) - a);
    return t;
  };
  const InitialStateReport again = initial_state_report(given, settings, SIXDOF_TEST_DATA_DIR);
  EXPECT_EQ(without_solved(initial_conditions_text(again, InitialConditionsFormat::Toml)),
            without_solved(initial_conditions_text(report, InitialConditionsFormat::Toml)));
  fs::remove_all(file.parent_path());
}

INSTANTIATE_TEST_SUITE_P(Cases, RoundTrip, ::testing::ValuesIn(ids(false)),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// ---------------------------------------------------------------------------
// Against the SIMs' t = 0 rows. A SIM value v, printed with D significant
// digits (D: the most any cell of that SIM's t = 0 row has; SIM 5 and 6 print
// the shortest round-trip form, SIM 4 twelve digits, SIM 2 ten), is known to
// p = half a unit in its D-th digit. Ours agrees with it when
//   |ours - v| <= p + 1e-10 * scale (+ the trim term below),
// 1e-10 * scale covering how the SIMs typed their inputs: SIM 5's latitude
// 36.019166667 deg for 36 deg 01' 09" is 9e-12 relative and moves its
// position by 3.4e-12 of |r| (30x margin).
// The consensus of cases 1-10 is the largest group of SIMs that agree with
// each other that way (a lone SIM when none do); ours must agree with every
// member. The F-16's t = 0 state is a trim, and the SIMs' trims differ in
// definition (SIM 2 zero inertial rate, SIM 4 Earth-curvature pitch, SIM 5
// attitude held in NED) well beyond their printed digits; sixdof's default is
// SIM 5's definition, so SIM 5 is the consensus there, with the trimmed pitch
// within issue 4's 0.001 deg and the body rates within the Earth rate turned
// through that angle (|omega_E| * 0.001 deg, 7e-8 deg/s). SIM 5 also sets
// its trimmed speed through its own air data: its speed of sound is ~1e-6
// (relative) below US 1976's (the gas-constant difference of cases 11 and
// 13.2, docs/results.md), which shows at t = 0 as a speed (and the turn rate
// of the circling cases 15/16, proportional to it) lower by up to 8.6e-7 of
// itself (case 15); velocities and rates of the F-16 get 1e-6 of their scale.

struct RawSim {
  std::string name;
  std::map<std::string, std::string> t0;  // signal -> text of the t = 0 cell
  int digits = 0;                          // most significant digits printed in the row
};

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t\r"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

int significant_digits(const std::string& text) {
  std::string m = text.substr(0, text.find_first_of("eE"));
  m.erase(std::remove_if(m.begin(), m.end(), [](char c) { return c == '-' || c == '+' || c == '.'; }), m.end());
  m.erase(0, m.find_first_not_of('0'));
  return static_cast<int>(m.size());
}

std::vector<RawSim> raw_t0_rows(const fs::path& dir) {
  std::vector<RawSim> sims;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    std::ifstream in(e.path());
    std::string header, row, cell;
    std::getline(in, header);
    std::getline(in, row);
    std::vector<std::string> names, cells;
    for (std::stringstream h(header); std::getline(h, cell, ',');) names.push_back(trim(cell));
    for (std::stringstream r(row); std::getline(r, cell, ',');) cells.push_back(trim(cell));
    RawSim s{e.path().stem().string(), {}, 0};
    for (std::size_t k = 0; k < names.size() && k < cells.size(); ++k) {
      if (!s.t0.count(names[k])) s.t0[names[k]] = cells[k];
      s.digits = std::max(s.digits, significant_digits(cells[k]));
    }
    sims.push_back(std::move(s));
  }
  std::sort(sims.begin(), sims.end(), [](const RawSim& a, const RawSim& b) { return a.name < b.name; });
  return sims;
}

double printed_precision(double v, int digits) {
  if (v == 0.0) return 0.0;
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(v))) - digits + 1);
}

struct Expected {
  std::string signal;
  double ours;
  double scale;          // for the 1e-10 relative part
  double trim = 0.0;     // the trim term (F-16 only)
};

std::vector<Expected> expected_t0(const InitialStateReport& r) {
  std::vector<Expected> e;
  const double rs = r.r_EB_I.norm() * kMToFt, vs = std::max(r.v_EB_I.norm() * kMToFt, 1.0);
  const char* xyz[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    e.push_back({std::string("eiPosition_ft_") + xyz[i], r.r_EB_I[i] * kMToFt, rs});
    e.push_back({std::string("gePosition_ft_") + xyz[i], r.r_EB_E[i] * kMToFt, rs});
    e.push_back({std::string("eiVelocity_ft_s_") + xyz[i], r.v_EB_I[i] * kMToFt, vs});
    e.push_back({std::string("feVelocity_ft_s_") + xyz[i], r.v_EB_N[i] * kMToFt, vs});
  }
  e.push_back({"altitudeMsl_ft", r.position.h_m * kMToFt, rs});
  e.push_back({"latitude_deg", r.position.lat_rad * kRadToDeg, 360.0});
  e.push_back({"longitude_deg", r.position.lon_rad * kRadToDeg, 360.0});
  const double pitch_trim = r.trim ? 0.001 : 0.0;
  const double ws = std::max(r.w_IB_B.norm() * kRadToDeg, 1e-2);
  const double air_data = r.trim ? 1e-6 : 0.0;
  const double rate_trim = r.trim ? r.earth.omega_rad_s * kRadToDeg * 0.001 * kDegToRad + air_data * ws : 0.0;
  for (Expected& x : e)
    if (x.signal.find("Velocity") != std::string::npos) x.trim = air_data * vs;
  e.push_back({"eulerAngle_deg_Roll", r.euler_BN.roll_rad * kRadToDeg, 360.0});
  e.push_back({"eulerAngle_deg_Pitch", r.euler_BN.pitch_rad * kRadToDeg, 360.0, pitch_trim});
  e.push_back({"eulerAngle_deg_Yaw", r.euler_BN.yaw_rad * kRadToDeg, 360.0});
  e.push_back({"bodyAngularRateWrtEi_deg_s_Roll", r.w_IB_B.x() * kRadToDeg, ws, rate_trim});
  e.push_back({"bodyAngularRateWrtEi_deg_s_Pitch", r.w_IB_B.y() * kRadToDeg, ws, rate_trim});
  e.push_back({"bodyAngularRateWrtEi_deg_s_Yaw", r.w_IB_B.z() * kRadToDeg, ws, rate_trim});
  return e;
}

bool is_angle(const std::string& signal) { return signal.rfind("eulerAngle", 0) == 0 || signal == "longitude_deg"; }
double difference(const std::string& signal, double a, double b) {
  return is_angle(signal) ? std::remainder(a - b, 360.0) : a - b;  // angles wrap at +-180 deg
}

class NescTimeZero : public ::testing::TestWithParam<std::string> {};

TEST_P(NescTimeZero, AgreesWithTheConsensusSimsToTheirPrintedPrecision) {
  const Scenario& s = catalog().find(GetParam());
  const fs::path dir = fs::path(SIXDOF_TEST_DATA_DIR) / "atmospheric" / s.nesc_folder.value_or("");
  if (!s.nesc_folder || !fs::is_directory(dir)) {
    SUCCEED() << s.id << " has no reference data here (withheld); the workbook test checks its t = 0 state";
    return;
  }
  const InitialStateReport r = initial_state_report(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  std::vector<RawSim> sims = raw_t0_rows(dir);
  if (std::holds_alternative<Aircraft>(s.kind)) {  // see above: SIM 5 shares sixdof's default trim definition
    std::erase_if(sims, [](const RawSim& x) { return x.name.find("sim_05") == std::string::npos; });
    ASSERT_EQ(r.trim->definition, TrimDefinition::HoldLocalLevel);
  }
  ASSERT_FALSE(sims.empty());
  int compared = 0;
  for (const Expected& x : expected_t0(r)) {
    struct Value { const RawSim* sim; double v, tol; };
    std::vector<Value> vals;
    for (const RawSim& sim : sims) {
      const auto it = sim.t0.find(x.signal);
      if (it == sim.t0.end() || it->second.empty()) continue;
      const double v = std::stod(it->second);
      vals.push_back({&sim, v, printed_precision(v, sim.digits) + 1e-10 * x.scale + x.trim});
    }
    if (vals.empty()) continue;
    ++compared;
    // The largest group of mutually agreeing SIMs (few SIMs: try every subset).
    const std::size_t n = vals.size();
    unsigned best = 0;
    int best_size = 0;
    for (unsigned mask = 1; mask < (1u << n); ++mask) {
      bool agree = true;
      for (std::size_t i = 0; i < n && agree; ++i)
        for (std::size_t j = i + 1; j < n && agree; ++j)
          if ((mask >> i & 1u) && (mask >> j & 1u))
            agree = std::abs(difference(x.signal, vals[i].v, vals[j].v)) <= vals[i].tol + vals[j].tol;
      const int size = __builtin_popcount(mask);
      if (agree && size > best_size) best = mask, best_size = size;
    }
    std::string detail;
    int agreeing = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = difference(x.signal, x.ours, vals[i].v);
      const bool ok = std::abs(d) <= vals[i].tol;
      detail += "\n  " + vals[i].sim->name + " " + vals[i].sim->t0.at(x.signal) + (best >> i & 1u ? " [consensus]" : "") +
                " diff " + std::to_string(d) + " tol " + std::to_string(vals[i].tol);
      if (best_size > 1 ? (best >> i & 1u) && ok : ok) ++agreeing;
    }
    EXPECT_EQ(agreeing, best_size > 1 ? best_size : std::max(agreeing, 1))
        << s.id << " " << x.signal << " = " << x.ours << detail;
  }
  EXPECT_GE(compared, 10) << "too few t = 0 signals found in the reference files";
}

INSTANTIATE_TEST_SUITE_P(Cases, NescTimeZero, ::testing::ValuesIn(ids(true)),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// ---------------------------------------------------------------------------
// Against the workbook's Atmos sheet (Initial_Conditions__Atmos_sheet.csv):
// its own closed-form geodetic-to-inertial formulas, evaluated in Excel with
// the workbook's constants (3.28084 ft/m, omega 0.004178073 deg/s), which the
// "spreadsheet" constants set reproduces. Same formulas in double precision:
// agreement to 1e-12 of each vector's magnitude (a ~20-operation chain has a
// rounding bound of ~20 eps = 4e-15 relative; 1e-12 leaves room for Excel's
// trigonometric functions, which are not correctly rounded).

struct Sheet {
  std::vector<std::vector<std::string>> rows;
  // Column of a scenario number ("9", "13.1", ...) in row 1.
  std::size_t column(const std::string& scenario) const {
    for (std::size_t c = 0; c < rows[0].size(); ++c)
      if (trim(rows[0][c]) == scenario) return c;
    return 0;
  }
  // The value at 1-based row `r` (the numbering CASES.md uses) in column c.
  double at(int r, std::size_t c) const { return std::stod(rows[static_cast<std::size_t>(r - 1)][c]); }
};

const Sheet& sheet() {
  static const Sheet s = [] {
    Sheet out;
    std::ifstream in(std::string(SIXDOF_TEST_DATA_DIR) + "/initial_conditions/Initial_Conditions__Atmos_sheet.csv");
    std::string line;
    while (std::getline(in, line)) {
      // Cells may be quoted with commas inside (text rows); numbers never are.
      std::vector<std::string> cells;
      std::string cell;
      bool quoted = false;
      for (char ch : line) {
        if (ch == '"') quoted = !quoted;
        else if (ch == ',' && !quoted) { cells.push_back(cell); cell.clear(); }
        else cell += ch;
      }
      cells.push_back(cell);
      out.rows.push_back(cells);
    }
    return out;
  }();
  return s;
}

// atmos-13p1 -> "13.1", atmos-09 -> "9".
std::string sheet_scenario(const std::string& id) {
  std::string n = id.substr(id.find('-') + 1);
  if (const auto p = n.find('p'); p != std::string::npos) n[p] = '.';
  return std::to_string(std::stoi(n.substr(0, n.find('.')))) + (n.find('.') != std::string::npos ? n.substr(n.find('.')) : "");
}

class Workbook : public ::testing::TestWithParam<std::string> {};

TEST_P(Workbook, InertialStateMatchesTheInitialConditionSheet) {
  const Scenario& nominal = catalog().find(GetParam());
  const std::size_t col = sheet().column(sheet_scenario(nominal.id));
  ASSERT_GT(col, 0u) << nominal.id << ": no column in the workbook sheet";
  Scenario s = nominal;
  sweeps::apply_constants_set(s, sweeps::ConstantsSet::Spreadsheet);
  const InitialStateReport r = initial_state_report(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  // 3.28084 ft/m world: lengths in the sheet's feet are ours in metres / 0.3048.
  const Vector3 r_ft = r.r_EB_I * kMToFt, v_ft_s = r.v_EB_I * kMToFt;
  const Vector3 sheet_r(sheet().at(122, col), sheet().at(123, col), sheet().at(124, col));
  const Vector3 sheet_v(sheet().at(128, col), sheet().at(129, col), sheet().at(130, col));
  // CASES.md / README quirk: the workbook gives altitude 0 ft for cases 2 and
  // 3, where the case definitions and every SIM start at 30000 ft.
  // Cases 4 and 5 (round Earth, 4 non-rotating): the sheet's rows 122-130
  // still use the WGS-84 radius and the Earth rate (its row 5 has the round
  // radius); the case definitions and the SIMs use the round Earth.
  const bool sheet_altitude_differs = nominal.id == "atmos-02" || nominal.id == "atmos-03" ||
                                      nominal.id == "atmos-04" || nominal.id == "atmos-05";
  if (!sheet_altitude_differs) {
    EXPECT_LE((r_ft - sheet_r).norm(), 1e-12 * sheet_r.norm()) << "ECI position [ft]: ours " << r_ft.transpose()
                                                               << " sheet " << sheet_r.transpose();
    EXPECT_LE((v_ft_s - sheet_v).norm(), 1e-12 * std::max(sheet_v.norm(), 1.0))
        << "ECI velocity [ft/s]: ours " << v_ft_s.transpose() << " sheet " << sheet_v.transpose();
  }
  // The F-16 columns hold the pre-trim attitude (pitch 0); sixdof starts from
  // the trimmed one, so attitude and rates are compared for cases 1-10 only.
  if (!std::holds_alternative<CoefficientAeroBody>(nominal.kind)) return;
  Matrix3 sheet_T_BI;
  for (int i = 0; i < 9; ++i) sheet_T_BI(i / 3, i % 3) = sheet().at(104 + i, col);
  const Matrix3 T_BI = r.R_IB.transpose();
  EXPECT_LE((T_BI - sheet_T_BI).cwiseAbs().maxCoeff(), 1e-12) << "TBI: ours\n" << T_BI << "\nsheet\n" << sheet_T_BI;
  const Vector3 w_deg_s = r.w_IB_B * kRadToDeg;
  const Vector3 sheet_w(sheet().at(23, col), sheet().at(24, col), sheet().at(25, col));
  EXPECT_LE((w_deg_s - sheet_w).norm(), 1e-12 * std::max(sheet_w.norm(), 1.0))
      << "inertial body rates [deg/s]: ours " << w_deg_s.transpose() << " sheet " << sheet_w.transpose();
}

std::vector<std::string> workbook_ids() {
  std::vector<std::string> out;
  for (const std::string& id : ids(true))
    if (id != "atmos-17") out.push_back(id);  // the rocket: see below
  return out;
}

INSTANTIATE_TEST_SUITE_P(Cases, Workbook, ::testing::ValuesIn(workbook_ids()),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// ---------------------------------------------------------------------------
// Orbital: JEOD's logged t = 0 attitude (T_parent_this, inertial -> body) and
// body rate w.r.t. inertial for 9A and 10A. JEOD logs 16 significant digits;
// both are the same formula chain (LVLH from r, v; Euler sequence; LVLH rate)
// in double precision, so 1e-12 is ~1e4 times the rounding of that chain.

TEST(OrbitalTimeZero, AttitudeAndRateOfNineAAndTenAAgreeWithJeod) {
  const auto rows = orbital_test::jeod_rows(0.0);
  for (const char* id : {"orbit-09A", "orbit-10A"}) {
    std::string run_id = std::string(id).substr(6);  // "09A" -> JEOD's "9A"
    if (run_id[0] == '0') run_id.erase(0, 1);
    const auto it = rows.find(run_id);
    ASSERT_NE(it, rows.end()) << run_id;
    const InitialStateReport r = initial_state_report(catalog().find(id), RunSettings{}, SIXDOF_TEST_DATA_DIR);
    EXPECT_LE((r.R_IB.transpose() - it->second.T_BI).cwiseAbs().maxCoeff(), 1e-12) << id;
    EXPECT_LE((r.w_IB_B - it->second.w).cwiseAbs().maxCoeff(), 1e-12) << id;
    EXPECT_LE((r.r_EB_I - it->second.r).norm(), 1e-12 * it->second.r.norm()) << id;
  }
}

// ---------------------------------------------------------------------------
// Frame identities the printed block must satisfy (a second formulation).

TEST(InitialConditions, FramesAreMutuallyConsistent) {
  for (const char* id : {"atmos-08", "atmos-11", "atmos-15", "atmos-17", "orbit-03B"}) {
    const InitialStateReport r = initial_state_report(catalog().find(id), RunSettings{}, SIXDOF_TEST_DATA_DIR);
    // ECEF position from the geodetic coordinates, on the same ellipsoid.
    EXPECT_LE((ecef_from_geodetic(r.earth, r.position) - r.r_EB_E).norm(), 1e-6) << id;
    // Inertial velocity = Earth-relative + omega x r (ECI axes).
    const Vector3 omega_I = r.R_EI.transpose() * Vector3(0, 0, r.earth.omega_rad_s);
    const Vector3 v_rel_I = r.R_EI.transpose() * r.v_EB_E;
    EXPECT_LE((v_rel_I + omega_I.cross(r.r_EB_I) - r.v_EB_I).norm(), 1e-9) << id;
    // Earth-relative body rate = inertial rate - Earth rate (body axes).
    EXPECT_LE((r.w_IB_B - r.R_IB.transpose() * omega_I - r.w_EB_B).norm(), 1e-15) << id;
    // DCM and quaternion are the same rotation; |NED velocity| = |ECEF relative velocity|.
    EXPECT_LE((r.q_IB.toRotationMatrix() - r.R_IB).cwiseAbs().maxCoeff(), 1e-15) << id;
    EXPECT_NEAR(r.v_EB_N.norm(), r.v_EB_E.norm(), 1e-9) << id;
    // Euler angles w.r.t. NED rebuild the body attitude.
    const Matrix3 R_NE = dcm_ned_from_ecef(r.position.lat_rad, r.position.lon_rad);
    const Matrix3 R_BN = r.R_IB.transpose() * r.R_EI.transpose() * R_NE.transpose();
    EXPECT_LE((dcm_from_euler321(r.euler_BN) - R_BN).cwiseAbs().maxCoeff(), 1e-12) << id;
  }
}

TEST(InitialConditions, ReaderRejectsAnotherCasesFileAndANonUnitQuaternion) {
  const Scenario& s9 = catalog().find("atmos-09");
  const Scenario& s11 = catalog().find("atmos-11");
  const InitialStateReport r11 = initial_state_report(s11, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  const fs::path dir = scratch("bad");
  write_initial_conditions_toml(dir / "atmos-11.ic.toml", r11);
  try {
    reference::read_initial_state_file(dir / "atmos-11.ic.toml", s9);
    FAIL() << "a file of atmos-11 applied to atmos-09 must be rejected";
  } catch (const reference::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("atmos-11.ic.toml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not of atmos-09"), std::string::npos) << e.what();
  }
  // Damage the quaternion's scalar part.
  std::ifstream in(dir / "atmos-11.ic.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const auto q = t.find("quaternion_body_to_eci = [");
  ASSERT_NE(q, std::string::npos);
  t.insert(q + std::string("quaternion_body_to_eci = [").size(), "0.1");  // "-0.44..." -> "0.1-0.44..." is not a number
  {
    std::ofstream o(dir / "damaged.ic.toml");
    o << t;
  }
  EXPECT_THROW(reference::read_initial_state_file(dir / "damaged.ic.toml", s11), reference::ScenarioError);
  std::string t2 = text.str();
  const std::size_t first = q + std::string("quaternion_body_to_eci = [").size();
  t2.replace(first, t2.find(',', first) - first, "-0.5");  // the scalar part replaced: no longer unit
  {
    std::ofstream o(dir / "nonunit.ic.toml");
    o << t2;
  }
  try {
    reference::read_initial_state_file(dir / "nonunit.ic.toml", s11);
    FAIL() << "a non-unit quaternion must be rejected";
  } catch (const reference::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("nonunit.ic.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not 1"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace

// ---------------------------------------------------------------------------
// Through the executable: formats, a Monte-Carlo sample, the side file.

namespace {

using sixdof::test::Outcome;
using sixdof::test::run_cli;
using sixdof::test::slurp;


// A minimal JSON grammar check (objects, arrays, strings, numbers, null):
// enough to know another tool's JSON parser will accept the text.
struct JsonCheck {
  const std::string& t;
  std::size_t i = 0;
  void ws() { while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i; }
  bool lit(const char* w) { const std::size_t n = std::strlen(w); if (t.compare(i, n, w) == 0) { i += n; return true; } return false; }
  bool str() { if (t[i] != '"') return false; for (++i; i < t.size(); ++i) { if (t[i] == '\\') ++i; else if (t[i] == '"') { ++i; return true; } } return false; }
  bool num() { const std::size_t s = i; while (i < t.size() && std::strchr("+-0123456789.eE", t[i])) ++i; if (i == s) return false; try { (void)std::stod(t.substr(s, i - s)); } catch (...) { return false; } return true; }
  bool value() {
    ws();
    if (i >= t.size()) return false;
    if (t[i] == '{') { ++i; ws(); if (t[i] == '}') { ++i; return true; } do { ws(); if (!str()) return false; ws(); if (t[i++] != ':') return false; if (!value()) return false; ws(); } while (t[i] == ',' && ++i); return t[i++] == '}'; }
    if (t[i] == '[') { ++i; ws(); if (t[i] == ']') { ++i; return true; } do { if (!value()) return false; ws(); } while (t[i] == ',' && ++i); return t[i++] == ']'; }
    if (t[i] == '"') return str();
    if (lit("null") || lit("true") || lit("false")) return true;
    return num();
  }
  bool document() { const bool ok = value(); ws(); return ok && i == t.size(); }
};

const std::string kDataOpt = std::string("--data ") + SIXDOF_TEST_DATA_DIR;

}  // namespace

TEST(IcCommand, PrintsTableTomlAndValidJson) {
  const Outcome table = run_cli("ic atmos-11 " + kDataOpt);
  ASSERT_EQ(table.exit_code, 0) << table.output;
  for (const char* want : {"geodetic", "eiPosition_ft_X", "body_rates", "wrt_earth_deg_s", "earth_rotation_angle_deg",
                           "gm_m3_s2", "hold-local-level"})
    EXPECT_NE(table.output.find(want), std::string::npos) << want;
  const Outcome json = run_cli("ic orbit-03B --format json " + kDataOpt);
  ASSERT_EQ(json.exit_code, 0) << json.output;
  EXPECT_TRUE(JsonCheck{json.output}.document()) << json.output;
  EXPECT_NE(json.output.find("\"euler_lvlh_deg\""), std::string::npos);
  EXPECT_NE(json.output.find("\"gast_deg\""), std::string::npos);
}

namespace {
// dir/mc.toml: 4 samples of atmos-09 dispersing its east velocity and `more`.
void write_mc_spec(const fs::path& dir, const std::string& more) {
  std::ofstream(dir / "mc.toml") << "name = \"ic-test\"\ncases = [\"atmos-09\"]\n[monte_carlo]\nsamples = 4\nseed = 7\n"
                                    "[[monte_carlo.dispersion]]\nparameter = \"initial.velocity_ned_ft_s.E\"\n"
                                    "distribution = \"normal\"\nsigma = 10.0\n"
                                 << more;
}
}  // namespace

TEST(IcCommand, MonteCarloSampleStartsTheSameRunAsTheBatch) {
  const fs::path dir = scratch("mc");
  write_mc_spec(dir, "[[monte_carlo.dispersion]]\nparameter = \"initial.euler_deg.yaw\"\ndistribution = \"uniform\"\n"
                     "low = -2.0\nhigh = 2.0\n");
  const std::string d = dir.string();
  Outcome o = run_cli("ic atmos-09 --spec " + d + "/mc.toml --sample 3 --format toml -o " + d + "/s3.ic.toml " + kDataOpt);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  o = run_cli("run atmos-09 -q --ic " + d + "/s3.ic.toml -o " + d + "/run " + kDataOpt);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  // --no-lanes: the batch's scalar path, which `run` also takes; with lane
  // packs the sample agrees to the lane contract (1e-12, tests/lanes/), not bit for bit.
  o = run_cli("mc " + d + "/mc.toml -q --no-lanes -o " + d + "/mc.h5 " + kDataOpt);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  o = run_cli("export " + d + "/mc.h5 --variant 3 -o " + d + "/v3.csv");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  // The export orders columns as the store does: compare by name, bit for bit
  // (both CSVs print the shortest text that reads back to the same double).
  const TimeHistory from_ic = reference::read_nesc_csv(dir / "run" / "atmos-09.csv");
  const TimeHistory from_batch = reference::read_nesc_csv(dir / "v3.csv");
  ASSERT_EQ(from_ic.rows(), from_batch.rows());
  ASSERT_GT(from_ic.rows(), 1u);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < from_ic.names.size(); ++k) {
    const long j = from_batch.find(from_ic.names[k]);
    ASSERT_GE(j, 0) << from_ic.names[k];
    for (std::size_t i = 0; i < from_ic.rows(); ++i)
      if (!same_bits(from_ic.columns[k][i], from_batch.columns[static_cast<std::size_t>(j)][i])) ++differing;
  }
  EXPECT_EQ(differing, 0u) << "the run started from sample 3's printed block differs from the batch's sample 3";
  // Every run leaves its initial conditions next to its results.
  const std::string side = slurp(dir / "run" / "atmos-09.ic.toml");
  EXPECT_NE(side.find("[initial_state]"), std::string::npos);
  const RootAttributes attrs = read_root_attributes_h5(dir / "run" / "atmos-09.h5");
  const auto it = std::find_if(attrs.begin(), attrs.end(), [](const auto& a) { return a.first == "initial_conditions_toml"; });
  ASSERT_NE(it, attrs.end());
  EXPECT_EQ(it->second, side);
  fs::remove_all(dir);
}

TEST(IcCommand, RefusesAFileThatCannotReplayTheSample) {
  // A model constant (and any number beyond the initial conditions) is not
  // in an initial-state file: `run --ic` would not reproduce the sample, so
  // no file is written, and the message says how to replay it instead.
  const fs::path dir = scratch("mc-model");
  write_mc_spec(dir, "[[monte_carlo.dispersion]]\nparameter = \"aero.CD\"\ndistribution = \"normal\"\nsigma = 0.01\n");
  const std::string d = dir.string();
  const Outcome o = run_cli("ic atmos-09 --spec " + d + "/mc.toml --sample 2 --format toml -o " + d + "/s2.ic.toml " + kDataOpt);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("aero.CD"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("--sample 2"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir / "s2.ic.toml"));
  fs::remove_all(dir);
}

TEST(IcCommand, BadInputIsOneClearErrorWithExitTwo) {
  Outcome o = run_cli("ic atmos-99 " + kDataOpt);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("atmos-99"), std::string::npos) << o.output;
  o = run_cli("ic atmos-09 --sample 3 " + kDataOpt);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("--spec"), std::string::npos) << o.output;
  o = run_cli("ic atmos-09 --format yaml " + kDataOpt);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("yaml"), std::string::npos) << o.output;
  o = run_cli("run atmos-09 --ic /nonexistent/x.ic.toml -o /tmp/unused_ic " + kDataOpt);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("/nonexistent/x.ic.toml"), std::string::npos) << o.output;
}
