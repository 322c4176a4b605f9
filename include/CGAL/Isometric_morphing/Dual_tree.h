// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_DUAL_TREE_H
#define CGAL_ISOMETRIC_MORPHING_DUAL_TREE_H

#include <CGAL/boost/graph/Dual.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/filtered_graph.hpp>

#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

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
\ingroup PkgIsometricMorphingRef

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

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_DUAL_TREE_H
