// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The morph isometric-morph runs, whatever the method: one of the package's methods or a baseline behind one
// pose_at, with the measures of a frame against the path it follows (the metrics file's figures).

#ifndef ISOMETRIC_MORPHING_SRC_TOOL_MORPH_H
#define ISOMETRIC_MORPHING_SRC_TOOL_MORPH_H

#include "metrics_json.h"
#include "pose_pair_io.h"
#include "tool_options.h"

#include <functional>
#include <string>
#include <vector>

namespace isometric_morph_tool {

using isometric_morph_io::Mesh;
typedef Mesh::Property_map<isometric_morph_io::Vertex, isometric_morph_io::Point> Point_map;

// The morph the tool runs: one of the package's methods or a baseline, behind one pose_at, and the measures of a
// frame against the path it follows.
struct Morph
{
  std::function<void(double, Point_map)> pose_at;
  std::string method;
  std::vector<bool> off_tree;  // by edge, in the order of edges(mesh): off the spanning trees (none for baselines)
  bool has_tree = false;
  std::vector<double> key_times{0, 1};
  // The relative length error of every edge (in the order of edges(mesh)) of the frame at t against the path's
  // lengths, and the mean dihedral deviation, in degrees, against its dihedral target.
  std::function<std::vector<double>(double, Point_map)> length_errors;
  std::function<double(double, Point_map)> dihedral_deviation;
};

// The morph of `settings` on `mesh` through `keys` (two or more, checked by the options for the baselines, which
// take two), poses of `mesh`. Throws CGAL::Isometric_morphing::Invalid_input on a pose it cannot morph, and
// CGAL::Isometric_morphing::Setup_cancelled when `callback` (the package's, called during a long setup with the
// share done) returns false.
Morph make_morph(const Settings& settings, const Mesh& mesh, const std::vector<Point_map>& keys,
                 const std::function<bool(double)>& callback = {});

// The measures of `frame`, the morph's frame at report.t (set by the caller), against the path: the edge-length
// errors, the off-tree share, the dihedral deviation and, if `check_intersections`, whether it self-intersects.
// Returns the relative length error of every edge (Morph::length_errors), which the viewer's colours read.
std::vector<double> measure_frame(const Morph& morph, Mesh& frame, bool check_intersections, Frame_report& report);

} // namespace isometric_morph_tool

#endif
