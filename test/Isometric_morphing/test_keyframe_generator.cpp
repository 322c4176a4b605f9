// The folding strip animation of generators.h, the ground truth of the keyframe benchmark: isometric at every
// instant, a triangulated polygon, the hinges at their prescribed angles, smooth in time, one animation per seed.
#define BOOST_TEST_MODULE keyframe_generator
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <algorithm>
#include <cmath>

using namespace test;

namespace {

Eigen::Vector3d at(const Points& points, std::size_t v)
{
  return Eigen::Vector3d(points[v][0], points[v][1], points[v][2]);
}

// The largest |length - rest length| over the edges of all triangles.
double largest_length_change(const IM::Folding_strip_animation& animation, const Points& pose)
{
  double change = 0;
  for(const auto& f : animation.triangles)
    for(int i = 0; i < 3; ++i) {
      const std::size_t a = f[i], b = f[(i + 1) % 3];
      change = std::max(change, std::abs((at(pose, a) - at(pose, b)).norm() -
                                         (at(animation.rest, a) - at(animation.rest, b)).norm()));
    }
  return change;
}

Eigen::Vector3d unit_normal(const Points& pose, const std::array<std::size_t, 3>& f)
{
  return (at(pose, f[1]) - at(pose, f[0])).cross(at(pose, f[2]) - at(pose, f[0])).normalized();
}

double largest_distance(const Points& a, const Points& b)
{
  double d = 0;
  for(std::size_t v = 0; v < a.size(); ++v) d = std::max(d, (at(a, v) - at(b, v)).norm());
  return d;
}

} // namespace

BOOST_AUTO_TEST_CASE(every_pose_is_isometric_to_the_rest_shape)
{
  const IM::Folding_strip_animation animation = IM::folding_strip_animation(30, 1);
  BOOST_TEST(animation.rest.size() == 62u);
  BOOST_TEST(animation.triangles.size() == 60u);
  for(int k = -20; k <= 220; ++k) {
    const double t = k / 200.0;
    const Points pose = animation.pose(t);
    BOOST_TEST_REQUIRE(pose.size() == animation.rest.size());
    BOOST_TEST(largest_length_change(animation, pose) < 1e-12, "t = " << t);
  }
}

BOOST_AUTO_TEST_CASE(the_hinges_fold_by_their_angles)
{
  // Independently of how pose() builds the strip: the angle between the normals of triangles i and i + 1 is
  // |phi_i(t)| (amplitudes are below pi / 2), and the animation really bends (not all angles near 0).
  const IM::Folding_strip_animation animation = IM::folding_strip_animation(12, 7);
  double largest_angle = 0;
  for(int k = 0; k <= 40; ++k) {
    const double t = k / 40.0;
    const Points pose = animation.pose(t);
    for(std::size_t i = 0; i + 1 < animation.triangles.size(); ++i) {
      const double between = std::acos(std::clamp(
        unit_normal(pose, animation.triangles[i]).dot(unit_normal(pose, animation.triangles[i + 1])), -1.0, 1.0));
      BOOST_TEST(std::abs(between - std::abs(animation.hinge_angle(i, t))) < 1e-7, "t = " << t << ", hinge " << i);
      largest_angle = std::max(largest_angle, between);
    }
  }
  BOOST_TEST(largest_angle > 0.3);
}

