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
#include <CGAL/Isometric_morphing/internal/Edge_vector_fit.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <boost/property_map/function_property_map.hpp>

#include <Eigen/Geometry>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

The ways a shape-space point is turned back into vertex positions. All of them walk a spanning tree of the dual
graph per connected component, placing each face from its parent across their shared edge (the hinge) with the
interpolated lengths and normal.
*/
enum class Reconstruction_method
{
  /// the exact method of Theorem 1 for triangulated 3D polygons: the dual graph is a tree, every vertex is
  /// placed once, uniquely, \f$ \Theta(n) \f$ per frame. The input must pass `check_triangulated_polygon()`.
  polygon,
  /// walks the minimum spanning tree of the dual (arc weight: change of dihedral angle between the poses),
  /// every face placed as an exact triangle from its parent's copy of the hinge; each vertex takes the first
  /// position the walk gives it. \f$ \Theta(n) \f$ per frame.
  tree,
  /// the same walk, each vertex at the mean of the copies of its incident faces (the paper's averaging with one
  /// candidate per incident face). \f$ \Theta(n) \f$ per frame.
  average,
  /// the paper's algorithm: a vertex placed across a tree arc gets one candidate for every pair of candidates
  /// of the hinge's two endpoints, and ends at the mean of all its candidates. Exponential in the worst case;
  /// the number of candidates is bounded by `Isometric_morph::Options::candidate_budget`.
  exponential,
  /// beyond the paper: every face gets a target triangle from the shape-space point (the interpolated lengths
  /// and normal, its in-plane orientation from the tree walk), and the vertex positions are the least-squares
  /// fit of all faces' edge vectors at once. The system matrix depends on the mesh only: it is factored once
  /// (sparse Cholesky), and a frame costs the walk and one back-substitution.
  least_squares,
  /// beyond the paper, the default for meshes that are not triangulated polygons. Where the walk's copies fit
  /// together exactly (the shape-space line is realised: a triangulated polygon, a rigid motion, a folding;
  /// tested once, at setup) it is `least_squares`, and exact. Elsewhere every face gets its own target: its
  /// shape interpolated linearly between its source and target shapes, turned by its own rotation from source
  /// to target interpolated by slerp in the world. These targets do not drift along a tree, so neighbours agree
  /// to first order; their least-squares fit (one back-substitution) is the start. Local and global steps then
  /// lower \f$ E = \sum_f \sum_{ij \in f} |x_j - x_i - R_f e_{ij}|^2 \f$ over positions \f$ x \f$ and face
  /// rotations \f$ R_f \f$, \f$ e_{ij} \f$ the edges of the face's target: the local step fits each
  /// \f$ R_f \f$ to the current positions (in closed form), the global step refits the positions (the same
  /// factorization). It stops when \f$ E \f$ drops by less than a relative tolerance, or after an iteration
  /// budget (`Isometric_morph::Options`).
  refined,
  /// `polygon` when the input is a triangulated polygon (`is_triangulated_polygon()`), `refined` otherwise.
  automatic
};

/*!
\ingroup PkgIsometricMorphingRef

returns the name of `method` as the command-line tool spells it ("polygon", "tree", "average", "exponential",
"least-squares", "refined", "auto").
*/
inline const char* method_name(Reconstruction_method method)
{
  switch(method) {
  case Reconstruction_method::polygon: return "polygon";
  case Reconstruction_method::tree: return "tree";
  case Reconstruction_method::average: return "average";
  case Reconstruction_method::exponential: return "exponential";
  case Reconstruction_method::least_squares: return "least-squares";
  case Reconstruction_method::refined: return "refined";
  case Reconstruction_method::automatic: return "auto";
  }
  return "unknown";
}

/*!
\ingroup PkgIsometricMorphingRef

writes the name of `method` to `out`.
*/
inline std::ostream& operator<<(std::ostream& out, Reconstruction_method method) { return out << method_name(method); }

/*!
\ingroup PkgIsometricMorphingRef

returns the method named `name` (as `method_name()` spells it), or an empty optional.
*/
inline std::optional<Reconstruction_method> method_from_name(const std::string& name)
{
  for(Reconstruction_method m : {Reconstruction_method::polygon, Reconstruction_method::tree,
                                 Reconstruction_method::average, Reconstruction_method::exponential,
                                 Reconstruction_method::least_squares, Reconstruction_method::refined,
                                 Reconstruction_method::automatic})
    if(name == method_name(m))
      return m;
  return std::nullopt;
}

/*!
\ingroup PkgIsometricMorphingRef

is thrown by the exponential method when the candidate positions would exceed the budget.
*/
class Candidate_budget_exceeded : public std::runtime_error
{
public:
  /// constructs the exception with its message.
  explicit Candidate_budget_exceeded(const std::string& message) : std::runtime_error(message) {}
};

