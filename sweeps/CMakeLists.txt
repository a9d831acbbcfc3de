add_library(sixdof_sweeps STATIC grid_axes.cpp variant_options.cpp variant_spec.cpp explain.cpp sensitivity.cpp)
target_include_directories(sixdof_sweeps PUBLIC ${CMAKE_SOURCE_DIR} ${RANDOM123_INCLUDE_DIR})
target_link_libraries(sixdof_sweeps PUBLIC sixdof_core sixdof_io sixdof_reference TBB::tbb PRIVATE PkgConfig::TOMLPP)

# Reading a finished store for the sensitivity table: needs the batch store,
# which itself links sixdof_sweeps, so it is a library of its own.
add_library(sixdof_store_sensitivity STATIC store_sensitivity.cpp)
target_include_directories(sixdof_store_sensitivity PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_store_sensitivity PUBLIC sixdof_sweeps sixdof_batch sixdof_reference sixdof_outputs)
