// Theorem 1 of the paper: the exact morph of triangulated 3D polygons, and the validation that guards it.
#define BOOST_TEST_MODULE polygon_morph
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>

using namespace test;

namespace {

typedef IM::Isometric_morph<Surface_mesh> Morph;

// Checks Theorem 1 on one pair: endpoints reproduced, and at every frame every edge has exactly the
// interpolated length (for isometric pairs: the common length).
void check_theorem_1(const Pose_mesh& pm, const Morph& morph, double length_tolerance)
{
  const Surface_mesh& mesh = pm.mesh;
  BOOST_TEST(endpoint_error(pm, morph) < 1e-9);
  for(int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    morph.pose_at(t, pm.frame);
    const IM::Length_error error = IM::relative_length_error(mesh, mesh.points(), pm.target, t, pm.frame, Kernel());
    BOOST_TEST(error.max < length_tolerance, "t = " << t << ": max relative length error " << error.max);
  }
}

IM::Pose_pair perturbed(IM::Pose_pair pair, unsigned seed, double amount)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-amount, amount);
  for(auto& p : pair.target)
    for(double& x : p) x += uniform(random);
  return pair;
}

template <class Function>
void expect_invalid(Function f, const std::string& expected)
{
  try {
    f();
    BOOST_ERROR("no Invalid_input thrown, expected one saying '" << expected << "'");
  } catch(const IM::Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find(expected) != std::string::npos,
               "message '" << e.what() << "' should contain '" << expected << "'");
  }
}

void expect_refused(const Points& points, const std::vector<std::array<std::size_t, 3> >& triangles,
                    const std::string& expected)
{
  Pose_mesh pm(points, points, triangles);
  BOOST_TEST(!IM::is_triangulated_polygon(pm.mesh));
  const auto polygon = IM::parameters::reconstruction_method(IM::Reconstruction_method::polygon);
  expect_invalid([&] { Morph morph(pm.mesh, pm.mesh.points(), pm.target, polygon); }, expected);
}

} // namespace

