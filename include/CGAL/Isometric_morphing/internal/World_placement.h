// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_WORLD_PLACEMENT_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_WORLD_PLACEMENT_H

#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The last stage of a frame: each component's canonical positions carried to the world by its own
// interpolated rigid motion (the slerp of the rotations, the lerp of the root vertex's positions).
class World_placement
{
public:
  World_placement() = default;

  template <class TriangleMesh, class GeomTraits>
  World_placement(const Shape_space_point<TriangleMesh, GeomTraits>& source,
                  const Shape_space_point<TriangleMesh, GeomTraits>& target, std::vector<std::uint32_t> vertex_component)
    : m_vertex_component(std::move(vertex_component))
  {
    for(std::size_t i = 0; i < source.number_of_components(); ++i)
      m_motions.emplace_back(source.canonical_frame(i), target.canonical_frame(i));
  }

  std::size_t number_of_components() const { return m_motions.size(); }
  std::uint32_t component_of_vertex(std::size_t x) const { return m_vertex_component[x]; }

  // The canonical frame of every component at time t.
  std::vector<Canonical_frame> frames_at(double t) const
  {
    std::vector<Canonical_frame> frames;
    frames.reserve(m_motions.size());
    for(const Rigid_motion_interpolation& motion : m_motions) frames.push_back(motion.at(t));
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
  std::vector<Rigid_motion_interpolation> m_motions;  // one per component
  std::vector<std::uint32_t> m_vertex_component;      // by vertex index
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_WORLD_PLACEMENT_H
