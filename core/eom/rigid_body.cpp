#include "core/eom/rigid_body.hpp"

namespace sixdof {

State13 pack_state(const Vector3& r, const Vector3& v, const Quaternion& q, const Vector3& w) {
  State13 x;
  x.segment<3>(0) = r;
  x.segment<3>(3) = v;
  x(6) = q.w();
  x(7) = q.x();
  x(8) = q.y();
  x(9) = q.z();
  x.segment<3>(10) = w;
  return x;
}

State13 rigid_body_derivative(const State13& x, const Vector3& a_I, const Vector3& M_B, const Matrix3& J,
                              const Matrix3& J_inv) {
  State13 d;
  d.segment<3>(0) = x.segment<3>(3);
  d.segment<3>(3) = a_I;
  const double qw = x(6), qx = x(7), qy = x(8), qz = x(9);
  const Vector3 w = x.segment<3>(10);
  // q' = 1/2 q (x) (0, w): w in body axes, q maps body -> inertial.
  d(6) = 0.5 * (-qx * w.x() - qy * w.y() - qz * w.z());
  d(7) = 0.5 * (qw * w.x() + qy * w.z() - qz * w.y());
  d(8) = 0.5 * (qw * w.y() + qz * w.x() - qx * w.z());
  d(9) = 0.5 * (qw * w.z() + qx * w.y() - qy * w.x());
  d.segment<3>(10) = J_inv * (M_B - w.cross(J * w));
  return d;
}

}  // namespace sixdof
