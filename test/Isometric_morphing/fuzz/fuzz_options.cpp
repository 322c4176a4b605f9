// libFuzzer harness of the tool's command line: bytes -> arguments (separated by NUL bytes) -> parse_arguments().
// Findings: a crash, a sanitizer report, an exception other than Usage_error, a hang, or settings that break a
// documented limit (tool_options.h) although they were accepted. Build with -DISOMETRIC_MORPHING_FUZZ=ON and
// clang (see scripts/test.sh); run as  fuzz_options CORPUS_COPY -max_total_time=30.

#include "../../../src/tool_options.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace isometric_morph_tool;

void require(bool holds, const char* what)
{
  if(holds) return;
  std::fprintf(stderr, "accepted settings break a limit: %s\n", what);
  std::abort();
}

void check(const Settings& s)
{
  require(!s.times.empty() && s.times.size() <= std::size_t(limits::max_frames), "number of frames");
  for(double t : s.times) {
    require(std::isfinite(t) && std::abs(t) <= limits::max_extrapolated_time, "time range");
    require(s.extrapolate || (t >= 0 && t <= 1), "time outside [0, 1] without --extrapolate");
  }
  require(s.threads >= 1 && s.threads <= unsigned(limits::max_threads), "threads");
  require(s.budget >= 1 && s.budget <= limits::max_budget, "budget");
  require(s.iterations <= std::size_t(limits::max_iterations), "iterations");
  require(s.preview_frames >= 2 && s.preview_frames <= 64, "preview frames");
  require(is_frame_format(s.format) || is_gltf(s.format) || s.format == "none", "format");
  require(!is_gltf(s.format) || s.times.size() <= std::size_t(limits::max_gltf_frames), "glTF frames");
  require(s.duration >= limits::min_duration && s.duration <= limits::max_duration, "duration");
  require(!s.ascii || s.format == "ply", "--ascii without ply");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool silenced = [] {  // --help and --version print to stdout
    std::cout.setstate(std::ios::badbit);
    return true;
  }();
  (void)silenced;
  std::vector<std::string> words{"isometric-morph"};
  std::string word;
  for(std::size_t i = 0; i < size && words.size() < 64; ++i) {
    if(data[i] == 0) {
      words.push_back(word);
      word.clear();
    } else {
      word += char(data[i]);
    }
  }
  words.push_back(word);
  std::vector<char*> argv;
  for(std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);
  try {
    bool exit_now = false;
    const Settings settings = parse_arguments(int(words.size()), argv.data(), exit_now);
    if(!exit_now) check(settings);
  } catch(const Usage_error&) {
  }
  return 0;
}
