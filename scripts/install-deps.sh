#!/usr/bin/env bash
# Installs the Debian packages the project needs, only those missing (Debian 12, run as root or with sudo).
set -euo pipefail
# clang and libclang-rt-14-dev: the fuzzer (libFuzzer) of scripts/test.sh.
packages=(g++ cmake make libcgal-dev libeigen3-dev libboost-graph-dev libboost-test-dev libgmp-dev libmpfr-dev doxygen
          clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
