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
)
target_include_directories(sixdof_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_core PUBLIC Eigen3::Eigen sixdof_daveml )
target_link_libraries(sixdof_core PRIVATE PkgConfig::ERFA)
