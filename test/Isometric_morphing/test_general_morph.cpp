// Section 3 of the paper on generated meshes: the dual minimum spanning tree, the tree, average and
// exponential reconstructions, several components, closed meshes, both mesh types.
#define BOOST_TEST_MODULE general_morph
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

using namespace test;

namespace {

typedef IM::Isometric_morph<Surface_mesh> Morph;
const IM::Reconstruction_method general_methods[] = {
  IM::Reconstruction_method::tree, IM::Reconstruction_method::average, IM::Reconstruction_method::exponential,
  IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined};

auto with(IM::Reconstruction_method method)
{
  return IM::parameters::reconstruction_method(method);
}

// Endpoints reproduced and every frame with the interpolated lengths (isometric for isometric pairs).
void check_exact(const Pose_mesh& pm, const Morph& morph, double tolerance)
{
  const Surface_mesh& mesh = pm.mesh;
  const double diagonal = bounding_box_diagonal(mesh, mesh.points());
  morph.pose_at(0.0, pm.frame);
  BOOST_TEST(max_distance(mesh, pm.frame, mesh.points()) < 1e-9 * diagonal, morph.method());
  morph.pose_at(1.0, pm.frame);
  BOOST_TEST(max_distance(mesh, pm.frame, pm.target) < 1e-9 * diagonal, morph.method());
  for(int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    morph.pose_at(t, pm.frame);
    const double error = IM::relative_length_error(mesh, mesh.points(), pm.target, t, pm.frame, Kernel()).max;
    BOOST_TEST(error < tolerance, morph.method() << " at t = " << t << ": max relative length error " << error);
  }
}

IM::Pose_pair two_fold_plate(double a, double b, double c, double d)
{
  return IM::folded_plate(6, 3, {2, 4}, {a, b}, {c, d});
}

// Appends a rigidly moved copy of `pair` (both poses moved differently) as a second component.
IM::Pose_pair with_moved_copy(const IM::Pose_pair& pair)
{
  IM::Pose_pair both = pair;
  const std::size_t n = pair.source.size();
  const Eigen::AngleAxisd turn_source(0.7, Eigen::Vector3d(1, 1, 0).normalized()), turn_target(-2.0, Eigen::Vector3d::UnitZ());
  auto moved = [](const std::array<double, 3>& p, const Eigen::AngleAxisd& turn, double shift) {
    const Eigen::Vector3d q = turn * Eigen::Vector3d(p[0], p[1], p[2]) + Eigen::Vector3d(shift, 0, 0);
    return std::array<double, 3>{q.x(), q.y(), q.z()};
  };
  for(std::size_t i = 0; i < n; ++i) {
    both.source.push_back(moved(pair.source[i], turn_source, 20));
    both.target.push_back(moved(pair.target[i], turn_target, -20));
  }
  for(const auto& f : pair.triangles) both.triangles.push_back({f[0] + n, f[1] + n, f[2] + n});
  return both;
}

} // namespace

BOOST_AUTO_TEST_CASE(folded_plates_morph_isometrically_with_every_method)
{
  for(const IM::Pose_pair& pair : {two_fold_plate(0.5, -1.0, 2.0, 0.3), two_fold_plate(-2.5, 2.8, 1.2, -0.4)}) {
    const Pose_mesh pm(pair);
    BOOST_REQUIRE(!IM::is_triangulated_polygon(pm.mesh));
    for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::average,
                                            IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined}) {
      const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
      check_exact(pm, morph, 1e-9);
      if(method == IM::Reconstruction_method::refined) BOOST_TEST(morph.uses_exact_walk());
    }
  }
  // The exponential method's candidates multiply quickly: a smaller plate (16 faces), all candidates agree.
  const Pose_mesh small(IM::folded_plate(4, 2, {1, 3}, {0.9, -2.0}, {-0.4, 1.5}));
  const Morph exponential(small.mesh, small.mesh.points(), small.target, with(IM::Reconstruction_method::exponential));
  std::size_t candidates = 0;
  for(auto v : vertices(small.mesh)) candidates += exponential.number_of_candidates(v);
  BOOST_TEST(candidates > num_vertices(small.mesh));  // several candidates per vertex, and still exact:
  check_exact(small, exponential, 1e-9);
}

