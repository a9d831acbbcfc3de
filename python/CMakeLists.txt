# The `sixdof` Python package: the pybind11 extension `_sixdof` (the C++
# library, called directly) and the Python layer around it (python/sixdof/).
# Built into build/python/sixdof, so PYTHONPATH=build/python imports it.
pybind11_add_module(_sixdof MODULE sixdof_module.cpp)
target_link_libraries(_sixdof PRIVATE sixdof_batch sixdof_sweeps sixdof_reference sixdof_outputs sixdof_io sixdof_core)
target_compile_definitions(_sixdof PRIVATE
  SIXDOF_VERSION="${PROJECT_VERSION}"
  SIXDOF_DEFAULT_DATA_DIR="${SIXDOF_DEFAULT_DATA_DIR}"
  SIXDOF_CASES_DIR="${SIXDOF_CASES_DIR}"
  SIXDOF_GIT_REVISION="${SIXDOF_GIT_REVISION}")
set(SIXDOF_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/sixdof)
set_target_properties(_sixdof PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SIXDOF_PYTHON_PACKAGE_DIR})
# The static libraries end up in a shared object: position-independent code.
foreach(lib sixdof_batch sixdof_sweeps sixdof_reference sixdof_outputs sixdof_io sixdof_core sixdof_daveml)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

set(SIXDOF_PYTHON_SOURCES __init__.py _spec.py _tables.py)
foreach(f ${SIXDOF_PYTHON_SOURCES})
  configure_file(sixdof/${f} ${SIXDOF_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
endforeach()

# cmake --install: into the interpreter's site-packages for locally installed
# packages (sysconfig's platlib: /usr/local/lib/python3.X/dist-packages on
# Debian; FindPython's Python3_SITEARCH is dpkg's /usr/lib/python3/dist-packages).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE SIXDOF_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SIXDOF_PYTHON_INSTALL_DIR "${SIXDOF_PYTHON_PLATLIB}" CACHE PATH "Where cmake --install puts the sixdof Python package")
install(TARGETS _sixdof LIBRARY DESTINATION ${SIXDOF_PYTHON_INSTALL_DIR}/sixdof)
list(TRANSFORM SIXDOF_PYTHON_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/sixdof/)
install(FILES ${SIXDOF_PYTHON_SOURCES} DESTINATION ${SIXDOF_PYTHON_INSTALL_DIR}/sixdof)
