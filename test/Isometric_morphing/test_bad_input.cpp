// Bad input through the library API: every case gets an Invalid_input whose message says what and where;
// hard but valid input (antipodal normals, slivers, tiny and huge coordinates) gets finite, correct frames;
// frames are bitwise reproducible.
#define BOOST_TEST_MODULE bad_input
#include <boost/test/unit_test.hpp>

#include "test_support.h"
#include "../../src/pose_pair_io.h"

#include <CGAL/boost/graph/Euler_operations.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace test;

namespace {

typedef IM::Isometric_morph<Surface_mesh> Morph;
typedef std::vector<std::vector<std::size_t> > Polygons;
const IM::Reconstruction_method general_methods[] = {
  IM::Reconstruction_method::tree, IM::Reconstruction_method::average, IM::Reconstruction_method::exponential,
  IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined};
const double not_a_number = std::numeric_limits<double>::quiet_NaN(), infinity = std::numeric_limits<double>::infinity();

auto with(IM::Reconstruction_method method)
{
  return IM::parameters::reconstruction_method(method).candidate_budget(1e5);
}

// Runs `f`; checks that it throws Invalid_input whose message contains every one of `parts`.
void expect_invalid(const std::function<void()>& f, const std::vector<std::string>& parts, const std::string& what)
{
  try {
    f();
    BOOST_ERROR(what << ": no exception");
  } catch(const IM::Invalid_input& e) {
    for(const std::string& part : parts)
      BOOST_TEST(std::string(e.what()).find(part) != std::string::npos, what << ": '" << e.what() << "' lacks '" << part << "'");
  }
}

// Two triangles (0, 1, 2), (1, 3, 2) over the hinge 1-2; vertex 3 is turned about the hinge by `fold`.
Points hinge_pose(double fold)
{
  const Eigen::Vector3d a(1, 0, 0), b(0, 1, 0), c(1, 1, 0);
  const Eigen::Vector3d turned = a + Eigen::AngleAxisd(fold, (b - a).normalized()) * (c - a);
  return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {turned.x(), turned.y(), turned.z()}};
}
const std::vector<std::array<std::size_t, 3> > hinge_triangles = {{0, 1, 2}, {1, 3, 2}};

// Every general method, and the polygon method too when `polygon`; the constructor must throw.
void expect_every_method_refuses(const Pose_mesh& pm, bool polygon, const std::vector<std::string>& parts,
                                 const std::string& what)
{
  std::vector<IM::Reconstruction_method> methods(std::begin(general_methods), std::end(general_methods));
  methods.push_back(IM::Reconstruction_method::automatic);
  if(polygon) methods.push_back(IM::Reconstruction_method::polygon);
  for(IM::Reconstruction_method method : methods)
    expect_invalid([&] { Morph(pm.mesh, pm.mesh.points(), pm.target, with(method)); }, parts,
                   what + " with " + IM::method_name(method));
}

bool all_finite(const Surface_mesh& mesh, Surface_mesh::Property_map<Vertex, Point> frame)
{
  for(Vertex v : vertices(mesh))
    if(!vec(frame[v]).allFinite()) return false;
  return true;
}

std::vector<double> coordinates(const Surface_mesh& mesh, Surface_mesh::Property_map<Vertex, Point> frame)
{
  std::vector<double> result;
  for(Vertex v : vertices(mesh))
    for(int i = 0; i < 3; ++i) result.push_back(frame[v][i]);
  return result;
}

} // namespace

// ---------------------------------------------------------------------------------------------------------
// Polygon soups (what the reader checks before building a mesh)

