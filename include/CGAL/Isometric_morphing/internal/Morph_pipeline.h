// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_MORPH_PIPELINE_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_MORPH_PIPELINE_H

// The work behind Isometric_morph, in the paper's order: validation, the spanning forest of the dual for the
// change of dihedral angles (Dual_tree.h), the shape-space point of every key (Shape_space.h), the world
// placement of the components (World_placement.h), the packed walk (Tree_walk.h), the shape path
// (Shape_path.h), and the one reconstruction object of the method (reconstruction/), which turns a point of the
// path into canonical positions.

#include <CGAL/Isometric_morphing/Dual_tree.h>
#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/parameters.h>
#include <CGAL/Isometric_morphing/validation.h>
#include <CGAL/Isometric_morphing/internal/Keyframe_curves.h>
#include <CGAL/Isometric_morphing/internal/Parallel_for.h>
#include <CGAL/Isometric_morphing/internal/Setup_progress.h>
#include <CGAL/Isometric_morphing/internal/Shape_path.h>
#include <CGAL/Isometric_morphing/internal/World_placement.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Exponential_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Face_copy_walk.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Least_squares_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Polygon_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Refined_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Tree_walk.h>

#include <boost/property_map/function_property_map.hpp>

#include <Eigen/Core>

#include <cmath>
#include <deque>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The reconstruction classes, one per method (Reconstruction_interface.h); those that solve sparse systems do so
// with `SolverTraits`.
template <class SolverTraits>
using Reconstructions =
  Reconstruction_registry<Polygon_reconstruction, Tree_reconstruction, Average_reconstruction,
                          Exponential_reconstruction, Least_squares_reconstruction<SolverTraits>,
                          Refined_reconstruction<SolverTraits>, Gauss_newton_reconstruction<SolverTraits> >;

// How the messages name a pose: the source and the target of two, key k of more.
inline std::string key_name(std::size_t k, std::size_t keys)
{
  if(keys == 2) return k == 0 ? "source" : "target";
  return "key " + std::to_string(k);
}

// The timeline of `keys` keys at `times`, or at k / (K - 1) when `times` is empty.
inline Key_timeline key_timeline(std::size_t keys, const std::vector<double>& times)
{
  if(times.empty()) return Key_timeline::uniform(keys);
  if(times.size() != keys)
    throw Invalid_input(std::to_string(times.size()) + " key times for " + std::to_string(keys) + " keys");
  Key_timeline timeline(times);
  if(times.front() != 0.0)
    throw Invalid_input("the time of key 0 must be 0, not " + std::to_string(times.front()));
  if(times.back() != 1.0)
    throw Invalid_input("the time of the last key (" + std::to_string(keys - 1) + ") must be 1, not " +
                        std::to_string(times.back()));
  return timeline;
}

// The mesh of the first key, on which the morph of `keys` lives.
template <class TriangleMesh>
const TriangleMesh& first_key_mesh(const std::vector<TriangleMesh>& keys)
{
  if(keys.size() < 2)
    throw Invalid_input("a keyframe path needs at least two keys, not " + std::to_string(keys.size()));
  return keys.front();
}

template <class TriangleMesh, class GeomTraits, class SolverTraits, class ConcurrencyTag>
class Morph_pipeline
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef Eigen::Vector3d Vector3;

