#include "batch/fault_points.hpp"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

namespace sixdof::batch {

void fault_point(const char* point) {
  static const std::string target = [] {
    const char* v = std::getenv("SIXDOF_TEST_KILL_AT");
    return std::string(v ? v : "");
  }();
  if (target.empty()) return;
  const auto colon = target.rfind(':');
  if (target.compare(0, colon, point) != 0 || std::strlen(point) != colon) return;
  static std::mutex m;
  static long passed = 0;
  std::lock_guard lock(m);
  if (++passed == std::atol(target.c_str() + colon + 1)) std::raise(SIGKILL);
}

}  // namespace sixdof::batch