BOOST_AUTO_TEST_CASE(soups_that_are_not_manifold_triangle_meshes)
{
  const std::vector<Point> square = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0)};
  auto check = [&](const std::vector<Point>& points, const Polygons& polygons, const std::vector<std::string>& parts,
                   const std::string& what) {
    expect_invalid([&] { IM::check_polygon_soup(points, polygons); }, parts, what);
  };
  IM::check_polygon_soup(square, Polygons{{0, 1, 2}, {1, 3, 2}});  // valid: no exception
  check(square, {}, {"no faces"}, "no faces");
  IM::check_polygon_soup(square, Polygons{{0, 1, 3, 2}});  // a quad is a face (triangulate_polygon_faces())
  check(square, {{0, 1, 3, 1}}, {"face 0 uses vertex 1 twice"}, "a quad through one vertex twice");
  check(square, {{0, 1}, {1, 3, 2}, {0, 1, 2}}, {"face 0 has 2 corners"}, "a face of two corners");
  check(square, {{0, 1, 2}, {1, 7, 2}}, {"face 1 refers to vertex 7", "only 4 vertices"}, "index out of range");
  check(square, {{0, 1, 2}, {1, 3, 3}}, {"face 1 uses vertex 3 twice"}, "repeated corner");
  check(square, {{0, 1, 2}}, {"vertex 3 belongs to no face"}, "isolated vertex");
  check({Point(0, 0, 0), Point(not_a_number, 0, 0), Point(0, 1, 0)}, {{0, 1, 2}}, {"vertex 1", "not finite"}, "NaN");
  check({Point(0, 0, 0), Point(0, 0, 0), Point(0, 1, -infinity)}, {{0, 1, 2}}, {"vertex 2", "not finite"}, "infinity");
  // Three faces on the edge 0-1.
  const std::vector<Point> book = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, -1, 0), Point(0, 0, 1)};
  check(book, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}, {"between vertices 0 and 1", "3 faces (0, 1, 2)", "non-manifold edge"},
        "non-manifold edge");
  check(square, {{0, 1, 2}, {1, 2, 3}}, {"faces 0 and 1", "from vertex 1 to vertex 2", "inconsistent"},
        "inconsistent orientation");
  // Two triangles sharing only vertex 0 (a bow tie), then two fans of two around vertex 0.
  const std::vector<Point> bow = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(-1, 0, 0), Point(0, -1, 1)};
  check(bow, {{0, 1, 2}, {0, 3, 4}}, {"vertex 0 is non-manifold", "face 1"}, "bow tie");
  const std::vector<Point> two_fans = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                                       Point(-1, 0, 1), Point(-1, -1, 1), Point(0, -1, 1)};
  check(two_fans, {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}, {0, 5, 6}}, {"vertex 0 is non-manifold", "face 2"}, "two fans");
  // A closed fan (a vertex inside a disc) and a closed surface are manifold.
  const IM::Pose_pair disc = lifted_fan(0.3);
  std::vector<Point> disc_points;
  for(const auto& p : disc.source) disc_points.emplace_back(p[0], p[1], p[2]);
  Polygons disc_polygons;
  for(const auto& t : disc.triangles) disc_polygons.push_back({t[0], t[1], t[2]});
  IM::check_polygon_soup(disc_points, disc_polygons);
  const std::vector<Point> tetrahedron = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
  IM::check_polygon_soup(tetrahedron, Polygons{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
}

BOOST_AUTO_TEST_CASE(off_texts_that_cannot_be_read)
{
  auto read = [](const std::string& text) { std::istringstream in(text); return isometric_morph_io::read_off_mesh(in, "x.off"); };
  auto expect = [&](const std::string& text, const std::vector<std::string>& parts) {
    try {
      read(text);
      BOOST_ERROR("no exception for " << text);
    } catch(const std::runtime_error& e) {
      const std::string message = e.what();
      BOOST_TEST(message.find("'x.off'") != std::string::npos, message);
      for(const std::string& part : parts) BOOST_TEST(message.find(part) != std::string::npos, message << " lacks " << part);
    }
  };
  const std::string header = "OFF\n4 2 0\n", vertices = "0 0 0\n1 0 0\n0 1 0\n1 1 0.2\n";
  BOOST_TEST(num_faces(read(header + vertices + "3 0 1 2\n3 1 3 2\n")) == 2u);
  BOOST_TEST(num_faces(read("# comment\nOFF 4 2 0\n" + vertices + "3 0 1 2 255 0 0\n\n3 1 3 2 # colour\n")) == 2u);
  expect("", {"empty"});
  expect("\n# nothing\n", {"empty"});
  expect("PLY\n", {"does not start with an OFF header"});
  expect("OFF\n", {"without the numbers"});
  expect("OFF\nfour 2 0\n", {"line 2", "'four' is not a whole number"});
  expect(header + "0 0 0\n1 0 0\n", {"truncated", "2 of the 4 vertices"});
  expect(header + vertices + "3 0 1 2\n", {"truncated", "1 of the 2 faces"});
  expect(header + "0 0 0\n1 0\n", {"line 4", "vertex 1 needs 3 numbers (3 coordinates), the line has 2"});
  expect(header + "0 0 0\n1 nan 0\n0 1 0\n1 1 0\n", {"line 4", "'nan' is not a finite number"});
  expect(header + "0 0 0\n1 0 0\n0 1 -inf\n1 1 0\n", {"line 5", "'-inf'"});
  expect(header + "0 0 0\n1 0 0\n0 1 1e400\n1 1 0\n", {"line 5", "'1e400'"});
  expect(header + "0 0 0\n1 0x 0\n0 1 0\n1 1 0\n", {"line 4", "'0x'"});
  expect(header + vertices + "3 0 1 2\n3 1 9 2\n", {"line 8", "face 1 refers to vertex 9"});
  expect(header + vertices + "3 0 1 2\n3 1 -3 2\n", {"line 8", "'-3' is not a whole number"});
  expect(header + vertices + "3 0 1 2\n4 1 3 2\n", {"line 8", "announces 4 corners but lists 3"});
  // A header that announces far more than the file holds costs nothing (CGAL's reader would allocate it).
  expect("OFF\n2000000000 2000000000 0\n0 0 0\n", {"truncated", "1 of the 2000000000 vertices"});
  expect(header + vertices + "3 0 1 2\n18446744073709551615 1 3 2\n", {"line 8", "'18446744073709551615' is not a whole number"});
  expect(header + vertices + "3 0 1 2\n99 1 3 2\n", {"line 8", "announces 99 corners but lists 3"});
  // The soup checks, with the file name.
  expect(header + vertices + "3 0 1 2\n3 1 2 3\n", {"inconsistent"});
  expect("OFF\n4 0 0\n" + vertices, {"no faces"});
  expect("OFF\n5 2 0\n" + vertices + "5 5 5\n3 0 1 2\n3 1 3 2\n", {"vertex 4 belongs to no face"});
  expect(header + vertices + "4 0 1 3 1\n3 1 3 2\n", {"face 0 uses vertex 1 twice"});
  // The other OFF variants, read as exactly (see test_readers for all of them).
  expect("COFF\n3 1 0\n0 0 0 1 1 1 1\n", {"truncated", "1 of the 3 vertices"});
  BOOST_TEST(num_faces(read("COFF\n3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n")) == 1u);
  // Random bytes never crash the reader: an error or, by chance, a mesh.
  std::mt19937 random(7);
  for(int trial = 0; trial < 200; ++trial) {
    std::string bytes = trial % 2 ? "OFF\n" : "";
    const std::size_t size = random() % 200;
    for(std::size_t i = 0; i < size; ++i) bytes += char(trial % 4 < 2 ? random() % 256 : " 0123456789\n-.e"[random() % 15]);
    try { read(bytes); } catch(const std::runtime_error&) {}
  }
}

// ---------------------------------------------------------------------------------------------------------
// Meshes and poses the morph refuses

BOOST_AUTO_TEST_CASE(meshes_the_morph_refuses)
{
  // No faces.
  {
    Surface_mesh mesh;
    mesh.add_vertex(Point(0, 0, 0));
    expect_invalid([&] { Morph(mesh, mesh.points(), mesh.points(), with(IM::Reconstruction_method::tree)); },
                   {"no faces"}, "no faces");
    expect_invalid([&] { IM::check_triangle_mesh(mesh); }, {"no faces"}, "no faces");
  }
  // A quad.
  {
    Surface_mesh mesh;
    std::vector<Vertex> v;
    for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(2, 0, 0)})
      v.push_back(mesh.add_vertex(p));
    mesh.add_face(v[0], v[4], v[1]);
    mesh.add_face(v[0], v[1], v[2], v[3]);
    for(IM::Reconstruction_method method : general_methods)
      expect_invalid([&] { Morph(mesh, mesh.points(), mesh.points(), with(method)); },
                     {"face 1 (vertices", "has 4 corners"}, IM::method_name(method));
  }
  // A vertex on no face: refused (documented with check_triangle_mesh()).
  {
    Pose_mesh pm(lifted_fan(0.5));
    const Vertex lonely = pm.mesh.add_vertex(Point(5, 5, 5));
    pm.target[lonely] = Point(5, 5, 6);
    expect_every_method_refuses(pm, false, {"vertex 7 belongs to no face"}, "isolated vertex");
  }
  // A non-manifold vertex: two fans meeting at vertex 0 (Surface_mesh represents it; the morph refuses it).
  {
    Surface_mesh mesh;
    std::vector<Vertex> v;
    for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(-1, 0, 0), Point(0, -1, 1)})
      v.push_back(mesh.add_vertex(p));
    BOOST_REQUIRE(CGAL::Euler::add_face(std::vector<Vertex>{v[0], v[1], v[2]}, mesh) != Surface_mesh::null_face());
    BOOST_REQUIRE(CGAL::Euler::add_face(std::vector<Vertex>{v[0], v[3], v[4]}, mesh) != Surface_mesh::null_face());
    for(IM::Reconstruction_method method : general_methods)
      expect_invalid([&] { Morph(mesh, mesh.points(), mesh.points(), with(method)); },
                     {"vertex 0 is non-manifold"}, IM::method_name(method));
    expect_invalid([&] { Morph(mesh, mesh.points(), mesh.points(), with(IM::Reconstruction_method::polygon)); },
                   {"not a triangulated polygon"}, "polygon");
  }
}

