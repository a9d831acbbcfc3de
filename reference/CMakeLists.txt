# NESC reference data: CSV reader, data-directory lookup, family comparison.
add_library(sixdof_reference STATIC
  data_dir.cpp
  nesc_csv.cpp
  tool_results.cpp
  comparison.cpp
  catalog.cpp
  catalog_orbital.cpp
  catalog_aircraft.cpp
  catalog_rocket.cpp
  initial_state_reader.cpp
  orbital_checks.cpp
  two_body.cpp
  nearest_name.cpp
)
target_include_directories(sixdof_reference PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(sixdof_reference PUBLIC cxx_std_20)

# The scenario catalog reader (toml++ stays private to catalog.cpp).
target_link_libraries(sixdof_reference PUBLIC sixdof_core sixdof_io PRIVATE PkgConfig::TOMLPP)
