add_library(sixdof_sweeps STATIC variant_options.cpp variant_spec.cpp explain.cpp sensitivity.cpp)
target_include_directories(sixdof_sweeps PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_sweeps PUBLIC sixdof_core sixdof_reference TBB::tbb PRIVATE PkgConfig::TOMLPP)