BOOST_AUTO_TEST_CASE(poses_the_morph_refuses)
{
  const Points good = hinge_pose(0.4);
  auto pose_with = [&](std::size_t vertex, const std::array<double, 3>& p) {
    Points pose = good;
    pose[vertex] = p;
    return pose;
  };
  // Every method, polygon included (the hinge pair is a triangulated polygon), in either pose.
  expect_every_method_refuses(Pose_mesh(pose_with(1, {not_a_number, 0, 0}), good, hinge_triangles), true,
                              {"vertex 1 of the source", "not finite"}, "NaN in the source");
  expect_every_method_refuses(Pose_mesh(good, pose_with(3, {1, infinity, 0}), hinge_triangles), true,
                              {"vertex 3 of the target", "not finite"}, "infinity in the target");
  // Zero-length edge: vertices 1 and 2 at one point; collinear corners: vertex 2 on the line 0-1.
  expect_every_method_refuses(Pose_mesh(good, pose_with(2, {1, 0, 0}), hinge_triangles), true,
                              {"face 0 (vertices 0, 1, 2) is degenerate in the target"}, "zero-length edge");
  expect_every_method_refuses(Pose_mesh(pose_with(2, {3, 0, 0}), good, hinge_triangles), true,
                              {"face 0 (vertices 0, 1, 2) is degenerate in the source"}, "collinear corners");
  // The deformation-gradient baseline refuses degenerate and non-finite poses as well.
  const Pose_mesh degenerate(good, pose_with(2, {1, 0, 0}), hinge_triangles);
  expect_invalid([&] { IM::Deformation_gradient_interpolation<Surface_mesh>(degenerate.mesh, degenerate.mesh.points(), degenerate.target); },
                 {"face 0", "degenerate in the target"}, "gradient baseline");
  const Pose_mesh not_finite(pose_with(1, {not_a_number, 0, 0}), good, hinge_triangles);
  expect_invalid([&] { IM::Linear_interpolation<Surface_mesh>(not_finite.mesh, not_finite.mesh.points(), not_finite.target); },
                 {"vertex 1 of the source", "not finite"}, "linear baseline");
  expect_invalid([&] { IM::Deformation_gradient_interpolation<Surface_mesh>(not_finite.mesh, not_finite.mesh.points(), not_finite.target); },
                 {"vertex 1 of the source", "not finite"}, "gradient baseline, NaN");
  // A time that is not a number.
  const Pose_mesh pm(good, hinge_pose(-0.4), hinge_triangles);
  const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
  expect_invalid([&] { morph.pose_at(not_a_number, pm.frame); }, {"finite"}, "t = NaN");
}

