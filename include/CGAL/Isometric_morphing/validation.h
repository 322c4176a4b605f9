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
#include <CGAL/Polygon_mesh_processing/manifoldness.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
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

// The default names of check_polygon_soup(): the indices themselves.
struct Soup_indices
{
  std::string vertex(std::size_t i) const { return std::to_string(i); }
  std::string face(std::size_t f) const { return std::to_string(f); }
};

} // namespace internal

/*!
\ingroup PkgIsometricMorphingValidation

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
\ingroup PkgIsometricMorphingValidation

checks that `mesh` is a mesh the general methods can morph: it has faces, every face is a triangle, every
vertex belongs to a face (a vertex on no face has no place in the shape space, so it is refused rather than
silently carried along), and every vertex is manifold (its faces form one fan: two fans that share only a
vertex would have to move as one rigid piece at that vertex, which the shape space does not express).
\throws Invalid_input saying what is wrong and where (the first bad face or vertex)
*/
template <class TriangleMesh>
void check_triangle_mesh(const TriangleMesh& mesh)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  if(faces(mesh).empty())
    throw Invalid_input("the mesh has no faces");
  const internal::Mesh_indices<TriangleMesh> indices(mesh);
  for(auto f : faces(mesh)) {
    const std::size_t corners = CGAL::halfedges_around_face(halfedge(f, mesh), mesh).size();
    if(corners != 3) {
      std::ostringstream why;
      why << indices.describe(f) << " has " << corners << " corners, not 3 (triangulate the mesh first)";
      throw Invalid_input(why.str());
    }
  }
  for(auto v : vertices(mesh))
    if(halfedge(v, mesh) == Graph_traits::null_halfedge()) {
      std::ostringstream why;
      why << "vertex " << indices(v) << " belongs to no face";
      throw Invalid_input(why.str());
    }
  std::vector<typename Graph_traits::halfedge_descriptor> pinched;
  CGAL::Polygon_mesh_processing::non_manifold_vertices(mesh, std::back_inserter(pinched));
  if(!pinched.empty()) {
    std::size_t first = indices(target(pinched.front(), mesh));
    for(auto h : pinched) first = std::min(first, indices(target(h, mesh)));
    std::ostringstream why;
    why << "vertex " << first << " is non-manifold: its faces form separate fans that meet only at this vertex";
    throw Invalid_input(why.str());
  }
}

