// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_POLYGON_FACES_H
#define CGAL_ISOMETRIC_MORPHING_POLYGON_FACES_H

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>
#include <CGAL/Isometric_morphing/validation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

namespace internal {

// Whether the fan from corner `c` of the face with the corners `p` (in order) is a triangulation of the face in
// this pose: projected along the face's Newell normal (its vector area, defined for non-planar faces too), every
// fan triangle turns counterclockwise and is not degenerate (decided exactly), and the triangles' angles at `c`
// sum to less than a full turn. Then the fan's triangles lie side by side around `c` and cover the projected
// face exactly (the face is star-shaped from `c`), so every diagonal from `c` stays inside the face.
inline bool fan_stays_inside(const std::vector<Vector3>& p, std::size_t c)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Exact_point;
  const std::size_t n = p.size();
  Vector3 normal = Vector3::Zero();
  for(std::size_t i = 0; i < n; ++i) normal += p[i].cross(p[(i + 1) % n]);
  if(!(normal.norm() > 0)) return false;
  normal.normalize();
  auto projected = [&](const Vector3& v) { return Vector3(v - v.dot(normal) * normal); };
  auto point = [&](std::size_t i) { return Exact_point(p[i].x(), p[i].y(), p[i].z()); };
  double angle = 0;
  for(std::size_t i = 1; i + 1 < n; ++i) {
    const std::size_t a = (c + i) % n, b = (c + i + 1) % n;
    if(CGAL::collinear(point(c), point(a), point(b))) return false;
    const Vector3 u = projected(p[a] - p[c]), w = projected(p[b] - p[c]);
    const double turn = u.cross(w).dot(normal);
    if(!(turn > 0)) return false;
    angle += std::atan2(turn, u.dot(w));
  }
  return angle < 2 * CGAL_PI;
}

// Whether all corners `p` lie on one line (or at one point), decided exactly.
inline bool corners_collinear(const std::vector<Vector3>& p)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Exact_point;
  auto point = [&](std::size_t i) { return Exact_point(p[i].x(), p[i].y(), p[i].z()); };
  std::size_t other = 1;
  while(other < p.size() && point(other) == point(0)) ++other;
  for(std::size_t i = other + 1; i < p.size(); ++i)
    if(!CGAL::collinear(point(0), point(other), point(i))) return false;
  return true;
}

} // namespace internal

/*!
\ingroup PkgIsometricMorphingPolygonFaces

The triangle mesh that `triangulate_polygon_faces()` makes of a polygon mesh, for the morph.
*/
template <class Point>
struct Polygon_triangulation
{
  /// the polygon mesh with every face of more than three corners cut into triangles: the same vertices with the
  /// same descriptors and the source pose, then the faces in the polygon mesh's order (a triangle stays as it
  /// is; a polygon becomes the first triangle of its fan, at the polygon's index), then the other triangles of
  /// every fan, face after face.
  CGAL::Surface_mesh<Point> triangles;
  /// how many faces of the polygon mesh had more than three corners.
  std::size_t triangulated_faces = 0;
};