BOOST_AUTO_TEST_CASE(different_connectivity_says_where)
{
  Surface_mesh source, other_count, other_faces;
  IM::make_mesh(hinge_pose(0.3), hinge_triangles, source);
  Points five = hinge_pose(0.3);
  five.push_back({3, 3, 3});
  IM::make_mesh(five, {{0, 1, 2}, {1, 3, 2}, {3, 4, 2}}, other_count);
  IM::make_mesh(hinge_pose(0.3), {{0, 1, 2}, {2, 1, 3}}, other_faces);  // face 1 starts elsewhere: same
  expect_invalid([&] { IM::check_same_connectivity(source, other_count); }, {"4 vertices"}, "count");
  IM::check_same_connectivity(source, other_faces);
  IM::make_mesh(hinge_pose(0.3), {{0, 1, 3}, {0, 3, 2}}, other_faces);  // the other diagonal
  expect_invalid([&] { Morph(source, other_count, with(IM::Reconstruction_method::tree)); },
                 {"the source has 4 vertices and the target 5"}, "vertex count");
  expect_invalid([&] { Morph(source, other_faces, with(IM::Reconstruction_method::tree)); },
                 {"differ at face 0 (vertices 0, 1, 2)", "face 0 (vertices 0, 1, 3) in the target"}, "faces");
}

