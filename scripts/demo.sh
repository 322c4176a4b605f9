#!/usr/bin/env bash
# Installs what is missing, builds, and morphs the built-in example of the paper's Figure 2: the strip on
# y = sin x morphed to the strip on y = -sin x. Frames and a metrics file go to out/demo/. Only what the demo
# runs is installed and built (the tool and the example, in build/); scripts/build.sh and scripts/test.sh build
# the rest there.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --tool
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DISOMETRIC_MORPHING_BUILD_TOOL=ON \
  -DISOMETRIC_MORPHING_BUILD_EXAMPLES=ON -DISOMETRIC_MORPHING_BUILD_TESTS=OFF \
  -DISOMETRIC_MORPHING_BUILD_BENCHMARKS=OFF -DISOMETRIC_MORPHING_BUILD_DOC=OFF -DISOMETRIC_MORPHING_BUILD_PYTHON=OFF \
  >/dev/null
cmake --build build -j"$(nproc)" --target isometric-morph polygon_strip_morph
mkdir -p out/demo
# The example program writes the two poses of the strip (and its own frames) to out/demo/example/.
build/bin/polygon_strip_morph out/demo/example 11 >/dev/null
build/bin/isometric-morph out/demo/example/strip_source.off out/demo/example/strip_target.off \
  --frames 11 --output out/demo/frames --metrics out/demo/metrics.json
echo "frames:  $(pwd)/out/demo/frames/frame_0000.off .. frame_0010.off"
echo "metrics: $(pwd)/out/demo/metrics.json"
