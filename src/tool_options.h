// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command line of isometric-morph: its settings, its documented limits, and one table of options that
// drives both the parser and --help, so that the two cannot drift apart.

#ifndef ISOMETRIC_MORPHING_SRC_TOOL_OPTIONS_H
#define ISOMETRIC_MORPHING_SRC_TOOL_OPTIONS_H

#include "contact_sheet.h"  // Up_axis

#include <CGAL/Isometric_morphing/parameters.h>  // the library's defaults

#include <stdexcept>
#include <string>
#include <vector>

namespace isometric_morph_tool {

// The limits of the tool, listed in the manual's section "Input Validation and Numerical Guarantees". Each keeps a
// run's memory and numbers within a range the tool can promise: memory predictable from the input and the
// options, every number written finite in its type.
namespace limits {
constexpr long max_frames = 100000;           // -n and the number of --times values
constexpr long max_gltf_frames = 1024;        // glTF's one-hot weights grow as frames squared (4 MB at 1024)
constexpr long max_threads = 256;             // -j
constexpr double max_budget = 1e8;            // --budget: candidate positions of the whole run (~3 GB)
constexpr long max_iterations = 10000;        // --iterations
constexpr double max_extrapolated_time = 1e3; // |t| with --extrapolate: the metrics stay accurate (error ~ |t| eps)
constexpr double min_duration = 1e-3;         // --duration, seconds: key times finite and increasing as floats
constexpr double max_duration = 1e6;
constexpr double max_gltf_coordinate = 1e30;  // |input coordinate| for -f gltf/glb: frames stay finite as floats
} // namespace limits

// The defaults of the tool's own options; the library's come from CGAL::Isometric_morphing::defaults. Settings
// and --help both read them.
namespace defaults {
const char* const method = "auto";
constexpr long frames = 11;
const char* const output = "frames";
const char* const format = "off";
constexpr double duration = 2;      // of the glTF animation, seconds
constexpr long preview_frames = 6;
} // namespace defaults

// A mistake on the command line: exit code 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// What the command line asks for.
struct Settings
{
  std::vector<std::string> poses;  // the input files, in order: SOURCE TARGET, or the keys POSE0 POSE1 ...
  std::vector<double> key_times;   // --key-times; empty: the keys at k / (K - 1)
  std::string method = defaults::method;
  double budget = CGAL::Isometric_morphing::defaults::candidate_budget;
  std::size_t iterations = CGAL::Isometric_morphing::defaults::refinement_iterations;  // of the refined method
  double bending_weight = CGAL::Isometric_morphing::defaults::bending_weight;          // of the gauss-newton method
  double tolerance = CGAL::Isometric_morphing::defaults::refinement_tolerance;  // of refined (Python's; no option)
  std::vector<double> times;
  std::string output = defaults::output;
  std::string format = defaults::format;
  bool ascii = false;       // text PLY
  double duration = defaults::duration;  // of the glTF animation, seconds
  std::string metrics;
  std::string preview;
  std::string viewer;   // --viewer: the folder of the page
  std::string compare;  // --compare: the method shown beside, on the page
  long preview_frames = defaults::preview_frames;
  isometric_morph_preview::Up_axis up;  // of the preview: y by default
  bool check_intersections = false;
  bool extrapolate = false;
  bool overwrite = false;   // replace an earlier run's set of files in the output folder
  unsigned threads = 0;
  bool quiet = false;
};

// The baselines of the benchmark, selectable for comparison.
inline bool is_baseline(const std::string& method) { return method == "linear" || method == "deformation-gradient"; }
// Whether `format` is written as one mesh file per frame, with `format` as the file extension.
inline bool is_frame_format(const std::string& format) { return format == "off" || format == "obj" || format == "ply"; }
inline bool is_gltf(const std::string& format) { return format == "gltf" || format == "glb"; }

// Returns the settings, or throws Usage_error; sets `exit_now` after printing --help or --version.
Settings parse_arguments(int argc, char** argv, bool& exit_now);

// The text of --help, made from the table of options.
std::string usage_text();

} // namespace isometric_morph_tool

#endif