BOOST_AUTO_TEST_CASE(the_strip_is_a_triangulated_polygon)
{
  const IM::Folding_strip_animation animation = IM::folding_strip_animation(20, 3);
  // Consecutive triangles share one edge (the dual graph is a path through all of them).
  for(std::size_t i = 0; i + 1 < animation.triangles.size(); ++i) {
    int shared = 0;
    for(std::size_t a : animation.triangles[i])
      shared += int(std::count(animation.triangles[i + 1].begin(), animation.triangles[i + 1].end(), a));
    BOOST_TEST(shared == 2, "triangles " << i << " and " << i + 1);
  }
  Surface_mesh mesh;
  IM::make_mesh(animation.pose(0.25), animation.triangles, mesh);
  BOOST_TEST(IM::is_triangulated_polygon(mesh));
  auto later = mesh.add_property_map<Vertex, Point>("v:later").first;
  IM::set_pose(mesh, animation.pose(0.75), later);
  BOOST_CHECK_NO_THROW(IM::check_triangulated_polygon(mesh, mesh.points(), later, Kernel()));

  // The exact morph of Theorem 1 between two of its poses keeps every length (it applies to the strip).
  const IM::Isometric_morph<Surface_mesh> morph(mesh, mesh.points(), later);
  BOOST_TEST(morph.method() == IM::Reconstruction_method::polygon);
  auto frame = mesh.add_property_map<Vertex, Point>("v:frame").first;
  morph.pose_at(0.5, frame);
  Points half;
  for(Vertex v : vertices(mesh)) half.push_back({frame[v].x(), frame[v].y(), frame[v].z()});
  BOOST_TEST(largest_length_change(animation, half) < 1e-9);
}

BOOST_AUTO_TEST_CASE(poses_change_smoothly)
{
  // Central differences at steps h and h / 2 agree to O(h^2) relative to the speed where the motion is smooth
  // (here below 100 h^2), and the steps just before and just after t to O(h) (below 5%); a jump, or a kink at
  // or next to t, would make them differ by O(1) of it. The strip really moves.
  const IM::Folding_strip_animation animation = IM::folding_strip_animation(16, 5);
  const double h = 1e-3;
  auto velocity = [&](double t, double step, std::size_t v) {
    return ((at(animation.pose(t + step), v) - at(animation.pose(t - step), v)) / (2 * step)).eval();
  };
  auto step = [&](double from, double to, std::size_t v) {
    return (at(animation.pose(to), v) - at(animation.pose(from), v)).eval();
  };
  double largest_speed = 0, largest_disagreement = 0, largest_kink = 0;
  for(int k = 0; k <= 50; ++k) {
    const double t = k / 50.0;
    for(std::size_t v = 0; v < animation.rest.size(); ++v) {
      const Eigen::Vector3d d = velocity(t, h, v);
      largest_disagreement = std::max(largest_disagreement, (d - velocity(t, h / 2, v)).norm());
      largest_speed = std::max(largest_speed, d.norm());
      largest_kink = std::max(largest_kink, (step(t, t + h, v) - step(t - h, t, v)).norm() / h);
    }
  }
  BOOST_TEST(largest_kink < 0.05 * largest_speed);
  BOOST_TEST(largest_disagreement < 100 * h * h * largest_speed);
  BOOST_TEST(largest_speed < 100.0);
  BOOST_TEST(largest_distance(animation.pose(0), animation.pose(0.5)) > 0.5);
}

BOOST_AUTO_TEST_CASE(one_animation_per_seed)
{
  const IM::Folding_strip_animation a = IM::folding_strip_animation(10, 42), b = IM::folding_strip_animation(10, 42);
  const IM::Folding_strip_animation c = IM::folding_strip_animation(10, 43);
  BOOST_TEST(a.triangles == b.triangles);
  BOOST_TEST(a.triangles == c.triangles);
  for(double t : {0.0, 0.3, 1.0}) {
    BOOST_TEST(a.pose(t) == b.pose(t));
    BOOST_TEST(largest_distance(a.pose(t), c.pose(t)) > 1e-3);
  }
  BOOST_TEST(a.rest == b.rest);
}

BOOST_AUTO_TEST_CASE(an_empty_animation_has_empty_poses)
{
  BOOST_TEST(IM::folding_strip_animation(0, 1).pose(0.5).empty());
  BOOST_TEST(IM::folding_strip_animation(0, 1).triangles.empty());
  BOOST_TEST(IM::Folding_strip_animation().pose(0.3).empty());
  BOOST_TEST(IM::folding_strip_animation(1, 1).pose(0.3).size() == 4u);
}
