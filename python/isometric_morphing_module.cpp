// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module isometric_morphing: numpy arrays in, numpy arrays out. The poses are checked and
// triangulated as the tool's files are (pose_pair_io.h), and the morph is the tool's (tool_morph.h), so that a
// frame from Python is the tool's frame for the same input, bit for bit.

#include "frame_files.h"
#include "numpy_arrays.h"
#include "gltf_animation_writer.h"
#include "option_values.h"
#include "output_transaction.h"
#include "pose_pair_io.h"
#include "tool_morph.h"
#include "tool_options.h"

#include <CGAL/Isometric_morphing.h>
#include <CGAL/Isometric_morphing/internal/Parallel_for.h>
#include <CGAL/Isometric_morphing/internal/method_names.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;
namespace IM = CGAL::Isometric_morphing;
namespace tool = isometric_morph_tool;
using isometric_morph_io::Mesh;
using isometric_morph_io::Point;
using isometric_morph_io::Soup;
using isometric_morph_io::Vertex;

namespace {

using isometric_morphing_python::Coordinates;
using isometric_morphing_python::coordinates_of;
using isometric_morphing_python::points_of;
using isometric_morphing_python::polygons_of;

// The keyword arguments of Morph that the library's named parameters take.
struct Morph_options
{
  std::string method;
  double bending_weight;
  std::size_t iterations;
  double tolerance;
  double budget;
  std::optional<unsigned> threads;
  py::object progress;  // None or a callable given the share of the setup done
};

// Checks a keyword argument that must be a finite number of at least 0.
void check_nonnegative(double value, const char* name)
{
  if(!(value >= 0) || !std::isfinite(value))
    throw py::value_error(std::string(name) + " must be a finite number of at least 0");
}

class Morph
{
public:
  Morph(const std::vector<py::object>& keys, const py::object& faces, std::optional<std::vector<double> > key_times,
        const Morph_options& options)
  {
    if(keys.size() < 2) throw py::value_error("a morph needs at least two poses");
    const std::string& method = options.method;
    tool::Settings settings;
    settings.method = method;
    if(!IM::internal::method_from_name(method) && !tool::is_baseline(method))
      throw py::value_error("unknown method '" + method + "'");
    if(tool::is_baseline(method) && keys.size() > 2)
      throw py::value_error("the method " + method + " takes two poses only");
    check_nonnegative(options.bending_weight, "bending_weight");
    check_nonnegative(options.tolerance, "tolerance");
    if(!options.progress.is_none() && !PyCallable_Check(options.progress.ptr()))
      throw py::type_error("progress must be None or a callable, given the share of the setup done");
    if(!(options.budget >= 1 && options.budget <= double(tool::limits::max_budget)))
      throw py::value_error("budget must lie in [1, " + tool::number_text(double(tool::limits::max_budget)) + "]");
    settings.bending_weight = options.bending_weight;
    settings.iterations = options.iterations;
    settings.tolerance = options.tolerance;
    settings.budget = options.budget;
    settings.threads = options.threads ? std::max(1u, *options.threads) : std::max(1u, std::thread::hardware_concurrency());
    m_threads = settings.threads;
    std::vector<Soup> soups(keys.size());
    std::vector<std::string> names;
    const auto polygons = polygons_of(faces);
    for(std::size_t k = 0; k < keys.size(); ++k) {
      names.push_back(keys.size() == 2 ? "V" + std::to_string(k) : "keys[" + std::to_string(k) + "]");
      soups[k].points = points_of(keys[k], names.back());
      soups[k].polygons = polygons;
    }
    try {
      if(key_times) tool::check_key_times(*key_times, keys.size());
      settings.key_times = key_times.value_or(std::vector<double>());
      py::gil_scoped_release release;
      m_poses = isometric_morph_io::key_poses_from_soups(soups, names);
      m_morph = tool::make_morph(settings, m_poses.triangulation.triangles, m_poses.keys,
                                 setup_callback(options.progress));
    } catch(const IM::Setup_cancelled&) {
      // Ctrl-C (the KeyboardInterrupt that PyErr_CheckSignals() set), an exception of `progress`, or False from it
      if(PyErr_Occurred()) throw py::error_already_set();
      throw;  // SetupCancelled
    } catch(const std::exception& e) {  // Invalid_input, a soup or connectivity refusal, bad key times
      throw py::value_error(e.what());
    }
    m_keys = keys.size();
  }

  std::string method() const { return m_morph.method; }
  // the same count as the morph's own (its spanning forest has a tree per edge-connected component)
  std::size_t number_of_components() const
  {
    const Mesh& mesh = m_poses.triangulation.triangles;
    return CGAL::Polygon_mesh_processing::connected_components(
      mesh, get(CGAL::dynamic_face_property_t<std::size_t>(), mesh));
  }
  std::vector<double> key_times() const { return m_morph.key_times; }
  std::size_t number_of_vertices() const { return num_vertices(m_poses.mesh); }

