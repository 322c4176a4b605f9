#!/usr/bin/env bash
# Installs what is missing, builds everything, runs every test with ctest and builds the documentation.
# Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
(cd build && ctest --output-on-failure)
cmake --build build --target doc
echo "all tests passed; documentation in build/doc/Isometric_morphing/html/index.html"