/*!
\ingroup PkgIsometricMorphingRef

The morph between two poses of one triangle mesh along the straight line of the shape space of
Bose, O'Rourke, Shu and Wuhrer: edge lengths interpolate linearly, face normals by spherical linear
interpolation (`Direction_interpolation`), and `pose_at()` turns the interpolated point back into a mesh.

The constructor does all the per-pair work once: validation, the connected components, the spanning tree of
the dual of each, both shape-space points, and the packed walk with the interpolation constants of every face.
Each frame then costs one walk, \f$ \Theta(n) \f$ for all methods but `Reconstruction_method::exponential`,
and `pose_at()` is `const` and safe to call from several threads at once.

Each connected component has its own root face, canonical frame and interpolated rigid motion
(`Rigid_motion_interpolation`), so components move independently; frame 0 is the source, frame 1 the target,
and a pair that differs by a rigid motion (per component) morphs rigidly.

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
    Reconstruction_method method = Reconstruction_method::automatic;
    /// the root face of its connected component; the null face means the default: the first face of
    /// `faces(mesh)` for the polygon method, a central face of each component's tree for the others.
    face_descriptor root_face = Graph_traits::null_face();
    /// the largest number of candidate positions the exponential method may create (over all vertices).
    double candidate_budget = 1e7;
    /// the largest number of local/global iterations of the refined method. Each costs about one frame of the
    /// deformation-gradient baseline and lowers the error further (see the manual's tables); with the default,
    /// a frame costs about two of those.
    std::size_t refinement_iterations = 1;
    /// the refined method stops when an iteration lowers its energy by less than this fraction.
    double refinement_tolerance = 1e-3;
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
  \param options the reconstruction method, the root face and the candidate budget
  \param np optional named parameters: `geom_traits` (an instance of `GeomTraits`)
  \throws Invalid_input when the input does not suit the method (see `check_triangulated_polygon()`,
  `check_triangle_mesh()`, `check_pose()`)
  \throws Candidate_budget_exceeded when the exponential method needs more candidates than the budget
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
  \param options the reconstruction method, the root face and the candidate budget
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
  \throws Invalid_input if `t` is not finite, or if extrapolation makes an edge length non-positive or the three
  lengths of a face violate the triangle inequality
  */
  template <class OutputPointMap>
  void pose_at(double t, OutputPointMap output) const
  {
    const std::vector<Vector3>& positions = canonical_positions(t);
    std::vector<Canonical_frame> frames;
    for(const Rigid_motion_interpolation& motion : m_motions) frames.push_back(motion.at(t));
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
      put(output, m_vertices[i],
          internal::to_point_3(frames[m_vertex_component[i]].to_world(positions[i]), m_gt));
  }
  /// @}

  /// \name Access
  /// @{

  /// returns the mesh.
  const TriangleMesh& mesh() const { return m_mesh; }
  /// returns the reconstruction method in use (never `Reconstruction_method::automatic`).
  Reconstruction_method method() const { return m_method; }
  /// returns the number of connected components.
  std::size_t number_of_components() const { return m_trees.size(); }
  /// returns the root face of component `i`.
  face_descriptor root_face(std::size_t i = 0) const { return m_trees[i].root; }
  /// returns the dual tree of component `i` that the reconstruction walks.
  const Dual_tree<TriangleMesh>& dual_tree(std::size_t i = 0) const { return m_trees[i]; }
  /// returns whether the dual arc of the interior edge `e` belongs to the spanning trees.
  bool is_tree_edge(edge_descriptor e) const { return m_is_tree_edge[m_indices(e)]; }
  /// returns the shape-space point of the source pose.
  const Point& source_point() const { return *m_source; }
  /// returns the shape-space point of the target pose.
  const Point& target_point() const { return *m_target; }
  /// returns whether the frames come from the exact walk: always for the polygon method; for the refined
  /// method, when the walk's copies were found to fit together exactly at setup (the shape-space line is
  /// realised), so that no iteration is needed.
  bool uses_exact_walk() const { return m_method == Reconstruction_method::polygon || m_walk_closes; }
  /// returns how many times a sparse matrix was factored (once for the least-squares and refined methods,
  /// whatever the number of frames; 0 for the others).
  std::size_t number_of_factorizations() const { return m_edge_fit ? m_edge_fit->number_of_factorizations() : 0; }
  /// returns the number of candidate positions of `v` in the exponential method (1 for the other methods).
  std::size_t number_of_candidates(vertex_descriptor v) const
  {
    return m_candidate_count.empty() ? 1 : m_candidate_count[m_indices(v)];
  }
  /// returns the interpolated length of `e` at time `t`.
  double interpolated_length(edge_descriptor e, double t) const
  {
    return interpolate_length(m_source->length(e), m_target->length(e), t);
  }
  /// returns the interpolated unit normal of `f` at time `t`, in the canonical frame of its component.
  Eigen::Vector3d interpolated_normal(face_descriptor f, double t) const
  {
    const std::uint32_t step = m_step_of_face[m_indices.face_index(f)];
    return step == no_step ? Vector3::UnitZ() : m_steps[step].normal.at(t);
  }
  /// @}