// ---------------------------------------------------------------------------------------------------------
// Hard but valid input: correct, finite frames

// Frames at several times are finite, and the ends reproduce the poses.
void check_finite_and_ends(const Pose_mesh& pm, const Morph& morph, const std::string& what, double end_tolerance = 1e-9)
{
  const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
  for(double t : {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0}) {
    morph.pose_at(t, pm.frame);
    BOOST_TEST(all_finite(pm.mesh, pm.frame), what << " " << morph.method() << " at t = " << t);
  }
  morph.pose_at(0, pm.frame);
  BOOST_TEST(max_distance(pm.mesh, pm.frame, pm.mesh.points()) < end_tolerance * diagonal, what << " " << morph.method());
  morph.pose_at(1, pm.frame);
  BOOST_TEST(max_distance(pm.mesh, pm.frame, pm.target) < end_tolerance * diagonal, what << " " << morph.method());
}

BOOST_AUTO_TEST_CASE(antipodal_normals_give_a_correct_morph)
{
  // The second triangle folded flat onto the first: its normal turns by exactly pi about the hinge.
  const Pose_mesh hinge(hinge_pose(0), hinge_pose(CGAL_PI), hinge_triangles);
  const Morph polygon(hinge.mesh, hinge.mesh.points(), hinge.target, with(IM::Reconstruction_method::polygon));
  check_finite_and_ends(hinge, polygon, "hinge");
  for(int k = 0; k <= 10; ++k) {  // the exact method keeps every length
    polygon.pose_at(k / 10.0, hinge.frame);
    BOOST_TEST(IM::relative_length_error(hinge.mesh, hinge.mesh.points(), hinge.target, k / 10.0, hinge.frame, Kernel()).max < 1e-12);
  }
  for(IM::Reconstruction_method method : general_methods)
    check_finite_and_ends(hinge, Morph(hinge.mesh, hinge.mesh.points(), hinge.target, with(method)), "hinge");
  // A plate whose right part turns from flat to folded back onto itself, and one folded through pi between the
  // poses (-pi/2 to pi/2): antipodal normals across the fold, for every method.
  for(const IM::Pose_pair& pair : {IM::folded_plate(6, 2, {3}, {0}, {CGAL_PI}), IM::folded_plate(6, 2, {3}, {-CGAL_PI / 2}, {CGAL_PI / 2})}) {
    const Pose_mesh plate(pair);
    for(IM::Reconstruction_method method : general_methods)
      check_finite_and_ends(plate, Morph(plate.mesh, plate.mesh.points(), plate.target, with(method)), "plate");
    const IM::Deformation_gradient_interpolation<Surface_mesh> dg(plate.mesh, plate.mesh.points(), plate.target);
    dg.pose_at(0.5, plate.frame);
    BOOST_TEST(all_finite(plate.mesh, plate.frame));
  }
}

BOOST_AUTO_TEST_CASE(near_degenerate_slivers_give_finite_frames)
{
  // Vertex 3 almost on the hinge line (a sliver with a height 1e-9 and 1e-14 of its length), and a needle
  // (one edge 1e-10 long); the exact predicate accepts them, and every frame must be finite.
  for(double height : {1e-9, 1e-14}) {
    const Points source = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5 + height, 0.5 + height, 0}};
    const Points target = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, height}};
    const Pose_mesh sliver(source, target, hinge_triangles);
    const Morph polygon(sliver.mesh, sliver.mesh.points(), sliver.target, with(IM::Reconstruction_method::polygon));
    check_finite_and_ends(sliver, polygon, "sliver", 1e-6);
    for(IM::Reconstruction_method method : general_methods)
      check_finite_and_ends(sliver, Morph(sliver.mesh, sliver.mesh.points(), sliver.target, with(method)), "sliver", 1e-6);
  }
  IM::Pose_pair needle = lifted_fan(0.4);
  needle.source[0] = {1 - 1e-10, 0, 0};  // the centre next to vertex 1
  needle.target[0] = {1 - 1e-10, 0, 1e-11};
  const Pose_mesh pm(needle);
  for(IM::Reconstruction_method method : general_methods)
    check_finite_and_ends(pm, Morph(pm.mesh, pm.mesh.points(), pm.target, with(method)), "needle", 1e-6);
}