BOOST_AUTO_TEST_CASE(random_isometric_polygons_morph_isometrically)
{
  for(unsigned seed = 1; seed <= 40; ++seed) {
    const std::size_t n = 3 + (seed * 7) % 60;
    const Pose_mesh pm(IM::random_bent_polygon(n, seed));
    BOOST_REQUIRE(IM::is_triangulated_polygon(pm.mesh));
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
    BOOST_TEST(morph.method() == IM::Reconstruction_method::polygon);  // chosen automatically
    BOOST_TEST(morph.dual_tree().arcs.size() == n - 3);
    check_theorem_1(pm, morph, 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(a_large_polygon_full_of_needles_stays_exact)
{
  // A random triangulation of a 2000-gon inscribed in a circle has many needle-shaped triangles, where a
  // naive height sqrt(uc^2 - along^2) loses digits (max error 1.6e-10 measured with it).
  const Pose_mesh pm(IM::random_bent_polygon(2000, 2));
  const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
  check_theorem_1(pm, morph, 1e-11);
}

BOOST_AUTO_TEST_CASE(sine_strip_of_figure_2_morphs_isometrically)
{
  const Pose_mesh pm(IM::sine_strip(200));
  const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
  check_theorem_1(pm, morph, 1e-10);
  // Halfway between y = sin x and y = -sin x every face normal is interpolated to one in the xy-plane.
  morph.pose_at(0.5, pm.frame);
  BOOST_TEST(IM::relative_length_error(pm.mesh, pm.mesh.points(), pm.target, 0.5, pm.frame, Kernel()).max < 1e-10);
}

BOOST_AUTO_TEST_CASE(non_isometric_polygons_get_the_interpolated_lengths)
{
  for(unsigned seed = 1; seed <= 20; ++seed) {
    const std::size_t n = 4 + seed * 3;
    const Pose_mesh pm(perturbed(IM::random_bent_polygon(n, 100 + seed), seed, 0.1));
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
    // The pair is really not isometric...
    BOOST_TEST(IM::relative_length_error(pm.mesh, pm.mesh.points(), pm.target, 0.0, pm.target, Kernel()).max > 1e-3);
    // ...and every frame still has exactly the interpolated lengths.
    check_theorem_1(pm, morph, 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(frames_are_continuous_in_t)
{
  Pose_mesh pm(perturbed(IM::random_bent_polygon(40, 77), 3, 0.05));
  const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
  const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
  auto later = pm.mesh.add_property_map<Vertex, Point>("v:later").first;
  for(int k = 0; k < 100; ++k) {
    const double t = k / 100.0;
    morph.pose_at(t, pm.frame);
    for(double delta : {1e-4, 1e-7}) {
      morph.pose_at(t + delta, later);
      // A jump would move vertices by a fraction of the diagonal, whatever delta is.
      BOOST_TEST(max_distance(pm.mesh, pm.frame, later) < 1e3 * delta * diagonal, "t = " << t << ", delta " << delta);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_rigid_motion_morphs_rigidly)
{
  IM::Pose_pair pair = IM::random_bent_polygon(30, 21);
  const Eigen::AngleAxisd turn(2.7, Eigen::Vector3d(0.3, 1, -0.4).normalized());
  for(std::size_t i = 0; i < pair.source.size(); ++i) {
    const Eigen::Vector3d p(pair.source[i][0], pair.source[i][1], pair.source[i][2]);
    const Eigen::Vector3d q = turn * p + Eigen::Vector3d(5, -1, 2);
    pair.target[i] = {q.x(), q.y(), q.z()};
  }
  const Pose_mesh pm(pair);
  const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
  const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
  for(int k = 0; k <= 10; ++k) {
    morph.pose_at(k / 10.0, pm.frame);
    BOOST_TEST(rigid_alignment_residual(pm.mesh, pm.mesh.points(), pm.frame) < 1e-9 * diagonal);
  }
}

BOOST_AUTO_TEST_CASE(any_root_face_gives_an_exact_morph)
{
  const Pose_mesh pm(perturbed(IM::random_bent_polygon(30, 8), 8, 0.05));
  for(auto root : faces(pm.mesh)) {
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target, IM::parameters::root_face(root));
    BOOST_TEST(morph.root_face() == root);
    check_theorem_1(pm, morph, 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(surface_mesh_and_polyhedron_give_the_same_frames)
{
  const IM::Pose_pair pair = perturbed(IM::random_bent_polygon(35, 5), 5, 0.05);
  const Pose_mesh pm(pair);
  const Morph sm_morph(pm.mesh, pm.mesh.points(), pm.target);

  Polyhedron source, target;
  IM::make_mesh(pair.source, pair.triangles, source);
  IM::make_mesh(pair.target, pair.triangles, target);
  // The convenience form: two meshes whose identical connectivity is verified.
  const IM::Isometric_morph<Polyhedron> p_morph(source, target);

  auto p_frame = get(CGAL::dynamic_vertex_property_t<Point>(), source);
  for(double t : {0.0, 0.25, 0.6, 1.0}) {
    sm_morph.pose_at(t, pm.frame);
    p_morph.pose_at(t, p_frame);
    BOOST_TEST(max_distance_across(source, p_frame, pm.mesh, pm.frame) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(two_meshes_with_different_connectivity_are_refused)
{
  const IM::Pose_pair pair = IM::random_bent_polygon(12, 6);
  Surface_mesh source, target, fewer;
  IM::make_mesh(pair.source, pair.triangles, source);
  std::vector<std::array<std::size_t, 3> > flipped = pair.triangles;
  std::swap(flipped[3], flipped[4]);
  IM::make_mesh(pair.target, flipped, target);
  expect_invalid([&] { IM::check_same_connectivity(source, target); }, "differ at face 3");
  expect_invalid([&] { Morph morph(source, target); }, "differ at face 3");
  const IM::Pose_pair small = IM::random_bent_polygon(11, 6);
  IM::make_mesh(small.target, small.triangles, fewer);
  expect_invalid([&] { Morph morph(source, fewer); }, "12 vertices and the target 11");
}

BOOST_AUTO_TEST_CASE(validation_refuses_each_kind_of_non_polygon)
{
  // A closed tetrahedron.
  expect_refused({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}, "closed");
  // A fan around an interior vertex (a hexagon with its center).
  Points fan = {{0, 0, 0}};
  std::vector<std::array<std::size_t, 3> > fan_faces;
  for(int i = 0; i < 6; ++i) {
    fan.push_back({std::cos(i * CGAL_PI / 3), std::sin(i * CGAL_PI / 3), 0.1 * i});
    fan_faces.push_back({0, std::size_t(1 + i), std::size_t(1 + (i + 1) % 6)});
  }
  expect_refused(fan, fan_faces, "vertex 0 is an interior vertex");
  // Two triangles that share nothing.
  expect_refused({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}}, {{0, 1, 2}, {3, 4, 5}},
                 "2 connected components");
  // An annulus: a square with a square hole, two boundary cycles.
  Points annulus;
  std::vector<std::array<std::size_t, 3> > annulus_faces;
  for(int i = 0; i < 4; ++i) {
    annulus.push_back({2 * std::cos(i * CGAL_PI / 2), 2 * std::sin(i * CGAL_PI / 2), 0});
    annulus.push_back({std::cos(i * CGAL_PI / 2), std::sin(i * CGAL_PI / 2), 0});
  }
  for(std::size_t i = 0; i < 4; ++i) {
    const std::size_t o0 = 2 * i, i0 = 2 * i + 1, o1 = (2 * i + 2) % 8, i1 = (2 * i + 3) % 8;
    annulus_faces.push_back({o0, o1, i1});
    annulus_faces.push_back({o0, i1, i0});
  }
  expect_refused(annulus, annulus_faces, "more than one boundary cycle");
  // A mesh with no faces.
  {
    Surface_mesh empty;
    auto target = empty.add_property_map<Vertex, Point>("v:target").first;
    expect_invalid([&] { Morph morph(empty, empty.points(), target); }, "no faces");
  }
  // A quad.
  {
    Surface_mesh quad;
    const auto a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)),
               c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
    quad.add_face(a, b, c, d);
    BOOST_TEST(!IM::is_triangulated_polygon(quad));
    expect_invalid([&] { Morph morph(quad, quad.points(), quad.points()); }, "has 4 corners, not 3");
  }
}

BOOST_AUTO_TEST_CASE(degenerate_or_non_finite_poses_are_refused)
{
  const IM::Pose_pair pair = IM::random_bent_polygon(10, 12);
  Pose_mesh pm(pair);
  // Make face 2 collinear in the target: its third corner on the line of its first edge, exactly.
  const auto f = *std::next(faces(pm.mesh).begin(), 2);
  const auto h = halfedge(f, pm.mesh);
  const Point a = pm.target[source(h, pm.mesh)], b = pm.target[target(h, pm.mesh)];
  pm.target[target(next(h, pm.mesh), pm.mesh)] = CGAL::midpoint(a, b);
  expect_invalid([&] { Morph morph(pm.mesh, pm.mesh.points(), pm.target); }, "face 2");
  expect_invalid([&] { Morph morph(pm.mesh, pm.mesh.points(), pm.target); }, "degenerate in the target");
  expect_invalid([&] { Morph morph(pm.mesh, pm.target, pm.mesh.points()); }, "degenerate in the source");

  Pose_mesh nan_mesh(pair);
  nan_mesh.target[*vertices(nan_mesh.mesh).begin()] = Point(std::nan(""), 0, 0);
  expect_invalid([&] { Morph morph(nan_mesh.mesh, nan_mesh.mesh.points(), nan_mesh.target); },
                 "vertex 0 of the target has a coordinate that is not finite");
}

BOOST_AUTO_TEST_CASE(frames_at_non_finite_times_are_refused)
{
  const Pose_mesh pm(IM::random_bent_polygon(10, 13));
  const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
  expect_invalid([&] { morph.pose_at(std::nan(""), pm.frame); }, "finite");
}
