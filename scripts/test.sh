#!/usr/bin/env bash
# Installs what is missing, builds everything, runs every test with ctest and builds the documentation; then
# runs the whole test suite again under AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitize/), and
# the fuzzers (input files and command line) for a bounded time (build-fuzz/, clang's libFuzzer). Exits non-zero on any failure.
# FUZZ_SECONDS (default 60) sets the fuzzing time; 0 skips the fuzzer.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
start=$SECONDS
part() { echo "== $1 done in $((SECONDS - start)) s"; start=$SECONDS; }

scripts/build.sh
(cd build && ctest --output-on-failure)
cmake --build build --target doc
part "release build, tests and documentation"

# A sanitizer report fails its test: -fno-sanitize-recover=all stops at the first one, and exit code 66 tells
# it apart from the tool's exit code 1 for bad input.
export ASAN_OPTIONS=exitcode=66:detect_leaks=1 UBSAN_OPTIONS=exitcode=66:print_stacktrace=1
# Leaks are searched in our code only: OSMesa keeps its process-wide state until exit (see lsan.supp).
export LSAN_OPTIONS=suppressions="$PWD/test/Isometric_morphing/lsan.supp":print_suppressions=0
# -O1 -g1: about a third faster to compile than -O2 -g, with line numbers in the reports. The examples are left
# out here (ctest ran them above; what they call, the tests call too), which keeps CI well inside its time, and
# so is the Python module (an instrumented module cannot load into Debian's uninstrumented python3; what it
# calls, the tool's tests call too). This build has no TBB: the tests run the loops' one-thread path as well.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DISOMETRIC_MORPHING_SANITIZE=ON -DISOMETRIC_MORPHING_WITH_TBB=OFF \
  -DISOMETRIC_MORPHING_BUILD_BENCHMARKS=OFF -DISOMETRIC_MORPHING_BUILD_DOC=OFF \
  -DISOMETRIC_MORPHING_BUILD_EXAMPLES=OFF -DISOMETRIC_MORPHING_BUILD_PYTHON=OFF >/dev/null
cmake --build build-sanitize -j"$(nproc)"
(cd build-sanitize && ctest --output-on-failure)
part "sanitizer build and tests"

fuzz_seconds=${FUZZ_SECONDS:-60}
# Runs the fuzzer $1 on a copy of the seeds in $2 (it adds what it finds to its corpus) for $3 seconds.
fuzz() {
  local work
  work=$(mktemp -d)
  cp "$2"/* "$work/"
  mkdir "$work/artifacts"
  if ! build-fuzz/bin/"$1" "$work" -max_total_time="$3" -timeout=10 -rss_limit_mb=4096 \
       -artifact_prefix="$work/artifacts/" -print_final_stats=1 >"$work/log.txt" 2>&1; then
    tail -n 60 "$work/log.txt"
    mkdir -p fuzz-findings
    cp "$work"/artifacts/* fuzz-findings/ 2>/dev/null || true
    echo "the fuzzer $1 found a problem: the input is in fuzz-findings/ (rerun: build-fuzz/bin/$1 FILE)"
    rm -rf "$work"
    exit 1
  fi
  grep -E "^stat::number_of_executed_units|^Done" "$work/log.txt" || true
  rm -rf "$work"
}
if [ "$fuzz_seconds" -gt 0 ]; then
  cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DISOMETRIC_MORPHING_FUZZ=ON \
    -DISOMETRIC_MORPHING_BUILD_BENCHMARKS=OFF -DISOMETRIC_MORPHING_BUILD_DOC=OFF -DISOMETRIC_MORPHING_BUILD_PYTHON=OFF \
    -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE >/dev/null
  cmake --build build-fuzz -j"$(nproc)" --target fuzz_pose_pair fuzz_options
  fuzz fuzz_pose_pair test/Isometric_morphing/fuzz/corpus "$fuzz_seconds"
  # The command line: half the time, since its parser is small.
  fuzz fuzz_options test/Isometric_morphing/fuzz/options_corpus "$(( (fuzz_seconds + 1) / 2 ))"
  part "fuzzing for $fuzz_seconds + $(( (fuzz_seconds + 1) / 2 )) s"
fi
echo "all tests passed; documentation in build/doc/Isometric_morphing/html/index.html"
