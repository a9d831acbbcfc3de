#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, -DSIXDOF_FUZZ=ON, clang, in the
# instrumented tree build-asan/ that scripts/sanitize.sh also uses) and runs
# each for a bounded time: scripts/fuzz.sh [seconds-per-target] [target...]
# (default 60 s, every target). CI runs 60 s; the longer run in
# docs/reliability.md is `scripts/fuzz.sh 1800`.
#
# Seed corpora are made here from the real files, never stored in the
# repository: the NESC models and (the first rows of) the reference CSVs from
# the data directory ($SIXDOF_DATA, else ../shared/nesc), reference/cases,
# sweeps/examples, the project's own fixtures, and for the store target a few
# edit scripts (tests/fuzz/fuzz_store.cpp). Inputs found interesting stay in
# build-asan/fuzz/corpus/<target>; a crash is written to
# build-asan/fuzz/artifacts/ and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_daveml fuzz_nesc_csv fuzz_scenario fuzz_variant_spec fuzz_store)
scripts/install-deps.sh
dir=${SIXDOF_ASAN_DIR:-build-asan}
data=${SIXDOF_DATA:-../shared/nesc}
# ccache when installed (the instrumented build is long); without it, none.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  -DSIXDOF_FUZZ=ON "${launcher[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)" --target fuzz_targets

work="$dir/fuzz"
mkdir -p "$work/artifacts"
seeds() {  # seeds <target> <dir>
  local t=$1 s=$2
  rm -rf "$s"
  mkdir -p "$s"
  case $t in
    fuzz_daveml)
      find "$data/models" -name '*.dml' -exec cp {} "$s/" \; 2>/dev/null || true
      cp tests/fixtures/daveml/*.dml tests/fixtures/reliability/*.dml "$s/" ;;
    fuzz_nesc_csv)
      # The header and first rows of one SIM file per case: the whole files
      # (up to MBs) would only slow every execution down.
      local i=0
      for f in $(find "$data/atmospheric" -name 'Atmos_*_sim_0[15].csv' 2>/dev/null | sort); do
        head -n 12 "$f" >"$s/seed_$((i++)).csv"
      done
      printf 'time,altitudeMsl_ft\n0,1\n0.1,2\n' >"$s/hand.csv" ;;
    fuzz_scenario)
      cp reference/cases/*.toml "$s/" ;;
    fuzz_variant_spec)
      cp sweeps/examples/*.toml "$s/"
      printf 'cases = ["atmos-01"]\n[grid]\nstep_s = [0.01]\n[error_control]\nrtol = 1e-8\n' >"$s/hand.toml" ;;
    fuzz_store)
      # Edit scripts: template byte, then (op, path, args...) triples.
      printf '\x00' >"$s/open"
      printf '\x01' >"$s/finished"
      printf '\x00\x00\x03' >"$s/delete"
      printf '\x00\x01\x05\x04\x02' >"$s/resize"
      printf '\x00\x02\x00\x01\x00\x05older' >"$s/format"
      printf '\x01\x04\x07\x01\xff\xff\xff\xff' >"$s/poke"
      printf '\x00\x05\x00\x10' >"$s/truncate" ;;
  esac
}

# A libFuzzer dictionary for each text reader, made afresh from its source so
# that it never lags behind the reader: the source's string literals (keys,
# section and element names, enumerated values, units, parameter paths) and
# the table headers of the target's seeds (and, for specs, the case ids).
dictionary() {  # dictionary <target> <seeds> <out>
  local t=$1 s=$2 out=$3 src=()
  case $t in
    fuzz_daveml) src=(core/vehicle/daveml/loader.cpp core/vehicle/daveml/units.cpp) ;;
    fuzz_nesc_csv) src=(reference/nesc_csv.cpp) ;;
    fuzz_scenario) src=(reference/catalog*.cpp) ;;
    fuzz_variant_spec) src=(sweeps/variant_spec.cpp sweeps/variant_options.cpp core/integrators/steppers.hpp
                            reference/catalog*.cpp) ;;
    *) rm -f "$out"; return ;;
  esac
  { grep -ho '"[A-Za-z0-9_.+-]\{2,40\}"' "${src[@]}"
    cat "$s"/* | grep -o '^\[\{1,2\}[A-Za-z0-9_.-]*\]\{1,2\}' | sed 's/.*/"&"/' || true
    # A spec names cases by id: the catalog's ids.
    if [ "$t" = fuzz_variant_spec ]; then
      for c in reference/cases/*.toml; do c=${c##*/}; echo "\"${c%.toml}\""; done
    fi
  } | sort -u >"$out"
}

status=0
summary="$work/summary.txt"
: >"$summary"
export TMPDIR=/dev/shm
[ -d /dev/shm ] || export TMPDIR=/tmp
# Leaks are findings too; a report aborts so that libFuzzer records the input.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
for t in "${targets[@]}"; do
  seeds "$t" "$work/seeds/$t"
  dictionary "$t" "$work/seeds/$t" "$work/seeds/$t.dict"
  dict=()
  [ -s "$work/seeds/$t.dict" ] && dict=(-dict="$work/seeds/$t.dict")
  mkdir -p "$work/corpus/$t"
  log="$work/$t.log"
  echo "fuzzing $t for $seconds s (log $log)"
  if "$dir/tests/fuzz/$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=262144 \
       -print_final_stats=1 "${dict[@]}" -artifact_prefix="$work/artifacts/$t-" "$work/corpus/$t" "$work/seeds/$t" \
       >"$log" 2>&1; then
    result=ok
  else
    result=FAILED
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | grep -o '[0-9]*' || echo "?")
  echo "$t: $result, $execs executions in $seconds s, coverage $cov edges, corpus $(ls "$work/corpus/$t" | wc -l) inputs" | tee -a "$summary"
  [ $result = ok ] || tail -n 40 "$log"
done
exit $status
