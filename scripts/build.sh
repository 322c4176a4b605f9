#!/usr/bin/env bash
# Configures and builds everything (library, tool, Python module, tests, examples, benchmarks) in build/ (or
# $BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
# Every part on, also in a folder that scripts/demo.sh configured with the tool and the examples only.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DISOMETRIC_MORPHING_BUILD_TOOL=ON \
  -DISOMETRIC_MORPHING_BUILD_TESTS=ON -DISOMETRIC_MORPHING_BUILD_EXAMPLES=ON -DISOMETRIC_MORPHING_BUILD_BENCHMARKS=ON \
  -DISOMETRIC_MORPHING_BUILD_DOC=ON -DISOMETRIC_MORPHING_BUILD_PYTHON=ON "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
