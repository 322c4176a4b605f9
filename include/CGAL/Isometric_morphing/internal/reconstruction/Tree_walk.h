// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_TREE_WALK_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_TREE_WALK_H

#include <CGAL/Isometric_morphing/Dual_tree.h>
#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/internal/Shape_path.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The root face (a, b, c) of a component, placed in its canonical frame.
struct Root_placement
{
  std::uint32_t a, b, c;
  std::uint32_t ab, ac, bc;  // the edges' indices (Path_point::lengths)
};

// Where the walk puts the third vertex c of a face entered across the hinge (u, v) from its parent
// (v, u, o), in traversal order. 32-bit indices: the walk streams through memory once per frame, and its
// size sets the speed. The normal of the face it enters is Path_point::normals[step].
struct Walk_step
{
  std::uint32_t u, v, c, o;
  std::uint32_t uv, uc, vc;  // the edges' indices (Path_point::lengths)
};

// The dual forest packed for the walk, by dense indices. Faces have a walk index: the roots first (one per
// component), then the face reached by step i at `roots.size() + i`.
struct Tree_walk
{
  static constexpr std::uint32_t no_step = std::numeric_limits<std::uint32_t>::max();

  std::vector<Root_placement> roots;         // one per component
  std::vector<Walk_step> steps;              // every tree arc, in traversal order
  std::vector<std::uint32_t> parent_of_step; // the walk index of the face the step leaves
  std::vector<std::uint32_t> face_of_walk;   // the face index of every walk index
  std::vector<std::uint32_t> step_of_face;   // by face index; no_step for the roots
  std::vector<std::uint32_t> face_vertices;  // three vertex indices per face, in the order of faces(mesh)
  std::size_t number_of_vertices = 0;
};

// Packs the walk: each component's root, then for every arc the vertices and edges it joins.
template <class TriangleMesh>
Tree_walk pack_tree_walk(const TriangleMesh& mesh, const Mesh_indices<TriangleMesh>& indices,
                         const std::vector<Dual_tree<TriangleMesh> >& trees)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  auto index = [&](auto v) { return std::uint32_t(indices(v)); };
  auto edge_index = [&](halfedge_descriptor h) { return std::uint32_t(indices(edge(h, mesh))); };

  Tree_walk walk;
  walk.number_of_vertices = indices.number_of_vertices();
  walk.step_of_face.assign(indices.number_of_faces(), Tree_walk::no_step);
  for(const Dual_tree<TriangleMesh>& tree : trees) {
    const halfedge_descriptor h = halfedge(tree.root, mesh);
    walk.roots.push_back({index(source(h, mesh)), index(target(h, mesh)), index(target(next(h, mesh), mesh)),
                          edge_index(h), edge_index(prev(h, mesh)), edge_index(next(h, mesh))});
    walk.face_of_walk.push_back(index(tree.root));
  }
  std::vector<std::uint32_t> walk_of_face(indices.number_of_faces(), 0);
  for(std::size_t i = 0; i < trees.size(); ++i) walk_of_face[indices(trees[i].root)] = std::uint32_t(i);
  for(const Dual_tree<TriangleMesh>& tree : trees)
    for(const auto& arc : tree.arcs) {
      const halfedge_descriptor hinge = arc.hinge;
      walk.steps.push_back({index(source(hinge, mesh)), index(target(hinge, mesh)),
                            index(target(next(hinge, mesh), mesh)),
                            index(target(next(opposite(hinge, mesh), mesh), mesh)), edge_index(hinge),
                            edge_index(prev(hinge, mesh)), edge_index(next(hinge, mesh))});
      // Breadth first: the parent was reached before, its walk index is known.
      walk.parent_of_step.push_back(walk_of_face[indices(face(opposite(hinge, mesh), mesh))]);
      walk_of_face[indices(arc.child)] = std::uint32_t(walk.face_of_walk.size());
      walk.step_of_face[indices(arc.child)] = std::uint32_t(walk.steps.size() - 1);
      walk.face_of_walk.push_back(index(arc.child));
    }
  walk.face_vertices.reserve(3 * indices.number_of_faces());
  for(auto f : faces(mesh))
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) walk.face_vertices.push_back(index(v));
  return walk;
}

// The paper's placement step and its pieces, shared by every walk.
struct Hinge_step
{
  typedef Eigen::Vector3d Vector3;

