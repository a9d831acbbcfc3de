# Included by the top-level CMakeLists.txt when SIXDOF_FUZZ is on, before any
# target exists: the whole tree gets libFuzzer coverage plus ASan and UBSan,
# so a fuzz target sees into the libraries it calls. The test suite built in
# the same tree runs under the same sanitizers (scripts/sanitize.sh).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SIXDOF_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
