// Polygon faces: triangulate_polygon_faces() and check_polygon_soup() on quads and n-gons.
#define BOOST_TEST_MODULE polygon_faces
#include <boost/test/unit_test.hpp>

#include "polygon_mesh_pairs.h"

#include <set>
#include <string>
#include <utility>

using namespace test;

namespace {

typedef IM::Polygon_triangulation<Point> Triangulation;

// The edges of a mesh as sorted vertex index pairs.
std::set<std::pair<std::size_t, std::size_t> > edge_set(const Surface_mesh& mesh)
{
  std::set<std::pair<std::size_t, std::size_t> > result;
  for(auto e : edges(mesh)) {
    const std::size_t a = source(halfedge(e, mesh), mesh).idx(), b = target(halfedge(e, mesh), mesh).idx();
    result.insert(std::minmax(a, b));
  }
  return result;
}

// The message of the Invalid_input that triangulating `pair` throws (empty if none).
std::string refusal(const Polygon_pose_pair& pair)
{
  const Polygon_pose_mesh pm(pair);
  try {
    IM::triangulate_polygon_faces(pm.mesh, pm.target);
  } catch(const IM::Invalid_input& e) {
    return e.what();
  }
  return std::string();
}

void expect_refused(const Polygon_pose_pair& pair, const std::vector<std::string>& parts)
{
  const std::string message = refusal(pair);
  BOOST_TEST_INFO("message: " << message);
  BOOST_CHECK(!message.empty());
  for(const std::string& part : parts) {
    BOOST_TEST_INFO("expected part: " << part);
    BOOST_CHECK(message.find(part) != std::string::npos);
  }
}

// One quad (vertices 0..3) with the corners `source`, `target` (x, y in the plane z = 0, or 3D).
Polygon_pose_pair one_quad(const Points& source, const Points& target)
{
  return Polygon_pose_pair{source, target, {{0, 1, 2, 3}}};
}

const Points unit_square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
// Arrowheads: only the diagonal from the reflex corner (0 or 1) stays inside.
const Points dart_reflex_at_0{{1, 0, 0}, {2, 1, 0}, {0, 0, 0}, {2, -1, 0}};
const Points dart_reflex_at_1{{2, -1, 0}, {1, 0, 0}, {2, 1, 0}, {0, 0, 0}};

} // namespace

BOOST_AUTO_TEST_CASE(convex_faces_become_the_fans_from_their_first_corners)
{
  for(const Polygon_pose_pair& pair : {bent_quad_strip(7), closed_quad_box(2), mixed_polygon_disk()}) {
    const Polygon_pose_mesh pm(pair);
    const Triangulation triangulation = IM::triangulate_polygon_faces(pm.mesh, pm.target);
    const Polygons expected = fans_from_first_corners(pair.faces);
    std::size_t polygons = 0;
    for(const auto& face : pair.faces) polygons += face.size() > 3;
    BOOST_CHECK_EQUAL(triangulation.triangulated_faces, polygons);
    BOOST_REQUIRE_EQUAL(num_faces(triangulation.triangles), expected.size());
    BOOST_REQUIRE_EQUAL(num_vertices(triangulation.triangles), pair.source.size());
    // Face by face the expected triangle (up to rotation: the mesh starts a face where it likes).
    std::size_t i = 0;
    for(auto f : faces(triangulation.triangles)) {
      std::vector<std::size_t> corners;
      for(auto v : vertices_around_face(halfedge(f, triangulation.triangles), triangulation.triangles))
        corners.push_back(v.idx());
      std::vector<std::size_t> wanted = expected[i++];
      std::rotate(wanted.begin(), std::find(wanted.begin(), wanted.end(), corners[0]), wanted.end());
      BOOST_CHECK(corners == wanted);
    }
    // The same vertices, with the source pose.
    for(auto v : vertices(pm.mesh)) BOOST_CHECK(triangulation.triangles.point(v) == pm.mesh.point(v));
    BOOST_CHECK(CGAL::is_triangle_mesh(triangulation.triangles));
    BOOST_CHECK(pm.mesh.is_valid() && triangulation.triangles.is_valid());
  }
}

BOOST_AUTO_TEST_CASE(a_non_convex_face_takes_the_first_corner_whose_diagonals_stay_inside)
{
  const Polygon_pose_mesh pm(one_quad(dart_reflex_at_1, dart_reflex_at_1));
  const Triangulation triangulation = IM::triangulate_polygon_faces(pm.mesh, pm.target);
  const auto edges_of = edge_set(triangulation.triangles);
  BOOST_CHECK(edges_of.count({1, 3}) == 1);  // the diagonal inside
  BOOST_CHECK(edges_of.count({0, 2}) == 0);  // the one outside
  // In the other dart the first corner's fan is inside.
  const Polygon_pose_mesh other(one_quad(dart_reflex_at_0, unit_square));
  BOOST_CHECK(edge_set(IM::triangulate_polygon_faces(other.mesh, other.target).triangles).count({0, 2}) == 1);
}

