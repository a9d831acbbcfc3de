// Case 17 (two-stage rocket): [vehicle], [propulsion], [staging]
// (docs/scenario-format.md §4), strict about unknown keys and values.
#include <memory>

#include "core/scenario/rocket_definition.hpp"
#include "reference/scenario_reader.hpp"

namespace sixdof::reference {

void read_rocket_case(const ScenarioReader& r, const toml::table& root, Scenario& s) {
  r.only_keys(root, {"id", "title", "verifies", "category", "runnable", "not_runnable_reason", "nesc_folder",
                     "duration_s", "record_interval_s", "sources", "environment", "vehicle", "initial", "propulsion",
                     "staging"},
              "");
  read_environment(r, root, s);
  read_initial(r, root, s);
  auto def = std::make_shared<RocketDefinition>();

  const toml::table& veh = r.table(root, "vehicle", "vehicle");
  r.only_keys(veh, {"aero", "inertia", "propulsion"}, "vehicle");
  s.aero_model = r.string(veh, "aero", "vehicle.aero");
  s.inertia_model = r.string(veh, "inertia", "vehicle.inertia");
  def->propulsion_model = r.string(veh, "propulsion", "vehicle.propulsion");

  const toml::table& prop = r.table(root, "propulsion", "propulsion");
  r.only_keys(prop, {"stage1_thrust_N", "stage1_isp_s", "stage1_propellant_kg", "stage2_thrust_N", "stage2_isp_s",
                     "stage2_propellant_kg", "g0_for_mass_flow_m_s2"},
              "propulsion");
  auto positive = [&](const toml::table& t, const char* key, const std::string& path) {
    const double v = r.number(t, key, path);
    if (!(v > 0.0)) r.fail(t.get(key), "'" + path + "' must be positive");
    return v;
  };
  def->stage1 = {positive(prop, "stage1_thrust_N", "propulsion.stage1_thrust_N"),
                 positive(prop, "stage1_isp_s", "propulsion.stage1_isp_s"),
                 positive(prop, "stage1_propellant_kg", "propulsion.stage1_propellant_kg")};
  def->stage2 = {positive(prop, "stage2_thrust_N", "propulsion.stage2_thrust_N"),
                 positive(prop, "stage2_isp_s", "propulsion.stage2_isp_s"),
                 positive(prop, "stage2_propellant_kg", "propulsion.stage2_propellant_kg")};
  def->g0_for_mass_flow_m_s2 = positive(prop, "g0_for_mass_flow_m_s2", "propulsion.g0_for_mass_flow_m_s2");
  // Thrust and Isp are set into the propulsion model (load_two_stage_rocket);
  // these three are the models' own, copied here for the reader and checked.
  for (int stage : {1, 2})
    r.not_used("propulsion.stage" + std::to_string(stage) + "_propellant_kg",
               "the inertia model's stg" + std::to_string(stage) + "igniteMass - stg" + std::to_string(stage) +
                   "burnoutMass; disperse inertia.stg" + std::to_string(stage) + "burnoutMass (or igniteMass)");
  r.not_used("propulsion.g0_for_mass_flow_m_s2", "a constant of the propulsion model's mass-flow equation");

  const toml::table& stg = r.table(root, "staging", "staging");
  r.only_keys(stg, {"stage1_ignition_time_s", "stage1_cutoff", "coast_after_stage1_burnout_s", "at_end_of_coast",
                    "stage2_cutoff"},
              "staging");
  def->stage1_ignition_time_s = r.number(stg, "stage1_ignition_time_s", "staging.stage1_ignition_time_s");
  if (def->stage1_ignition_time_s < 0.0) r.fail(stg.get("stage1_ignition_time_s"), "staging.stage1_ignition_time_s must be >= 0");
  def->coast_after_stage1_burnout_s =
      r.number(stg, "coast_after_stage1_burnout_s", "staging.coast_after_stage1_burnout_s");
  if (def->coast_after_stage1_burnout_s < 0.0)
    r.fail(stg.get("coast_after_stage1_burnout_s"), "staging.coast_after_stage1_burnout_s must be >= 0");
  for (const char* key : {"stage1_cutoff", "stage2_cutoff"}) {
    const std::string path = std::string("staging.") + key;
    const std::string v = r.string(stg, key, path);
    if (v != "propellant-depleted") r.fail(stg.get(key), "'" + path + "' = '" + v + "': expected propellant-depleted");
  }
  const toml::node* seq = stg.get("at_end_of_coast");
  const toml::array* a = seq ? seq->as_array() : nullptr;
  if (!a || a->size() != 2 || !a->get(0)->is_string() || !a->get(1)->is_string() ||
      a->get(0)->as_string()->get() != "drop-stage-1" || a->get(1)->as_string()->get() != "ignite-stage-2")
    r.fail(seq ? seq : &stg, "staging.at_end_of_coast must be [\"drop-stage-1\", \"ignite-stage-2\"]");
  s.kind = Rocket{std::move(def)};
}

}  // namespace sixdof::reference
