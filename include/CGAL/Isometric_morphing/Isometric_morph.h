// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H
#define CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H

// The morph, a facade: the constructors read the poses and the named parameters, internal/Morph_pipeline.h
// does the work (validation, dual forest, shape-space points, placement, walk, path, reconstruction).

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/Setup_cancelled.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/Morph_pipeline.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Real_embeddable_traits.h>

#include <Eigen/Core>

#include <type_traits>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

The morph between two poses of one triangle mesh along the straight line of the shape space of
Bose, O'Rourke, Shu and Wuhrer: edge lengths interpolate linearly, face normals by spherical linear
interpolation (`Direction_interpolation`), and `pose_at()` turns the interpolated point back into a mesh.

Through more than two key poses (keyframes, at given times from 0 to 1) the path of the shape space is a curve
through every key whose velocity is continuous (C1), also at the keys (see the manual's section on keyframes);
with two keys it is the line, bit for bit.

The constructor does all the per-pair work once (validation, the components, the spanning tree of the dual of
each, the shape-space point of every key, the packed walk). Each frame then costs one walk, \f$ \Theta(n) \f$
for all methods but `Reconstruction_method::exponential`; `pose_at()` is `const` and thread-safe.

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
\tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d`: the sparse solver of the least-squares,
refined and Gauss-Newton methods, which factor symmetric positive definite matrices once and call
`linear_solver(B, X)` at every frame; by default `Default_solver_traits` (Eigen's LDL^T, which solves the
right-hand sides of a frame in one pass and on several threads).
\tparam ConcurrencyTag `CGAL::Parallel_tag` (needs TBB: `CGAL_LINKED_WITH_TBB`) to let the setup use up to
`number_of_threads` threads, `CGAL::Sequential_tag` for the calling thread only; by default
`CGAL::Parallel_if_available_tag`.
*/
template <class TriangleMesh,
          class GeomTraits = typename CGAL::GetGeomTraits<TriangleMesh>::type,
          class SolverTraits = Default_solver_traits,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Isometric_morph
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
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
        that one only; `CGAL::Sequential_tag`: always that one). Only the Gauss-Newton method's setup runs in
        parallel (its anchors, a bisection level at a time); the morph is the same for any number. Frames are
        computed by the threads that call `pose_at()`}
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
    : m_pipeline(mesh, geom_traits(np))
  {
    m_pipeline.build({m_pipeline.key_points(source), m_pipeline.key_points(target)},
                     internal::Key_timeline::uniform(2), Settings(np));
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
    : m_pipeline(source, geom_traits(np_source))
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    const auto source_vpm = choose_parameter(get_parameter(np_source, CGAL::internal_np::vertex_point),
                                             get_const_property_map(CGAL::vertex_point, source));
    const auto target_vpm = choose_parameter(get_parameter(np_target, CGAL::internal_np::vertex_point),
                                             get_const_property_map(CGAL::vertex_point, target));
    check_same_connectivity(source, target);
    Key_points target_points;
    for(auto v : vertices(target)) target_points.push_back(get(target_vpm, v));
    m_pipeline.build({m_pipeline.key_points(source_vpm), std::move(target_points)},
                     internal::Key_timeline::uniform(2), Settings(np_source));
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
    : m_pipeline(mesh, geom_traits(np))
  {
    const internal::Key_timeline timeline = internal::key_timeline(keys.size(), key_times);
    std::vector<Key_points> points;
    for(const KeyPointMap& key : keys) points.push_back(m_pipeline.key_points(key));
    m_pipeline.build(std::move(points), timeline, Settings(np));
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
    : m_pipeline(internal::first_key_mesh(keys), geom_traits(np))
  {
    const internal::Key_timeline timeline = internal::key_timeline(keys.size(), key_times);
    std::vector<Key_points> points;
    for(std::size_t k = 0; k < keys.size(); ++k) {
      try {
        if(k > 0) check_same_connectivity(keys.front(), keys[k]);
      } catch(const Invalid_input& e) {
        throw Invalid_input(internal::key_name(k, keys.size()) + ": " + e.what());
      }
      points.emplace_back();
      for(auto v : vertices(keys[k])) points.back().push_back(get(get_const_property_map(CGAL::vertex_point, keys[k]), v));
    }
    m_pipeline.build(std::move(points), timeline, Settings(np));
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
    m_pipeline.pose_at(t, output);
  }
  /// @}

  /// \name Access
  /// @{

  /// returns the mesh.
  const TriangleMesh& mesh() const { return m_pipeline.mesh(); }
  /// returns the reconstruction method in use (never `Reconstruction_method::automatic`).
  Reconstruction_method method() const { return m_pipeline.method(); }
  /// returns the number of connected components.
  std::size_t number_of_components() const { return m_pipeline.forest().trees.size(); }
  /// returns the root face of component `i`.
  face_descriptor root_face(std::size_t i = 0) const { return m_pipeline.forest().trees[i].root; }
  /// returns the dual tree of component `i` that the reconstruction walks.
  const Dual_tree<TriangleMesh>& dual_tree(std::size_t i = 0) const { return m_pipeline.forest().trees[i]; }
  /// returns whether the dual arc of the interior edge `e` belongs to the spanning trees.
  bool is_tree_edge(edge_descriptor e) const { return m_pipeline.forest().is_tree_edge[index(e)]; }
  /// returns the shape-space point of the source pose (the first key).
  const Point& source_point() const { return m_pipeline.keys().front(); }
  /// returns the shape-space point of the target pose (the last key).
  const Point& target_point() const { return m_pipeline.keys().back(); }
  /// returns the number of key poses (2 for a morph between two poses).
  std::size_t number_of_keys() const { return m_pipeline.keys().size(); }
  /// returns the shape-space point of key `k`.
  const Point& key_point(std::size_t k) const { return m_pipeline.keys()[k]; }
  /// returns the time of every key, from 0 to 1.
  std::vector<double> key_times() const
  {
    std::vector<double> times;
    for(std::size_t k = 0; k < number_of_keys(); ++k) times.push_back(m_pipeline.path().timeline().time(k));
    return times;
  }
  /// returns whether the frames come from the exact walk: always for the polygon method; for the refined
  /// method, when the walk's copies were found to fit together exactly at setup (the shape-space line is
  /// realised), so that no iteration is needed.
  bool uses_exact_walk() const
  {
    return m_pipeline.ask_reconstruction([](const auto& r) { return r.uses_exact_walk(); });
  }
  /// returns how many times a sparse matrix was factored (once for the least-squares and refined methods,
  /// whatever the number of frames, twice for the Gauss-Newton method where the walk is not exact; 0 for the
  /// others).
  std::size_t number_of_factorizations() const
  {
    return m_pipeline.ask_reconstruction([](const auto& r) { return r.number_of_factorizations(); });
  }
  /// returns the number of candidate positions of `v` in the exponential method (1 for the other methods).
  std::size_t number_of_candidates(vertex_descriptor v) const
  {
    return m_pipeline.ask_reconstruction([&](const auto& r) { return r.number_of_candidates(index(v)); });
  }
  /// returns the interpolated length of `e` at time `t`: the length along the path of the shape space.
  /// \throws Invalid_input if there are more than two keys and `t` is outside \f$ [0, 1] \f$
  double interpolated_length(edge_descriptor e, double t) const { return m_pipeline.path().length(index(e), t); }
  /// returns the interpolated unit normal of `f` at time `t`, in the canonical frame of its component.
  /// \throws Invalid_input if there are more than two keys and `t` is outside \f$ [0, 1] \f$
  Eigen::Vector3d interpolated_normal(face_descriptor f, double t) const
  {
    const std::uint32_t step = m_pipeline.walk().step_of_face[index(f)];
    return step == internal::Tree_walk::no_step ? Eigen::Vector3d::UnitZ() : m_pipeline.path().normal(step, t);
  }
  /// @}

private:
  typedef internal::Morph_pipeline<TriangleMesh, GeomTraits, SolverTraits, ConcurrencyTag> Pipeline;
  typedef typename Pipeline::Key_points Key_points;

  template <class NamedParameters>
  static GeomTraits geom_traits(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter<GeomTraits>(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
  }

  template <class Descriptor>
  std::size_t index(Descriptor d) const { return m_pipeline.indices()(d); }

  Pipeline m_pipeline;
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H
