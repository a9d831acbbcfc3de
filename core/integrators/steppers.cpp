#include "core/integrators/steppers.hpp"

namespace sixdof {

IntegratorKind integrator_from_name(const std::string& name) {
  if (name == "euler") return IntegratorKind::Euler;
  if (name == "rk2") return IntegratorKind::Rk2Heun;
  if (name == "rk4") return IntegratorKind::Rk4;
  if (name == "dp54") return IntegratorKind::DormandPrince54;
  throw std::invalid_argument("unknown integrator '" + name + "' (expected euler, rk2, rk4 or dp54)");
}

std::string integrator_name(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::Euler: return "euler";
    case IntegratorKind::Rk2Heun: return "rk2";
    case IntegratorKind::Rk4: return "rk4";
    case IntegratorKind::DormandPrince54: return "dp54";
  }
  return "?";
}

int integrator_order(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::Euler: return 1;
    case IntegratorKind::Rk2Heun: return 2;
    case IntegratorKind::Rk4: return 4;
    case IntegratorKind::DormandPrince54: return 5;
  }
  return 0;
}

}  // namespace sixdof
