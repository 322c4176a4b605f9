// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H

#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_fit.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The terms of the isometric energy of a pose pair in dense indices (iteration order of `Mesh_indices`): the
// edges, the hinges (interior edges with their two faces, oriented as `signed_dihedral_angle()`), and the
// targets at time t, l*_e(t) and Theta_h(t) (from theta_h(S0) to theta_h(S1) the shorter way round).
struct Isometric_energy_terms
{
  std::vector<Gauss_newton_fit::Edge> edge_ends;
  std::vector<Gauss_newton_fit::Hinge> hinges;
  std::vector<double> source_lengths, target_lengths, source_angles, angle_changes;

  template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class GeomTraits>
  Isometric_energy_terms(const TriangleMesh& mesh, const Mesh_indices<TriangleMesh>& index,
                         SourcePointMap source_points, TargetPointMap target_points, const GeomTraits& gt)
  {
    auto length = [&](auto vpm, auto h) {
      return (to_vector3(get(vpm, target(h, mesh)), gt) - to_vector3(get(vpm, source(h, mesh)), gt)).norm();
    };
    for(auto e : edges(mesh)) {
      const auto h = halfedge(e, mesh);
      edge_ends.push_back(Gauss_newton_fit::Edge{std::uint32_t(index(source(h, mesh))), std::uint32_t(index(target(h, mesh)))});
      source_lengths.push_back(length(source_points, h));
      target_lengths.push_back(length(target_points, h));
      if(CGAL::is_border(e, mesh)) continue;
      hinges.push_back(Gauss_newton_fit::Hinge{std::uint32_t(index(source(h, mesh))), std::uint32_t(index(target(h, mesh))),
                        std::uint32_t(index(target(next(h, mesh), mesh))),
                        std::uint32_t(index(target(next(opposite(h, mesh), mesh), mesh)))});
      const double theta0 = signed_dihedral_angle(mesh, source_points, e, gt);
      source_angles.push_back(theta0);
      angle_changes.push_back(std::remainder(signed_dihedral_angle(mesh, target_points, e, gt) - theta0, 2 * M_PI));
    }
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
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ISOMETRIC_ENERGY_TERMS_H
