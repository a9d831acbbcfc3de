add_library(sixdof_batch STATIC case_runner.cpp batch_store.cpp batch_runner.cpp progress.cpp lane_packs.cpp shards.cpp)
target_include_directories(sixdof_batch PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_batch PUBLIC sixdof_core sixdof_sweeps sixdof_reference sixdof_outputs TBB::tbb)
# HDF5 stays private to the store.
if(TARGET HDF5::HDF5)
  target_link_libraries(sixdof_batch PRIVATE HDF5::HDF5)
else()
  target_include_directories(sixdof_batch PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(sixdof_batch PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
  target_link_libraries(sixdof_batch PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
endif()
# MPI is optional: with it, sweep / mc / check share their work across the
# ranks of mpirun (batch/mpi_batch.hpp); without it nothing changes.
if(MPI_C_FOUND)
  target_sources(sixdof_batch PRIVATE mpi_batch.cpp)
  target_link_libraries(sixdof_batch PUBLIC MPI::MPI_C)
  target_compile_definitions(sixdof_batch PUBLIC SIXDOF_HAVE_MPI)
endif()
