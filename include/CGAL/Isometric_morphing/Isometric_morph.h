// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H
#define CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H

// The morph, a facade over the paper's pipeline: validation, the shape-space points of both poses
// (Shape_space.h), the spanning forest of the dual (Dual_tree.h) packed as a walk (internal/reconstruction/
// Tree_walk.h), one reconstruction object that turns an interpolated shape-space point into canonical positions,
// and the world placement of every component (internal/World_placement.h).
//
// The reconstruction seam. A reconstruction is a class of internal/reconstruction/, one header per method
// family, with
//   static constexpr Reconstruction_method method;           // the method it implements
//   explicit X(const Reconstruction_input& input);           // all per-pair work (may throw Invalid_input)
//   void positions(const Tree_walk& walk, const World_placement& placement, double t,
//                  std::vector<Eigen::Vector3d>& p) const;   // the canonical positions at t (p is sized, not
//                                                            // cleared); const and thread-safe
//   bool uses_exact_walk() const; std::size_t number_of_factorizations() const;
//   std::size_t number_of_candidates(std::size_t vertex) const;   // defaults: Reconstruction_defaults
// Adding a method: a value (and its name) in Reconstruction_method.h, one header with its class, and its class in
// the list `Reconstructions` below. The morph builds the chosen class once and never tests the method again.

#include <CGAL/Isometric_morphing/Dual_tree.h>
#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/parameters.h>
#include <CGAL/Isometric_morphing/validation.h>
#include <CGAL/Isometric_morphing/internal/World_placement.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Candidate_walk.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Face_copy_walk.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Least_squares_fit.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Refined_fit.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Tree_walk.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Vertex_walk.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Real_embeddable_traits.h>

#include <boost/property_map/function_property_map.hpp>

#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

namespace internal {

// The reconstruction classes, one per method (the registration of the seam described above).
typedef Reconstruction_registry<Vertex_walk, First_copy_walk, Mean_copy_walk, Candidate_walk, Least_squares_fit,
                                Refined_fit, Gauss_newton_reconstruction>
  Reconstructions;

} // namespace internal

/*!
\ingroup PkgIsometricMorphingRef

The morph between two poses of one triangle mesh along the straight line of the shape space of
Bose, O'Rourke, Shu and Wuhrer: edge lengths interpolate linearly, face normals by spherical linear
interpolation (`Direction_interpolation`), and `pose_at()` turns the interpolated point back into a mesh.

The constructor does all the per-pair work once: validation, the connected components, the spanning tree of
the dual of each, both shape-space points, and the packed walk with the interpolation constants of every face.
Each frame then costs one walk, \f$ \Theta(n) \f$ for all methods but `Reconstruction_method::exponential`,
and `pose_at()` is `const` and safe to call from several threads at once.

Each connected component has its own root face and canonical frame. Its rigid motion from the source
placement to the target placement is interpolated as a screw (`Screw_motion_interpolation`), measured
relative to the motion of the largest component, which all components share: components that the poses
move together stay together, and the path does not depend on the root faces. Frame 0 is the source, frame 1
the target, and a pair that differs by a rigid motion morphs along the screw of that motion.

\tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph` whose faces are triangles
\tparam GeomTraits a model of `Kernel` whose `FT` is `RealEmbeddable` (`CGAL::to_double()`) and constructible from
`double` (checked by a `static_assert`); by default the kernel of the mesh's internal vertex point map. All the
computation is in double precision: an exact kernel (`Exact_predicates_exact_constructions_kernel`) reads and
writes its points exactly converted to and from doubles but gains no precision, and a kernel of `float` gets its
frames rounded to `float`.
*/
template <class TriangleMesh,
          class GeomTraits = typename CGAL::GetGeomTraits<TriangleMesh>::type>
