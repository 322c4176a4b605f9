// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_BASELINES_H
#define CGAL_ISOMETRIC_MORPHING_BASELINES_H

/// \file baselines.h
/// Two classical morphs to compare `Isometric_morph` with: linear vertex interpolation and a
/// deformation-gradient interpolation. Both have the interface of `Isometric_morph`.

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/internal/Edge_vector_fit.h>
#include <CGAL/Isometric_morphing/internal/World_placement.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>
#include <CGAL/Isometric_morphing/validation.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingBaselines

The linear vertex interpolation \f$ x_v(t) = (1-t)\, p_v(0) + t\, p_v(1) \f$: the simplest morph, the baseline
every other is measured against. It keeps nothing of the shape in between (edges shrink where the poses
rotate), which is what the edge-length figures of `relative_length_error()` show.

\tparam TriangleMesh a model of `FaceListGraph` (its vertices, and the edges of its faces for `check_pose_range()`)
\tparam GeomTraits a model of `Kernel`; by default the kernel of the mesh's internal vertex point map
*/
template <class TriangleMesh,
          class GeomTraits = typename CGAL::GetGeomTraits<TriangleMesh>::type>
class Linear_interpolation
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef Eigen::Vector3d Vector3;

public:
  /// \name Types
  /// @{

  /// the mesh type
  typedef TriangleMesh Triangle_mesh;
  /// the geometric traits type
  typedef GeomTraits Geom_traits;
  /// vertex descriptor of the mesh
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  /// @}

  /// \name Creation
  /// @{

  /*!
  prepares the morph of `mesh` from the pose `source` to the pose `target`, copying both poses.
  \tparam SourcePointMap, TargetPointMap models of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
  \param mesh the mesh structure; it must outlive the morph
  \param source the source pose (time 0)
  \param target the target pose (time 1)
  \param gt the geometric traits
  \throws Invalid_input when a pose is outside the range of `check_pose_range()`
  */
  template <class SourcePointMap, class TargetPointMap>
  Linear_interpolation(const TriangleMesh& mesh, SourcePointMap source, TargetPointMap target,
                       const GeomTraits& gt = GeomTraits())
    : m_mesh(mesh), m_gt(gt)
  {
    for(vertex_descriptor v : vertices(mesh)) {
      m_vertices.push_back(v);
      m_source.push_back(internal::to_eigen(get(source, v), m_gt));
      m_target.push_back(internal::to_eigen(get(target, v), m_gt));
    }
    check_pose_range(mesh, source, m_gt, "source");
    check_pose_range(mesh, target, m_gt, "target");
  }
  /// @}

  /// \name Frames
  /// @{

  /*!
  writes the frame at time `t` (0 is the source, 1 the target) into `output`, for every vertex.
  Values of `t` outside \f$ [0, 1] \f$ extrapolate along the same lines. `const` and safe to call from
  several threads at once.
  \tparam OutputPointMap a model of `WritablePropertyMap` from vertices to `GeomTraits::Point_3`
  */
  template <class OutputPointMap>
  void pose_at(double t, OutputPointMap output) const
  {
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
      put(output, m_vertices[i], internal::to_point_3(Vector3((1 - t) * m_source[i] + t * m_target[i]), m_gt));
  }
  /// @}

  /// \name Access
  /// @{

  /// returns the mesh.
  const TriangleMesh& mesh() const { return m_mesh; }
  /// @}

private:
  const TriangleMesh& m_mesh;
  GeomTraits m_gt;
  std::vector<vertex_descriptor> m_vertices;
  std::vector<Vector3> m_source, m_target;
};

