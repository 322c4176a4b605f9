// The shape space: coordinates of one pose, and the interpolation of lengths, normals and rigid motions.
#define BOOST_TEST_MODULE shape_space
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace test;

namespace {

Eigen::Vector3d random_unit(std::mt19937& random)
{
  std::normal_distribution<double> normal;
  return Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

} // namespace

BOOST_AUTO_TEST_CASE(slerp_matches_the_paper_formula)
{
  std::mt19937 random(7);
  for(int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d n0 = random_unit(random), n1 = random_unit(random), hinge = random_unit(random);
    const IM::Direction_interpolation path(n0, n1, hinge);
    const double theta = angle_between(n0, n1);
    BOOST_TEST(std::abs(path.angle() - theta) < 1e-12);
    for(double t = 0; t <= 1.0; t += 0.125) {
      // The paper's slerp, computed independently.
      const Eigen::Vector3d expected =
        (std::sin((1 - t) * theta) * n0 + std::sin(t * theta) * n1) / std::sin(theta);
      const Eigen::Vector3d n = path.at(t);
      BOOST_TEST((n - expected).norm() < 1e-10);
      BOOST_TEST(std::abs(n.norm() - 1) < 1e-14);
    }
    BOOST_TEST((path.at(0) - n0).norm() < 1e-15);
    BOOST_TEST((path.at(1) - n1).norm() < 1e-14);
  }
}

BOOST_AUTO_TEST_CASE(nearly_equal_directions_interpolate_without_nan)
{
  std::mt19937 random(3);
  for(double perturbation : {0.0, 1e-300, 1e-15, 1e-12, 1e-10, 1e-8}) {
    const Eigen::Vector3d n0 = random_unit(random);
    const Eigen::Vector3d n1 = (n0 + perturbation * random_unit(random)).normalized();
    const IM::Direction_interpolation path(n0, n1, random_unit(random));
    for(double t = 0; t <= 1.0; t += 0.25) {
      const Eigen::Vector3d n = path.at(t);
      BOOST_TEST(n.allFinite());
      BOOST_TEST(std::abs(n.norm() - 1) < 1e-14);
      BOOST_TEST((n - n0).norm() <= (n1 - n0).norm() + 1e-15);
    }
    BOOST_TEST((path.at(1) - n1).norm() < 1e-15);
  }
}

BOOST_AUTO_TEST_CASE(antipodal_directions_turn_about_the_hinge)
{
  std::mt19937 random(11);
  for(int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d n0 = random_unit(random);
    Eigen::Vector3d hinge = random_unit(random);
    hinge = (hinge - hinge.dot(n0) * n0).normalized();  // a hinge edge lies in its face: orthogonal to n0
    const IM::Direction_interpolation path(n0, -n0, hinge);
    for(double t = 0; t <= 1.0; t += 0.1) {
      const Eigen::Vector3d expected = Eigen::AngleAxisd(t * CGAL_PI, hinge) * n0;
      BOOST_TEST((path.at(t) - expected).norm() < 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(nearly_antipodal_directions_are_continuous_and_exact_at_the_ends)
{
  std::mt19937 random(5);
  for(double gap : {1e-15, 1e-12, 1e-9, 1e-7, 5e-7}) {
    const Eigen::Vector3d n0 = random_unit(random), hinge = n0.unitOrthogonal();
    const Eigen::Vector3d n1 = Eigen::AngleAxisd(CGAL_PI - gap, random_unit(random).cross(n0).normalized()) * n0;
    const IM::Direction_interpolation path(n0, n1, hinge);
    BOOST_TEST((path.at(0) - n0).norm() < 1e-15);
    BOOST_TEST((path.at(1) - n1).norm() < 1e-12);
    Eigen::Vector3d previous = path.at(0);
    for(int k = 1; k <= 1000; ++k) {
      const Eigen::Vector3d n = path.at(k / 1000.0);
      BOOST_TEST(n.allFinite());
      BOOST_TEST(std::abs(n.norm() - 1) < 1e-14);
      BOOST_TEST((n - previous).norm() < 4e-3);  // pi / 1000 per step, at constant speed
      previous = n;
    }
  }
  // A hinge parallel to the normal still gives a deterministic, finite path.
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const IM::Direction_interpolation degenerate(z, -z, z);
  BOOST_TEST(degenerate.at(0.5).allFinite());
  BOOST_TEST(std::abs(degenerate.at(0.5).dot(z)) < 1e-15);
}

BOOST_AUTO_TEST_CASE(shape_space_point_of_a_polygon)
{
  const IM::Pose_pair pair = IM::random_bent_polygon(25, 4);
  Pose_mesh pm(pair);
  const Surface_mesh& mesh = pm.mesh;
  const Surface_mesh::Face_index root = *std::next(faces(mesh).begin(), 7);
  const IM::Shape_space_point<Surface_mesh> point(mesh, mesh.points(), root);

  BOOST_TEST(point.dimension() == 4 * 25 - 7);
  const std::vector<double> coordinates = point.coordinates();
  BOOST_TEST(coordinates.size() == point.dimension());

  // Lengths agree with PMP's edge_length; normals are unit, in the canonical frame.
  std::size_t k = 0;
  for(auto e : edges(mesh)) {
    BOOST_TEST(std::abs(coordinates[k++] - CGAL::Polygon_mesh_processing::edge_length(e, mesh)) < 1e-15);
  }
  const IM::internal::Canonical_frame& frame = point.canonical_frame();
  for(auto f : faces(mesh)) {
    const auto h = halfedge(f, mesh);
    const Eigen::Vector3d p = vec(mesh.point(source(h, mesh))), q = vec(mesh.point(target(h, mesh))),
                          r = vec(mesh.point(target(next(h, mesh), mesh)));
    const Eigen::Vector3d world_normal = (q - p).cross(r - p).normalized();
    BOOST_TEST((point.normal_vector(f) - frame.rotation * world_normal).norm() < 1e-14);
    const double theta = coordinates[k++], phi = coordinates[k++];
    const Eigen::Vector3d from_angles(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                      std::cos(theta));
    BOOST_TEST((from_angles - point.normal_vector(f)).norm() < 1e-7);  // acos loses digits near the poles
  }

  // The canonical frame: first vertex at the origin, first edge on +x, the root face in the xy-plane, normal +z.
  const auto h = halfedge(root, mesh);
  const Eigen::Vector3d a = frame.to_canonical(vec(mesh.point(source(h, mesh))));
  const Eigen::Vector3d b = frame.to_canonical(vec(mesh.point(target(h, mesh))));
  const Eigen::Vector3d c = frame.to_canonical(vec(mesh.point(target(next(h, mesh), mesh))));
  BOOST_TEST(a.norm() < 1e-15);
  BOOST_TEST(std::abs(b.y()) + std::abs(b.z()) < 1e-14);
  BOOST_TEST(b.x() > 0);
  BOOST_TEST(std::abs(c.z()) < 1e-14);
  BOOST_TEST(c.y() > 0);
  BOOST_TEST(point.spherical_normal(root).first < 1e-7);
}

BOOST_AUTO_TEST_CASE(shape_space_point_ignores_rigid_motion)
{
  const IM::Pose_pair pair = IM::random_bent_polygon(18, 9);
  Pose_mesh pm(pair);
  Surface_mesh& mesh = pm.mesh;
  const Eigen::AngleAxisd turn(2.0, Eigen::Vector3d(1, -2, 0.5).normalized());
  for(auto v : vertices(mesh)) {
    const Eigen::Vector3d p = turn * vec(mesh.point(v)) + Eigen::Vector3d(10, -3, 7);
    put(pm.frame, v, Point(p.x(), p.y(), p.z()));
  }
  const auto root = *faces(mesh).begin();
  const IM::Shape_space_point<Surface_mesh> original(mesh, mesh.points(), root), moved(mesh, pm.frame, root);
  for(auto e : edges(mesh)) BOOST_TEST(std::abs(original.length(e) - moved.length(e)) < 1e-12);
  // Compared as vectors: the azimuth of a normal near +z (the root's) is not a stable number.
  for(auto f : faces(mesh)) BOOST_TEST((original.normal_vector(f) - moved.normal_vector(f)).norm() < 1e-12);
}