class Isometric_morph
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef Eigen::Vector3d Vector3;
  typedef internal::Settings<TriangleMesh> Settings;
  typedef typename GeomTraits::FT FT;
  static_assert(std::is_same<typename CGAL::Real_embeddable_traits<FT>::Is_real_embeddable, CGAL::Tag_true>::value &&
                  std::is_constructible<FT, double>::value,
                "Isometric_morph computes in double: GeomTraits::FT must convert to double (CGAL::to_double) and be "
                "constructible from double");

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

  /// @}

  /// \name Creation
  /// @{

  /*!
  prepares the morph of `mesh` from the pose `source` to the pose `target` (the paper's setting: one mesh
  structure, two sets of vertex coordinates).
  \tparam SourcePointMap, TargetPointMap models of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
  \tparam NamedParameters a sequence of named parameters (`parameters`)
  \param mesh the mesh structure; it must outlive the morph
  \param source the source pose (time 0)
  \param target the target pose (time 1)
  \param np an optional sequence of named parameters (`CGAL::Isometric_morphing::parameters`) among the ones listed below

  \cgalNamedParamsBegin
    \cgalParamNBegin{reconstruction_method}
      \cgalParamDescription{how a shape-space point is turned back into vertex positions}
      \cgalParamType{`Reconstruction_method`}
      \cgalParamDefault{`Reconstruction_method::automatic`: `polygon` for a triangulated polygon, `refined` otherwise}
    \cgalParamNEnd
    \cgalParamNBegin{root_face}
      \cgalParamDescription{the root face of the dual tree of its connected component}
      \cgalParamType{`face_descriptor`}
      \cgalParamDefault{the null face: the first face of `faces(mesh)` for the polygon method, a central face of
                        each component's tree for the others}
    \cgalParamNEnd
    \cgalParamNBegin{candidate_budget}
      \cgalParamDescription{the largest number of candidate positions the exponential method may create (over all
                            vertices); past it the constructor throws `Candidate_budget_exceeded`}
      \cgalParamType{`double`}
      \cgalParamDefault{\f$ 10^7 \f$}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_iterations}
      \cgalParamDescription{the largest number of local/global iterations of the refined method. Each costs about
                            one frame of the deformation-gradient baseline and lowers the error further (see the
                            manual's tables); with the default, a frame costs about two of those}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_tolerance}
      \cgalParamDescription{the refined method stops when an iteration lowers its energy by less than this fraction}
      \cgalParamType{`double`}
      \cgalParamDefault{\f$ 10^{-3} \f$}
    \cgalParamNEnd
    \cgalParamNBegin{bending_weight}
      \cgalParamDescription{the weight \f$ w \f$ of the dihedral-angle terms in the isometric energy that the
        Gauss-Newton method minimizes (finite, at least 0): a larger weight keeps the bending closer to its
        interpolation at the cost of the edge lengths (see the manual's section on that method); the other
        methods ignore it}
      \cgalParamType{`double`}
      \cgalParamDefault{0.1}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of the geometric traits class}
      \cgalParamType{`GeomTraits`}
      \cgalParamDefault{`GeomTraits()`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Invalid_input when the input does not suit the method (see `check_triangulated_polygon()`,
  `check_triangle_mesh()`, `check_pose()`)
  \throws Candidate_budget_exceeded when the exponential method needs more candidates than the budget
  */
  template <class SourcePointMap, class TargetPointMap,
            class NamedParameters = CGAL::parameters::Default_named_parameters>
  Isometric_morph(const TriangleMesh& mesh, SourcePointMap source, TargetPointMap target,
                  const NamedParameters& np = CGAL::parameters::default_values())
    : m_mesh(mesh), m_indices(mesh),
      m_gt(CGAL::parameters::choose_parameter<GeomTraits>(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits)))
  {
    initialize(source, target, Settings(np));
  }

  /*!
  prepares the morph from the mesh `source` to the mesh `target`, which must have the same connectivity:
  the same number of vertices and the same faces, face by face, with vertices numbered in iteration order
  (as for two files that list the same faces). The morph lives on `source`: `pose_at()` writes into maps
  indexed by the vertices of `source`.
  \tparam NamedParametersSource, NamedParametersTarget sequences of named parameters (`parameters`)
  \param source the source mesh (time 0); it must outlive the morph
  \param target the target mesh (time 1); it is only read by the constructor
  \param np_source an optional sequence of named parameters: those of the constructor above, and
  \param np_target an optional sequence of named parameters among the ones listed below

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `source` (in `np_source`) or of
                            `target` (in `np_target`)}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key type and `GeomTraits::Point_3` as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Invalid_input naming the first face where the connectivity differs, or as above
  */
  template <class NamedParametersSource = CGAL::parameters::Default_named_parameters,
            class NamedParametersTarget = CGAL::parameters::Default_named_parameters>
  Isometric_morph(const TriangleMesh& source, const TriangleMesh& target,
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
    initialize(source_vpm, target_on_source, Settings(np_source));
  }
  /// @}

  /// \name Frames
  /// @{

  /*!
  writes the frame at time `t` (0 is the source, 1 the target) into `output`, for every vertex.
  Values of `t` outside \f$ [0, 1] \f$ extrapolate along the same line of the shape space.
  \tparam OutputPointMap a model of `WritablePropertyMap` from vertices to `GeomTraits::Point_3`, indexed by the
  vertex descriptors of `mesh()` (the source mesh). With `Polyhedron_3`, whose descriptors are handles into that
  mesh, the vertex point map of a copy is indexed by the copy's handles: write into a dynamic property map of the
  source (`get(CGAL::dynamic_vertex_property_t<Point_3>(), mesh())`) or into a second mesh through a map from the
  source's descriptors, as `examples/Isometric_morphing/polyhedron_exact_morph.cpp` does; never into
  `get(CGAL::vertex_point, mesh())` unless the source is to be overwritten.
  \throws Invalid_input if `t` is not finite, or if extrapolation makes an edge length non-positive or the three
  lengths of a face violate the triangle inequality, or if the Gauss-Newton method meets a degenerate frame
  */
  template <class OutputPointMap>
  void pose_at(double t, OutputPointMap output) const
  {
    m_placement.put_in_world(t, canonical_positions(t), m_vertices, output, m_gt);
  }
  /// @}

  /// \name Access
  /// @{

  /// returns the mesh.
  const TriangleMesh& mesh() const { return m_mesh; }
  /// returns the reconstruction method in use (never `Reconstruction_method::automatic`).
  Reconstruction_method method() const { return m_method; }
  /// returns the number of connected components.
  std::size_t number_of_components() const { return m_forest.trees.size(); }
  /// returns the root face of component `i`.
  face_descriptor root_face(std::size_t i = 0) const { return m_forest.trees[i].root; }
  /// returns the dual tree of component `i` that the reconstruction walks.
  const Dual_tree<TriangleMesh>& dual_tree(std::size_t i = 0) const { return m_forest.trees[i]; }
  /// returns whether the dual arc of the interior edge `e` belongs to the spanning trees.
  bool is_tree_edge(edge_descriptor e) const { return m_forest.is_tree_edge[m_indices(e)]; }
  /// returns the shape-space point of the source pose.
  const Point& source_point() const { return *m_source; }
  /// returns the shape-space point of the target pose.
  const Point& target_point() const { return *m_target; }
  /// returns whether the frames come from the exact walk: always for the polygon method; for the refined
  /// method, when the walk's copies were found to fit together exactly at setup (the shape-space line is
  /// realised), so that no iteration is needed.
  bool uses_exact_walk() const
  {
    return ask_reconstruction([](const auto& r) { return r.uses_exact_walk(); });
  }
  /// returns how many times a sparse matrix was factored (once for the least-squares and refined methods,
  /// whatever the number of frames, twice for the Gauss-Newton method where the walk is not exact; 0 for the
  /// others).
  std::size_t number_of_factorizations() const
  {
    return ask_reconstruction([](const auto& r) { return r.number_of_factorizations(); });
  }
  /// returns the number of candidate positions of `v` in the exponential method (1 for the other methods).
  std::size_t number_of_candidates(vertex_descriptor v) const
  {
    return ask_reconstruction([&](const auto& r) { return r.number_of_candidates(m_indices(v)); });
  }
  /// returns the interpolated length of `e` at time `t`.
  double interpolated_length(edge_descriptor e, double t) const
  {
    return interpolate_length(m_source->length(e), m_target->length(e), t);
  }
  /// returns the interpolated unit normal of `f` at time `t`, in the canonical frame of its component.
  Eigen::Vector3d interpolated_normal(face_descriptor f, double t) const
  {
    const std::uint32_t step = m_walk.step_of_face[m_indices(f)];
    return step == internal::Tree_walk::no_step ? Vector3::UnitZ() : m_walk.normals[step].at(t);
  }
  /// @}

