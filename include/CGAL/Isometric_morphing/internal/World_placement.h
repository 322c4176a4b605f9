// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_WORLD_PLACEMENT_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_WORLD_PLACEMENT_H

#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The rigid motion that best carries the points `from` onto the points `to` in the least-squares sense (Kabsch:
// Eigen's umeyama() without scaling).
inline Eigen::Isometry3d best_rigid_fit(const std::vector<Vector3>& from, const std::vector<Vector3>& to)
{
  Eigen::Matrix3Xd a(3, from.size()), b(3, to.size());
  for(std::size_t i = 0; i < from.size(); ++i) {
    a.col(Eigen::Index(i)) = from[i];
    b.col(Eigen::Index(i)) = to[i];
  }
  Eigen::Isometry3d motion;
  motion.matrix() = Eigen::umeyama(a, b, false);
  return motion;
}

// The component with the most vertices (the first of them on a tie), given each vertex's component (`none` for a
// vertex on no face) and the number of components (at least one).
inline std::size_t largest_component(const std::vector<std::uint32_t>& vertex_component, std::size_t number)
{
  std::vector<std::size_t> size(number, 0);
  for(std::uint32_t c : vertex_component)
    if(c < number) ++size[c];
  return std::size_t(std::max_element(size.begin(), size.end()) - size.begin());
}

// The placement of every connected component at time t. Component i is placed by X_i(0) in the source and
// X_i(1) in the target, so it moves by S_i = X_i(1) X_i(0)^-1. All components share a common reference motion
// G, the motion S_r of the largest component r (the body that the small parts belong to), and each moves by
//     X_i(t) = G(t) D_i(t) X_i(0),   D_i = G^-1 S_i,
// G(t) and D_i(t) screw interpolations. Components that move with the reference (S_i = G) move by exactly G(t)
// and stay together; components whose motions differ a little drift apart a little. Nothing depends on a pivot
// point, so a rigid pair follows the same path whatever its root faces, and one component moves by the screw
// of its own motion. The ends are reproduced exactly. (The best rigid fit of the whole mesh is no good
// reference: for a pair that is not rigid it can be far from every component's motion, up to a half turn, as
// for the strip of the paper's Figure 2, and the whole frame would swing through it.)
class Component_placement_interpolation
{
public:
  Component_placement_interpolation() = default;

  // `reference`: the index of the component whose motion is the common reference.
  Component_placement_interpolation(const std::vector<Eigen::Isometry3d>& source,
                                    const std::vector<Eigen::Isometry3d>& target, std::size_t reference)
    : m_source(source), m_target(target)
  {
    const Eigen::Isometry3d common = target[reference] * source[reference].inverse(Eigen::Isometry);
    m_common = Screw_motion_interpolation(common);
    const Eigen::Isometry3d common_inverse = common.inverse(Eigen::Isometry);
    for(std::size_t i = 0; i < source.size(); ++i)
      m_relative.emplace_back(common_inverse * target[i] * source[i].inverse(Eigen::Isometry));
  }

  std::size_t size() const { return m_source.size(); }

  // The placements of all components at time t (the common motion evaluated once).
  std::vector<Eigen::Isometry3d> at(double t) const
  {
    if(t == 0.0) return m_source;
    if(t == 1.0) return m_target;
    const Eigen::Isometry3d common = m_common.at(t);
    std::vector<Eigen::Isometry3d> placements;
    placements.reserve(size());
    for(std::size_t i = 0; i < size(); ++i) placements.push_back(common * m_relative[i].at(t) * m_source[i]);
    return placements;
  }

private:
  std::vector<Eigen::Isometry3d> m_source, m_target;
  Screw_motion_interpolation m_common;
  std::vector<Screw_motion_interpolation> m_relative;
};

// The last stage of a frame: each component's canonical positions carried to the world by its placement at
// time t (Component_placement_interpolation of the components' canonical frames).
class World_placement
{
public:
  World_placement() = default;

  template <class TriangleMesh, class GeomTraits>
  World_placement(const Shape_space_point<TriangleMesh, GeomTraits>& source,
                  const Shape_space_point<TriangleMesh, GeomTraits>& target, std::vector<std::uint32_t> vertex_component)
    : m_vertex_component(std::move(vertex_component))
  {
    std::vector<Eigen::Isometry3d> from, to;
    for(std::size_t i = 0; i < source.number_of_components(); ++i) {
      from.push_back(placement_of(source.canonical_frame(i)));
      to.push_back(placement_of(target.canonical_frame(i)));
    }
    m_placements = Component_placement_interpolation(from, to, largest_component(m_vertex_component, from.size()));
  }

  std::size_t number_of_components() const { return m_placements.size(); }
  std::uint32_t component_of_vertex(std::size_t x) const { return m_vertex_component[x]; }

  // The canonical frame of every component at time t.
  std::vector<Canonical_frame> frames_at(double t) const
  {
    std::vector<Canonical_frame> frames;
    frames.reserve(number_of_components());
    for(const Eigen::Isometry3d& placement : m_placements.at(t)) {
      Canonical_frame frame;
      frame.rotation = placement.linear().transpose();
      frame.origin = placement.translation();
      frames.push_back(frame);
    }
    return frames;
  }

  // Writes the world position of every vertex (`vertices`, by index) from its canonical position.
  template <class Vertex, class OutputPointMap, class GeomTraits>
  void put_in_world(double t, const std::vector<Vector3>& canonical, const std::vector<Vertex>& vertices,
                    OutputPointMap output, const GeomTraits& gt) const
  {
    const std::vector<Canonical_frame> frames = frames_at(t);
    for(std::size_t i = 0; i < vertices.size(); ++i)
      put(output, vertices[i], to_point_3(frames[m_vertex_component[i]].to_world(canonical[i]), gt));
  }

private:
  // Canonical coordinates to the world: the inverse of the frame's world-to-canonical map.
  static Eigen::Isometry3d placement_of(const Canonical_frame& frame)
  {
    Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
    placement.linear() = frame.rotation.transpose();
    placement.translation() = frame.origin;
    return placement;
  }

  Component_placement_interpolation m_placements;
  std::vector<std::uint32_t> m_vertex_component;  // by vertex index
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_WORLD_PLACEMENT_H
