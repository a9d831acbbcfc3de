// Rigid-body mass properties in SI, read from an S-119 inertia model
// (XMASS, XIXX..XIZZ, XIXY/XIYZ/XIZX, DXCG/DYCG/DZCG).
#pragma once
#include <filesystem>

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
MassProperties load_mass_properties(const std::filesystem::path& inertia_dml);

}  // namespace sixdof
