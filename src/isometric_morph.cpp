// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// isometric-morph: morphs between two poses of one triangle mesh along the shape space of Bose et al.
// Exit codes: 0 success, 1 bad input or processing error, 2 usage error.

#include <CGAL/Isometric_morphing.h>

#include "contact_sheet.h"
#include "frame_files.h"
#include "gltf_animation_writer.h"
#include "pose_pair_io.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

namespace IM = CGAL::Isometric_morphing;
namespace fs = std::filesystem;
using isometric_morph_io::Kernel;
using isometric_morph_io::Mesh;
using isometric_morph_io::Point;
using isometric_morph_io::Vertex;

const char* const version = "0.1.0";

const char* const usage_text =
  "usage: isometric-morph SOURCE TARGET [options]\n"
  "\n"
  "Morphs between two poses of one triangle mesh (same vertices, same faces in the same order) along a\n"
  "straight line of the shape space of Bose, O'Rourke, Shu and Wuhrer (2008): edge lengths interpolate\n"
  "linearly, face normals by spherical linear interpolation. SOURCE and TARGET may be OFF, OBJ, PLY or STL.\n"
  "\n"
  "options:\n"
  "  -m, --method M      polygon | tree | average | exponential | least-squares | refined | auto\n"
  "                      | linear | deformation-gradient (default auto)\n"
  "                      polygon: the exact method for triangulated 3D polygons (Theorem 1 of the paper)\n"
  "                      tree: walk of the dual minimum spanning tree, first position of each vertex\n"
  "                      average: the same walk, each vertex the mean of its incident faces' copies\n"
  "                      exponential: the paper's candidate averaging (exponential time, see --budget)\n"
  "                      least-squares: one global fit of the walk's face triangles (prefactored)\n"
  "                      refined: the walk's fit where it is exact, else a fit of every face turned by\n"
  "                      its own interpolated rotation, then local/global iterations\n"
  "                      auto: polygon for a triangulated polygon, refined otherwise\n"
  "                      linear, deformation-gradient: the baselines (linear vertex interpolation; per-face\n"
  "                      rotation slerp and stretch lerp, one prefactored solve), for comparison\n"
  "      --budget N      largest number of candidate positions of the exponential method (default 1e7)\n"
  "      --iterations N  largest number of iterations of the refined method (default 1)\n"
  "  -n, --frames N      number of frames, at t = k/(N-1), k = 0..N-1 (default 11, at least 2)\n"
  "      --times LIST    comma-separated times in [0, 1] instead of --frames, e.g. 0,0.25,1\n"
  "      --extrapolate   accept --times outside [0, 1] (see below)\n"
  "  -o, --output DIR    output folder (default: frames); created if missing\n"
  "  -f, --format F      off | obj | ply | gltf | glb | none (default off):\n"
  "                      off, obj, ply: one mesh per frame, DIR/frame_0000.off, ... (text with 17 digits;\n"
  "                      ply is binary, with the coordinates as doubles, unless --ascii is given)\n"
  "                      gltf, glb: one animated glTF 2.0 asset, DIR/morph.gltf with DIR/morph.bin, or\n"
  "                      DIR/morph.glb: frame 0 as the mesh, one morph target per frame, an animation\n"
  "                      that plays the frames in order (coordinates as floats)\n"
  "                      none: computes the frames without writing them\n"
  "      --ascii         text PLY instead of binary (with -f ply)\n"
  "      --duration S    seconds from the first frame to the last of the glTF animation (default 2)\n"
  "      --metrics FILE  write a JSON file with timings and the edge-length error of every frame\n"
  "      --preview FILE  also write a PNG contact sheet of evenly spaced frames, the first and last included:\n"
  "                      panels of 400 x 300 pixels in rows of at most 4, shaded, one fixed camera\n"
  "      --preview-frames K  number of frames on the contact sheet (default 6, 2 to 64)\n"
  "      --check-intersections  test every frame for self-intersections; the metrics file gets\n"
  "                      \"self_intersects\": true|false per frame\n"
  "  -j, --threads N     frames computed in parallel (default: all cores); results do not depend on N\n"
  "  -q, --quiet         print nothing but errors (no progress)\n"
  "  -h, --help          print this help and exit\n"
  "      --version       print the version and exit\n"
  "\n"
  "Progress goes to stderr: a bar redrawn in place on a terminal, one line 'frame k/N done' otherwise.\n"
  "\n"
  "Extrapolation: a time t outside [0, 1] continues the same straight line of the shape space beyond the\n"
  "source (t < 0) or the target (t > 1): every edge length changes at the same rate as from source to\n"
  "target, every face normal keeps turning along the same great circle at the same angular speed. An\n"
  "isometric pair stays isometric; otherwise a length soon reaches zero or a face's lengths no longer\n"
  "form a triangle, and such a time is refused with an error.\n"
  "\n"
  "examples:\n"
  "  isometric-morph strip_source.off strip_target.off -n 21 -o frames --metrics metrics.json\n"
  "  isometric-morph finger0.ply finger1.ply -n 41 -f glb -o anim   (then open anim/morph.glb in a viewer)\n";

