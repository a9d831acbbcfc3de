add_library(sixdof_batch STATIC case_runner.cpp batch_store.cpp chunk_codec.cpp chunk_journal.cpp store_lock.cpp fault_points.cpp statistics.cpp
            batch_runner.cpp progress.cpp lane_packs.cpp shards.cpp case_runs_store.cpp)
target_include_directories(sixdof_batch PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_batch PUBLIC sixdof_core sixdof_io sixdof_sweeps sixdof_reference sixdof_outputs TBB::tbb)
target_link_libraries(sixdof_batch PRIVATE PkgConfig::LIBDEFLATE)
# HDF5 stays private to the store.
target_include_directories(sixdof_batch PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(sixdof_batch PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
target_link_libraries(sixdof_batch PRIVATE ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
# MPI is optional: with it, sweep / mc / check share their work across the
# ranks of mpirun (batch/mpi_batch.hpp); without it nothing changes.
if(MPI_C_FOUND)
  target_sources(sixdof_batch PRIVATE mpi_batch.cpp)
  target_link_libraries(sixdof_batch PUBLIC MPI::MPI_C)
  target_compile_definitions(sixdof_batch PUBLIC SIXDOF_HAVE_MPI)
endif()
