#!/usr/bin/env bash
# Set-up and a release build in build/ (two jobs: GiNaC code is heavy on a 2-core machine).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j2