// The baselines of the benchmark, selectable for comparison.
bool is_baseline(const std::string& method) { return method == "linear" || method == "deformation-gradient"; }

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Settings
{
  std::string source, target;
  std::string method = "auto";
  double budget = 1e7;
  long iterations = -1;        // the library's default
  std::vector<double> times;
  std::string output = "frames";
  std::string format = "off";
  bool ascii = false;       // text PLY
  double duration = 2;      // of the glTF animation, seconds
  std::string metrics;
  std::string preview;
  long preview_frames = 6;
  bool check_intersections = false;
  bool extrapolate = false;
  unsigned threads = 0;
  bool quiet = false;
};

// Parses a whole string as a number; anything else (empty, trailing characters, nan, inf) is a usage error.
double parse_number(const std::string& text, const std::string& option)
{
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch(const std::exception&) {
    used = 0;
  }
  if(used == 0 || used != text.size() || !std::isfinite(value))
    throw Usage_error("option " + option + " expects a number, got '" + text + "'");
  return value;
}

long parse_count(const std::string& text, const std::string& option, long minimum)
{
  const double value = parse_number(text, option);
  if(value != std::floor(value) || value < minimum || value > 1e12)
    throw Usage_error("option " + option + " expects a whole number of at least " + std::to_string(minimum) +
                      ", got '" + text + "'");
  return long(value);
}

std::vector<double> parse_times(const std::string& text)
{
  std::vector<double> times;
  std::stringstream list(text);
  std::string item;
  while(std::getline(list, item, ',')) {
    times.push_back(parse_number(item, "--times"));
  }
  if(times.empty() || text.back() == ',')
    throw Usage_error("--times expects a comma-separated list of numbers, got '" + text + "'");
  return times;
}

