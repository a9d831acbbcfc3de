#include "core/scenario/rocket_flight.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/scenario/choice_names.hpp"
#include "core/recording/signals.hpp"

namespace sixdof {

const char* inertia_rate_term_name(InertiaRateTerm k) {
  switch (k) {
    case InertiaRateTerm::Omitted: return "omitted";
    case InertiaRateTerm::Half: return "half";
    case InertiaRateTerm::Full: return "full";
  }
  return "?";
}

std::string inertia_rate_term_names() { return choice_names(kInertiaRateTerms, inertia_rate_term_name); }

InertiaRateTerm inertia_rate_term_from_name(std::string_view name) {
  for (InertiaRateTerm k : kInertiaRateTerms)
    if (name == inertia_rate_term_name(k)) return k;
  throw std::invalid_argument("inertia-rate term '" + std::string(name) + "': expected " + inertia_rate_term_names());
}
namespace {

// The rocket as loaded must fly the scenario's thrust and mass flow: thrust
// and Isp are set from the scenario (load_two_stage_rocket), the mass-flow g0
// is the propulsion model's own, copied into the scenario for its reader.
// (The propellant masses are the inertia model's, dispersible there; the
// case file's copy of them is checked against the model by the tests.)
// 1e-12 relative allows only rounding.
void check_same(const char* what, double scenario_value, double model_value, const std::string& file) {
  if (!(std::abs(scenario_value - model_value) <= 1e-12 * std::abs(model_value))) {
    std::ostringstream m;
    m << file << ": " << what << " = " << model_value << " in the model, but the scenario says " << scenario_value;
    throw std::runtime_error(m.str());
  }
}

}  // namespace

RocketFlight::RocketFlight(const Scenario& scenario, const TwoStageRocket& rocket, const RunSettings& settings,
                           const RocketOptions& options)
    : scenario_(scenario),
      def_(scenario.rocket()),
      rocket_(rocket),
      options_(options),
      gravity_(gravity_field(scenario, settings)),
      atmosphere_(settings.atmosphere.with_perturbation(scenario.atmosphere_perturbation)),
      ws_(rocket.make_workspace()) {
  const std::string prop_file = def_.propulsion_model;
  const PropulsionOutput p1 = rocket_.propulsion(true, false, ws_);
  const PropulsionOutput p2 = rocket_.propulsion(false, true, ws_);
  check_same("stage-1 thrust [N]", def_.stage1.thrust_N, p1.thrust_N, prop_file);
  check_same("stage-2 thrust [N]", def_.stage2.thrust_N, p2.thrust_N, prop_file);
  check_same("stage-1 mass flow [kg/s]", def_.stage1.thrust_N / (def_.stage1.isp_s * def_.g0_for_mass_flow_m_s2),
             p1.mass_flow_kg_s, prop_file);
  check_same("stage-2 mass flow [kg/s]", def_.stage2.thrust_N / (def_.stage2.isp_s * def_.g0_for_mass_flow_m_s2),
             p2.mass_flow_kg_s, prop_file);
  const double c1 = rocket_.capacity_kg(1), c2 = rocket_.capacity_kg(2);
  const double shift = options_.event_shift_s;
  events_[0] = def_.stage1_ignition_time_s + shift;
  events_[1] = events_[0] + c1 / p1.mass_flow_kg_s;
  events_[2] = events_[1] + def_.coast_after_stage1_burnout_s;
  events_[3] = events_[2] + c2 / p2.mass_flow_kg_s;
  dJ_dused1_ = (rocket_.mass_properties(false, c1, 0.0, ws_).inertia_B_kg_m2 -
                rocket_.mass_properties(false, 0.0, 0.0, ws_).inertia_B_kg_m2) / c1;
  dJ_dused2_ = (rocket_.mass_properties(true, c1, c2, ws_).inertia_B_kg_m2 -
                rocket_.mass_properties(true, c1, 0.0, ws_).inertia_B_kg_m2) / c2;
}

RocketFlight::State RocketFlight::initial_state() const {
  State x = State::Zero();
  x.head<13>() = initial_state_of(scenario_);  // propellant used: 0
  return x;
}

double RocketFlight::next_event_after(double t) const {
  for (int k = passed_; k < 4; ++k)
    if (events_[k] > t) return events_[k];
  return std::numeric_limits<double>::infinity();
}

void RocketFlight::apply_event(double t, State& x) {
  while (passed_ < 4 && events_[passed_] <= t) {
    switch (passed_) {
      case 0: firing1_ = true; break;
      case 1:
        firing1_ = false;
        x(13) = rocket_.capacity_kg(1);  // removes the rounding of the integrated flow
        break;
      case 2: {
        // Drop stage 1: the state moves to the CM of what remains.
        const double aft_before = rocket_.cm_aft_of_nose_m(false, x(13), x(14), ws_);
        const double aft_after = rocket_.cm_aft_of_nose_m(true, x(13), x(14), ws_);
        const Vector3 dr_B(aft_before - aft_after, 0.0, 0.0);  // body x is forward, "aft" positive backward
        const Matrix3 R_IB = Quaternion(x(6), x(7), x(8), x(9)).normalized().toRotationMatrix();
        const Vector3 w_IB_B = x.segment<3>(10);
        x.segment<3>(0) += R_IB * dr_B;
        x.segment<3>(3) += R_IB * w_IB_B.cross(dr_B);
        staged_ = true;
        firing2_ = true;
        break;
      }
      case 3:
        firing2_ = false;
        x(14) = rocket_.capacity_kg(2);
        break;
    }
    ++passed_;
  }
}

void RocketFlight::evaluate(double t, const State& x, Observation& o, State* dxdt) {
  const State13 x13 = x.head<13>();
  observe_environment(scenario_.earth, gravity_, atmosphere_, scenario_.wind, t, x13, o);
  const MassProperties mp = rocket_.mass_properties(staged_, x(13), x(14), ws_);
  const PropulsionOutput prop = rocket_.propulsion(firing1_, firing2_, ws_);
  o.aero_Mrc = rocket_.aero(o.air, ws_);
  // M_cm = M_mrc + r_(cm->mrc) x F = M_mrc - r_(mrc->cm) x F
  o.aero_moment_Cm_B_Nm = o.aero_Mrc.moment_Mrc_B_Nm - mp.r_MrcToCm_B_m.cross(o.aero_Mrc.force_B_N);
  if (options_.moment_transfer == MomentTransfer::None) o.aero_moment_Cm_B_Nm = o.aero_Mrc.moment_Mrc_B_Nm;
  if (options_.moment_transfer == MomentTransfer::ReversedArm)
    o.aero_moment_Cm_B_Nm = o.aero_Mrc.moment_Mrc_B_Nm + mp.r_MrcToCm_B_m.cross(o.aero_Mrc.force_B_N);
  const Vector3 force_B = o.aero_Mrc.force_B_N + Vector3(prop.thrust_N, 0.0, 0.0);
  o.a_EB_I = o.g_I + o.R_BI.transpose() * force_B / mp.mass_kg;
  if (!dxdt) return;
  Vector3 moment_B = o.aero_moment_Cm_B_Nm;
  if (options_.inertia_rate != InertiaRateTerm::Omitted) {
    const double k = options_.inertia_rate == InertiaRateTerm::Full ? 1.0 : 0.5;
    Matrix3 J_dot = Matrix3::Zero();
    if (firing1_) J_dot = dJ_dused1_ * prop.mass_flow_kg_s;
    if (firing2_) J_dot = dJ_dused2_ * prop.mass_flow_kg_s;
    moment_B -= k * (J_dot * o.w_IB_B);
  }
  const Matrix3& J = mp.inertia_B_kg_m2;
  const State13 d13 = rigid_body_derivative(x13, o.a_EB_I, moment_B, J, J.inverse());
  dxdt->head<13>() = d13;
  (*dxdt)(13) = firing1_ ? prop.mass_flow_kg_s : 0.0;
  (*dxdt)(14) = firing2_ ? prop.mass_flow_kg_s : 0.0;
}

void RocketFlight::operator()(double t, const State& x, State& dxdt) {
  Observation o;
  evaluate(t, x, o, &dxdt);
}

Observation RocketFlight::observe(double t, const State& x) {
  Observation o;
  evaluate(t, x, o, nullptr);
  return o;
}

void RocketFlight::record(TimeHistory& h, double t, const State& x) { record_nesc_atmospheric(h, observe(t, x)); }

TwoStageRocket load_two_stage_rocket(const Scenario& scenario, const std::filesystem::path& data_dir,
                                     bool stop_outside_tables) {
  const RocketDefinition& def = scenario.rocket();
  const std::filesystem::path models = data_dir / "models";
  TwoStageRocket::Overrides prop = {{kRocketScenarioBoundPropVars[0], def.stage1.thrust_N},
                                    {kRocketScenarioBoundPropVars[1], def.stage2.thrust_N},
                                    {kRocketScenarioBoundPropVars[2], def.stage1.isp_s},
                                    {kRocketScenarioBoundPropVars[3], def.stage2.isp_s}};
  prop.insert(prop.end(), scenario.overrides.propulsion.begin(), scenario.overrides.propulsion.end());
  return TwoStageRocket::load(models / scenario.aero_model, models / scenario.inertia_model,
                              models / def.propulsion_model, stop_outside_tables, scenario.overrides.aero,
                              scenario.overrides.inertia, prop);
}

RunResult simulate_rocket(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir,
                          const RocketOptions& options) {
  const TwoStageRocket rocket = load_two_stage_rocket(scenario, data_dir, settings.stop_outside_tables);
  RocketFlight flight(scenario, rocket, settings, options);
  return run_flight(flight, scenario.duration_s, scenario.record_interval_s, settings,
                    make_nesc_atmospheric_history());
}

}  // namespace sixdof
