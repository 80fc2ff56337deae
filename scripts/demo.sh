#!/usr/bin/env bash
# README command 1: install what is missing, build, run `werkbank demo`; then, when the shared
# real clips are there (../shared/data, or $WERKBANK_SHARED_DATA), `werkbank run` on one of
# them with its hands drawn by `werkbank report` (skipped with a message when they are not).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/app/werkbank demo "$@"

# A real clip: clip 2 of the Something-Else frames (a validation clip, 12 frames per second).
shared="${WERKBANK_SHARED_DATA:-$PWD/../shared/data}"
clip="$shared/person/something-else/videos/2"
echo
if [ ! -d "$clip" ]; then
  echo "demo: the real clip is skipped: $clip is absent (the shared data; set WERKBANK_SHARED_DATA)"
  exit 0
fi
out="$(mktemp -d)"
echo "demo: werkbank run on a real clip ($clip), recorded in $out/run"
if ./build/app/werkbank run --person "$clip" --fps 12 --record "$out/run" >/dev/null &&
  ./build/app/werkbank report "$out/run" --out "$out/report.html"; then
  frames=$(grep -c '"stream":"hands"' "$out/run/hands.jsonl" || true)
  with_hand=$(grep -c '"hand":"' "$out/run/hands.jsonl" || true)
  echo "demo: the person camera tracked hands in $with_hand of $frames frames; against the" \
    "clip's annotated hand boxes (scripts/score-hands.py --any: a hand inside the box):"
  cp "$out/run/hands.jsonl" "$out/2.hands.jsonl"
  python3 scripts/score-hands.py --data "$shared/person/something-else" --hands "$out" \
    --clips 2 --any || true
  echo "demo: open $out/report.html (\"Hand trajectories\": the hands drawn over a frame of the" \
    "clip)"
else
  echo "demo: werkbank run or report failed on the real clip (see above)"
fi