// Returns the settings, or throws Usage_error; sets `exit_now` for --help and --version.
Settings parse_arguments(int argc, char** argv, bool& exit_now)
{
  Settings settings;
  std::vector<std::string> positional;
  long frames = 11;
  bool frames_given = false, preview_frames_given = false, duration_given = false;
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc)
        throw Usage_error("option " + arg + " needs a value");
      return argv[++i];
    };
    if(arg == "-h" || arg == "--help") {
      std::cout << usage_text;
      exit_now = true;
      return settings;
    } else if(arg == "--version") {
      std::cout << "isometric-morph " << version << "\n";
      exit_now = true;
      return settings;
    } else if(arg == "-m" || arg == "--method") {
      settings.method = value();
      if(!IM::method_from_name(settings.method) && !is_baseline(settings.method)) {
        std::string names;  // every method, `automatic` being the last of the enumeration
        for(int m = 0; m <= int(IM::Reconstruction_method::automatic); ++m)
          names += std::string(m ? ", " : "") + IM::method_name(IM::Reconstruction_method(m));
        throw Usage_error("unknown method '" + settings.method + "' (expected " + names +
                          ", linear or deformation-gradient)");
      }
    } else if(arg == "--iterations") {
      settings.iterations = parse_count(value(), arg, 0);
    } else if(arg == "--budget") {
      settings.budget = double(parse_count(value(), arg, 1));
    } else if(arg == "-n" || arg == "--frames") {
      frames = parse_count(value(), arg, 2);
      frames_given = true;
    } else if(arg == "--times") {
      settings.times = parse_times(value());
    } else if(arg == "-o" || arg == "--output") {
      settings.output = value();
    } else if(arg == "-f" || arg == "--format") {
      settings.format = value();
      if(!isometric_morph_io::is_frame_file_format(settings.format) && settings.format != "gltf" &&
         settings.format != "glb" && settings.format != "none")
        throw Usage_error("unknown format '" + settings.format + "' (expected off, obj, ply, gltf, glb or none)");
    } else if(arg == "--ascii") {
      settings.ascii = true;
    } else if(arg == "--duration") {
      settings.duration = parse_number(value(), arg);
      duration_given = true;
      if(!(settings.duration > 0))
        throw Usage_error("--duration must be positive");
    } else if(arg == "--check-intersections") {
      settings.check_intersections = true;
    } else if(arg == "--extrapolate") {
      settings.extrapolate = true;
    } else if(arg == "--metrics") {
      settings.metrics = value();
    } else if(arg == "--preview") {
      settings.preview = value();
    } else if(arg == "--preview-frames") {
      settings.preview_frames = parse_count(value(), arg, 2);
      if(settings.preview_frames > 64)
        throw Usage_error("--preview-frames must be at most 64, got " + std::to_string(settings.preview_frames));
      preview_frames_given = true;
    } else if(arg == "-j" || arg == "--threads") {
      settings.threads = unsigned(parse_count(value(), arg, 1));
    } else if(arg == "-q" || arg == "--quiet") {
      settings.quiet = true;
    } else if(arg.size() > 1 && arg[0] == '-') {
      throw Usage_error("unknown option '" + arg + "'");
    } else {
      positional.push_back(arg);
    }
  }
  if(positional.size() != 2)
    throw Usage_error("expected a SOURCE and a TARGET mesh, got " + std::to_string(positional.size()) +
                      " file name(s)");
  settings.source = positional[0];
  settings.target = positional[1];
  for(double t : settings.times)  // the values first: the mistake a user most needs to hear about
    if(!settings.extrapolate && (t < 0 || t > 1))
      throw Usage_error("--times values must lie in [0, 1] (or give --extrapolate), got " +
                        (std::ostringstream() << t).str());
  if(!settings.times.empty() && frames_given)
    throw Usage_error("give either --frames or --times, not both");
  if(preview_frames_given && settings.preview.empty())
    throw Usage_error("--preview-frames needs --preview FILE");
  if(settings.times.empty())
    for(long k = 0; k < frames; ++k) settings.times.push_back(double(k) / double(frames - 1));
  if(settings.ascii && settings.format != "ply")
    throw Usage_error("--ascii applies to -f ply only");
  if(duration_given && settings.format != "gltf" && settings.format != "glb")
    throw Usage_error("--duration applies to -f gltf and -f glb only");
  if(settings.threads == 0)
    settings.threads = std::max(1u, std::thread::hardware_concurrency());
  return settings;
}

std::string json_number(double x)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

struct Frame_report
{
  double t = 0;
  double seconds = 0;
  IM::Length_error error;
  double off_tree_share = 0;      // share of the squared relative length error on edges off the tree
  double dihedral_deviation = 0;  // mean, in degrees
  bool self_intersects = false;   // with --check-intersections only
};

// Renames a completely written temporary file to its final name, or removes it and throws.
void commit(const fs::path& temporary, const fs::path& path, const std::string& what)
{
  std::error_code error;
  fs::rename(temporary, path, error);
  if(error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot write the " + what + " '" + path.string() + "': " + error.message());
  }
}

void write_metrics(const std::string& file, const std::string& method, const Mesh& mesh, double setup_seconds,
                   const std::vector<Frame_report>& frames, bool with_intersections)
{
  double geometry_seconds = 0;
  for(const Frame_report& frame : frames) geometry_seconds += frame.seconds;
  std::ostringstream json;
  json << "{\n  \"method\": \"" << method << "\",\n  \"vertices\": " << num_vertices(mesh)
       << ",\n  \"faces\": " << num_faces(mesh) << ",\n  \"setup_seconds\": " << json_number(setup_seconds)
       << ",\n  \"seconds_per_frame\": " << json_number(geometry_seconds / double(frames.size()))
       << ",\n  \"frames\": [";
  for(std::size_t k = 0; k < frames.size(); ++k)
    json << (k ? ",\n" : "\n") << "    {\"t\": " << json_number(frames[k].t)
         << ", \"rms_rel_length_error\": " << json_number(frames[k].error.rms)
         << ", \"max_rel_length_error\": " << json_number(frames[k].error.max)
         << ", \"off_tree_error_share\": "
         << (std::isnan(frames[k].off_tree_share) ? "null" : json_number(frames[k].off_tree_share))  // baselines
         << ", \"mean_dihedral_deviation_degrees\": " << json_number(frames[k].dihedral_deviation)
         << (with_intersections ? frames[k].self_intersects ? ", \"self_intersects\": true" : ", \"self_intersects\": false" : "")
         << "}";
  json << "\n  ]\n}\n";

  const fs::path temporary = fs::path(file).string() + ".partial";
  {
    std::ofstream out(temporary);
    out << json.str();
    if(!out.flush()) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error("cannot write the metrics file '" + file + "'");
    }
  }
  commit(temporary, file, "metrics file");
}