/*!
\ingroup PkgIsometricMorphingBaselines

A deformation-gradient interpolation in the style of Alexa, Cohen-Or and Levin (2000), Sumner and Popovic
(2004) and Xu et al. (2005), the usual baseline for shape-preserving morphs.

Each face \f$ f \f$ gets the frame \f$ T = [v_1 - v_0,\ v_2 - v_0,\ \sqrt{2a}\, n] \f$ of its triangle
\f$ (v_0, v_1, v_2) \f$ (area \f$ a \f$, unit normal \f$ n \f$) in both poses, and the deformation gradient
\f$ A_f = T_1 T_0^{-1} = R_f S_f \f$ is split by polar decomposition into a rotation and a symmetric stretch.
The frame at time \f$ t \f$ is the least-squares fit of all faces' deformed edge vectors,
\f[ \min_x \sum_f \sum_{(i,j) \in f} \left| x_j - x_i - A_f(t)\, (p_j(0) - p_i(0)) \right|^2, \qquad
    A_f(t) = \mathrm{slerp}(I, R_f, t)\, \left( (1-t) I + t S_f \right), \f]
with one vertex of each connected component pinned (the first vertex of the component in the order of
`vertices(mesh)`). The pin follows the same world placement as `Isometric_morph`'s components: the
component's best rigid fit \f$ S_c \f$ (source to target), interpolated as a screw relative to that of the
largest component, plus \f$ t \f$ times what that fit leaves of the pin's displacement, so that components that
move together stay together and a rigid pair morphs along the screw of its motion. Vertices on no face keep their
linear interpolation.

The system matrix, an edge Laplacian without weights, depends on the connectivity only: the constructor
factors it once (sparse \f$ LDL^T \f$ Cholesky), and each frame costs one solve with three right-hand sides.
Frame 0 is the source, frame 1 the target, and a pair that differs by a rigid motion morphs rigidly.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` whose faces are triangles
\tparam GeomTraits a model of `Kernel`; by default the kernel of the mesh's internal vertex point map
*/
template <class TriangleMesh,
          class GeomTraits = typename CGAL::GetGeomTraits<TriangleMesh>::type>
class Deformation_gradient_interpolation
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef Eigen::Vector3d Vector3;
  typedef Eigen::Matrix3d Matrix3;

