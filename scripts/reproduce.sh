#!/usr/bin/env bash
# The main job: reproduce every runnable NESC check case, compare with the
# published SIMs and write out/ (CSV per case, every case in out/check.h5,
# out/summary.csv, out/checks.csv).
# Extra arguments go to 'sixdof check', e.g. --data DIR or --integrator dp54.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/sixdof check --all -o out "$@"
