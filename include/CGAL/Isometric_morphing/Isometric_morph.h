// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H
#define CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H

#include <CGAL/Isometric_morphing/Dual_tree.h>
#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/validation.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

The ways a shape-space point is turned back into vertex positions.
*/
enum class Reconstruction_method
{
  /// the exact method of Theorem 1 for triangulated 3D polygons: one traversal of the dual tree, unique and
  /// \f$ \Theta(n) \f$ per frame. The input must pass `check_triangulated_polygon()`.
  polygon
};

/*!
\ingroup PkgIsometricMorphingRef

returns the name of `method` as the command-line tool spells it ("polygon").
*/
inline const char* method_name(Reconstruction_method method)
{
  switch(method) {
  case Reconstruction_method::polygon: return "polygon";
  }
  return "unknown";
}

/*!
\ingroup PkgIsometricMorphingRef

The morph between two poses of one triangle mesh along the straight line of the shape space of
Bose, O'Rourke, Shu and Wuhrer: edge lengths interpolate linearly, face normals by spherical linear
interpolation (`Direction_interpolation`), and `pose_at()` turns the interpolated point back into a mesh.

The constructor does all the per-pair work once: validation, both shape-space points, the dual tree and the
packed walk with the interpolation constants of every face. Each frame then costs one walk of the tree,
\f$ \Theta(n) \f$, and `pose_at()` is `const` and safe to call from several threads at once.

Frames are in world coordinates: the canonical frame of the root face is carried back by the interpolated
rigid motion of the root face (`Rigid_motion_interpolation`), so frame 0 is the source, frame 1 the target,
and a pair that differs by a rigid motion morphs rigidly.

\tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph` whose faces are triangles
\tparam GeomTraits a model of `Kernel`; by default the kernel of the mesh's internal vertex point map
*/
template <class TriangleMesh,
          class GeomTraits = typename CGAL::GetGeomTraits<TriangleMesh>::type>