BOOST_AUTO_TEST_CASE(faces_without_diagonals_inside_in_both_poses_are_refused)
{
  // Each dart has one inside diagonal, not the same one: no triangulation serves both poses.
  expect_refused(one_quad(dart_reflex_at_0, dart_reflex_at_1),
                 {"face 0 (vertices 0, 1, 2, 3)", "same diagonals in both poses", "split it"});
  // A bow tie in the target (it crosses itself): no diagonal inside it.
  expect_refused(one_quad(unit_square, {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}),
                 {"face 0 (vertices 0, 1, 2, 3)", "in the target", "non-convex or too non-planar"});
  // Non-planar: a pentagon whose corners alternate in height, its target a pentagram lifted the same way (it
  // winds twice around its normal); a non-planar pentagon in the source is fine.
  Points pentagon, pentagram;
  for(int k = 0; k < 5; ++k) {
    const double z = 0.3 * (k % 2), a = 72.0 * k * CGAL_PI / 180, b = 144.0 * k * CGAL_PI / 180;
    pentagon.push_back({std::cos(a), std::sin(a), z});
    pentagram.push_back({std::cos(b), std::sin(b), z});
  }
  expect_refused(Polygon_pose_pair{pentagon, pentagram, {{0, 1, 2, 3, 4}}}, {"face 0 (vertices 0, 1, 2, 3, 4)", "in the target"});
  BOOST_CHECK(refusal(Polygon_pose_pair{pentagon, pentagon, {{0, 1, 2, 3, 4}}}).empty());
  // An L-shaped hexagon is fine; a comb (no corner sees all of it) is refused in the source.
  const Points comb{{0, 0, 0}, {5, 0, 0}, {5, 3, 0}, {4, 3, 0}, {4, 1, 0}, {3, 1, 0}, {3, 3, 0}, {2, 3, 0}, {2, 1, 0},
                    {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};
  Polygon_pose_pair comb_pair{comb, comb, {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}}};
  expect_refused(comb_pair, {"face 0 (vertices 0, 1, 2,", "in the source"});
  const Points ell{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  BOOST_CHECK(refusal(Polygon_pose_pair{ell, ell, {{0, 1, 2, 3, 4, 5}}}).empty());
}

BOOST_AUTO_TEST_CASE(degenerate_faces_are_refused)
{
  expect_refused(one_quad(unit_square, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}),
                 {"face 0 (vertices 0, 1, 2, 3) is degenerate in the target (its corners are collinear)"});
  expect_refused(one_quad({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {-1, -1, -1}}, unit_square),
                 {"face 0 (vertices 0, 1, 2, 3) is degenerate in the source"});
  // A quad with two corners at one point (the others apart) has no fan inside it.
  expect_refused(one_quad(unit_square, {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}}), {"face 0", "in the target"});
}

BOOST_AUTO_TEST_CASE(a_diagonal_that_is_already_an_edge_is_not_added)
{
  // Two quads with the same four vertices, glued along their whole boundary (a closed pillow): the second one's
  // first-corner fan (from vertex 2) would add the diagonal 2-0 of the first (an edge of three triangles), so it
  // takes the fan from its next corner, vertex 1: a tetrahedron.
  const Points square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const Points lifted{{0, 0, 0}, {1, 0, 0.5}, {1, 1, 0}, {0, 1, 0.5}};
  const Polygon_pose_mesh pm(Polygon_pose_pair{square, lifted, {{0, 1, 2, 3}, {2, 1, 0, 3}}});
  const Triangulation triangulation = IM::triangulate_polygon_faces(pm.mesh, pm.target);
  BOOST_CHECK(triangulation.triangles.is_valid());
  const auto edges_of = edge_set(triangulation.triangles);
  BOOST_CHECK_EQUAL(edges_of.size(), 6u);  // 4 sides and 2 different diagonals
  BOOST_CHECK(edges_of.count({0, 2}) == 1 && edges_of.count({1, 3}) == 1);
  BOOST_CHECK(CGAL::is_closed(triangulation.triangles));
}