public:
  /// \name Types
  /// @{

  /// the mesh type
  typedef TriangleMesh Triangle_mesh;
  /// the geometric traits type
  typedef GeomTraits Geom_traits;
  /// vertex descriptor of the mesh
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  /// face descriptor of the mesh
  typedef typename Graph_traits::face_descriptor face_descriptor;
  /// @}

  /// \name Creation
  /// @{

  /*!
  prepares the morph of `mesh` from the pose `source` to the pose `target`: the polar decomposition of every
  face's deformation gradient, the connected components and their pinned vertices, and the factorization of
  the system matrix.
  \tparam SourcePointMap, TargetPointMap models of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
  \param mesh the mesh structure; it must outlive the morph
  \param source the source pose (time 0)
  \param target the target pose (time 1)
  \param gt the geometric traits
  \throws Invalid_input when a pose is outside the range of `check_pose_range()`, when a face is not a triangle, when a face is degenerate in either pose (its frame is
  not invertible), or when the factorization fails
  */
  template <class SourcePointMap, class TargetPointMap>
  Deformation_gradient_interpolation(const TriangleMesh& mesh, SourcePointMap source, TargetPointMap target,
                                     const GeomTraits& gt = GeomTraits())
    : m_mesh(mesh), m_gt(gt)
  {
    const internal::Mesh_indices<TriangleMesh> indices(mesh);
    for(vertex_descriptor v : vertices(mesh)) {
      m_vertices.push_back(v);
      m_source.push_back(internal::to_eigen(get(source, v), m_gt));
      m_target.push_back(internal::to_eigen(get(target, v), m_gt));
    }
    check_pose_range(mesh, source, m_gt, "source");
    check_pose_range(mesh, target, m_gt, "target");
    build_faces(indices);
    pin_components(indices);
    std::vector<internal::Edge_vector_fit<>::Edge> edges;
    for(const Face_gradient& face : m_faces)
      for(int k = 0; k < 3; ++k) edges.push_back({face.vertices[k], face.vertices[(k + 1) % 3]});
    m_fit.emplace(m_vertices.size(), edges, m_pinned);
  }
  /// @}

  /// \name Frames
  /// @{

  /*!
  writes the frame at time `t` (0 is the source, 1 the target) into `output`, for every vertex.
  Values of `t` outside \f$ [0, 1] \f$ extrapolate the rotations and stretches. `const` and safe to call from
  several threads at once.
  \tparam OutputPointMap a model of `WritablePropertyMap` from vertices to `GeomTraits::Point_3`
  \throws Invalid_input if `t` is not finite
  */
  template <class OutputPointMap>
  void pose_at(double t, OutputPointMap output) const
  {
    if(!std::isfinite(t))
      throw Invalid_input("Deformation_gradient_interpolation::pose_at(): the time t is not finite");

    // The deformed edge vectors of every face, fitted with the pinned vertices at their placed positions.
    std::vector<Vector3> targets;
    targets.reserve(3 * m_faces.size());
    const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
    for(const Face_gradient& face : m_faces) {
      const Matrix3 a = identity.slerp(t, face.rotation).toRotationMatrix() *
                        ((1 - t) * Matrix3::Identity() + t * face.stretch);
      for(int k = 0; k < 3; ++k)
        targets.push_back(a * (m_source[face.vertices[(k + 1) % 3]] - m_source[face.vertices[k]]));
    }
    std::vector<Vector3> x(m_vertices.size());
    const std::vector<Eigen::Isometry3d> placements = m_placements.at(t);
    for(std::size_t k = 0; k < m_pinned.size(); ++k) {
      const std::uint32_t i = m_pinned[k], c = m_pin_component[k];
      x[i] = c == internal::Components::none ? linear(i, t)
                                             : Vector3(placements[c] * m_source[i] + t * m_pin_residual[k]);
    }
    m_fit->fit(targets, x);
    for(std::size_t i = 0; i < m_vertices.size(); ++i) put(output, m_vertices[i], internal::to_point_3(x[i], m_gt));
  }
  /// @}

  /// \name Access
  /// @{

  /// returns the mesh.
  const TriangleMesh& mesh() const { return m_mesh; }
  /// returns the number of connected components (vertices on no face count as components of their own).
  std::size_t number_of_components() const { return m_pinned.size(); }
  /// returns the number of factorizations of the system matrix performed: 1 once constructed (0 for a mesh
  /// without faces), whatever the number of frames.
  std::size_t number_of_factorizations() const { return m_fit->number_of_factorizations(); }
  /// @}

