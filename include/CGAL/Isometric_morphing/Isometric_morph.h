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
// The reconstructions, one class per method, offer the interface of
// internal/reconstruction/Reconstruction_interface.h; the list `Reconstructions` below registers them. The
// morph builds the chosen class once and never tests the method again.

#include <CGAL/Isometric_morphing/Dual_tree.h>
#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/Setup_cancelled.h>
#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/parameters.h>
#include <CGAL/Isometric_morphing/validation.h>
#include <CGAL/Isometric_morphing/internal/Keyframe_curves.h>
#include <CGAL/Isometric_morphing/internal/Setup_progress.h>
#include <CGAL/Isometric_morphing/internal/Shape_path.h>
#include <CGAL/Isometric_morphing/internal/World_placement.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Exponential_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Face_copy_walk.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Least_squares_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Refined_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Tree_walk.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Polygon_reconstruction.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Real_embeddable_traits.h>
#include <CGAL/number_type_config.h>

#include <boost/property_map/function_property_map.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <deque>
#include <string>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

namespace internal {

// The reconstruction classes, one per method (Reconstruction_interface.h).
typedef Reconstruction_registry<Polygon_reconstruction, Tree_reconstruction, Average_reconstruction,
                                Exponential_reconstruction, Least_squares_reconstruction, Refined_reconstruction,
                                Gauss_newton_reconstruction>
  Reconstructions;

} // namespace internal