/*!
\ingroup PkgIsometricMorphingValidation

checks that the polygon soup `points`, `polygons` (each polygon a range of indices into `points`) describes a
polygon mesh that can be built without repair (a repair that duplicates or merges vertices would break the vertex
correspondence between two poses) and whose triangles, or whose triangulation by `triangulate_polygon_faces()`,
`check_triangle_mesh()` accepts: it has faces, every face has at least three corners, all distinct vertices that
exist, every coordinate is finite, every vertex belongs to a face,
every edge belongs to one or two faces, two faces along an edge run through it in opposite directions
(consistent orientation), and every vertex is manifold (its faces form one fan).
`names` gives the messages the numbering of the file the soup comes from: `names.vertex(i)` and `names.face(f)`
return how the file calls vertex `i` and face `f` (e.g. `"4"` for the fifth vertex of an OBJ file, which counts
from 1, or `"3 (line 12)"`); by default the indices themselves.
\tparam PointRange a random access range of points with `x()`, `y()` and `z()` convertible with `CGAL::to_double()`
\tparam PolygonRange a random access range of ranges of `std::size_t`
\tparam SoupNames a class with the member functions `std::string vertex(std::size_t) const` and
`std::string face(std::size_t) const`
\throws Invalid_input naming the first bad face, vertex or edge
*/
template <class PointRange, class PolygonRange, class SoupNames = internal::Soup_indices>
void check_polygon_soup(const PointRange& points, const PolygonRange& polygons, const SoupNames& names = SoupNames())
{
  const std::size_t n = points.size();
  std::ostringstream why;
  if(polygons.empty())
    throw Invalid_input("the mesh has no faces");
  for(std::size_t i = 0; i < n; ++i) {
    const auto& p = points[i];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z()))) {
      why << "vertex " << names.vertex(i) << " has a coordinate that is not finite";
      throw Invalid_input(why.str());
    }
  }
  // Corner k of face f is first_corner[f] + k; every directed edge is (from, to, face).
  struct Directed_edge { std::size_t from, to, face; };
  std::vector<Directed_edge> directed;
  std::vector<std::size_t> first_corner(polygons.size() + 1, 0);
  std::vector<bool> used(n, false);
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& polygon = polygons[f];
    const std::size_t corners = polygon.size();
    if(corners < 3) {
      why << "face " << names.face(f) << " has " << corners << " corners, a face needs at least 3";
      throw Invalid_input(why.str());
    }
    first_corner[f + 1] = first_corner[f] + corners;
    for(std::size_t k = 0; k < corners; ++k) {
      const std::size_t v = polygon[k];
      if(v >= n) {
        why << "face " << names.face(f) << " refers to vertex " << names.vertex(v) << ", but there are only " << n << " vertices";
        throw Invalid_input(why.str());
      }
      used[v] = true;
      directed.push_back({v, std::size_t(polygon[(k + 1) % corners]), f});
    }
    std::vector<std::size_t> sorted(polygon.begin(), polygon.end());
    std::sort(sorted.begin(), sorted.end());
    const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
    if(twice != sorted.end()) {
      why << "face " << names.face(f) << " uses vertex " << names.vertex(*twice) << " twice";
      throw Invalid_input(why.str());
    }
  }
  const auto unused = std::find(used.begin(), used.end(), false);
  if(unused != used.end()) {
    why << "vertex " << names.vertex(std::size_t(unused - used.begin())) << " belongs to no face";
    throw Invalid_input(why.str());
  }

  // Sort the directed edges by their undirected edge: each group is the faces around one edge.
  auto key = [](const Directed_edge& e) { return std::make_pair(std::min(e.from, e.to), std::max(e.from, e.to)); };
  std::sort(directed.begin(), directed.end(), [&](const Directed_edge& a, const Directed_edge& b) {
    return std::make_tuple(key(a), a.face) < std::make_tuple(key(b), b.face);
  });
  // Union-find on corners: the two corners at each end of an interior edge are in one fan.
  std::vector<std::size_t> fan(first_corner.back());
  for(std::size_t c = 0; c < fan.size(); ++c) fan[c] = c;
  auto find = [&](std::size_t c) {
    while(fan[c] != c) c = fan[c] = fan[fan[c]];
    return c;
  };
  auto corner = [&](std::size_t f, std::size_t v) {
    std::size_t k = 0;
    while(std::size_t(polygons[f][k]) != v) ++k;
    return first_corner[f] + k;
  };
  for(std::size_t first = 0, last = 0; first < directed.size(); first = last) {
    while(last < directed.size() && key(directed[last]) == key(directed[first])) ++last;
    const Directed_edge& a = directed[first];
    if(last - first > 2) {
      why << "the edge between vertices " << names.vertex(key(a).first) << " and " << names.vertex(key(a).second) << " belongs to "
          << last - first << " faces (";
      for(std::size_t i = first; i < last; ++i) why << (i > first ? ", " : "") << names.face(directed[i].face);
      why << "): a non-manifold edge";
      throw Invalid_input(why.str());
    }
    if(last - first == 2) {
      const Directed_edge& b = directed[first + 1];
      if(a.from == b.from) {
        why << "faces " << names.face(a.face) << " and " << names.face(b.face) << " both run from vertex "
            << names.vertex(a.from) << " to vertex " << names.vertex(a.to)
            << ": their orientations are inconsistent (orient the faces consistently)";
        throw Invalid_input(why.str());
      }
      for(std::size_t v : {a.from, a.to}) fan[find(corner(a.face, v))] = find(corner(b.face, v));
    }
  }
  std::vector<std::size_t> fan_of_vertex(n, fan.size());
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t k = 0; k < polygons[f].size(); ++k) {
      const std::size_t v = polygons[f][k], root = find(first_corner[f] + k);
      if(fan_of_vertex[v] == fan.size()) {
        fan_of_vertex[v] = root;
      } else if(fan_of_vertex[v] != root) {
        why << "vertex " << names.vertex(v) << " is non-manifold: its faces form separate fans that meet only at this vertex "
            << "(face " << names.face(f) << " is not in the fan of the vertex's first face)";
        throw Invalid_input(why.str());
      }
    }
}

/// \ingroup PkgIsometricMorphingValidation
/// the largest magnitude of a coordinate that `check_pose_range()` accepts.
constexpr double max_pose_coordinate = 1e60;
/// \ingroup PkgIsometricMorphingValidation
/// the shortest edge length that `check_pose_range()` accepts.
constexpr double min_pose_edge_length = 1e-60;
/// \ingroup PkgIsometricMorphingValidation
/// the shortest edge that `check_pose()` accepts, as a fraction of the diagonal of the pose's bounding box.
// Why the diagonal and 1e-12: every method computes positions (a walk from a root face, a linear solve, the
// placement) whose rounding errors are a few units in the last place of the pose's extent, about 1e-16 times
// the diagonal, times the length of the walk; an edge below 1e-12 of the diagonal then has a length and a
// direction that are rounding noise (an edge of 1e-50 beside unit edges had a relative error of 1 at t = 0).
// The median edge would move with the tessellation, the diagonal is what the rounding follows. Real meshes are
// far from the bound (the shortest edge of the shared test meshes is 2.5e-4 of their diagonal).
constexpr double min_relative_edge_length = 1e-12;

