// The variant spec TOML reader (sweep / mc), against the real catalog, then
// the expansion, the Monte-Carlo draws and the first materialized variants
// of a small spec.
#include <cstdint>

#include "reference/catalog.hpp"
#include "sweeps/variant_spec.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sixdof;
  static const reference::Catalog catalog = reference::Catalog::load(SIXDOF_FUZZ_CASES_DIR);
  static const std::filesystem::path file = fuzz::scratch("spec.toml");
  fuzz::write_file(file, data, size);
  fuzz::expect_typed<sweeps::SpecError>([&] {
    const sweeps::VariantSpec spec = sweeps::read_variant_spec(file, catalog, SIXDOF_FUZZ_DATA_DIR);
    // A valid spec may be legitimately large; only small ones are expanded.
    double grid = static_cast<double>(spec.cases.size());
    for (const auto& values : spec.grid) grid *= static_cast<double>(values.size());
    if (grid * static_cast<double>(std::max(spec.samples, 1L)) > 1000.0) return;
    const std::vector<sweeps::Variant> variants = sweeps::expand(spec);
    for (std::size_t j = 0; j < spec.dispersions.size(); ++j)
      for (long s = 0; s < std::min(spec.samples, 8L); ++s) sweeps::draw_delta(spec, j, s);
    // What the batch does with the first variants before running them: the
    // case read again with the deltas (its reader's errors are designed
    // outcomes too: a delta may make the case invalid) and the nominals.
    for (std::size_t i = 0; i < std::min<std::size_t>(variants.size(), 4); ++i)
      fuzz::expect_typed<sweeps::SpecError, reference::ScenarioError>([&] {
        const Scenario& nominal = catalog.find(variants[i].case_id);
        sweeps::materialize(spec, variants[i], nominal, SIXDOF_FUZZ_DATA_DIR);
        for (const sweeps::Dispersion& d : spec.dispersions)
          sweeps::nominal_value(d.parameter, nominal, SIXDOF_FUZZ_DATA_DIR);
      });
  });
  return 0;
}