  py::array_t<double> poses(const std::vector<double>& times) const
  {
    for(double t : times) check_time(t);
    const std::size_t n = number_of_vertices();
    py::array_t<double> result({py::ssize_t(times.size()), py::ssize_t(n), py::ssize_t(3)});
    double* out = result.mutable_data();
    {
      py::gil_scoped_release release;
      // Each thread poses into its own copy of the connectivity; frame k goes to its own rows.
      CGAL::Isometric_morphing::internal::Per_thread<std::optional<Mesh> > frames;
      CGAL::Isometric_morphing::internal::parallel_for(times.size(), m_threads, [&](std::size_t k) {
        std::optional<Mesh>& frame = frames.local();
        if(!frame) frame = isometric_morph_io::connectivity_only(m_poses.triangulation.triangles);
        m_morph.pose_at(times[k], frame->points());
        double* at = out + k * n * 3;
        for(Vertex v : vertices(*frame))
          for(int c = 0; c < 3; ++c) *at++ = frame->point(v)[c];
      });
    }
    return result;
  }

  py::array_t<double> pose(double t) const
  {
    py::array_t<double> frames = poses({t});
    return frames.attr("reshape")(py::make_tuple(py::ssize_t(number_of_vertices()), 3)).cast<py::array_t<double> >();
  }

  // The tool's measures of the frame at t (computed, or `frame` given as an (n, 3) array) against the path.
  py::dict metrics(double t, const py::object& frame, bool check_intersections) const
  {
    check_time(t);
    Mesh mesh = isometric_morph_io::connectivity_only(m_poses.triangulation.triangles);
    if(frame.is_none()) {
      py::gil_scoped_release release;
      m_morph.pose_at(t, mesh.points());
    } else {
      const std::vector<Point> points = points_of(frame, "V");
      if(points.size() != number_of_vertices())
        throw py::value_error("V must have " + std::to_string(number_of_vertices()) + " rows (the morph's vertices), got " +
                              std::to_string(points.size()));
      for(Vertex v : vertices(mesh)) {
        const Point& p = points[v.idx()];
        if(!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())))
          throw py::value_error("V: vertex " + std::to_string(v.idx()) + " has a coordinate that is not finite");
        mesh.point(v) = p;
      }
    }
    tool::Frame_report report;
    report.t = t;
    {
      py::gil_scoped_release release;
      tool::measure_frame(m_morph, mesh, check_intersections, report);
    }
    py::dict result;
    result["t"] = t;
    result["rms_rel_length_error"] = report.rms_error;
    result["max_rel_length_error"] = report.max_error;
    result["off_tree_error_share"] = std::isnan(report.off_tree_share) ? py::object(py::none())
                                                                       : py::object(py::float_(report.off_tree_share));
    result["mean_dihedral_deviation_degrees"] = report.dihedral_deviation;
    if(check_intersections) result["self_intersects"] = report.self_intersects;
    return result;
  }

private:
  // The package's callback for a long setup: on the thread that runs it (this one, without the GIL), at most
  // every 20 ms and at the end, it takes the GIL, runs Python's signal handlers and calls `progress` (if not
  // None) with the share done. A raised error (Ctrl-C: KeyboardInterrupt; or progress's own) stops the setup
  // and stays set for the caller to raise; so does False from progress, without an error. `progress` is held
  // by reference: the setup copies the callback without the GIL, which a Python object's reference count needs,
  // and the callback lives only while the setup runs.
  static std::function<bool(double)> setup_callback(const py::object& progress)
  {
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    return [last, &progress](double share) {
      const auto now = std::chrono::steady_clock::now();
      if(share < 1 && now - *last < std::chrono::milliseconds(20)) return true;
      *last = now;
      py::gil_scoped_acquire acquire;
      if(PyErr_CheckSignals() != 0) return false;
      if(progress.is_none()) return true;
      try {
        const py::object answer = progress(share);
        return !(py::isinstance<py::bool_>(answer) && !answer.cast<bool>());
      } catch(py::error_already_set& error) {
        error.restore();
        return false;
      }
    };
  }

  void check_time(double t) const
  {
    if(!std::isfinite(t)) throw py::value_error("t must be a finite number");
    if(m_keys > 2 && (t < 0 || t > 1)) throw py::value_error("t must lie in [0, 1] for a morph through keys");
    if(std::abs(t) > tool::limits::max_extrapolated_time)
      throw py::value_error("t must lie in [-1000, 1000] (beyond, rounding makes the frames inaccurate)");
  }

  isometric_morph_io::Key_poses_mesh m_poses;
  tool::Morph m_morph;
  unsigned m_threads = 1;
  std::size_t m_keys = 2;
};