  // Kahan's stable form of Heron's formula: accurate to a few ulps even for needle-shaped triangles, where
  // sqrt(uc^2 - along^2) would lose most digits of the height.
  static double triangle_area(double a, double b, double c)
  {
    if(a < b) std::swap(a, b);
    if(b < c) std::swap(b, c);
    if(a < b) std::swap(a, b);
    const double product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    return 0.25 * std::sqrt(std::max(0.0, product));
  }

  // Inside [0, 1] the interpolated lengths of a face always form a triangle (the triangle inequality is linear in
  // the lengths); extrapolated, they may not, and the face cannot be placed: refused rather than flattened.
  // The tolerance, the rounding of (1-t) l0 + t l1, keeps faces that are flat in both poses.
  static void check_extrapolated_triangle(double a, double b, double c, double t)
  {
    const double longest = std::max({a, b, c}), sum = a + b + c;
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * (std::abs(1 - t) + std::abs(t)) * sum;
    if(2 * longest - sum > rounding)
      throw Invalid_input("at t = " + std::to_string(t) +
                          " the extrapolated edge lengths of a face violate the triangle inequality");
  }

  static void place_root(const Root_placement& r, const Path_point& x, Vector3& a, Vector3& b, Vector3& c)
  {
    const double ab = x.lengths[r.ab], ac = x.lengths[r.ac], bc = x.lengths[r.bc];
    if(x.is_extrapolated()) check_extrapolated_triangle(ab, ac, bc, x.t);
    a = Vector3::Zero();
    b = Vector3(ab, 0, 0);
    c = Vector3((ab * ab + ac * ac - bc * bc) / (2 * ab), 2 * triangle_area(ab, ac, bc) / ab, 0);
  }

  // How the walk knows the length of the hinge (u, v) it turns a face about. Where the walk is exact (polygon,
  // and the per-face copies of tree and average) the placed |pv - pu| equals the interpolated length up to
  // rounding, and using the latter keeps a square root and a division off the chain of dependent placements.
  // Where candidates from different paths meet (exponential) the hinge must be measured.
  enum class Hinge { interpolated, measured };

  // The paper's step: the third vertex c of the face entered across the hinge (u, v) at the interpolated
  // distances |uc| and |vc|, the face turned about the hinge so that its normal is the interpolated normal
  // projected onto the plane orthogonal to the hinge. `n` is the interpolated normal, `o` the parent's third
  // vertex, `x` the point of the path.
  template <Hinge hinge>
  static Vector3 place(const Walk_step& s, const Vector3& n, const Vector3& pu, const Vector3& pv, const Vector3& po,
                       const Path_point& x)
  {
    const double uc = x.lengths[s.uc], vc = x.lengths[s.vc];
    if(x.is_extrapolated()) check_extrapolated_triangle(x.lengths[s.uv], uc, vc, x.t);
    double uv = 0;
    if constexpr(hinge == Hinge::interpolated) {
      uv = x.lengths[s.uv];
    } else {
      uv = (pv - pu).norm();
      if(!(uv > 0)) uv = x.lengths[s.uv];  // two candidates at one point (d is fixed below)
    }
    const double inverse_uv = 1.0 / uv;
    const double along = 0.5 * (uv * uv + uc * uc - vc * vc) * inverse_uv;
    const double across = 2 * triangle_area(uv, uc, vc) * inverse_uv;

    Vector3 d = (pv - pu) * inverse_uv;
    if constexpr(hinge == Hinge::measured)
      if(!(d.squaredNorm() > 0.25)) d = Vector3::UnitX();  // two candidates at one point: any direction
    const Vector3 w = n.cross(d);  // = (n projected orthogonally to d) x d, of length |sin(n, d)|
    const double w_norm = w.norm();
    // An interpolated normal along the hinge leaves the turn undefined: continue the parent's plane flat.
    Vector3 w_unit = w_norm > 1e-12 ? Vector3(w / w_norm) : Vector3((pu - pv).cross(po - pv).normalized().cross(d));
    if constexpr(hinge == Hinge::measured)
      if(!w_unit.allFinite()) w_unit = d.unitOrthogonal();  // the parent's candidates may coincide too
    return pu + along * d + across * w_unit;
  }
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_TREE_WALK_H
