// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_POLYGON_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_POLYGON_RECONSTRUCTION_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Reconstruction_method::polygon, Theorem 1: on a triangulated polygon the dual graph is a tree and every
// vertex is placed once, uniquely, by the walk.
//
class Polygon_reconstruction : public Reconstruction_defaults
{
  typedef Eigen::Vector3d Vector3;

public:
  static constexpr Reconstruction_method method = Reconstruction_method::polygon;

  explicit Polygon_reconstruction(const Reconstruction_input&) {}

  bool uses_exact_walk() const { return true; }

  // Every vertex is written: p need not be cleared first.
  void positions(const Tree_walk& walk, const World_placement&, const Path_point& x, std::vector<Vector3>& p) const
  {
    for(const Root_placement& r : walk.roots) Hinge_step::place_root(r, x, p[r.a], p[r.b], p[r.c]);
    for(std::size_t i = 0; i < walk.steps.size(); ++i) {
      const Walk_step& s = walk.steps[i];
      p[s.c] = Hinge_step::place<Hinge_step::Hinge::interpolated>(s, x.normals[i], p[s.u], p[s.v], p[s.o], x);
    }
  }
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_POLYGON_RECONSTRUCTION_H
