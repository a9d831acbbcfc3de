// Lane packs in a batch: the variants of a store chunk (batch_store.hpp)
// that may run in lockstep on the lane path (core/lanes/atmospheric_pack.hpp)
// are grouped into packs of W. With lanes on, an eligible variant that runs
// alone (the remainder of a group in its chunk, a layout probe that runs
// alone) goes through the same lane kernels
// (lanes::simulate_alone), so its bits are the ones a pack gives and the
// store does not depend on the grouping (tested with results_equal). The
// rest (adaptive integrators, aircraft, orbital and rocket cases, recording
// lags, and every variant with lanes off) run on the scalar path; lanes on
// and off agree to the lane contract (1e-12).
#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/scenario/simulation.hpp"
#include "sweeps/variant_spec.hpp"

namespace sixdof::reference {
class Catalog;
}

namespace sixdof::batch {

// Work units over the given variant indices, in a deterministic order: each
// unit is one variant alone or a pack of exactly `lanes` compatible variants
// (same case and the same grid choices, differing only by their Monte-Carlo
// sample). lanes < 2 or an unsupported width: every variant alone.
std::vector<std::vector<std::size_t>> plan_work_units(const std::vector<sweeps::Variant>& variants,
                                                      const std::vector<std::size_t>& indices,
                                                      const reference::Catalog& catalog, int lanes);

// Runs one variant's scenario alone: through the lane kernels when lanes is
// true and it is eligible, else run_scenario. Throws what they throw.
RunResult run_alone(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir,
                    bool lanes);

// Runs a pack from plan_work_units: one RunResult per variant of the unit, in
// its order. nullopt when the pack cannot run as one (a variant does not
// materialize or load, settings differ): the caller then runs each variant
// alone, which reports the error the scalar path gives.
std::optional<std::vector<RunResult>> run_lane_pack(const sweeps::VariantSpec& spec,
                                                    const std::vector<sweeps::Variant>& variants,
                                                    const std::vector<std::size_t>& unit,
                                                    const reference::Catalog& catalog,
                                                    const std::filesystem::path& data_dir);

}  // namespace sixdof::batch
