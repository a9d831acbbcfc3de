#include "core/scenario/aircraft_flight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <sstream>
#include <string>

#include "core/math/units.hpp"
#include "core/recording/signals.hpp"

namespace sixdof {

AircraftModel load_aircraft_model(const Scenario& scenario, const std::filesystem::path& data_dir,
                                  const std::vector<std::pair<std::string, double>>& control_law_overrides,
                                  bool stop_outside_tables) {
  const AircraftDefinition& def = scenario.aircraft();
  const std::filesystem::path models = data_dir / "models";
  AircraftModelFiles f;
  f.aero = models / def.aero_model;
  f.propulsion = models / def.propulsion_model;
  f.inertia = models / def.inertia_model;
  f.control_law = models / (def.control_law == ControlLaw::Control ? def.control_model : def.gnc_model);
  f.cg_percent_mac = def.cg_percent_mac;
  f.aero_overrides = scenario.overrides.aero;
  f.propulsion_overrides = scenario.overrides.propulsion;
  f.inertia_overrides = scenario.overrides.inertia;
  // The scenario's own first, then the caller's (the design references from the trim).
  f.control_law_overrides = scenario.overrides.control;
  f.control_law_overrides.insert(f.control_law_overrides.end(), control_law_overrides.begin(), control_law_overrides.end());
  f.stop_outside_tables = stop_outside_tables;
  return AircraftModel::load(f);
}

AircraftFlight::AircraftFlight(const Scenario& scenario, const AircraftModel& model, const RunSettings& settings)
    : scenario_(scenario),
      def_(scenario.aircraft()),
      model_(model),
      atmosphere_(settings.atmosphere.with_perturbation(scenario.atmosphere_perturbation)),
      ws_(model.make_workspace()) {
  const bool single_step = integrator_info(settings.integrator).holds_sampled_inputs;
  if (settings.control_frame_s != 0.0) {
    const double steps = settings.control_frame_s / settings.step_s;
    if (settings.control_law_continuous || !single_step || !(settings.control_frame_s > 0.0) ||
        !std::isfinite(settings.control_frame_s) || steps < 1.0 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-9 * steps) {
      std::ostringstream m;
      m << "control frame " << settings.control_frame_s << " s: needs a sampled control law, a fixed-step single-step "
        << "integrator (euler, rk2, rk3, rk4) and a whole number of integration steps (" << settings.step_s << " s)";
      throw std::invalid_argument(m.str());
    }
    control_frame_s_ = settings.control_frame_s;
  } else if (!settings.control_law_continuous && single_step) {
    control_frame_s_ = settings.step_s;
  }
  gravity_ = gravity_field(scenario, settings);
  // Equivalent airspeed is referred to the sea-level density of the atmosphere
  // model in use (its constant set), not of a dispersed day's air.
  rho_sea_level_kg_m3_ = settings.atmosphere.at(0.0).density_kg_m3;
  inertia_inv_B_ = model.mass().inertia_B_kg_m2.inverse();
  if (scenario.given_initial)
    use_given_trim(*scenario.given_initial, settings.trim_definition);
  else
    solve_trim(settings.trim_definition);

  // Control-law inputs after the trim.
  const AutopilotSettings& ap = def_.autopilot;
  inputs_ = ControlInputs{};
  inputs_.trim_throttle_frac = trim_.throttle_frac;
  inputs_.trim_long_frac = trim_.long_stick_frac;
  inputs_.sas_on = ap.stability_augmentation_on;
  inputs_.autopilot_on = ap.autopilot_on;
  inputs_.altitude_command_m = ap.altitude_command_m;
  inputs_.eas_command_m_s = ap.eas_command_from_trim ? trim_.eas_m_s : 0.0;
  inputs_.base_course_rad = ap.true_base_course_rad;
  inputs_.lateral_deviation_m = ap.lateral_deviation_m;
  inputs_.select_circumnavigator = ap.select_circumnavigator;

  // Timed inputs as edges: every discontinuity is an event the run loop lands on.
  using K = AircraftEvent::Kind;
  using Op = Edge::Op;
  for (const AircraftEvent& e : def_.events) {
    const double t = e.time_s, a = e.value_1, h = e.value_2;
    auto doublet = [&](Op op) {
      edges_.push_back({t, op, a});
      edges_.push_back({t + h, op, -2.0 * a});
      edges_.push_back({t + 2.0 * h, op, a});
    };
    switch (e.kind) {
      case K::AltitudeCommandStep: edges_.push_back({t, Op::AddAltitudeCmd, a}); break;
      case K::EasCommandStep: edges_.push_back({t, Op::AddEasCmd, a}); break;
      case K::CourseCommandStep: edges_.push_back({t, Op::AddCourseCmd, a}); break;
      case K::LateralCourseOffset: edges_.push_back({t, Op::LateralOffset, a}); break;
      case K::ThrottlePulse:
        edges_.push_back({t, Op::AddThrottle, a});
        edges_.push_back({t + h, Op::AddThrottle, -a});
        break;
      case K::LongStickDoublet: doublet(Op::AddLongStick); break;
      case K::PedalDoublet: doublet(Op::AddPedal); break;
      case K::LatStickDoublet: doublet(Op::AddLatStick); break;
      case K::AutopilotEngage: edges_.push_back({t, Op::EngageAutopilot, a}); break;
    }
  }
  std::stable_sort(edges_.begin(), edges_.end(), [](const Edge& x, const Edge& y) { return x.t_s < y.t_s; });
}

AircraftFeedback AircraftFlight::feedback(double t, const State13& x, Observation& o) const {
  observe_environment(scenario_.earth, gravity_, atmosphere_, scenario_.wind, t, x, o);
  return feedback_from(o);
}

AircraftFeedback AircraftFlight::feedback_from(const Observation& o) const {
  AircraftFeedback fb;
  fb.air = o.air;
  fb.eas_m_s = o.air.tas_m_s * std::sqrt(o.air_state.density_kg_m3 / rho_sea_level_kg_m3_);
  fb.position = o.position;
  fb.attitude_BN = euler321_from_dcm(o.R_BN);
  // The SAS gets the body rate the aero model gets, relative to the air mass
  // (= the Earth here). Of the three candidates (w_IB, w_EB, w_NB) it is the
  // one the SIM 5 data fit: SIM 5's case 13.x t0 aero force equals the
  // unaugmented trim (its SAS sees no pitch rate of the inertial -0.0039 deg/s)
  // while w_NB (rate w.r.t. local level) breaks the turning flight of case 15.
  fb.w_sas_B = o.air.w_air_B_rad_s;
  return fb;
}

void AircraftFlight::derive(double t, const State13& x, const ControlInputs& in, State13& xdot, Observation& o,
                            const ControlOutputs* held) {
  const AircraftFeedback fb = feedback(t, x, o);
  last_control_ = held ? *held : model_.control(in, fb, ws_);
  const AircraftLoads loads = model_.loads(last_control_, fb, ws_);
  const MassProperties& mp = model_.mass();
  const Vector3& r = mp.r_MrcToCm_B_m;
  o.aero_Mrc.force_B_N = loads.aero_force_B_N;
  o.aero_Mrc.moment_Mrc_B_Nm = loads.aero_moment_Mrc_B_Nm;
  // M_cm = M_mrc + r_(cm->mrc) x F = M_mrc - r_(mrc->cm) x F
  o.aero_moment_Cm_B_Nm = loads.aero_moment_Mrc_B_Nm - r.cross(loads.aero_force_B_N);
  const Vector3 force_B = loads.aero_force_B_N + loads.thrust_force_B_N;
  const Vector3 moment_Cm_B = loads.aero_moment_Mrc_B_Nm + loads.thrust_moment_Mrc_B_Nm - r.cross(force_B);
  o.a_EB_I = o.g_I + o.R_BI.transpose() * force_B / mp.mass_kg;
  xdot = rigid_body_derivative(x, o.a_EB_I, moment_Cm_B, mp.inertia_B_kg_m2, inertia_inv_B_);
}

void AircraftFlight::solve_trim(TrimDefinition definition) {
  const TrimCondition& tc = def_.trim;
  const EarthModel& earth = scenario_.earth;
  // Wings level, flight-path angle 0, no sideslip: the air-relative velocity is
  // horizontal along the heading; the Earth-relative one adds the wind.
  const Vector3 v_EB_N = tc.true_airspeed_m_s * Vector3(std::cos(tc.heading_rad), std::sin(tc.heading_rad), 0.0) +
                         scenario_.wind.velocity_N(tc.position.h_m);
  ControlInputs in;  // SAS and autopilot off, pilot controls 0 (README-F16: trim the trimmedPilotControl_* inputs)
  State13 x, xdot;
  Observation o;
  auto state_for = [&](const Vector3& u) {
    return level_flight_state(earth, tc.position, v_EB_N, EulerAngles{tc.roll_rad, u[0], tc.heading_rad}, definition);
  };
  auto residual6 = [&](const Vector3& u) {
    x = state_for(u);
    in.trim_throttle_frac = u[1];
    in.trim_long_frac = u[2];
    derive(0.0, x, in, xdot, o);
    return level_flight_residual(earth, x, xdot);
  };
  auto residual3 = [&](const Vector3& u) {
    const LevelFlightResidual r = residual6(u);
    return Vector3(r.dv_B_m_s2.x(), r.dv_B_m_s2.z(), r.dw_B_rad_s2.y());
  };
  // Tolerances: 1e-9 m/s^2 is 1e-10 g, a pitch error of ~1e-10 rad (6e-9 deg),
  // far below the 0.001 deg to which the SIMs' trims are compared, and ~1e5
  // times the double rounding of a 10 m/s^2 sum. 1e-10 rad/s^2 of pitch
  // acceleration is a moment of ~8e-6 N m on the F-16 (Iyy 7.6e4 kg m^2).
  trim_.tolerance = Vector3(1e-9, 1e-9, 1e-10);
  // Central-difference steps: small against the unknowns' scales (rad, fractions),
  // large against rounding (1e-7 * ~1e1 derivative >> 1e-15).
  const Vector3 fd_step(1e-7, 1e-7, 1e-7);
  const Vector3 u0(tc.initial_guess_alpha_rad, tc.initial_guess_throttle_frac, tc.initial_guess_long_stick_frac);
  // Bounds: pitch within +-80 deg; the trim controls within the ranges of the
  // control-law inputs (README-F16 Table 7: throttle 0..1, stick -1..+1).
  const Vector3 lower(-80.0 * units::kDegToRad, 0.0, -1.0), upper(80.0 * units::kDegToRad, 1.0, 1.0);
  const NewtonResult nr = solve_newton3(residual3, u0, fd_step, trim_.tolerance, 60, lower, upper);

  trim_.definition = definition;
  trim_.converged = nr.converged;
  trim_.iterations = nr.iterations;
  trim_.pitch_rad = nr.x[0];
  trim_.throttle_frac = nr.x[1];
  trim_.long_stick_frac = nr.x[2];
  trim_.residual = residual6(nr.x);  // leaves x, o, ws_ at the solution
  trim_.state = x;
  describe_trim(in, o);
  if (!nr.converged)
    throw TrimError(scenario_.id + ": trim (" + std::string(trim_definition_name(definition)) +
                             ") did not converge in " + std::to_string(nr.iterations) + " Newton iterations; residual (u', w', q') = (" +
                             std::to_string(nr.residual[0]) + " m/s^2, " + std::to_string(nr.residual[1]) + " m/s^2, " +
                             std::to_string(nr.residual[2]) + " rad/s^2) at pitch " +
                             std::to_string(nr.x[0] * 57.29577951308232) + " deg, throttle trim " +
                             std::to_string(nr.x[1]) + ", long stick trim " + std::to_string(nr.x[2]));
}

// The trim's derived quantities at its solution (o and ws_ evaluated there).
void AircraftFlight::describe_trim(const ControlInputs& in, const Observation& o) {
  trim_.alpha_rad = o.air.alpha_rad;
  trim_.tas_m_s = o.air.tas_m_s;
  trim_.mach = o.air.mach;
  const AircraftFeedback fb = feedback_from(o);
  trim_.eas_m_s = fb.eas_m_s;
  trim_.w_IB_B = StateView::w_IB_B(trim_.state);
  const AircraftLoads loads = model_.loads(in, fb, ws_);
  trim_.elevator_rad = loads.elevator_rad;
  trim_.power_lever_frac = loads.power_lever_frac;
}

// Starts from a given trimmed state (Scenario::given_initial): evaluates the
// derivative there exactly as the trim's last residual did, so every derived
// quantity (alpha, EAS, elevator, residual) is the same double.
void AircraftFlight::use_given_trim(const GivenInitialState& given, TrimDefinition definition) {
  if (!given.trim)
    throw std::invalid_argument(scenario_.id + ": a given initial state for an aircraft case needs its trim "
                                "([initial_state.trim]: pitch_rad, throttle_frac, long_stick_frac)");
  ControlInputs in;  // as in solve_trim: SAS and autopilot off
  in.trim_throttle_frac = given.trim->throttle_frac;
  in.trim_long_frac = given.trim->long_stick_frac;
  State13 xdot;
  Observation o;
  derive(0.0, given.x, in, xdot, o);
  trim_.definition = definition;
  trim_.converged = true;
  trim_.iterations = 0;
  trim_.pitch_rad = given.trim->pitch_rad;
  trim_.throttle_frac = given.trim->throttle_frac;
  trim_.long_stick_frac = given.trim->long_stick_frac;
  trim_.residual = level_flight_residual(scenario_.earth, given.x, xdot);
  trim_.state = given.x;
  describe_trim(in, o);
}

ControlInputs AircraftFlight::inputs_at(double t, const State13& x) const {
  ControlInputs in = inputs_;
  if (track_active_) {
    const Vector3 r_E = rotation_z_passive(scenario_.earth.omega_rad_s * t) * StateView::r_EB_I(x);
    in.lateral_deviation_m = right_E_.dot(r_E - track_ref_E_) - track_offset_m_;
  }
  return in;
}

void AircraftFlight::operator()(double t, const State13& x, State13& dxdt) {
  Observation o;
  derive(t, x, inputs_at(t, x), dxdt, o, control_frame_s_ > 0.0 ? &held_ : nullptr);
}

void AircraftFlight::begin_step(double t, const State13& x) {
  // Sample at every multiple k P of the frame (to 1e-9 P: the step times are
  // sums of the step, exact to a few ulps); the first step at t = 0 samples.
  // The events (command steps) come before the step that starts at their time,
  // so the sample at t sees them.
  if (!(control_frame_s_ > 0.0) || t < next_sample_s_ - 1e-9 * control_frame_s_) return;
  // The control law alone (no loads, no rigid-body equations): its outputs are what is held.
  Observation o;
  held_ = model_.control(inputs_at(t, x), feedback(t, x, o), ws_);
  next_sample_s_ = (std::floor(t / control_frame_s_ + 1e-9) + 1.0) * control_frame_s_;
}

Observation AircraftFlight::observe(double t, const State13& x) {
  Observation o;
  State13 xdot;
  derive(t, x, inputs_at(t, x), xdot, o);
  return o;
}

void AircraftFlight::record(TimeHistory& h, double t, const State13& x) { record_nesc_atmospheric(h, observe(t, x)); }

double AircraftFlight::next_event_after(double t) const {
  for (std::size_t i = next_edge_; i < edges_.size(); ++i)
    if (edges_[i].t_s > t) return edges_[i].t_s;
  return std::numeric_limits<double>::infinity();
}

void AircraftFlight::apply_event(double t, State13& x) {
  using Op = Edge::Op;
  while (next_edge_ < edges_.size() && edges_[next_edge_].t_s <= t) {
    const Edge& e = edges_[next_edge_++];
    switch (e.op) {
      case Op::AddAltitudeCmd: inputs_.altitude_command_m += e.value; break;
      case Op::AddEasCmd: inputs_.eas_command_m_s += e.value; break;
      case Op::AddCourseCmd: inputs_.base_course_rad += e.value; break;
      case Op::AddThrottle: inputs_.pilot_throttle_frac += e.value; break;
      case Op::AddLongStick: inputs_.pilot_long_frac += e.value; break;
      case Op::AddPedal: inputs_.pilot_yaw_frac += e.value; break;
      case Op::AddLatStick: inputs_.pilot_lat_frac += e.value; break;
      case Op::EngageAutopilot:
        inputs_.autopilot_on = true;
        inputs_.sas_on = true;
        inputs_.select_circumnavigator = static_cast<int>(e.value);
        break;
      case Op::LateralOffset: {
        // The new desired track is parallel to the base course, e.value to the
        // right of the line through the current position: flat plane through
        // that point normal to "right" (exact for the great-circle-like path
        // over the 40 s that follow; curvature only moves the path vertically).
        const EarthModel& earth = scenario_.earth;
        const Vector3 r_E = rotation_z_passive(earth.omega_rad_s * t) * StateView::r_EB_I(x);
        const Geodetic g = geodetic_from_ecef(earth, r_E);
        const Matrix3 R_EN = dcm_ned_from_ecef(g.lat_rad, g.lon_rad).transpose();
        const double chi = inputs_.base_course_rad;
        right_E_ = R_EN * Vector3(-std::sin(chi), std::cos(chi), 0.0);
        track_ref_E_ = r_E;
        track_offset_m_ = e.value;
        track_active_ = true;
        break;
      }
    }
  }
}

RunResult simulate_aircraft(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir) {
  const AircraftDefinition& def = scenario.aircraft();
  AircraftModel model = load_aircraft_model(scenario, data_dir, {}, settings.stop_outside_tables);
  RunResult failed;
  failed.ok = false;
  try {
    if (def.autopilot.design_references_from_trim) {
      // The trim runs with SAS and autopilot off, where the design references
      // are not used, so trimming again with the new references gives the same
      // solution: trim, then reload the control law with the trimmed values.
      const AircraftTrim tr = AircraftFlight(scenario, model, settings).trim();
      // In the control law's units (deg, kt): DAVE-ML values are written at the model boundary.
      using units::kKnotToMPerS;
      using units::kRadToDeg;
      model = load_aircraft_model(scenario, data_dir,
                                  {{"designAngleOfAttack", tr.alpha_rad * kRadToDeg},
                                   {"designEulerAngle_Pitch", tr.pitch_rad * kRadToDeg},
                                   {"designEquivalentAirspeed", tr.eas_m_s / kKnotToMPerS}},
                                  settings.stop_outside_tables);
    }
    AircraftFlight flight(scenario, model, settings);
    return run_flight(flight, scenario.duration_s, scenario.record_interval_s, settings,
                      make_nesc_atmospheric_history());
  } catch (const TrimError& e) {
    // A trim that does not converge is a numerical failure of this run (its
    // status), not bad input.
    failed.status = e.what();
    failed.history = make_nesc_atmospheric_history();
    return failed;
  }
}

}  // namespace sixdof
