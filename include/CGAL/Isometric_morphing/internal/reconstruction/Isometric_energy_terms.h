// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H

#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_fit.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The terms of the isometric energy of a pose pair in dense vertex indices: the edges, the hinges (interior edges
// with their two faces, oriented as `signed_dihedral_angle()`), and the targets at time t, l*_e(t) and
// Theta_h(t) (from theta_h(S0) to theta_h(S1) the shorter way round). Built from the faces' corners (three per
// face) and the two poses' positions; the edges are ordered by their lower, then higher vertex index.
struct Isometric_energy_terms
{
  typedef Eigen::Vector3d Vector3;

  std::vector<Gauss_newton_fit::Edge> edge_ends;
  std::vector<Gauss_newton_fit::Hinge> hinges;
  std::vector<double> source_lengths, target_lengths, source_angles, angle_changes;

  Isometric_energy_terms() = default;

  Isometric_energy_terms(const std::vector<std::uint32_t>& face_vertices, const std::vector<Vector3>& source,
                         const std::vector<Vector3>& target)
  {
    build(face_vertices, source, target);
  }

  // The same from a triangle mesh and its two poses, in the iteration order of `Mesh_indices`.
  template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class GeomTraits>
  Isometric_energy_terms(const TriangleMesh& mesh, const Mesh_indices<TriangleMesh>& index,
                         SourcePointMap source_points, TargetPointMap target_points, const GeomTraits& gt)
  {
    std::vector<std::uint32_t> face_vertices;
    for(auto f : faces(mesh))
      for(auto v : vertices_around_face(halfedge(f, mesh), mesh)) face_vertices.push_back(std::uint32_t(index(v)));
    std::vector<Vector3> source, target;
    for(auto v : vertices(mesh)) {
      source.push_back(to_vector3(get(source_points, v), gt));
      target.push_back(to_vector3(get(target_points, v), gt));
    }
    build(face_vertices, source, target);
  }

  std::vector<double> lengths_at(double t) const
  {
    std::vector<double> lengths(edge_ends.size());
    for(std::size_t k = 0; k < edge_ends.size(); ++k)
      lengths[k] = interpolate_length(source_lengths[k], target_lengths[k], t);
    return lengths;
  }

  std::vector<double> angles_at(double t) const
  {
    std::vector<double> angles(hinges.size());
    for(std::size_t h = 0; h < hinges.size(); ++h) angles[h] = source_angles[h] + t * angle_changes[h];
    return angles;
  }

  // The preconditioner's lengths: the mean of the two poses' (the frames' lie in between).
  std::vector<double> mean_lengths() const { return lengths_at(0.5); }

private:
  // Every corner's outgoing halfedge (a, b) with the face's third vertex c, sorted by the undirected edge: an
  // edge is one halfedge (a border) or two (a hinge, the first face's (a, b, c) with the other face's third).
  void build(const std::vector<std::uint32_t>& face_vertices, const std::vector<Vector3>& source,
             const std::vector<Vector3>& target)
  {
    struct Halfedge
    {
      std::uint32_t low, high, a, b, c;
    };
    std::vector<Halfedge> halfedges;
    halfedges.reserve(face_vertices.size());
    for(std::size_t corner = 0; corner < face_vertices.size(); corner += 3)
      for(std::size_t j = 0; j < 3; ++j) {
        const std::uint32_t a = face_vertices[corner + j], b = face_vertices[corner + (j + 1) % 3],
                            c = face_vertices[corner + (j + 2) % 3];
        halfedges.push_back({std::min(a, b), std::max(a, b), a, b, c});
      }
    std::stable_sort(halfedges.begin(), halfedges.end(), [](const Halfedge& x, const Halfedge& y) {
      return x.low != y.low ? x.low < y.low : x.high < y.high;
    });
    for(std::size_t k = 0; k < halfedges.size();) {
      const Halfedge& h = halfedges[k];
      edge_ends.push_back(Gauss_newton_fit::Edge{h.a, h.b});
      source_lengths.push_back((source[h.b] - source[h.a]).norm());
      target_lengths.push_back((target[h.b] - target[h.a]).norm());
      const bool interior = k + 1 < halfedges.size() && halfedges[k + 1].low == h.low && halfedges[k + 1].high == h.high;
      if(interior) {
        const Gauss_newton_fit::Hinge q{h.a, h.b, h.c, halfedges[k + 1].c};
        hinges.push_back(q);
        auto angle = [&](const std::vector<Vector3>& x) {
          return Gauss_newton_fit::dihedral_angle(x[q[0]], x[q[1]], x[q[2]], x[q[3]]);
        };
        source_angles.push_back(angle(source));
        angle_changes.push_back(std::remainder(angle(target) - source_angles.back(), 2 * M_PI));
      }
      k += interior ? 2 : 1;
    }
  }
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H
