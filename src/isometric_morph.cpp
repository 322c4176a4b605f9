// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// isometric-morph: morphs between two poses of one triangle mesh along the shape space of Bose et al., or along
// a smooth path through more poses (keyframes).
// Exit codes: 0 success, 1 bad input or processing error, 2 usage error, 128 + N when ended by signal N.
//
// The run, in order: the options (tool_options.h), the plan of every output file checked against the inputs
// (output_transaction.h), the input poses, the morph, the frames (frame_loop.h) written into staging folders, the
// glTF asset, the metrics (metrics_json.h) and the preview, then all files moved into place at once.

#include <CGAL/Isometric_morphing.h>
#include <CGAL/Isometric_morphing/internal/method_names.h>

#include "contact_sheet.h"
#include "frame_files.h"
#include "frame_loop.h"
#include "gltf_animation_writer.h"
#include "interruption.h"
#include "metrics_json.h"
#include "output_transaction.h"
#include "pose_pair_io.h"
#include "tool_morph.h"
#include "tool_options.h"
#include "tuned_allocator.h"
#include "viewer_page.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <cerrno>
#include <fcntl.h>
#include <unistd.h>

namespace {

namespace IM = CGAL::Isometric_morphing;
namespace fs = std::filesystem;
using isometric_morph_io::Kernel;
using isometric_morph_io::Mesh;
using isometric_morph_io::Point;
using isometric_morph_io::Vertex;
using namespace isometric_morph_tool;

// Renders the --preview contact sheet. Its few frames are computed again: pose_at is deterministic, so they are
// the frames computed before, and the frame loop keeps no frame in memory.
void write_preview(const Settings& settings, const Mesh& mesh, const Morph& morph, Output_transaction& output)
{
  std::vector<std::vector<std::array<double, 3> > > frames;
  std::vector<double> times;
  Mesh frame = isometric_morph_io::connectivity_only(mesh);
  for(std::size_t k : isometric_morph_preview::evenly_spaced_frames(settings.times.size(),
                                                                    std::size_t(settings.preview_frames))) {
    times.push_back(settings.times[k]);
    morph.pose_at(times.back(), frame.points());
    frames.emplace_back();
    for(Vertex v : vertices(frame)) frames.back().push_back({frame.point(v).x(), frame.point(v).y(), frame.point(v).z()});
  }
  const std::string png = isometric_morph_preview::render_contact_sheet(
    frames, isometric_morph_io::triangle_indices(mesh), times, settings.up);
  output.write(settings.preview, true, [&](std::ostream& out) { return bool(out.write(png.data(), std::streamsize(png.size()))); });
}

// Every file the run will write, before any work.
Output_plan make_plan(const Settings& settings)
{
  Output_plan plan;
  plan.replace_earlier = settings.overwrite;
  const std::size_t count = settings.times.size();
  if(is_frame_format(settings.format) || is_gltf(settings.format)) {
    plan.output_folder = settings.output;
    if(!plan.output_folder.has_filename()) plan.output_folder = plan.output_folder.parent_path();  // "out/"
  }
  if(is_frame_format(settings.format))
    for(std::size_t k = 0; k < count; ++k)
      plan.files.push_back({plan.output_folder / frame_name(k, count, settings.format), "frame"});
  if(is_gltf(settings.format))
    plan.files.push_back({plan.output_folder / ("morph." + settings.format), "glTF asset"});
  if(settings.format == "gltf") plan.files.push_back({plan.output_folder / "morph.bin", "glTF buffer"});
  if(!settings.viewer.empty()) {
    plan.viewer_folder = settings.viewer;
    if(!plan.viewer_folder.has_filename()) plan.viewer_folder = plan.viewer_folder.parent_path();
    for(const std::string& name : viewer_file_names()) plan.files.push_back({plan.viewer_folder / name, "viewer file"});
  }
  if(!settings.metrics.empty()) plan.files.push_back({settings.metrics, "metrics file"});
  if(!settings.preview.empty()) plan.files.push_back({settings.preview, "preview"});
  return plan;
}

// glTF stores 32-bit floats: inputs beyond the limit would give frames that overflow them.
void check_gltf_range(const Settings& settings, const isometric_morph_io::Key_poses_mesh& poses)
{
  auto check = [&](const std::string& file, auto points) {
    for(Vertex v : vertices(poses.mesh))
      for(int c = 0; c < 3; ++c)
        if(!(std::abs(get(points, v)[c]) <= limits::max_gltf_coordinate))
          throw std::runtime_error(file + ": vertex " + std::to_string(v.idx()) + " has a coordinate of magnitude " +
                                   (std::ostringstream() << std::abs(get(points, v)[c])).str() +
                                   ", beyond 1e30, the limit of " +
                                   (is_gltf(settings.format) ? "-f " + settings.format : std::string("--viewer")) +
                                   " (glTF stores 32-bit floats)");
  };
  for(std::size_t k = 0; k < poses.keys.size(); ++k) check(settings.poses[k], poses.keys[k]);
}

// Defence in depth: a frame with a coordinate that is not finite (as a double, and as a float for glTF) is
// never written.
void check_frame_finite(const Mesh& frame, std::size_t k, double t, bool as_float)
{
  for(Vertex v : vertices(frame))
    for(int c = 0; c < 3; ++c) {
      const double x = frame.point(v)[c];
      if(!std::isfinite(x) || (as_float && !std::isfinite(float(x))))
        throw Frame_error("frame " + std::to_string(k) + " (t = " + (std::ostringstream() << t).str() +
                          ") has a coordinate that is not finite" + (as_float ? " as a 32-bit float" : "") +
                          " (vertex " + std::to_string(v.idx()) + "): nothing was written");
    }
}

// The input files as messages name them: "source -> target", "key0 -> key1 -> key2".
std::string poses_text(const Settings& settings)
{
  std::string text;
  for(const std::string& file : settings.poses) text += (text.empty() ? "" : " -> ") + file;
  return text;
}

std::string up_axis_name(isometric_morph_preview::Up_axis up)
{
  return std::string(up.negative ? "-" : "") + char('x' + up.axis);
}

// Appends the coordinates of `frame`, as floats, to `positions`.
void keep_frame(const Mesh& frame, std::vector<float>& positions)
{
  for(Vertex v : vertices(frame))
    for(int c = 0; c < 3; ++c) positions.push_back(float(frame.point(v)[c]));
}

// The morph of --compare, for the viewer page: its frames at the run's times, their vertex errors and metrics.
Viewer_morph compared_morph(const Settings& settings, const Mesh& mesh, const isometric_morph_io::Key_poses_mesh& pair)
{
  Settings other = settings;
  other.method = settings.compare;
  const Morph morph = make_morph(other, mesh, pair.keys);
  throw_if_interrupted();
  const std::size_t count = settings.times.size(), n = num_vertices(mesh);
  Viewer_morph shown{morph.method, {}, std::vector<float>(count * n), std::vector<Frame_report>(count)};
  shown.animation.duration = settings.duration;
  shown.animation.frames.resize(count);
  shown.animation.triangles = isometric_morph_io::triangle_indices(mesh);
  const Mesh plain = isometric_morph_io::connectivity_only(mesh);
  Progress progress(count, settings.quiet);
  run_frames(count, morph.method == "exponential" ? 1u : settings.threads, [&]() -> Frame_worker {
    auto frame = std::make_shared<Mesh>(plain);
    return [&, frame](std::size_t k) {
      Frame_report& report = shown.reports[k];
      report.t = settings.times[k];
      morph.pose_at(report.t, frame->points());
      check_frame_finite(*frame, k, report.t, true);
      const std::vector<double> edge_errors = measure_frame(morph, *frame, settings.check_intersections, report);
      check_finite(report, k);
      keep_frame(*frame, shown.animation.frames[k]);
      vertex_errors(*frame, edge_errors, &shown.errors[k * n]);
    };
  }, progress);
  return shown;
}

struct Run_result
{
  std::string method;
  std::vector<Frame_report> reports;
};

// Computes the frames and writes every file of `plan` through one transaction; throws (leaving no file) on any
// failure or signal.
Run_result compute_and_write(const Settings& settings, const Output_plan& plan,
                             const isometric_morph_io::Key_poses_mesh& pair)
{
  const Mesh& mesh = pair.triangulation.triangles;  // what the morph and the measures work on
  // A file with polygon faces gets its frames with those faces: the vertices are the same, so each frame's
  // points are copied into a mesh with the faces of the input.
  const bool polygon_frames = pair.triangulation.triangulated_faces > 0;
  const auto setup_start = std::chrono::steady_clock::now();
  const Morph morph = make_morph(settings, mesh, pair.keys);  // the keys of pair.mesh, whose vertices are those of `mesh`
  const double setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();
  throw_if_interrupted();

  const Cleanup_scope cleanup;  // from here on a signal unwinds the run, which removes what it wrote
  Output_transaction output(plan);
  const bool frame_files = is_frame_format(settings.format), gltf = is_gltf(settings.format);
  const bool viewer = !settings.viewer.empty();
  const std::size_t count = settings.times.size();
  Run_result result{morph.method, std::vector<Frame_report>(count)};
  isometric_morph_io::Gltf_animation animation;
  if(gltf || viewer) {
    animation.duration = settings.duration;
    animation.frames.resize(count);
    animation.triangles = isometric_morph_io::triangle_indices(mesh);
  }
  std::vector<float> vertex_error(viewer ? count * num_vertices(mesh) : 0);  // the page's colours, frame by frame
  const Mesh plain = isometric_morph_io::connectivity_only(mesh);
  const Mesh plain_polygons = isometric_morph_io::connectivity_only(pair.mesh);
  // The exponential method's budget bounds the memory of one pose_at call: one frame at a time keeps --budget
  // the bound of the whole run, whatever -j.
  const unsigned threads = morph.method == "exponential" ? 1u : settings.threads;
  Progress progress(count, settings.quiet);
  run_frames(count, threads, [&]() -> Frame_worker {
    auto frame = std::make_shared<Mesh>(plain);  // this thread's copy, moved to each of its frames
    auto polygon_frame = std::make_shared<Mesh>(polygon_frames ? plain_polygons : Mesh());
    return [&, frame, polygon_frame](std::size_t k) {
      Frame_report& report = result.reports[k];
      report.t = settings.times[k];
      const auto start = std::chrono::steady_clock::now();
      morph.pose_at(report.t, frame->points());
      report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      check_frame_finite(*frame, k, report.t, gltf || viewer);
      const std::vector<double> edge_errors = measure_frame(morph, *frame, settings.check_intersections, report);
      check_finite(report, k);
      if(frame_files) {
        if(polygon_frames)
          for(Vertex v : vertices(*frame)) polygon_frame->point(v) = frame->point(v);
        isometric_morph_io::write_frame_file(plan.files[k].path, polygon_frames ? *polygon_frame : *frame,
                                             settings.format, settings.ascii, output);
      }
      if(gltf || viewer) keep_frame(*frame, animation.frames[k]);  // this frame's slot: no other thread writes it
      if(viewer)
        vertex_errors(*frame, edge_errors, &vertex_error[k * num_vertices(mesh)]);
    };
  }, progress);

  if(gltf) {
    isometric_morph_io::write_gltf_animation(animation, plan.output_folder / ("morph." + settings.format),
                                             settings.format == "glb", output);
  }
  if(viewer) {
    std::string title;
    for(const std::string& file : settings.poses) title += (title.empty() ? "" : " -> ") + fs::path(file).filename().string();
    Viewer_page page{title, up_axis_name(settings.up), settings.check_intersections, {}};
    page.morphs.push_back({morph.method, std::move(animation), std::move(vertex_error), result.reports});
    if(!settings.compare.empty()) page.morphs.push_back(compared_morph(settings, mesh, pair));
    write_viewer(page, plan.viewer_folder, output);
  }
  animation = isometric_morph_io::Gltf_animation();  // its memory is no longer needed
  throw_if_interrupted();
  if(!settings.metrics.empty()) {
    const Mesh_counts counts{num_vertices(mesh), num_faces(pair.mesh), pair.triangulation.triangulated_faces,
                             num_faces(mesh)};
    const std::string text = metrics_json(morph.method, counts, morph.key_times, setup_seconds, result.reports,
                                          settings.check_intersections);
    output.write(settings.metrics, false, [&](std::ostream& out) { return bool(out << text); });
  }
  if(!settings.preview.empty())
    write_preview(settings, mesh, morph, output);  // the triangulation: the renderer draws triangles
  throw_if_interrupted();
  output.commit();
  signal_self_if_asked();
  return result;
}

int run(const Settings& settings)
{
  const Output_plan plan = make_plan(settings);
  check_plan(plan, settings.poses);
  const isometric_morph_io::Key_poses_mesh pair = isometric_morph_io::read_key_poses(settings.poses);
  if(is_gltf(settings.format) || !settings.viewer.empty()) check_gltf_range(settings, pair);
  const Run_result result = compute_and_write(settings, plan, pair);
  if(!settings.quiet) {
    double worst = 0;
    std::size_t intersecting = 0;
    for(const Frame_report& report : result.reports) {
      worst = std::max(worst, report.max_error);
      intersecting += report.self_intersects;
    }
    const std::size_t count = result.reports.size();
    std::cout << "morphed " << num_vertices(pair.mesh) << " vertices, " << num_faces(pair.mesh) << " faces";
    if(pair.triangulation.triangulated_faces > 0)
      std::cout << " (" << pair.triangulation.triangulated_faces << " of them triangulated, "
                << num_faces(pair.triangulation.triangles) << " triangles)";
    std::cout << " with method " << result.method;
    if(settings.poses.size() > 2) std::cout << " through " << settings.poses.size() << " keys";
    std::cout << ": " << count << " frames";
    if(is_frame_format(settings.format)) std::cout << " in " << settings.output << "/";
    std::cout << ", largest relative edge-length error " << worst << "\n";
    if(settings.check_intersections) std::cout << intersecting << " of " << count << " frames self-intersect\n";
    if(is_gltf(settings.format))
      std::cout << "animation: " << (plan.output_folder / ("morph." + settings.format)).string() << "\n";
    if(!settings.metrics.empty()) std::cout << "metrics: " << settings.metrics << "\n";
    if(!settings.preview.empty()) std::cout << "preview: " << settings.preview << "\n";
    if(!settings.viewer.empty()) std::cout << "viewer: " << (plan.viewer_folder / "index.html").string() << "\n";
  }
  return 0;
}

// A closed stdin, stdout or stderr would let the first file the run opens take its descriptor, and progress or
// the summary would then go into that file: each closed one is opened on /dev/null.
void keep_standard_streams_open()
{
  for(int fd = 0; fd <= 2; ++fd)
    if(::fcntl(fd, F_GETFD) < 0 && errno == EBADF) {
      const int null = ::open("/dev/null", O_RDWR);
      if(null >= 0 && null != fd) {
        ::dup2(null, fd);
        ::close(null);
      }
    }
}

} // namespace

