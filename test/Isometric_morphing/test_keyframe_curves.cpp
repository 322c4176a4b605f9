// The shape-space curves of a keyframe path (internal/Keyframe_curves.h): through the keys, C1 at every key,
// today's two-pose morph bit for bit with two keys, and valid triangles at every time.
#define BOOST_TEST_MODULE keyframe_curves
#include <boost/test/unit_test.hpp>

#include <CGAL/Isometric_morphing/internal/Keyframe_curves.h>

#include <Eigen/Geometry>

#include <functional>
#include <limits>
#include <random>

namespace IM = CGAL::Isometric_morphing;
using IM::internal::Key_timeline;
using IM::internal::Keyframe_direction_curve;
using IM::internal::Keyframe_length_curve;
typedef std::vector<std::array<std::uint32_t, 3> > Face_edges;

namespace {

// Times 0 = t_0 < ... < t_K-1 = 1 with durations between 0.5 and 2 of the mean.
std::vector<double> random_times(std::size_t K, std::mt19937& rng)
{
  std::uniform_real_distribution<double> duration(0.5, 2.0);
  std::vector<double> times{0.0};
  for(std::size_t k = 1; k < K; ++k) times.push_back(times.back() + duration(rng));
  for(double& t : times) t /= times.back();
  return times;
}

// `faces` separate triangles (edges 3f, 3f+1, 3f+2) whose lengths are those of random triangles, in K keys.
std::vector<std::vector<double> > random_triangle_lengths(std::size_t faces, std::size_t K, std::mt19937& rng,
                                                          Face_edges& face_edges)
{
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  face_edges.clear();
  for(std::uint32_t f = 0; f < faces; ++f) face_edges.push_back({3 * f, 3 * f + 1, 3 * f + 2});
  std::vector<std::vector<double> > keys(K);
  for(auto& key : keys)
    for(std::size_t f = 0; f < faces; ++f) {
      Eigen::Vector3d p[3];
      for(auto& q : p) q = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
      for(int i = 0; i < 3; ++i) key.push_back((p[(i + 1) % 3] - p[(i + 2) % 3]).norm());
    }
  return keys;
}

Eigen::Vector3d random_unit(std::mt19937& rng)
{
  std::normal_distribution<double> gauss;
  return Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
}

std::vector<IM::Direction_interpolation> chained_slerps(const std::vector<Eigen::Vector3d>& keys, std::mt19937& rng)
{
  std::vector<IM::Direction_interpolation> segments;
  for(std::size_t k = 0; k + 1 < keys.size(); ++k) segments.emplace_back(keys[k], keys[k + 1], random_unit(rng));
  return segments;
}

double smallest_slack(const std::vector<double>& l, const Face_edges& face_edges)
{
  double smallest = std::numeric_limits<double>::infinity();
  for(const auto& f : face_edges)
    for(int i = 0; i < 3; ++i) smallest = std::min(smallest, l[f[(i + 1) % 3]] + l[f[(i + 2) % 3]] - l[f[i]]);
  return smallest;
}

void expect_refusal(const std::function<void()>& f, const std::string& part)
{
  try {
    f();
    BOOST_ERROR("not refused: " << part);
  } catch(const IM::Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find(part) != std::string::npos, e.what());
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(bad_keys_are_refused_naming_the_key)
{
  expect_refusal([] { Key_timeline({0.0}); }, "at least two keys, not 1");
  expect_refusal([] { Key_timeline({0.0, 0.5, 0.5, 1.0}); }, "key 2 (0.5) is not greater than the time of key 1");
  expect_refusal([] { Key_timeline({0.0, std::nan(""), 1.0}); }, "key 1 is not a finite number");
  const Key_timeline timeline({0.0, 0.25, 1.0});
  expect_refusal([&] { timeline.locate(1.5); }, "outside the keys' times [0, 1]");
  expect_refusal([&] { timeline.locate(std::nan("")); }, "outside");
  BOOST_TEST(Key_timeline::uniform(7).time(6) == 1.0);
  BOOST_TEST(timeline.locate(0.25).segment == 1u);
  BOOST_TEST(timeline.locate(0.25).u == 0.0);
  BOOST_TEST(timeline.locate(1.0).segment == 1u);
  BOOST_TEST(timeline.locate(1.0).u == 1.0);

  const Face_edges face{{0, 1, 2}};
  expect_refusal([&] { Keyframe_length_curve(timeline, {{1, 1, 1}, {1, 1, 1}}, face); }, "2 keys of lengths for 3");
  expect_refusal([&] { Keyframe_length_curve(timeline, {{1, 1, 1}, {1, 1}, {1, 1, 1}}, face); },
                 "key 1 has 2 edge lengths");
  expect_refusal([&] { Keyframe_length_curve(timeline, {{1, 1, 1}, {1, 1, 1}, {1, 1, 2}}, face); },
                 "key 2 violate the triangle inequality");
}

BOOST_AUTO_TEST_CASE(two_keys_are_the_two_pose_morph_bit_for_bit)
{
  std::mt19937 rng(3);
  Face_edges face_edges;
  const auto keys = random_triangle_lengths(50, 2, rng, face_edges);
  const Key_timeline timeline({0.0, 1.0});
  const Keyframe_length_curve lengths(timeline, keys, face_edges);
  std::vector<Eigen::Vector3d> n0, n1;
  for(int i = 0; i < 50; ++i) {
    n0.push_back(random_unit(rng));
    n1.push_back(i % 10 == 0 ? Eigen::Vector3d(-n0.back()) : random_unit(rng));  // the antipodal rule too
  }
  for(int step = 0; step <= 64; ++step) {
    const double t = step / 64.0;
    for(std::size_t e = 0; e < keys[0].size(); ++e)
      BOOST_TEST(lengths.length(e, t) == IM::interpolate_length(keys[0][e], keys[1][e], t));
    for(std::size_t i = 0; i < n0.size(); ++i) {
      const IM::Direction_interpolation slerp(n0[i], n1[i], Eigen::Vector3d::UnitX());
      const Keyframe_direction_curve curve(timeline, {slerp});
      BOOST_TEST((curve.at(t).array() == slerp.at(t).array()).all());
    }
  }
}

BOOST_AUTO_TEST_CASE(keys_are_passed_and_the_velocity_is_continuous_at_every_key)
{
  std::mt19937 rng(11);
  const std::size_t K = 6;
  const Key_timeline timeline(random_times(K, rng));
  Face_edges face_edges;
  const auto keys = random_triangle_lengths(40, K, rng, face_edges);
  const Keyframe_length_curve lengths(timeline, keys, face_edges);
  double largest_secant_jump = 0;
  for(std::size_t e = 0; e < keys[0].size(); ++e)
    for(std::size_t k = 0; k < K; ++k) {
      BOOST_TEST(lengths.length(e, timeline.time(k)) == keys[k][e]);
      if(k == 0 || k + 1 == K) continue;
      const double before = lengths.velocity(e, k - 1, 1.0), after = lengths.velocity(e, k, 0.0);
      BOOST_TEST(std::abs(before - after) <= 1e-12 * (1 + std::abs(after)));
      const double secant_before = (keys[k][e] - keys[k - 1][e]) / timeline.duration(k - 1);
      const double secant_after = (keys[k + 1][e] - keys[k][e]) / timeline.duration(k);
      largest_secant_jump = std::max(largest_secant_jump, std::abs(secant_after - secant_before));
    }
  // Chaining two-pose morphs would kink here: the test is not trivially met.
  BOOST_TEST(largest_secant_jump > 0.5);
  // The analytic velocity is the derivative of the lengths (central differences inside segments).
  for(std::size_t e = 0; e < keys[0].size(); e += 7)
    for(double t : {0.1, 0.37, 0.52, 0.81}) {
      const Key_timeline::Location at = timeline.locate(t);
      const double h = 1e-6;
      const double difference = (lengths.length(e, t + h) - lengths.length(e, t - h)) / (2 * h);
      BOOST_TEST(std::abs(difference - lengths.velocity(e, at.segment, at.u)) < 1e-6);
    }

  // Normals: unit, through the keys, and one-sided difference quotients at a key agree (they do not for the
  // chained slerps).
  std::vector<Eigen::Vector3d> normal_keys;
  for(std::size_t k = 0; k < K; ++k) normal_keys.push_back(random_unit(rng));
  const auto segments = chained_slerps(normal_keys, rng);
  const Keyframe_direction_curve normal(timeline, segments);
  for(int step = 0; step <= 1000; ++step) BOOST_TEST(std::abs(normal.at(step / 1000.0).norm() - 1) < 1e-14);
  const double h = 1e-7;
  for(std::size_t k = 1; k + 1 < K; ++k) {
    const double t = timeline.time(k);
    BOOST_TEST((normal.at(t) - normal_keys[k]).norm() < 1e-15);
    const Eigen::Vector3d before = (normal.at(t) - normal.at(t - h)) / h, after = (normal.at(t + h) - normal.at(t)) / h;
    BOOST_TEST((before - after).norm() < 1e-4 * after.norm(), "key " << k);
    const Eigen::Vector3d chained_before = (segments[k - 1].at(1.0) - segments[k - 1].at(1 - h / timeline.duration(k - 1))) / h;
    const Eigen::Vector3d chained_after = (segments[k].at(h / timeline.duration(k)) - segments[k].at(0.0)) / h;
    BOOST_TEST((chained_before - chained_after).norm() > 0.1 * chained_after.norm(), "key " << k);
  }
}

BOOST_AUTO_TEST_CASE(a_quadratic_motion_is_reproduced_on_interior_segments)
{
  std::mt19937 rng(5);
  const std::size_t K = 6;
  const Key_timeline timeline(random_times(K, rng));
  auto quadratic = [](std::size_t e, double t) { return 3.0 + 0.5 * double(e) * t - 1.5 * t * t; };
  std::vector<std::vector<double> > keys(K);
  for(std::size_t k = 0; k < K; ++k)
    for(std::size_t e = 0; e < 4; ++e) keys[k].push_back(quadratic(e, timeline.time(k)));
  const Keyframe_length_curve lengths(timeline, keys, {});  // no faces: no scaling
  for(std::size_t s = 1; s + 2 < K; ++s)
    for(double u : {0.1, 0.5, 0.77}) {
      const double t = timeline.time(s) + u * timeline.duration(s);
      for(std::size_t e = 0; e < 4; ++e) BOOST_TEST(std::abs(lengths.length(e, s, u) - quadratic(e, t)) < 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(every_frame_has_valid_triangles_where_catmull_rom_has_not)
{
  // One face: its third edge grows to nearly the sum of the others, then shrinks fast.
  const Key_timeline timeline({0.0, 0.5, 1.0});
  const std::vector<std::vector<double> > keys{{1, 1, 1.9}, {1, 1, 1.999}, {1, 1, 1.0}};
  const Face_edges face{{0, 1, 2}};
  // The unscaled curve (Bessel's velocity at the middle key, computed here independently) leaves the cone.
  const double h = 0.5, s0 = (1.999 - 1.9) / h, s1 = (1.0 - 1.999) / h, m1 = (s0 + s1) / 2;
  double unscaled_worst = 1;
  for(int step = 0; step <= 1000; ++step) {
    const double u = step / 1000.0;
    const double c = 1.9 + u * (1.999 - 1.9) + h * (-u * u * (1 - u)) * (m1 - s0);
    unscaled_worst = std::min(unscaled_worst, 2 - c);
  }
  BOOST_TEST(unscaled_worst < 0);
  const Keyframe_length_curve lengths(timeline, keys, face);
  BOOST_TEST(lengths.velocity_scale(1) < 1);
  std::vector<double> l;
  for(int step = 0; step <= 10000; ++step) {
    lengths.lengths(step / 10000.0, l);
    BOOST_TEST(smallest_slack(l, face) >= 0.5 * 0.001 * (1 - 1e-9), "t = " << step / 10000.0);
  }

  // Random near-degenerate triangles (slivers) in many keys: every frame valid, each slack at least half the
  // smaller of the two keys' around it.
  std::mt19937 rng(17);
  for(int trial = 0; trial < 50; ++trial) {
    const std::size_t K = 3 + trial % 5;
    const Key_timeline random_timeline(random_times(K, rng));
    std::uniform_real_distribution<double> side(0.5, 2.0), sliver(1e-6, 1e-2);
    Face_edges faces;
    std::vector<std::vector<double> > sliver_keys(K);
    for(std::uint32_t f = 0; f < 30; ++f) {
      faces.push_back({3 * f, 3 * f + 1, 3 * f + 2});
      for(auto& key : sliver_keys) {
        const double a = side(rng), b = side(rng), c = (a + b) * (1 - sliver(rng));
        key.insert(key.end(), {a, b, c});
      }
    }
    const Keyframe_length_curve curve(random_timeline, sliver_keys, faces);
    for(int step = 0; step <= 2000; ++step) {
      const double t = step / 2000.0;
      const std::size_t s = random_timeline.locate(t).segment;
      const double bound = 0.5 * std::min(smallest_slack(sliver_keys[s], faces), smallest_slack(sliver_keys[s + 1], faces));
      curve.lengths(t, l);
      BOOST_TEST_REQUIRE(smallest_slack(l, faces) >= bound * (1 - 1e-9), "trial " << trial << ", t = " << t);
    }
  }

  // Keys with room to spare keep their velocities.
  std::vector<std::vector<double> > equilateral(5);
  for(std::size_t k = 0; k < 5; ++k) equilateral[k] = {1.0 + 0.1 * k, 1.0 + 0.1 * k, 1.0 + 0.05 * k * k};
  const Keyframe_length_curve calm(Key_timeline::uniform(5), equilateral, {{0, 1, 2}});
  for(std::size_t k = 0; k < 5; ++k) BOOST_TEST(calm.velocity_scale(k) == 1.0);
}

namespace {

Eigen::Isometry3d random_motion(std::mt19937& rng)
{
  std::uniform_real_distribution<double> angle(0.2, 2.8), shift(-2.0, 2.0);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(angle(rng), random_unit(rng)).toRotationMatrix();
  motion.translation() = Eigen::Vector3d(shift(rng), shift(rng), shift(rng));
  return motion;
}

// The velocity a^-1 (b - a) / h of a motion going from a to b in time h, angular part first.
Eigen::Matrix<double, 6, 1> difference_velocity(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double h)
{
  const Eigen::Isometry3d step = a.inverse(Eigen::Isometry) * b;
  const Eigen::AngleAxisd turn(step.linear());
  Eigen::Matrix<double, 6, 1> velocity;
  velocity.head<3>() = turn.angle() * turn.axis() / h;
  velocity.tail<3>() = step.translation() / h;
  return velocity;
}

Eigen::Isometry3d chained_screw(const std::vector<Eigen::Isometry3d>& keys, std::size_t s, double u)
{
  return keys[s] * IM::Screw_motion_interpolation(keys[s].inverse(Eigen::Isometry) * keys[s + 1]).at(u);
}

} // namespace

BOOST_AUTO_TEST_CASE(rigid_motions_pass_the_keys_with_a_continuous_velocity)
{
  std::mt19937 rng(23);
  // The screw's velocity is its derivative, the same at every time (the quotient's error is h |w| |v|).
  for(int i = 0; i < 10; ++i) {
    const IM::Screw_motion_interpolation screw(random_motion(rng));
    for(double t : {0.2, 0.5, 0.9}) {
      const double h = 1e-8;
      const auto difference = difference_velocity(screw.at(t - h), screw.at(t + h), 2 * h);
      BOOST_TEST((difference - screw.velocity()).norm() < 1e-6 * (1 + screw.velocity().norm()));
    }
  }

  const std::size_t K = 5;
  const Key_timeline timeline(random_times(K, rng));
  std::vector<Eigen::Isometry3d> keys;
  for(std::size_t k = 0; k < K; ++k) keys.push_back(random_motion(rng));
  const IM::internal::Keyframe_motion_curve curve(timeline, keys);
  for(std::size_t k = 0; k < K; ++k)
    BOOST_TEST((curve.at(timeline.time(k)).matrix() - keys[k].matrix()).norm() < 1e-12);
  for(int step = 0; step <= 500; ++step) {
    const Eigen::Matrix3d R = curve.at(step / 500.0).linear();
    BOOST_TEST((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    BOOST_TEST(R.determinant() > 0);
  }
  const double h = 1e-7;
  for(std::size_t k = 1; k + 1 < K; ++k) {
    const double t = timeline.time(k);
    const auto before = difference_velocity(curve.at(t - h), curve.at(t), h);
    const auto after = difference_velocity(curve.at(t), curve.at(t + h), h);
    BOOST_TEST((before - after).norm() < 1e-4 * after.norm(), "key " << k);
    // Chained screws kink at the key.
    const auto chained_before =
      difference_velocity(chained_screw(keys, k - 1, 1 - h / timeline.duration(k - 1)), chained_screw(keys, k - 1, 1), h);
    const auto chained_after = difference_velocity(chained_screw(keys, k, 0), chained_screw(keys, k, h / timeline.duration(k)), h);
    BOOST_TEST((chained_before - chained_after).norm() > 0.1 * chained_after.norm(), "key " << k);
  }

  // Two keys: the screw, bit for bit.
  const IM::internal::Keyframe_motion_curve two(Key_timeline({0.0, 1.0}), {keys[0], keys[1]});
  for(int step = 0; step <= 20; ++step)
    BOOST_TEST((two.at(step / 20.0).matrix().array() == chained_screw(keys, 0, step / 20.0).matrix().array()).all());
}