BOOST_AUTO_TEST_CASE(the_morph_of_a_scaled_pair_is_the_scaled_morph)
{
  auto scaled = [](IM::Pose_pair pair, double s) {
    for(Points* pose : {&pair.source, &pair.target})
      for(auto& p : *pose)
        for(double& x : p) x *= s;
    return pair;
  };
  // Frames of the pair and of the pair scaled by s, compared after scaling back, relative to the size.
  auto compare = [&](const IM::Pose_pair& pair, IM::Reconstruction_method method, auto make_morph) {
    const Pose_mesh unit(pair);
    const auto reference = make_morph(unit, method);
    const double diagonal = bounding_box_diagonal(unit.mesh, unit.mesh.points());
    for(double s : {1e-6, 1e6}) {
      const Pose_mesh big(scaled(pair, s));
      const auto morph = make_morph(big, method);
      for(double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
        reference.pose_at(t, unit.frame);
        morph.pose_at(t, big.frame);
        double difference = 0;
        for(Vertex v : vertices(unit.mesh)) difference = std::max(difference, (vec(big.frame[v]) / s - vec(unit.frame[v])).norm());
        BOOST_TEST(difference < 1e-9 * diagonal, IM::method_name(method) << " scaled by " << s << " at t = " << t
                                                   << ": relative difference " << difference / diagonal);
      }
    }
  };
  auto isometric = [](const Pose_mesh& pm, IM::Reconstruction_method method) {
    return Morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
  };
  compare(IM::random_bent_polygon(30, 5), IM::Reconstruction_method::polygon, isometric);
  const IM::Pose_pair general = IM::folded_plate(5, 3, {2, 4}, {0.3, -0.5}, {1.2, 0.7});
  for(IM::Reconstruction_method method : general_methods) compare(general, method, isometric);
  compare(lifted_fan(0.6), IM::Reconstruction_method::refined, isometric);
  compare(general, IM::Reconstruction_method::tree, [](const Pose_mesh& pm, IM::Reconstruction_method) {
    return IM::Deformation_gradient_interpolation<Surface_mesh>(pm.mesh, pm.mesh.points(), pm.target);
  });
  compare(general, IM::Reconstruction_method::tree, [](const Pose_mesh& pm, IM::Reconstruction_method) {
    return IM::Linear_interpolation<Surface_mesh>(pm.mesh, pm.mesh.points(), pm.target);
  });
}

// ---------------------------------------------------------------------------------------------------------
// Determinism

BOOST_AUTO_TEST_CASE(frames_are_bitwise_identical_across_calls_and_threads)
{
  auto check = [](const Pose_mesh& pm, const auto& morph, const std::string& what) {
    for(double t : {0.0, 0.37, 1.0}) {
      morph.pose_at(t, pm.frame);
      const std::vector<double> first = coordinates(pm.mesh, pm.frame);
      morph.pose_at(t, pm.frame);
      BOOST_TEST((coordinates(pm.mesh, pm.frame) == first), what << ": a second call differs at t = " << t);
      // Two threads at once, each with its own output map, and the thread-local buffers of new threads.
      std::vector<Point> a(num_vertices(pm.mesh)), b(num_vertices(pm.mesh));
      auto map_of = [&](std::vector<Point>& points) {
        return boost::make_iterator_property_map(points.begin(), get(boost::vertex_index, pm.mesh));
      };
      std::thread one([&] { for(int k = 0; k < 3; ++k) morph.pose_at(t, map_of(a)); });
      std::thread two([&] { for(int k = 0; k < 3; ++k) morph.pose_at(t, map_of(b)); });
      one.join();
      two.join();
      std::vector<double> from_a, from_b;
      for(std::size_t i = 0; i < a.size(); ++i)
        for(int j = 0; j < 3; ++j) {
          from_a.push_back(a[i][j]);
          from_b.push_back(b[i][j]);
        }
      BOOST_TEST((from_a == first), what << ": thread one differs at t = " << t);
      BOOST_TEST((from_b == first), what << ": thread two differs at t = " << t);
    }
  };
  const Pose_mesh polygon(IM::random_bent_polygon(40, 2));
  check(polygon, Morph(polygon.mesh, polygon.mesh.points(), polygon.target, with(IM::Reconstruction_method::polygon)), "polygon");
  const Pose_mesh plate(IM::folded_plate(6, 3, {2, 4}, {0.3, -0.5}, {1.2, 0.7}));
  for(IM::Reconstruction_method method : general_methods)
    check(plate, Morph(plate.mesh, plate.mesh.points(), plate.target, with(method)), IM::method_name(method));
  check(plate, IM::Deformation_gradient_interpolation<Surface_mesh>(plate.mesh, plate.mesh.points(), plate.target), "gradient");
  check(plate, IM::Linear_interpolation<Surface_mesh>(plate.mesh, plate.mesh.points(), plate.target), "linear");
  // Two morphs built from the same input are identical too.
  const Morph first(plate.mesh, plate.mesh.points(), plate.target), second(plate.mesh, plate.mesh.points(), plate.target);
  first.pose_at(0.6, plate.frame);
  const std::vector<double> a = coordinates(plate.mesh, plate.frame);
  second.pose_at(0.6, plate.frame);
  BOOST_TEST((coordinates(plate.mesh, plate.frame) == a));
}

