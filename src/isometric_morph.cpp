// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// isometric-morph: morphs between two poses of one triangle mesh along the shape space of Bose et al.
// Exit codes: 0 success, 1 bad input or processing error, 2 usage error.

#include <CGAL/Isometric_morphing.h>

#include "pose_pair_io.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/property_map/property_map.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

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
  "                      (default auto)\n"
  "                      polygon: the exact method for triangulated 3D polygons (Theorem 1 of the paper)\n"
  "                      tree: walk of the dual minimum spanning tree, first position of each vertex\n"
  "                      average: the same walk, each vertex the mean of its incident faces' copies\n"
  "                      exponential: the paper's candidate averaging (exponential time, see --budget)\n"
  "                      least-squares: one global fit of every face's target triangle (prefactored)\n"
  "                      refined: least-squares, then local/global iterations toward the targets\n"
  "                      auto: polygon for a triangulated polygon, refined otherwise\n"
  "      --budget N      largest number of candidate positions of the exponential method (default 1e7)\n"
  "      --iterations N  largest number of iterations of the refined method (default 8)\n"
  "      --normal-weight W  how strongly the refined method holds faces to the interpolated normals\n"
  "  -n, --frames N      number of frames, at t = k/(N-1), k = 0..N-1 (default 11, at least 2)\n"
  "      --times LIST    comma-separated times in [0, 1] instead of --frames, e.g. 0,0.25,1\n"
  "  -o, --output DIR    folder for the frames DIR/frame_0000.off, ... (default: frames); created if missing\n"
  "  -f, --format F      off | none (default off); none computes the frames without writing them\n"
  "      --metrics FILE  write a JSON file with timings and the edge-length error of every frame\n"
  "  -j, --threads N     frames computed in parallel (default: all cores); results do not depend on N\n"
  "  -q, --quiet         print nothing but errors\n"
  "  -h, --help          print this help and exit\n"
  "      --version       print the version and exit\n"
  "\n"
  "example:\n"
  "  isometric-morph strip_source.off strip_target.off -n 21 -o frames --metrics metrics.json\n";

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
  double normal_weight = -1;   // the library's default
  std::vector<double> times;
  std::string output = "frames";
  std::string format = "off";
  std::string metrics;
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
    const double t = parse_number(item, "--times");
    if(t < 0 || t > 1)
      throw Usage_error("--times values must lie in [0, 1], got " + item);
    times.push_back(t);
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
  bool frames_given = false;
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
      if(!IM::method_from_name(settings.method))
        throw Usage_error("unknown method '" + settings.method +
                          "' (expected polygon, tree, average, exponential, least-squares, refined or auto)");
    } else if(arg == "--iterations") {
      settings.iterations = parse_count(value(), arg, 0);
    } else if(arg == "--normal-weight") {
      settings.normal_weight = parse_number(value(), arg);
      if(settings.normal_weight < 0)
        throw Usage_error("--normal-weight must not be negative");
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
      if(settings.format != "off" && settings.format != "none")
        throw Usage_error("unknown format '" + settings.format + "' (expected off or none)");
    } else if(arg == "--metrics") {
      settings.metrics = value();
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
  if(!settings.times.empty() && frames_given)
    throw Usage_error("give either --frames or --times, not both");
  if(settings.times.empty())
    for(long k = 0; k < frames; ++k) settings.times.push_back(double(k) / double(frames - 1));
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
                   const std::vector<Frame_report>& frames)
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
         << ", \"off_tree_error_share\": " << json_number(frames[k].off_tree_share)
         << ", \"mean_dihedral_deviation_degrees\": " << json_number(frames[k].dihedral_deviation) << "}";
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

