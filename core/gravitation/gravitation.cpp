#include "core/gravitation/gravitation.hpp"

#include <cmath>
#include <stdexcept>

namespace sixdof {

Vector3 inverse_square_acceleration(const Vector3& r, double mu) {
  const double rn = r.norm();
  return -mu / (rn * rn * rn) * r;
}

// Gradient of U = mu/r [1 - J2 (R/r)^2 (3 sin^2(phi_c) - 1)/2], phi_c geocentric latitude.
Vector3 j2_acceleration(const Vector3& r, double mu, double j2, double r_ref) {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  const double z2_r2 = r.z() * r.z() / r2;
  const double k = 1.5 * j2 * r_ref * r_ref / r2;
  const double mu_r3 = mu / (r2 * rn);
  return {-mu_r3 * r.x() * (1.0 + k * (1.0 - 5.0 * z2_r2)),
          -mu_r3 * r.y() * (1.0 + k * (1.0 - 5.0 * z2_r2)),
          -mu_r3 * r.z() * (1.0 + k * (3.0 - 5.0 * z2_r2))};
}

Vector3 GravityField::acceleration_E(const Vector3& r_EB_E) const {
  const Vector3 g = model == GravitationModel::J2 ? j2_acceleration(r_EB_E, mu_m3_s2, j2, r_ref_m)
                                                   : inverse_square_acceleration(r_EB_E, mu_m3_s2);
  if (direction == GravityDirection::GeocentricRadial) return -g.norm() * r_EB_E.normalized();
  return g;
}

GravitationModel gravitation_model_from_name(const std::string& name) {
  if (name == "j2") return GravitationModel::J2;
  if (name == "inverse-square") return GravitationModel::InverseSquare;
  throw std::invalid_argument("unknown gravitation model '" + name + "' (expected \"j2\" or \"inverse-square\")");
}

}  // namespace sixdof
