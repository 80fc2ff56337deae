#!/usr/bin/env bash
# README command 1: install what is missing, build, run `werkbank demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/app/werkbank demo "$@"