/*!
\ingroup PkgIsometricMorphingRef

The morph between two poses of one triangle mesh along the straight line of the shape space of
Bose, O'Rourke, Shu and Wuhrer: edge lengths interpolate linearly, face normals by spherical linear
interpolation (`Direction_interpolation`), and `pose_at()` turns the interpolated point back into a mesh.

Through more than two key poses (keyframes, at given times from 0 to 1) the path of the shape space is a curve
that passes through every key and whose velocity is continuous (C1), also at the keys: on each segment between
two keys the two-pose line, plus a cubic Hermite correction with Bessel's velocities at the keys, scaled so that
every frame keeps at least half of each face's triangle-inequality slack (lengths), applied through the
sphere's exponential map (normals). The components' rigid motions and the refined method's face rotations
follow C1 curves of motions through the keys in the same way. With two keys this is the line, bit for bit.

The constructor does all the per-pair work once: validation, the connected components, the spanning tree of
the dual of each (shared by all segments of a keyframe path), the shape-space point of every key, and the
packed walk with the interpolation constants of every face.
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
      \cgalParamDefault{\f$ 10^7 \f$ (`defaults::candidate_budget`)}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_iterations}
      \cgalParamDescription{the largest number of local/global iterations of the refined method. Each costs about
                            one frame of the deformation-gradient baseline and lowers the error further (see the
                            manual's tables); with the default, a frame costs about two of those}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{1 (`defaults::refinement_iterations`)}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_tolerance}
      \cgalParamDescription{the refined method stops when an iteration lowers its energy by less than this fraction}
      \cgalParamType{`double`}
      \cgalParamDefault{\f$ 10^{-3} \f$ (`defaults::refinement_tolerance`)}
    \cgalParamNEnd
    \cgalParamNBegin{bending_weight}
      \cgalParamDescription{the weight \f$ w \f$ of the dihedral-angle terms in the isometric energy that the
        Gauss-Newton method minimizes (finite, at least 0): a larger weight keeps the bending closer to its
        interpolation at the cost of the edge lengths (see the manual's section on that method); the other
        methods ignore it}
      \cgalParamType{`double`}
      \cgalParamDefault{0.1 (`defaults::bending_weight`)}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_threads}
      \cgalParamDescription{the largest number of threads the constructor uses, the calling one among them (0 or 1:
        that one only). Only the Gauss-Newton method's setup runs in parallel (its anchors, a bisection level at a
        time); the morph is the same for any number. Frames are computed by the threads that call `pose_at()`}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{1 (`defaults::number_of_threads`)}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{a mechanism to follow a long setup and to stop it (CGAL's convention): it is called
        regularly on the thread that runs the constructor (at least at every step of the Gauss-Newton method's
        fits, a few times a second on large meshes) with the share of the setup done, between 0 and 1; if it
        returns `false`, the setup stops and the constructor throws `Setup_cancelled`}
      \cgalParamType{an instance of `std::function<bool(double)>`}
      \cgalParamDefault{none}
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
  \throws Setup_cancelled when the callback returned `false`
  */
  template <class SourcePointMap, class TargetPointMap,
            class NamedParameters = CGAL::parameters::Default_named_parameters>
  Isometric_morph(const TriangleMesh& mesh, SourcePointMap source, TargetPointMap target,
                  const NamedParameters& np = CGAL::parameters::default_values())
    : m_mesh(mesh), m_indices(mesh),
      m_gt(CGAL::parameters::choose_parameter<GeomTraits>(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits)))
  {
    initialize({points_of(source), points_of(target)}, internal::Key_timeline::uniform(2), Settings(np));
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
    Key_points target_points;
    target_points.reserve(vertices(target).size());
    for(auto v : vertices(target)) target_points.push_back(get(target_vpm, v));
    initialize({points_of(source_vpm), std::move(target_points)}, internal::Key_timeline::uniform(2),
               Settings(np_source));
  }

  /*!
  prepares the keyframe morph of `mesh` through the poses `keys` (at least two) at the times `key_times`: a path
  of the shape space that passes through every key at its time and whose velocity is continuous (C1), also at
  the keys (see the manual's section on keyframes). With two keys it is the morph of the constructor above, bit
  for bit.
  \tparam KeyPointMap a model of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
  \tparam NamedParameters a sequence of named parameters (`parameters`)
  \param mesh the mesh structure; it must outlive the morph
  \param keys the key poses, in the order of the path
  \param key_times the time of every key: empty for key `k` at \f$ k / (K - 1) \f$, or `keys.size()` strictly
  increasing times, the first exactly 0 and the last exactly 1
  \param np an optional sequence of named parameters: those of the constructors above
  \throws Invalid_input naming the key (numbered from 0) when a key or its time is not valid, or as above
  \throws Candidate_budget_exceeded as above
  */
  template <class KeyPointMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Isometric_morph(const TriangleMesh& mesh, const std::vector<KeyPointMap>& keys,
                  const std::vector<double>& key_times = {},
                  const NamedParameters& np = CGAL::parameters::default_values())
    : m_mesh(mesh), m_indices(mesh),
      m_gt(CGAL::parameters::choose_parameter<GeomTraits>(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits)))
  {
    const internal::Key_timeline timeline = timeline_of(keys.size(), key_times);
    std::vector<Key_points> points;
    for(const KeyPointMap& key : keys) points.push_back(points_of(key));
    initialize(std::move(points), timeline, Settings(np));
  }

  /*!
  prepares the keyframe morph through the meshes `keys` (at least two), which must have the same connectivity
  (as for the two-mesh constructor above), at the times `key_times` (as for the constructor above), each with
  its internal vertex point map. The morph lives on `keys.front()`: `pose_at()` writes into maps indexed by its
  vertices.
  \tparam NamedParameters a sequence of named parameters (`parameters`)
  \param keys the key meshes; `keys.front()` must outlive the morph
  \param key_times the time of every key, or empty for uniform times
  \param np an optional sequence of named parameters: those of the constructors above
  \throws Invalid_input naming the key and its first face that differs, or as above
  */
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Isometric_morph(const std::vector<TriangleMesh>& keys, const std::vector<double>& key_times = {},
                  const NamedParameters& np = CGAL::parameters::default_values())
    : m_mesh(first_of(keys)), m_indices(keys.front()),
      m_gt(CGAL::parameters::choose_parameter<GeomTraits>(
        CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits)))
  {
    const internal::Key_timeline timeline = timeline_of(keys.size(), key_times);
    std::vector<Key_points> points;
    for(std::size_t k = 0; k < keys.size(); ++k) {
      try {
        if(k > 0) check_same_connectivity(keys.front(), keys[k]);
      } catch(const Invalid_input& e) {
        throw Invalid_input(key_name(k, keys.size()) + ": " + e.what());
      }
      points.emplace_back();
      for(auto v : vertices(keys[k])) points.back().push_back(get(get_const_property_map(CGAL::vertex_point, keys[k]), v));
    }
    initialize(std::move(points), timeline, Settings(np));
  }
  /// @}

  /// \name Frames
  /// @{

  /*!
  writes the frame at time `t` (0 is the source, 1 the target; a key's time is that key) into `output`, for every
  vertex. With two keys, values of `t` outside \f$ [0, 1] \f$ extrapolate along the same line of the shape space;
  with more, they are refused.
  \tparam OutputPointMap a model of `WritablePropertyMap` from vertices to `GeomTraits::Point_3`, indexed by the
  vertex descriptors of `mesh()` (the source mesh). With `Polyhedron_3`, whose descriptors are handles into that
  mesh, the vertex point map of a copy is indexed by the copy's handles: write into a dynamic property map of the
  source (`get(CGAL::dynamic_vertex_property_t<Point_3>(), mesh())`) or into a second mesh through a map from the
  source's descriptors, as `examples/Isometric_morphing/polyhedron_exact_morph.cpp` does; never into
  `get(CGAL::vertex_point, mesh())` unless the source is to be overwritten.
  \throws Invalid_input if `t` is not finite, or outside \f$ [0, 1] \f$ with more than two keys, or if
  extrapolation makes an edge length non-positive or the three lengths of a face violate the triangle inequality,
  or if the Gauss-Newton method meets a degenerate frame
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
  /// returns the shape-space point of the source pose (the first key).
  const Point& source_point() const { return m_keys.front(); }
  /// returns the shape-space point of the target pose (the last key).
  const Point& target_point() const { return m_keys.back(); }
  /// returns the number of key poses (2 for a morph between two poses).
  std::size_t number_of_keys() const { return m_keys.size(); }
  /// returns the shape-space point of key `k`.
  const Point& key_point(std::size_t k) const { return m_keys[k]; }
  /// returns the time of every key, from 0 to 1.
  std::vector<double> key_times() const
  {
    std::vector<double> times;
    for(std::size_t k = 0; k < number_of_keys(); ++k) times.push_back(m_path.timeline().time(k));
    return times;
  }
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
  /// returns the interpolated length of `e` at time `t`: the length along the path of the shape space.
  /// \throws Invalid_input if there are more than two keys and `t` is outside \f$ [0, 1] \f$
  double interpolated_length(edge_descriptor e, double t) const { return m_path.length(m_indices(e), t); }
  /// returns the interpolated unit normal of `f` at time `t`, in the canonical frame of its component.
  /// \throws Invalid_input if there are more than two keys and `t` is outside \f$ [0, 1] \f$
  Eigen::Vector3d interpolated_normal(face_descriptor f, double t) const
  {
    const std::uint32_t step = m_walk.step_of_face[m_indices(f)];
    return step == internal::Tree_walk::no_step ? Vector3::UnitZ() : m_path.normal(step, t);
  }
  /// @}

private:
  typedef std::vector<typename GeomTraits::Point_3> Key_points;  // a pose, by vertex index

  template <class PointMap>
  Key_points points_of(PointMap points) const
  {
    Key_points result;
    result.reserve(vertices(m_mesh).size());
    for(vertex_descriptor v : vertices(m_mesh)) result.push_back(get(points, v));
    return result;
  }

  static const TriangleMesh& first_of(const std::vector<TriangleMesh>& keys)
  {
    if(keys.size() < 2)
      throw Invalid_input("a keyframe path needs at least two keys, not " + std::to_string(keys.size()));
    return keys.front();
  }

  static internal::Key_timeline timeline_of(std::size_t keys, const std::vector<double>& times)
  {
    if(times.empty()) return internal::Key_timeline::uniform(keys);
    if(times.size() != keys)
      throw Invalid_input(std::to_string(times.size()) + " key times for " + std::to_string(keys) + " keys");
    internal::Key_timeline timeline(times);
    if(times.front() != 0.0)
      throw Invalid_input("the time of key 0 must be 0, not " + std::to_string(times.front()));
    if(times.back() != 1.0)
      throw Invalid_input("the time of the last key (" + std::to_string(keys - 1) + ") must be 1, not " +
                          std::to_string(times.back()));
    return timeline;
  }

  // How the messages name a pose: the source and the target of two, key k of more.
  static std::string key_name(std::size_t k, std::size_t keys)
  {
    if(keys == 2) return k == 0 ? "source" : "target";
    return "key " + std::to_string(k);
  }

  void initialize(std::vector<Key_points> keys, const internal::Key_timeline& timeline, const Settings& settings)
  {
    if(faces(m_mesh).empty())
      throw Invalid_input("the mesh has no faces");
    if(vertices(m_mesh).size() >= std::size_t(internal::Tree_walk::no_step) ||
       faces(m_mesh).size() >= std::size_t(internal::Tree_walk::no_step))
      throw Invalid_input("the mesh has more than 2^32 - 2 vertices or faces");
    const std::size_t K = keys.size();
    const internal::Setup_progress progress(settings.callback);
    progress.report(0);
    auto key = [&](std::size_t k) {
      return boost::make_function_property_map<vertex_descriptor>(
        [&keys, k, this](vertex_descriptor v) -> const typename GeomTraits::Point_3& { return keys[k][m_indices(v)]; });
    };
    m_method = settings.reconstruction_method;
    if(m_method == Reconstruction_method::automatic)
      m_method = is_triangulated_polygon(m_mesh) ? Reconstruction_method::polygon : Reconstruction_method::refined;
    const bool polygon = m_method == Reconstruction_method::polygon;
    if(polygon) {
      const std::string defect = internal::triangulated_polygon_defect(m_mesh);
      if(!defect.empty())
        throw Invalid_input("not a triangulated polygon: " + defect);
    } else {
      check_triangle_mesh(m_mesh);
    }
    for(std::size_t k = 0; k < K; ++k) check_pose(m_mesh, key(k), m_gt, key_name(k, K));
    progress.report(0.02);
    m_vertices.assign(vertices(m_mesh).begin(), vertices(m_mesh).end());
    m_faces.assign(faces(m_mesh).begin(), faces(m_mesh).end());

    // The tree of a polygon is its whole dual; elsewhere the minimum spanning forest for the change of dihedral
    // angles from key to key.
    const std::vector<double> weights = internal::dihedral_change_weights(m_mesh, m_indices, K, key, m_gt);
    auto weight = [&](edge_descriptor e) { return weights[m_indices(e)]; };
    const internal::Components components = internal::connected_components(m_mesh, m_indices);
    m_forest = internal::spanning_dual_forest(m_mesh, m_indices, components, polygon, weight, settings.root_face);
    progress.report(0.05);

    std::vector<face_descriptor> roots;
    for(const auto& tree : m_forest.trees) roots.push_back(tree.root);
    auto component_of = [&](face_descriptor f) { return std::size_t(components.of_face[m_indices(f)]); };
    std::vector<std::vector<Vector3> > positions(K);
    for(std::size_t k = 0; k < K; ++k) {
      try {
        m_keys.emplace_back(m_mesh, key(k), roots, component_of, m_gt);
      } catch(const Invalid_input& e) {
        if(K == 2) throw;
        throw Invalid_input(key_name(k, K) + ": " + e.what());
      }
      for(vertex_descriptor v : m_vertices) positions[k].push_back(internal::to_eigen(get(key(k), v), m_gt));
    }
    m_placement = internal::World_placement(timeline, m_keys, components.of_vertex);
    m_walk = internal::pack_tree_walk(m_mesh, m_indices, m_forest.trees);
    m_path = internal::make_shape_path(m_mesh, m_indices, m_keys, m_walk, m_faces, positions, components, timeline);
    progress.report(internal::Reconstruction_input::share_before);
    internal::Reconstructions::emplace(m_reconstruction, m_method,
                                       {m_walk, m_placement, m_path, positions, settings.candidate_budget,
                                        settings.refinement_iterations, settings.refinement_tolerance,
                                        settings.bending_weight, settings.number_of_threads, progress});
    progress.report(1);
  }

  // Positions of every vertex in the canonical frame of its component, in a buffer of the calling thread
  // that is reused from frame to frame (no page faults on large meshes).
  const std::vector<Vector3>& canonical_positions(double t) const
  {
    if(!std::isfinite(t))
      throw Invalid_input("the time of a frame must be a finite number");
    thread_local std::vector<Vector3> p;
    thread_local internal::Path_point x;
    m_path.evaluate(t, x);
    p.resize(m_vertices.size());
    std::visit([&](const auto& r) { r.positions(m_walk, m_placement, x, p); }, *m_reconstruction);
    return p;
  }

  template <class Query>
  auto ask_reconstruction(Query query) const { return std::visit(query, *m_reconstruction); }

  const TriangleMesh& m_mesh;
  internal::Mesh_indices<TriangleMesh> m_indices;
  GeomTraits m_gt;
  Reconstruction_method m_method = Reconstruction_method::polygon;
  std::deque<Point> m_keys;  // the shape-space points of the keys (a deque: built in place)
  std::vector<vertex_descriptor> m_vertices;
  std::vector<face_descriptor> m_faces;  // by face index
  internal::Spanning_forest<TriangleMesh> m_forest;
  internal::Tree_walk m_walk;
  internal::Shape_path m_path;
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