BOOST_AUTO_TEST_CASE(a_tube_whose_dual_is_a_cycle_shears_isometrically)
{
  const Pose_mesh pm(IM::sheared_tube(CGAL_PI / 2, CGAL_PI / 3));
  for(IM::Reconstruction_method method : general_methods) {
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
    BOOST_TEST(morph.dual_tree().arcs.size() == 7u);  // a cycle of 8 faces loses one arc
    check_exact(pm, morph, 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(the_tree_is_a_minimum_spanning_tree_of_the_dihedral_change)
{
  // Folded plate: only the arcs across the fold lines change their dihedral angle, so a minimum spanning tree
  // crosses each fold line exactly once.
  const IM::Pose_pair pair = two_fold_plate(0.5, -1.0, 2.0, 0.3);
  const Pose_mesh pm(pair);
  const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::tree));
  std::size_t crossings = 0, arcs = 0;
  for(auto e : edges(pm.mesh)) {
    if(CGAL::is_border(e, pm.mesh) || !morph.is_tree_edge(e)) continue;
    ++arcs;
    const bool on_fold = std::abs(IM::signed_dihedral_angle(pm.mesh, pm.mesh.points(), e, Kernel())) > 1e-9 ||
                         std::abs(IM::signed_dihedral_angle(pm.mesh, pm.target, e, Kernel())) > 1e-9;
    if(on_fold) ++crossings;
  }
  BOOST_TEST(arcs == num_faces(pm.mesh) - 1);
  BOOST_TEST(crossings == 2u);
}

BOOST_AUTO_TEST_CASE(the_default_root_is_central)
{
  // The tube's tree is a path of 8 faces: a central face is at most 4 arcs from every face.
  const Pose_mesh pm(IM::sheared_tube());
  const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::tree));
  std::size_t depth = 0;
  std::vector<std::size_t> depth_of(num_faces(pm.mesh), 0);
  for(const auto& arc : morph.dual_tree().arcs) {
    const auto parent = face(opposite(arc.hinge, pm.mesh), pm.mesh);
    depth_of[std::size_t(arc.child)] = depth_of[std::size_t(parent)] + 1;
    depth = std::max(depth, depth_of[std::size_t(arc.child)]);
  }
  BOOST_TEST(depth == 4u);
}