// Raises OSError with `message` (a file that cannot be written).
[[noreturn]] void raise_os_error(const std::string& message)
{
  PyErr_SetString(PyExc_OSError, message.c_str());
  throw py::error_already_set();
}

// The animated glTF asset of `poses` (N, n, 3) on the faces `face_list`, as the tool writes it: path.glb, or
// path.gltf with path.bin beside it, written whole or not at all.
void write_gltf(const std::string& path, const py::object& face_list, const py::object& poses, double duration)
{
  namespace fs = std::filesystem;
  const std::string extension = fs::path(path).extension().string();
  if(extension != ".glb" && extension != ".gltf")
    throw py::value_error("path must end in .glb or .gltf, got '" + path + "'");
  const Coordinates frames = coordinates_of(poses, "poses", "(N, n, 3)", 3);
  if(frames.shape(0) < 1) throw py::value_error("poses must hold at least one frame");
  if(frames.shape(0) > tool::limits::max_gltf_frames)
    throw py::value_error("a glTF animation holds at most " + std::to_string(tool::limits::max_gltf_frames) + " frames");
  if(!(duration >= tool::limits::min_duration && duration <= tool::limits::max_duration))
    throw py::value_error("duration must lie in [" + tool::number_text(tool::limits::min_duration) + ", " +
                          tool::number_text(tool::limits::max_duration) + "] seconds");
  const auto f = frames.unchecked<3>();
  Soup soup;
  soup.polygons = polygons_of(face_list);
  for(py::ssize_t i = 0; i < f.shape(1); ++i) soup.points.emplace_back(f(0, i, 0), f(0, i, 1), f(0, i, 2));
  std::vector<std::vector<Point> > points(std::size_t(f.shape(0)));
  for(py::ssize_t k = 0; k < f.shape(0); ++k)
    for(py::ssize_t i = 0; i < f.shape(1); ++i) points[k].emplace_back(f(k, i, 0), f(k, i, 1), f(k, i, 2));
  py::gil_scoped_release release;
  isometric_morph_io::Gltf_animation animation;
  animation.duration = duration;
  try {
    // The triangles the tool draws: the polygons' fans inside every pose.
    Mesh mesh = isometric_morph_io::mesh_from_soup(soup, "poses[0]");
    std::vector<tool::Point_map> keys{mesh.points()};
    for(std::size_t k = 1; k < points.size(); ++k) {
      keys.push_back(mesh.add_property_map<Vertex, Point>("v:pose" + std::to_string(k)).first);
      for(Vertex v : vertices(mesh)) keys.back()[v] = points[k][v.idx()];
    }
    if(keys.size() == 1) keys.push_back(mesh.points());
    animation.triangles = isometric_morph_io::triangle_indices(
      IM::triangulate_polygon_faces(mesh, keys, isometric_morph_io::Soup_names{soup}).triangles);
  } catch(const std::exception& e) {
    py::gil_scoped_acquire acquire;
    throw py::value_error(e.what());
  }
  for(const std::vector<Point>& pose : points) {
    animation.frames.emplace_back();
    for(const Point& p : pose)
      for(int c = 0; c < 3; ++c) animation.frames.back().push_back(float(p[c]));
  }
  try {
    tool::Output_plan plan;
    plan.files.push_back({path, "glTF asset"});
    const fs::path bin = fs::path(path).parent_path() / (fs::path(path).stem().string() + ".bin");
    if(extension == ".gltf") plan.files.push_back({bin, "glTF buffer"});
    tool::check_plan(plan, {});
    tool::Output_transaction output(plan);
    isometric_morph_io::write_gltf_animation(animation, path, extension == ".glb", output);
    output.commit();
  } catch(const std::exception& e) {
    py::gil_scoped_acquire acquire;
    raise_os_error(e.what());
  }
}

} // namespace

