// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_SHAPE_PATH_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_SHAPE_PATH_H

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/Keyframe_curves.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The point of the shape space at one time of a morph, as the reconstructions read it: every edge length and
// the normal of every face the walk enters. A reconstruction turns it back into positions.
struct Path_point
{
  double t = 0;
  std::size_t segment = 0;  // t lies on the segment from key `segment` to the next one, at parameter u
  double u = 0;             // (two keys: u = t, also outside [0, 1])
  std::vector<double> lengths;           // by edge index
  std::vector<Eigen::Vector3d> normals;  // by walk step, in the canonical frame of its component

  // Outside [0, 1] (two keys only) the lengths of a face may violate the triangle inequality.
  bool is_extrapolated() const { return t < 0 || t > 1; }
};

// The path of a morph in the shape space through K >= 2 keys at increasing times from 0 to 1.
// - Two keys: the paper's straight line, lengths linear and normals by slerp (`Direction_interpolation`), also
//   outside [0, 1] (extrapolation).
// - More keys: the C1 curves of Keyframe_curves.h through every key (their corrections vanish with two keys, so
//   both agree there; the line is kept for two keys because it extrapolates and costs less).
class Shape_path
{
public:
  typedef Eigen::Vector3d Vector3;

  Shape_path() = default;

  // `key_lengths[k][e]`: the length of edge e in key k. `key_normals[k][i]` and `key_hinges[k][i]`: the normal
  // of the face that walk step i enters and the direction of its hinge (for the antipodal rule), in key k's
  // canonical frame of its component. `face_edges`: the three edges of every face.
  Shape_path(const Key_timeline& timeline, std::vector<std::vector<double> > key_lengths,
             const std::vector<std::vector<Vector3> >& key_normals,
             const std::vector<std::vector<Vector3> >& key_hinges,
             const std::vector<std::array<std::uint32_t, 3> >& face_edges)
    : m_timeline(timeline)
  {
    const std::size_t K = timeline.number_of_keys(), steps = key_normals.front().size();
    if(K == 2) {
      m_source_lengths = std::move(key_lengths[0]);
      m_target_lengths = std::move(key_lengths[1]);
      for(std::size_t i = 0; i < steps; ++i)
        m_line_normals.emplace_back(key_normals[0][i], key_normals[1][i], key_hinges[0][i]);
      return;
    }
    m_length_curve.emplace(timeline, std::move(key_lengths), face_edges);
    m_normal_curves.reserve(steps);
    for(std::size_t i = 0; i < steps; ++i) {
      std::vector<Direction_interpolation> segments;
      for(std::size_t k = 0; k + 1 < K; ++k)
        segments.emplace_back(key_normals[k][i], key_normals[k + 1][i], key_hinges[k][i]);
      m_normal_curves.emplace_back(timeline, std::move(segments));
    }
  }

  const Key_timeline& timeline() const { return m_timeline; }
  std::size_t number_of_keys() const { return m_timeline.number_of_keys(); }
  bool is_line() const { return !m_length_curve; }
  std::size_t number_of_segments() const { return number_of_keys() - 1; }

  // The segment and parameter of time t (refused outside the keys' times when there are more than two keys).
  Key_timeline::Location locate(double t) const
  {
    if(is_line()) return {0, t};
    return m_timeline.locate(t);
  }

  // The point at time t, into `x` (its buffers are reused from frame to frame).
  void evaluate(double t, Path_point& x) const
  {
    const Key_timeline::Location at = locate(t);
    x.t = t;
    x.segment = at.segment;
    x.u = at.u;
    if(is_line()) {
      x.lengths.resize(m_source_lengths.size());
      for(std::size_t e = 0; e < x.lengths.size(); ++e)
        x.lengths[e] = interpolate_length(m_source_lengths[e], m_target_lengths[e], t);
      x.normals.resize(m_line_normals.size());
      for(std::size_t i = 0; i < x.normals.size(); ++i) x.normals[i] = m_line_normals[i].at(t);
    } else {
      x.lengths.resize(m_length_curve->number_of_edges());
      for(std::size_t e = 0; e < x.lengths.size(); ++e) x.lengths[e] = m_length_curve->length(e, at.segment, at.u);
      x.normals.resize(m_normal_curves.size());
      for(std::size_t i = 0; i < x.normals.size(); ++i) x.normals[i] = m_normal_curves[i].at(at.segment, at.u);
    }
    // Only extrapolation can reach a non-positive length (the curves keep half of every triangle's slack).
    for(const double length : x.lengths)
      if(!(length > 0))
        throw Invalid_input("at t = " + std::to_string(t) + " an interpolated edge length is not positive");
  }

  double length(std::size_t e, double t) const
  {
    if(is_line()) return interpolate_length(m_source_lengths[e], m_target_lengths[e], t);
    const Key_timeline::Location at = m_timeline.locate(t);
    return m_length_curve->length(e, at.segment, at.u);
  }

  Vector3 normal(std::size_t step, double t) const
  {
    if(is_line()) return m_line_normals[step].at(t);
    const Key_timeline::Location at = m_timeline.locate(t);
    return m_normal_curves[step].at(at.segment, at.u);
  }

private:
  Key_timeline m_timeline = Key_timeline::uniform(2);
  std::vector<double> m_source_lengths, m_target_lengths;   // a line: by edge
  std::vector<Direction_interpolation> m_line_normals;      // a line: by step
  std::optional<Keyframe_length_curve> m_length_curve;      // more keys
  std::vector<Keyframe_direction_curve> m_normal_curves;    // more keys: by step
};

// The path through the keys' lengths and normals: `keys` their shape-space points, `walk` the Tree_walk,
// `face_of_index` the faces by index and `positions` the keys' world coordinates by vertex index. A normal's
// hinge, for the antipodal rule, is the walk step's hinge edge in the key's canonical frame of the component.
template <class TriangleMesh, class Keys, class Walk>
Shape_path make_shape_path(const TriangleMesh& mesh, const Mesh_indices<TriangleMesh>& indices, const Keys& keys,
                           const Walk& walk,
                           const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& face_of_index,
                           const std::vector<std::vector<Eigen::Vector3d> >& positions, const Components& components,
                           const Key_timeline& timeline)
{
  const std::size_t K = keys.size();
  std::vector<std::vector<double> > lengths(K, std::vector<double>(indices.number_of_edges()));
  for(std::size_t k = 0; k < K; ++k)
    for(auto e : edges(mesh)) lengths[k][indices(e)] = keys[k].length(e);
  std::vector<std::vector<Eigen::Vector3d> > normals(K), hinges(K);
  for(std::size_t i = 0; i < walk.steps.size(); ++i) {
    const auto& step = walk.steps[i];
    const auto f = face_of_index[walk.face_of_walk[walk.roots.size() + i]];
    const std::size_t component = components.of_vertex[step.u];
    for(std::size_t k = 0; k < K; ++k) {
      const auto& frame = keys[k].canonical_frame(component);
      normals[k].push_back(keys[k].normal_vector(f));
      hinges[k].push_back(frame.to_canonical(positions[k][step.v]) - frame.to_canonical(positions[k][step.u]));
    }
  }
  std::vector<std::array<std::uint32_t, 3> > face_edges;
  for(auto f : faces(mesh)) {
    std::array<std::uint32_t, 3> three{};
    std::size_t j = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) three[j++] = std::uint32_t(indices(edge(h, mesh)));
    face_edges.push_back(three);
  }
  return Shape_path(timeline, std::move(lengths), normals, hinges, face_edges);
}

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_SHAPE_PATH_H
