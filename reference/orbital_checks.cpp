#include "reference/orbital_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/integrators/steppers.hpp"
#include "core/math/euler_sequences.hpp"
#include "core/scenario/orbital_definition.hpp"
#include "core/scenario/orbital_flight.hpp"
#include "core/scenario/run.hpp"
#include "io/csv.hpp"
#include "reference/two_body.hpp"

namespace sixdof::reference {

namespace fs = std::filesystem;

std::size_t CaseChecks::failed() const {
  return static_cast<std::size_t>(std::count_if(checks.begin(), checks.end(), [](const auto& c) { return !c.passed(); }));
}

std::map<std::string, std::vector<JeodEndState>> read_jeod_end_states(const fs::path& data_dir) {
  const fs::path file = data_dir / "orbital" / "jeod_SIM_dyncomp_val_states.csv";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the JEOD regression states");
  std::map<std::string, std::vector<JeodEndState>> rows;
  std::string line;
  bool header = false;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {  // run,time_s,pos x y z,vel x y z,w x y z,T (9),q (4)
      header = true;
      continue;
    }
    std::stringstream ss(line);
    std::string id, cell;
    std::getline(ss, id, ',');
    std::vector<double> v;
    try {
      while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    } catch (const std::exception&) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": not a number: '" + cell + "'");
    }
    if (v.size() != 23)
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " + std::to_string(v.size() + 1) +
                               " fields, expected 24");
    JeodEndState s;
    s.time_s = v[0];
    s.r_m = Vector3(v[1], v[2], v[3]);
    s.v_m_s = Vector3(v[4], v[5], v[6]);
    s.w_IB_B_rad_s = Vector3(v[7], v[8], v[9]);
    for (int i = 0; i < 9; ++i) s.R_BI(i / 3, i % 3) = v[10 + static_cast<std::size_t>(i)];
    rows[id].push_back(s);
  }
  return rows;
}

RunSettings refined_settings(const RunSettings& s) {
  RunSettings r = s;
  const IntegratorInfo& info = integrator_info(s.integrator);
  if (info.adaptive) {
    r.error_control.rtol = std::max(s.error_control.rtol / std::pow(2.0, info.order), kMinRelativeTolerance);
    r.error_control.atol /= std::pow(2.0, info.order);
  } else {
    r.step_s = s.step_s / 2.0;
  }
  return r;
}

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// ---- the recorded state ---------------------------------------------------

struct Record {
  double t_s;
  Vector3 r_EB_I_m, v_EB_I_m_s, a_EB_I_m_s2, g_EB_I_m_s2, w_IB_B_rad_s;
  Matrix3 R_BI;
  double pitch_BL_rad;
};

std::vector<Record> records_of(const TimeHistory& h, const OrbitalDefinition& d) {
  auto col = [&](const std::string& name) -> const std::vector<double>& {
    const long k = h.find(name);
    if (k < 0) throw std::runtime_error("the orbital record has no column " + name);
    return h.columns[static_cast<std::size_t>(k)];
  };
  auto vec = [&](const std::string& base, const char* a, const char* b, const char* c, std::size_t i) {
    return Vector3(col(base + a)[i], col(base + b)[i], col(base + c)[i]);
  };
  std::vector<Record> out(h.rows());
  for (std::size_t i = 0; i < h.rows(); ++i) {
    Record& r = out[i];
    r.t_s = h.time_s[i];
    r.r_EB_I_m = vec("eiPosition_m_", "X", "Y", "Z", i);
    r.v_EB_I_m_s = vec("eiVelocity_m_s_", "X", "Y", "Z", i);
    r.a_EB_I_m_s2 = vec("eiAccel_m_s2_", "X", "Y", "Z", i);
    r.g_EB_I_m_s2 = vec("eiGravitation_m_s2_", "X", "Y", "Z", i);
    r.w_IB_B_rad_s = vec("bodyAngularRateWrtEi_rad_s_", "Roll", "Pitch", "Yaw", i);
    const Vector3 e = vec("eulerAngleWrtEi_rad_", "Roll", "Pitch", "Yaw", i);
    r.R_BI = dcm_from_euler(d.output_euler_sequence, EulerAngles{e.x(), e.y(), e.z()});
    r.pitch_BL_rad = col("eulerAngle_rad_Pitch")[i];
  }
  return out;
}

// Rotation angle between two attitudes from |A - B|_F = 2 sqrt(2) sin(theta/2)
// (acos of the trace loses everything below ~1e-8 rad).
double rotation_angle_rad(const Matrix3& A, const Matrix3& B) {
  return 2.0 * std::asin(std::min(1.0, (A - B).norm() / (2.0 * std::sqrt(2.0))));
}

// ---- integration error: Richardson -----------------------------------------

// The error of a quantity q from the run at h given q at h/2: (q_h - q_h/2)
// 2^p / (2^p - 1). The checks allow twice that: the asymptotic ratio 2^p is
// reached only approximately at the cases' own steps.
double richardson_factor(const RunSettings& s) {
  const double k = std::pow(2.0, integrator_info(s.integrator).order);
  return 2.0 * k / (k - 1.0);
}

