// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_VERTEX_WALK_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_VERTEX_WALK_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>

#include <Eigen/Core>

#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Reconstruction_method::polygon, Theorem 1: on a triangulated polygon the dual graph is a tree and every
// vertex is placed once, uniquely, by the walk.
class Vertex_walk : public Reconstruction_defaults
{
public:
  static constexpr Reconstruction_method method = Reconstruction_method::polygon;

  explicit Vertex_walk(const Reconstruction_input&) {}

  bool uses_exact_walk() const { return true; }

  // Every vertex is written: no need to clear p first.
  void positions(const Tree_walk& walk, const World_placement&, double t, std::vector<Eigen::Vector3d>& p) const
  {
    for(const Root_placement& r : walk.roots) Hinge_step::place_root(r, t, p[r.a], p[r.b], p[r.c]);
    for(const Walk_step& s : walk.steps)
      p[s.c] = Hinge_step::place<Hinge_step::Hinge::interpolated>(s, p[s.u], p[s.v], p[s.o], t);
  }
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_VERTEX_WALK_H
