add_subdirectory(vehicle/daveml)

add_library(sixdof_core STATIC
  earth/ellipsoid.cpp
  earth/orientation.cpp
  gravitation/gravitation.cpp
  gravitation/gravity_coefficients.cpp
  gravitation/spherical_harmonics.cpp
  gravitation/third_body.cpp
  atmosphere/us1976.cpp
  atmosphere/us1976_upper.cpp
  atmosphere/met.cpp
  eom/rigid_body.cpp
  vehicle/coefficient_aero.cpp
  vehicle/mass_properties.cpp
  scenario/simulation.cpp
  scenario/flight_kind.cpp
  scenario/run.cpp
  scenario/initial_report.cpp
  scenario/orbital_flight.cpp
  scenario/aircraft_flight.cpp
  scenario/rocket_flight.cpp
  vehicle/rocket/two_stage.cpp
  vehicle/aircraft_model.cpp
  trim/level_flight.cpp
  recording/signals.cpp
  recording/orbital_signals.cpp
  integrators/steppers.cpp
  lanes/atmospheric_pack.cpp
  lanes/pack_kernel.cpp
  lanes/pack_kernel_sse2.cpp
  lanes/pack_kernel_avx2.cpp
  lanes/pack_kernel_avx512.cpp
)
# The lane kernels once per instruction set, chosen at run time
# (core/lanes/pack_kernel.hpp); the rest of the build stays x86-64 baseline.
set_source_files_properties(lanes/pack_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
set_source_files_properties(lanes/pack_kernel_avx512.cpp PROPERTIES COMPILE_OPTIONS
  "-mavx2;-mavx512f;-mavx512dq;-mavx512vl")
target_include_directories(sixdof_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_core PUBLIC Eigen3::Eigen sixdof_daveml )
target_link_libraries(sixdof_core PRIVATE PkgConfig::ERFA mvec)  # mvec: glibc's vector libm (lane kernels)