namespace internal {

// The fan search of triangulate_polygon_faces() over any number of poses: `poses[p][i]` is vertex i in pose p,
// `pose_names[p]` names pose p in messages ("the source", "key 2"), `all_poses` the poses together ("both
// poses", "all 3 keys") and `at_once` how to say "in every pose at once".
template <class Point, class SoupNames>
Polygon_triangulation<Point> triangulate_polygon_faces_in_poses(const CGAL::Surface_mesh<Point>& mesh,
                                                                const std::vector<std::vector<Vector3> >& poses,
                                                                const std::vector<std::string>& pose_names,
                                                                const std::string& all_poses,
                                                                const std::string& at_once, const SoupNames& names)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  Polygon_triangulation<Point> result;
  std::vector<Point> points;
  for(Vertex v : vertices(mesh)) points.push_back(mesh.point(v));
  std::vector<std::array<std::size_t, 3> > first_triangles, other_triangles;
  std::set<std::pair<std::size_t, std::size_t> > diagonals;  // added so far, (smaller, larger)
  std::vector<std::size_t> corners;
  std::vector<std::vector<Vector3> > pose_corners(poses.size());
  for(auto f : faces(mesh)) {
    corners.clear();
    for(auto& c : pose_corners) c.clear();
    for(Vertex v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) {
      corners.push_back(v.idx());
      for(std::size_t p = 0; p < poses.size(); ++p) pose_corners[p].push_back(poses[p][v.idx()]);
    }
    const std::size_t k = corners.size();
    if(k == 3) {
      first_triangles.push_back({corners[0], corners[1], corners[2]});
      continue;
    }
    ++result.triangulated_faces;
    auto new_diagonal = [&](std::size_t a, std::size_t b) {
      return !CGAL::halfedge(Vertex(typename Mesh::size_type(a)), Vertex(typename Mesh::size_type(b)), mesh).second &&
             !diagonals.count(std::minmax(a, b));
    };
    std::size_t chosen = k;
    std::vector<bool> fits(poses.size(), false);  // some fan stays inside the face in pose p
    bool fits_all = false;
    for(std::size_t c = 0; c < k && chosen == k; ++c) {
      bool in_all = true;
      for(std::size_t p = 0; p < poses.size(); ++p) {
        const bool inside = fan_stays_inside(pose_corners[p], c);
        fits[p] = fits[p] || inside;
        in_all = in_all && inside;
      }
      if(!in_all) continue;
      fits_all = true;
      bool new_edges = true;
      for(std::size_t i = 2; i + 1 < k; ++i) new_edges = new_edges && new_diagonal(corners[c], corners[(c + i) % k]);
      if(new_edges) chosen = c;
    }
    if(chosen == k) {
      std::string face = "face " + names.face(f.idx()) + " (vertices";
      for(std::size_t i = 0; i < k; ++i) face += (i ? ", " : " ") + names.vertex(corners[i]);
      face += ")";
      for(std::size_t p = 0; p < poses.size(); ++p)
        if(corners_collinear(pose_corners[p]))
          throw Invalid_input(face + " is degenerate in " + pose_names[p] + " (its corners are collinear)");
      for(std::size_t p = 0; p < poses.size(); ++p)
        if(!fits[p])
          throw Invalid_input(face + " cannot be triangulated inside itself in " + pose_names[p] +
                              ": from no corner do the diagonals stay inside the face, seen along its normal (it is "
                              "too non-convex or too non-planar: split it)");
      if(!fits_all)
        throw Invalid_input(face + " cannot be triangulated with the same diagonals in " + all_poses + ": no "
                            "corner's diagonals stay inside the face, seen along its normal, in " + at_once +
                            " (it is too non-convex or too non-planar: split it)");
      throw Invalid_input(face + " cannot be triangulated: every fan that stays inside the face adds a diagonal "
                          "that is already an edge of the mesh (split the face)");
    }
    for(std::size_t i = 2; i + 1 < k; ++i) diagonals.insert(std::minmax(corners[chosen], corners[(chosen + i) % k]));
    for(std::size_t i = 1; i + 1 < k; ++i) {
      const std::array<std::size_t, 3> triangle{corners[chosen], corners[(chosen + i) % k], corners[(chosen + i + 1) % k]};
      (i == 1 ? first_triangles : other_triangles).push_back(triangle);
    }
  }
  first_triangles.insert(first_triangles.end(), other_triangles.begin(), other_triangles.end());
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, first_triangles, result.triangles);
  return result;
}

// The points of `mesh` in the pose `pose`, by vertex index.
template <class Point, class PointMap>
std::vector<Vector3> pose_vectors(const CGAL::Surface_mesh<Point>& mesh, PointMap pose)
{
  if(mesh.has_garbage())
    throw Invalid_input("the mesh has removed elements (call collect_garbage() first)");
  const typename CGAL::Kernel_traits<Point>::Kernel gt;
  std::vector<Vector3> result;
  for(auto v : vertices(mesh)) result.push_back(to_eigen(get(pose, v), gt));
  return result;
}

} // namespace internal

