#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs ctest.
# With SIXDOF_SANITIZE=1 also the same suite under ASan + UBSan
# (scripts/sanitize.sh) and a bounded fuzz run of every reader
# (scripts/fuzz.sh, SIXDOF_FUZZ_SECONDS per target, default 60); see
# docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ "${SIXDOF_SANITIZE:-0}" = 1 ]; then
  scripts/sanitize.sh
  scripts/fuzz.sh "${SIXDOF_FUZZ_SECONDS:-60}"
fi