// ---------------------------------------------------------------------------------------------------------
// Findings of the fuzzer (test/Isometric_morphing/fuzz), each a regression test

BOOST_AUTO_TEST_CASE(fuzz_gradient_baseline_with_a_needle_face)
{
  // Source vertices 0 and 3 are 1e-15 apart, the target's are not: a deformation gradient with condition
  // number 1e15, whose polar decomposition through the eigenvalues of a^T a gave an infinite S^-1, NaN frames.
  const double near_one = 1 + 1e-15;
  const Points source = {{0, 0, near_one}, {near_one, near_one, near_one}, {0, 1, 0}, {0, 0, 1}};
  const Points target = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.25, 0.125, 0.875}};
  const Pose_mesh pm(source, target, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
  const IM::Deformation_gradient_interpolation<Surface_mesh> dg(pm.mesh, pm.mesh.points(), pm.target);
  for(double t : {0.0, 0.5, 1.0, -0.25 + 1.5 * 230 / 255.0}) {  // the fuzzer's t
    dg.pose_at(t, pm.frame);
    BOOST_TEST(all_finite(pm.mesh, pm.frame), "t = " << t);
  }
}

BOOST_AUTO_TEST_CASE(fuzz_coordinates_beyond_the_range_of_double_arithmetic)
{
  // A source vertex at x = 1e300: finite, but its squared lengths overflow; the refined method gave NaN frames.
  // Now refused, as are edges so short that their squares underflow; just inside both bounds works.
  const Points good = hinge_pose(0.4);
  Points huge = good;
  huge[0] = {1e300, 0, 0};
  expect_every_method_refuses(Pose_mesh(huge, good, hinge_triangles), true,
                              {"vertex 0 of the source has a coordinate larger than 1e+60"}, "1e300");
  auto scaled = [](Points pose, double s) {
    for(auto& p : pose)
      for(double& x : p) x *= s;
    return pose;
  };
  expect_every_method_refuses(Pose_mesh(good, scaled(good, 1e-70), hinge_triangles), true,
                              {"the edge between vertices", "long in the target, shorter than 1e-60:"}, "1e-70");
  for(double s : {1e-55, 1e55}) {
    const Pose_mesh pm(scaled(good, s), scaled(hinge_pose(-0.7), s), hinge_triangles);
    for(IM::Reconstruction_method method : general_methods)
      check_finite_and_ends(pm, Morph(pm.mesh, pm.mesh.points(), pm.target, with(method)), "scaled");
    check_finite_and_ends(pm, Morph(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::polygon)), "scaled");
  }
}

