// Basic linear-algebra types used throughout core/. SI units and radians only.
// Frame notation (see docs/notation.md): r_EB_I = position of body B from Earth
// centre E resolved in frame I; R_NE maps E-components to N-components.
#pragma once
#include <Eigen/Dense>

namespace sixdof {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Quaternion = Eigen::Quaterniond;

}  // namespace sixdof
