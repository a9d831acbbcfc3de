#include "core/integrators/steppers.hpp"

namespace sixdof {

IntegratorKind integrator_from_name(const std::string& name) {
  if (name == "euler") return IntegratorKind::Euler;
  if (name == "rk2") return IntegratorKind::Rk2Heun;
  if (name == "rk3") return IntegratorKind::Rk3;
  if (name == "rk4") return IntegratorKind::Rk4;
  if (name == "abm4") return IntegratorKind::AdamsBashforthMoulton4;
  if (name == "dp54") return IntegratorKind::DormandPrince54;
  if (name == "rkf78") return IntegratorKind::Fehlberg78;
  throw std::invalid_argument("unknown integrator '" + name + "' (expected euler, rk2, rk3, rk4, abm4, dp54 or rkf78)");
}

bool is_adaptive(IntegratorKind kind) {
  return kind == IntegratorKind::DormandPrince54 || kind == IntegratorKind::Fehlberg78;
}

std::string integrator_name(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::Euler: return "euler";
    case IntegratorKind::Rk2Heun: return "rk2";
    case IntegratorKind::Rk3: return "rk3";
    case IntegratorKind::Rk4: return "rk4";
    case IntegratorKind::AdamsBashforthMoulton4: return "abm4";
    case IntegratorKind::DormandPrince54: return "dp54";
    case IntegratorKind::Fehlberg78: return "rkf78";
  }
  return "?";
}

int integrator_order(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::Euler: return 1;
    case IntegratorKind::Rk2Heun: return 2;
    case IntegratorKind::Rk3: return 3;
    case IntegratorKind::Rk4: return 4;
    case IntegratorKind::AdamsBashforthMoulton4: return 4;
    case IntegratorKind::DormandPrince54: return 5;
    case IntegratorKind::Fehlberg78: return 7;
  }
  return 0;
}

}  // namespace sixdof
