#!/usr/bin/env bash
# Installs the Python module isometric_morphing for Debian's python3, in one command: the Debian packages it needs,
# a build of the module alone (in build-python/), and the module under PREFIX (default /usr/local, whose
# lib/python3.11/dist-packages Debian's python3 reads). Then: python3 -c "import isometric_morphing".
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --python
cmake -S . -B build-python -DCMAKE_BUILD_TYPE=Release -DISOMETRIC_MORPHING_BUILD_PYTHON=ON \
  -DISOMETRIC_MORPHING_BUILD_TOOL=OFF -DISOMETRIC_MORPHING_BUILD_TESTS=OFF -DISOMETRIC_MORPHING_BUILD_EXAMPLES=OFF \
  -DISOMETRIC_MORPHING_BUILD_BENCHMARKS=OFF -DISOMETRIC_MORPHING_BUILD_DOC=OFF >/dev/null
cmake --build build-python -j"$(nproc)" --target isometric_morphing_python
cmake --install build-python --prefix "${PREFIX:-/usr/local}" --component python
