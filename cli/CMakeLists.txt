add_executable(sixdof main.cpp commands.cpp batch_commands.cpp bench_command.cpp ic_command.cpp explain_command.cpp report_commands.cpp)
target_link_libraries(sixdof PRIVATE sixdof_report sixdof_store_sensitivity sixdof_batch sixdof_sweeps sixdof_reference sixdof_outputs sixdof_io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(sixdof PRIVATE
  SIXDOF_VERSION="${PROJECT_VERSION}"
  SIXDOF_DEFAULT_DATA_DIR="${SIXDOF_DEFAULT_DATA_DIR}"
  SIXDOF_CASES_DIR="${SIXDOF_CASES_DIR}"
  SIXDOF_GIT_REVISION="${SIXDOF_GIT_REVISION}")
# build/sixdof, the path the README and scripts use.
set_target_properties(sixdof PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
