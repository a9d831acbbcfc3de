# Writers for recorded time histories: NESC-style CSV and the HDF5 store.
# find_package(HDF5 COMPONENTS C) is done by the top-level CMakeLists.txt.
add_library(sixdof_outputs STATIC
  nesc_csv_writer.cpp
  hdf5_store.cpp
  initial_conditions_writer.cpp
  html_report.cpp
  signal_labels.cpp
)
target_include_directories(sixdof_outputs PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(sixdof_outputs PUBLIC cxx_std_20)
target_link_libraries(sixdof_outputs PUBLIC sixdof_core sixdof_io PRIVATE nlohmann_json::nlohmann_json)

# HDF5 is a private dependency: nothing HDF5 appears in the public headers.
if(TARGET HDF5::HDF5)
  target_link_libraries(sixdof_outputs PRIVATE HDF5::HDF5)
else()
  target_include_directories(sixdof_outputs PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(sixdof_outputs PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
  target_link_libraries(sixdof_outputs PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
endif()

# What the HTML report shows (overview, case, sweep and Monte-Carlo sections):
# it reads check outputs, batch stores and explanation tables, so it links
# the libraries that read them (sixdof_batch itself links sixdof_outputs).
add_library(sixdof_report STATIC report_model.cpp)
target_include_directories(sixdof_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sixdof_report PUBLIC sixdof_outputs sixdof_reference sixdof_batch sixdof_sweeps sixdof_store_sensitivity)