private:
  template <class SourcePointMap, class TargetPointMap>
  void initialize(SourcePointMap source_points, TargetPointMap target_points, const Settings& settings)
  {
    if(faces(m_mesh).empty())
      throw Invalid_input("the mesh has no faces");
    if(vertices(m_mesh).size() >= std::size_t(internal::Tree_walk::no_step) ||
       faces(m_mesh).size() >= std::size_t(internal::Tree_walk::no_step))
      throw Invalid_input("the mesh has more than 2^32 - 2 vertices or faces");
    m_method = settings.reconstruction_method;
    if(m_method == Reconstruction_method::automatic)
      m_method = is_triangulated_polygon(m_mesh) ? Reconstruction_method::polygon : Reconstruction_method::refined;
    const bool polygon = m_method == Reconstruction_method::polygon;
    if(polygon) {
      check_triangulated_polygon(m_mesh, source_points, target_points, m_gt);
    } else {
      check_triangle_mesh(m_mesh);
      check_pose(m_mesh, source_points, m_gt, "source");
      check_pose(m_mesh, target_points, m_gt, "target");
    }
    m_vertices.assign(vertices(m_mesh).begin(), vertices(m_mesh).end());

    // The tree of a polygon is its whole dual; elsewhere the minimum spanning forest for this arc weight: how
    // much the dihedral angle at the edge changes between the poses (wrapped to [0, pi]), rounded to 1e-9 rad.
    // Changes equal but for rounding (flat regions, equal folds) would otherwise be ordered by their rounding
    // errors, which change when the input is scaled or moved, and with them the tree, its root and the morph;
    // rounded, they tie, and ties are broken by the edge index.
    auto weight = [&](edge_descriptor e) {
      const double change = std::abs(std::remainder(signed_dihedral_angle(m_mesh, target_points, e, m_gt) -
                                                       signed_dihedral_angle(m_mesh, source_points, e, m_gt),
                                                     2 * M_PI));
      return std::round(change * 1e9) * 1e-9;
    };
    const internal::Components components = internal::connected_components(m_mesh, m_indices);
    m_forest = internal::spanning_dual_forest(m_mesh, m_indices, components, polygon, weight, settings.root_face);

    std::vector<face_descriptor> roots;
    for(const auto& tree : m_forest.trees) roots.push_back(tree.root);
    auto component_of = [&](face_descriptor f) { return std::size_t(components.of_face[m_indices(f)]); };
    m_source.emplace(m_mesh, source_points, roots, component_of, m_gt);
    m_target.emplace(m_mesh, target_points, roots, component_of, m_gt);
    std::vector<Vector3> source_positions, target_positions;
    for(vertex_descriptor v : m_vertices) {
      source_positions.push_back(internal::to_vector3(get(source_points, v), m_gt));
      target_positions.push_back(internal::to_vector3(get(target_points, v), m_gt));
    }
    m_placement = internal::World_placement(*m_source, *m_target, components.of_vertex);
    m_walk = internal::pack_tree_walk(m_mesh, m_indices, m_forest.trees, *m_source, *m_target, source_positions);
    internal::Reconstructions::emplace(m_reconstruction, m_method,
                                       {m_walk, m_placement, source_positions, target_positions,
                                        settings.candidate_budget, settings.refinement_iterations,
                                        settings.refinement_tolerance, settings.bending_weight});
  }

  // Positions of every vertex in the canonical frame of its component, in a buffer of the calling thread
  // that is reused from frame to frame (no page faults on large meshes).
  const std::vector<Vector3>& canonical_positions(double t) const
  {
    if(!std::isfinite(t))
      throw Invalid_input("the time of a frame must be a finite number");
    thread_local std::vector<Vector3> p;
    p.resize(m_vertices.size());
    std::visit([&](const auto& r) { r.positions(m_walk, m_placement, t, p); }, *m_reconstruction);
    return p;
  }

  template <class Query>
  auto ask_reconstruction(Query query) const { return std::visit(query, *m_reconstruction); }

  const TriangleMesh& m_mesh;
  internal::Mesh_indices<TriangleMesh> m_indices;
  GeomTraits m_gt;
  Reconstruction_method m_method = Reconstruction_method::polygon;
  std::optional<Point> m_source, m_target;
  std::vector<vertex_descriptor> m_vertices;
  internal::Spanning_forest<TriangleMesh> m_forest;
  internal::Tree_walk m_walk;
  internal::World_placement m_placement;
  std::optional<internal::Reconstructions::Variant> m_reconstruction;  // not movable: built in place
};

