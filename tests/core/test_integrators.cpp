// Observed order of every stepper (halving the step) within 0.2 of nominal,
// on the harmonic oscillator x'' = -x whose solution is known in closed form.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/integrators/steppers.hpp"

using namespace sixdof;
using X2 = Eigen::Matrix<double, 2, 1>;

namespace {
struct Oscillator {
  int evaluations = 0;
  void operator()(double, const X2& x, X2& d) {
    ++evaluations;
    d << x(1), -x(0);
  }
};

// Global error at t = 2 of the fixed-step integration with n steps.
template <class Stepper>
double fixed_error(int n) {
  Stepper st;
  Oscillator f;
  X2 x(1.0, 0.0);
  const double h = 2.0 / n;
  for (int k = 0; k < n; ++k) st.step(f, k * h, x, h);
  return (x - X2(std::cos(2.0), -std::sin(2.0))).norm();
}

template <class Stepper>
double observed_order(int n) {
  return std::log2(fixed_error<Stepper>(n) / fixed_error<Stepper>(2 * n));
}

double dp54_error(int n) {
  DormandPrince54Stepper<X2> st;
  Oscillator f;
  ErrorControl accept_all;  // huge tolerances: every step accepted, so the step is fixed
  accept_all.rtol = accept_all.atol = 1e30;
  X2 x(1.0, 0.0);
  const double h = 2.0 / n;
  double h_next = h;
  for (int k = 0; k < n; ++k) EXPECT_TRUE(st.try_step(f, k * h, x, h, accept_all, h_next));
  return (x - X2(std::cos(2.0), -std::sin(2.0))).norm();
}
}  // namespace

TEST(Integrators, ObservedOrderEuler) { EXPECT_NEAR(observed_order<EulerStepper<X2>>(2000), 1.0, 0.2); }
TEST(Integrators, ObservedOrderRk2) { EXPECT_NEAR(observed_order<Rk2HeunStepper<X2>>(400), 2.0, 0.2); }
TEST(Integrators, ObservedOrderRk3) { EXPECT_NEAR(observed_order<Rk3Stepper<X2>>(100), 3.0, 0.2); }
TEST(Integrators, ObservedOrderAbm4) { EXPECT_NEAR(observed_order<AdamsBashforthMoulton4Stepper<X2>>(80), 4.0, 0.2); }
TEST(Integrators, ObservedOrderRk4) { EXPECT_NEAR(observed_order<Rk4Stepper<X2>>(40), 4.0, 0.2); }
TEST(Integrators, ObservedOrderDormandPrince54) {
  EXPECT_NEAR(std::log2(dp54_error(10) / dp54_error(20)), 5.0, 0.2);
}

TEST(Integrators, ObservedOrderFehlberg78) {
  // The 7th-order solution is propagated. Over t = 10 with 32 and 64 steps the
  // error (5e-9, 4e-11) is in the asymptotic range and far above round-off.
  auto err = [](int n) {
    Fehlberg78Stepper<X2> st;
    Oscillator f;
    ErrorControl accept_all;
    accept_all.rtol = accept_all.atol = 1e30;
    X2 x(1.0, 0.0);
    const double h = 10.0 / n;
    double h_next = h;
    for (int k = 0; k < n; ++k) EXPECT_TRUE(st.try_step(f, k * h, x, h, accept_all, h_next));
    return (x - X2(std::cos(10.0), -std::sin(10.0))).norm();
  };
  EXPECT_NEAR(std::log2(err(32) / err(64)), 7.0, 0.2);
}

TEST(Integrators, AbmCostsTwoEvaluationsPerStepAfterStart) {
  AdamsBashforthMoulton4Stepper<X2> st;
  Oscillator f;
  X2 x(1.0, 0.0);
  for (int k = 0; k < 103; ++k) st.step(f, k * 0.01, x, 0.01);
  EXPECT_EQ(f.evaluations, 3 * 5 + 100 * 2);  // 3 RK4 starter steps (+1 history point each), then PECE
}

TEST(Integrators, AdaptiveMeetsToleranceAndLandsOnTarget) {
  DormandPrince54Stepper<X2> st;
  Oscillator f;
  ErrorControl ec;
  ec.rtol = ec.atol = 1e-10;
  auto none = [](X2&) {};
  X2 x(1.0, 0.0);
  double t = 0.0, h = 0.1;
  advance_adaptive(st, f, none, t, x, 10.0, ec, h);
  EXPECT_EQ(t, 10.0);
  // Local tolerance 1e-10 per step; ~100 steps of global accumulation.
  EXPECT_LT((x - X2(std::cos(10.0), -std::sin(10.0))).norm(), 1e-8);
}

TEST(Integrators, AdaptiveFailsBelowMinimumStep) {
  struct Stiff {
    void operator()(double, const X2& x, X2& d) { d = -1e12 * x; }
  } f;
  DormandPrince54Stepper<X2> st;
  ErrorControl ec;
  ec.min_step_s = 1e-6;
  auto none = [](X2&) {};
  X2 x(1.0, 1.0);
  double t = 0.0, h = 0.1;
  EXPECT_THROW(advance_adaptive(st, f, none, t, x, 1.0, ec, h), StepRejectedBelowMinimum);
}

TEST(Integrators, NamesRoundTrip) {
  for (auto k : {IntegratorKind::Euler, IntegratorKind::Rk2Heun, IntegratorKind::Rk3, IntegratorKind::Rk4,
                 IntegratorKind::AdamsBashforthMoulton4, IntegratorKind::DormandPrince54, IntegratorKind::Fehlberg78})
    EXPECT_EQ(integrator_from_name(integrator_name(k)), k);
  EXPECT_THROW(integrator_from_name("rk45"), std::invalid_argument);
}
