// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_VERTEX_WALK_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_VERTEX_WALK_H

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
// The walk streams through its steps once per frame, and their size sets its speed. Next to the steps it reads
// each normal's great circle (56 bytes, where a Direction_interpolation takes 96), evaluated inline with the
// very operations of Direction_interpolation::at(): the same bits. The few normals on another path (nearly
// equal or antipodal directions) are evaluated by the tree walk's Direction_interpolation.
class Vertex_walk : public Reconstruction_defaults
{
  typedef Eigen::Vector3d Vector3;

public:
  static constexpr Reconstruction_method method = Reconstruction_method::polygon;

  explicit Vertex_walk(const Reconstruction_input& input)
  {
    m_circles.resize(input.walk.normals.size());
    for(std::size_t i = 0; i < m_circles.size(); ++i) {
      Great_circle& circle = m_circles[i];
      const Direction_interpolation& normal = input.walk.normals[i];
      circle.angle = normal.is_great_circle(circle.n0, circle.n1) ? normal.angle()
                                                                   : std::numeric_limits<double>::quiet_NaN();
    }
  }

  bool uses_exact_walk() const { return true; }

  // Every vertex is written: p need not be cleared first.
  void positions(const Tree_walk& walk, const World_placement&, double t, std::vector<Vector3>& p) const
  {
    for(const Root_placement& r : walk.roots) Hinge_step::place_root(r, t, p[r.a], p[r.b], p[r.c]);
    for(std::size_t i = 0; i < walk.steps.size(); ++i) {
      const Walk_step& s = walk.steps[i];
      const Great_circle& circle = m_circles[i];
      const Vector3 n = std::isnan(circle.angle)
                          ? walk.normals[i].at(t)
                          : Vector3(std::cos(t * circle.angle) * circle.n0 + std::sin(t * circle.angle) * circle.n1);
      p[s.c] = Hinge_step::place<Hinge_step::Hinge::interpolated>(s, n, p[s.u], p[s.v], p[s.o], t);
    }
  }

private:
  // n(t) = cos(t angle) n0 + sin(t angle) n1; angle NaN: another path.
  struct Great_circle
  {
    Vector3 n0, n1;
    double angle;
  };

  std::vector<Great_circle> m_circles;  // by step
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_VERTEX_WALK_H
