// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "tool_morph.h"

#include <CGAL/Isometric_morphing.h>
#include <CGAL/Isometric_morphing/internal/method_names.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <limits>
#include <memory>

namespace isometric_morph_tool {
namespace {

namespace IM = CGAL::Isometric_morphing;
using isometric_morph_io::Kernel;

// The measures against the straight line from `source` to `target` (the package's quality metrics).
void measure_against_line(Morph& morph, const Mesh& mesh, Point_map source, Point_map target)
{
  morph.length_errors = [&mesh, source, target](double t, Point_map frame) {
    return IM::relative_length_errors(mesh, source, target, t, frame, Kernel());
  };
  morph.dihedral_deviation = [&mesh, source, target](double t, Point_map frame) {
    return IM::mean_dihedral_deviation(mesh, source, target, t, frame, Kernel());
  };
}

// The measures against a path through more than two keys: the lengths its curves give at t
// (interpolated_length), and dihedral angles linear in t, the shorter way round, between the two keys around t
// (the metric of the two-pose morph on that segment).
void measure_against_keyframes(Morph& morph, const Mesh& mesh, const std::vector<Point_map>& keys,
                               std::shared_ptr<const IM::Isometric_morph<Mesh> > path)
{
  morph.length_errors = [&mesh, path](double t, Point_map frame) {
    std::vector<double> errors;
    errors.reserve(num_edges(mesh));
    for(auto e : edges(mesh)) {
      const double expected = path->interpolated_length(e, t);
      const double length =
        std::sqrt(CGAL::squared_distance(get(frame, source(e, mesh)), get(frame, target(e, mesh))));
      errors.push_back(std::abs(length - expected) / expected);
    }
    return errors;
  };
  morph.dihedral_deviation = [&mesh, &keys, times = path->key_times()](double t, Point_map frame) {
    // The segment [times[k], times[k + 1]] that holds t.
    const std::size_t after = std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    const std::size_t k = std::min(std::max<std::size_t>(after, 1), times.size() - 1) - 1;
    const double s = (t - times[k]) / (times[k + 1] - times[k]);
    return IM::mean_dihedral_deviation(mesh, keys[k], keys[k + 1], s, frame, Kernel());
  };
}

} // namespace

Morph make_morph(const Settings& settings, const Mesh& mesh, const std::vector<Point_map>& keys,
                 const std::function<bool(double)>& callback)
{
  Morph morph;
  morph.method = settings.method;
  morph.off_tree.assign(num_edges(mesh), false);
  const Point_map target_points = keys.back();
  if(keys.size() == 2) measure_against_line(morph, mesh, mesh.points(), target_points);
  if(settings.method == "linear") {
    auto lerp = std::make_shared<const IM::Linear_interpolation<Mesh> >(mesh, mesh.points(), target_points);
    morph.pose_at = [lerp](double t, Point_map out) { lerp->pose_at(t, out); };
  } else if(settings.method == "deformation-gradient") {
    auto dg = std::make_shared<const IM::Deformation_gradient_interpolation<Mesh> >(mesh, mesh.points(), target_points);
    morph.pose_at = [dg](double t, Point_map out) { dg->pose_at(t, out); };
  } else {
    const auto options = IM::parameters::reconstruction_method(*IM::internal::method_from_name(settings.method))
                           .candidate_budget(settings.budget)
                           .refinement_iterations(settings.iterations)
                           .refinement_tolerance(settings.tolerance)
                           .bending_weight(settings.bending_weight)
                           .number_of_threads(settings.threads)
                           .callback(callback);
    // The keyframe morph also for two keys: it is then the two-pose morph, bit for bit.
    auto shape_space = std::make_shared<const IM::Isometric_morph<Mesh> >(mesh, keys, settings.key_times, options);
    morph.method = IM::method_name(shape_space->method());
    morph.key_times = shape_space->key_times();
    if(keys.size() > 2) measure_against_keyframes(morph, mesh, keys, shape_space);
    morph.has_tree = true;
    std::size_t i = 0;
    for(auto e : edges(mesh)) morph.off_tree[i++] = !CGAL::is_border(e, mesh) && !shape_space->is_tree_edge(e);
    morph.pose_at = [shape_space](double t, Point_map out) { shape_space->pose_at(t, out); };
  }
  return morph;
}

std::vector<double> measure_frame(const Morph& morph, Mesh& frame, bool check_intersections, Frame_report& report)
{
  const std::vector<double> errors = morph.length_errors(report.t, frame.points());
  const CGAL::Isometric_morphing::Length_error error = CGAL::Isometric_morphing::summarize(errors);
  report.rms_error = error.rms;
  report.max_error = error.max;
  double off_tree_squares = 0, all_squares = 0;
  for(std::size_t i = 0; i < errors.size(); ++i) {
    all_squares += errors[i] * errors[i];
    if(morph.off_tree[i]) off_tree_squares += errors[i] * errors[i];
  }
  report.off_tree_share = !morph.has_tree ? std::numeric_limits<double>::quiet_NaN()
                          : all_squares > 0 ? off_tree_squares / all_squares : 0;
  report.dihedral_deviation = morph.dihedral_deviation(report.t, frame.points());
  if(check_intersections) report.self_intersects = CGAL::Polygon_mesh_processing::does_self_intersect(frame);
  return errors;
}

} // namespace isometric_morph_tool