// Rounding in a run of n steps: n eps of the quantity's size (a bound; the
// along-track error of an orbit grows linearly with the number of steps).
double rounding_floor(const RunSettings& s, double duration_s, double size) {
  const double steps = std::ceil(duration_s / std::max(s.step_s, 1e-9));
  return steps * kEps * size;
}

std::string sci(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string integration_words(const RunSettings& s) {
  const IntegratorInfo& info = integrator_info(s.integrator);
  return std::string("2 x the Richardson estimate of ") + info.name + "'s error (" +
         (info.adaptive ? "tolerances / 2^" + std::to_string(info.order) : "step / 2") + ")";
}

// The check's settings (step resolved) and how it re-runs a case.
struct Runs {
  RunSettings settings;
  const fs::path& data_dir;
  RunResult run_with(const Scenario& s, const RunSettings& st) const {
    RunResult r = run_scenario(s, st, data_dir);
    if (!r.ok) throw std::runtime_error("the check's run of " + s.id + " failed: " + r.status);
    return r;
  }
};

// ---- which effects a case has ----------------------------------------------

bool point_mass_translation(const OrbitalDefinition& d) {
  return d.gravity == OrbitalGravity::InverseSquare && !d.sun_gravity && !d.moon_gravity && !d.drag;
}

std::vector<BodyPulse> pulses_of(const OrbitalDefinition& d, BodyPulse::Kind kind) {
  std::vector<BodyPulse> out;
  for (const BodyPulse& p : d.pulses)
    if (p.kind == kind && p.vector_B.norm() > 0.0) out.push_back(p);
  std::sort(out.begin(), out.end(), [](const BodyPulse& a, const BodyPulse& b) { return a.start_s < b.start_s; });
  return out;
}

// The arcs [first, last] of record indices where no pulse of `pulses` acts:
// each starts at the first record at or after a pulse's end.
std::vector<std::pair<std::size_t, std::size_t>> free_arcs(const std::vector<Record>& rec,
                                                           const std::vector<BodyPulse>& pulses) {
  std::vector<std::pair<std::size_t, std::size_t>> arcs;
  std::size_t i = 0;
  auto in_pulse = [&](double t) {
    return std::any_of(pulses.begin(), pulses.end(), [&](const BodyPulse& p) { return t > p.start_s && t < p.end_s; });
  };
  while (i < rec.size()) {
    while (i < rec.size() && in_pulse(rec[i].t_s)) ++i;
    if (i >= rec.size()) break;
    std::size_t j = i;
    // An arc ends at the last record at or before the next pulse's start.
    while (j + 1 < rec.size() && !in_pulse(rec[j + 1].t_s) &&
           !std::any_of(pulses.begin(), pulses.end(),
                        [&](const BodyPulse& p) { return rec[j].t_s <= p.start_s && rec[j + 1].t_s > p.start_s; }))
      ++j;
    if (j > i) arcs.emplace_back(i, j);
    i = j + 1;
  }
  return arcs;
}

// ---- the checks -------------------------------------------------------------

// Per record of the coast arcs, the vector deviation of the position from
// the Kepler orbit through the arc's first record.
std::vector<Vector3> kepler_deviation(const std::vector<Record>& rec,
                                      const std::vector<std::pair<std::size_t, std::size_t>>& arcs, double gm) {
  std::vector<Vector3> dev;
  for (const auto& [a, b] : arcs)
    for (std::size_t i = a; i <= b; ++i)
      dev.push_back(rec[i].r_EB_I_m -
                    kepler_propagate(rec[a].r_EB_I_m, rec[a].v_EB_I_m_s, gm, rec[i].t_s - rec[a].t_s).r_m);
  return dev;
}

double max_norm(const std::vector<Vector3>& v) {
  double m = 0.0;
  for (const Vector3& x : v) m = std::max(m, x.norm());
  return m;
}
double max_norm_of_difference(const std::vector<Vector3>& a, const std::vector<Vector3>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

double max_radius(const std::vector<Record>& rec) {
  double m = 0.0;
  for (const Record& r : rec) m = std::max(m, r.r_EB_I_m.norm());
  return m;
}

IndependentCheck kepler_check(const OrbitalDefinition& d, const std::vector<Record>& rec,
                              const std::vector<Record>& fine, const Runs& runs, double duration_s) {
  const auto arcs = free_arcs(rec, pulses_of(d, BodyPulse::Kind::Force));
  const std::vector<Vector3> dev = kepler_deviation(rec, arcs, d.gm_m3_s2);
  const std::vector<Vector3> dev_fine = kepler_deviation(fine, free_arcs(fine, pulses_of(d, BodyPulse::Kind::Force)),
                                                         d.gm_m3_s2);
  std::size_t n = 0;
  for (const auto& [a, b] : arcs) n += b - a + 1;
  IndependentCheck c;
  c.name = "Kepler closed form";
  c.quantity = "max |r - r_Kepler| over " + std::to_string(n) + " records" +
               (arcs.size() > 1 ? " of " + std::to_string(arcs.size()) + " coast arcs (each from its first record)"
                                : "");
  c.unit = "m";
  c.value = max_norm(dev);
  const double integration = richardson_factor(runs.settings) * max_norm_of_difference(dev, dev_fine);
  const double rounding = rounding_floor(runs.settings, duration_s, max_radius(rec));
  c.tolerance = integration + rounding;
  c.tolerance_source = integration_words(runs.settings) + " (" + sci(integration) + " m) + n_steps eps |r| (" +
                       sci(rounding) + " m)";
  return c;
}

// Torque-free rotation: the inertial angular momentum R_IB J w and the
// rotational energy w.J w / 2 stay those of each arc's first record.
void torque_free_checks(const OrbitalDefinition& d, const Matrix3& J, const std::vector<Record>& rec,
                        const std::vector<Record>& fine, const Runs& runs, double duration_s,
                        std::vector<IndependentCheck>& out) {
  const auto drift = [&](const std::vector<Record>& r, std::vector<Vector3>& dH, std::vector<double>& dT, double& H_max,
                         std::size_t& n, std::size_t& arcs_n) {
    const auto arcs = free_arcs(r, pulses_of(d, BodyPulse::Kind::Torque));
    arcs_n = arcs.size();
    for (const auto& [a, b] : arcs) {
      const Vector3 H0 = r[a].R_BI.transpose() * (J * r[a].w_IB_B_rad_s);
      const double T0 = 0.5 * r[a].w_IB_B_rad_s.dot(J * r[a].w_IB_B_rad_s);
      for (std::size_t i = a; i <= b; ++i) {
        const Vector3 H = r[i].R_BI.transpose() * (J * r[i].w_IB_B_rad_s);
        dH.push_back(H - H0);
        dT.push_back(0.5 * r[i].w_IB_B_rad_s.dot(J * r[i].w_IB_B_rad_s) - T0);
        H_max = std::max(H_max, H.norm());
        ++n;
      }
    }
  };
  std::vector<Vector3> dH, dH_fine;
  std::vector<double> dT, dT_fine;
  double H_max = 0.0, unused = 0.0;
  std::size_t n = 0, arcs_n = 0, n_fine = 0, arcs_fine = 0;
  drift(rec, dH, dT, H_max, n, arcs_n);
  drift(fine, dH_fine, dT_fine, unused, n_fine, arcs_fine);
  const std::string over = " over " + std::to_string(n) + " records" +
                           (arcs_n > 1 ? " of " + std::to_string(arcs_n) + " torque-free arcs" : "");
  const double k = richardson_factor(runs.settings);

  IndependentCheck h;
  h.name = "torque-free rotation: angular momentum";
  h.quantity = "max |H_I - H_I(arc start)|" + over;
  h.unit = "N_m_s";
  h.value = max_norm(dH);
  const double h_int = k * max_norm_of_difference(dH, dH_fine);
  const double h_round = rounding_floor(runs.settings, duration_s, H_max);
  h.tolerance = h_int + h_round;
  h.tolerance_source = integration_words(runs.settings) + " (" + sci(h_int) + ") + n_steps eps |H| (" + sci(h_round) + ")";
  out.push_back(h);

  IndependentCheck e;
  e.name = "torque-free rotation: kinetic energy";
  e.quantity = "max |T - T(arc start)|" + over;
  e.unit = "J";
  double T_max = 0.0, t_int = 0.0, T_abs = 0.0;
  for (std::size_t i = 0; i < dT.size(); ++i) {
    T_max = std::max(T_max, std::abs(dT[i]));
    if (i < dT_fine.size()) t_int = std::max(t_int, std::abs(dT[i] - dT_fine[i]));
  }
  for (const Record& r : rec) T_abs = std::max(T_abs, 0.5 * r.w_IB_B_rad_s.dot(J * r.w_IB_B_rad_s));
  e.value = T_max;
  t_int *= k;
  const double t_round = rounding_floor(runs.settings, duration_s, T_abs);
  e.tolerance = t_int + t_round;
  e.tolerance_source = integration_words(runs.settings) + " (" + sci(t_int) + ") + n_steps eps T (" + sci(t_round) + ")";
  out.push_back(e);
}

// Orbital energy budget about a point-mass Earth:
//   E(t) - E(0) = int_0^t (a - g) . v dt,  E = v^2/2 - GM/r,
// a the recorded total acceleration, g the recorded Earth gravitation (so
// a - g is the third bodies' pull and the drag). The integral by Simpson on
// the records; returns the residual at the last record of the even span and
// the Simpson error estimate |S_h - S_2h| / 15 (from the same records at 2h).
struct Budget {
  double residual_J_kg = 0.0, simpson_error_J_kg = 0.0, energy_J_kg = 0.0, end_s = 0.0;
};
Budget energy_budget(const std::vector<Record>& rec, double gm) {
  std::size_t intervals = rec.size() - 1;
  intervals -= intervals % 4;  // Simpson at h and at 2h
  std::vector<double> power(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i)
    power[i] = (rec[i].a_EB_I_m_s2 - rec[i].g_EB_I_m_s2).dot(rec[i].v_EB_I_m_s);
  const double h = rec[1].t_s - rec[0].t_s;
  double s_h = 0.0, s_2h = 0.0;
  for (std::size_t i = 0; i + 2 <= intervals; i += 2) s_h += h / 3.0 * (power[i] + 4.0 * power[i + 1] + power[i + 2]);
  for (std::size_t i = 0; i + 4 <= intervals; i += 4)
    s_2h += 2.0 * h / 3.0 * (power[i] + 4.0 * power[i + 2] + power[i + 4]);
  Budget b;
  const double e0 = specific_energy(rec[0].r_EB_I_m, rec[0].v_EB_I_m_s, gm);
  const double e1 = specific_energy(rec[intervals].r_EB_I_m, rec[intervals].v_EB_I_m_s, gm);
  b.residual_J_kg = e1 - e0 - s_h;
  b.simpson_error_J_kg = std::abs(s_h - s_2h) / 15.0;
  b.energy_J_kg = std::abs(e0);
  b.end_s = rec[intervals].t_s;
  return b;
}

IndependentCheck energy_budget_check(const OrbitalDefinition& d, const std::vector<Record>& rec,
                                     const std::vector<Record>& fine, const Runs& runs, double duration_s) {
  const Budget b = energy_budget(rec, d.gm_m3_s2), b_fine = energy_budget(fine, d.gm_m3_s2);
  IndependentCheck c;
  c.name = "energy budget";
  c.quantity = "|E(t) - E(0) - int (a - g).v dt| at t = " + sci(b.end_s, 6) + " s (" +
               std::string(d.drag ? "drag" : "") + (d.drag && (d.sun_gravity || d.moon_gravity) ? " and " : "") +
               (d.sun_gravity || d.moon_gravity ? "Sun and Moon" : "") + " work, Simpson on the records)";
  c.unit = "J_kg";
  c.value = std::abs(b.residual_J_kg);
  // Simpson's estimate is asymptotic too: 10 x covers a ratio off by that much.
  const double quadrature = 10.0 * b.simpson_error_J_kg;
  const double integration = richardson_factor(runs.settings) * std::abs(b.residual_J_kg - b_fine.residual_J_kg);
  const double rounding = rounding_floor(runs.settings, duration_s, b.energy_J_kg);
  c.tolerance = quadrature + integration + rounding;
  c.tolerance_source = "10 x Simpson's |S_h - S_2h| / 15 (" + sci(quadrature) + ") + " + integration_words(runs.settings) +
                       " (" + sci(integration) + ") + n_steps eps |E| (" + sci(rounding) + ")";
  return c;
}

// The JEOD run of a case: the JEOD id ("9A") of "orbit-09A".
std::string jeod_run_id(const std::string& case_id) {
  std::string id = case_id.substr(case_id.find('-') + 1);
  if (id.size() > 1 && id[0] == '0') id.erase(0, 1);
  return id;
}

// GEM-T1 cases: JEOD's regression rows are GGM02C runs. The bound is the
// measured effect of the GEM-T1 - GGM02C field difference on the end state
// (GGM02C swapped in) plus the GGM02C comparison's own bound, 0.3 m
// (docs/orbital.md "JEOD 3B / 7A", tests/orbital/test_orbital_met.cpp).
struct FieldBound {
  const char* run;
  double position_m;
};
constexpr FieldBound kJeodFieldBounds[] = {{"3B", 6.8}, {"7A", 1.0}};
constexpr double kJeodStep_s = 0.03125;  // JEOD SIM_dyncomp's integration step

// Mean motion n [1/s] of the orbit through a record: velocity errors of an
// orbit are n times its position errors.
double mean_motion(const Record& r, double gm) {
  const double a = 1.0 / (2.0 / r.r_EB_I_m.norm() - r.v_EB_I_m_s.squaredNorm() / gm);
  return std::sqrt(gm / (a * a * a));
}

void jeod_checks(const Scenario& s, const JeodEndState& jeod, const Runs& runs, std::vector<IndependentCheck>& out) {
  const OrbitalDefinition& d = s.orbital();
  const std::string run_id = jeod_run_id(s.id);
  // The case as JEOD's regression run ran it.
  auto jd = std::make_shared<OrbitalDefinition>(d);
  std::string note = "as JEOD ran it:";
  double model_m = 0.0;
  std::string model_words;
  if (d.gravity == OrbitalGravity::InverseSquare) {
    jd->gm_m3_s2 = kJeodSphericalGm_m3_s2;
    note += " GM " + sci(kJeodSphericalGm_m3_s2, 10) + " m^3/s^2 (JEOD's, ORBITAL_CASES.md §6.2)";
    // JEOD's own error: the random walk of its rounding over N steps of
    // 0.03125 s (its RUN files), sqrt(N) eps |v| t. Its two-body rows sit
    // within 14 um of the closed form (§6.2), inside this bound.
    const double steps = jeod.time_s / kJeodStep_s;
    model_m = std::max(14e-6, std::sqrt(steps) * kEps * jeod.v_m_s.norm() * jeod.time_s);
    model_words = "JEOD's rounding over " + sci(steps, 7) + " steps, sqrt(N) eps |v| t (" + sci(model_m) +
                  " m; its two-body rows are within 14 um of the closed form, §6.2)";
  } else {
    const auto* fb = std::find_if(std::begin(kJeodFieldBounds), std::end(kJeodFieldBounds),
                                  [&](const FieldBound& b) { return run_id == b.run; });
    if (fb == std::end(kJeodFieldBounds)) return;  // no bound derived for this field case
    note += " GEM-T1 as the case defines it (JEOD's row is a GGM02C run)";
    model_m = fb->position_m;
    model_words = "GEM-T1 vs JEOD's GGM02C field, " + sci(model_m) + " m (docs/orbital.md, JEOD 3B / 7A)";
  }
  if (run_id == "6C") {
    // JEOD's 6C row is a 48 s burn, not the case's 93 s (ORBITAL_CASES.md §4, X r39).
    for (BodyPulse& p : jd->pulses) p.end_s = p.start_s + 48.0;
    note += ", the burn 48 s as in JEOD's RUN_6C";
  }
  Scenario js = s;
  js.kind = Orbital{jd};
  js.duration_s = jeod.time_s;
  const std::vector<Record> rec = records_of(runs.run_with(js, runs.settings).history, *jd);
  const std::vector<Record> fine = records_of(runs.run_with(js, refined_settings(runs.settings)).history, *jd);
  const Record& e = rec.back();
  const Record& f = fine.back();
  if (std::abs(e.t_s - jeod.time_s) > 1e-6) throw std::runtime_error("the JEOD comparison did not reach its time");
  const double k = richardson_factor(runs.settings);
  const double n = mean_motion(e, jd->gm_m3_s2);
  const std::string at = " at " + sci(jeod.time_s, 6) + " s";

  IndependentCheck p;
  p.name = "JEOD end state: position";
  p.quantity = "|r - r_JEOD|" + at;
  p.unit = "m";
  p.value = (e.r_EB_I_m - jeod.r_m).norm();
  const double p_int = k * (e.r_EB_I_m - f.r_EB_I_m).norm();
  p.tolerance = model_m + p_int;
  p.tolerance_source = model_words + " + " + integration_words(runs.settings) + " (" + sci(p_int) + " m)";
  p.note = note;
  out.push_back(p);

  IndependentCheck v;
  v.name = "JEOD end state: velocity";
  v.quantity = "|v - v_JEOD|" + at;
  v.unit = "m_s";
  v.value = (e.v_EB_I_m_s - jeod.v_m_s).norm();
  const double v_int = k * (e.v_EB_I_m_s - f.v_EB_I_m_s).norm();
  // Hill's equations: a relative orbit's velocity is at most 2n times its
  // position offset (n the mean motion).
  v.tolerance = 2.0 * n * model_m + v_int;
  v.tolerance_source = "2n x the position's model part (" + sci(2.0 * n * model_m) + " m/s, Hill's equations) + " +
                       integration_words(runs.settings) + " (" + sci(v_int) + " m/s)";
  v.note = note;
  out.push_back(v);

  // Attitude: where JEOD's rotation is the case's (no torque, or the same
  // torque pulses, and the same start): both integrate Euler's equations
  // from one state; JEOD's 0.03125 s RK4 error on these ~1e-3 rad/s
  // rotations is ~(w h)^4 w t ~ 1e-13 rad. 1e-6 rad (1e-9 rad/s) leaves room
  // for quaternion-normalisation differences (tests/orbital/test_orbital_met.cpp).
  // Not compared: 8A (a sphere in JEOD, the ISS here), the gravity-gradient
  // runs 10A/10C (JEOD starts them LVLH-held, the case at zero rate: §4).
  if (d.gravity_gradient_torque || run_id == "8A") return;
  IndependentCheck a;
  a.name = "JEOD end state: attitude";
  a.quantity = "rotation angle between R_BI and JEOD's" + at;
  a.unit = "rad";
  a.value = rotation_angle_rad(e.R_BI, jeod.R_BI);
  const double a_int = k * rotation_angle_rad(e.R_BI, f.R_BI);
  a.tolerance = 1e-6 + a_int;
  a.tolerance_source = "1e-6 rad (JEOD's step error ~1e-13 rad and normalisation) + " + integration_words(runs.settings) +
                       " (" + sci(a_int) + " rad)";
  a.note = note;
  out.push_back(a);
  IndependentCheck w;
  w.name = "JEOD end state: body rate";
  w.quantity = "|w_IB_B - w_JEOD|" + at;
  w.unit = "rad_s";
  w.value = (e.w_IB_B_rad_s - jeod.w_IB_B_rad_s).norm();
  const double w_int = k * (e.w_IB_B_rad_s - f.w_IB_B_rad_s).norm();
  w.tolerance = 1e-9 + w_int;
  w.tolerance_source = "1e-9 rad/s (as the attitude) + " + integration_words(runs.settings) + " (" + sci(w_int) + " rad/s)";
  w.note = note;
  out.push_back(w);
}

// Gravity-gradient libration in pitch (ORBITAL_CASES.md §1.9): a body with
// its x axis near the local vertical librates in the orbit plane with period
// T_orb / sqrt(3 k), k = (Izz - Ixx) / Iyy. Measured from the crossings of
// the LVLH pitch through 90 deg on records at most 10 s apart (crossings to
// ~0.1 s after linear interpolation): the run's own, or a re-run.
void libration_check(const Scenario& s, const Matrix3& J, const RunResult& run, const Runs& runs,
                     std::vector<IndependentCheck>& out) {
  const OrbitalDefinition& d = s.orbital();
  constexpr double kRecord_s = 10.0;
  const bool rerun = s.record_interval_s > kRecord_s;
  Scenario fine = s;
  fine.record_interval_s = kRecord_s;
  const std::vector<Record> rec = records_of(rerun ? runs.run_with(fine, runs.settings).history : run.history, d);
  std::vector<double> crossings;
  double amplitude_rad = 0.0;
  for (std::size_t i = 1; i < rec.size(); ++i) {
    const double d0 = rec[i - 1].pitch_BL_rad - M_PI / 2, d1 = rec[i].pitch_BL_rad - M_PI / 2;
    amplitude_rad = std::max(amplitude_rad, std::abs(d1));
    if (d0 * d1 < 0.0) crossings.push_back(rec[i - 1].t_s + d0 / (d0 - d1) * (rec[i].t_s - rec[i - 1].t_s));
  }
  if (crossings.size() < 5) return;
  const double gm = d.gm_m3_s2;
  const double a = 1.0 / (2.0 / d.r_EB_I_m.norm() - d.v_EB_I_m_s.squaredNorm() / gm);
  const double T_orb = 2.0 * M_PI * std::sqrt(a * a * a / gm);
  const double k = (J(2, 2) - J(0, 0)) / J(1, 1);
  const double T_pitch = T_orb / std::sqrt(3.0 * k);
  IndependentCheck c;
  c.name = "gravity-gradient libration period";
  c.quantity = "|T_measured - T_orb / sqrt(3k)| (pitch, " + std::to_string(crossings.size()) + " crossings, amplitude " +
               sci(amplitude_rad * 180.0 / M_PI) + " deg; analytic " + sci(T_pitch, 6) + " s)";
  c.unit = "s";
  c.value = std::abs(2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1) - T_pitch);
  // Linear theory: the period lengthens by ~amp^2/16 at finite amplitude;
  // the eccentricity and roll/yaw coupling perturb it at the same level for
  // e < 0.002 and amplitudes of a few degrees. 0.5 % bounds both there.
  c.tolerance = 5e-3 * T_pitch;
  c.tolerance_source = "0.5 % of the analytic period (finite amplitude ~amp^2/16, eccentricity, roll/yaw coupling)";
  if (rerun) c.note = "re-run recorded every 10 s";
  out.push_back(c);
}

// Case 1: the logged constants are the definition's, identical at the first
// and last record; the derived ones by their formulas from a and f (within
// 4 ulp: another order of operations).
void constants_check(const OrbitalDefinition& d, const TimeHistory& h, std::vector<IndependentCheck>& out) {
  if (d.log_constants.empty() || h.rows() == 0) return;
  const double f = 1.0 / d.inverse_flattening;
  const double e2 = f * (2.0 - f);
  const std::map<std::string, double> expected = {
      {"gm_m3_s2", d.gm_m3_s2},
      {"equatorial_radius_m", d.equatorial_radius_m},
      {"gravity_radius_m", d.equatorial_radius_m},
      {"inverse_flattening", d.inverse_flattening},
      {"flattening", f},
      {"earth_rotation_rate_rad_s", d.earth_rotation_rate_rad_s},
      {"sun_gm_m3_s2", d.sun_gm_m3_s2},
      {"moon_gm_m3_s2", d.moon_gm_m3_s2},
      {"polar_radius_m", d.equatorial_radius_m * (1.0 - f)},
      {"eccentricity_squared", e2},
      {"eccentricity", std::sqrt(e2)}};
  double worst = 0.0;
  std::string worst_name = "-";
  for (const std::string& name : d.log_constants) {
    const long k = h.find(name);
    const auto it = expected.find(name);
    if (k < 0 || it == expected.end()) {
      worst = std::numeric_limits<double>::infinity();
      worst_name = name + " (not recorded)";
      break;
    }
    const std::vector<double>& c = h.columns[static_cast<std::size_t>(k)];
    const double rel = std::max(std::abs(c.front() - it->second), std::abs(c.back() - c.front())) /
                       std::abs(it->second) / kEps;
    if (rel > worst) {
      worst = rel;
      worst_name = name;
    }
  }
  IndependentCheck c;
  c.name = "logged planetary constants";
  c.quantity = "max over " + std::to_string(d.log_constants.size()) +
               " constants of |logged - defined| and |last - first|, in ulp (worst: " + worst_name + ")";
  c.unit = "ulp";
  c.value = worst;
  c.tolerance = 4.0;
  c.tolerance_source = "4 ulp: the derived constants (polar radius, e, e^2, f) by another order of operations";
  out.push_back(c);
}

// 6C-like burns: a single force pulse along the orbit normal. Independent
// estimate: the same dv = F t / m as an impulse along the initial h at
// mid-burn on the Kepler orbit. A burn spanning an arc phi differs from the
// impulse by ~phi^2/24 of the plane change; the tolerance says it.
void plane_change_check(const OrbitalDefinition& d, double mass_kg, const std::vector<Record>& rec,
                        std::vector<IndependentCheck>& out) {
  const std::vector<BodyPulse> burns = pulses_of(d, BodyPulse::Kind::Force);
  if (burns.size() != 1 || rec.size() < 2) return;
  const BodyPulse& b = burns.front();
  const Vector3 h0 = d.r_EB_I_m.cross(d.v_EB_I_m_s).normalized();
  const Vector3 dir_I = rec.front().R_BI.transpose() * b.vector_B.normalized();
  if (std::abs(dir_I.dot(h0)) < 0.99 || rec.back().t_s <= b.end_s) return;
  const double t_mid = 0.5 * (b.start_s + b.end_s);
  const TwoBodyState mid = kepler_propagate(d.r_EB_I_m, d.v_EB_I_m_s, d.gm_m3_s2, t_mid);
  const double dv = b.vector_B.norm() * (b.end_s - b.start_s) / mass_kg;
  const double i0 = inclination_rad(d.r_EB_I_m, d.v_EB_I_m_s);
  const double i_impulse = inclination_rad(mid.r_m, mid.v_m_s + dv * dir_I);
  const double i_run = inclination_rad(rec.back().r_EB_I_m, rec.back().v_EB_I_m_s);
  const double arc_rad = mean_motion(rec.front(), d.gm_m3_s2) * (b.end_s - b.start_s);
  IndependentCheck c;
  c.name = "plane change: impulsive estimate";
  c.quantity = "|i_end - i_impulse| (inclination " + sci(i0 * 180 / M_PI, 5) + " -> " + sci(i_run * 180 / M_PI, 5) +
               " deg; impulse " + sci(i_impulse * 180 / M_PI, 5) + " deg)";
  c.unit = "deg";
  c.value = std::abs(i_run - i_impulse) * 180.0 / M_PI;
  // phi^2 / 24 of the change, times 10 for the orbit's change during the burn.
  c.tolerance = 10.0 * arc_rad * arc_rad / 24.0 * std::abs(i_impulse - i0) * 180.0 / M_PI;
  c.tolerance_source = "10 x the finite-burn term phi^2/24 of the plane change (phi = " + sci(arc_rad * 180 / M_PI) +
                       " deg of arc during the burn)";
  out.push_back(c);
}

}  // namespace

