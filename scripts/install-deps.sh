#!/usr/bin/env bash
# Installs exactly the Debian packages werkbank needs that are missing, and nothing else.
# A no-op (no apt-get at all) when everything is there. Runs apt-get update only when it
# has something to install. Needs root, or sudo.
set -euo pipefail

packages=(
  cmake g++ make pkg-config ccache
  libopencv-dev libopencv-ml-dev opencv-data
  libeigen3-dev
  libsqlite3-dev libsqlitecpp-dev
  # The database on a PostgreSQL server (libpq), and the server the tests start (.ci/run)
  libpq-dev postgresql
  libboost-graph-dev
  nlohmann-json3-dev
  libcli11-dev
  googletest libgtest-dev
  libbenchmark-dev
  libcpp-httplib-dev
  # Only for the web view's browser test (tests/web/browser_test.py; skipped without them).
  chromium chromium-driver python3-selenium
  # Speech in and out (speech/, optional: without them werkbank builds without speech)
  libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us libespeak-ng-dev
  # libFuzzer targets (tests/fuzz; scripts/fuzz.sh, WERKBANK_FUZZ)
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo=(sudo); else
    echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
