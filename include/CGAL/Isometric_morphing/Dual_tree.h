// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_DUAL_TREE_H
#define CGAL_ISOMETRIC_MORPHING_DUAL_TREE_H

#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <CGAL/boost/graph/Dual.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_type_config.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <cmath>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingDualTree

A spanning tree of the dual graph of a mesh component, rooted at a face, as the order in which a
traversal reaches the faces: every arc comes after the arc that reached its parent face, so walking the
arcs in order places each face after its parent.

\tparam TriangleMesh a model of `FaceGraph`
*/
template <class TriangleMesh>
struct Dual_tree
{
  /// face descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// halfedge descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  /// one arc of the tree: the face it reaches and the hinge it crosses.
  struct Arc
  {
    /// the face reached by the arc.
    face_descriptor child;
    /// the halfedge of `child` on the edge shared with its parent face `face(opposite(hinge))`.
    halfedge_descriptor hinge;
  };

  /// the root face.
  face_descriptor root;
  /// the arcs in traversal order (breadth first).
  std::vector<Arc> arcs;
};

namespace internal {

// Edge predicate of the dual graph keeping the dual arcs accepted by `keep`, never border edges.
template <class TriangleMesh, class EdgePredicate>
struct Dual_arc_filter
{
  const TriangleMesh* mesh = nullptr;
  EdgePredicate keep;

  template <class Edge>
  bool operator()(const Edge& e) const { return !CGAL::is_border(e, *mesh) && keep(e); }
};

template <class TriangleMesh>
class Tree_recorder : public boost::default_bfs_visitor
{
public:
  explicit Tree_recorder(std::vector<typename Dual_tree<TriangleMesh>::Arc>& arcs, const TriangleMesh& mesh)
    : m_arcs(&arcs), m_mesh(&mesh) {}

  template <class Edge, class Graph>
  void tree_edge(const Edge& e, const Graph& g) const
  {
    const auto child = target(e, g);
    auto h = halfedge(e, *m_mesh);
    if(face(h, *m_mesh) != child)
      h = opposite(h, *m_mesh);
    m_arcs->push_back({child, h});
  }

private:
  std::vector<typename Dual_tree<TriangleMesh>::Arc>* m_arcs;
  const TriangleMesh* m_mesh;
};

struct Keep_every_arc
{
  template <class Edge>
  bool operator()(const Edge&) const { return true; }
};

} // namespace internal

/*!
\ingroup PkgIsometricMorphingDualTree

returns the breadth-first traversal tree, from `root`, of the dual graph of `mesh` restricted to the
interior edges accepted by `keep` (border edges are always left out). It is computed with
`boost::breadth_first_search` on a `boost::filtered_graph` of `CGAL::Dual<TriangleMesh>` and covers the faces
reachable from `root`. When the kept arcs form a tree (for instance a triangulated polygon and the default
predicate), it is that tree.

\tparam FaceIndexMap a model of `ReadablePropertyMap` from faces to dense indices `0 .. num_faces(mesh)-1`
\tparam EdgePredicate a unary predicate on `edge_descriptor`
*/
template <class TriangleMesh, class FaceIndexMap, class EdgePredicate = internal::Keep_every_arc>
Dual_tree<TriangleMesh> breadth_first_dual_tree(const TriangleMesh& mesh,
                                                typename Dual_tree<TriangleMesh>::face_descriptor root,
                                                FaceIndexMap face_index_map,
                                                EdgePredicate keep = EdgePredicate())
{
  typedef CGAL::Dual<TriangleMesh> Dual;
  typedef internal::Dual_arc_filter<TriangleMesh, EdgePredicate> Filter;
  typedef boost::filtered_graph<Dual, Filter> Finite_dual;

  const Dual dual(mesh);
  const Finite_dual finite_dual(dual, Filter{&mesh, keep});
  Dual_tree<TriangleMesh> tree;
  tree.root = root;
  tree.arcs.reserve(faces(mesh).size());
  boost::breadth_first_search(finite_dual, root,
                              boost::visitor(internal::Tree_recorder<TriangleMesh>(tree.arcs, mesh))
                                .vertex_index_map(face_index_map));
  return tree;
}

