// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_SHAPE_SPACE_H
#define CGAL_ISOMETRIC_MORPHING_SHAPE_SPACE_H

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/internal/Canonical_frame.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingShapeSpace

The point of the shape space of Bose et al. that represents one pose of a triangle mesh: the length of
every edge and the unit outer normal of every face, the normals expressed in the canonical frame of a
root face so that rigid motions of the pose do not change the point.

Lengths and normals are stored in the mesh's dynamic property maps (`CGAL::dynamic_edge_property_t`,
`CGAL::dynamic_face_property_t`), filled once by the constructor; the mesh itself is not modified.

\tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph` whose faces are triangles
\tparam GeomTraits a model of `Kernel`; by default the kernel of the mesh's vertex point map
*/
template <class TriangleMesh,
          class GeomTraits = typename CGAL::GetGeomTraits<TriangleMesh>::type>
class Shape_space_point
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;

public:
  /// \name Types
  /// @{

  /// the mesh type
  typedef TriangleMesh Triangle_mesh;
  /// the geometric traits type
  typedef GeomTraits Geom_traits;
  /// vertex descriptor of the mesh
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  /// halfedge descriptor of the mesh
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  /// edge descriptor of the mesh
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  /// face descriptor of the mesh
  typedef typename Graph_traits::face_descriptor face_descriptor;
  /// vector type of the traits
  typedef typename GeomTraits::Vector_3 Vector_3;
  /// property map from edges to their lengths
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<double> >::const_type Edge_length_map;
  /// property map from faces to their unit outer normals in the canonical frame
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<Vector_3> >::const_type Face_normal_map;
  /// @}

  /*!
  computes the shape-space point of the pose given by `vpm` for a mesh of one connected component, in the
  canonical frame of `root`.
  \tparam VertexPointMap a model of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
  \throws Invalid_input if a face of the pose is degenerate, or so close to it that its normal rounds to zero
  */
  template <class VertexPointMap>
  Shape_space_point(const TriangleMesh& mesh, VertexPointMap vpm, face_descriptor root,
                    const GeomTraits& gt = GeomTraits())
    : Shape_space_point(mesh, vpm, std::vector<face_descriptor>(1, root),
                        [](face_descriptor) { return std::size_t(0); }, gt)
  {}

  /*!
  computes the shape-space point of the pose given by `vpm` for a mesh of several connected components:
  the normals of the faces of component `i` are expressed in the canonical frame of `roots[i]`.
  \tparam VertexPointMap a model of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
  \tparam FaceComponent a function object taking a face and returning its component index in `[0, roots.size())`
  \throws Invalid_input if a face of the pose is degenerate, or so close to it that its normal rounds to zero
  */
  template <class VertexPointMap, class FaceComponent>
  Shape_space_point(const TriangleMesh& mesh, VertexPointMap vpm, const std::vector<face_descriptor>& roots,
                    FaceComponent component_of, const GeomTraits& gt = GeomTraits())
    : m_mesh(mesh), m_roots(roots), m_gt(gt),
      m_lengths(get(CGAL::dynamic_edge_property_t<double>(), mesh)),
      m_normals(get(CGAL::dynamic_face_property_t<Vector_3>(), mesh))
  {
    auto position = [&](vertex_descriptor v) { return internal::to_eigen(get(vpm, v), gt); };
    for(face_descriptor root : roots) {
      CGAL_precondition(root != Graph_traits::null_face());
      const halfedge_descriptor h = halfedge(root, mesh);
      const Eigen::Vector3d a = position(source(h, mesh)), b = position(target(h, mesh)),
                            c = position(target(next(h, mesh), mesh));
      const Eigen::Vector3d x = (b - a).normalized();
      const Eigen::Vector3d z = (b - a).cross(c - a).normalized();
      if(!z.allFinite() || z.squaredNorm() < 0.5)
        throw Invalid_input(internal::Mesh_indices<TriangleMesh>(mesh).describe(root) +
                            " is too close to degenerate for double precision (its normal rounds to zero)");
      internal::Canonical_frame frame;
      frame.rotation.row(0) = x;
      frame.rotation.row(1) = z.cross(x);
      frame.rotation.row(2) = z;
      frame.origin = a;
      m_frames.push_back(frame);
    }

    for(edge_descriptor e : edges(mesh)) {
      const halfedge_descriptor he = halfedge(e, mesh);
      put(m_lengths, e, (position(target(he, mesh)) - position(source(he, mesh))).norm());
    }
    for(face_descriptor f : faces(mesh)) {
      const halfedge_descriptor hf = halfedge(f, mesh);
      const Eigen::Vector3d p = position(source(hf, mesh)), q = position(target(hf, mesh)),
                            r = position(target(next(hf, mesh), mesh));
      const Eigen::Vector3d n = m_frames[component_of(f)].rotation * (q - p).cross(r - p).normalized();
      // A face that is not degenerate (check_pose() decides exactly) can still have a cross product that rounds
      // to zero; Eigen's normalized() then returns the zero vector.
      if(!n.allFinite() || n.squaredNorm() < 0.5)
        throw Invalid_input(internal::Mesh_indices<TriangleMesh>(mesh).describe(f) +
                            " is too close to degenerate for double precision (its normal rounds to zero)");
      put(m_normals, f, internal::to_vector_3(n, gt));
    }
  }

  /// \name Access
  /// @{

  /// returns the number of components (of root faces).
  std::size_t number_of_components() const { return m_roots.size(); }
  /// returns the root face of component `i`, in whose canonical frame the normals of that component are expressed.
  face_descriptor root_face(std::size_t i = 0) const { return m_roots[i]; }
  /// \cond SKIP_IN_MANUAL
  // the canonical frame of the root face of component `i` in this pose (for the reconstruction and tests)
  const internal::Canonical_frame& canonical_frame(std::size_t i = 0) const { return m_frames[i]; }
  /// \endcond
  /// returns the length of `e`.
  double length(edge_descriptor e) const { return get(m_lengths, e); }
  /// returns the unit outer normal of `f` in the canonical frame of its component.
  Vector_3 normal(face_descriptor f) const { return get(m_normals, f); }
  /// returns the normal of `f` as an Eigen vector (canonical frame of its component).
  Eigen::Vector3d normal_vector(face_descriptor f) const { return internal::to_eigen(get(m_normals, f), m_gt); }
  /*!
  returns the spherical coordinates \f$ (\theta, \varphi) \f$ of the normal of `f` in the canonical frame:
  the polar angle \f$ \theta \in [0, \pi] \f$ from \f$ +z \f$ and the azimuth \f$ \varphi \in (-\pi, \pi] \f$
  from \f$ +x \f$ toward \f$ +y \f$. The root face has \f$ \theta = 0 \f$.
  */
  std::pair<double, double> spherical_normal(face_descriptor f) const
  {
    const Eigen::Vector3d n = normal_vector(f);
    return std::make_pair(std::acos(std::clamp(n.z(), -1.0, 1.0)), std::atan2(n.y(), n.x()));
  }
  /// returns the edge length map.
  const Edge_length_map& edge_length_map() const { return m_lengths; }
  /// returns the face normal map.
  const Face_normal_map& face_normal_map() const { return m_normals; }

  /// returns the dimension of the shape space, \f$ |E| + 2|F| \f$ (\f$ 4n - 7 \f$ for a triangulated polygon with \f$ n \f$ vertices).
  std::size_t dimension() const { return num_edges(m_mesh) + 2 * num_faces(m_mesh); }

  /*!
  returns the coordinate vector of the point: the edge lengths in edge iteration order, then the spherical
  coordinates \f$ \theta, \varphi \f$ of every face normal in face iteration order.
  */
  std::vector<double> coordinates() const
  {
    std::vector<double> result;
    result.reserve(dimension());
    for(edge_descriptor e : edges(m_mesh)) result.push_back(length(e));
    for(face_descriptor f : faces(m_mesh)) {
      const std::pair<double, double> angles = spherical_normal(f);
      result.push_back(angles.first);
      result.push_back(angles.second);
    }
    return result;
  }
  /// @}

private:
  const TriangleMesh& m_mesh;
  std::vector<face_descriptor> m_roots;
  GeomTraits m_gt;
  std::vector<internal::Canonical_frame> m_frames;
  Edge_length_map m_lengths;
  Face_normal_map m_normals;
};

/*!
\ingroup PkgIsometricMorphingShapeSpace

returns the signed dihedral angle at the interior edge `e` in the pose `vpm`:
\f$ \mathrm{atan2}((n_f \times n_g) \cdot \hat e,\ n_f \cdot n_g) \f$ in \f$ (-\pi, \pi] \f$, with
\f$ f \f$ the face of `halfedge(e, mesh)`, \f$ g \f$ the other face, \f$ n \f$ their unit normals and
\f$ \hat e \f$ the edge's unit direction as oriented in \f$ f \f$. It is 0 where the two faces are coplanar.
\pre `e` is not a border edge
*/
template <class TriangleMesh, class VertexPointMap, class GeomTraits>
double signed_dihedral_angle(const TriangleMesh& mesh, VertexPointMap vpm,
                             typename boost::graph_traits<TriangleMesh>::edge_descriptor e, const GeomTraits& gt)
{
  CGAL_precondition(!CGAL::is_border(e, mesh));
  const auto h = halfedge(e, mesh);
  auto position = [&](auto v) { return internal::to_eigen(get(vpm, v), gt); };
  const Eigen::Vector3d a = position(source(h, mesh)), b = position(target(h, mesh));
  const Eigen::Vector3d c = position(target(next(h, mesh), mesh));
  const Eigen::Vector3d d = position(target(next(opposite(h, mesh), mesh), mesh));
  const Eigen::Vector3d edge_direction = (b - a).normalized();
  const Eigen::Vector3d n_f = (b - a).cross(c - a).normalized(), n_g = (a - b).cross(d - b).normalized();
  return std::atan2(n_f.cross(n_g).dot(edge_direction), n_f.dot(n_g));
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_SHAPE_SPACE_H
