# The I/O layer every other library shares: CSV fields and numbers, files
# written through a temporary and a rename, and the HDF5 handles and error
# text. Below sixdof_core in the link order: it depends on nothing of ours.
add_library(sixdof_io STATIC csv.cpp atomic_file.cpp hdf5_handles.cpp)
target_include_directories(sixdof_io PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(sixdof_io PUBLIC cxx_std_20)
# HDF5 headers appear only in io/hdf5_handles.hpp, which only the two HDF5
# users (outputs/hdf5_store.cpp, batch/batch_store.cpp) include.
target_include_directories(sixdof_io PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(sixdof_io PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
target_link_libraries(sixdof_io PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