private:
  // The polar decomposition A = R S of a face's deformation gradient.
  struct Face_gradient
  {
    std::array<std::uint32_t, 3> vertices;
    Eigen::Quaterniond rotation;
    Matrix3 stretch;
  };

  Vector3 linear(std::size_t i, double t) const { return (1 - t) * m_source[i] + t * m_target[i]; }

  // The frame [v1 - v0, v2 - v0, sqrt(2 area) n] of a triangle, or false if it is degenerate.
  static bool frame(const Vector3& v0, const Vector3& v1, const Vector3& v2, Matrix3& result)
  {
    const Vector3 e1 = v1 - v0, e2 = v2 - v0, cross = e1.cross(e2);
    const double twice_area = cross.norm();
    // Relative test: the sine of the angle at v0 is at most 1e-12 (or an edge has length 0).
    if(!(twice_area > 1e-12 * e1.norm() * e2.norm()) || !std::isfinite(twice_area)) return false;
    result.col(0) = e1;
    result.col(1) = e2;
    result.col(2) = cross / std::sqrt(twice_area);  // unit normal times sqrt(2 area)
    return true;
  }

  void build_faces(const internal::Mesh_indices<TriangleMesh>& indices)
  {
    for(face_descriptor f : faces(m_mesh)) {
      Face_gradient face;
      std::size_t k = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, m_mesh), m_mesh)) {
        if(k < 3) face.vertices[k] = std::uint32_t(indices(v));
        ++k;
      }
      if(k != 3)
        throw Invalid_input("Deformation_gradient_interpolation: " + indices.describe(f) + " is not a triangle");
      const std::array<std::uint32_t, 3>& v = face.vertices;
      Matrix3 t0, t1;
      for(int pose = 0; pose < 2; ++pose) {
        const std::vector<Vector3>& p = pose == 0 ? m_source : m_target;
        if(!frame(p[v[0]], p[v[1]], p[v[2]], pose == 0 ? t0 : t1))
          throw Invalid_input("Deformation_gradient_interpolation: " + indices.describe(f) + " is degenerate in the " +
                              (pose == 0 ? "source" : "target") + " pose (its frame is not invertible)");
      }
      const Matrix3 a = t1 * t0.inverse();

      // Polar decomposition a = R S from the singular value decomposition a = U D W^T: R = U W^T, S = W D W^T.
      // A reflection (det U W^T < 0) negates the smallest singular value and its column of U, so that
      // det R = +1. (Through the eigenvalues of a^T a and R = a S^-1 instead, a badly conditioned a rounds
      // the smallest eigenvalue to 0, and S^-1 is infinite.)
      const Eigen::JacobiSVD<Matrix3> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Matrix3 u = svd.matrixU();
      const Matrix3 w = svd.matrixV();
      if((u * w.transpose()).determinant() < 0) u.col(2) = -u.col(2);
      const Vector3 d = (u.transpose() * a * w).diagonal();  // the singular values, the last one negated with u
      face.rotation = Eigen::Quaterniond(Matrix3(u * w.transpose())).normalized();
      face.stretch = w * d.asDiagonal() * w.transpose();
      m_faces.push_back(face);
    }
  }

  // Pins the first vertex (in the order of vertices(mesh)) of every connected component, and every vertex on no
  // face; places the components as the morph does (internal/World_placement.h): each by its best rigid fit
  // relative to the largest component's.
  void pin_components(const internal::Mesh_indices<TriangleMesh>& indices)
  {
    const internal::Components components = internal::connected_components(m_mesh, indices);
    std::vector<std::vector<Vector3> > from(components.number), to(components.number);
    for(std::size_t i = 0; i < m_vertices.size(); ++i) {
      const std::uint32_t c = components.of_vertex[i];
      if(c == internal::Components::none) continue;
      from[c].push_back(m_source[i]);
      to[c].push_back(m_target[i]);
    }
    std::vector<Eigen::Isometry3d> identities(components.number, Eigen::Isometry3d::Identity()), fits;
    for(std::size_t c = 0; c < components.number; ++c) fits.push_back(internal::best_rigid_fit(from[c], to[c]));
    if(components.number > 0)
      m_placements = internal::Component_placement_interpolation(
        internal::Key_timeline::uniform(2), {identities, fits},
        internal::largest_component(components.of_vertex, components.number));
    std::vector<bool> has_pin(components.number, false);
    m_pinned.clear();
    for(std::size_t i = 0; i < m_vertices.size(); ++i) {
      const std::uint32_t c = components.of_vertex[i];
      if(c == internal::Components::none || !has_pin[c]) {
        if(c != internal::Components::none) has_pin[c] = true;
        m_pinned.push_back(std::uint32_t(i));
        m_pin_component.push_back(c);
        m_pin_residual.push_back(c == internal::Components::none ? Vector3::Zero()
                                                                 : Vector3(m_target[i] - fits[c] * m_source[i]));
      }
    }
  }

  const TriangleMesh& m_mesh;
  GeomTraits m_gt;
  std::vector<vertex_descriptor> m_vertices;
  std::vector<Vector3> m_source, m_target;
  std::vector<Face_gradient> m_faces;
  std::vector<std::uint32_t> m_pinned;  // dense indices of the pinned vertices
  std::vector<std::uint32_t> m_pin_component;  // the component of each pin (none: on no face)
  std::vector<Vector3> m_pin_residual;  // target minus the component's best rigid fit of the source, by pin
  internal::Component_placement_interpolation m_placements;  // the pins' rigid placement, by component
  std::optional<internal::Edge_vector_fit<> > m_fit;  // the prefactored least-squares fit of edge vectors
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_BASELINES_H
