// Rigid-body equations against invariants: a torque-free asymmetric body keeps
// its inertial angular momentum and rotational energy; a Kepler orbit keeps its
// energy and angular momentum. Both checked for 4th-order convergence of the drift.
#include <gtest/gtest.h>

#include <cmath>

#include "core/eom/rigid_body.hpp"
#include "core/gravitation/gravitation.hpp"
#include "core/integrators/steppers.hpp"
#include "core/math/rotations.hpp"

using namespace sixdof;

namespace {
struct TorqueFree {
  Matrix3 J, J_inv;
  void operator()(double, const State13& x, State13& d) {
    d = rigid_body_derivative(x, Vector3::Zero(), Vector3::Zero(), J, J_inv);
  }
};

struct Kepler {
  Matrix3 J = Matrix3::Identity(), J_inv = Matrix3::Identity();
  void operator()(double, const State13& x, State13& d) {
    d = rigid_body_derivative(x, inverse_square_acceleration(x.segment<3>(0), 3.986004418e14), Vector3::Zero(), J,
                              J_inv);
  }
};

// Relative change of |H_I| and of rotational energy over 30 s of the NESC brick's tumble.
std::pair<double, double> brick_drift(double h) {
  TorqueFree f;
  f.J = Vector3(0.00189422, 0.006211019, 0.007194665).asDiagonal();  // brick_inertia.dml, slug ft^2 (units cancel)
  f.J_inv = f.J.inverse();
  State13 x = pack_state(Vector3::Zero(), Vector3::Zero(), Quaternion::Identity(),
                         Vector3(10, 20, 30) * 3.14159265358979 / 180.0);
  auto momentum = [&](const State13& s) { return (StateView::q_IB(s) * (f.J * StateView::w_IB_B(s))).eval(); };
  auto energy = [&](const State13& s) { return 0.5 * StateView::w_IB_B(s).dot(f.J * StateView::w_IB_B(s)); };
  const Vector3 H0 = momentum(x);
  const double E0 = energy(x);
  Rk4Stepper<State13> st;
  const int n = static_cast<int>(std::lround(30.0 / h));
  for (int k = 0; k < n; ++k) {
    st.step(f, k * h, x, h);
    normalize_attitude(x);
  }
  return {(momentum(x) - H0).norm() / H0.norm(), std::abs(energy(x) - E0) / E0};
}
}  // namespace

TEST(RigidBody, TorqueFreeInvariants) {
  const auto [dH1, dE1] = brick_drift(0.01);
  const auto [dH2, dE2] = brick_drift(0.005);
  // RK4 at 0.01 s on rates <= 0.6 rad/s: local error ~ (w h)^5 ~ 1e-12 per step.
  EXPECT_LT(dH1, 1e-7);
  EXPECT_LT(dE1, 1e-7);
  // The drift is integration error, so it falls at 4th order (>= 2^3.8).
  EXPECT_GT(dE1 / dE2, 14.0);
}

TEST(RigidBody, KeplerOrbitInvariants) {
  const double mu = 3.986004418e14;
  const Vector3 r0(-4292653.41, 955168.47, 5139356.57), v0(109.649663, -7527.72649, 1484.521489);  // ISS-like state
  auto run = [&](double h) {
    Kepler f;
    State13 x = pack_state(r0, v0, Quaternion::Identity(), Vector3::Zero());
    Rk4Stepper<State13> st;
    const int n = static_cast<int>(std::lround(5400.0 / h));
    for (int k = 0; k < n; ++k) st.step(f, k * h, x, h);
    const Vector3 r = x.segment<3>(0), v = x.segment<3>(3);
    const double E = 0.5 * v.squaredNorm() - mu / r.norm(), E0 = 0.5 * v0.squaredNorm() - mu / r0.norm();
    const double dh = (r.cross(v) - r0.cross(v0)).norm() / r0.cross(v0).norm();
    return std::pair<double, double>{std::abs(E / E0 - 1.0), dh};
  };
  // One orbit (5400 s). RK4's global error grows like (w T)(w h)^4 with
  // w = 1.16e-3 rad/s: 2e-8 at h = 20 s, far above round-off (~1e-14), so the
  // ratio between h = 20 s and 10 s shows the order.
  const auto [dE1, dh1] = run(20.0);
  const auto [dE2, dh2] = run(10.0);
  EXPECT_LT(dE1, 1e-7);
  EXPECT_LT(dh1, 1e-7);
  EXPECT_GT(dE1 / dE2, 14.0);
}

TEST(Rotations, EulerRoundTripAndQuaternion) {
  const EulerAngles e{0.3, -1.2, 2.9};
  const Matrix3 R = dcm_from_euler321(e);
  const EulerAngles b = euler321_from_dcm(R);
  EXPECT_NEAR(b.roll_rad, e.roll_rad, 1e-14);
  EXPECT_NEAR(b.pitch_rad, e.pitch_rad, 1e-14);
  EXPECT_NEAR(b.yaw_rad, e.yaw_rad, 1e-14);
  // R_BN is Rx(roll) Ry(pitch) Rz(yaw) as passive rotations: compare with Eigen's active form.
  const Matrix3 active = (Eigen::AngleAxisd(e.yaw_rad, Vector3::UnitZ()) * Eigen::AngleAxisd(e.pitch_rad, Vector3::UnitY()) *
                          Eigen::AngleAxisd(e.roll_rad, Vector3::UnitX())).toRotationMatrix();
  EXPECT_NEAR((R - active.transpose()).norm(), 0.0, 1e-14);
}
