#!/usr/bin/env bash
# Installs the Debian packages the project needs, only those missing (Debian 12, run as root or with sudo), the
# Khronos glTF validator (npm package, in tools/gltf-validator/) that the tests of the glTF output run, and
# three.js (npm package, in tools/viewer/), which the tool's viewer page is built with.
# With --tool: only what the library, the tool and the examples need (scripts/demo.sh), no validator and no
# three.js (the tool is then built without --viewer).
# With --python: only what the library and the Python module need (scripts/install-python.sh), no validator.
set -euo pipefail
mode=${1:-all}
case "$mode" in all | --tool | --python) ;; *) echo "usage: $0 [--tool | --python]" >&2; exit 2 ;; esac
# The library (CGAL, Eigen, Boost.Graph; TBB: its parallel loops).
packages=(g++ cmake make libcgal-dev libeigen3-dev libboost-graph-dev libgmp-dev libmpfr-dev libtbb-dev pkg-config)
# The tool (OSMesa and stb: --preview; nlohmann-json3-dev: the metrics and the glTF asset).
[ "$mode" = --python ] || packages+=(libosmesa6-dev libstb-dev nlohmann-json3-dev)
# The Python module (pybind11, Debian's python3 with numpy).
[ "$mode" = --tool ] || packages+=(pybind11-dev python3-dev python3-numpy nlohmann-json3-dev)
# The tests (Boost.Test; pytest: the Python module's; matplotlib: its example's plot; tinygltf: reading the glTF
# assets back; strace: the tool's flushes before its renames; chromium: the viewer page, headless), the
# documentation (doxygen, libjs-mathjax: its formulas offline), and the fuzzer of scripts/test.sh (clang and
# libclang-rt-14-dev: libFuzzer).
[ "$mode" = all ] && packages+=(libboost-test-dev python3-pytest python3-matplotlib libtinygltf-dev strace chromium
                                doxygen libjs-mathjax clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node and npm may come from elsewhere than Debian: Debian's only when the commands are missing.
if [ "$mode" = all ]; then
  command -v node >/dev/null || missing+=(nodejs)
  command -v npm >/dev/null || missing+=(npm)
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
[ "$mode" = all ] || exit 0
# The validator and the viewer's three.js at the versions of their package-lock.json; npm ls fails when one is
# missing or another version.
for tool in gltf-validator viewer; do
  (cd "$(dirname "$0")/../tools/$tool" && { npm ls --depth=0 >/dev/null 2>&1 || npm ci --no-audit --no-fund; })
done