BOOST_AUTO_TEST_CASE(refined_and_least_squares_are_exact_on_triangulated_polygons)
{
  // The walk's copies fit together on a polygon: the refined method finds that at setup and stays exact.
  for(unsigned seed = 1; seed <= 6; ++seed) {
    const Pose_mesh pm(IM::random_bent_polygon(20 + 7 * seed, seed));
    for(IM::Reconstruction_method method : {IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined}) {
      const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
      if(method == IM::Reconstruction_method::refined) BOOST_TEST(morph.uses_exact_walk());
      check_exact(pm, morph, 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(exponential_equals_polygon_on_polygons)
{
  for(unsigned seed = 1; seed <= 10; ++seed) {
    const Pose_mesh pm(IM::random_bent_polygon(8 + seed, seed));
    const Morph exponential(pm.mesh, pm.mesh.points(), pm.target,
                            with(IM::Reconstruction_method::exponential).root_face(*faces(pm.mesh).begin()));
    const Morph polygon(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::polygon));
    auto other = get(CGAL::dynamic_vertex_property_t<Point>(), pm.mesh);
    for(double t : {0.0, 0.3, 0.8}) {
      exponential.pose_at(t, pm.frame);
      polygon.pose_at(t, other);
      BOOST_TEST(max_distance(pm.mesh, pm.frame, other) < 1e-12);
    }
    for(auto v : vertices(pm.mesh)) BOOST_TEST(exponential.number_of_candidates(v) == 1u);
  }
}

BOOST_AUTO_TEST_CASE(candidate_counts_of_a_fan)
{
  // A fan of k triangles around one interior vertex: its dual is a cycle, the tree a path. Walking the path from
  // its middle both ways, each face adds one rim vertex, and the rim vertex shared by the two ends of the path
  // is reached twice: every vertex has one candidate but that one, which has 2 (counted by hand).
  for(std::size_t k = 4; k <= 9; ++k) {
    IM::Pose_pair fan;
    fan.source.push_back({0, 0, 0});
    fan.target.push_back({0, 0, 0.2});
    for(std::size_t i = 0; i < k; ++i) {
      const double a = 2 * CGAL_PI * double(i) / double(k);
      fan.source.push_back({std::cos(a), std::sin(a), 0.1 * std::cos(3 * a)});
      fan.target.push_back({std::cos(a), std::sin(a), 0.3 * std::sin(2 * a)});
      fan.triangles.push_back({0, 1 + i, 1 + (i + 1) % k});
    }
    const Pose_mesh pm(fan);
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::exponential));
    std::size_t total = 0, twos = 0;
    for(auto v : vertices(pm.mesh)) {
      total += morph.number_of_candidates(v);
      twos += morph.number_of_candidates(v) == 2;
    }
    BOOST_TEST(total == k + 2);
    BOOST_TEST(twos == 1u);
    BOOST_TEST(morph.number_of_candidates(*vertices(pm.mesh).begin()) == 1u);  // the center
  }
}

BOOST_AUTO_TEST_CASE(the_candidate_budget_is_enforced)
{
  const Pose_mesh pm(IM::folded_plate(12, 12, {4, 8}, {0.5, 0.5}, {1.0, -0.5}));
  try {
    Morph morph(pm.mesh, pm.mesh.points(), pm.target,
                with(IM::Reconstruction_method::exponential).candidate_budget(1000));
    BOOST_ERROR("the budget was not enforced");
  } catch(const IM::Candidate_budget_exceeded& e) {
    const std::string message = e.what();
    BOOST_TEST(message.find("budget of 1000") != std::string::npos, message);
    BOOST_TEST(message.find("tree or average") != std::string::npos, message);
  }
}

BOOST_AUTO_TEST_CASE(components_move_independently)
{
  const Pose_mesh pm(with_moved_copy(two_fold_plate(0.5, -1.0, 2.0, 0.3)));
  for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::average,
                                          IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined}) {
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
    BOOST_TEST(morph.number_of_components() == 2u);
    check_exact(pm, morph, 1e-9);
  }
  // Two moved copies of a polygon: not a triangulated polygon any more, but the general methods are exact.
  const Pose_mesh polygons(with_moved_copy(IM::random_bent_polygon(20, 3)));
  BOOST_TEST(!IM::is_triangulated_polygon(polygons.mesh));
  const Morph morph(polygons.mesh, polygons.mesh.points(), polygons.target);
  BOOST_TEST(morph.method() == IM::Reconstruction_method::refined);  // the default for general meshes
  check_exact(polygons, morph, 1e-9);
  for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::least_squares})
    check_exact(polygons, Morph(polygons.mesh, polygons.mesh.points(), polygons.target, with(method)), 1e-9);
}

BOOST_AUTO_TEST_CASE(a_closed_mesh_moved_rigidly_morphs_rigidly)
{
  // An octahedron, moved by a rigid motion.
  IM::Pose_pair octahedron;
  octahedron.source = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  octahedron.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const Eigen::AngleAxisd turn(2.0, Eigen::Vector3d(1, 2, 3).normalized());
  for(const auto& p : octahedron.source) {
    const Eigen::Vector3d q = turn * Eigen::Vector3d(p[0], p[1], p[2]) + Eigen::Vector3d(1, 2, 3);
    octahedron.target.push_back({q.x(), q.y(), q.z()});
  }
  const Pose_mesh pm(octahedron);
  BOOST_REQUIRE(CGAL::is_closed(pm.mesh));
  for(IM::Reconstruction_method method : general_methods) {
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
    for(int k = 0; k <= 10; ++k) {
      morph.pose_at(k / 10.0, pm.frame);
      BOOST_TEST(rigid_alignment_residual(pm.mesh, pm.mesh.points(), pm.frame) < 1e-12, method);
    }
  }
}

