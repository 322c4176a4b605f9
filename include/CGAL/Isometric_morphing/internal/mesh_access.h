// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_MESH_ACCESS_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_MESH_ACCESS_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/number_utils.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

typedef Eigen::Vector3d Vector3;

// Converts a point of any CGAL kernel to an Eigen vector of doubles through the traits' functors (the other way:
// to_point_3() and to_vector_3()).
template <class GeomTraits, class Point>
Vector3 to_eigen(const Point& p, const GeomTraits& gt)
{
  return Vector3(CGAL::to_double(gt.compute_x_3_object()(p)),
                 CGAL::to_double(gt.compute_y_3_object()(p)),
                 CGAL::to_double(gt.compute_z_3_object()(p)));
}

// Converts doubles to a point of the traits, through its FT: a kernel of floats has no constructor from
// doubles, and for an exact kernel this is the exact value of each double.
template <class GeomTraits>
typename GeomTraits::Point_3 to_point_3(const Vector3& v, const GeomTraits& gt)
{
  typedef typename GeomTraits::FT FT;
  return gt.construct_point_3_object()(FT(v.x()), FT(v.y()), FT(v.z()));
}

// The same to a vector of the traits.
template <class GeomTraits>
typename GeomTraits::Vector_3 to_vector_3(const Vector3& v, const GeomTraits& gt)
{
  typedef typename GeomTraits::FT FT;
  return gt.construct_vector_3_object()(FT(v.x()), FT(v.y()), FT(v.z()));
}

// Dense indices of vertices, edges and faces in iteration order, for any FaceGraph.
// Messages name elements by these indices, which are the file order for meshes read from files.
template <class TriangleMesh>
class Mesh_indices
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;

public:
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::const_type Vertex_index_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<std::size_t> >::const_type Edge_index_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::size_t> >::const_type Face_index_map;

  explicit Mesh_indices(const TriangleMesh& mesh)
    : m_mesh(mesh),
      m_vertex(get(CGAL::dynamic_vertex_property_t<std::size_t>(), mesh)),
      m_edge(get(CGAL::dynamic_edge_property_t<std::size_t>(), mesh)),
      m_face(get(CGAL::dynamic_face_property_t<std::size_t>(), mesh))
  {
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(mesh)) put(m_vertex, v, i++);
    m_number_of_vertices = i;
    i = 0;
    for(edge_descriptor e : edges(mesh)) put(m_edge, e, i++);
    m_number_of_edges = i;
    i = 0;
    for(face_descriptor f : faces(mesh)) put(m_face, f, i++);
    m_number_of_faces = i;
  }

  // The index of a vertex, an edge or a face: indices(v), indices(e), indices(f).
  std::size_t operator()(vertex_descriptor v) const { return get(m_vertex, v); }
  std::size_t operator()(edge_descriptor e) const { return get(m_edge, e); }
  std::size_t operator()(face_descriptor f) const { return get(m_face, f); }

  const Vertex_index_map& vertex_index_map() const { return m_vertex; }
  const Face_index_map& face_index_map() const { return m_face; }
  const Edge_index_map& edge_index_map() const { return m_edge; }

  std::size_t number_of_vertices() const { return m_number_of_vertices; }
  std::size_t number_of_edges() const { return m_number_of_edges; }
  std::size_t number_of_faces() const { return m_number_of_faces; }

  // "face 12 (vertices 3, 4, 9)"
  std::string describe(face_descriptor f) const
  {
    std::ostringstream out;
    out << "face " << get(m_face, f) << " (vertices";
    const char* separator = " ";
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, m_mesh), m_mesh)) {
      out << separator << get(m_vertex, v);
      separator = ", ";
    }
    out << ")";
    return out.str();
  }

private:
  const TriangleMesh& m_mesh;
  Vertex_index_map m_vertex;
  Edge_index_map m_edge;
  Face_index_map m_face;
  std::size_t m_number_of_vertices = 0, m_number_of_edges = 0, m_number_of_faces = 0;
};

// The connected components of a mesh (through its faces), as labels by dense index: the one place that
// computes them, for the morph and the baselines.
struct Components
{
  static constexpr std::uint32_t none = std::uint32_t(-1);  // the label of a vertex on no face
  std::size_t number = 0;
  std::vector<std::uint32_t> of_face, of_vertex;
};

template <class TriangleMesh>
Components connected_components(const TriangleMesh& mesh, const Mesh_indices<TriangleMesh>& indices)
{
  auto labels = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  Components components;
  components.number = CGAL::Polygon_mesh_processing::connected_components(
    mesh, labels, CGAL::parameters::face_index_map(indices.face_index_map()));
  components.of_face.assign(indices.number_of_faces(), 0);
  components.of_vertex.assign(indices.number_of_vertices(), Components::none);
  for(auto f : faces(mesh)) {
    const std::uint32_t c = std::uint32_t(get(labels, f));
    components.of_face[indices(f)] = c;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) components.of_vertex[indices(v)] = c;
  }
  return components;
}

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_MESH_ACCESS_H