private:
  static constexpr std::uint32_t no_step = std::numeric_limits<std::uint32_t>::max();

  // The root face (a, b, c) of a component, placed in its canonical frame.
  struct Root_placement
  {
    std::uint32_t a, b, c;
    double ab[2], ac[2], bc[2];  // lengths in the source and the target
  };

  // Where the walk puts the third vertex c of a face entered across the hinge (u, v) from its parent
  // (v, u, o), in traversal order. 32-bit indices: the walk streams through memory once per frame, and its
  // size sets the speed.
  struct Walk_step
  {
    std::uint32_t u, v, c, o;
    double uv[2], uc[2], vc[2];  // |uv|, |uc| and |vc| in the source and the target
    Direction_interpolation normal;
  };

  // Tree and average: the copies of each face's corners are slots 3k, 3k+1, 3k+2 (k: roots first, then the
  // steps); a step reads its parent's slots of u, v, o.
  struct Copy_step
  {
    std::uint32_t u, v, o;
  };

  // Exponential: the candidates of vertex x are candidates[first[x] .. first[x] + count[x]); a step combines the
  // u_count first candidates of u with the v_count first of v into u_count * v_count new candidates of c.
  struct Candidate_step
  {
    std::size_t u_first, u_count, v_first, v_count, c_first, o_first;
  };

  // A face of the refined method where the walk does not close (see rotated_face_targets()): its rotation from
  // source to target and its source plane's frame (u, v), in the world.
  struct Face_turn
  {
    Vector3 axis;
    double angle;  // in [0, pi]
    Vector3 u, v;
  };

  // The edges j -> j+1 of a face in 2D, in the frame (u, v) of its source plane: in the source, and in the
  // target turned back by the face's rotation. The local step reads these only: they are kept apart, small.
  struct Face_shape
  {
    Eigen::Vector2d source[3], target[3];
    Eigen::Vector2d at(std::size_t j, double t) const { return (1 - t) * source[j] + t * target[j]; }
  };

  // Dual arcs of the spanning trees (a default-constructible predicate, as boost::filtered_graph needs).
  struct In_tree
  {
    const Isometric_morph* morph = nullptr;
    bool operator()(edge_descriptor e) const { return morph->m_is_tree_edge[morph->m_indices(e)]; }
  };

  template <class SourcePointMap, class TargetPointMap>
  void initialize(SourcePointMap source_points, TargetPointMap target_points, const Options& options)
  {
    if(faces(m_mesh).empty())
      throw Invalid_input("the mesh has no faces");
    if(vertices(m_mesh).size() >= std::size_t(no_step) || faces(m_mesh).size() >= std::size_t(no_step))
      throw Invalid_input("the mesh has more than 2^32 - 2 vertices or faces");
    m_method = options.method;
    if(m_method == Reconstruction_method::automatic)
      m_method = is_triangulated_polygon(m_mesh) ? Reconstruction_method::polygon : Reconstruction_method::refined;
    if(m_method == Reconstruction_method::polygon) {
      check_triangulated_polygon(m_mesh, source_points, target_points, m_gt);
    } else {
      check_triangle_mesh(m_mesh);
      check_pose(m_mesh, source_points, m_gt, "source");
      check_pose(m_mesh, target_points, m_gt, "target");
    }
    m_vertices.assign(vertices(m_mesh).begin(), vertices(m_mesh).end());

    find_trees(source_points, target_points, options.root_face);
    std::vector<face_descriptor> roots;
    for(const auto& tree : m_trees) roots.push_back(tree.root);
    auto component_of = [&](face_descriptor f) { return std::size_t(m_face_component[m_indices.face_index(f)]); };
    m_source.emplace(m_mesh, source_points, roots, component_of, m_gt);
    m_target.emplace(m_mesh, target_points, roots, component_of, m_gt);
    m_motions.clear();
    for(std::size_t i = 0; i < roots.size(); ++i)
      m_motions.emplace_back(m_source->canonical_frame(i), m_target->canonical_frame(i));
    m_refinement_iterations = options.refinement_iterations;
    m_refinement_tolerance = options.refinement_tolerance;
    build_walk(source_points);
    if(m_method != Reconstruction_method::polygon && m_method != Reconstruction_method::exponential)
      build_copy_walk();
    if(m_method == Reconstruction_method::least_squares || m_method == Reconstruction_method::refined)
      build_edge_fit();
    if(m_method == Reconstruction_method::refined) {
      m_walk_closes = walk_closes();
      if(!m_walk_closes) build_face_rotations(source_points, target_points);
    }
    if(m_method == Reconstruction_method::exponential)
      build_candidate_walk(options.candidate_budget);
  }

  // Components, the spanning tree of the dual of each (the whole dual for a polygon, else the minimum
  // spanning forest for the change of dihedral angle), and each component's root and traversal.
  template <class SourcePointMap, class TargetPointMap>
  void find_trees(SourcePointMap source_points, TargetPointMap target_points, face_descriptor chosen_root)
  {
    auto components = get(CGAL::dynamic_face_property_t<std::size_t>(), m_mesh);
    const std::size_t number_of_components = CGAL::Polygon_mesh_processing::connected_components(
      m_mesh, components, CGAL::parameters::face_index_map(m_indices.face_index_map()));
    m_face_component.assign(faces(m_mesh).size(), 0);
    std::vector<face_descriptor> first_face(number_of_components, Graph_traits::null_face());
    for(face_descriptor f : faces(m_mesh)) {
      const std::size_t c = get(components, f);
      m_face_component[m_indices.face_index(f)] = std::uint32_t(c);
      if(first_face[c] == Graph_traits::null_face()) first_face[c] = f;
    }
    m_vertex_component.assign(m_vertices.size(), 0);
    for(face_descriptor f : faces(m_mesh))
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, m_mesh), m_mesh))
        m_vertex_component[m_indices(v)] = m_face_component[m_indices.face_index(f)];

    if(m_method == Reconstruction_method::polygon) {
      m_is_tree_edge.assign(edges(m_mesh).size(), false);
      for(edge_descriptor e : edges(m_mesh)) m_is_tree_edge[m_indices(e)] = !CGAL::is_border(e, m_mesh);
    } else {
      // Arc weight: how much the dihedral angle at the edge changes between the poses (wrapped to [0, pi]),
      // rounded to 1e-9 rad. Changes equal but for rounding (flat regions, equal folds) would otherwise be
      // ordered by their rounding errors, which change when the input is scaled or moved, and with them the
      // tree, its root and the morph; rounded, they tie, and ties are broken by the edge index.
      auto weight = [&](edge_descriptor e) {
        const double change = std::abs(std::remainder(signed_dihedral_angle(m_mesh, target_points, e, m_gt) -
                                                         signed_dihedral_angle(m_mesh, source_points, e, m_gt),
                                                       2 * M_PI));
        return std::round(change * 1e9) * 1e-9;
      };
      m_is_tree_edge = minimum_spanning_dual_forest(m_mesh, m_indices.face_index_map(),
                                                    m_indices.edge_index_map(), weight);
    }
    const In_tree in_tree{this};

    m_trees.clear();
    for(std::size_t c = 0; c < number_of_components; ++c) {
      face_descriptor root = first_face[c];
      if(chosen_root != Graph_traits::null_face() && m_face_component[m_indices.face_index(chosen_root)] == c)
        root = chosen_root;
      else if(m_method != Reconstruction_method::polygon)
        root = central_dual_face(m_mesh, root, m_indices.face_index_map(), in_tree);
      m_trees.push_back(breadth_first_dual_tree(m_mesh, root, m_indices.face_index_map(), in_tree));
    }
  }

  // Packs the walk: each component's root, then for every arc the vertices it joins, its lengths and the
  // normal path of the face it enters (hinge for the antipodal rule: the hinge edge in the source's canonical
  // frame of the component).
  template <class SourcePointMap>
  void build_walk(SourcePointMap source_points)
  {
    auto lengths = [&](halfedge_descriptor h, double (&l)[2]) {
      l[0] = m_source->length(edge(h, m_mesh));
      l[1] = m_target->length(edge(h, m_mesh));
    };
    auto index = [&](vertex_descriptor v) { return std::uint32_t(m_indices(v)); };

    m_root_placements.clear();
    m_steps.clear();
    m_step_of_face.assign(faces(m_mesh).size(), no_step);
    for(std::size_t component = 0; component < m_trees.size(); ++component) {
      const Dual_tree<TriangleMesh>& tree = m_trees[component];
      const Canonical_frame& frame = m_source->canonical_frame(component);
      auto source_canonical = [&](vertex_descriptor v) {
        return frame.to_canonical(internal::to_vector3(get(source_points, v), m_gt));
      };

      const halfedge_descriptor h = halfedge(tree.root, m_mesh);
      Root_placement root;
      root.a = index(source(h, m_mesh));
      root.b = index(target(h, m_mesh));
      root.c = index(target(next(h, m_mesh), m_mesh));
      lengths(h, root.ab);
      lengths(prev(h, m_mesh), root.ac);
      lengths(next(h, m_mesh), root.bc);
      m_root_placements.push_back(root);

      for(const auto& arc : tree.arcs) {
        const halfedge_descriptor hinge = arc.hinge;
        Walk_step step;
        step.u = index(source(hinge, m_mesh));
        step.v = index(target(hinge, m_mesh));
        step.c = index(target(next(hinge, m_mesh), m_mesh));
        step.o = index(target(next(opposite(hinge, m_mesh), m_mesh), m_mesh));
        lengths(hinge, step.uv);
        lengths(prev(hinge, m_mesh), step.uc);
        lengths(next(hinge, m_mesh), step.vc);
        step.normal = Direction_interpolation(
          m_source->normal_vector(arc.child), m_target->normal_vector(arc.child),
          source_canonical(target(hinge, m_mesh)) - source_canonical(source(hinge, m_mesh)));
        m_step_of_face[m_indices.face_index(arc.child)] = std::uint32_t(m_steps.size());
        m_steps.push_back(step);
      }
    }
  }

  void build_copy_walk()
  {
    // slot_of[face order k][corner] = vertex; find a parent's corner of a vertex by looking at its 3 slots.
    const std::size_t roots = m_root_placements.size();
    m_slot_vertex.assign(3 * (roots + m_steps.size()), 0);
    std::vector<std::uint32_t> order_of_face(faces(m_mesh).size(), 0);
    for(std::size_t i = 0; i < roots; ++i) {
      const Root_placement& r = m_root_placements[i];
      m_slot_vertex[3 * i] = r.a;
      m_slot_vertex[3 * i + 1] = r.b;
      m_slot_vertex[3 * i + 2] = r.c;
      order_of_face[m_indices.face_index(m_trees[i].root)] = std::uint32_t(i);
    }
    std::size_t k = roots;
    for(const auto& tree : m_trees)
      for(const auto& arc : tree.arcs) order_of_face[m_indices.face_index(arc.child)] = std::uint32_t(k++);

    m_copy_steps.clear();
    k = roots;
    for(const auto& tree : m_trees)
      for(const auto& arc : tree.arcs) {
        const Walk_step& s = m_steps[k - roots];
        m_slot_vertex[3 * k] = s.u;
        m_slot_vertex[3 * k + 1] = s.v;
        m_slot_vertex[3 * k + 2] = s.c;
        const std::uint32_t parent = order_of_face[m_indices.face_index(face(opposite(arc.hinge, m_mesh), m_mesh))];
        auto slot = [&](std::uint32_t vertex) {
          for(std::uint32_t j = 0; j < 3; ++j)
            if(m_slot_vertex[3 * parent + j] == vertex) return 3 * parent + j;
          CGAL_assertion(false);
          return 3 * parent;
        };
        m_copy_steps.push_back({slot(s.u), slot(s.v), slot(s.o)});
        ++k;
      }
    m_copies_per_vertex.assign(m_vertices.size(), 0);
    m_first_slot.assign(m_vertices.size(), 0);
    for(std::uint32_t slot = 0; slot < m_slot_vertex.size(); ++slot)
      if(m_copies_per_vertex[m_slot_vertex[slot]]++ == 0) m_first_slot[m_slot_vertex[slot]] = slot;
  }

  // The three directed edges of every face, in the order of faces(mesh) (which keeps the fit's memory accesses
  // as local as the mesh's own order), and one pinned vertex per component (its root's first vertex, at the
  // origin of the canonical frame): factored once. The walk's copies reach their face's edges through
  // m_slot_edge.
  void build_edge_fit()
  {
    m_face_vertex.clear();
    for(face_descriptor f : faces(m_mesh))
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, m_mesh), m_mesh))
        m_face_vertex.push_back(std::uint32_t(m_indices(v)));
    std::vector<internal::Edge_vector_fit::Edge> fit_edges;
    fit_edges.reserve(m_face_vertex.size());
    for(std::size_t corner = 0; corner < m_face_vertex.size(); corner += 3)
      for(std::size_t j = 0; j < 3; ++j)
        fit_edges.push_back({m_face_vertex[corner + j], m_face_vertex[corner + (j + 1) % 3]});
    std::vector<std::uint32_t> pinned;
    for(const Root_placement& r : m_root_placements) pinned.push_back(r.a);
    m_edge_fit.emplace(m_vertices.size(), fit_edges, pinned);

    // A copy's corners follow its face's cycle from another start: find it.
    std::vector<face_descriptor> face_of_copy;
    for(const auto& tree : m_trees) face_of_copy.push_back(tree.root);
    for(const auto& tree : m_trees)
      for(const auto& arc : tree.arcs) face_of_copy.push_back(arc.child);
    m_slot_edge.assign(m_slot_vertex.size(), 0);
    for(std::size_t k = 0; k < face_of_copy.size(); ++k) {
      const std::size_t first = 3 * m_indices.face_index(face_of_copy[k]);
      std::size_t shift = 0;
      while(m_face_vertex[first + shift] != m_slot_vertex[3 * k]) ++shift;
      for(std::size_t j = 0; j < 3; ++j) m_slot_edge[3 * k + j] = std::uint32_t(first + (j + shift) % 3);
    }
  }

  // The refined method's per-face data, in the order of faces(mesh): the face's rotation from source to target in the world
  // (its normal onto the target normal, then the best turn about it), as an axis and an angle, and its corners
  // about their centroid in the source's canonical frame, in the source and in the target turned back.
  template <class SourcePointMap, class TargetPointMap>
  void build_face_rotations(SourcePointMap source_points, TargetPointMap target_points)
  {
    m_face_turns.resize(m_face_vertex.size() / 3);
    m_face_shapes.resize(m_face_turns.size());
    for(std::size_t face = 0; face < m_face_turns.size(); ++face) {
      const std::uint32_t* corner = &m_face_vertex[3 * face];
      Vector3 s[3], g[3];  // world coordinates about the centroids
      for(std::size_t j = 0; j < 3; ++j) {
        s[j] = internal::to_vector3(get(source_points, m_vertices[corner[j]]), m_gt);
        g[j] = internal::to_vector3(get(target_points, m_vertices[corner[j]]), m_gt);
      }
      const Vector3 source_centroid = (s[0] + s[1] + s[2]) / 3, target_centroid = (g[0] + g[1] + g[2]) / 3;
      for(std::size_t j = 0; j < 3; ++j) {
        s[j] -= source_centroid;
        g[j] -= target_centroid;
      }
      const Vector3 target_normal = g[0].cross(g[1]).normalized();
      const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(s[0].cross(s[1]), target_normal);
      double cosine = 0, sine = 0;  // of the best turn about the target normal (2D Procrustes)
      for(std::size_t j = 0; j < 3; ++j) {
        const Vector3 tilted = tilt * s[j];
        cosine += tilted.dot(g[j]);
        sine += target_normal.dot(tilted.cross(g[j]));
      }
      const Eigen::Quaterniond rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(sine, cosine), target_normal)) * tilt;

      Face_turn& turn = m_face_turns[face];
      const Eigen::AngleAxisd axis_angle(rotation);
      turn.axis = axis_angle.axis();
      turn.angle = axis_angle.angle();
      const Vector3 u = (s[1] - s[0]).normalized(), v = s[0].cross(s[1]).normalized().cross(u);
      turn.u = u;
      turn.v = v;
      const Eigen::Quaterniond back = rotation.conjugate();
      Face_shape& shape = m_face_shapes[face];
      for(std::size_t j = 0; j < 3; ++j) {
        const Vector3 source_edge = s[(j + 1) % 3] - s[j], target_edge = back * (g[(j + 1) % 3] - g[j]);
        shape.source[j] = Eigen::Vector2d(source_edge.dot(u), source_edge.dot(v));
        shape.target[j] = Eigen::Vector2d(target_edge.dot(u), target_edge.dot(v));
      }
    }
  }

  // The refined method's start where the walk does not close, in the style of a deformation-gradient
  // interpolation: every face on its own, its shape interpolated linearly between its source and (turned back)
  // target shapes, turned by its own rotation interpolated in the world (the angle linearly about a fixed
  // axis, which is slerp), taken to the component's canonical frame at t. Unlike the walk's copies these do
  // not drift along the tree: neighbouring faces turn alike, so their targets agree to first order. Writes the
  // target edge vectors, three per face in the order of faces(mesh).
  void rotated_face_targets(double t, std::vector<Vector3>& targets) const
  {
    targets.resize(m_face_vertex.size());
    // From the world to each component's canonical frame at t.
    thread_local std::vector<Eigen::Matrix3d> to_canonical;
    to_canonical.clear();
    for(const Rigid_motion_interpolation& motion : m_motions) to_canonical.push_back(motion.at(t).rotation);
    for(std::size_t face = 0; face < m_face_turns.size(); ++face) {
      const Face_turn& turn = m_face_turns[face];
      const Eigen::Matrix3d& frame = to_canonical[m_vertex_component[m_face_vertex[3 * face]]];
      // Rodrigues' formula: x turned by the angle t * angle about the axis.
      const double cosine = std::cos(t * turn.angle), sine = std::sin(t * turn.angle);
      auto turned = [&](const Vector3& x) {
        return Vector3(frame * (cosine * x + sine * turn.axis.cross(x) + (1 - cosine) * turn.axis.dot(x) * turn.axis));
      };
      const Vector3 u = turned(turn.u), v = turned(turn.v);
      for(std::size_t j = 0; j < 3; ++j) {
        const Eigen::Vector2d a = m_face_shapes[face].at(j, t);
        targets[3 * face + j] = a.x() * u + a.y() * v;
      }
    }
  }

  void build_candidate_walk(double budget)
  {
    std::vector<std::size_t> count(m_vertices.size(), 0);
    double total = 0;
    for(const Root_placement& r : m_root_placements) {
      count[r.a] = count[r.b] = count[r.c] = 1;
      total += 3;
    }
    std::vector<std::size_t> c_before(m_steps.size());
    for(std::size_t i = 0; i < m_steps.size(); ++i) {
      const Walk_step& s = m_steps[i];
      const double added = double(count[s.u]) * double(count[s.v]);
      total += added;
      if(total > budget) {
        std::ostringstream why;
        why << "the exponential method needs more than its budget of " << budget
            << " candidate positions on this mesh (" << m_steps.size() << " tree arcs); raise the budget, or "
            << "use the tree or average method";
        throw Candidate_budget_exceeded(why.str());
      }
      c_before[i] = count[s.c];
      count[s.c] += std::size_t(added);
    }
    std::vector<std::size_t> first(m_vertices.size(), 0);
    std::size_t offset = 0;
    for(std::size_t x = 0; x < m_vertices.size(); ++x) {
      first[x] = offset;
      offset += count[x];
    }
    m_candidate_first = first;
    m_candidate_count = count;
    // Replay the counts to know how many candidates u and v have when each arc is crossed.
    std::vector<std::size_t> now(m_vertices.size(), 0);
    for(const Root_placement& r : m_root_placements) now[r.a] = now[r.b] = now[r.c] = 1;
    m_candidate_steps.clear();
    for(std::size_t i = 0; i < m_steps.size(); ++i) {
      const Walk_step& s = m_steps[i];
      m_candidate_steps.push_back({first[s.u], now[s.u], first[s.v], now[s.v], first[s.c] + c_before[i], first[s.o]});
      now[s.c] += now[s.u] * now[s.v];
    }
  }

  static double length_at(const double (&l)[2], double t)
  {
    const double length = interpolate_length(l[0], l[1], t);
    if(!(length > 0))
      throw Invalid_input("at t = " + std::to_string(t) + " an interpolated edge length is not positive");
    return length;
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

  static void place_root(const Root_placement& r, double t, Vector3& a, Vector3& b, Vector3& c)
  {
    const double ab = length_at(r.ab, t), ac = length_at(r.ac, t), bc = length_at(r.bc, t);
    if(t < 0 || t > 1) check_extrapolated_triangle(ab, ac, bc, t);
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
  // projected onto the plane orthogonal to the hinge. `o` is the parent's third vertex.
  template <Hinge hinge>
  static Vector3 place(const Walk_step& s, const Vector3& pu, const Vector3& pv, const Vector3& po, double t)
  {
    const double uc = length_at(s.uc, t), vc = length_at(s.vc, t);
    if(t < 0 || t > 1) check_extrapolated_triangle(length_at(s.uv, t), uc, vc, t);
    double uv = 0;
    if constexpr(hinge == Hinge::interpolated) {
      uv = length_at(s.uv, t);
    } else {
      uv = (pv - pu).norm();
      if(!(uv > 0)) uv = length_at(s.uv, t);  // two candidates at one point (d is fixed below)
    }
    const double inverse_uv = 1.0 / uv;
    const double along = 0.5 * (uv * uv + uc * uc - vc * vc) * inverse_uv;
    const double across = 2 * triangle_area(uv, uc, vc) * inverse_uv;
    const Vector3 n = s.normal.at(t);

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

  // Positions of every vertex in the canonical frame of its component, in a buffer of the calling thread
  // that is reused from frame to frame (no page faults on large meshes).
  const std::vector<Vector3>& canonical_positions(double t) const
  {
    if(!std::isfinite(t))
      throw Invalid_input("the time of a frame must be a finite number");
    thread_local std::vector<Vector3> p;
    p.assign(m_vertices.size(), Vector3::Zero());
    switch(m_method) {
    case Reconstruction_method::polygon: vertex_walk(t, p); break;
    case Reconstruction_method::exponential: candidate_walk(t, p); break;
    case Reconstruction_method::least_squares:
    case Reconstruction_method::refined: fit_walk(t, p); break;
    default: copy_walk(t, p);
    }
    return p;
  }

  // Polygon: every vertex is placed once, uniquely.
  void vertex_walk(double t, std::vector<Vector3>& p) const
  {
    for(const Root_placement& r : m_root_placements) place_root(r, t, p[r.a], p[r.b], p[r.c]);
    for(const Walk_step& s : m_steps) p[s.c] = place<Hinge::interpolated>(s, p[s.u], p[s.v], p[s.o], t);
  }

  // Every face an exact triangle placed from its parent's copy of the hinge: the copies of all corners.
  const std::vector<Vector3>& face_copies(double t) const
  {
    thread_local std::vector<Vector3> copy;
    copy.resize(m_slot_vertex.size());
    for(std::size_t i = 0; i < m_root_placements.size(); ++i)
      place_root(m_root_placements[i], t, copy[3 * i], copy[3 * i + 1], copy[3 * i + 2]);
    std::size_t k = 3 * m_root_placements.size();
    for(std::size_t i = 0; i < m_steps.size(); ++i, k += 3) {
      const Copy_step& c = m_copy_steps[i];
      copy[k] = copy[c.u];
      copy[k + 1] = copy[c.v];
      copy[k + 2] = place<Hinge::interpolated>(m_steps[i], copy[c.u], copy[c.v], copy[c.o], t);
    }
    return copy;
  }

  // Tree: each vertex at its first copy; average: at the mean of its copies.
  void copy_walk(double t, std::vector<Vector3>& p) const
  {
    const std::vector<Vector3>& copy = face_copies(t);
    if(m_method == Reconstruction_method::tree) {
      for(std::size_t x = 0; x < p.size(); ++x) p[x] = copy[m_first_slot[x]];
    } else {
      for(std::size_t slot = 0; slot < copy.size(); ++slot) p[m_slot_vertex[slot]] += copy[slot];
      for(std::size_t x = 0; x < p.size(); ++x) p[x] /= double(m_copies_per_vertex[x]);
    }
  }

  // Least squares: the positions that fit the edge vectors of all face copies; refined: then local/global
  // iterations on the energy documented with Reconstruction_method::refined.
  void fit_walk(double t, std::vector<Vector3>& p) const
  {
    thread_local std::vector<Vector3> targets;
    if(m_method == Reconstruction_method::least_squares || m_walk_closes) {
      fit_copies(face_copies(t), targets, p);
      return;
    }
    rotated_face_targets(t, targets);
    for(const Root_placement& r : m_root_placements) p[r.a] = Vector3::Zero();  // the pinned vertices
    m_edge_fit->fit(targets, p);

    // Local/global iterations x <- G(x), sped up by Anderson acceleration (Peng, Deng, Zhang, Liu 2018,
    // "Anderson acceleration for geometry optimization and physics simulation"): the next x combines the last
    // few G(x) so as to cancel their residuals G(x) - x. An accelerated x whose energy is higher than the last
    // one is replaced by the plain G(x), and the history restarts: the energy never increases.
    const Eigen::Index size = Eigen::Index(3 * p.size());
    auto flat = [size](std::vector<Vector3>& v) { return Eigen::Map<Eigen::VectorXd>(v[0].data(), size); };
    constexpr Eigen::Index history = 5;
    thread_local std::vector<Vector3> plain;  // G(x)
    thread_local Eigen::MatrixXd residual_changes, image_changes;
    thread_local Eigen::VectorXd previous_residual, previous_image;
    residual_changes.resize(size, history);
    image_changes.resize(size, history);
    Eigen::Index stored = 0, column = 0;
    bool accelerated = false, have_previous = false;
    double previous_energy = std::numeric_limits<double>::infinity();
    for(std::size_t iteration = 0; iteration < m_refinement_iterations; ++iteration) {
      double energy = local_step(t, p, targets);
      if(accelerated && energy > previous_energy) {
        p = plain;
        stored = 0;
        have_previous = false;
        energy = local_step(t, p, targets);
      }
      if(iteration > 0 && previous_energy - energy <= m_refinement_tolerance * previous_energy)
        break;
      previous_energy = energy;

      // No acceleration now or later (the last iterations): the plain step, in place.
      const std::size_t left = m_refinement_iterations - iteration - 1;
      if(left == 0 || (left == 1 && !have_previous)) {
        m_edge_fit->fit(targets, p);
        accelerated = false;
        continue;
      }
      plain = p;
      m_edge_fit->fit(targets, plain);
      const Eigen::VectorXd image = flat(plain), residual = image - flat(p);
      if(residual.norm() <= 1e-14 * (image.norm() + 1e-300)) {
        p = plain;
        break;
      }
      if(have_previous) {
        residual_changes.col(column) = residual - previous_residual;
        image_changes.col(column) = image - previous_image;
        column = (column + 1) % history;
        stored = std::min(stored + 1, history);
      }
      previous_residual = residual;
      previous_image = image;
      have_previous = true;
      // The last iteration takes the plain G(x): an accelerated x would go out unchecked.
      accelerated = stored > 0 && iteration + 1 < m_refinement_iterations;
      if(accelerated) {
        const Eigen::VectorXd gamma =
          residual_changes.leftCols(stored).completeOrthogonalDecomposition().solve(residual);
        flat(p) = image - image_changes.leftCols(stored) * gamma;
      } else {
        p = plain;
      }
    }
  }

  // The positions p that best fit the edge vectors of the face copies (written into `targets`, by face).
  void fit_copies(const std::vector<Vector3>& copy, std::vector<Vector3>& targets, std::vector<Vector3>& p) const
  {
    targets.resize(copy.size());
    for(std::size_t slot = 0; slot < copy.size(); slot += 3)
      for(std::size_t j = 0; j < 3; ++j) targets[m_slot_edge[slot + j]] = copy[slot + (j + 1) % 3] - copy[slot + j];
    for(const Root_placement& r : m_root_placements) p[r.a] = Vector3::Zero();  // the pinned vertices
    m_edge_fit->fit(targets, p);
  }

  // Whether the walk's copies fit together to rounding inside the interval (tried at three times): the line of
  // the shape space is then realised (a triangulated polygon, an isometric path such as a rigid motion or a
  // folding) and the least-squares fit of the copies is its exact reconstruction.
  bool walk_closes() const
  {
    std::vector<Vector3> p(m_vertices.size(), Vector3::Zero()), targets;
    for(const double t : {0.25, 0.5, 0.75}) {
      fit_copies(face_copies(t), targets, p);
      double misfit = 0, size = 0;
      for(std::size_t slot = 0; slot < targets.size(); slot += 3)
        for(std::size_t j = 0; j < 3; ++j) {
          const Vector3 edge = p[m_face_vertex[slot + (j + 1) % 3]] - p[m_face_vertex[slot + j]];
          misfit += (edge - targets[slot + j]).squaredNorm();
          size += targets[slot + j].squaredNorm();
        }
      if(!(misfit <= 1e-24 * size))
        return false;
    }
    return true;
  }

  // The local step of the refined method at positions p: turns each face's rest triangle at time t (its edges
  // in 2D, in a frame of its plane) to the rotation that fits the current triangle best, writes the turned
  // edges into `targets` and returns the energy E for them. The best rotation of a triangle's edges onto
  // another's takes normal onto normal and then turns about it by the 2D Procrustes angle: in the frames
  // (u, v) of the two planes, a closed form without trigonometry or SVD.
  double local_step(double t, const std::vector<Vector3>& p, std::vector<Vector3>& targets) const
  {
    double energy = 0;
    for(std::size_t slot = 0; slot < targets.size(); slot += 3) {
      const Face_shape& shape = m_face_shapes[slot / 3];
      Eigen::Vector2d rest[3];
      for(std::size_t j = 0; j < 3; ++j) rest[j] = shape.at(j, t);
      Vector3 current[3];
      for(std::size_t j = 0; j < 3; ++j)
        current[j] = p[m_face_vertex[slot + (j + 1) % 3]] - p[m_face_vertex[slot + j]];
      const Vector3 normal = current[0].cross(current[1]);
      const double normal_norm = normal.norm(), u_norm = current[0].norm();
      if(normal_norm > 0 && u_norm > 0) {  // else a degenerate current face keeps its last targets
        // Reciprocals: divisions cost here as much as all the rest of the step.
        const Vector3 u = current[0] * (1 / u_norm), v = normal.cross(u) * (1 / normal_norm);
        double cosine = 0, sine = 0;
        for(std::size_t j = 0; j < 3; ++j) {
          const Eigen::Vector2d& a = rest[j];
          const double bu = current[j].dot(u), bv = current[j].dot(v);
          cosine += a.x() * bu + a.y() * bv;
          sine += a.x() * bv - a.y() * bu;
        }
        const double h = std::sqrt(cosine * cosine + sine * sine);
        if(h > 0) {
          const double inverse = 1 / h;
          cosine *= inverse;
          sine *= inverse;
        } else {
          cosine = 1;
        }
        for(std::size_t j = 0; j < 3; ++j) {
          const Eigen::Vector2d& a = rest[j];
          targets[slot + j] = (cosine * a.x() - sine * a.y()) * u + (sine * a.x() + cosine * a.y()) * v;
        }
      }
      for(std::size_t j = 0; j < 3; ++j) energy += (current[j] - targets[slot + j]).squaredNorm();
    }
    return energy;
  }

  void candidate_walk(double t, std::vector<Vector3>& p) const
  {
    thread_local std::vector<Vector3> candidate;
    candidate.resize(m_candidate_first.empty() ? 0 : m_candidate_first.back() + m_candidate_count.back());
    for(const Root_placement& r : m_root_placements)
      place_root(r, t, candidate[m_candidate_first[r.a]], candidate[m_candidate_first[r.b]],
                 candidate[m_candidate_first[r.c]]);
    for(std::size_t i = 0; i < m_steps.size(); ++i) {
      const Candidate_step& c = m_candidate_steps[i];
      std::size_t out = c.c_first;
      for(std::size_t a = 0; a < c.u_count; ++a)
        for(std::size_t b = 0; b < c.v_count; ++b)
          candidate[out++] = place<Hinge::measured>(m_steps[i], candidate[c.u_first + a],
                                                    candidate[c.v_first + b], candidate[c.o_first], t);
    }
    for(std::size_t x = 0; x < p.size(); ++x) {
      for(std::size_t i = 0; i < m_candidate_count[x]; ++i) p[x] += candidate[m_candidate_first[x] + i];
      p[x] /= double(m_candidate_count[x]);
    }
  }

  const TriangleMesh& m_mesh;
  internal::Mesh_indices<TriangleMesh> m_indices;
  GeomTraits m_gt;
  Reconstruction_method m_method = Reconstruction_method::polygon;
  std::optional<Point> m_source, m_target;
  std::vector<vertex_descriptor> m_vertices;
  std::vector<std::uint32_t> m_face_component, m_vertex_component;  // by dense index
  std::vector<bool> m_is_tree_edge;                                  // by dense edge index
  std::vector<Dual_tree<TriangleMesh> > m_trees;                     // one per component
  std::vector<Rigid_motion_interpolation> m_motions;                 // one per component
  std::vector<Root_placement> m_root_placements;                     // one per component
  std::vector<Walk_step> m_steps;                                    // every tree arc, in traversal order
  std::vector<std::uint32_t> m_step_of_face;                         // by dense face index
  // tree, average, least squares and refined
  std::vector<Copy_step> m_copy_steps;
  std::optional<internal::Edge_vector_fit> m_edge_fit;
  std::size_t m_refinement_iterations = 0;
  double m_refinement_tolerance = 0;
  std::vector<std::uint32_t> m_slot_vertex, m_copies_per_vertex, m_first_slot;
  std::vector<std::uint32_t> m_face_vertex, m_slot_edge;  // least squares, refined: by face; copy edge -> face edge
  bool m_walk_closes = false;                   // refined: the walk's copies fit together exactly
  std::vector<Face_turn> m_face_turns;    // refined where the walk does not close, by slot face
  std::vector<Face_shape> m_face_shapes;  // the same
  // exponential
  std::vector<Candidate_step> m_candidate_steps;
  std::vector<std::size_t> m_candidate_first, m_candidate_count;
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_H