public:
  typedef std::vector<typename GeomTraits::Point_3> Key_points;  // a pose, by vertex index

  Morph_pipeline(const TriangleMesh& mesh, const GeomTraits& gt) : m_mesh(mesh), m_indices(mesh), m_gt(gt) {}
  Morph_pipeline(const Morph_pipeline&) = delete;
  Morph_pipeline& operator=(const Morph_pipeline&) = delete;

  template <class PointMap>
  Key_points key_points(PointMap points) const
  {
    Key_points result;
    result.reserve(vertices(m_mesh).size());
    for(vertex_descriptor v : vertices(m_mesh)) result.push_back(get(points, v));
    return result;
  }

  // All the per-morph work, once.
  void build(std::vector<Key_points> keys, const Key_timeline& timeline, const Settings<TriangleMesh>& settings)
  {
    if(faces(m_mesh).empty())
      throw Invalid_input("the mesh has no faces");
    if(vertices(m_mesh).size() >= std::size_t(Tree_walk::no_step) ||
       faces(m_mesh).size() >= std::size_t(Tree_walk::no_step))
      throw Invalid_input("the mesh has more than 2^32 - 2 vertices or faces");
    const std::size_t K = keys.size();
    const Setup_progress progress(settings.callback);
    progress.report(0);
    auto key = [&](std::size_t k) {
      return boost::make_function_property_map<vertex_descriptor>(
        [&keys, k, this](vertex_descriptor v) -> const typename GeomTraits::Point_3& { return keys[k][m_indices(v)]; });
    };
    m_method = settings.reconstruction_method;
    if(m_method == Reconstruction_method::automatic)
      m_method = is_triangulated_polygon(m_mesh) ? Reconstruction_method::polygon : Reconstruction_method::refined;
    const bool polygon = m_method == Reconstruction_method::polygon;
    if(polygon) {
      const std::string defect = triangulated_polygon_defect(m_mesh);
      if(!defect.empty())
        throw Invalid_input("not a triangulated polygon: " + defect);
    } else {
      check_triangle_mesh(m_mesh);
    }
    for(std::size_t k = 0; k < K; ++k) check_pose(m_mesh, key(k), m_gt, key_name(k, K));
    progress.report(0.02);
    m_vertices.assign(vertices(m_mesh).begin(), vertices(m_mesh).end());
    m_faces.assign(faces(m_mesh).begin(), faces(m_mesh).end());

    // The tree of a polygon is its whole dual; elsewhere the minimum spanning forest for the change of dihedral
    // angles from key to key.
    const std::vector<double> weights = dihedral_change_weights(m_mesh, m_indices, K, key, m_gt);
    auto weight = [&](edge_descriptor e) { return weights[m_indices(e)]; };
    const Components components = connected_components(m_mesh, m_indices);
    m_forest = spanning_dual_forest(m_mesh, m_indices, components, polygon, weight, settings.root_face);
    progress.report(0.05);

    std::vector<face_descriptor> roots;
    for(const auto& tree : m_forest.trees) roots.push_back(tree.root);
    auto component_of = [&](face_descriptor f) { return std::size_t(components.of_face[m_indices(f)]); };
    std::vector<std::vector<Vector3> > positions(K);
    for(std::size_t k = 0; k < K; ++k) {
      try {
        m_keys.emplace_back(m_mesh, key(k), roots, component_of, m_gt);
      } catch(const Invalid_input& e) {
        if(K == 2) throw;
        throw Invalid_input(key_name(k, K) + ": " + e.what());
      }
      for(vertex_descriptor v : m_vertices) positions[k].push_back(to_eigen(get(key(k), v), m_gt));
    }
    m_placement = World_placement(timeline, m_keys, components.of_vertex);
    m_walk = pack_tree_walk(m_mesh, m_indices, m_forest.trees);
    m_path = make_shape_path(m_mesh, m_indices, m_keys, m_walk, m_faces, positions, components, timeline);
    progress.report(Reconstruction_input::share_before);
    Reconstructions<SolverTraits>::emplace(m_reconstruction, m_method,
                             {m_walk, m_placement, m_path, positions, settings.candidate_budget,
                              settings.refinement_iterations, settings.refinement_tolerance, settings.bending_weight,
                              runs_in_parallel<ConcurrencyTag>() ? settings.number_of_threads : 1, progress});
    progress.report(1);
  }

  // The frame at time t, in world coordinates.
  template <class OutputPointMap>
  void pose_at(double t, OutputPointMap output) const
  {
    m_placement.put_in_world(t, canonical_positions(t), m_vertices, output, m_gt);
  }

  template <class Query>
  auto ask_reconstruction(Query query) const { return std::visit(query, *m_reconstruction); }

  const TriangleMesh& mesh() const { return m_mesh; }
  const Mesh_indices<TriangleMesh>& indices() const { return m_indices; }
  Reconstruction_method method() const { return m_method; }
  const std::deque<Shape_space_point<TriangleMesh, GeomTraits> >& keys() const { return m_keys; }
  const Spanning_forest<TriangleMesh>& forest() const { return m_forest; }
  const Tree_walk& walk() const { return m_walk; }
  const Shape_path& path() const { return m_path; }

private:
  // Positions of every vertex in the canonical frame of its component, in a buffer of the calling thread
  // that is reused from frame to frame (no page faults on large meshes).
  const std::vector<Vector3>& canonical_positions(double t) const
  {
    if(!std::isfinite(t))
      throw Invalid_input("the time of a frame must be a finite number");
    thread_local std::vector<Vector3> p;
    thread_local Path_point x;
    m_path.evaluate(t, x);
    p.resize(m_vertices.size());
    std::visit([&](const auto& r) { r.positions(m_walk, m_placement, x, p); }, *m_reconstruction);
    return p;
  }

  const TriangleMesh& m_mesh;
  Mesh_indices<TriangleMesh> m_indices;
  GeomTraits m_gt;
  Reconstruction_method m_method = Reconstruction_method::polygon;
  std::deque<Shape_space_point<TriangleMesh, GeomTraits> > m_keys;  // of the keys (a deque: built in place)
  std::vector<vertex_descriptor> m_vertices;
  std::vector<face_descriptor> m_faces;  // by face index
  Spanning_forest<TriangleMesh> m_forest;
  Tree_walk m_walk;
  Shape_path m_path;
  World_placement m_placement;
  std::optional<typename Reconstructions<SolverTraits>::Variant> m_reconstruction;  // not movable: built in place
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_MORPH_PIPELINE_H
