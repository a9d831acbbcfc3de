// DAVE-ML loader and compiler: parse, resolve, compile, then evaluate the
// program once from its default inputs and run its checkData (what
// `sixdof daveml-check` and every model load do).
#include <cstdint>

#include "core/vehicle/daveml/model.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sixdof;
  static const std::filesystem::path file = fuzz::scratch("model.dml");
  fuzz::write_file(file, data, size);
  fuzz::expect_typed<daveml::ModelError>([&] {
    const daveml::Model m = daveml::Model::load(file);
    std::vector<double> ws = m.make_workspace();
    m.evaluate(ws);
    for (int slot : m.inputs()) ws[static_cast<std::size_t>(slot)] = 1.0e300;  // far outside any table
    m.evaluate(ws);
    m.run_check_data();
  });
  return 0;
}
