#!/usr/bin/env bash
# README command 2: install what is missing, build, run the whole test suite.
# Usage: scripts/test.sh [--sanitize | --long]
#   --long      runs only the long suite (claims of docs/results.md pinned on runs of a minute
#               or more), which the default run leaves out
#   --sanitize  builds with -fsanitize=address,undefined and runs the modules' unit tests,
#               except the app's and eval's (they run the real binary and whole evaluations)
#               the database command tests (they run the werkbank binary too) and the long
#               evaluations (suites whose name contains "Evaluation"), which run in the
#               normal build; the utterance table's cases run in one process.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
if [ "${1:-}" = --sanitize ]; then bash scripts/build.sh --sanitize; else bash scripts/build.sh; fi
jobs=$(nproc 2>/dev/null || echo 2)
# A throwaway PostgreSQL cluster (loopback port, its own temporary folder, stopped at the end)
# for the database tests on the server backend; without one they skip with a message. An
# existing server: set WERKBANK_TEST_POSTGRES_URI yourself.
if [ -z "${WERKBANK_TEST_POSTGRES_URI:-}" ] && ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1; then
  pg_dir=$(mktemp -d "${TMPDIR:-/tmp}/werkbank-pg.XXXXXX")
  trap 'bash scripts/postgres-cluster.sh stop "$pg_dir"' EXIT
  WERKBANK_TEST_POSTGRES_URI=$(bash scripts/postgres-cluster.sh start "$pg_dir" $((20000 + RANDOM % 20000)))
  export WERKBANK_TEST_POSTGRES_URI
  export WERKBANK_TEST_POSTGRES_RESTART="bash $PWD/scripts/postgres-cluster.sh restart $pg_dir"
fi
if [ "${1:-}" = --sanitize ]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --test-dir build-asan -L unit -LE ':(app|eval)$' -E 'Evaluation|^DatabaseCommand\.|^Cases/UtteranceTableCases\.' \
    --output-on-failure \
    -j "$jobs"
  # The dialog's utterance table (738 cases) in one process: as ctest's one process per case
  # under ASan it took 10 minutes of the CI's budget, in one process 4 seconds.
  build-asan/tests/werkbank_dialog_tests --gtest_filter='Cases/UtteranceTableCases.*' --gtest_brief=1
else
  # Everything but the long suite (claims pinned on runs of a minute or more: `ctest
  # --test-dir build -L long`, or `bash scripts/test.sh --long`).
  if [ "${1:-}" = --long ]; then
    ctest --test-dir build --output-on-failure -j "$jobs" -L long
  else
    ctest --test-dir build --output-on-failure -j "$jobs" -LE long
  fi
fi
