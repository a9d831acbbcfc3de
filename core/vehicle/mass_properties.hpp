// Rigid-body mass properties in SI, read from an S-119 inertia model
// (XMASS, XIXX..XIZZ, XIXY/XIYZ/XIZX, DXCG/DYCG/DZCG).
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/math/types.hpp"

namespace sixdof {

struct MassProperties {
  double mass_kg = 0.0;
  Matrix3 inertia_B_kg_m2 = Matrix3::Zero();      // about the centre of mass, body axes
  Vector3 r_MrcToCm_B_m = Vector3::Zero();        // centre of mass relative to the moment reference centre
};

// S-119 products of inertia are the positive integrals (bodyProductOfInertia_ZX
// = int x z dm), so the tensor carries them with a minus sign.
Matrix3 inertia_tensor(double ixx, double iyy, double izz, double ixy, double iyz, double izx);

// Reads the inertia DAVE-ML file; every quantity it does not define is an error.
// inputs: values for the model's inputs (e.g. {"vrsPositionOfCM", 25.0} of the
// F-16), in the model's units, as daveml::LoadOptions::overrides.
MassProperties load_mass_properties(const std::filesystem::path& inertia_dml,
                                    const std::vector<std::pair<std::string, double>>& inputs = {});

}  // namespace sixdof