namespace {
RunSettings resolved(const Scenario& scenario, RunSettings s) {
  if (s.step_from_scenario) s.step_s = scenario.default_step_s;
  s.step_from_scenario = false;
  return s;
}
}  // namespace

CaseChecks check_orbital_case(const Scenario& scenario, const RunResult& run, const RunSettings& settings,
                              const fs::path& data_dir) {
  if (!std::holds_alternative<Orbital>(scenario.kind))
    throw std::invalid_argument(scenario.id + ": the independent checks are for orbital cases");
  RunResult refined_run = run_scenario(scenario, refined_settings(resolved(scenario, settings)), data_dir);
  return check_orbital_case(scenario, run, refined_run, settings, data_dir);
}

CaseChecks check_orbital_case(const Scenario& scenario, const RunResult& run, const RunResult& refined_run,
                              const RunSettings& settings, const fs::path& data_dir) {
  if (!std::holds_alternative<Orbital>(scenario.kind))
    throw std::invalid_argument(scenario.id + ": the independent checks are for orbital cases");
  const OrbitalDefinition& d = scenario.orbital();
  CaseChecks out;
  out.case_id = scenario.id;
  const Runs runs{resolved(scenario, settings), data_dir};

  bool translation = false, rotation = false, third_bodies = false, drag = false, burns = false, torques = false,
       gradient = false, field = false;
  try {
    if (!run.ok) throw std::runtime_error("the run failed: " + run.status);
    const std::vector<Record> rec = records_of(run.history, d);
    if (rec.size() < 2) throw std::runtime_error("fewer than two records");
    if (!refined_run.ok) throw std::runtime_error("the refined run failed: " + refined_run.status);
    const std::vector<Record> fine = records_of(refined_run.history, d);
    const OrbitalModels models = load_orbital_models(scenario, data_dir);
    const Matrix3& J = models.mass.inertia_B_kg_m2;
    const double duration_s = rec.back().t_s - rec.front().t_s;

    constants_check(d, run.history, out.checks);
    if (point_mass_translation(d)) {
      out.checks.push_back(kepler_check(d, rec, fine, runs, duration_s));
      translation = true;
    }
    if (!d.gravity_gradient_torque) {
      torque_free_checks(d, J, rec, fine, runs, duration_s, out.checks);
      rotation = true;
    }
    if (d.gravity == OrbitalGravity::InverseSquare && (d.drag || d.sun_gravity || d.moon_gravity) &&
        pulses_of(d, BodyPulse::Kind::Force).empty() && rec.size() >= 5) {
      out.checks.push_back(energy_budget_check(d, rec, fine, runs, duration_s));
      translation = third_bodies = drag = true;
    }
    const std::size_t before = out.checks.size();
    plane_change_check(d, models.mass.mass_kg, rec, out.checks);
    burns = out.checks.size() > before;
    // The linear libration theory: circular orbit, x axis near the vertical.
    if (d.gravity_gradient_torque && d.gravity == OrbitalGravity::InverseSquare && d.pulses.empty() &&
        eccentricity(d.r_EB_I_m, d.v_EB_I_m_s, d.gm_m3_s2) < 2e-3 &&
        std::abs(rec.front().pitch_BL_rad - M_PI / 2) < 10.0 * M_PI / 180.0) {
      const std::size_t n = out.checks.size();
      libration_check(scenario, J, run, runs, out.checks);
      gradient = out.checks.size() > n;
    }
    const auto jeod = read_jeod_end_states(data_dir);
    if (const auto it = jeod.find(jeod_run_id(scenario.id)); it != jeod.end()) {
      for (const JeodEndState& row : it->second) {
        if (row.time_s <= 0.0 || row.time_s > scenario.duration_s) continue;
        const std::size_t n = out.checks.size();
        jeod_checks(scenario, row, runs, out.checks);
        // Position and velocity cover what moves the orbit; the rotational
        // effects only where the attitude and rate were compared too.
        if (out.checks.size() > n) translation = third_bodies = drag = burns = field = true;
        if (out.checks.size() > n + 2) rotation = torques = gradient = true;
      }
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  // What the checks above leave unexercised, by the case's effects.
  auto unchecked = [&](bool present, bool checked, const char* words) {
    if (present && !checked) out.unchecked_effects.emplace_back(words);
  };
  unchecked(d.gravity == OrbitalGravity::SphericalHarmonics, field, "the orbit in the spherical-harmonic field");
  unchecked(d.sun_gravity || d.moon_gravity, third_bodies, "the Sun and Moon");
  unchecked(d.drag, drag, "the drag");
  unchecked(!pulses_of(d, BodyPulse::Kind::Force).empty(), burns, "the force pulses themselves");
  unchecked(!pulses_of(d, BodyPulse::Kind::Torque).empty(), torques, "the torque pulses themselves");
  unchecked(d.gravity_gradient_torque, gradient, "the rotation under the gravity-gradient torque");
  unchecked(!d.gravity_gradient_torque, rotation, "the rotation");
  unchecked(d.gravity != OrbitalGravity::SphericalHarmonics, translation, "the orbit");
  return out;
}

void print_independent_checks(std::ostream& out, const std::vector<CaseChecks>& cases) {
  if (cases.empty()) return;
  out << "Independent checks (orbital cases have no published NESC time histories; docs/comparison.md):\n"
      << "  value = the measured deviation, tol = its tolerance (the line under each says what makes it up)\n";
  std::size_t wname = 5;
  for (const CaseChecks& c : cases)
    for (const IndependentCheck& k : c.checks) wname = std::max(wname, k.name.size());
  char buf[512];
  for (const CaseChecks& c : cases) {
    out << "Case " << c.case_id << ": ";
    if (!c.error.empty()) out << "ERROR " << c.error << "; ";
    out << c.checks.size() << " check(s), " << c.failed() << " failed\n";
    for (const IndependentCheck& k : c.checks) {
      std::snprintf(buf, sizeof buf, "  %-*s  value %11.3e  tol %11.3e %-6s %s\n", static_cast<int>(wname), k.name.c_str(),
                    k.value, k.tolerance, k.unit.c_str(), k.passed() ? "pass" : "FAIL");
      out << buf << "    " << k.quantity << "; tol: " << k.tolerance_source << "\n";
      if (!k.note.empty()) out << "    run " << k.note << "\n";
    }
    if (!c.unchecked_effects.empty()) {
      out << "  not checked here:";
      for (std::size_t i = 0; i < c.unchecked_effects.size(); ++i)
        out << (i ? "," : "") << " " << c.unchecked_effects[i];
      out << "\n";
    }
  }
  out << "\n";
}


void write_independent_checks_csv(std::ostream& out, const std::vector<CaseChecks>& cases) {
  out << "case,check,quantity,value,tolerance,unit,verdict,tolerance_source,note\n";
  char num[64];
  auto number = [&](double v) {
    std::snprintf(num, sizeof num, "%.17g", v);
    return std::string(num);
  };
  for (const CaseChecks& c : cases) {
    if (!c.error.empty()) out << c.case_id << ",error," << io::csv_field(c.error) << ",,,,error,,\n";
    for (const IndependentCheck& k : c.checks)
      out << c.case_id << "," << io::csv_field(k.name) << "," << io::csv_field(k.quantity) << "," << number(k.value) << ","
          << number(k.tolerance) << "," << k.unit << "," << (k.passed() ? "pass" : "fail") << ","
          << io::csv_field(k.tolerance_source) << "," << io::csv_field(k.note) << "\n";
    for (const std::string& e : c.unchecked_effects) out << c.case_id << ",not checked," << io::csv_field(e) << ",,,,,,\n";
  }
}

}  // namespace sixdof::reference
