// Gravitation (no centrifugal term): inverse-square and J2 zonal models.
// acceleration_E takes and returns ECEF components; because both fields are
// symmetric about the rotation axis the same function serves any frame whose
// z axis is the Earth's spin axis (ECI of the atmospheric cases).
//
// Direction: the J2 field has a component along the meridian, so resolved in
// the local geodetic NED frame it has a small North part and is not along the
// ellipsoid normal (the NESC paper's SIM 2 discussion of gravity deflection).
// GravityDirection::GeocentricRadial is the simplification some tools made:
// the J2 magnitude applied along the geocentric radius.
#pragma once
#include <string>

#include "core/math/types.hpp"

namespace sixdof {

enum class GravitationModel { InverseSquare, J2 };
enum class GravityDirection { FullVector, GeocentricRadial };
inline constexpr GravityDirection kGravityDirections[] = {GravityDirection::FullVector,
                                                         GravityDirection::GeocentricRadial};

struct GravityField {
  GravitationModel model = GravitationModel::J2;
  GravityDirection direction = GravityDirection::FullVector;
  double mu_m3_s2 = 3.986004418e14;  // WGS-84 GM (with atmosphere)
  double j2 = 1.08262982e-3;         // NESC workbook r11 (CASES.md §0)
  double r_ref_m = 6378137.0;        // J2 reference radius: WGS-84 a

  Vector3 acceleration_E(const Vector3& r_EB_E) const;
};

// Pure formulas, separately testable.
Vector3 inverse_square_acceleration(const Vector3& r, double mu_m3_s2);
Vector3 j2_acceleration(const Vector3& r, double mu_m3_s2, double j2, double r_ref_m);

GravitationModel gravitation_model_from_name(const std::string& name);  // "j2" | "inverse-square"

}  // namespace sixdof
