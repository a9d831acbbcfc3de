find_package(GTest REQUIRED)
# Every tests/<area>/*.cpp goes into one test binary; ctest sees each TEST.
file(GLOB SIXDOF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER SIXDOF_TEST_SOURCES EXCLUDE REGEX "/tests/fuzz/")  # libFuzzer targets: tests/fuzz/CMakeLists.txt
add_executable(sixdof_tests ${SIXDOF_TEST_SOURCES})
target_link_libraries(sixdof_tests PRIVATE sixdof_io sixdof_core sixdof_reference sixdof_outputs sixdof_report sixdof_store_sensitivity sixdof_batch sixdof_sweeps GTest::gtest GTest::gtest_main)
target_compile_definitions(sixdof_tests PRIVATE
  SIXDOF_TEST_DATA_DIR="${SIXDOF_DEFAULT_DATA_DIR}"
  SIXDOF_TEST_CASES_DIR="${SIXDOF_CASES_DIR}"
  SIXDOF_TEST_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  SIXDOF_BINARY="$<TARGET_FILE:sixdof>"
  SIXDOF_GIT_REVISION_FOR_TESTS="${SIXDOF_GIT_REVISION}")
# tests/reliability damage stores through the HDF5 API itself; the store's
# chunks are decoded by zlib (the decoder HDF5's deflate filter uses) as an
# independent check of the encoder (tests/batch/test_chunk_codec.cpp).
find_package(ZLIB REQUIRED)
target_include_directories(sixdof_tests PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(sixdof_tests PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} ZLIB::ZLIB)
add_dependencies(sixdof_tests sixdof)  # the CLI tests run the executable
include(GoogleTest)
gtest_discover_tests(sixdof_tests DISCOVERY_TIMEOUT 60)

# The ISA-specific lane kernel objects export nothing the linker could merge
# into code for other CPUs (tests/lanes/kernel_symbols.sh says why).
add_test(NAME LaneKernelObjects.ExportOnlyTheirIsaNamespace
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lanes/kernel_symbols.sh $<TARGET_OBJECTS:sixdof_core>)

# The store's layout as an analyst's h5py reads it (Debian python3-h5py; the
# interpreter named explicitly: the python3 first on PATH may lack it).
add_test(NAME StoreLayout.ReadWithH5py
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/batch/store_layout_h5py.py $<TARGET_FILE:sixdof>
                 ${SIXDOF_DEFAULT_DATA_DIR} ${SIXDOF_CASES_DIR})

# The Python module (python/, docs/python.md) with pytest (Debian
# python3-pytest), checked against the CLI of this build: one ctest per file.
if(TARGET _sixdof)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE SIXDOF_NO_PYTEST OUTPUT_QUIET ERROR_QUIET)
  if(SIXDOF_NO_PYTEST)
    message(STATUS "sixdof: Python tests not registered (${Python3_EXECUTABLE} has no pytest: python3-pytest)")
  else()
    foreach(t spec run errors batch threads interrupt_resume example)
      add_test(NAME Python.${t}
               COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python SIXDOF_CLI=$<TARGET_FILE:sixdof>
                       ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${t}.py)
    endforeach()
  endif()
endif()
