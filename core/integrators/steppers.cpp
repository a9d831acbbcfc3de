#include "core/integrators/steppers.hpp"

#include <cstdio>

namespace sixdof {

const IntegratorInfo& integrator_info(IntegratorKind kind) {
  for (const IntegratorInfo& i : kIntegrators)
    if (i.kind == kind) return i;
  throw std::logic_error("integrator_info: an IntegratorKind missing from kIntegrators");
}

std::string integrator_names() {
  std::string out;
  for (const IntegratorInfo& i : kIntegrators) out += (out.empty() ? "" : ", ") + std::string(i.name);
  return out;
}

IntegratorKind integrator_from_name(const std::string& name) {
  for (const IntegratorInfo& i : kIntegrators)
    if (name == i.name) return i.kind;
  throw std::invalid_argument("unknown integrator '" + name + "' (expected one of " + integrator_names() + ")");
}

std::string step_below_minimum_message(double step_s, double min_step_s) {
  char text[160];
  std::snprintf(text, sizeof text, "adaptive step %.3g s fell below the minimum %.3g s", step_s, min_step_s);
  return text;
}

}  // namespace sixdof
