add_subdirectory(vehicle/daveml)

add_library(sixdof_core STATIC
  earth/ellipsoid.cpp
  gravitation/gravitation.cpp
  atmosphere/us1976.cpp
  eom/rigid_body.cpp
  vehicle/coefficient_aero.cpp
  vehicle/mass_properties.cpp
  scenario/simulation.cpp
  scenario/run.cpp
  recording/signals.cpp
  integrators/steppers.cpp
)
target_include_directories(sixdof_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_core PUBLIC Eigen3::Eigen sixdof_daveml )
