#!/usr/bin/env bash
# Installs the Debian packages the project needs, only those missing (Debian 12, run as root or with sudo), and the
# Khronos glTF validator (npm package, in tools/gltf-validator/) that the tests of the glTF output run.
set -euo pipefail
# clang and libclang-rt-14-dev: the fuzzer (libFuzzer) of scripts/test.sh; libjs-mathjax: the manual's formulas,
# offline; nlohmann-json3-dev: the tool's metrics.
packages=(g++ cmake make libcgal-dev libeigen3-dev libboost-graph-dev libboost-test-dev libgmp-dev libmpfr-dev doxygen
          pkg-config libosmesa6-dev libstb-dev libtinygltf-dev clang libclang-rt-14-dev libjs-mathjax nlohmann-json3-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node and npm may come from elsewhere than Debian: Debian's only when the commands are missing.
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# The validator at the version of package-lock.json; npm ls fails when it is missing or another version.
cd "$(dirname "$0")/../tools/gltf-validator"
npm ls --depth=0 >/dev/null 2>&1 || npm ci --no-audit --no-fund