BOOST_AUTO_TEST_CASE(the_morph_of_the_triangulation_is_the_morph_of_the_mesh_triangulated_beforehand)
{
  for(const Polygon_pose_pair& pair : {bent_quad_strip(7), closed_quad_box(2), mixed_polygon_disk()}) {
    const Polygon_pose_mesh pm(pair);
    const Triangulation triangulation = IM::triangulate_polygon_faces(pm.mesh, pm.target);
    const IM::Isometric_morph<Surface_mesh> morph(triangulation.triangles, triangulation.triangles.points(), pm.target);
    // The same pair as a triangle soup triangulated here.
    const Polygon_pose_mesh before(Polygon_pose_pair{pair.source, pair.target, fans_from_first_corners(pair.faces)});
    const IM::Isometric_morph<Surface_mesh> reference(before.mesh, before.mesh.points(), before.target);
    BOOST_CHECK(morph.method() == reference.method());
    Surface_mesh frame = pm.mesh, reference_frame = before.mesh;
    const double scale = bounding_box_diagonal(pm.mesh, pm.mesh.points());
    for(double t : {0.0, 0.3, 0.5, 1.0}) {
      morph.pose_at(t, frame.points());  // straight into a copy of the polygon mesh: same vertices
      reference.pose_at(t, reference_frame.points());
      BOOST_TEST_INFO("t = " << t << ", " << pair.faces.size() << " faces");
      BOOST_CHECK_LE(max_distance(frame, frame.points(), reference_frame.points()), 1e-12 * scale);
    }
    BOOST_CHECK_EQUAL(num_faces(frame), pair.faces.size());  // the frame keeps the polygon faces
  }
}

BOOST_AUTO_TEST_CASE(the_bent_quad_strip_morphs_exactly_and_its_quads_stay_planar)
{
  const Polygon_pose_pair pair = bent_quad_strip(9);
  const Polygon_pose_mesh pm(pair);
  const Triangulation triangulation = IM::triangulate_polygon_faces(pm.mesh, pm.target);
  BOOST_REQUIRE(IM::is_triangulated_polygon(triangulation.triangles));
  const IM::Isometric_morph<Surface_mesh> morph(triangulation.triangles, triangulation.triangles.points(), pm.target,
                                                IM::parameters::reconstruction_method(IM::Reconstruction_method::polygon));
  Surface_mesh frame = pm.mesh;
  for(double t : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    morph.pose_at(t, frame.points());
    BOOST_TEST_INFO("t = " << t);
    // Every edge of the triangulation (sides and diagonals) keeps its length, measured here.
    double worst = 0;
    for(auto e : edges(triangulation.triangles)) {
      const auto h = halfedge(e, triangulation.triangles);
      const Vertex a = source(h, triangulation.triangles), b = target(h, triangulation.triangles);
      const double before = (vec(pm.mesh.point(a)) - vec(pm.mesh.point(b))).norm();
      worst = std::max(worst, std::abs((vec(frame.point(a)) - vec(frame.point(b))).norm() - before) / before);
    }
    BOOST_CHECK_LE(worst, 1e-9);
    // Every quad stays planar: its fourth corner on the plane of the other three.
    for(const auto& quad : pair.faces) {
      const auto p = [&](std::size_t k) { return vec(frame.point(Vertex(Surface_mesh::size_type(quad[k])))); };
      const Eigen::Vector3d normal = (p(1) - p(0)).cross(p(2) - p(0)).normalized();
      BOOST_CHECK_LE(std::abs(normal.dot(p(3) - p(0))), 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(polygon_soups_with_any_face_degree_are_checked)
{
  auto check = [](const Points& points, const Polygons& faces) {
    std::vector<Point> corners;
    for(const auto& p : points) corners.emplace_back(p[0], p[1], p[2]);
    IM::check_polygon_soup(corners, faces);
  };
  const Polygon_pose_pair disk = mixed_polygon_disk();
  BOOST_CHECK_NO_THROW(check(disk.source, disk.faces));
  const Polygon_pose_pair box = closed_quad_box(3);
  BOOST_CHECK_NO_THROW(check(box.source, box.faces));
  auto refused = [&](const Points& points, const Polygons& faces, const std::string& part) {
    try {
      check(points, faces);
    } catch(const IM::Invalid_input& e) {
      BOOST_TEST_INFO("message: " << e.what());
      BOOST_CHECK(std::string(e.what()).find(part) != std::string::npos);
      return;
    }
    BOOST_ERROR("not refused: " << part);
  };
  refused(unit_square, {{0, 1, 2, 1}}, "face 0 uses vertex 1 twice");
  refused(unit_square, {{0, 1}, {0, 1, 2, 3}}, "face 0 has 2 corners, a face needs at least 3");
  refused(unit_square, {{0, 1, 2, 3}, {0, 1, 2}}, "both run from vertex 0 to vertex 1");
  refused({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}}, {{0, 1, 2, 3}}, "vertex 4 belongs to no face");
}