/*!
\ingroup PkgIsometricMorphingDualTree

returns, for every edge (by its index in `edge_index_map`), whether it is an arc of the minimum spanning forest of
the dual graph of `mesh` (border edges left out) for the weights `weight(e)`: one tree per connected component.
It is computed with `boost::kruskal_minimum_spanning_tree`; ties are broken by the edge index, so the forest is
unique.

\tparam EdgeIndexMap a model of `ReadablePropertyMap` from edges to dense indices
\tparam Weight a function object from `edge_descriptor` to `double`
*/
template <class TriangleMesh, class FaceIndexMap, class EdgeIndexMap, class Weight>
std::vector<bool> minimum_spanning_dual_forest(const TriangleMesh& mesh, FaceIndexMap face_index_map,
                                               EdgeIndexMap edge_index_map, Weight weight)
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef CGAL::Dual<TriangleMesh> Dual;
  typedef internal::Dual_arc_filter<TriangleMesh, internal::Keep_every_arc> Filter;
  const Dual dual(mesh);
  const boost::filtered_graph<Dual, Filter> finite_dual(dual, Filter{&mesh, internal::Keep_every_arc()});

  // (weight, index) pairs: a strict order, hence a unique forest.
  const auto weights = boost::make_function_property_map<edge_descriptor>(
    [&](edge_descriptor e) { return std::make_pair(double(weight(e)), std::size_t(get(edge_index_map, e))); });
  std::vector<edge_descriptor> tree_edges;
  boost::kruskal_minimum_spanning_tree(finite_dual, std::back_inserter(tree_edges),
                                       boost::weight_map(weights).vertex_index_map(face_index_map));
  std::vector<bool> in_tree(edges(mesh).size(), false);
  for(edge_descriptor e : tree_edges) in_tree[get(edge_index_map, e)] = true;
  return in_tree;
}

/*!
\ingroup PkgIsometricMorphingDualTree

returns a central face of the tree of the dual graph that contains `start` and whose arcs are the interior
edges accepted by `keep`: a face of least eccentricity (the middle of a longest path, found by two
breadth-first traversals), so that the paths from it to every face are as short as possible.
*/
template <class TriangleMesh, class FaceIndexMap, class EdgePredicate>
typename boost::graph_traits<TriangleMesh>::face_descriptor
central_dual_face(const TriangleMesh& mesh, typename boost::graph_traits<TriangleMesh>::face_descriptor start,
                  FaceIndexMap face_index_map, EdgePredicate keep)
{
  // The last face a breadth-first traversal reaches is an end of a longest path.
  const Dual_tree<TriangleMesh> first = breadth_first_dual_tree(mesh, start, face_index_map, keep);
  const auto end = first.arcs.empty() ? start : first.arcs.back().child;
  const Dual_tree<TriangleMesh> second = breadth_first_dual_tree(mesh, end, face_index_map, keep);
  if(second.arcs.empty())
    return end;
  // Walk back from the far end to `end` along parents; the middle of that path is a center.
  std::vector<std::size_t> arc_of_face(faces(mesh).size(), std::size_t(-1));
  for(std::size_t i = 0; i < second.arcs.size(); ++i) arc_of_face[get(face_index_map, second.arcs[i].child)] = i;
  std::vector<typename Dual_tree<TriangleMesh>::face_descriptor> path(1, second.arcs.back().child);
  while(path.back() != end) {
    const auto& arc = second.arcs[arc_of_face[get(face_index_map, path.back())]];
    path.push_back(face(opposite(arc.hinge, mesh), mesh));
  }
  return path[path.size() / 2];
}

