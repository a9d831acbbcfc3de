// Case 17, the two-stage rocket: what the scenario file's [vehicle],
// [propulsion] and [staging] sections define (SI; read by
// reference/catalog_rocket.cpp, format in docs/scenario-format.md §4).
#pragma once
#include <string>

namespace sixdof {

struct RocketStage {
  double thrust_N = 0.0;        // along +body x, through the centre line (no moment)
  double isp_s = 0.0;
  double propellant_kg = 0.0;
};

struct RocketDefinition {
  std::string propulsion_model;  // DAVE-ML path relative to <data>/models/ (aero/inertia: Scenario)
  RocketStage stage1, stage2;
  double g0_for_mass_flow_m_s2 = 9.8066;  // mdot = T / (Isp g0), as twostage_prop.dml
  double stage1_ignition_time_s = 0.0;
  double coast_after_stage1_burnout_s = 0.0;  // then drop stage 1 and ignite stage 2
};

}  // namespace sixdof
