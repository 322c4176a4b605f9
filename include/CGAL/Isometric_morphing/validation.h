// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_VALIDATION_H
#define CGAL_ISOMETRIC_MORPHING_VALIDATION_H

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

namespace internal {

// Returns why `mesh` is not a triangulated 3D polygon, or an empty string when it is one.
// The checks are combinatorial; see is_triangulated_polygon().
template <class TriangleMesh>
std::string triangulated_polygon_defect(const TriangleMesh& mesh)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;

  const std::size_t n = vertices(mesh).size(), number_of_edges = edges(mesh).size(),
                    number_of_faces = faces(mesh).size();
  std::ostringstream why;
  if(number_of_faces == 0)
    return "the mesh has no faces";
  if(!CGAL::is_triangle_mesh(mesh))
    return "not every face is a triangle";

  const Mesh_indices<TriangleMesh> indices(mesh);
  auto component_map = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  const std::size_t components = CGAL::Polygon_mesh_processing::connected_components(
    mesh, component_map, CGAL::parameters::face_index_map(indices.face_index_map()));
  if(components != 1) {
    why << "the mesh has " << components << " connected components, a triangulated polygon has one";
    return why.str();
  }

  std::size_t border_halfedges = 0;
  halfedge_descriptor first_border = Graph_traits::null_halfedge();
  for(halfedge_descriptor h : halfedges(mesh))
    if(CGAL::is_border(h, mesh)) {
      ++border_halfedges;
      first_border = h;
    }
  if(border_halfedges == 0)
    return "the mesh is closed, a triangulated polygon has one boundary cycle";

  std::size_t cycle_length = 0;
  for(halfedge_descriptor h : CGAL::halfedges_around_face(first_border, mesh)) {
    (void)h;
    ++cycle_length;
  }
  if(cycle_length != border_halfedges) {
    why << "the mesh has more than one boundary cycle (one of " << cycle_length << " of its "
        << border_halfedges << " boundary edges)";
    return why.str();
  }
  std::vector<bool> on_boundary(n, false);
  for(halfedge_descriptor h : CGAL::halfedges_around_face(first_border, mesh))
    on_boundary[indices(target(h, mesh))] = true;
  for(vertex_descriptor v : vertices(mesh))
    if(!on_boundary[indices(v)]) {
      why << "vertex " << indices(v) << " is an interior vertex (not on the boundary)";
      return why.str();
    }
  if(border_halfedges != n) {
    why << "the boundary cycle has " << border_halfedges << " edges for " << n
        << " vertices: it passes a vertex more than once";
    return why.str();
  }
  if(number_of_edges != 2 * n - 3 || number_of_faces != n - 2) {
    why << "a triangulated polygon with " << n << " vertices has " << 2 * n - 3 << " edges and " << n - 2
        << " faces, this mesh has " << number_of_edges << " edges and " << number_of_faces << " faces";
    return why.str();
  }
  // One component and interior edges = faces - 1: the dual graph is a tree.
  const std::size_t interior_edges = number_of_edges - border_halfedges;
  if(interior_edges != number_of_faces - 1) {
    why << "the dual graph is not a tree: " << interior_edges << " interior edges for " << number_of_faces
        << " faces";
    return why.str();
  }
  return std::string();
}

} // namespace internal

/*!
\ingroup PkgIsometricMorphingRef

returns whether `mesh` is combinatorially a triangulated 3D polygon: a triangle mesh with one connected
component and a single boundary cycle through all its \f$ n \f$ vertices (no interior vertex), with
\f$ 2n-3 \f$ edges and \f$ n-2 \f$ faces, whose dual graph is a tree (interior edges = faces - 1).
\tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
*/
template <class TriangleMesh>
bool is_triangulated_polygon(const TriangleMesh& mesh)
{
  return internal::triangulated_polygon_defect(mesh).empty();
}

/*!
\ingroup PkgIsometricMorphingRef

checks that `mesh` is a mesh the general methods can morph: it has faces, every face is a triangle, and every
vertex belongs to a face (a vertex on no face has no place in the shape space, so it is refused rather than
silently carried along).
\throws Invalid_input saying what is wrong and where
*/
template <class TriangleMesh>
void check_triangle_mesh(const TriangleMesh& mesh)
{
  if(faces(mesh).empty())
    throw Invalid_input("the mesh has no faces");
  if(!CGAL::is_triangle_mesh(mesh))
    throw Invalid_input("not every face is a triangle (triangulate the mesh first)");
  const internal::Mesh_indices<TriangleMesh> indices(mesh);
  for(auto v : vertices(mesh))
    if(halfedge(v, mesh) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
      std::ostringstream why;
      why << "vertex " << indices(v) << " belongs to no face";
      throw Invalid_input(why.str());
    }
}