/*!
\ingroup PkgIsometricMorphingPolygonFaces

triangulates the polygon mesh `mesh` (its points the source pose, `target` the target pose) for the morph, with
the same diagonals in both poses, so that a morph of the result is a morph of `mesh`.

Every face of \f$ k > 3 \f$ corners \f$ v_0, \dots, v_{k-1} \f$ (in the mesh's order, which is the file's for a
mesh read from a file) becomes the fan of triangles \f$ (v_c, v_{c+i}, v_{c+i+1}) \f$, \f$ i = 1, \dots, k-2 \f$
(indices modulo \f$ k \f$), from the first corner \f$ c \f$ whose fan stays inside the face in both poses and
adds no edge that the mesh already has (a diagonal that is an edge elsewhere, or of two faces, would make a
non-manifold edge). A fan stays inside the face in a pose when, projected along the face's Newell normal (its
vector area, defined for non-planar faces too), each of its triangles turns counterclockwise and is not
degenerate (decided exactly) and their angles at \f$ v_c \f$ sum to less than a full turn: the face is then
star-shaped from \f$ v_c \f$ and every diagonal from \f$ v_c \f$ lies inside it. For a convex planar face this is
the fan from the first corner, chosen from the connectivity alone; a non-convex or non-planar face takes the
first corner that suits both poses, one choice for both. The first corner rather than a best one: the same file
gives the same triangulation whatever the poses, wherever the poses allow it.

The vertices of the result are those of `mesh`, with the same descriptors (`Vertex_index`): a pose of the
triangulation is a pose of `mesh`. `Isometric_morph::pose_at(t, mesh.points())` on the triangulation writes the
frame straight into `mesh`, which keeps its own faces (write `mesh` to get the frame with the polygon faces).

\tparam Point a point type of a CGAL kernel
\tparam TargetPointMap a readable property map from `Surface_mesh<Point>::Vertex_index` to `Point`
\tparam SoupNames as for `check_polygon_soup()`: how messages name face `f` and vertex `i` (by default the indices
themselves; for a mesh read from a file, its own numbering)
\pre `mesh` passes `check_polygon_soup()` as a soup, and has no removed element (`mesh.has_garbage()` is false)
\throws Invalid_input for a face that is degenerate in either pose (all its corners on one line), and for a face
for which no fan stays inside it in both poses (too non-convex or too non-planar: split it), naming the face and
the pose
*/
template <class Point, class TargetPointMap, class SoupNames = internal::Soup_indices>
Polygon_triangulation<Point> triangulate_polygon_faces(const CGAL::Surface_mesh<Point>& mesh, TargetPointMap target,
                                                       const SoupNames& names = SoupNames())
{
  return internal::triangulate_polygon_faces_in_poses(
    mesh, {internal::pose_vectors(mesh, mesh.points()), internal::pose_vectors(mesh, target)},
    {"the source", "the target"}, "both poses", "the source and the target at once", names);
}

/*!
\ingroup PkgIsometricMorphingPolygonFaces

triangulates the polygon mesh `mesh` for a morph through the poses `keys` (for example the keys of a keyframe
morph, the first usually `mesh.points()`), with the same diagonals in every key: as the function above, each
face of more than three corners becomes the fan from the first corner whose fan stays inside the face in every
key and adds no edge that the mesh already has. With two keys it is the function above with `keys[0]` as the
source and `keys[1]` as the target. The vertices and points of the result are those of `mesh`.

\tparam KeyPointMap a readable property map from `Surface_mesh<Point>::Vertex_index` to `Point`
\pre `keys.size() >= 2`
\throws Invalid_input as the function above, naming the key ("key 2", keys numbered from 0) where a face is
degenerate or has no fan inside it
*/
template <class Point, class KeyPointMap, class SoupNames = internal::Soup_indices>
Polygon_triangulation<Point> triangulate_polygon_faces(const CGAL::Surface_mesh<Point>& mesh,
                                                       const std::vector<KeyPointMap>& keys,
                                                       const SoupNames& names = SoupNames())
{
  if(keys.size() < 2)
    throw Invalid_input("a triangulation for a morph needs at least two keys, got " + std::to_string(keys.size()));
  std::vector<std::vector<internal::Vector3> > poses;
  std::vector<std::string> pose_names;
  for(std::size_t k = 0; k < keys.size(); ++k) {
    poses.push_back(internal::pose_vectors(mesh, keys[k]));
    pose_names.push_back(keys.size() == 2 ? (k == 0 ? "the source" : "the target") : "key " + std::to_string(k));
  }
  if(keys.size() == 2)
    return internal::triangulate_polygon_faces_in_poses(mesh, poses, pose_names, "both poses",
                                                        "the source and the target at once", names);
  return internal::triangulate_polygon_faces_in_poses(mesh, poses, pose_names,
                                                      "all " + std::to_string(keys.size()) + " keys",
                                                      "every key at once", names);
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_POLYGON_FACES_H
