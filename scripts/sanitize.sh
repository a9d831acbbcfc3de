#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer in
# its own build directory (build-asan/), so the Release build is untouched.
# With clang (Debian's clang 14) the same tree also holds the libFuzzer
# targets (-DSIXDOF_FUZZ=ON), which scripts/fuzz.sh then runs: one
# instrumented build serves both. Any report aborts the test that triggered
# it (-fno-sanitize-recover=all, halt_on_error), so a clean run is a passing
# ctest. Extra arguments go to ctest (e.g. -R Reliability).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
dir=${SIXDOF_ASAN_DIR:-build-asan}
# No Python module here: an ASan-instrumented extension needs the ASan
# runtime preloaded into the (uninstrumented) interpreter. The library code
# it calls is covered here through the C++ tests; the module's own binding
# code is tested by the Release build's pytest suite only.
nopython=-DSIXDOF_WITH_PYTHON=OFF
if command -v clang++ >/dev/null && command -v clang >/dev/null; then
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    -DSIXDOF_FUZZ=ON "$nopython"
else
  flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" "$nopython"
fi
cmake --build "$dir" -j "$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1}
# Third-party leaks only (Open MPI at exit): scripts/lsan.supp says why.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
# The MpiBatch tests run the executable under mpirun. Open MPI's own
# allocations outlive MPI_Finalize; matching them against scripts/lsan.supp
# needs whole allocation stacks (the fast unwinder stops at the first
# library frame built without frame pointers), which is slower, so only
# those tests get fast_unwind_on_malloc=0.
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" -E '^MpiBatch\.' "$@"
ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" \
  ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" -R '^MpiBatch\.' "$@"
