add_library(sixdof_batch STATIC case_runner.cpp)
target_include_directories(sixdof_batch PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_batch PUBLIC sixdof_core TBB::tbb)