/*!
\ingroup PkgIsometricMorphingRef

checks that the pose given by `vpm` can be morphed: every coordinate is finite and no face is degenerate,
decided exactly with `CGAL::collinear` of `CGAL::Exact_predicates_inexact_constructions_kernel` on the
coordinates converted to `double`. `pose_name` ("source", "target") appears in the message.
\throws Invalid_input naming the first bad vertex or face
*/
template <class TriangleMesh, class VertexPointMap, class GeomTraits>
void check_pose(const TriangleMesh& mesh, VertexPointMap vpm, const GeomTraits& gt, const std::string& pose_name)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Exact_predicates;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const internal::Mesh_indices<TriangleMesh> indices(mesh);
  auto position = [&](vertex_descriptor v) {
    const internal::Vector3 p = internal::to_vector3(get(vpm, v), gt);
    return Exact_predicates::Point_3(p.x(), p.y(), p.z());
  };
  for(vertex_descriptor v : vertices(mesh)) {
    const internal::Vector3 p = internal::to_vector3(get(vpm, v), gt);
    if(!p.allFinite()) {
      std::ostringstream why;
      why << "vertex " << indices(v) << " of the " << pose_name << " has a coordinate that is not finite";
      throw Invalid_input(why.str());
    }
  }
  for(face_descriptor f : faces(mesh)) {
    const auto h = halfedge(f, mesh);
    if(CGAL::collinear(position(source(h, mesh)), position(target(h, mesh)),
                       position(target(next(h, mesh), mesh))))
      throw Invalid_input(indices.describe(f) + " is degenerate in the " + pose_name +
                          " (its corners are collinear)");
  }
}

/*!
\ingroup PkgIsometricMorphingRef

checks that `mesh` with the poses `source` and `target` is a pair of triangulated 3D polygons that the
exact method of Theorem 1 can morph: `is_triangulated_polygon(mesh)` and `check_pose()` for both poses.
\throws Invalid_input saying precisely what is wrong
*/
template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class GeomTraits>
void check_triangulated_polygon(const TriangleMesh& mesh, SourcePointMap source, TargetPointMap target,
                                const GeomTraits& gt)
{
  const std::string defect = internal::triangulated_polygon_defect(mesh);
  if(!defect.empty())
    throw Invalid_input("not a triangulated polygon: " + defect);
  check_pose(mesh, source, gt, "source");
  check_pose(mesh, target, gt, "target");
}

/*!
\ingroup PkgIsometricMorphingRef

checks that `source` and `target` have the same connectivity: the same number of vertices and of faces, and
face by face in iteration order the same vertex indices (vertices numbered in iteration order) in the same
cyclic order, as for two files that list the same faces.
\throws Invalid_input naming the first face where they differ
*/
template <class TriangleMesh>
void check_same_connectivity(const TriangleMesh& source, const TriangleMesh& target)
{
  const internal::Mesh_indices<TriangleMesh> source_indices(source), target_indices(target);
  std::ostringstream why;
  if(source_indices.number_of_vertices() != target_indices.number_of_vertices()) {
    why << "the source has " << source_indices.number_of_vertices() << " vertices and the target "
        << target_indices.number_of_vertices();
    throw Invalid_input(why.str());
  }
  if(source_indices.number_of_faces() != target_indices.number_of_faces()) {
    why << "the source has " << source_indices.number_of_faces() << " faces and the target "
        << target_indices.number_of_faces();
    throw Invalid_input(why.str());
  }
  auto corners = [](const TriangleMesh& mesh, const internal::Mesh_indices<TriangleMesh>& indices,
                    typename boost::graph_traits<TriangleMesh>::face_descriptor f) {
    std::vector<std::size_t> result;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) result.push_back(indices(v));
    std::rotate(result.begin(), std::min_element(result.begin(), result.end()), result.end());
    return result;
  };
  auto target_face = faces(target).begin();
  for(auto f : faces(source)) {
    if(corners(source, source_indices, f) != corners(target, target_indices, *target_face)) {
      why << "the source and the target differ at " << source_indices.describe(f) << ", which is "
          << target_indices.describe(*target_face) << " in the target";
      throw Invalid_input(why.str());
    }
    ++target_face;
  }
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_VALIDATION_H
