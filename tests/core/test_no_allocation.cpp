// The step loop allocates nothing (STYLE.md, issue 3): the derivative of the
// sphere/brick and F-16 flights and every stepper run on fixed-size state
// and pre-made workspaces. Counted by replacing the global operator new in
// this test binary (counting only; it still allocates).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "core/lanes/atmospheric_pack_flight.hpp"
#include "core/scenario/aircraft_flight.hpp"
#include "core/scenario/simulation.hpp"
#include "reference/catalog.hpp"
#include "tests/support/catalog.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// The replacements below pair malloc with free; when GCC inlines them into
// library code it sees free() on memory from "operator new" and warns
// (a false positive for a replaced operator new).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them): left
// to the runtime, ASan's nothrow new would be released by the free() above,
// an alloc-dealloc mismatch (scripts/sanitize.sh).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace sixdof;

namespace {
using sixdof::test::catalog;

template <class Flight>
long allocations_in_steps(Flight& flight, typename Flight::State x) {
  Rk4Stepper<typename Flight::State> rk4;
  DormandPrince54Stepper<typename Flight::State> dp54;
  AdamsBashforthMoulton4Stepper<typename Flight::State> abm4;
  ErrorControl ec;
  double h_next = 0.01;
  const long before = g_allocations.load();
  for (int k = 0; k < 200; ++k) {
    rk4.step(flight, k * 0.005, x, 0.005);
    abm4.step(flight, k * 0.005, x, 0.005);
    dp54.try_step(flight, k * 0.005, x, 0.005, ec, h_next);
    flight.project(x);
  }
  return g_allocations.load() - before;
}
}  // namespace

TEST(NoAllocation, TheCounterCounts) {
  const long before = g_allocations.load();
  // volatile: the pointer escapes, so the compiler cannot elide the
  // new/delete pair (GCC may, depending on what else it inlines here).
  std::vector<double>* volatile v = new std::vector<double>(10);
  delete v;
  EXPECT_GE(g_allocations.load() - before, 2);  // the vector object and its buffer
}

TEST(NoAllocation, F16StepLoop) {
  const Scenario& s = catalog().find("atmos-13p1");  // autopilot on: control law, aero, propulsion
  const AircraftModel model = load_aircraft_model(s, SIXDOF_TEST_DATA_DIR);
  AircraftFlight flight(s, model, RunSettings{});
  EXPECT_EQ(allocations_in_steps(flight, flight.initial_state()), 0);
}

TEST(NoAllocation, SphereAndBrickStepLoop) {
  for (const char* id : {"atmos-03", "atmos-09"}) {
    const Scenario& s = catalog().find(id);
    const Vehicle v = load_vehicle(s, SIXDOF_TEST_DATA_DIR);
    AtmosphericFlight flight(s, v, RunSettings{});
    EXPECT_EQ(allocations_in_steps(flight, flight.initial_state()), 0) << id;
  }
}

TEST(NoAllocation, LanePackStepLoop) {
  // A pack of four case-9 variants (core/lanes/): the SoA state, the lane
  // DAVE-ML workspace and the per-lane observations are all made up front.
  const Scenario& s = catalog().find("atmos-09");
  const Vehicle v = load_vehicle(s, SIXDOF_TEST_DATA_DIR);
  const std::vector<const Scenario*> sp(4, &s);
  const std::vector<const Vehicle*> vp(4, &v);
  lanes::AtmosphericPack<4> pack(sp, vp, RunSettings{});
  EXPECT_EQ(allocations_in_steps(pack, pack.initial_state()), 0);
}