namespace internal {

// The spanning forest that the reconstruction walks: which dual arcs it keeps (by edge index) and, for every
// connected component, its tree from its root face.
template <class TriangleMesh>
struct Spanning_forest
{
  std::vector<bool> is_tree_edge;
  std::vector<Dual_tree<TriangleMesh> > trees;  // one per component
};

// Dual arcs of a forest (a default-constructible predicate, as boost::filtered_graph needs).
template <class TriangleMesh>
struct In_forest
{
  const std::vector<bool>* is_tree_edge = nullptr;
  const Mesh_indices<TriangleMesh>* indices = nullptr;
  template <class Edge>
  bool operator()(const Edge& e) const { return (*is_tree_edge)[(*indices)(e)]; }
};

// The arc weights of the minimum spanning forest, by edge index (0 on a border edge: no dual arc): how much the
// dihedral angle at the edge changes from key to key (each change wrapped to [0, pi]), `key(k)` the vertex point
// map of key k, rounded to 1e-9 rad. Changes equal but for rounding (flat regions, equal folds) would otherwise
// be ordered by their rounding errors, which change when the input is scaled or moved, and with them the tree,
// its root and the morph; rounded, they tie, and ties are broken by the edge index. Computed once per edge: the
// spanning forest asks for a weight at every comparison.
template <class TriangleMesh, class KeyMap, class GeomTraits>
std::vector<double> dihedral_change_weights(const TriangleMesh& mesh, const Mesh_indices<TriangleMesh>& indices,
                                            std::size_t keys, const KeyMap& key, const GeomTraits& gt)
{
  std::vector<double> weights(indices.number_of_edges(), 0);
  for(auto e : edges(mesh)) {
    if(CGAL::is_border(e, mesh)) continue;
    double change = 0, previous = signed_dihedral_angle(mesh, key(0), e, gt);
    for(std::size_t k = 1; k < keys; ++k) {
      const double angle = signed_dihedral_angle(mesh, key(k), e, gt);
      change += std::abs(std::remainder(angle - previous, 2 * CGAL_PI));
      previous = angle;
    }
    weights[indices(e)] = std::round(change * 1e9) * 1e-9;
  }
  return weights;
}

// The forest of the morph. With `whole_dual` (a triangulated polygon, whose dual is a tree) every interior
// edge is an arc and each component's root is its first face; otherwise the arcs are the minimum spanning forest
// for `weight` and the root a central face of its tree. A `chosen_root` (not the null face) is the root of its
// own component in both cases.
template <class TriangleMesh, class Weight>
Spanning_forest<TriangleMesh> spanning_dual_forest(const TriangleMesh& mesh, const Mesh_indices<TriangleMesh>& indices,
                                                   const Components& components, bool whole_dual, Weight weight,
                                                   typename boost::graph_traits<TriangleMesh>::face_descriptor chosen_root)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  Spanning_forest<TriangleMesh> forest;
  if(whole_dual) {
    forest.is_tree_edge.assign(indices.number_of_edges(), false);
    for(auto e : edges(mesh)) forest.is_tree_edge[indices(e)] = !CGAL::is_border(e, mesh);
  } else {
    forest.is_tree_edge = minimum_spanning_dual_forest(mesh, indices.face_index_map(), indices.edge_index_map(), weight);
  }
  std::vector<typename Graph_traits::face_descriptor> first_face(components.number, Graph_traits::null_face());
  for(auto f : faces(mesh))
    if(first_face[components.of_face[indices(f)]] == Graph_traits::null_face()) first_face[components.of_face[indices(f)]] = f;
  const In_forest<TriangleMesh> in_forest{&forest.is_tree_edge, &indices};
  for(std::size_t c = 0; c < components.number; ++c) {
    auto root = first_face[c];
    if(chosen_root != Graph_traits::null_face() && components.of_face[indices(chosen_root)] == c)
      root = chosen_root;
    else if(!whole_dual)
      root = central_dual_face(mesh, root, indices.face_index_map(), in_forest);
    forest.trees.push_back(breadth_first_dual_tree(mesh, root, indices.face_index_map(), in_forest));
  }
  return forest;
}

} // namespace internal

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_DUAL_TREE_H