PYBIND11_MODULE(isometric_morphing, module)
{
  module.doc() = "Isometric morphing of triangle meshes (Bose, O'Rourke, Shu, Wuhrer 2008): numpy in, numpy out.";
  py::register_exception<IM::Setup_cancelled>(module, "SetupCancelled", PyExc_RuntimeError);
  py::class_<Morph>(module, "Morph", R"doc(
A morph between poses of one mesh, prepared once; pose(t) and poses(ts) give its frames.

Morph(V0, V1, F, method="auto", ...) morphs from V0 (time 0) to V1 (time 1); Morph(keys=[V0, V1, V2, ...], F=F,
key_times=None) follows one smooth path through every key. V0, V1 and each key are (n, 3) arrays of
coordinates, F an (m, k) array of vertex indices from 0 or a list of index lists (quads and n-gons are
triangulated for the morph with the same diagonals in every pose). Bad input raises ValueError naming the
vertex, edge, face or key; the inputs are never modified. The keywords are the library's named parameters:
method (reconstruction_method: "auto", a method's name, or the baselines "linear" and "deformation-gradient"),
bending_weight (of gauss-newton), iterations and tolerance (refinement_iterations and refinement_tolerance of
refined), budget (candidate_budget of exponential) and threads (number_of_threads of the setup and of poses();
None: all cores). The setup runs without the GIL. Ctrl-C during it raises KeyboardInterrupt: within a
fraction of a second in the long setup of method="gauss-newton", whose fits check in at every step; between
the setup's phases in the other methods. progress, if given, is called on this thread with the share of the
setup done (from 0 to 1, at most every 20 ms, and 1 at the end): for a progress bar; returning False stops the
setup with SetupCancelled, and an exception it raises stops it too and is raised.
)doc")
    .def(py::init([](const py::object& V0, const py::object& V1, const py::object& F, const std::string& method,
                     double bending_weight, std::size_t iterations, double tolerance, double budget,
                     std::optional<unsigned> threads, const py::object& progress) {
           return new Morph({V0, V1}, F, std::nullopt,
                            {method, bending_weight, iterations, tolerance, budget, threads, progress});
         }),
         py::arg("V0"), py::arg("V1"), py::arg("F"), py::kw_only(), py::arg("method") = tool::defaults::method,
         py::arg("bending_weight") = IM::defaults::bending_weight,
         py::arg("iterations") = IM::defaults::refinement_iterations,
         py::arg("tolerance") = IM::defaults::refinement_tolerance,
         py::arg("budget") = IM::defaults::candidate_budget, py::arg("threads") = py::none(),
         py::arg("progress") = py::none())
    .def(py::init([](const std::vector<py::object>& keys, const py::object& F, const py::object& key_times,
                     const std::string& method, double bending_weight, std::size_t iterations, double tolerance,
                     double budget, std::optional<unsigned> threads, const py::object& progress) {
           // cast() converts integers too, which an optional<vector<double>> argument would not
           std::optional<std::vector<double> > times;
           if(!key_times.is_none()) times = key_times.cast<std::vector<double> >();
           return new Morph(keys, F, times, {method, bending_weight, iterations, tolerance, budget, threads, progress});
         }),
         py::kw_only(), py::arg("keys"), py::arg("F"), py::arg("key_times") = py::none(),
         py::arg("method") = tool::defaults::method, py::arg("bending_weight") = IM::defaults::bending_weight,
         py::arg("iterations") = IM::defaults::refinement_iterations,
         py::arg("tolerance") = IM::defaults::refinement_tolerance,
         py::arg("budget") = IM::defaults::candidate_budget, py::arg("threads") = py::none(),
         py::arg("progress") = py::none())
    .def("pose", &Morph::pose, py::arg("t"), "The frame at time t as an (n, 3) array.")
    .def("poses", &Morph::poses, py::arg("ts"),
         "The frames at the times ts as a (len(ts), n, 3) array, computed on the morph's threads.")
    .def("metrics", &Morph::metrics, py::arg("t"), py::arg("V") = py::none(), py::kw_only(),
         py::arg("check_intersections") = false, R"doc(
The measures the tool's metrics file holds for a frame, against the path the morph follows, as a dict:
rms_rel_length_error and max_rel_length_error (relative edge-length errors against the path's lengths at t),
off_tree_error_share (the share of the squared error on edges off the spanning trees; None for a baseline),
mean_dihedral_deviation_degrees and, with check_intersections=True, self_intersects. The frame is the morph's
at t, or V ((n, 3)) if given, for example a frame edited since.
)doc")
    .def_property_readonly("method", &Morph::method, "The method that runs (auto resolved).")
    .def_property_readonly("number_of_components", &Morph::number_of_components,
                           "The connected components of the mesh (each moves rigidly on its own screw path).")
    .def_property_readonly("key_times", &Morph::key_times, "The times of the keys, from 0 to 1.");
  module.def("write_gltf", &write_gltf, py::arg("path"), py::arg("F"), py::arg("poses"), py::kw_only(),
             py::arg("duration") = tool::defaults::duration, R"doc(
Writes the animated glTF 2.0 asset of `poses` ((N, n, 3): frame k played at k / (N - 1) of `duration` seconds)
on the faces F, as the tool writes it: path.glb, or path.gltf with path.bin beside it. The files are written
into a staging folder beside them and moved into place when complete (nothing is left on failure). Raises
ValueError on bad input, OSError when a file cannot be written.
)doc");
}
