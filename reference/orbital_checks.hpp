// Verdicts for the orbital cases, whose NESC time histories are not public:
// each case's run is judged against what can be known independently of
// sixdof's models (the two-body closed form, the invariants of torque-free
// rotation, the energy budget, the gravity-gradient libration period, the
// SIW design figures, the JEOD regression end states). Every check carries
// its tolerance and where that comes from (docs/comparison.md, "Independent
// checks of the orbital cases").
//
// The part of a tolerance that is sixdof's own integration error is not a
// fixed number: it is the Richardson estimate from a second run of the case
// at half the step (fixed-step integrators) or with tolerances scaled by
// 2^-p (error-controlled ones), for whatever integrator and step the check
// ran with. A model error does not shrink with the step and so fails.
#pragma once
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "core/math/types.hpp"
#include "core/scenario/scenario.hpp"

namespace sixdof::reference {

struct IndependentCheck {
  std::string name;              // "Kepler closed form", "JEOD end state: position", ...
  std::string quantity;          // what `value` measures, in words
  std::string unit;              // of value and tolerance ("m", "rad", "J_kg", ...)
  double value = 0.0;            // the measured deviation (>= 0)
  double tolerance = 0.0;        // pass when value <= tolerance (NaN fails)
  std::string tolerance_source;  // how the tolerance is made up
  std::string note;              // how the check ran, if not as the case is defined
  bool passed() const { return value <= tolerance; }
};

struct CaseChecks {
  std::string case_id;
  std::vector<IndependentCheck> checks;
  // The case's effects that no check here exercises (e.g. "the GEM-T1
  // field"), in words; empty when every effect is checked.
  std::vector<std::string> unchecked_effects;
  std::string error;  // a check's own run failed or its data is unreadable
  std::size_t failed() const;
};

// A JEOD regression row (ORBITAL_CASES.md §6.1): J2000 state, body rate, DCM.
struct JeodEndState {
  double time_s = 0.0;
  Vector3 r_m, v_m_s, w_IB_B_rad_s;
  Matrix3 R_BI;  // inertial -> body
};
// <data>/orbital/jeod_SIM_dyncomp_val_states.csv by JEOD run id ("9A") and time.
// std::runtime_error naming the file for a missing or malformed file.
std::map<std::string, std::vector<JeodEndState>> read_jeod_end_states(const std::filesystem::path& data_dir);

// JEOD's GM for its spherical-gravity regression runs (ORBITAL_CASES.md §6.2:
// the fit that reproduces them to 3.6 um / 14 um), m^3/s^2.
constexpr double kJeodSphericalGm_m3_s2 = 3.986004415e14;

// The settings whose integration error is 2^-p of `settings`' (p the
// integrator's order): half the step, or for an error-controlled method the
// tolerances scaled by 2^-p (its error is proportional to the tolerance).
// The step must be resolved (step_from_scenario false).
RunSettings refined_settings(const RunSettings& settings);

// The checks of an orbital case on `run`, its result with `settings`.
// Re-runs the case (refined step, JEOD's set-up, a finer record) as the
// checks need. The scenario must be orbital (std::invalid_argument).
CaseChecks check_orbital_case(const Scenario& scenario, const RunResult& run, const RunSettings& settings,
                              const std::filesystem::path& data_dir);
// The same with the refined run given: the case's result with
// refined_settings(settings) (resolved), from the same models as `run`.
CaseChecks check_orbital_case(const Scenario& scenario, const RunResult& run, const RunResult& refined_run,
                              const RunSettings& settings, const std::filesystem::path& data_dir);

// The terminal table (one line per check, the tolerance's source under it)
// and the CSV (case,check,quantity,value,tolerance,unit,verdict,
// tolerance_source,note; one row per check, one per unchecked effect).
void print_independent_checks(std::ostream& out, const std::vector<CaseChecks>& cases);
void write_independent_checks_csv(std::ostream& out, const std::vector<CaseChecks>& cases);

}  // namespace sixdof::reference
