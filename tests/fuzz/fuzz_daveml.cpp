// DAVE-ML loader and compiler: parse, resolve, compile, then evaluate the
// program once from its default inputs and at 1e300, run its checkData (what
// `sixdof daveml-check` and every model load do), convert every variable's
// units (what binding a model's ports does), and evaluate the two input sets
// again as the two lanes of a LaneProgram (what a Monte-Carlo lane pack
// does): each lane must be bit-identical to the scalar evaluation.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/vehicle/daveml/model.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sixdof;
  static const std::filesystem::path file = fuzz::scratch("model.dml");
  fuzz::write_file(file, data, size);
  fuzz::expect_typed<daveml::ModelError>([&] {
    const daveml::Model m = daveml::Model::load(file);
    std::vector<double> defaults = m.make_workspace();
    m.evaluate(defaults);
    std::vector<double> far = m.make_workspace();
    for (int slot : m.inputs()) far[static_cast<std::size_t>(slot)] = 1.0e300;  // far outside any table
    m.evaluate(far);
    m.run_check_data();
    for (int slot = 0; slot < m.variable_count(); ++slot)
      fuzz::expect_typed<daveml::UnitError>([&] { daveml::variable_unit_to_si(m, slot); });

    const daveml::Model lanes[2] = {m, m};
    const daveml::LaneProgram p(lanes);
    std::vector<double> ws = p.make_workspace();
    for (int slot : m.inputs()) ws[static_cast<std::size_t>(slot) * 2 + 1] = 1.0e300;
    p.evaluate(ws);
    for (int slot = 0; slot < m.variable_count(); ++slot)
      for (int lane = 0; lane < 2; ++lane) {
        const double scalar = (lane == 0 ? defaults : far)[static_cast<std::size_t>(slot)];
        const double packed = ws[static_cast<std::size_t>(slot) * 2 + static_cast<std::size_t>(lane)];
        if (std::memcmp(&scalar, &packed, sizeof scalar) != 0 && !(std::isnan(scalar) && std::isnan(packed))) {
          std::fprintf(stderr, "lane %d of %s differs from the scalar evaluation: %.17g, not %.17g\n", lane,
                       m.varID(slot).c_str(), packed, scalar);
          std::abort();
        }
      }
  });
  return 0;
}
