// The variant spec TOML reader (sweep / mc), against the real catalog, then
// the expansion and the Monte-Carlo draws of a small spec.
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
    const double grid = static_cast<double>(spec.cases.size() * spec.integrators.size() * spec.steps_s.size() *
                                            spec.atmospheres.size() * spec.gravity_directions.size() *
                                            spec.constants.size() * spec.recording_lag_frames.size());
    if (grid * static_cast<double>(std::max(spec.samples, 1L)) > 1000.0) return;
    for (const sweeps::Variant& v : sweeps::expand(spec)) (void)v;
    for (std::size_t j = 0; j < spec.dispersions.size(); ++j)
      for (long s = 0; s < std::min(spec.samples, 8L); ++s) sweeps::draw_delta(spec, j, s);
  });
  return 0;
}
