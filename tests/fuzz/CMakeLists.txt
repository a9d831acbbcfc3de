# libFuzzer targets (SIXDOF_FUZZ=ON, clang): one per reader of user files.
# scripts/fuzz.sh builds them, makes the seed corpora from the real files and
# runs each for a bounded time; docs/reliability.md has the results.
set(SIXDOF_FUZZ_TARGETS fuzz_daveml fuzz_nesc_csv fuzz_scenario fuzz_variant_spec fuzz_store)
foreach(t ${SIXDOF_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE sixdof_core sixdof_reference sixdof_outputs sixdof_batch sixdof_sweeps)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${t} PRIVATE SIXDOF_FUZZ_CASES_DIR="${SIXDOF_CASES_DIR}"
                                              SIXDOF_FUZZ_DATA_DIR="${SIXDOF_DEFAULT_DATA_DIR}")
  target_include_directories(${t} PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(${t} PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
endforeach()
add_custom_target(fuzz_targets DEPENDS ${SIXDOF_FUZZ_TARGETS})