// Writes a frame under a temporary name and renames it when complete: no partial frame is ever left.
void write_frame(const fs::path& path, const Mesh& mesh, const std::vector<Point>& points)
{
  const fs::path temporary = path.parent_path() / ("." + path.filename().string() + ".partial");
  const auto point_map = boost::make_iterator_property_map(points.begin(), get(boost::vertex_index, mesh));
  {
    std::ofstream out(temporary);
    if(!out || !CGAL::IO::write_OFF(out, mesh, CGAL::parameters::vertex_point_map(point_map).stream_precision(17)) ||
       !out.flush()) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error("cannot write the frame '" + path.string() + "'");
    }
  }
  commit(temporary, path, "frame");
}

int run(const Settings& settings)
{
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
  IM::Isometric_morph<Mesh>::Options options;
  options.method = *IM::method_from_name(settings.method);
  options.candidate_budget = settings.budget;
  if(settings.iterations >= 0) options.refinement_iterations = std::size_t(settings.iterations);
  if(settings.normal_weight >= 0) options.normal_weight = settings.normal_weight;
  const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target_points, options);
  const std::string method = IM::method_name(morph.method());
  std::vector<bool> off_tree;  // by edge, in the order of edges(mesh)
  for(auto e : edges(mesh)) off_tree.push_back(!CGAL::is_border(e, mesh) && !morph.is_tree_edge(e));
  const double setup_seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();

  const bool write_frames = settings.format != "none";
  const fs::path folder(settings.output);
  if(write_frames) {
    std::error_code error;
    fs::create_directories(folder, error);
    if(!fs::is_directory(folder))
      throw std::runtime_error("cannot create the output folder '" + settings.output + "'" +
                               (error ? ": " + error.message() : std::string()));
  }

  const std::size_t count = settings.times.size();
  std::vector<Frame_report> reports(count);
  std::atomic<std::size_t> next(0), done(0);
  std::mutex failure_mutex;
  std::string failure;
  auto worker = [&]() {
    std::vector<Point> points(num_vertices(mesh));
    const auto point_map = boost::make_iterator_property_map(points.begin(), get(boost::vertex_index, mesh));
    for(std::size_t k = next++; k < count; k = next++) {
      try {
        Frame_report& report = reports[k];
        report.t = settings.times[k];
        const auto start = std::chrono::steady_clock::now();
        morph.pose_at(report.t, point_map);
        report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::vector<double> errors =
          IM::relative_length_errors(mesh, mesh.points(), target_points, report.t, point_map, Kernel());
        report.error = IM::summarize(errors);
        double off_tree_squares = 0, all_squares = 0;
        for(std::size_t i = 0; i < errors.size(); ++i) {
          all_squares += errors[i] * errors[i];
          if(off_tree[i]) off_tree_squares += errors[i] * errors[i];
        }
        report.off_tree_share = all_squares > 0 ? off_tree_squares / all_squares : 0;
        report.dihedral_deviation =
          IM::mean_dihedral_deviation(mesh, mesh.points(), target_points, report.t, point_map, Kernel());
        if(write_frames) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%04zu.off", k);
          const fs::path path = folder / name;
          if(same_file(path, settings.source) || same_file(path, settings.target))
            throw std::runtime_error("the frame '" + path.string() + "' would overwrite an input file");
          write_frame(path, mesh, points);
        }
        const std::size_t finished = ++done;
        if(!settings.quiet) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          std::cerr << "frame " << finished << "/" << count << " done\n";
        }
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
  if(!failure.empty())
    throw std::runtime_error(failure);

  if(!settings.metrics.empty())
    write_metrics(settings.metrics, method, mesh, setup_seconds, reports);
  if(!settings.quiet) {
    double worst = 0;
    for(const Frame_report& report : reports) worst = std::max(worst, report.error.max);
    std::cout << "morphed " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces with method "
              << method << ": " << count << " frames";
    if(write_frames) std::cout << " in " << settings.output << "/";
    std::cout << ", largest relative edge-length error " << worst << "\n";
    if(!settings.metrics.empty()) std::cout << "metrics: " << settings.metrics << "\n";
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