int main(int argc, char** argv)
{
  start_again_with_tuned_allocator(argv);
  keep_standard_streams_open();
  try {
    start_signal_thread();
  } catch(const std::exception& e) {
    std::cerr << "error: cannot start the thread that receives signals: " << e.what() << "\n";
    return 1;
  }
  Settings settings;
  try {
    bool exit_now = false;
    settings = parse_arguments(argc, argv, exit_now);
    if(exit_now) return 0;
  } catch(const Usage_error& e) {
    std::cerr << "error: " << e.what() << "\n(try isometric-morph --help)\n";
    return 2;
  } catch(const std::bad_alloc&) {
    std::cerr << "error: out of memory while reading the command line\n";
    return 1;
  }
  try {
    return run(settings);
  } catch(const Interrupted& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_status_of_signal(e.signal_number);
  } catch(const IM::Invalid_input& e) {
    std::cerr << "error: " << poses_text(settings) << ": " << e.what() << "\n";
    return 1;
  } catch(const IM::Candidate_budget_exceeded& e) {
    std::cerr << "error: " << poses_text(settings) << ": " << e.what() << "\n";
    return 1;
  } catch(const Frame_error& e) {
    std::cerr << "error: " << poses_text(settings) << ": " << e.what() << "\n";
    return 1;
  } catch(const std::bad_alloc&) {
    std::cerr << "error: out of memory: the input and the options need more memory than is available (see the "
                 "limits in the manual's section on input validation); no file was written\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
