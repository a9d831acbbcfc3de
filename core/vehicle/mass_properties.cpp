#include "core/vehicle/mass_properties.hpp"

#include "core/vehicle/daveml/model.hpp"

namespace sixdof {

Matrix3 inertia_tensor(double ixx, double iyy, double izz, double ixy, double iyz, double izx) {
  Matrix3 J;
  J << ixx, -ixy, -izx,
      -ixy, iyy, -iyz,
      -izx, -iyz, izz;
  return J;
}

MassProperties load_mass_properties(const std::filesystem::path& file,
                                    const std::vector<std::pair<std::string, double>>& inputs) {
  daveml::LoadOptions options;
  options.overrides = inputs;
  const daveml::Model model = daveml::Model::load(file, options);
  std::vector<double> ws = model.make_workspace();
  model.evaluate(ws);
  auto si = [&](const char* id) {
    const int slot = model.require(id);
    const daveml::UnitToSi u = daveml::variable_unit_to_si(model, slot);
    return ws[static_cast<std::size_t>(slot)] * u.scale + u.offset;
  };
  MassProperties mp;
  mp.mass_kg = si("XMASS");
  mp.inertia_B_kg_m2 = inertia_tensor(si("XIXX"), si("XIYY"), si("XIZZ"), si("XIXY"), si("XIYZ"), si("XIZX"));
  mp.r_MrcToCm_B_m = Vector3(si("DXCG"), si("DYCG"), si("DZCG"));
  return mp;
}

}  // namespace sixdof
