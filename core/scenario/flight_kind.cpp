#include "core/scenario/flight_kind.hpp"

#include <stdexcept>
#include <type_traits>

#include "core/scenario/aircraft_flight.hpp"
#include "core/scenario/initial_report.hpp"
#include "core/scenario/orbital_flight.hpp"
#include "core/scenario/rocket_flight.hpp"

namespace sixdof {
namespace {

// std::visit with one lambda per alternative.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

template <class Kind>
const Kind& kind_of(const Scenario& s) {
  if (const Kind* k = std::get_if<Kind>(&s.kind)) return *k;
  throw std::invalid_argument(s.id + ": the flight is " + std::string(kind_name(s.kind)) + ", not " +
                              std::string(Kind::kName));
}

// Atmospheric observation fields of a flight's state at t = 0, common to the
// three atmospheric kinds (ECI and ECEF coincide at t = 0).
template <class Flight, class State>
void report_atmospheric(Flight& flight, const State& x, InitialStateReport& r) {
  r.x = x.template head<13>();
  const Observation o = flight.observe(0.0, x);
  r.R_EI = Matrix3::Identity();
  r.earth_rotation_angle_rad = 0.0;
  r.wind_N = o.v_EB_N - o.R_BN.transpose() * o.air.v_air_B_m_s;
  r.R_IB = o.R_BI.transpose();
}

}  // namespace

std::string_view model_role_prefix(ModelRole role) {
  switch (role) {
    case ModelRole::Aero: return "aero";
    case ModelRole::Inertia: return "inertia";
    case ModelRole::Propulsion: return "prop";
    case ModelRole::Control: return "control";
  }
  throw std::logic_error("model_role_prefix: unknown role");
}

std::string_view run_axis_name(RunAxis axis) {
  switch (axis) {
    case RunAxis::Integrator: return "integrator";
    case RunAxis::Atmosphere: return "atmosphere";
    case RunAxis::UpperAtmosphere: return "upper_atmosphere";
    case RunAxis::GravityDirection: return "gravity_direction";
    case RunAxis::Constants: return "constants";
    case RunAxis::RecordingLag: return "recording_lag_frames";
    case RunAxis::TrimDefinition: return "trim_definition";
    case RunAxis::ControlLaw: return "control_law";
    case RunAxis::InertiaRateTerm: return "inertia_rate_term";
  }
  throw std::logic_error("run_axis_name: unknown axis");
}

std::string_view kind_name(const FlightKind& kind) {
  return std::visit([](const auto& k) { return std::remove_cvref_t<decltype(k)>::kName; }, kind);
}

const AircraftDefinition& Scenario::aircraft() const { return *kind_of<Aircraft>(*this).definition; }
const RocketDefinition& Scenario::rocket() const { return *kind_of<Rocket>(*this).definition; }
const OrbitalDefinition& Scenario::orbital() const { return *kind_of<Orbital>(*this).definition; }

std::vector<std::pair<std::string, double>>& ModelOverrides::of(ModelRole role) {
  switch (role) {
    case ModelRole::Aero: return aero;
    case ModelRole::Inertia: return inertia;
    case ModelRole::Propulsion: return propulsion;
    case ModelRole::Control: return control;
  }
  throw std::logic_error("ModelOverrides::of: unknown role");
}
const std::vector<std::pair<std::string, double>>& ModelOverrides::of(ModelRole role) const {
  return const_cast<ModelOverrides*>(this)->of(role);
}

// ---------------------------------------------------------------------------
// The kinds, one block each: models per role, axes honoured, lanes, run, report.

std::string model_file(const Scenario& s, ModelRole role) {
  return std::visit(
      Overloaded{
          // Cases 1-10: coefficient aero and inertia models.
          [&](const CoefficientAeroBody&) -> std::string {
            return role == ModelRole::Aero ? s.aero_model : role == ModelRole::Inertia ? s.inertia_model : "";
          },
          // The F-16: all four roles; the control law in the loop is F16_control or F16_gnc.
          [&](const Aircraft& a) -> std::string {
            const AircraftDefinition& d = *a.definition;
            switch (role) {
              case ModelRole::Aero: return d.aero_model;
              case ModelRole::Inertia: return d.inertia_model;
              case ModelRole::Propulsion: return d.propulsion_model;
              case ModelRole::Control: return d.control_law == ControlLaw::Control ? d.control_model : d.gnc_model;
            }
            return "";
          },
          // The rocket: aero, inertia and propulsion models, no control law.
          [&](const Rocket& r) -> std::string {
            return role == ModelRole::Aero       ? s.aero_model
                   : role == ModelRole::Inertia  ? s.inertia_model
                   : role == ModelRole::Propulsion ? r.definition->propulsion_model
                                                   : "";
          },
          // In orbit: the inertia model only (drag is the scenario's Cd and area).
          [&](const Orbital& o) -> std::string {
            return role == ModelRole::Inertia ? o.definition->inertia_model : "";
          },
      },
      s.kind);
}

std::string set_by_scenario(const Scenario& s, ModelRole role, const std::string& var_id) {
  return std::visit(
      Overloaded{
          [&](const CoefficientAeroBody&) { return std::string(); },
          // The control law's design references, when the case takes them from the trim.
          [&](const Aircraft& a) {
            if (role == ModelRole::Control && a.definition->autopilot.design_references_from_trim)
              for (const char* ref : {"designAngleOfAttack", "designEulerAngle_Pitch", "designEquivalentAirspeed"})
                if (var_id == ref) return std::string("set from the trim (autopilot.design_references_from_trim = true)");
            if (role == ModelRole::Inertia && var_id == "vrsPositionOfCM")
              return std::string("set from the scenario's vehicle.cg_percent_mac; disperse that");
            return std::string();
          },
          // Thrust and Isp, from the scenario's [propulsion] (load_two_stage_rocket).
          [&](const Rocket&) {
            if (role == ModelRole::Propulsion)
              for (const char* bound : kRocketScenarioBoundPropVars)
                if (var_id == bound)
                  return std::string("set from the scenario's [propulsion]; disperse propulsion.stage1_thrust_N, "
                                     "stage2_thrust_N, stage1_isp_s or stage2_isp_s");
            return std::string();
          },
          [&](const Orbital&) { return std::string(); },
      },
      s.kind);
}

bool honours(const FlightKind& kind, RunAxis axis) {
  const bool everywhere = axis == RunAxis::Integrator || axis == RunAxis::RecordingLag;
  const bool atmospheric = axis == RunAxis::Atmosphere || axis == RunAxis::GravityDirection || axis == RunAxis::Constants;
  return std::visit(
      Overloaded{
          [&](const CoefficientAeroBody&) { return everywhere || atmospheric; },
          [&](const Aircraft&) {
            return everywhere || atmospheric || axis == RunAxis::TrimDefinition || axis == RunAxis::ControlLaw;
          },
          [&](const Rocket&) {
            return everywhere || atmospheric || axis == RunAxis::UpperAtmosphere || axis == RunAxis::InertiaRateTerm;
          },
          // The orbital flights have their own Earth, gravity field and thermosphere (OrbitalDefinition).
          [&](const Orbital&) { return everywhere; },
      },
      kind);
}

bool trims_at_start(const FlightKind& kind) {
  return std::visit(Overloaded{
                        [](const CoefficientAeroBody&) { return false; },
                        [](const Aircraft&) { return true; },
                        [](const Rocket&) { return false; },
                        [](const Orbital&) { return false; },
                    },
                    kind);
}

bool runs_in_lanes(const FlightKind& kind) {
  return std::visit(Overloaded{
                        [](const CoefficientAeroBody&) { return true; },  // core/lanes/pack_kernel*.cpp
                        [](const Aircraft&) { return false; },
                        [](const Rocket&) { return false; },
                        [](const Orbital&) { return false; },
                    },
                    kind);
}

RunResult run_kind(const Scenario& s, const RunSettings& settings, const std::filesystem::path& data_dir) {
  return std::visit(
      Overloaded{
          [&](const CoefficientAeroBody&) {
            return simulate(s, load_vehicle(s, data_dir, settings.stop_outside_tables), settings);
          },
          [&](const Aircraft&) { return simulate_aircraft(s, settings, data_dir); },
          [&](const Rocket&) { return simulate_rocket(s, settings, data_dir, settings.rocket); },
          [&](const Orbital&) { return simulate_orbital(s, settings, data_dir); },
      },
      s.kind);
}

void report_initial_state(const Scenario& s, const RunSettings& settings, const std::filesystem::path& data_dir,
                          InitialStateReport& r) {
  r.flight = std::string(kind_name(s.kind));
  std::visit(
      Overloaded{
          [&](const CoefficientAeroBody&) {
            const Vehicle vehicle = load_vehicle(s, data_dir);
            AtmosphericFlight flight(s, vehicle, settings);
            report_atmospheric(flight, flight.initial_state(), r);
          },
          [&](const Aircraft&) {
            const AircraftModel model = load_aircraft_model(s, data_dir);
            AircraftFlight flight(s, model, settings);
            report_atmospheric(flight, flight.initial_state(), r);
            r.trim = flight.trim();
            r.trim_given = s.given_initial.has_value();
          },
          [&](const Rocket&) {
            const TwoStageRocket rocket = load_two_stage_rocket(s, data_dir);
            RocketFlight flight(s, rocket, settings);
            report_atmospheric(flight, flight.initial_state(), r);
          },
          [&](const Orbital& o) { report_orbital_initial_state(s, *o.definition, data_dir, r); },
      },
      s.kind);
}

}  // namespace sixdof
