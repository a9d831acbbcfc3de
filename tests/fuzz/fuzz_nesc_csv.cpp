// The strict NESC check-case CSV reader (reference data and `compare --results`).
#include <cstdint>
#include <string_view>

#include "reference/nesc_csv.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sixdof;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_typed<reference::CsvError>([&] {
    const TimeHistory h = reference::parse_nesc_csv(text, "fuzz.csv");
    for (const std::string& n : h.names) reference::unit_from_name(n);
  });
  return 0;
}