BOOST_AUTO_TEST_CASE(a_face_whose_normal_rounds_to_zero)
{
  // Corners a = 0, b, c of face 0 that are not collinear (the exact (b - a) x (c - a) is not zero), so that
  // CGAL::collinear() accepts them, but whose cross product rounds to zero in double. a is put at the first
  // corner of face 0 as the mesh stores it, where the normal is computed.
  const double u = std::ldexp(1.0, -52);
  auto with_face_0 = [&](const Point& b, const Point& c) {
    Pose_mesh pm(hinge_pose(0), hinge_pose(0.3), hinge_triangles);
    const auto h = halfedge(*faces(pm.mesh).begin(), pm.mesh);
    pm.mesh.point(source(h, pm.mesh)) = Point(0, 0, 0);
    pm.mesh.point(target(h, pm.mesh)) = b;
    pm.mesh.point(target(next(h, pm.mesh), pm.mesh)) = c;
    pm.mesh.point(Vertex(3)) = Point(2, 1, 0.5);
    return pm;
  };
  // Long edges: b = (1 + u, 1, 0), c = (3, 3 - 2u, 0) with u = 2^-52; the exact cross product is u - 2u^2,
  // both of its products round to 3.
  const Pose_mesh long_edges = with_face_0(Point(1 + u, 1, 0), Point(3, 3 - 2 * u, 0));
  IM::check_pose(long_edges.mesh, long_edges.mesh.points(), Kernel(), "source");
  expect_every_method_refuses(long_edges, true, {"face 0 (vertices", "is too close to degenerate for double precision"},
                              "normal rounds to zero");
  // b = (1, 1 + u, 0), c = (1 + u, 1 + 2u, 0): b and c are 3e-16 apart, an edge degenerate at the mesh's scale,
  // refused by check_pose() already.
  const Pose_mesh needle = with_face_0(Point(1, 1 + u, 0), Point(1 + u, 1 + 2 * u, 0));
  expect_every_method_refuses(needle, true, {"shorter than 1e-12 of the pose's bounding-box diagonal"}, "needle");
}

BOOST_AUTO_TEST_CASE(edges_degenerate_at_the_mesh_scale_are_refused)
{
  // A 1e-50 edge beside unit edges (absolutely long enough, relatively noise): the tree methods had a relative
  // error of 1 at t = 0. Refused by every method, in either pose, naming the edge; just above 1e-12 of the
  // bounding-box diagonal it is accepted and every frame is finite.
  const Points good = hinge_pose(0.4);
  const double diagonal = std::sqrt(2.0);  // of hinge_pose(0), the unit square with vertex 3 at (1, 1, 0)
  auto with_vertex_3_near_vertex_1 = [&](double distance) {
    Points pose = hinge_pose(0);
    pose[3] = {1, distance, 0};
    return pose;
  };
  // Faces (0, 1, 2), (1, 3, 2): vertex 3 next to vertex 1 makes the edge 1-3 short, face 1 a needle.
  expect_every_method_refuses(Pose_mesh(with_vertex_3_near_vertex_1(1e-50), good, hinge_triangles), true,
                              {"the edge between vertices 1 and 3", "1e-50 long in the source",
                               "shorter than 1e-12 of the pose's bounding-box diagonal"},
                              "1e-50 edge in the source");
  expect_every_method_refuses(Pose_mesh(good, with_vertex_3_near_vertex_1(1e-13), hinge_triangles), false,
                              {"the edge between vertices 1 and 3", "in the target", "1e-12 of the pose's"},
                              "1e-13 edge in the target");
  const Pose_mesh below(with_vertex_3_near_vertex_1(0.5e-12 * diagonal), good, hinge_triangles);
  expect_invalid([&] { IM::check_pose(below.mesh, below.mesh.points(), Kernel(), "source"); },
                 {"edge between vertices 1 and 3"}, "half the bound");
  const Pose_mesh above(with_vertex_3_near_vertex_1(2e-12 * diagonal), good, hinge_triangles);
  IM::check_pose(above.mesh, above.mesh.points(), Kernel(), "source");
  for(IM::Reconstruction_method method : general_methods) {
    const Morph morph(above.mesh, above.mesh.points(), above.target, with(method));
    for(double t : {0.0, 0.5, 1.0}) {
      morph.pose_at(t, above.frame);
      BOOST_TEST(all_finite(above.mesh, above.frame), IM::method_name(method) << " at t = " << t);
    }
  }
  // The rule follows the scale: the hinge at 1e-40 is accepted (all its edges are about 1e-40 long).
  Points tiny = hinge_pose(0.4);
  for(auto& p : tiny)
    for(double& x : p) x *= 1e-40;
  const Pose_mesh small(tiny, tiny, hinge_triangles);
  IM::check_pose(small.mesh, small.mesh.points(), Kernel(), "source");
}
