// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The table of options of isometric-morph: each row is parsed by its own handler and printed by --help.

#include "tool_options.h"
#include "help_text.h"
#include "option_values.h"
#include "viewer_assets.h"

#include <CGAL/Isometric_morphing.h>
#include <CGAL/Isometric_morphing/internal/method_names.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>

namespace isometric_morph_tool {
namespace {

namespace IM = CGAL::Isometric_morphing;

const char* const version = "0.1.0";

// What the parser collects beside the settings, for the checks between options.
struct Parse_state
{
  Settings settings;
  long frames = defaults::frames;
  bool frames_given = false, preview_frames_given = false, up_given = false, duration_given = false, exit_now = false;
};

// One option: its names, the name of its value (null for a flag), its help text (lines after the first are
// indented under it) and what it does with its value.
struct Option
{
  const char* short_name;  // "" when there is none
  const char* long_name;
  const char* value_name;  // nullptr for a flag
  std::string help;
  std::function<void(Parse_state&, const std::string& name, const std::string& value)> apply;
};

// Every method's name, `automatic` (the last value of the enumeration) last.
std::vector<std::string> method_name_list()
{
  std::vector<std::string> names;
  for(int m = 0; m <= int(IM::Reconstruction_method::automatic); ++m)
    names.push_back(IM::method_name(IM::Reconstruction_method(m)));
  return names;
}

std::string method_names()
{
  std::string names;
  for(const std::string& name : method_name_list()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

// The first lines of -m's help: the methods and the baselines, "a | b | ...", broken before 80 columns.
std::string method_choices()
{
  std::vector<std::string> items = method_name_list();
  items.insert(items.end(), {"linear", "deformation-gradient (default " + std::string(defaults::method) + ")"});
  std::string text, line;
  for(const std::string& item : items) {
    if(!line.empty() && line.size() + 3 + item.size() > 80) {
      text += line + "\n";
      line = "|";
    }
    line += (line.empty() ? "" : line == "|" ? " " : " | ") + item;
  }
  return text + line + "\n";
}

const std::vector<Option>& options()
{
  using S = Parse_state;
  using N = const std::string&;  // the option as typed, for messages
  using V = const std::string&;
  static const std::vector<Option> table = {
    {"-m", "--method", "M",
     method_choices() +
     "polygon: the exact method for triangulated 3D polygons (Theorem 1 of the paper)\n"
     "tree: walk of the dual minimum spanning tree, first position of each vertex\n"
     "average: the same walk, each vertex the mean of its incident faces' copies\n"
     "exponential: the paper's candidate averaging (exponential time, see --budget)\n"
     "least-squares: one global fit of the walk's face triangles (prefactored)\n"
     "refined: the walk's fit where it is exact, else a fit of every face turned by\n"
     "its own interpolated rotation, then local/global iterations\n"
     "gauss-newton: Gauss-Newton steps on the isometric energy (edge lengths and\n"
     "dihedral angles, see --bending-weight) from the better of refined and\n"
     "least-squares, corrected by long fits at 7 times (a setup of seconds)\n"
     "auto: polygon for a triangulated polygon, refined otherwise\n"
     "linear, deformation-gradient: the baselines (linear vertex interpolation; per-face\n"
     "rotation slerp and stretch lerp, one prefactored solve), for comparison",
     [](S& s, N, V v) {
       if(!IM::internal::method_from_name(v) && !is_baseline(v))
         throw Usage_error("unknown method '" + v + "' (expected " + method_names() + ", linear or deformation-gradient)");
       s.settings.method = v;
     }},
    {"", "--budget", "N",
     "largest number of candidate positions of the exponential method, for the whole run\n"
     "(default " + number_text(IM::defaults::candidate_budget) + ", at most " + number_text(limits::max_budget) +
     "; that method computes one frame at a time)",
     [](S& s, N n, V v) { s.settings.budget = double(parse_count(v, n, 1, limits::max_budget)); }},
    {"", "--iterations", "N",
     "largest number of iterations of the refined method (default " +
     std::to_string(IM::defaults::refinement_iterations) + ", at most " + std::to_string(limits::max_iterations) + ")",
     [](S& s, N n, V v) { s.settings.iterations = std::size_t(parse_count(v, n, 0, double(limits::max_iterations))); }},
    {"", "--bending-weight", "W",
     "weight of the dihedral angles against the edge lengths in the energy of the\n"
     "gauss-newton method (default " + number_text(IM::defaults::bending_weight) + ", a finite number of at least 0)",
     [](S& s, N n, V v) {
       const double w = parse_number(v, n);
       if(!(w >= 0))
         throw Usage_error("option " + n + " expects a number of at least 0, got '" + v + "'");
       s.settings.bending_weight = w;
     }},
    {"-n", "--frames", "N",
     "number of frames, at t = k/(N-1), k = 0..N-1 (default " + std::to_string(defaults::frames) +
     ", at least 2, at most " + std::to_string(limits::max_frames) + ";\nat most " +
     std::to_string(limits::max_gltf_frames) + " for gltf and glb)",
     [](S& s, N n, V v) {
       s.frames = parse_count(v, n, 2, double(limits::max_frames));
       s.frames_given = true;
     }},
    {"", "--times", "LIST", "comma-separated times in [0, 1] instead of --frames, e.g. 0,0.25,1",
     [](S& s, N, V v) { s.settings.times = parse_list(v, "--times"); }},
    {"", "--key-times", "LIST",
     "with K poses, the times of the keys: K comma-separated increasing numbers from 0\n"
     "to 1, e.g. 0,0.25,1 for three poses (default: key k at k/(K-1))",
     [](S& s, N, V v) { s.settings.key_times = parse_list(v, "--key-times"); }},
    {"", "--extrapolate", nullptr, "accept --times outside [0, 1], in [-1000, 1000] (two poses only, see below)",
     [](S& s, N, V) { s.settings.extrapolate = true; }},
    {"-o", "--output", "DIR", "output folder (default: " + std::string(defaults::output) + "); created if missing",
     [](S& s, N, V v) { s.settings.output = v; }},
    {"-f", "--format", "F",
     "off | obj | ply | gltf | glb | none (default " + std::string(defaults::format) + "):\n"
     "off, obj, ply: one mesh per frame, DIR/frame_0000.off, ... (text with 17 digits;\n"
     "ply is binary, with the coordinates as doubles, unless --ascii is given); the\n"
     "frame numbers have as many digits as the last one needs, at least 4\n"
     "gltf, glb: one animated glTF 2.0 asset, DIR/morph.gltf with DIR/morph.bin, or\n"
     "DIR/morph.glb: frame 0 as the mesh, one morph target per frame, an animation\n"
     "that plays the frames in order, frame k of N at k/(N-1) of --duration (with -n\n"
     "that is t * duration: a key at its key time * duration; --times are played\n"
     "evenly spaced in the order given); coordinates as floats, inputs within 1e30\n"
     "none: computes the frames without writing them",
     [](S& s, N, V v) {
       if(!is_frame_format(v) && !is_gltf(v) && v != "none")
         throw Usage_error("unknown format '" + v + "' (expected off, obj, ply, gltf, glb or none)");
       s.settings.format = v;
     }},
    {"", "--ascii", nullptr, "text PLY instead of binary (with -f ply)", [](S& s, N, V) { s.settings.ascii = true; }},
    {"", "--duration", "S",
     "seconds from the first frame to the last of the glTF animation (default " + number_text(defaults::duration) +
     ", " + number_text(limits::min_duration) + " to " + number_text(limits::max_duration) + ")",
     [](S& s, N n, V v) {
       s.settings.duration = parse_number(v, n);
       s.duration_given = true;
       if(!(s.settings.duration > 0))
         throw Usage_error("--duration must be positive");
       if(s.settings.duration < limits::min_duration || s.settings.duration > limits::max_duration)
         throw Usage_error("--duration must lie in [" + number_text(limits::min_duration) + ", " +
                           number_text(limits::max_duration) + "] seconds, got " + v);
     }},
    {"", "--overwrite", nullptr,
     "replace the files of an earlier run in DIR (frame_*.off|obj|ply, morph.*) that this run\n"
     "would not write itself; without it such a run is refused, so that no earlier frame is\n"
     "left beside the new ones",
     [](S& s, N, V) { s.settings.overwrite = true; }},
    {"", "--metrics", "FILE", "write a JSON file with timings and the edge-length error of every frame\n"
     "(of the triangulation, diagonals included, when faces were triangulated: \"triangulated_faces\");\n"
     "with keys: \"keys\", \"key_times\", errors against the path's own lengths (see below)",
     [](S& s, N, V v) { s.settings.metrics = v; }},
    {"", "--preview", "FILE",
     "also write a PNG contact sheet of evenly spaced frames, the first and last included:\n"
     "panels of 400 x 300 pixels in rows of at most 4, shaded, one fixed camera",
     [](S& s, N, V v) { s.settings.preview = v; }},
    {"", "--preview-frames", "K",
     "number of frames on the contact sheet (default " + std::to_string(defaults::preview_frames) + ", 2 to 64)",
     [](S& s, N n, V v) {
       s.settings.preview_frames = parse_count(v, n, 2, 64);
       s.preview_frames_given = true;
     }},
    {"", "--up", "AXIS",
     "the model's up axis on the contact sheet and in the viewer's first view: x, y, z,\n"
     "-x, -y or -z (default y, the OBJ and glTF convention; z for most CAD and scanned models)",
     [](S& s, N, V v) {
       const auto up = isometric_morph_preview::up_axis_from_name(v);
       if(!up) throw Usage_error("--up expects x, y, z, -x, -y or -z, got '" + v + "'");
       s.settings.up = *up;
       s.up_given = true;
     }},
    {"", "--viewer", "DIR",
     "also write a page that shows the morph in a browser, from the file system with no\n"
     "network: DIR/index.html (slider, orbit camera, the relative edge-length error of\n"
     "every vertex as colours, the frames' metrics); DIR must be new or empty (with\n"
     "--overwrite an earlier page is replaced); at most 1024 frames",
     [](S& s, N, V v) { s.settings.viewer = v; }},
    {"", "--compare", "METHOD",
     "with --viewer: show the morph by METHOD (any of -m, e.g. linear) beside this\n"
     "one, on one camera and one slider",
     [](S& s, N, V v) {
       if(!IM::internal::method_from_name(v) && !is_baseline(v))
         throw Usage_error("unknown method '" + v + "' for --compare (expected " + method_names() +
                           ", linear or deformation-gradient)");
       s.settings.compare = v;
     }},
    {"", "--check-intersections", nullptr,
     "test every frame for self-intersections; the metrics file gets\n"
     "\"self_intersects\": true|false per frame",
     [](S& s, N, V) { s.settings.check_intersections = true; }},
    {"-j", "--threads", "N",
     "threads for the frames and the gauss-newton setup (default: all\n"
     "cores, at most 256); results do not depend on N",
     [](S& s, N n, V v) { s.settings.threads = unsigned(parse_count(v, n, 1, double(limits::max_threads))); }},
    {"-q", "--quiet", nullptr, "print nothing but errors (no progress)", [](S& s, N, V) { s.settings.quiet = true; }},
    {"-h", "--help", nullptr, "print this help and exit",
     [](S& s, N, V) {
       std::cout << usage_text();
       s.exit_now = true;
     }},
    {"", "--version", nullptr, "print the version and exit",
     [](S& s, N, V) {
       std::cout << "isometric-morph " << version << "\n";
       s.exit_now = true;
     }},
  };
  return table;
}

// Finds the option `name` ("-m" or "--method"), or null.
const Option* find_option(const std::string& name)
{
  for(const Option& option : options())
    if(name == option.long_name || (*option.short_name && name == option.short_name))
      return &option;
  return nullptr;
}

// The checks between options, once all are read.
void check_combination(Parse_state& state, std::size_t positional)
{
  Settings& settings = state.settings;
  if(positional < 2)
    throw Usage_error("expected a SOURCE and a TARGET mesh (or more poses, as keys), got " +
                      std::to_string(positional) + " file name(s)");
  const std::size_t keys = settings.poses.size();
  if(!settings.key_times.empty()) check_key_times(settings.key_times, keys);
  if(keys > 2 && settings.extrapolate)
    throw Usage_error("--extrapolate applies to two poses only: the path through " + std::to_string(keys) +
                      " keys is not extrapolated");
  if(keys > 2 && is_baseline(settings.method))
    throw Usage_error("-m " + settings.method + " interpolates between two poses only, got " + std::to_string(keys) +
                      " (give two files, or a method of the shape space)");
  for(double t : settings.times) {  // the values first: the mistake a user most needs to hear about
    if(keys > 2 && (t < 0 || t > 1))
      throw Usage_error("--times values must lie in [0, 1] with more than two poses (the path through the keys is "
                        "not extrapolated), got " + number_text(t));
    if(!settings.extrapolate && (t < 0 || t > 1))
      throw Usage_error("--times values must lie in [0, 1] (or give --extrapolate), got " + number_text(t));
    if(std::abs(t) > limits::max_extrapolated_time)
      throw Usage_error("--times values must lie in [-1000, 1000] with --extrapolate (beyond, rounding makes the "
                        "frames and their metrics inaccurate), got " + number_text(t));
  }
  if(!settings.times.empty() && state.frames_given)
    throw Usage_error("give either --frames or --times, not both");
  if(state.preview_frames_given && settings.preview.empty())
    throw Usage_error("--preview-frames needs --preview FILE");
  if(state.up_given && settings.preview.empty() && settings.viewer.empty())
    throw Usage_error("--up needs --preview FILE or --viewer DIR");
  if(settings.times.empty())
    for(long k = 0; k < state.frames; ++k) settings.times.push_back(double(k) / double(state.frames - 1));
  if(settings.ascii && settings.format != "ply")
    throw Usage_error("--ascii applies to -f ply only");
  if(state.duration_given && !is_gltf(settings.format))
    throw Usage_error("--duration applies to -f gltf and -f glb only");
  if(is_gltf(settings.format) && settings.times.size() > std::size_t(limits::max_gltf_frames))
    throw Usage_error("-f " + settings.format + " holds at most " + std::to_string(limits::max_gltf_frames) +
                      " frames (its animation weights grow as frames squared), got " +
                      std::to_string(settings.times.size()));
  if(!settings.compare.empty() && settings.viewer.empty())
    throw Usage_error("--compare needs --viewer DIR");
  if(!settings.compare.empty() && settings.compare == settings.method)
    throw Usage_error("--compare " + settings.compare + " is the morph's own method: compare with another one");
  if(keys > 2 && is_baseline(settings.compare))
    throw Usage_error("--compare " + settings.compare + " interpolates between two poses only, got " +
                      std::to_string(keys));
  if(!settings.viewer.empty() && settings.times.size() > std::size_t(limits::max_gltf_frames))
    throw Usage_error("--viewer shows at most " + std::to_string(limits::max_gltf_frames) + " frames, got " +
                      std::to_string(settings.times.size()));
  if(!settings.viewer.empty() && !viewer_is_built())
    throw Usage_error("--viewer: this isometric-morph was built without the viewer's three.js (run "
                      "scripts/install-deps.sh, then build it again)");
  if(settings.threads == 0)
    settings.threads = std::max(1u, std::min(std::thread::hardware_concurrency(), unsigned(limits::max_threads)));
}

} // namespace

std::string usage_text()
{
  const std::size_t column = 22;  // where the help of every option starts
  std::string text = help_head;
  for(const Option& option : options()) {
    std::string names = std::string("  ") + (*option.short_name ? std::string(option.short_name) + ", " : "    ") +
                        option.long_name + (option.value_name ? std::string(" ") + option.value_name : "");
    names += names.size() < column ? std::string(column - names.size(), ' ') : "  ";
    std::istringstream help(option.help);
    std::string line;
    for(bool first = true; std::getline(help, line); first = false)
      text += (first ? names : std::string(column, ' ')) + line + "\n";
  }
  return text + help_tail;
}

Settings parse_arguments(int argc, char** argv, bool& exit_now)
{
  Parse_state state;
  std::size_t positional = 0;
  for(int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if(arg.size() < 2 || arg[0] != '-') {
      state.settings.poses.push_back(arg);
      ++positional;
      continue;
    }
    // An attached value: --name=value, or -jVALUE for a short option that takes one.
    std::string attached;
    bool has_attached = false;
    const Option* option = find_option(arg);
    if(!option && arg.compare(0, 2, "--") == 0 && arg.find('=') != std::string::npos) {
      option = find_option(arg.substr(0, arg.find('=')));
      has_attached = option != nullptr;
      attached = arg.substr(arg.find('=') + 1);
      if(has_attached) arg = option->long_name;
    } else if(!option && arg[1] != '-') {
      option = find_option(arg.substr(0, 2));
      has_attached = option != nullptr && option->value_name != nullptr;
      if(!has_attached) option = nullptr;
      attached = arg.substr(2);
    }
    if(!option)
      throw Usage_error("unknown option '" + arg + "'");
    if(!option->value_name && has_attached)
      throw Usage_error("option " + std::string(option->long_name) + " takes no value");
    std::string value = attached;
    if(option->value_name && !has_attached) {
      if(i + 1 >= argc)
        throw Usage_error("option " + arg + " needs a value");
      value = argv[++i];
    }
    option->apply(state, arg, value);
    if(state.exit_now) {
      exit_now = true;
      return state.settings;
    }
  }
  check_combination(state, positional);
  return state.settings;
}

} // namespace isometric_morph_tool
