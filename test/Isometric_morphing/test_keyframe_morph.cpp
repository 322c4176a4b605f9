// The keyframe morph: Isometric_morph through K >= 2 key poses. Two keys give today's morph bit for bit; every
// key is passed; an isometric motion gives isometric frames; the velocity is continuous at the keys where
// chaining two-pose morphs has a kink; every frame keeps valid triangles; bad keys are refused by name.
#define BOOST_TEST_MODULE keyframe morph
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <CGAL/Isometric_morphing.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_fit.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Isometric_energy_terms.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace test;

namespace {

typedef Surface_mesh::Property_map<Vertex, Point> Point_map;

// A mesh whose points are key 0 and whose property maps "v:key1", ... hold the other keys.
struct Key_mesh
{
  Surface_mesh mesh;
  std::vector<Point_map> keys;

  Key_mesh(const std::vector<Points>& poses, const std::vector<std::array<std::size_t, 3> >& triangles)
  {
    IM::make_mesh(poses.front(), triangles, mesh);
    keys.push_back(mesh.points());
    for(std::size_t k = 1; k < poses.size(); ++k) {
      keys.push_back(mesh.add_property_map<Vertex, Point>("v:key" + std::to_string(k)).first);
      IM::set_pose(mesh, poses[k], keys.back());
    }
  }

  std::vector<Eigen::Vector3d> frame(const IM::Isometric_morph<Surface_mesh>& morph, double t) const
  {
    auto out = get(CGAL::dynamic_vertex_property_t<Point>(), mesh);
    morph.pose_at(t, out);
    std::vector<Eigen::Vector3d> result;
    for(Vertex v : vertices(mesh)) result.push_back(vec(get(out, v)));
    return result;
  }