BOOST_AUTO_TEST_CASE(surface_mesh_and_polyhedron_give_the_same_frames)
{
  const IM::Pose_pair pair = two_fold_plate(0.3, 1.1, -0.6, 2.2);
  const Pose_mesh pm(pair);
  Polyhedron source, target;
  IM::make_mesh(pair.source, pair.triangles, source);
  IM::make_mesh(pair.target, pair.triangles, target);
  for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::average}) {
    const Morph sm_morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
    const IM::Isometric_morph<Polyhedron> p_morph(source, target, with(method));
    auto p_frame = get(CGAL::dynamic_vertex_property_t<Point>(), source);
    for(double t : {0.2, 0.7}) {
      sm_morph.pose_at(t, pm.frame);
      p_morph.pose_at(t, p_frame);
      BOOST_TEST(max_distance_across(source, p_frame, pm.mesh, pm.frame) < 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_factorization_is_reused_across_frames)
{
  const Pose_mesh pm(with_moved_copy(two_fold_plate(0.5, -1.0, 2.0, 0.3)));
  for(IM::Reconstruction_method method : {IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined}) {
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
    for(int k = 0; k <= 10; ++k) morph.pose_at(k / 10.0, pm.frame);
    BOOST_TEST(morph.number_of_factorizations() == 1u, method);
  }
  BOOST_TEST(Morph(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::tree)).number_of_factorizations() == 0u);
}

BOOST_AUTO_TEST_CASE(vertices_on_no_face_are_refused)
{
  Pose_mesh pm(two_fold_plate(0.5, -1.0, 2.0, 0.3));
  const auto lonely = pm.mesh.add_vertex(Point(5, 5, 5));
  pm.target[lonely] = Point(5, 5, 5);
  try {
    Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::tree));
    BOOST_ERROR("a vertex on no face was accepted");
  } catch(const IM::Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find("vertex 28 belongs to no face") != std::string::npos, e.what());
  }
}

BOOST_AUTO_TEST_CASE(without_an_isometric_path_refined_starts_from_the_faces_own_rotations)
{
  const Pose_mesh pm(stretched_plate());
  const Surface_mesh& mesh = pm.mesh;
  const Morph refined(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::refined));
  BOOST_TEST(!refined.uses_exact_walk());
  BOOST_TEST(refined.number_of_factorizations() == 1u);
  const double diagonal = bounding_box_diagonal(mesh, mesh.points());
  refined.pose_at(0.0, pm.frame);
  BOOST_TEST(max_distance(mesh, pm.frame, mesh.points()) < 1e-9 * diagonal);
  refined.pose_at(1.0, pm.frame);
  BOOST_TEST(max_distance(mesh, pm.frame, pm.target) < 1e-9 * diagonal);

  // The iterations lower the error of their start; the result beats the walk's least-squares fit and lerp.
  const Morph start(mesh, mesh.points(), pm.target,
                    with(IM::Reconstruction_method::refined).refinement_iterations(0));
  const Morph walk_fit(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::least_squares));
  const IM::Linear_interpolation<Surface_mesh> lerp(mesh, mesh.points(), pm.target);
  auto rms = [&](const auto& morph) { return IM::sequence_quality(mesh, morph, mesh.points(), pm.target, 11, Kernel()).mean_rms; };
  const double e_refined = rms(refined), e_start = rms(start), e_walk = rms(walk_fit), e_lerp = rms(lerp);
  BOOST_TEST_MESSAGE("refined " << e_refined << ", start " << e_start << ", walk fit " << e_walk << ", lerp " << e_lerp);
  BOOST_TEST(e_refined < e_start);
  BOOST_TEST(e_refined < e_walk);
  BOOST_TEST(e_refined < e_lerp);
  BOOST_TEST(refined.number_of_factorizations() == 1u);  // still, after 22 frames
}

BOOST_AUTO_TEST_CASE(a_singular_edge_system_is_refused_with_a_clear_error)
{
  // Two triangles, only the first pinned: the second can slide freely, its factorization must fail.
  typedef IM::internal::Edge_vector_fit<> Fit;
  const std::vector<Fit::Edge> edges = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}};
  try {
    Fit fit(6, edges, {0});
    BOOST_ERROR("a singular edge system was factored");
  } catch(const IM::Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find("singular") != std::string::npos, e.what());
  }
  const Fit pinned_both(6, edges, {0, 3});  // the same system with a pin per component is fine
  BOOST_TEST(pinned_both.number_of_factorizations() == 1u);
}
