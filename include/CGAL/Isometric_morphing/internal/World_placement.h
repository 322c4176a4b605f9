// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_WORLD_PLACEMENT_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_WORLD_PLACEMENT_H

#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/Keyframe_curves.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <optional>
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
// Through more keys the same holds key by key, with G and D_i the C1 motion curves (Keyframe_motion_curve)
// through their values at the keys, G_k = X_r(k) X_r(0)^-1 and D_i,k = G_k^-1 X_i(k) X_i(0)^-1.
class Component_placement_interpolation
{
public:
  Component_placement_interpolation() = default;
  // `keys[k][i]`: the placement of component i in key k; `reference`: the index of the component whose motion
  // is the common reference.
  Component_placement_interpolation(const Key_timeline& timeline, std::vector<std::vector<Eigen::Isometry3d> > keys,
                                    std::size_t reference)
    : m_timeline(timeline), m_keys(std::move(keys))
  {
    const std::vector<Eigen::Isometry3d>&source = m_keys.front(), &target = m_keys.back();
    if(m_keys.size() == 2) {
      const Eigen::Isometry3d common = target[reference] * source[reference].inverse(Eigen::Isometry);
      m_common = Screw_motion_interpolation(common);
      const Eigen::Isometry3d common_inverse = common.inverse(Eigen::Isometry);
      for(std::size_t i = 0; i < source.size(); ++i)
        m_relative.emplace_back(common_inverse * target[i] * source[i].inverse(Eigen::Isometry));
      return;
    }
    auto motion = [&](std::size_t k, std::size_t i) { return m_keys[k][i] * source[i].inverse(Eigen::Isometry); };
    std::vector<Eigen::Isometry3d> common(1, Eigen::Isometry3d::Identity());
    for(std::size_t k = 1; k < m_keys.size(); ++k) common.push_back(motion(k, reference));
    for(std::size_t i = 0; i < source.size(); ++i) {
      std::vector<Eigen::Isometry3d> relative(1, Eigen::Isometry3d::Identity());
      for(std::size_t k = 1; k < m_keys.size(); ++k)
        relative.push_back(common[k].inverse(Eigen::Isometry) * motion(k, i));
      m_relative_curves.emplace_back(timeline, std::move(relative));
    }
    m_common_curve.emplace(timeline, std::move(common));
  }

  std::size_t size() const { return m_keys.front().size(); }

  // The placements of all components at time t (the common motion evaluated once); the keys' own at their times.
  std::vector<Eigen::Isometry3d> at(double t) const
  {
    if(!m_common_curve) {
      if(t == 0.0) return m_keys.front();
      if(t == 1.0) return m_keys.back();
      const Eigen::Isometry3d common = m_common.at(t);
      std::vector<Eigen::Isometry3d> placements;
      placements.reserve(size());
      for(std::size_t i = 0; i < size(); ++i) placements.push_back(common * m_relative[i].at(t) * m_keys.front()[i]);
      return placements;
    }
    const Key_timeline::Location at = m_timeline.locate(t);
    if(at.u == 0.0) return m_keys[at.segment];
    if(at.u == 1.0) return m_keys[at.segment + 1];
    const Eigen::Isometry3d common = m_common_curve->at(at.segment, at.u);
    std::vector<Eigen::Isometry3d> placements;
    placements.reserve(size());
    for(std::size_t i = 0; i < size(); ++i)
      placements.push_back(common * m_relative_curves[i].at(at.segment, at.u) * m_keys.front()[i]);
    return placements;
  }

private:
  Key_timeline m_timeline = Key_timeline::uniform(2);
  std::vector<std::vector<Eigen::Isometry3d> > m_keys = {{}, {}};  // [key][component]
  Screw_motion_interpolation m_common;                  // two keys
  std::vector<Screw_motion_interpolation> m_relative;   // two keys: by component
  std::optional<Keyframe_motion_curve> m_common_curve;  // more keys
  std::vector<Keyframe_motion_curve> m_relative_curves; // more keys: by component
};

// The last stage of a frame: each component's canonical positions carried to the world by its placement at
// time t (Component_placement_interpolation of the components' canonical frames).
class World_placement
{
public:
  World_placement() = default;

  // `keys`: the shape-space points of the keys, at the times of `timeline`.
  template <class KeyPoints>
  World_placement(const Key_timeline& timeline, const KeyPoints& keys, std::vector<std::uint32_t> vertex_component)
    : m_vertex_component(std::move(vertex_component))
  {
    std::vector<std::vector<Eigen::Isometry3d> > placements;
    for(const auto& key : keys) {
      placements.emplace_back();
      for(std::size_t i = 0; i < key.number_of_components(); ++i)
        placements.back().push_back(placement_of(key.canonical_frame(i)));
    }
    const std::size_t components = placements.front().size();
    m_placements = Component_placement_interpolation(timeline, std::move(placements),
                                                     largest_component(m_vertex_component, components));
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