  double diagonal() const { return bounding_box_diagonal(mesh, mesh.points()); }
};

double max_difference(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b)
{
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

double rms(const std::vector<Eigen::Vector3d>& a)
{
  double sum = 0;
  for(const auto& x : a) sum += x.squaredNorm();
  return std::sqrt(sum / double(a.size()));
}

std::vector<Eigen::Vector3d> difference(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                                        double scale = 1)
{
  std::vector<Eigen::Vector3d> d;
  for(std::size_t i = 0; i < a.size(); ++i) d.push_back((a[i] - b[i]) * scale);
  return d;
}

// A strip of 10 squares (a triangulated polygon), folded about its 9 inner cross lines: key k folds line i by
// a_i sin(w t_k + c_i). Every key has the same edge lengths: the keys lie on an isometric motion.
std::vector<IM::Pose_pair> folding_strip_keys(const std::vector<double>& times)
{
  std::vector<IM::Pose_pair> keys;
  std::vector<std::size_t> lines;
  for(std::size_t i = 1; i < 10; ++i) lines.push_back(i);
  for(double t : times) {
    std::vector<double> angles;
    for(std::size_t i = 0; i < lines.size(); ++i) angles.push_back((0.3 + 0.05 * i) * std::sin(2.5 * t + 0.7 * i));
    keys.push_back(IM::folded_plate(10, 1, lines, angles, angles));
  }
  return keys;
}

// A plate with no isometric path between its keys: folded, stretched along y and bulged, differently per key.
std::vector<Points> stretched_plate_keys(std::size_t K)
{
  std::vector<Points> poses;
  for(std::size_t k = 0; k < K; ++k) {
    const double s = double(k) / double(K - 1);
    IM::Pose_pair pair = IM::folded_plate(6, 3, {2, 4}, {0.4 + 1.2 * s * s, -0.8 + 1.1 * std::sin(3 * s)}, {0, 0});
    for(auto& p : pair.source) {
      p[1] *= 1 + 0.15 * std::sin(2.1 * s);
      p[2] += 0.25 * s * std::sin(1.3 * p[0] + s) * std::cos(0.9 * p[1]);
    }
    poses.push_back(pair.source);
  }
  return poses;
}

std::vector<Points> sources_of(const std::vector<IM::Pose_pair>& pairs)
{
  std::vector<Points> poses;
  for(const IM::Pose_pair& pair : pairs) poses.push_back(pair.source);
  return poses;
}

template <class F>
void expect_refusal(F f, const std::string& part)
{
  try {
    f();
    BOOST_ERROR("no refusal; expected: " + part);
  } catch(const IM::Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find(part) != std::string::npos, e.what());
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(two_keys_are_the_two_pose_morph_bit_for_bit)
{
  const IM::Pose_pair plate = stretched_plate(), polygon = IM::random_bent_polygon(30, 4);
  for(const IM::Pose_pair* pair : {&plate, &polygon}) {
    const Key_mesh km({pair->source, pair->target}, pair->triangles);
    for(IM::Reconstruction_method method :
        {IM::Reconstruction_method::automatic, IM::Reconstruction_method::least_squares,
         IM::Reconstruction_method::tree, IM::Reconstruction_method::gauss_newton}) {
      const auto np = IM::parameters::reconstruction_method(method);
      const IM::Isometric_morph<Surface_mesh> line(km.mesh, km.keys[0], km.keys[1], np);
      const IM::Isometric_morph<Surface_mesh> keys(km.mesh, km.keys, {}, np);
      const IM::Isometric_morph<Surface_mesh> timed(km.mesh, km.keys, {0.0, 1.0}, np);
      BOOST_TEST(keys.number_of_keys() == 2u);
      for(double t : {-0.5, 0.0, 0.3, 0.77, 1.0, 1.4}) {
        const auto expected = km.frame(line, t);
        BOOST_TEST(max_difference(km.frame(keys, t), expected) == 0.0);
        BOOST_TEST(max_difference(km.frame(timed, t), expected) == 0.0);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(every_key_is_passed_with_every_method)
{
  const std::vector<double> times{0.0, 0.2, 0.45, 0.8, 1.0};
  const Key_mesh plate(stretched_plate_keys(times.size()), IM::folded_plate(6, 3, {2, 4}, {0, 0}, {0, 0}).triangles);
  const std::vector<IM::Pose_pair> strip_pairs = folding_strip_keys(times);
  const Key_mesh strip(sources_of(strip_pairs), strip_pairs.front().triangles);
  using M = IM::Reconstruction_method;
  for(const Key_mesh* km : {&plate, &strip})
    for(M method : {M::automatic, M::least_squares, M::tree, M::average, M::refined, M::gauss_newton}) {
      const IM::Isometric_morph<Surface_mesh> morph(km->mesh, km->keys, times,
                                                    IM::parameters::reconstruction_method(method));
      BOOST_TEST(morph.number_of_keys() == times.size());
      BOOST_TEST(morph.key_times() == times);
      for(std::size_t k = 0; k < times.size(); ++k) {
        std::vector<Eigen::Vector3d> key;
        for(Vertex v : vertices(km->mesh)) key.push_back(vec(get(km->keys[k], v)));
        BOOST_TEST(max_difference(km->frame(morph, times[k]), key) <= 1e-9 * km->diagonal(),
                   IM::method_name(morph.method()) << " key " << k);
      }
      // Between the keys: finite frames.
      for(double t = 0; t <= 1; t += 0.0625)
        for(const auto& p : km->frame(morph, t)) BOOST_TEST_REQUIRE(p.allFinite());
    }
}

BOOST_AUTO_TEST_CASE(an_isometric_motion_through_the_keys_gives_isometric_frames)
{
  // Keys of a folding strip at uneven times; the path's lengths are the keys' at every time, and the polygon
  // method places every triangle with them exactly.
  const std::vector<double> times{0.0, 0.15, 0.5, 0.6, 1.0};
  const std::vector<IM::Pose_pair> pairs = folding_strip_keys(times);
  const Key_mesh km(sources_of(pairs), pairs.front().triangles);
  const IM::Isometric_morph<Surface_mesh> morph(km.mesh, km.keys, times);
  BOOST_TEST(IM::method_name(morph.method()) == "polygon");
  double worst = 0;
  for(double t = 0; t <= 1; t += 1.0 / 64) {
    const auto frame = km.frame(morph, t);
    for(auto e : edges(km.mesh)) {
      const auto h = halfedge(e, km.mesh);
      const double rest = std::sqrt(CGAL::squared_distance(km.mesh.point(source(h, km.mesh)),
                                                           km.mesh.point(target(h, km.mesh))));
      const double length = (frame[target(h, km.mesh)] - frame[source(h, km.mesh)]).norm();
      worst = std::max(worst, std::abs(length - rest) / rest);
      BOOST_TEST_REQUIRE(std::abs(morph.interpolated_length(e, t) - rest) <= 1e-12 * rest);
    }
  }
  BOOST_TEST(worst <= 1e-9, "largest relative edge error " << worst);

  // The same keys on a plate of two rows (not a polygon): the refined method finds the walk exact.
  std::vector<std::size_t> lines{2, 4};
  std::vector<Points> poses;
  for(double t : times) {
    const std::vector<double> angles{0.9 * std::sin(3 * t), -0.7 * std::cos(2 * t)};
    poses.push_back(IM::folded_plate(6, 2, lines, angles, angles).source);
  }
  const Key_mesh plate(poses, IM::folded_plate(6, 2, lines, {0, 0}, {0, 0}).triangles);
  const IM::Isometric_morph<Surface_mesh> refined(plate.mesh, plate.keys, times);
  BOOST_TEST(refined.uses_exact_walk());
}

BOOST_AUTO_TEST_CASE(the_velocity_is_continuous_at_the_keys)
{
  // One-sided difference quotients of the frames at an interior key agree to O(h) for the keyframe morph; the
  // chained two-pose morphs turn there by a visible kink.
  const std::vector<double> times{0.0, 0.3, 0.55, 1.0};
  const Key_mesh plate(stretched_plate_keys(times.size()), IM::folded_plate(6, 3, {2, 4}, {0, 0}, {0, 0}).triangles);
  const std::vector<IM::Pose_pair> strip_pairs = folding_strip_keys(times);
  const Key_mesh strip(sources_of(strip_pairs), strip_pairs.front().triangles);
  const double h = 1e-5;
  using M = IM::Reconstruction_method;
  for(const Key_mesh* km : {&plate, &strip}) {
    for(M method : {M::automatic, M::gauss_newton}) {
      const IM::Isometric_morph<Surface_mesh> morph(km->mesh, km->keys, times,
                                                    IM::parameters::reconstruction_method(method));
      for(std::size_t k = 1; k + 1 < times.size(); ++k) {
        const double t = times[k];
        const auto at = km->frame(morph, t);
        const auto before = difference(at, km->frame(morph, t - h), 1 / h);
        const auto after = difference(km->frame(morph, t + h), at, 1 / h);
        const double jump = rms(difference(after, before)) / rms(after);
        BOOST_TEST_MESSAGE(IM::method_name(morph.method()) << " key " << k << ": jump " << jump);
        BOOST_TEST(jump <= 1e-3, IM::method_name(morph.method()) << " key " << k << ": jump " << jump);

        // The chained morphs: key k - 1 to k, then key k to k + 1.
        const IM::Isometric_morph<Surface_mesh> left(km->mesh, km->keys[k - 1], km->keys[k]);
        const IM::Isometric_morph<Surface_mesh> right(km->mesh, km->keys[k], km->keys[k + 1]);
        const double d_left = times[k] - times[k - 1], d_right = times[k + 1] - times[k];
        const auto chained_before = difference(km->frame(left, 1.0), km->frame(left, 1.0 - h / d_left), 1 / h);
        const auto chained_after = difference(km->frame(right, h / d_right), km->frame(right, 0.0), 1 / h);
        const double chained_jump = rms(difference(chained_after, chained_before)) / rms(chained_after);
        BOOST_TEST(chained_jump >= 0.05, "chained jump " << chained_jump);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(gauss_newton_follows_the_path_near_its_minimum)
{
  // Five keys of a plate with no isometric path between them. The Gauss-Newton frames' targets are the path's:
  // its lengths (Isometric_morph::interpolated_length) and, at the keys, the keys' dihedral angles. Every frame
  // of 41 between the keys has E at most 1.5x the minimum of its basin (a long run of the fit from it) and
  // below the refined frame's, the 41 frames are coherent (jump ratio <= 1.5), and the setup's threads do not
  // change the frames.
  namespace internal = IM::internal;
  typedef IM::Isometric_morph<Surface_mesh> Morph;
  const std::vector<double> times{0.0, 0.2, 0.45, 0.8, 1.0};
  const std::vector<Points> poses = stretched_plate_keys(times.size());
  const Key_mesh km(poses, IM::folded_plate(6, 3, {2, 4}, {0, 0}, {0, 0}).triangles);
  using M = IM::Reconstruction_method;
  const Morph gauss_newton(km.mesh, km.keys, times, IM::parameters::reconstruction_method(M::gauss_newton));
  const Morph on_two_threads(km.mesh, km.keys, times,
                             IM::parameters::reconstruction_method(M::gauss_newton).number_of_threads(2));
  const Morph refined(km.mesh, km.keys, times, IM::parameters::reconstruction_method(M::refined));
  BOOST_TEST_REQUIRE(!gauss_newton.uses_exact_walk());

  std::vector<std::uint32_t> face_vertices;
  for(auto f : faces(km.mesh))
    for(Vertex v : vertices_around_face(halfedge(f, km.mesh), km.mesh)) face_vertices.push_back(std::uint32_t(v));
  std::vector<std::vector<Eigen::Vector3d> > key_positions;
  for(std::size_t k = 0; k < times.size(); ++k) key_positions.push_back(km.frame(gauss_newton, times[k]));
  for(std::size_t k = 0; k < times.size(); ++k) {
    std::vector<Eigen::Vector3d> key;
    for(const auto& p : poses[k]) key.emplace_back(p[0], p[1], p[2]);
    BOOST_TEST(max_difference(key_positions[k], key) <= 1e-9 * km.diagonal(), "key " << k);
    key_positions[k] = key;
  }
  const internal::Isometric_energy_terms terms(face_vertices, key_positions, internal::Key_timeline(times));
  for(double t : {0.1, 0.2, 0.33, 0.7, 0.95}) {
    const std::vector<double> lengths = terms.lengths_at(t);
    for(std::size_t k = 0; k < terms.edge_ends.size(); ++k) {
      const Vertex a(terms.edge_ends[k][0]), b(terms.edge_ends[k][1]);
      const auto e = edge(halfedge(a, b, km.mesh).first, km.mesh);
      BOOST_TEST_REQUIRE(std::abs(lengths[k] - gauss_newton.interpolated_length(e, t)) <= 1e-12 * lengths[k]);
    }
  }
  for(std::size_t k = 0; k < times.size(); ++k) {
    const std::vector<double> angles = terms.angles_at(times[k]);
    for(std::size_t h = 0; h < terms.hinges.size(); ++h) {
      const auto& q = terms.hinges[h];
      const auto& x = key_positions[k];
      const double key_angle = internal::Gauss_newton_fit<>::dihedral_angle(x[q[0]], x[q[1]], x[q[2]], x[q[3]]);
      BOOST_TEST_REQUIRE(std::abs(std::remainder(angles[h] - key_angle, 2 * CGAL_PI)) <= 1e-12);
    }
  }

  const internal::Gauss_newton_fit<> fit(km.mesh.number_of_vertices(), terms.edge_ends, terms.hinges,
                                       terms.mean_lengths());
  internal::Gauss_newton_options long_run;
  long_run.max_iterations = 60;
  long_run.max_cg_iterations = 300;
  long_run.cg_tolerance = 1e-3;
  long_run.relative_decrease = 1e-7;
  long_run.max_rejections_in_a_row = 0;
  std::vector<double> steps;
  double worst = 0;
  for(int i = 0; i <= 40; ++i) {
    const double t = i / 40.0;
    const std::vector<Eigen::Vector3d> ours = km.frame(gauss_newton, t);
    BOOST_TEST_REQUIRE(max_difference(km.frame(on_two_threads, t), ours) == 0.0);
    if(i > 0) steps.push_back(rms(difference(ours, km.frame(gauss_newton, (i - 1) / 40.0))));
    if(std::find(times.begin(), times.end(), t) != times.end()) continue;
    const double e_ours = fit.energy(terms.lengths_at(t), terms.angles_at(t), ours);
    const double e_refined = fit.energy(terms.lengths_at(t), terms.angles_at(t), km.frame(refined, t));
    std::vector<Eigen::Vector3d> x = ours;
    const double e_basin = fit.fit(terms.lengths_at(t), terms.angles_at(t), x, long_run).energy;
    BOOST_TEST(e_ours <= 1.5 * e_basin, "t = " << t << ": E " << e_ours << ", its basin's minimum " << e_basin);
    BOOST_TEST(e_ours <= e_refined, "t = " << t << ": E " << e_ours << ", refined's " << e_refined);
    worst = std::max(worst, e_ours / e_basin);
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + 20, sorted.end());
  const double jump = *std::max_element(steps.begin(), steps.end()) / sorted[20];
  BOOST_TEST_MESSAGE("largest E / basin minimum " << worst << ", jump ratio " << jump);
  BOOST_TEST(jump <= 1.5);
}

BOOST_AUTO_TEST_CASE(frames_keep_valid_triangles_through_sliver_keys)
{
  // Flat fans over convex polygons with random radii: slivers that change from key to key. Each frame's
  // triangles keep the triangle inequality, and the polygon method builds them with the path's lengths.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.2, 3.0);
  const std::size_t n = 24, K = 6;
  std::vector<Points> poses(K);
  std::vector<std::array<std::size_t, 3> > triangles;
  for(std::size_t i = 1; i + 1 < n; ++i) triangles.push_back({0, i, i + 1});
  for(std::size_t k = 0; k < K; ++k) {
    poses[k].push_back({0, 0, 0});
    for(std::size_t i = 1; i < n; ++i) {
      const double angle = 0.1 + 2.9 * double(i - 1) / double(n - 2), r = radius(rng);
      poses[k].push_back({r * std::cos(angle), r * std::sin(angle), 0.1 * double(k) * std::sin(double(i))});
    }
  }
  const Key_mesh km(poses, triangles);
  const IM::Isometric_morph<Surface_mesh> morph(km.mesh, km.keys);
  double worst = 0;
  for(double t = 0; t <= 1; t += 1.0 / 997) {
    const auto frame = km.frame(morph, t);
    for(auto f : faces(km.mesh)) {
      double l[3];
      int j = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, km.mesh), km.mesh)) {
        l[j] = morph.interpolated_length(edge(h, km.mesh), t);
        const double built = (frame[target(h, km.mesh)] - frame[source(h, km.mesh)]).norm();
        worst = std::max(worst, std::abs(built - l[j]) / l[j]);
        ++j;
      }
      BOOST_TEST_REQUIRE(l[0] + l[1] > l[2]);
      BOOST_TEST_REQUIRE(l[1] + l[2] > l[0]);
      BOOST_TEST_REQUIRE(l[2] + l[0] > l[1]);
    }
  }
  BOOST_TEST(worst <= 1e-9, "largest relative edge error " << worst);
}

BOOST_AUTO_TEST_CASE(bad_keys_are_refused_by_name)
{
  const std::vector<Points> poses = stretched_plate_keys(3);
  const auto triangles = IM::folded_plate(6, 3, {2, 4}, {0, 0}, {0, 0}).triangles;
  const Key_mesh km(poses, triangles);
  typedef IM::Isometric_morph<Surface_mesh> Morph;
  expect_refusal([&] { Morph(km.mesh, std::vector<Point_map>{km.keys[0]}); }, "at least two keys, not 1");
  expect_refusal([&] { Morph(km.mesh, km.keys, {0.0, 1.0}); }, "2 key times for 3 keys");
  expect_refusal([&] { Morph(km.mesh, km.keys, {0.0, 0.75, 0.75}); }, "key 2 (0.75) is not greater");
  expect_refusal([&] { Morph(km.mesh, km.keys, {0.1, 0.5, 1.0}); }, "the time of key 0 must be 0");
  expect_refusal([&] { Morph(km.mesh, km.keys, {0.0, 0.5, 2.0}); }, "the time of the last key (2) must be 1");
  const Morph morph(km.mesh, km.keys);
  expect_refusal([&] { km.frame(morph, 1.5); }, "outside the keys' times [0, 1]");
  expect_refusal([&] { morph.interpolated_length(*edges(km.mesh).begin(), -0.1); }, "outside");

  // A degenerate face in key 2: all its vertices on one line.
  std::vector<Points> flat = poses;
  const auto& t0 = triangles[5];
  flat[2][t0[2]] = {0.5 * (flat[2][t0[0]][0] + flat[2][t0[1]][0]), 0.5 * (flat[2][t0[0]][1] + flat[2][t0[1]][1]),
                    0.5 * (flat[2][t0[0]][2] + flat[2][t0[1]][2])};
  const Key_mesh degenerate(flat, triangles);
  expect_refusal([&] { Morph(degenerate.mesh, degenerate.keys); }, "key 2");

  // Meshes: another connectivity in key 1.
  std::vector<Surface_mesh> meshes(3);
  for(std::size_t k = 0; k < 3; ++k) IM::make_mesh(poses[k], triangles, meshes[k]);
  const Morph from_meshes(meshes);
  const Morph from_maps(km.mesh, km.keys);
  BOOST_TEST(max_difference(km.frame(from_meshes, 0.4), km.frame(from_maps, 0.4)) == 0.0);
  auto fewer = triangles;
  fewer.pop_back();
  meshes[1].clear();
  IM::make_mesh(poses[1], fewer, meshes[1]);
  expect_refusal([&] { const Morph morph_of_meshes(meshes); }, "key 1: the source has 36 faces and the target 35");
  expect_refusal([&] { Morph(std::vector<Surface_mesh>(1, meshes[0])); }, "at least two keys, not 1");
}
