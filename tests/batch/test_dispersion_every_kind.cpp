// Dispersions and grid axes for every kind of flight: each number a case's
// reader lists as dispersible really changes that case's run, by the amount
// the same value written directly into the case file gives; what a kind does
// not read is refused before anything runs. (A setting that silently does
// nothing is the worst wrong result a batch tool can give: this is the test
// that would have caught the F-16 ignoring its dispersed initial conditions.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <unistd.h>

#include "core/scenario/run.hpp"
#include "core/vehicle/daveml/model.hpp"
#include "reference/catalog.hpp"
#include "sweeps/variant_options.hpp"
#include "sweeps/variant_spec.hpp"
#include "tests/support/catalog.hpp"

namespace sixdof {
namespace {

using test::catalog;
namespace fs = std::filesystem;

// One representative case per kind (and the orbital cases with pulses and
// with drag through the MET thermosphere), with the span they are run over:
// the whole case, or a shorter one that still holds every event.
// The test runs RK4 at a coarse step (a fifth or a sixth of the record
// interval): the dispersions' effects are compared between runs of one
// setting, not against the reference data.
struct KindCase {
  const char* id;
  double span_s;
  double step_s;
};
constexpr KindCase kKindCases[] = {
    {"atmos-07", 0.0, 0.02},      // coefficient body, steady wind
    {"atmos-08", 0.0, 0.02},      // coefficient body, linear-shear wind
    {"atmos-13p1", 0.0, 0.02},    // aircraft, autopilot, an altitude command at 5 s
    {"atmos-15", 0.0, 0.02},      // aircraft, gnc circumnavigation
    {"atmos-17", 0.0, 0.02},      // rocket: staging, burnout, > 86 km
    {"orbit-07C", 1800.0, 10.0},  // orbital: 4x4 harmonics, MET drag
    {"orbit-09C", 2400.0, 10.0},  // orbital: force and torque pulses over 1000..2000 s
    {"orbit-04", 1800.0, 10.0},   // orbital: Sun and Moon
};

// Numbers a case reads and its flight uses that, by the physics of that
// case, cannot change its run (or only below 1e-10 over the test's span).
struct NoEffect {
  const char* id;
  const char* name;
  const char* why;
};
constexpr NoEffect kNoEffect[] = {
    {"orbit-07C", "vehicle.inertia_overrides.XIXX", "an isotropic sphere: its torque-free rate stays constant"},
    {"orbit-07C", "vehicle.inertia_overrides.XIYY", "an isotropic sphere: its torque-free rate stays constant"},
    {"orbit-07C", "vehicle.inertia_overrides.XIZZ", "an isotropic sphere: its torque-free rate stays constant"},
    // TT - UTC shifts precession-nutation and the Sun's place for MET by a
    // fraction of a second: below 1e-10 of any signal over these spans.
    {"orbit-07C", "orbit.tai_minus_utc_s", "moves the run below 1e-10 over 30 min"},
    {"orbit-09C", "orbit.tai_minus_utc_s", "moves the run below 1e-10 over 40 min"},
    {"orbit-04", "orbit.tai_minus_utc_s", "moves the run below 1e-10 over 30 min"},
};

// A one-variant spec whose only dispersion is `parameter`, sampled with `delta` (uniform [delta, delta]).
sweeps::VariantSpec one_dispersion(const std::string& id, const std::string& parameter) {
  sweeps::VariantSpec spec;
  spec.cases = {id};
  spec.samples = 1;
  sweeps::Dispersion d;
  d.parameter = parameter;
  d.kind = sweeps::Dispersion::Kind::Uniform;
  d.low = -1.0;
  d.high = 1.0;
  spec.dispersions = {d};
  return spec;
}

// The test's run settings for a kind case (RK4 at its coarse step) and the case cut to its span.
RunSettings settings_of(const KindCase& kc) {
  RunSettings rs;
  rs.step_s = kc.step_s;
  rs.step_from_scenario = false;
  return rs;
}
Scenario spanned(Scenario s, const KindCase& kc) {
  if (kc.span_s > 0.0) s.duration_s = kc.span_s;
  return s;
}

RunResult run_with(const Scenario& nominal, const sweeps::VariantSpec& spec, double delta, const KindCase& kc) {
  sweeps::Variant v;
  v.case_id = nominal.id;
  v.grid[sweeps::GridAxisId::Step] = sweeps::grid_number_text(kc.step_s);
  v.sample = 0;
  v.deltas = {delta};
  const auto [s, rs] = sweeps::materialize(spec, v, nominal, SIXDOF_TEST_DATA_DIR);
  return run_scenario(spanned(s, kc), rs, SIXDOF_TEST_DATA_DIR);
}

// The name of a vector signal without its component ("eiPosition_ft_X" -> "eiPosition_ft").
std::string vector_of(const std::string& name) {
  static const std::regex component("_(X|Y|Z|Roll|Pitch|Yaw|L|M|N|E|D|1|2|3|4)$");
  return std::regex_replace(name, component, "");
}

// max over time of |a - b| per signal, relative to the largest size over the
// run of the vector it is a component of (a component near zero, such as the
// ECI Z of an equatorial flight, is not its own scale).
std::vector<double> relative_response(const TimeHistory& a, const TimeHistory& b) {
  std::map<std::string, double> size2;
  for (std::size_t i = 0; i < b.rows(); ++i) {
    std::map<std::string, double> norm2;
    for (std::size_t k = 0; k < b.columns.size(); ++k)
      if (std::isfinite(b.columns[k][i])) norm2[vector_of(b.names[k])] += b.columns[k][i] * b.columns[k][i];
    for (const auto& [v, n2] : norm2) size2[v] = std::max(size2[v], n2);
  }
  // A quantity that stays near zero (the latitude of an equatorial flight) is
  // measured against its unit's scale: 1e-3 of the largest vector in that unit.
  std::map<std::string, double> unit_size;
  for (std::size_t k = 0; k < b.columns.size(); ++k)
    unit_size[b.units[k]] = std::max(unit_size[b.units[k]], std::sqrt(size2[vector_of(b.names[k])]));
  std::vector<double> out(b.columns.size(), 0.0);
  for (std::size_t k = 0; k < b.columns.size(); ++k) {
    double diff = 0.0;
    for (std::size_t i = 0; i < b.rows() && i < a.rows(); ++i) {
      const double d = a.columns[k][i] - b.columns[k][i];
      if (std::isfinite(d)) diff = std::max(diff, std::abs(d));
    }
    out[k] = diff / std::max({std::sqrt(size2[vector_of(b.names[k])]), 1e-3 * unit_size[b.units[k]], 1e-300});
  }
  return out;
}

// A small delta in the number's own unit: 1e-5 of its value; for a zero, 1e-5
// of the largest component of its vector, or 1e-3 units.
double small_delta(const Scenario& s, const ScenarioParameter& p) {
  if (p.nominal != 0.0) return 1e-5 * std::abs(p.nominal);
  double sibling = 0.0;
  for (const ScenarioParameter& q : s.parameters)
    if (q.component >= 0 && q.table == p.table && q.key == p.key) sibling = std::max(sibling, std::abs(q.nominal));
  return sibling > 0.0 ? 1e-5 * sibling : 1e-3;
}

class EveryKind : public ::testing::TestWithParam<KindCase> {};

TEST_P(EveryKind, EveryListedNumberMovesTheRunLinearly) {
  const KindCase& kc = GetParam();
  const Scenario& nominal = catalog().find(kc.id);
  SCOPED_TRACE(std::string(kc.id) + " (" + std::string(kind_name(nominal.kind)) + ")");
  const RunResult r0 = run_scenario(spanned(nominal, kc), settings_of(kc), SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(r0.ok) << r0.status;
  int accepted = 0;
  for (const ScenarioParameter& p : nominal.parameters) {
    if (!p.refused.empty()) continue;
    ++accepted;
    const sweeps::VariantSpec spec = one_dispersion(kc.id, p.name);
    sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR);  // accepted: validation agrees
    // A number whose effect over the span is real but small (a time-scale
    // offset, GM of the Sun over half an hour) is tried again with a larger
    // delta, up to 1e-2 relative: a real effect grows with it, rounding does not.
    // The signal that moved most, Euler angles aside (they wrap at +-180 deg)
    // unless nothing else moved (an attitude that only they record).
    const auto most_moved = [&](const std::vector<double>& d) {
      std::size_t any = 0, other = 0;
      for (std::size_t c = 0; c < d.size(); ++c) {
        if (d[c] > d[any]) any = c;
        if (r0.history.names[c].find("eulerAngle") == std::string::npos && d[c] > d[other]) other = c;
      }
      return d[other] > 1e-10 ? other : any;
    };
    double h = small_delta(nominal, p);
    RunResult r1, r2;
    std::vector<double> d1, d2;
    std::size_t k = 0;
    for (int attempt = 0; attempt < 3; ++attempt, h *= 30.0) {
      r1 = run_with(nominal, spec, h, kc);
      r2 = run_with(nominal, spec, 2.0 * h, kc);
      ASSERT_TRUE(r1.ok && r2.ok) << p.name << ": " << r1.status << " / " << r2.status;
      d1 = relative_response(r1.history, r0.history);
      d2 = relative_response(r2.history, r0.history);
      k = most_moved(d1);
      if (d1[k] > 1e-10) break;
    }
    if (d1[k] <= 1e-10) h /= 30.0;  // the delta of the last attempt, for the messages
    const bool no_effect = std::any_of(std::begin(kNoEffect), std::end(kNoEffect), [&](const NoEffect& n) {
      return n.id == std::string(kc.id) && n.name == p.name;
    });
    if (no_effect) {
      EXPECT_LT(d1[k], 1e-10) << p.name << " is listed as without effect in " << kc.id << " but moves it";
      continue;
    }
    // Moved: far above rounding (1e-16 relative, amplified by at most ~1e4
    // over a run) and, where the change is small enough that amplified
    // rounding could pass for it (below 1e-6), linearly: twice the delta,
    // twice the change, within 25 % (rounding does not scale). Larger
    // changes may be nonlinear (the circumnavigation's mode logic of case
    // 15); event times move a recorded step across a sample: not linear.
    EXPECT_GT(d1[k], 1e-10) << p.name << " does not move the run (largest change " << d1[k] << " in "
                            << r0.history.names[k] << ")";
    const bool a_time = p.key.find("time_s") != std::string::npos || p.key == "start_s" || p.key == "duration_s";
    if (!a_time && d1[k] < 1e-6) {
      EXPECT_NEAR(d2[k] / d1[k], 2.0, 0.5) << p.name << ": " << r0.history.names[k] << " moves by " << d1[k]
                                           << " for delta " << h << " and " << d2[k] << " for " << 2 * h;
    }
  }
  EXPECT_GT(accepted, 5);
}

// ---------------------------------------------------------------------------
// A dispersed sample equals the same value written into the case file (or,
// for a model constant, set as the scenario's override of the model's value):
// the same numbers, bit for bit, and different from the nominal run.

// The case file's text with one number changed, edited as text (not through
// the TOML library the dispersion uses): `key` in [section] (the n-th
// [[section]] for an array of tables), the component of a [x, y, z] array,
// inserted after the header when the file leaves it out.
std::string edited_text(const std::string& text, const std::string& section, int occurrence, const std::string& key,
                        int component, double value) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::ostringstream v;
  v.precision(17);
  v << value;
  int seen = -1;
  bool in_section = false, done = false;
  std::size_t header = lines.size();
  for (std::size_t i = 0; i < lines.size() && !done; ++i) {
    const std::string& l = lines[i];
    if (l.rfind("[", 0) == 0) {
      const bool match = l == "[" + section + "]" || l == "[[" + section + "]]";
      if (match) ++seen;
      if (in_section) break;  // the section ended without the key
      in_section = match && seen == occurrence;
      if (in_section) header = i;
      continue;
    }
    if (!in_section || l.rfind(key + " =", 0) != 0) continue;
    const std::string rest = l.substr(key.size() + 3);
    if (component < 0) {
      lines[i] = key + " = " + v.str();
    } else {
      const std::size_t open = rest.find('['), close = rest.find(']');
      std::vector<std::string> items;
      std::stringstream elems(rest.substr(open + 1, close - open - 1));
      for (std::string e; std::getline(elems, e, ',');) items.push_back(e);
      items[static_cast<std::size_t>(component)] = " " + v.str();
      std::string joined;
      for (std::size_t k = 0; k < items.size(); ++k) joined += (k ? "," : "") + items[k];
      lines[i] = key + " = [" + joined + "]";
    }
    done = true;
  }
  if (!done && header < lines.size()) {  // the section has no such key: insert it
    std::string line = key + " = " + v.str();
    if (component >= 0) {
      std::string xs[3] = {"0.0", "0.0", "0.0"};
      xs[component] = v.str();
      line = key + " = [" + xs[0] + ", " + xs[1] + ", " + xs[2] + "]";
    }
    lines.insert(lines.begin() + static_cast<long>(header) + 1, line);
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

struct DirectCase {
  const char* id;
  const char* parameter;
  double delta;
};
constexpr DirectCase kDirectCases[] = {
    // coefficient body: an initial condition, an environment number (inserted), a steady wind, model constants
    {"atmos-07", "initial.velocity_ned_ft_s.E", 3.0},
    {"atmos-07", "environment.density_factor", 0.05},
    {"atmos-07", "environment.wind_ned_ft_s.N", 4.0},
    {"atmos-07", "aero.CD", 0.02},
    {"atmos-07", "inertia.XMASS", 0.1},
    // aircraft: the trim point, the position, an event, a wind where the case has none, a hot day, models
    {"atmos-13p1", "trim.true_airspeed_ft_s", 10.0},
    {"atmos-13p1", "trim.heading_deg", 2.0},
    {"atmos-13p1", "initial.latitude_deg", 0.5},
    {"atmos-13p1", "events[0].delta_ft", 20.0},
    {"atmos-13p1", "environment.wind_ned_ft_s.E", 5.0},
    {"atmos-13p1", "environment.temperature_offset_K", 10.0},
    {"atmos-13p1", "vehicle.cg_percent_mac", 2.0},
    {"atmos-13p1", "inertia.XMASS", 20.0},
    {"atmos-13p1", "aero.cbar", 0.1},
    {"atmos-13p1", "control.thetaCmdAltErrGain", -0.01},
    // rocket: thrust, Isp, staging, the launch attitude, a mass-property constant
    {"atmos-17", "propulsion.stage1_thrust_N", 1e5},
    {"atmos-17", "propulsion.stage2_isp_s", 5.0},
    {"atmos-17", "staging.coast_after_stage1_burnout_s", 2.0},
    {"atmos-17", "initial.euler_deg.pitch", 0.5},
    {"atmos-17", "inertia.stg1burnoutMass", 500.0},
    // orbital: drag coefficient, solar flux and Ap (MET), the initial velocity, the mass
    {"orbit-07C", "vehicle.drag_cd", 0.1},
    {"orbit-07C", "environment.f107_sfu", 20.0},
    {"orbit-07C", "environment.geomagnetic_ap", 5.0},
    {"orbit-07C", "initial.velocity_eci_m_s.Y", 0.5},
    {"orbit-07C", "inertia.XMASS", 0.01},
};

class DirectEdit : public ::testing::TestWithParam<DirectCase> {};

TEST_P(DirectEdit, SampleEqualsTheValueWrittenIntoTheCase) {
  const DirectCase& dc = GetParam();
  const KindCase kc = *std::find_if(std::begin(kKindCases), std::end(kKindCases),
                                    [&](const KindCase& k) { return std::string(k.id) == dc.id; });
  const Scenario& nominal = catalog().find(dc.id);
  const sweeps::VariantSpec spec = one_dispersion(dc.id, dc.parameter);
  sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR);
  const RunResult sample = run_with(nominal, spec, dc.delta, kc);
  ASSERT_TRUE(sample.ok) << sample.status;

  // The same value set directly.
  Scenario direct = nominal;
  const std::string name = dc.parameter;
  const std::size_t dot = name.find('.');
  const std::string prefix = name.substr(0, dot), var = name.substr(dot + 1);
  bool model_constant = false;
  for (ModelRole role : kModelRoles)
    if (prefix == model_role_prefix(role)) {
      model_constant = true;
      // The model's own value (daveml), plus the delta, as the scenario's override.
      daveml::LoadOptions with_the_case_overrides;  // (the orbital sphere's inertia needs them to compile)
      with_the_case_overrides.overrides = nominal.overrides.of(role);
      const daveml::Model m = daveml::Model::load(fs::path(SIXDOF_TEST_DATA_DIR) / "models" / model_file(nominal, role),
                                                  with_the_case_overrides);
      const double value = m.make_workspace()[static_cast<std::size_t>(m.require(var))];
      auto& overrides = direct.overrides.of(role);
      const auto it = std::find_if(overrides.begin(), overrides.end(), [&](const auto& o) { return o.first == var; });
      // What the store records as the delta's nominal is what it is added to here.
      EXPECT_EQ(sweeps::nominal_value(name, nominal, SIXDOF_TEST_DATA_DIR), it != overrides.end() ? it->second : value);
      if (it != overrides.end()) it->second += dc.delta;
      else overrides.emplace_back(var, value + dc.delta);
    }
  if (!model_constant) {
    const ScenarioParameter* p = reference::find_parameter(nominal, name);
    ASSERT_TRUE(p) << name;
    EXPECT_EQ(sweeps::nominal_value(name, nominal, SIXDOF_TEST_DATA_DIR), p->nominal);
    std::string section = p->table;
    int occurrence = 0;
    if (const std::size_t b = section.find('['); b != std::string::npos) {
      occurrence = std::stoi(section.substr(b + 1));
      section = section.substr(0, b);
    }
    std::string text = edited_text(nominal.source_text, section, occurrence, p->key, p->component, p->nominal + dc.delta);
    if (!p->present && !p->inserted_with_key.empty())
      text = std::regex_replace(text, std::regex(p->inserted_with_key + " = \"[a-z-]*\""),
                                p->inserted_with_key + " = \"" + p->inserted_with_value + "\"");
    const fs::path dir = fs::temp_directory_path() / ("sixdof_direct_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / nominal.file.filename();
    std::ofstream(file) << text;
    direct = reference::load_scenario(file);
    fs::remove_all(dir);
  }
  const RunResult set_directly = run_scenario(spanned(direct, kc), settings_of(kc), SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(set_directly.ok) << set_directly.status;
  const RunResult nominal_run = run_scenario(spanned(nominal, kc), settings_of(kc), SIXDOF_TEST_DATA_DIR);

  ASSERT_EQ(sample.history.names, set_directly.history.names);
  ASSERT_EQ(sample.history.rows(), set_directly.history.rows());
  bool moved = false;
  for (std::size_t k = 0; k < sample.history.columns.size(); ++k)
    for (std::size_t i = 0; i < sample.history.rows(); ++i) {
      const double a = sample.history.columns[k][i], b = set_directly.history.columns[k][i];
      ASSERT_TRUE(a == b || (std::isnan(a) && std::isnan(b)))
          << dc.parameter << ": " << sample.history.names[k] << " at t = " << sample.history.time_s[i] << ": sample " << a
          << ", set directly " << b;
      moved = moved || a != nominal_run.history.columns[k][i];
    }
  EXPECT_TRUE(moved) << dc.parameter << " did not move " << dc.id;
}

INSTANTIATE_TEST_SUITE_P(Dispersion, DirectEdit, ::testing::ValuesIn(kDirectCases),
                         [](const ::testing::TestParamInfo<DirectCase>& i) {
                           std::string n = std::string(i.param.id) + "_" + i.param.parameter;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// ---------------------------------------------------------------------------
// Every axis either changes a kind's run or is declared not honoured by it
// (flight_kind.cpp), and then changes nothing: the table is checked in both
// directions. A grid value on an axis a case does not honour is refused.

// A value other than the default for each axis of the table (a new axis
// without one is a compile warning here and fails the test below).
std::string non_default_value(const sweeps::GridAxis& axis, const KindCase& kc) {
  using sweeps::GridAxisId;
  switch (axis.id) {
    case GridAxisId::Integrator: return "rk2";
    case GridAxisId::Step: return sweeps::grid_number_text(kc.step_s / 2.0);
    case GridAxisId::Atmosphere: return "table-1000m";
    case GridAxisId::GravityDirection: return "geocentric";
    case GridAxisId::Constants: return "spreadsheet";
    case GridAxisId::RecordingLag: return "1";
    case GridAxisId::UpperAtmosphere: return "vacuum";
    case GridAxisId::TrimDefinition: return "zero-inertial-rate";
    case GridAxisId::ControlLaw: return "continuous";
    case GridAxisId::InertiaRateTerm: return "full";
  }
  return "";
}

// Every axis of the table, given in a spec with one non-default value: a
// kind that honours the axis accepts it and its run changes; a kind that
// does not is refused before anything runs, naming the axis and the case,
// and (applied anyway, past the spec) the value would indeed change nothing:
// the table is checked in both directions.
TEST_P(EveryKind, EveryGridAxisChangesTheRunOrIsRefused) {
  const KindCase& kc = GetParam();
  const Scenario& nominal = catalog().find(kc.id);
  sweeps::VariantSpec base;
  base.cases = {kc.id};
  base.values(sweeps::GridAxisId::Step) = {sweeps::grid_number_text(kc.step_s)};
  const sweeps::Variant base_variant = sweeps::expand(base).at(0);
  const auto [s0, rs0] = sweeps::materialize(base, base_variant, nominal, SIXDOF_TEST_DATA_DIR);
  const RunResult r0 = run_scenario(spanned(s0, kc), rs0, SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(r0.ok) << r0.status;
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes) {
    const std::string value = non_default_value(axis, kc);
    ASSERT_FALSE(value.empty()) << axis.key << " has no test value";
    ASSERT_NE(value, axis.default_value) << axis.key;
    sweeps::VariantSpec spec = base;
    spec.values(axis.id) = {value};
    const std::vector<RunAxis> moved_axes = sweeps::departs_on(axis, value);
    ASSERT_FALSE(moved_axes.empty()) << axis.key << " = " << value << " departs on no run axis";
    const bool honoured = std::all_of(moved_axes.begin(), moved_axes.end(),
                                      [&](RunAxis r) { return honours(nominal.kind, r); });
    std::string refusal;
    try {
      sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR);
    } catch (const sweeps::SpecError& e) {
      refusal = e.what();
    }
    if (honoured) {
      EXPECT_EQ(refusal, "") << kc.id << " honours " << axis.key;
    } else {
      EXPECT_NE(refusal.find(std::string("grid.") + axis.key), std::string::npos)
          << kc.id << " " << axis.key << ": " << refusal;
      EXPECT_NE(refusal.find(kc.id), std::string::npos) << refusal;
    }
    // Past the spec: the variant as the batch would run it.
    sweeps::Variant v = base_variant;
    v.grid[axis.id] = value;
    const auto [s1, rs1] = sweeps::materialize(spec, v, nominal, SIXDOF_TEST_DATA_DIR);
    const RunResult r1 = run_scenario(spanned(s1, kc), rs1, SIXDOF_TEST_DATA_DIR);
    ASSERT_TRUE(r1.ok) << axis.key << ": " << r1.status;
    const std::vector<double> d = relative_response(r1.history, r0.history);
    const double moved = *std::max_element(d.begin(), d.end());
    const bool equatorial = axis.id == sweeps::GridAxisId::GravityDirection && nominal.initial.position.lat_rad == 0.0;
    if (equatorial) {  // on the equator (cases 7, 8, 17) the J2 vector is radial: both directions are one
      EXPECT_LT(moved, 1e-13) << kc.id;
    } else if (honoured) {
      EXPECT_GT(moved, 1e-12) << kc.id << " honours " << axis.key << " but " << value << " changes nothing";
    } else {
      EXPECT_EQ(moved, 0.0) << kc.id << " does not honour " << axis.key << " but " << value << " changes the run";
    }
  }
}

TEST(DispersionEveryKind, GridValueOnAnAxisTheCaseDoesNotHonourIsRefused) {
  sweeps::VariantSpec spec;
  spec.cases = {"orbit-07C"};
  spec.values(sweeps::GridAxisId::Atmosphere) = {"equations", "table-1000m"};
  try {
    sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR);
    ADD_FAILURE() << "an atmosphere table accepted for an orbital case";
  } catch (const sweeps::SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("grid.atmosphere"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("orbit-07C"), std::string::npos) << e.what();
  }
  spec.cases = {"atmos-09"};
  spec.values(sweeps::GridAxisId::Atmosphere) = {"equations+vacuum-above-86km"};
  EXPECT_THROW(sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR), sweeps::SpecError);
  spec.cases = {"atmos-17"};
  EXPECT_NO_THROW(sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR));
  spec.cases = {"orbit-07C"};
  spec.values(sweeps::GridAxisId::Atmosphere) = {"equations"};
  spec.values(sweeps::GridAxisId::Constants) = {"spreadsheet"};
  EXPECT_THROW(sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR), sweeps::SpecError);
}

TEST(DispersionEveryKind, ParameterAKindDoesNotReadIsRefusedNamingIt) {
  const auto refused = [](const char* id, const char* parameter, const char* needle) {
    try {
      sweeps::validate(one_dispersion(id, parameter), catalog(), SIXDOF_TEST_DATA_DIR);
      ADD_FAILURE() << parameter << " accepted for " << id;
    } catch (const sweeps::SpecError& e) {
      EXPECT_NE(std::string(e.what()).find(parameter), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(id), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused("atmos-13p1", "initial.velocity_ned_ft_s.N", "starts from its trim");
  refused("atmos-13p1", "trim.initial_guess_alpha_deg", "converged trim does not depend on it");
  refused("atmos-13p1", "control.designAngleOfAttack", "set from the trim");
  refused("atmos-17", "propulsion.stage1_propellant_kg", "inertia.stg1burnoutMass");
  refused("atmos-17", "prop.stg1maxThrust", "propulsion.stage1_thrust_N");
  refused("atmos-17", "control.anything", "no control model");
  refused("orbit-07C", "aero.CD", "no aero model");
  refused("orbit-09C", "environment.f107_sfu", "MET");
  refused("orbit-07C", "initial.velocity_ned_ft_s.N", "unknown dispersion parameter");
  refused("atmos-08", "environment.wind_ned_ft_s.N", "unknown dispersion parameter");  // a linear shear
  refused("atmos-09", "duration_s", "time grid");
  refused("atmos-09", "aero.NOSUCHVAR", "NOSUCHVAR");
}

INSTANTIATE_TEST_SUITE_P(Dispersion, EveryKind, ::testing::ValuesIn(kKindCases),
                         [](const ::testing::TestParamInfo<KindCase>& i) {
                           std::string n = i.param.id;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace sixdof