/*!
\ingroup PkgIsometricMorphingRef

writes the pose at time `t` of the morph of `mesh` from the pose `source` to the pose `target` into `output`: the
same as `Isometric_morph<TriangleMesh, GeomTraits>(mesh, source, target, np).pose_at(t, output)`, for one frame.
For several frames of one pair, build the `Isometric_morph` once: its constructor does all the per-pair work.
\tparam SourcePointMap, TargetPointMap models of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
\tparam OutputPointMap a model of `WritablePropertyMap` from vertices to `GeomTraits::Point_3`, indexed by the
vertex descriptors of `mesh` (see `Isometric_morph::pose_at()`)
\tparam NamedParameters a sequence of named parameters (`parameters`): those of `Isometric_morph`'s constructor
\param mesh the mesh structure
\param source the source pose (time 0)
\param target the target pose (time 1)
\param t the time of the pose (outside \f$ [0, 1] \f$ it extrapolates)
\param output where the pose is written, for every vertex
\param np an optional sequence of named parameters: those of `Isometric_morph`'s constructor; `GeomTraits` is the
type of `geom_traits` if given, the kernel of the points of `source` otherwise
\throws Invalid_input, Candidate_budget_exceeded as `Isometric_morph`'s constructor and `Isometric_morph::pose_at()`
*/
template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class OutputPointMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
void isometric_morph_pose(const TriangleMesh& mesh, SourcePointMap source, TargetPointMap target, double t,
                          OutputPointMap output, const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::Kernel_traits<typename boost::property_traits<SourcePointMap>::value_type>::Kernel
    Kernel_of_source;
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t, NamedParameters,
                                                             Kernel_of_source>::type Geom_traits;
  Isometric_morph<TriangleMesh, Geom_traits>(mesh, source, target, np).pose_at(t, output);
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H