class Isometric_morph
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
  /// halfedge descriptor of the mesh
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  /// edge descriptor of the mesh
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  /// face descriptor of the mesh
  typedef typename Graph_traits::face_descriptor face_descriptor;
  /// the shape-space point of one pose
  typedef Shape_space_point<TriangleMesh, GeomTraits> Point;

  /// what the constructor is asked to do.
  struct Options
  {
    /// the reconstruction method.
    Reconstruction_method method = Reconstruction_method::polygon;
    /// the root face whose canonical frame removes rigid motion; the null face means the first face of `faces(mesh)`.
    face_descriptor root_face = Graph_traits::null_face();
  };
  /// @}

  /// \name Creation
  /// @{

  /*!
  prepares the morph of `mesh` from the pose `source` to the pose `target` (the paper's setting: one mesh
  structure, two sets of vertex coordinates).
  \tparam SourcePointMap, TargetPointMap models of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
  \param mesh the mesh structure; it must outlive the morph
  \param source the source pose (time 0)
  \param target the target pose (time 1)
  \param options the reconstruction method and the root face
  \param np optional named parameters: `geom_traits` (an instance of `GeomTraits`)
  \throws Invalid_input when the input does not suit `options.method` (see `check_triangulated_polygon()`)
  */
  template <class SourcePointMap, class TargetPointMap,
            class NamedParameters = CGAL::parameters::Default_named_parameters>
  Isometric_morph(const TriangleMesh& mesh, SourcePointMap source, TargetPointMap target,
                  const Options& options = Options(),
                  const NamedParameters& np = CGAL::parameters::default_values())
    : m_mesh(mesh), m_indices(mesh),
      m_gt(CGAL::parameters::choose_parameter<GeomTraits>(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits)))
  {
    initialize(source, target, options);
  }

  /*!
  prepares the morph from the mesh `source` to the mesh `target`, which must have the same connectivity:
  the same number of vertices and the same faces, face by face, with vertices numbered in iteration order
  (as for two files that list the same faces). The morph lives on `source`; `pose_at()` writes into
  vertex point maps of `source`.
  \param source the source mesh (time 0); it must outlive the morph
  \param target the target mesh (time 1); it is only read by the constructor
  \param options the reconstruction method and the root face
  \param np_source, np_target optional named parameters: `vertex_point_map`, and `geom_traits` in `np_source`
  \throws Invalid_input naming the first face where the connectivity differs, or as above
  */
  template <class NamedParametersSource = CGAL::parameters::Default_named_parameters,
            class NamedParametersTarget = CGAL::parameters::Default_named_parameters>
  Isometric_morph(const TriangleMesh& source, const TriangleMesh& target, const Options& options,
                  const NamedParametersSource& np_source = CGAL::parameters::default_values(),
                  const NamedParametersTarget& np_target = CGAL::parameters::default_values())
    : m_mesh(source), m_indices(source),
      m_gt(CGAL::parameters::choose_parameter<GeomTraits>(
        CGAL::parameters::get_parameter(np_source, CGAL::internal_np::geom_traits)))
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    const auto source_vpm = choose_parameter(get_parameter(np_source, CGAL::internal_np::vertex_point),
                                             get_const_property_map(CGAL::vertex_point, source));
    const auto target_vpm = choose_parameter(get_parameter(np_target, CGAL::internal_np::vertex_point),
                                             get_const_property_map(CGAL::vertex_point, target));
    check_same_connectivity(source, target);

    std::vector<typename boost::property_traits<decltype(target_vpm)>::value_type> target_points;
    target_points.reserve(vertices(target).size());
    for(auto v : vertices(target)) target_points.push_back(get(target_vpm, v));
    const auto target_on_source = boost::make_function_property_map<vertex_descriptor>(
      [&](vertex_descriptor v) { return target_points[m_indices(v)]; });
    initialize(source_vpm, target_on_source, options);
  }
  /// @}

  /// \name Frames
  /// @{

  /*!
  writes the frame at time `t` (0 is the source, 1 the target) into `output`, for every vertex.
  Values of `t` outside \f$ [0, 1] \f$ extrapolate along the same line of the shape space.
  \tparam OutputPointMap a model of `WritablePropertyMap` from vertices to `GeomTraits::Point_3`
  \throws Invalid_input if `t` is not finite, or if extrapolation makes an edge length non-positive
  */
  template <class OutputPointMap>
  void pose_at(double t, OutputPointMap output) const
  {
    const std::vector<Vector3>& positions = canonical_positions(t);
    const Canonical_frame frame = m_motion.at(t);
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
      put(output, m_vertices[i], internal::to_point_3(frame.to_world(positions[i]), m_gt));
  }
  /// @}

  /// \name Access
  /// @{

  /// returns the mesh.
  const TriangleMesh& mesh() const { return m_mesh; }
  /// returns the reconstruction method.
  Reconstruction_method method() const { return m_method; }
  /// returns the root face.
  face_descriptor root_face() const { return m_tree.root; }
  /// returns the dual tree that the reconstruction walks.
  const Dual_tree<TriangleMesh>& dual_tree() const { return m_tree; }
  /// returns the shape-space point of the source pose.
  const Point& source_point() const { return *m_source; }
  /// returns the shape-space point of the target pose.
  const Point& target_point() const { return *m_target; }
  /// returns the interpolated length of `e` at time `t`.
  double interpolated_length(edge_descriptor e, double t) const
  {
    return interpolate_length(m_source->length(e), m_target->length(e), t);
  }
  /// returns the interpolated unit normal of `f` at time `t`, in the canonical frame.
  Eigen::Vector3d interpolated_normal(face_descriptor f, double t) const
  {
    const std::size_t step = m_step_of_face[m_indices.face_index(f)];
    return (step == 0 ? m_root_normal : m_steps[step - 1].normal).at(t);
  }
  /// @}

