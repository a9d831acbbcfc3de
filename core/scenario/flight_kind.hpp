// The four kinds of flight a check case can be, as one type: Scenario::kind
// holds exactly one of them. Each kind says, in one place
// (core/scenario/flight_kind.cpp), which DAVE-ML models it loads, how it runs,
// how it builds its initial-state report, which run-setting axes it honours
// and whether it runs in lane packs. Code that needs the kind calls these
// (each a std::visit over Scenario::kind); nothing else asks "which kind is this?".
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <variant>

namespace sixdof {

struct AircraftDefinition;  // core/scenario/aircraft_definition.hpp (F-16 cases 11-16)
struct RocketDefinition;    // core/scenario/rocket_definition.hpp (case 17)
struct OrbitalDefinition;   // core/scenario/orbital_definition.hpp (the 27 orbital cases)
struct Scenario;
struct RunSettings;
struct RunResult;
struct InitialStateReport;

// The roles a DAVE-ML model plays in a flight; a model constant is named
// "<role>.<varID>" in a dispersion (aero.CD, inertia.XMASS, prop.X, control.X).
enum class ModelRole { Aero, Inertia, Propulsion, Control };
inline constexpr ModelRole kModelRoles[] = {ModelRole::Aero, ModelRole::Inertia, ModelRole::Propulsion,
                                            ModelRole::Control};
// "aero", "inertia", "prop", "control".
std::string_view model_role_prefix(ModelRole role);

// The implementation choices of RunSettings that a sweep grid can vary.
// A kind honours an axis when the choice changes how that kind's flight is
// computed; the others are refused for it (a setting that silently does
// nothing is the worst wrong result a batch tool can give).
enum class RunAxis {
  Integrator,       // and step size, error control: every kind
  Atmosphere,       // US 1976 form and sea-level constants: the atmospheric kinds
  UpperAtmosphere,  // the air above 86 km: only a flight that reaches it (the rocket)
  GravityDirection, // J2 vector or along the geocentric radius: the atmospheric kinds
  Constants,        // si / spreadsheet Earth constants: the atmospheric kinds
  RecordingLag,     // every kind
  TrimDefinition,   // the aircraft
  ControlLaw,       // control-law timing: the aircraft
  InertiaRateTerm,  // the k J-dot omega term of a varying inertia: the rocket
};
std::string_view run_axis_name(RunAxis axis);

// Cases 1-10: a rigid body with coefficient aerodynamics (spheres, the
// brick); its models are Scenario::aero_model and inertia_model.
struct CoefficientAeroBody {
  static constexpr std::string_view kName = "atmospheric";
};
// Cases 11-16: the S-119 F-16, trimmed at t0, with its control law.
struct Aircraft {
  static constexpr std::string_view kName = "aircraft";
  std::shared_ptr<const AircraftDefinition> definition;
};
// Case 17: the two-stage rocket (aero and inertia: Scenario::aero_model, inertia_model).
struct Rocket {
  static constexpr std::string_view kName = "rocket";
  std::shared_ptr<const RocketDefinition> definition;
};
// The orbital cases (JEOD SIM_dyncomp).
struct Orbital {
  static constexpr std::string_view kName = "orbital";
  std::shared_ptr<const OrbitalDefinition> definition;
};

using FlightKind = std::variant<CoefficientAeroBody, Aircraft, Rocket, Orbital>;

std::string_view kind_name(const FlightKind& kind);

// What each kind declares (flight_kind.cpp, one block per kind).
//
// The model file a role reads, relative to <data>/models/; empty when the
// kind has no model in that role (a constant of it cannot be dispersed).
std::string model_file(const Scenario& scenario, ModelRole role);
// Non-empty (why) when the kind sets this model constant itself, from the
// scenario or the trim, so that an override of it would be overwritten or
// contradict the scenario: the number to disperse instead is named.
std::string set_by_scenario(const Scenario& scenario, ModelRole role, const std::string& var_id);
bool honours(const FlightKind& kind, RunAxis axis);
// The flight starts from a trim solved at t0 (a given initial state must then
// give the trim's unknowns too).
bool trims_at_start(const FlightKind& kind);
// Lane packs (core/lanes/) implement this kind's derivative. Opt-in: a new
// kind runs on the scalar path until its lane kernel exists.
bool runs_in_lanes(const FlightKind& kind);
// Loads the kind's models (with the scenario's overrides) and integrates it.
RunResult run_kind(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir);
// Builds the kind's flight and reports its initial state (initial_report.hpp).
void report_initial_state(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir,
                          InitialStateReport& report);

}  // namespace sixdof
