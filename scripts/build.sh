#!/usr/bin/env bash
# Configures and builds werkbank. Usage: scripts/build.sh [--sanitize]
#   (default)    Release build in build/
#   --sanitize   -fsanitize=address,undefined build in build-asan/: the modules' test binaries
#                (not the app's or eval's), the libraries as unity builds
set -euo pipefail
cd "$(dirname "$0")/.."

mode=release
for arg in "$@"; do
  case "$arg" in
    --sanitize) mode=sanitize ;;
    *) echo "build.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

jobs=$(nproc 2>/dev/null || echo 2)
# ccache (installed by install-deps.sh) makes rebuilds and repeated CI runs cheap; the base
# directory lets clones at other paths share the cache. WERKBANK_CCACHE=0 turns it off.
launcher=""
if [ "${WERKBANK_CCACHE:-1}" != 0 ] && command -v ccache >/dev/null 2>&1; then
  launcher=ccache
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
fi
if [ "$mode" = sanitize ]; then
  dir=build-asan
  # -O1 without debug info: quick to compile, assertions on, the usual level for ASan.
  # The modules' own test binaries only (app and eval tests run the real binary and whole
  # evaluations: the normal build runs them); the libraries as unity builds.
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 -DWERKBANK_SANITIZE=ON \
    -DWERKBANK_BUILD_BENCHMARKS=OFF -DWERKBANK_UNITY_LIBRARIES=ON \
    -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" >/dev/null
  targets=()
  for m in core assembly reasoning perception sim db dialog pipeline scenarios; do
    targets+=("werkbank_${m}_tests")
  done
  cmake --build "$dir" -j "$jobs" --target "${targets[@]}"
  exit 0
else
  dir=build
  # WERKBANK_UNITY_LIBRARIES=1 in the environment (CI sets it) compiles each module library as
  # a unity build; the default compiles file by file, as the benchmarks were measured.
  unity=OFF
  if [ "${WERKBANK_UNITY_LIBRARIES:-0}" = 1 ]; then unity=ON; fi
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DWERKBANK_UNITY_LIBRARIES="$unity" \
    -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" >/dev/null
fi
cmake --build "$dir" -j "$jobs"