/*!
\ingroup PkgIsometricMorphingValidation

checks that the pose given by `vpm` lies in the range where the lengths and areas of its faces, their squares
and products, are numbers of `double`: every coordinate is finite and at most `max_pose_coordinate` in
magnitude, and every edge of a face is at least `min_pose_edge_length` long or has length zero (two corners at
one point make a degenerate face, which `check_pose()` refuses). Every method checks this, the
baselines of `baselines.h` included; scale the input if it lies outside. `pose_name` ("source", "target")
appears in the message.
\tparam PolygonMesh a model of `FaceListGraph`
\throws Invalid_input naming the first bad vertex or edge
*/
template <class PolygonMesh, class VertexPointMap, class GeomTraits>
void check_pose_range(const PolygonMesh& mesh, VertexPointMap vpm, const GeomTraits& gt, const std::string& pose_name)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  const internal::Mesh_indices<PolygonMesh> indices(mesh);
  for(vertex_descriptor v : vertices(mesh)) {
    const internal::Vector3 p = internal::to_eigen(get(vpm, v), gt);
    if(!p.allFinite()) {
      std::ostringstream why;
      why << "vertex " << indices(v) << " of the " << pose_name << " has a coordinate that is not finite";
      throw Invalid_input(why.str());
    }
    if(p.cwiseAbs().maxCoeff() > max_pose_coordinate) {
      std::ostringstream why;
      why << "vertex " << indices(v) << " of the " << pose_name << " has a coordinate larger than "
          << max_pose_coordinate << " in magnitude: lengths and areas would overflow (scale the input)";
      throw Invalid_input(why.str());
    }
  }
  for(const auto f : faces(mesh))
    for(const auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) {
      const internal::Vector3 edge =
        internal::to_eigen(get(vpm, target(h, mesh)), gt) - internal::to_eigen(get(vpm, source(h, mesh)), gt);
      // the squares in norm() underflow below 1e-154, so stableNorm() tells a tiny edge from a point
      if(edge.norm() >= min_pose_edge_length || edge.stableNorm() == 0) continue;
      std::ostringstream why;
      why << "the edge between vertices " << indices(source(h, mesh)) << " and " << indices(target(h, mesh))
          << " is " << edge.stableNorm() << " long in the " << pose_name << ", shorter than " << min_pose_edge_length
          << ": lengths and areas would underflow (scale the input)";
      throw Invalid_input(why.str());
    }
}

/*!
\ingroup PkgIsometricMorphingValidation

checks that the pose given by `vpm` can be morphed: `check_pose_range()`, no face is degenerate, decided exactly
with `CGAL::collinear` of `CGAL::Exact_predicates_inexact_constructions_kernel` on the coordinates converted to
`double`, and every edge is at least `min_relative_edge_length` times the diagonal of the pose's bounding box: a
shorter edge is degenerate at the mesh's own scale, below what double precision can reconstruct. `pose_name`
("source", "target") appears in the message.
\throws Invalid_input naming the first bad vertex or face
*/
template <class TriangleMesh, class VertexPointMap, class GeomTraits>
void check_pose(const TriangleMesh& mesh, VertexPointMap vpm, const GeomTraits& gt, const std::string& pose_name)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Exact_predicates;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  check_pose_range(mesh, vpm, gt, pose_name);
  const internal::Mesh_indices<TriangleMesh> indices(mesh);
  auto position = [&](vertex_descriptor v) {
    const internal::Vector3 p = internal::to_eigen(get(vpm, v), gt);
    return Exact_predicates::Point_3(p.x(), p.y(), p.z());
  };
  internal::Vector3 lowest = internal::Vector3::Constant(max_pose_coordinate), highest = -lowest;
  for(vertex_descriptor v : vertices(mesh)) {
    const internal::Vector3 p = internal::to_eigen(get(vpm, v), gt);
    lowest = lowest.cwiseMin(p);
    highest = highest.cwiseMax(p);
  }
  const double diagonal = (highest - lowest).norm();
  for(face_descriptor f : faces(mesh)) {
    const auto h = halfedge(f, mesh);
    if(CGAL::collinear(position(source(h, mesh)), position(target(h, mesh)),
                       position(target(next(h, mesh), mesh))))
      throw Invalid_input(indices.describe(f) + " is degenerate in the " + pose_name +
                          " (its corners are collinear)");
    for(const auto e : CGAL::halfedges_around_face(h, mesh)) {
      const double length =
        (internal::to_eigen(get(vpm, target(e, mesh)), gt) - internal::to_eigen(get(vpm, source(e, mesh)), gt))
          .norm();
      if(length >= min_relative_edge_length * diagonal) continue;
      // the message is made only here: building it for every edge cost more than all the checks
      std::ostringstream why;
      why << "the edge between vertices " << indices(source(e, mesh)) << " and " << indices(target(e, mesh))
          << " is " << length << " long in the " << pose_name << ", shorter than " << min_relative_edge_length
          << " of the pose's bounding-box diagonal (" << diagonal
          << "): degenerate at the mesh's scale, below what double precision can reconstruct";
      throw Invalid_input(why.str());
    }
  }
}

/*!
\ingroup PkgIsometricMorphingValidation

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
\ingroup PkgIsometricMorphingValidation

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