private:
  // Where the walk puts the third vertex c of a face entered across the hinge (u, v), in traversal order.
  struct Walk_step
  {
    // 32-bit indices: the walk streams through memory once per frame, and its size sets the speed.
    std::uint32_t u, v, c;
    std::uint32_t parent_step;  // the step that placed the parent face (0 = the root)
    double uv[2], uc[2], vc[2];  // |uv|, |uc| and |vc| in the source and the target
    Direction_interpolation normal;
  };

  template <class SourcePointMap, class TargetPointMap>
  void initialize(SourcePointMap source_points, TargetPointMap target_points, const Options& options)
  {
    m_method = options.method;
    if(faces(m_mesh).empty())
      throw Invalid_input("the mesh has no faces");
    if(vertices(m_mesh).size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()) ||
       faces(m_mesh).size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
      throw Invalid_input("the mesh has more than 2^32 - 1 vertices or faces");
    switch(m_method) {
    case Reconstruction_method::polygon:
      check_triangulated_polygon(m_mesh, source_points, target_points, m_gt);
      break;
    }
    const face_descriptor root =
      options.root_face != Graph_traits::null_face() ? options.root_face : *faces(m_mesh).begin();
    m_source.emplace(m_mesh, source_points, root, m_gt);
    m_target.emplace(m_mesh, target_points, root, m_gt);
    m_motion = Rigid_motion_interpolation(m_source->canonical_frame(), m_target->canonical_frame());
    m_tree = breadth_first_dual_tree(m_mesh, root, m_indices.face_index_map());
    m_vertices.assign(vertices(m_mesh).begin(), vertices(m_mesh).end());
    build_walk(source_points);
  }

  // Packs the walk: the root's three vertices, then for every arc the vertex it places and the normal path
  // of the face it enters (hinge for the antipodal rule: the hinge edge in the source's canonical frame).
  template <class SourcePointMap>
  void build_walk(SourcePointMap source_points)
  {
    auto lengths = [&](halfedge_descriptor h, double (&l)[2]) {
      l[0] = m_source->length(edge(h, m_mesh));
      l[1] = m_target->length(edge(h, m_mesh));
    };
    auto source_canonical = [&](vertex_descriptor v) {
      return m_source->canonical_frame().to_canonical(internal::to_vector3(get(source_points, v), m_gt));
    };
    auto normal_path = [&](face_descriptor f, halfedge_descriptor hinge) {
      const Vector3 direction = source_canonical(target(hinge, m_mesh)) - source_canonical(source(hinge, m_mesh));
      return Direction_interpolation(m_source->normal_vector(f), m_target->normal_vector(f), direction);
    };

    m_step_of_face.assign(faces(m_mesh).size(), 0);
    const halfedge_descriptor h = halfedge(m_tree.root, m_mesh);
    m_root_vertices[0] = m_indices(source(h, m_mesh));
    m_root_vertices[1] = m_indices(target(h, m_mesh));
    m_root_vertices[2] = m_indices(target(next(h, m_mesh), m_mesh));
    lengths(h, m_root_lengths[0]);
    lengths(prev(h, m_mesh), m_root_lengths[1]);
    lengths(next(h, m_mesh), m_root_lengths[2]);
    m_root_normal = normal_path(m_tree.root, h);

    m_steps.clear();
    m_steps.reserve(m_tree.arcs.size());
    for(const auto& arc : m_tree.arcs) {
      const halfedge_descriptor hinge = arc.hinge;
      Walk_step step;
      step.u = std::uint32_t(m_indices(source(hinge, m_mesh)));
      step.v = std::uint32_t(m_indices(target(hinge, m_mesh)));
      step.c = std::uint32_t(m_indices(target(next(hinge, m_mesh), m_mesh)));
      step.parent_step = std::uint32_t(m_step_of_face[m_indices.face_index(face(opposite(hinge, m_mesh), m_mesh))]);
      lengths(hinge, step.uv);
      lengths(prev(hinge, m_mesh), step.uc);
      lengths(next(hinge, m_mesh), step.vc);
      step.normal = normal_path(arc.child, hinge);
      m_steps.push_back(step);
      m_step_of_face[m_indices.face_index(arc.child)] = m_steps.size();
    }
  }

  static double length_at(const double (&l)[2], double t)
  {
    const double length = interpolate_length(l[0], l[1], t);
    if(!(length > 0))
      throw Invalid_input("at t = " + std::to_string(t) + " an interpolated edge length is not positive");
    return length;
  }

  // The paper's traversal: every face entered across its hinge (u, v) gets its third vertex c at the
  // interpolated distances |uc| and |vc|, turned about the hinge so that the face normal is the interpolated
  // normal projected onto the plane orthogonal to the hinge. Returns the positions in the canonical frame,
  // in a buffer of the calling thread that is reused from frame to frame (no page faults on large meshes).
  const std::vector<Vector3>& canonical_positions(double t) const
  {
    if(!std::isfinite(t))
      throw Invalid_input("the time of a frame must be a finite number");
    thread_local std::vector<Vector3> p;
    p.assign(m_vertices.size(), Vector3::Zero());

    const double ab = length_at(m_root_lengths[0], t), ac = length_at(m_root_lengths[1], t),
                 bc = length_at(m_root_lengths[2], t);
    const double x = (ab * ab + ac * ac - bc * bc) / (2 * ab);
    p[m_root_vertices[1]] = Vector3(ab, 0, 0);
    p[m_root_vertices[2]] = Vector3(x, 2 * triangle_area(ab, ac, bc) / ab, 0);

    // Everything but the hinge direction d depends on t only, so it stays off the chain of dependent
    // placements: the hinge length is the interpolated one (equal to |p[v] - p[u]| up to rounding).
    for(const Walk_step& s : m_steps) {
      const double uv = length_at(s.uv, t), uc = length_at(s.uc, t), vc = length_at(s.vc, t);
      const double inverse_uv = 1.0 / uv;
      const double along = 0.5 * (uv * uv + uc * uc - vc * vc) * inverse_uv;
      const double across = 2 * triangle_area(uv, uc, vc) * inverse_uv;
      const Vector3 n = s.normal.at(t);

      const Vector3 d = (p[s.v] - p[s.u]) * inverse_uv;
      const Vector3 w = n.cross(d);  // = (n projected orthogonally to d) x d, of length |sin(n, d)|
      const double w_norm = w.norm();
      // An interpolated normal along the hinge leaves the turn undefined: continue the parent's plane.
      const Vector3 w_unit = w_norm > 1e-12 ? Vector3(w / w_norm) : Vector3(placed_normal(s.parent_step, p).cross(d));
      p[s.c] = p[s.u] + along * d + across * w_unit;
    }
    return p;
  }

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

  // The unit normal of the face placed by `step` (0: the root), from its placed vertices.
  Vector3 placed_normal(std::size_t step, const std::vector<Vector3>& p) const
  {
    if(step == 0)
      return Vector3::UnitZ();
    const Walk_step& s = m_steps[step - 1];
    return (p[s.v] - p[s.u]).cross(p[s.c] - p[s.u]).normalized();
  }

  const TriangleMesh& m_mesh;
  internal::Mesh_indices<TriangleMesh> m_indices;
  GeomTraits m_gt;
  Reconstruction_method m_method = Reconstruction_method::polygon;
  std::optional<Point> m_source, m_target;
  Rigid_motion_interpolation m_motion;
  Dual_tree<TriangleMesh> m_tree;
  std::vector<vertex_descriptor> m_vertices;
  Direction_interpolation m_root_normal;
  std::vector<std::size_t> m_step_of_face;  // by dense face index: 0 for the root, k + 1 for m_steps[k]
  std::size_t m_root_vertices[3] = {0, 0, 0};
  double m_root_lengths[3][2] = {{0, 0}, {0, 0}, {0, 0}};  // |ab|, |ac|, |bc|
  std::vector<Walk_step> m_steps;
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H