bool same_file(const fs::path& a, const std::string& b)
{
  std::error_code error;
  return fs::exists(a, error) && fs::equivalent(a, b, error);
}

// Reports finished frames on stderr (called under a lock): on a terminal a bar redrawn in place with the
// elapsed and the estimated remaining time, otherwise one plain line per frame, which logs keep readable.
struct Progress
{
  std::size_t total = 0;
  bool quiet = false;
  bool terminal = isatty(fileno(stderr)) != 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  bool open_line = false;  // a bar is drawn and its line not ended
  double drawn_at = -1;    // seconds since start of the last redraw

  void frame_done(std::size_t done)
  {
    if(quiet) return;
    if(!terminal) {
      std::cerr << "frame " << done << "/" << total << " done\n";
      return;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if(done < total && elapsed - drawn_at < 0.1) return;  // at most 10 redraws a second
    drawn_at = elapsed;
    const double remaining = elapsed / double(done) * double(total - done);
    const std::size_t width = 30, filled = width * done / total;
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/" << total
              << " frames, " << seconds_text(elapsed) << " elapsed, " << seconds_text(remaining) << " left   "
              << std::flush;
    open_line = true;
    if(done == total) end();
  }
  // Ends the bar's line, so that what follows (e.g. an error) starts on a line of its own.
  void end()
  {
    if(open_line) std::cerr << "\n";
    open_line = false;
  }
  static std::string seconds_text(double seconds)
  {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", seconds);
    return text;
  }
};

// A fresh mesh with the same vertices (same indices) and faces and no other property, which each thread copies and
// moves to its frames: CGAL's Surface_mesh writers also write the property maps that a reader may have made
// (normals, colors, any PLY property), which would be stale in a frame.
Mesh connectivity_only(const Mesh& mesh)
{
  Mesh plain;
  for(Vertex v : vertices(mesh))
    if(plain.add_vertex(mesh.point(v)) != v)
      throw std::logic_error("the mesh has removed vertices");  // a mesh just read has none
  std::vector<Vertex> corners;
  for(auto f : faces(mesh)) {
    corners.assign(vertices_around_face(halfedge(f, mesh), mesh).begin(),
                   vertices_around_face(halfedge(f, mesh), mesh).end());
    if(plain.add_face(corners) == Mesh::null_face())
      throw std::logic_error("a face of a valid mesh could not be copied");
  }
  return plain;
}

// The morph the tool runs: one of the package's methods or a baseline, behind one pose_at.
struct Morph
{
  std::function<void(double, Mesh::Property_map<Vertex, Point>)> pose_at;
  std::string method;
  std::vector<bool> off_tree;  // by edge, in the order of edges(mesh): off the spanning trees (none for baselines)
  bool has_tree = false;
};

Morph make_morph(const Settings& settings, const Mesh& mesh, Mesh::Property_map<Vertex, Point> target_points)
{
  Morph morph;
  morph.method = settings.method;
  morph.off_tree.assign(num_edges(mesh), false);
  if(settings.method == "linear") {
    auto lerp = std::make_shared<const IM::Linear_interpolation<Mesh> >(mesh, mesh.points(), target_points);
    morph.pose_at = [lerp](double t, Mesh::Property_map<Vertex, Point> out) { lerp->pose_at(t, out); };
  } else if(settings.method == "deformation-gradient") {
    auto dg = std::make_shared<const IM::Deformation_gradient_interpolation<Mesh> >(mesh, mesh.points(), target_points);
    morph.pose_at = [dg](double t, Mesh::Property_map<Vertex, Point> out) { dg->pose_at(t, out); };
  } else {
    IM::Isometric_morph<Mesh>::Options options;
    options.method = *IM::method_from_name(settings.method);
    options.candidate_budget = settings.budget;
    if(settings.iterations >= 0) options.refinement_iterations = std::size_t(settings.iterations);
    auto shape_space = std::make_shared<const IM::Isometric_morph<Mesh> >(mesh, mesh.points(), target_points, options);
    morph.method = IM::method_name(shape_space->method());
    morph.has_tree = true;
    std::size_t i = 0;
    for(auto e : edges(mesh)) morph.off_tree[i++] = !CGAL::is_border(e, mesh) && !shape_space->is_tree_edge(e);
    morph.pose_at = [shape_space](double t, Mesh::Property_map<Vertex, Point> out) { shape_space->pose_at(t, out); };
  }
  return morph;
}

// Renders the --preview contact sheet. Its few frames are computed again: pose_at is deterministic, so they are
// the frames computed before, and the frame loop keeps no frame in memory.
void write_preview(const Settings& settings, const Mesh& mesh, const Morph& morph)
{
  std::vector<std::array<std::uint32_t, 3> > triangles;
  for(auto f : faces(mesh)) {
    std::array<std::uint32_t, 3> triangle{};
    std::size_t i = 0;
    for(Vertex v : vertices_around_face(halfedge(f, mesh), mesh))
      if(i < 3) triangle[i++] = std::uint32_t(v);
    triangles.push_back(triangle);
  }
  std::vector<std::vector<std::array<double, 3> > > frames;
  std::vector<double> times;
  Mesh frame = connectivity_only(mesh);
  for(std::size_t k : isometric_morph_preview::evenly_spaced_frames(settings.times.size(),
                                                                    std::size_t(settings.preview_frames))) {
    times.push_back(settings.times[k]);
    morph.pose_at(times.back(), frame.points());
    frames.emplace_back();
    for(Vertex v : vertices(frame)) frames.back().push_back({frame.point(v).x(), frame.point(v).y(), frame.point(v).z()});
  }
  isometric_morph_preview::write_contact_sheet(settings.preview, frames, triangles, times);
}

int run(const Settings& settings)
{
  if(!settings.preview.empty() &&
     (same_file(settings.preview, settings.source) || same_file(settings.preview, settings.target)))
    throw std::runtime_error("the preview '" + settings.preview + "' would overwrite an input file");
  // A metrics file that cannot be written fails the run before any frame is written.
  if(!settings.metrics.empty()) {
    const fs::path folder = fs::path(settings.metrics).parent_path();
    std::error_code error;
    if(!fs::is_directory(folder.empty() ? fs::path(".") : folder, error))
      throw std::runtime_error("cannot write the metrics file '" + settings.metrics + "': '" + folder.string() +
                               "' is not an existing folder");
  }
  const isometric_morph_io::Pose_pair_mesh pair = isometric_morph_io::read_pose_pair(settings.source, settings.target);
  const Mesh& mesh = pair.mesh;
  const auto target_points = pair.target;

  const auto setup_start = std::chrono::steady_clock::now();
  const Morph morph = make_morph(settings, mesh, target_points);
  const std::string method = morph.method;
  const std::vector<bool>& off_tree = morph.off_tree;
  const double setup_seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();

  const bool frame_files = isometric_morph_io::is_frame_file_format(settings.format);
  const bool gltf = settings.format == "gltf" || settings.format == "glb";
  const fs::path folder(settings.output);
  // The files of the glTF asset, checked against the inputs before any work.
  std::vector<fs::path> asset_files;
  if(gltf) asset_files.push_back(folder / ("morph." + settings.format));
  if(settings.format == "gltf") asset_files.push_back(folder / "morph.bin");
  for(const fs::path& path : asset_files)
    if(same_file(path, settings.source) || same_file(path, settings.target))
      throw std::runtime_error("the file '" + path.string() + "' would overwrite an input file");
  if(frame_files || gltf) {
    std::error_code error;
    fs::create_directories(folder, error);
    if(!fs::is_directory(folder))
      throw std::runtime_error("cannot create the output folder '" + settings.output + "'" +
                               (error ? ": " + error.message() : std::string()));
  }

  const std::size_t count = settings.times.size();
  std::vector<Frame_report> reports(count);
  isometric_morph_io::Gltf_animation animation;
  if(gltf) {
    animation.duration = settings.duration;
    animation.frames.resize(count);
    for(auto f : faces(mesh)) {
      std::array<std::uint32_t, 3> triangle;
      std::size_t i = 0;
      for(Vertex v : vertices_around_face(halfedge(f, mesh), mesh)) triangle[i++] = std::uint32_t(v.idx());
      animation.triangles.push_back(triangle);
    }
  }
  const Mesh plain = connectivity_only(mesh);
  Progress progress;
  progress.total = count;
  progress.quiet = settings.quiet;
  std::atomic<std::size_t> next(0), done(0);
  std::mutex failure_mutex;
  std::string failure;
  auto worker = [&]() {
    Mesh frame = plain;  // this thread's copy, moved to each of its frames
    for(std::size_t k = next++; k < count; k = next++) {
      try {
        Frame_report& report = reports[k];
        report.t = settings.times[k];
        const auto start = std::chrono::steady_clock::now();
        morph.pose_at(report.t, frame.points());
        report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::vector<double> errors =
          IM::relative_length_errors(mesh, mesh.points(), target_points, report.t, frame.points(), Kernel());
        report.error = IM::summarize(errors);
        double off_tree_squares = 0, all_squares = 0;
        for(std::size_t i = 0; i < errors.size(); ++i) {
          all_squares += errors[i] * errors[i];
          if(off_tree[i]) off_tree_squares += errors[i] * errors[i];
        }
        report.off_tree_share = !morph.has_tree ? std::numeric_limits<double>::quiet_NaN()
                                : all_squares > 0 ? off_tree_squares / all_squares : 0;
        report.dihedral_deviation =
          IM::mean_dihedral_deviation(mesh, mesh.points(), target_points, report.t, frame.points(), Kernel());
        if(settings.check_intersections)
          report.self_intersects = CGAL::Polygon_mesh_processing::does_self_intersect(frame);
        if(frame_files) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%04zu.", k);
          const fs::path path = folder / (name + settings.format);
          if(same_file(path, settings.source) || same_file(path, settings.target))
            throw std::runtime_error("the frame '" + path.string() + "' would overwrite an input file");
          isometric_morph_io::write_frame_file(path, frame, settings.format, settings.ascii);
        }
        if(gltf) {
          std::vector<float>& positions = animation.frames[k];  // this frame's slot: no other thread writes it
          for(Vertex v : vertices(frame))
            for(int c = 0; c < 3; ++c) positions.push_back(float(frame.point(v)[c]));
        }
        const std::size_t finished = ++done;
        std::lock_guard<std::mutex> lock(failure_mutex);
        progress.frame_done(finished);
      } catch(const std::exception& e) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if(failure.empty()) failure = e.what();
        next = count;
      }
    }
  };
  std::vector<std::thread> pool;
  for(unsigned i = 1; i < std::min<std::size_t>(settings.threads, count); ++i) pool.emplace_back(worker);
  worker();
  for(std::thread& thread : pool) thread.join();
  progress.end();
  if(!failure.empty())
    throw std::runtime_error(failure);

  if(gltf)
    isometric_morph_io::write_gltf_animation(animation, asset_files[0].string(), settings.format == "glb");
  if(!settings.metrics.empty())
    write_metrics(settings.metrics, method, mesh, setup_seconds, reports, settings.check_intersections);
  if(!settings.preview.empty())
    write_preview(settings, mesh, morph);
  if(!settings.quiet) {
    double worst = 0;
    std::size_t intersecting = 0;
    for(const Frame_report& report : reports) {
      worst = std::max(worst, report.error.max);
      intersecting += report.self_intersects;
    }
    std::cout << "morphed " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces with method "
              << method << ": " << count << " frames";
    if(frame_files) std::cout << " in " << settings.output << "/";
    std::cout << ", largest relative edge-length error " << worst << "\n";
    if(settings.check_intersections) std::cout << intersecting << " of " << count << " frames self-intersect\n";
    if(gltf) std::cout << "animation: " << asset_files[0].string() << "\n";
    if(!settings.metrics.empty()) std::cout << "metrics: " << settings.metrics << "\n";
    if(!settings.preview.empty()) std::cout << "preview: " << settings.preview << "\n";
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Settings settings;
  try {
    bool exit_now = false;
    settings = parse_arguments(argc, argv, exit_now);
    if(exit_now) return 0;
  } catch(const Usage_error& e) {
    std::cerr << "error: " << e.what() << "\n(try isometric-morph --help)\n";
    return 2;
  }
  try {
    return run(settings);
  } catch(const IM::Invalid_input& e) {
    std::cerr << "error: " << settings.source << " -> " << settings.target << ": " << e.what() << "\n";
    return 1;
  } catch(const IM::Candidate_budget_exceeded& e) {
    std::cerr << "error: " << settings.source << " -> " << settings.target << ": " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
