add_library(sixdof_sweeps STATIC variant_options.cpp)
target_include_directories(sixdof_sweeps PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_sweeps PUBLIC sixdof_core)
