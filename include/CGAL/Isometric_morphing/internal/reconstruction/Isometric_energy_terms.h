// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H

#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/Keyframe_curves.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_fit.h>

#include <CGAL/number_type_config.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The terms of the isometric energy of a pose pair, or of a path through more keys, in dense vertex indices: the
// edges, the hinges (interior edges with their two faces, oriented as `signed_dihedral_angle()`), and the targets
// at time t, l*_e(t) and Theta_h(t). Between two poses the lengths are linear in t and Theta_h goes from
// theta_h(S0) to theta_h(S1) the shorter way round. Through more keys both follow the C1 curves of the shape
// path (Keyframe_curves.h: the lengths as Shape_path's, the angles through the keys' angles, each key's the
// shorter way round from the one before). Built from the faces' corners (three per face) and the keys'
// positions; the edges are ordered by their lower, then higher vertex index.
struct Isometric_energy_terms
{
  typedef Eigen::Vector3d Vector3;

  std::vector<Gauss_newton_fit<>::Edge> edge_ends;
  std::vector<Gauss_newton_fit<>::Hinge> hinges;
  // two poses: the line
  std::vector<double> source_lengths, target_lengths, source_angles, angle_changes;
  // more keys: the curves, by key then edge or hinge
  std::optional<Keyframe_length_curve> length_curve, angle_curve;

  Isometric_energy_terms() = default;

  Isometric_energy_terms(const std::vector<std::uint32_t>& face_vertices, const std::vector<Vector3>& source,
                         const std::vector<Vector3>& target)
  {
    build(face_vertices, {source, target}, Key_timeline::uniform(2));
  }

  // Through the keys `keys[k]` (by vertex index) at the times of `timeline`.
  Isometric_energy_terms(const std::vector<std::uint32_t>& face_vertices,
                         const std::vector<std::vector<Vector3> >& keys, const Key_timeline& timeline)
  {
    build(face_vertices, keys, timeline);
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
      source.push_back(to_eigen(get(source_points, v), gt));
      target.push_back(to_eigen(get(target_points, v), gt));
    }
    build(face_vertices, {source, target}, Key_timeline::uniform(2));
  }

  std::vector<double> lengths_at(double t) const
  {
    std::vector<double> lengths(edge_ends.size());
    if(length_curve) {
      length_curve->lengths(t, lengths);
      return lengths;
    }
    for(std::size_t k = 0; k < edge_ends.size(); ++k)
      lengths[k] = interpolate_length(source_lengths[k], target_lengths[k], t);
    return lengths;
  }

  std::vector<double> angles_at(double t) const
  {
    std::vector<double> angles(hinges.size());
    if(angle_curve) {
      angle_curve->lengths(t, angles);
      return angles;
    }
    for(std::size_t h = 0; h < hinges.size(); ++h) angles[h] = source_angles[h] + t * angle_changes[h];
    return angles;
  }

  // The preconditioner's lengths: the mean of the two poses' (the frames' lie in between).
  std::vector<double> mean_lengths() const { return lengths_at(0.5); }

private:
  // Every corner's outgoing halfedge (a, b) with the face's third vertex c, sorted by the undirected edge: an
  // edge is one halfedge (a border) or two (a hinge, the first face's (a, b, c) with the other face's third).
  void build(const std::vector<std::uint32_t>& face_vertices, const std::vector<std::vector<Vector3> >& keys,
             const Key_timeline& timeline)
  {
    struct Halfedge
    {
      std::uint32_t low, high, a, b, c, corner;
    };
    std::vector<Halfedge> halfedges;
    halfedges.reserve(face_vertices.size());
    for(std::size_t corner = 0; corner < face_vertices.size(); corner += 3)
      for(std::size_t j = 0; j < 3; ++j) {
        const std::uint32_t a = face_vertices[corner + j], b = face_vertices[corner + (j + 1) % 3],
                            c = face_vertices[corner + (j + 2) % 3];
        halfedges.push_back({std::min(a, b), std::max(a, b), a, b, c, std::uint32_t(corner + j)});
      }
    std::stable_sort(halfedges.begin(), halfedges.end(), [](const Halfedge& x, const Halfedge& y) {
      return x.low != y.low ? x.low < y.low : x.high < y.high;
    });
    const std::size_t K = keys.size();
    std::vector<std::vector<double> > key_lengths(K), key_angles(K);  // more keys
    std::vector<std::array<std::uint32_t, 3> > face_edges(face_vertices.size() / 3);
    for(std::size_t k = 0; k < halfedges.size();) {
      const Halfedge& h = halfedges[k];
      const bool interior =
        k + 1 < halfedges.size() && halfedges[k + 1].low == h.low && halfedges[k + 1].high == h.high;
      for(std::size_t i = k; i < k + (interior ? 2 : 1); ++i)
        face_edges[halfedges[i].corner / 3][halfedges[i].corner % 3] = std::uint32_t(edge_ends.size());
      edge_ends.push_back(Gauss_newton_fit<>::Edge{h.a, h.b});
      auto length = [&](const std::vector<Vector3>& x) { return (x[h.b] - x[h.a]).norm(); };
      if(K == 2) {
        source_lengths.push_back(length(keys[0]));
        target_lengths.push_back(length(keys[1]));
      } else {
        for(std::size_t key = 0; key < K; ++key) key_lengths[key].push_back(length(keys[key]));
      }
      if(interior) {
        const Gauss_newton_fit<>::Hinge q{h.a, h.b, h.c, halfedges[k + 1].c};
        hinges.push_back(q);
        auto angle = [&](const std::vector<Vector3>& x) {
          return Gauss_newton_fit<>::dihedral_angle(x[q[0]], x[q[1]], x[q[2]], x[q[3]]);
        };
        if(K == 2) {
          source_angles.push_back(angle(keys[0]));
          angle_changes.push_back(std::remainder(angle(keys[1]) - source_angles.back(), 2 * CGAL_PI));
        } else {
          key_angles[0].push_back(angle(keys[0]));
          for(std::size_t key = 1; key < K; ++key) {
            const double before = key_angles[key - 1].back();
            key_angles[key].push_back(before + std::remainder(angle(keys[key]) - before, 2 * CGAL_PI));
          }
        }
      }
      k += interior ? 2 : 1;
    }
    if(K == 2) return;
    length_curve.emplace(timeline, std::move(key_lengths), face_edges);
    // The angles' curve is the lengths' without faces: nothing to keep valid, so no velocity is scaled.
    angle_curve.emplace(timeline, std::move(key_angles), std::vector<std::array<std::uint32_t, 3> >());
  }
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H
