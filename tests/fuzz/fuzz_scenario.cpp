// The scenario (case) TOML reader: every section reader of reference/.
#include <cstdint>

#include "reference/catalog.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sixdof;
  static const std::filesystem::path file = fuzz::scratch("case.toml");
  fuzz::write_file(file, data, size);
  fuzz::expect_typed<reference::ScenarioError>([&] { reference::load_scenario(file); });
  return 0;
}
