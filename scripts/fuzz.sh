#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build-fuzz/ and runs each for a bounded time,
# two at a time: first over its regression inputs (tests/fuzz/regressions/TARGET/, each once),
# then fuzzing from its seeds (tests/fuzz/corpus/TARGET/). Prints per target the executions,
# the coverage reached (libFuzzer's cov: edges, ft: features) and the corpus size.
#
# Usage: scripts/fuzz.sh [--seconds N | --runs N] [TARGET...]   (default 10 s each, every target)
#   --runs N: a reproducible run, as .ci/run uses it: N inputs per target with libFuzzer's
#   -seed=1, starting from the repository's seeds only (a fresh corpus under build-fuzz/ci/,
#   so an earlier local run changes nothing), capped at 60 s per target on a slow machine;
#   dialog and db_import, whose every input is a whole session or database (~10 ms), get a
#   tenth of N.
#   The same commit gives the same inputs here and in CI: a green local run is a green CI.
#   A finding (crash, leak, timeout, sanitizer report, broken FUZZ_CHECK) is saved as
#   build-fuzz/findings/TARGET/crash-… and the script exits 1; copy the file into
#   tests/fuzz/regressions/TARGET/ and fix the parser: it is then a test of every build.
#   The corpus the fuzzer grows stays in build-fuzz/corpus/TARGET/ (the seeds in the
#   repository are not touched); run longer with --seconds 600 to grow it.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=10
runs=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done

compiler=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$compiler" ]; then
  echo "fuzz: no clang++ (install clang-14 and libclang-rt-14-dev)" >&2
  exit 2
fi
dir=build-fuzz
jobs=$(nproc 2>/dev/null || echo 2)
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
fi
cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS="-O1 -g" -DWERKBANK_FUZZ=ON -DWERKBANK_BUILD_TESTS=OFF \
  -DWERKBANK_BUILD_BENCHMARKS=OFF -DWERKBANK_UNITY_LIBRARIES=ON "${launcher[@]}" >/dev/null
cmake --build "$dir" -j "$jobs" --target fuzzers

if [ ${#targets[@]} -eq 0 ]; then
  for f in tests/fuzz/targets/*.cpp; do targets+=("$(basename "$f" .cpp)"); done
fi

# One target: regressions once, then fuzzing; its log in build-fuzz/logs/TARGET.log.
fuzz_one() {
  local name=$1 binary="$dir/tests/fuzz/fuzz_$1"
  local corpus="$corpus_root/$name" findings="$dir/findings/$name" log="$dir/logs/$name.log"
  if [ "$runs" -gt 0 ]; then rm -rf "$corpus"; fi
  mkdir -p "$corpus" "$findings" "$dir/logs"
  : >"$log"
  local regressions=(tests/fuzz/regressions/"$name"/*)
  if [ -e "${regressions[0]}" ]; then
    if ! "$binary" -rss_limit_mb=2048 -timeout=10 "${regressions[@]}" >>"$log" 2>&1; then
      echo "regressions failed" >>"$log"
      return 1
    fi
  fi
  # -max_len: the parsers read files of a few kB; longer inputs only slow the search.
  local bound=(-max_total_time="$seconds")
  if [ "$runs" -gt 0 ]; then
    local n=$runs
    case "$name" in dialog | db_import) n=$((runs / 10)) ;; esac
    bound=(-runs="$n" -seed=1 -max_total_time=60)
  fi
  "$binary" "${bound[@]}" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "tests/fuzz/corpus/$name" \
    >>"$log" 2>&1
}

corpus_root="$dir/corpus"
if [ "$runs" -gt 0 ]; then corpus_root="$dir/ci/corpus"; fi

status=0
running=()
names=()
for name in "${targets[@]}"; do
  fuzz_one "$name" &
  running+=($!)
  names+=("$name")
  if [ ${#running[@]} -ge "$jobs" ]; then
    wait "${running[0]}" || status=1
    running=("${running[@]:1}")
  fi
done
for pid in "${running[@]}"; do wait "$pid" || status=1; done

printf '%-14s %12s %8s %8s %8s  %s\n' target executions cov ft corpus result
total=0
for name in "${names[@]}"; do
  log="$dir/logs/$name.log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  done_line=$(grep -E '^#[0-9]+.*(DONE|cov:)' "$log" | tail -1 || true)
  cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' <<<"$done_line")
  ft=$(sed -n 's/.*ft: \([0-9]*\).*/\1/p' <<<"$done_line")
  files=$(find "$corpus_root/$name" -type f | wc -l)
  result=ok
  if grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|FUZZ_CHECK|regressions failed' "$log"; then
    result="FOUND: see $log and $dir/findings/$name/"
    status=1
  fi
  printf '%-14s %12s %8s %8s %8s  %s\n' "$name" "${execs:-0}" "${cov:-?}" "${ft:-?}" "$files" \
    "$result"
  total=$((total + ${execs:-0}))
done
if [ "$runs" -gt 0 ]; then
  echo "fuzz: ${#names[@]} targets, $runs inputs each (a tenth for dialog, db_import; -seed=1), $total executions in all"
else
  echo "fuzz: ${#names[@]} targets, $seconds s each, $total executions in all"
fi
exit $status
