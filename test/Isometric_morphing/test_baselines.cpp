// The two baselines: linear vertex interpolation and the deformation-gradient interpolation. Endpoints,
// rigid motions (one per component), one factorization for all frames, and the edge-length figures against
// each other on generated pairs and, when ../shared/data exists, on the finger and the wolf.
#define BOOST_TEST_MODULE baselines
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <CGAL/Isometric_morphing/baselines.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

using namespace test;

namespace {

typedef IM::Linear_interpolation<Surface_mesh> Lerp;
typedef IM::Deformation_gradient_interpolation<Surface_mesh> DG;

const std::filesystem::path data_dir = std::filesystem::path(__FILE__).parent_path() / "../../../shared/data";

IM::Pose_pair two_fold_plate(double a, double b, double c, double d)
{
  return IM::folded_plate(6, 3, {2, 4}, {a, b}, {c, d});
}

std::array<double, 3> moved(const std::array<double, 3>& p, const Eigen::AngleAxisd& turn, const Eigen::Vector3d& shift)
{
  const Eigen::Vector3d q = turn * Eigen::Vector3d(p[0], p[1], p[2]) + shift;
  return {q.x(), q.y(), q.z()};
}

// The pair (points, rigid motion of points): the source of `pair` and its image under a turn and a shift.
IM::Pose_pair rigidly_moved(const IM::Pose_pair& pair, const Eigen::AngleAxisd& turn, const Eigen::Vector3d& shift)
{
  IM::Pose_pair rigid = pair;
  for(std::size_t i = 0; i < pair.source.size(); ++i) rigid.target[i] = moved(pair.source[i], turn, shift);
  return rigid;
}

// The disjoint union of two pairs, `b` shifted by `offset` in both poses.
IM::Pose_pair disjoint_union(const IM::Pose_pair& a, const IM::Pose_pair& b, const Eigen::Vector3d& offset)
{
  IM::Pose_pair both = a;
  const std::size_t n = a.source.size();
  const Eigen::AngleAxisd none(0, Eigen::Vector3d::UnitZ());
  for(std::size_t i = 0; i < b.source.size(); ++i) {
    both.source.push_back(moved(b.source[i], none, offset));
    both.target.push_back(moved(b.target[i], none, offset));
  }
  for(const auto& f : b.triangles) both.triangles.push_back({f[0] + n, f[1] + n, f[2] + n});
  return both;
}

template <class Morph, class Mesh, class SourceMap, class TargetMap, class FrameMap>
void check_endpoints(const Morph& morph, const Mesh& mesh, SourceMap source, TargetMap target, FrameMap frame,
                     const std::string& what)
{
  const double diagonal = bounding_box_diagonal(mesh, source);
  morph.pose_at(0.0, frame);
  BOOST_TEST(max_distance(mesh, frame, source) < 1e-9 * diagonal, what << " at t = 0");
  morph.pose_at(1.0, frame);
  BOOST_TEST(max_distance(mesh, frame, target) < 1e-9 * diagonal, what << " at t = 1");
}

// The mean over t = 0.1, ..., 0.9 of the relative edge-length RMS error (METRICS.md).
template <class Morph, class SourceMap, class TargetMap, class FrameMap>
double mean_length_rms(const Morph& morph, const Surface_mesh& mesh, SourceMap source, TargetMap target,
                       FrameMap frame)
{
  double sum = 0;
  for(int k = 1; k <= 9; ++k) {
    const double t = k / 10.0;
    morph.pose_at(t, frame);
    sum += IM::relative_length_error(mesh, source, target, t, frame, Kernel()).rms;
  }
  return sum / 9;
}

// A mesh read from `source_file` with the points of `target_file` (same vertices, same faces) in "v:target".
struct File_pair
{
  Surface_mesh mesh;
  Surface_mesh::Property_map<Vertex, Point> target, frame;

  File_pair(const std::filesystem::path& source_file, const std::filesystem::path& target_file)
  {
    Surface_mesh other;
    BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(source_file.string(), mesh));
    BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(target_file.string(), other));
    IM::check_same_connectivity(mesh, other);
    target = mesh.add_property_map<Vertex, Point>("v:target").first;
    frame = mesh.add_property_map<Vertex, Point>("v:frame").first;
    auto w = vertices(other).begin();
    for(Vertex v : vertices(mesh)) target[v] = other.point(*w++);
  }
};

bool skip_without_data(const std::filesystem::path& file)
{
  if(std::filesystem::exists(file)) return false;
  test::say_skipped(file.string() + " not found");
  return true;
}

} // namespace

BOOST_AUTO_TEST_CASE(both_baselines_reproduce_the_endpoints)
{
  for(const IM::Pose_pair& pair : {two_fold_plate(0.5, -1.0, 2.0, 0.3), IM::sheared_tube(CGAL_PI / 2, CGAL_PI / 3),
                                   IM::random_bent_polygon(12, 3), IM::sine_strip(16)}) {
    const Pose_mesh pm(pair);
    check_endpoints(Lerp(pm.mesh, pm.mesh.points(), pm.target), pm.mesh, pm.mesh.points(), pm.target, pm.frame,
                    "linear interpolation");
    const DG dg(pm.mesh, pm.mesh.points(), pm.target);
    BOOST_TEST(dg.number_of_components() == 1u);
    check_endpoints(dg, pm.mesh, pm.mesh.points(), pm.target, pm.frame, "deformation gradients");
  }
}

BOOST_AUTO_TEST_CASE(linear_interpolation_is_the_affine_combination)
{
  const Pose_mesh pm(two_fold_plate(-2.5, 2.8, 1.2, -0.4));
  const Lerp lerp(pm.mesh, pm.mesh.points(), pm.target);
  const double t = 0.3;
  lerp.pose_at(t, pm.frame);
  double error = 0;
  for(Vertex v : vertices(pm.mesh))
    error = std::max(error, (vec(pm.frame[v]) - ((1 - t) * vec(pm.mesh.point(v)) + t * vec(pm.target[v]))).norm());
  BOOST_TEST(error < 1e-12 * bounding_box_diagonal(pm.mesh, pm.mesh.points()));
}

BOOST_AUTO_TEST_CASE(deformation_gradients_morph_a_rigid_motion_rigidly)
{
  const Pose_mesh pm(rigidly_moved(two_fold_plate(0.5, -1.0, 2.0, 0.3),
                                   Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()),
                                   Eigen::Vector3d(5, -3, 2)));
  const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
  const DG dg(pm.mesh, pm.mesh.points(), pm.target);
  const Lerp lerp(pm.mesh, pm.mesh.points(), pm.target);
  for(double t : {0.25, 0.5, 0.75}) {
    dg.pose_at(t, pm.frame);
    const double residual = rigid_alignment_residual(pm.mesh, pm.mesh.points(), pm.frame);
    BOOST_TEST(residual < 1e-9 * diagonal, "t = " << t << ": residual " << residual);
    lerp.pose_at(t, pm.frame);  // the check can fail: the linear interpolation of a turn of 2 radians is not rigid
    BOOST_TEST(rigid_alignment_residual(pm.mesh, pm.mesh.points(), pm.frame) > 1e-2 * diagonal);
  }
}

BOOST_AUTO_TEST_CASE(each_component_moves_by_its_own_rigid_motion)
{
  // Two copies of a folded plate, each moved by a different rigid motion: a single pin would make the system
  // singular (one free translation per component).
  const IM::Pose_pair plate = two_fold_plate(0.5, -1.0, 2.0, 0.3);
  const IM::Pose_pair first = rigidly_moved(plate, Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX()),
                                            Eigen::Vector3d(0, 4, 0));
  const IM::Pose_pair second = rigidly_moved(plate, Eigen::AngleAxisd(-2.4, Eigen::Vector3d(0, 1, 1).normalized()),
                                             Eigen::Vector3d(-6, 0, 3));
  const Pose_mesh pm(disjoint_union(first, second, Eigen::Vector3d(20, 0, 0)));
  const std::size_t n = plate.source.size();

  std::unique_ptr<DG> dg;
  BOOST_REQUIRE_NO_THROW(dg.reset(new DG(pm.mesh, pm.mesh.points(), pm.target)));
  BOOST_TEST(dg->number_of_components() == 2u);
  check_endpoints(*dg, pm.mesh, pm.mesh.points(), pm.target, pm.frame, "two components");

  // Each component on its own: the frame restricted to it is a rigid motion of its source.
  const Pose_mesh copies[2] = {Pose_mesh(first), Pose_mesh(second)};
  for(double t : {0.25, 0.5, 0.75}) {
    dg->pose_at(t, pm.frame);
    auto frame_vertex = vertices(pm.mesh).begin();
    for(const Pose_mesh& copy : copies) {
      for(Vertex v : vertices(copy.mesh)) copy.frame[v] = pm.frame[*frame_vertex++];
      const double residual = rigid_alignment_residual(copy.mesh, copy.mesh.points(), copy.frame);
      BOOST_TEST(residual < 1e-9 * bounding_box_diagonal(copy.mesh, copy.mesh.points()),
                 "t = " << t << ": residual " << residual);
    }
    // ... while the whole frame is not (the two motions differ).
    BOOST_TEST(rigid_alignment_residual(pm.mesh, pm.mesh.points(), pm.frame) > 1e-2);
  }
  BOOST_TEST(2 * n == num_vertices(pm.mesh));
}

BOOST_AUTO_TEST_CASE(the_system_is_factored_once)
{
  const Pose_mesh pm(IM::sheared_tube());
  const DG dg(pm.mesh, pm.mesh.points(), pm.target);
  BOOST_TEST(dg.number_of_factorizations() == 1u);
  for(int k = 0; k < 5; ++k) dg.pose_at(k / 4.0, pm.frame);
  BOOST_TEST(dg.number_of_factorizations() == 1u);
}

BOOST_AUTO_TEST_CASE(deformation_gradients_keep_lengths_better_than_lerp)
{
  for(const IM::Pose_pair& pair : {two_fold_plate(0.5, -1.0, 2.0, 0.3), two_fold_plate(-2.5, 2.8, 1.2, -0.4)}) {
    const Pose_mesh pm(pair);
    const double dg = mean_length_rms(DG(pm.mesh, pm.mesh.points(), pm.target), pm.mesh, pm.mesh.points(),
                                      pm.target, pm.frame);
    const double lerp = mean_length_rms(Lerp(pm.mesh, pm.mesh.points(), pm.target), pm.mesh, pm.mesh.points(),
                                        pm.target, pm.frame);
    BOOST_TEST_MESSAGE("folded plate: DG mean RMS " << dg << ", lerp " << lerp);
    BOOST_TEST(dg < lerp, "DG " << dg << " vs lerp " << lerp);
  }
}

BOOST_AUTO_TEST_CASE(degenerate_faces_are_refused)
{
  IM::Pose_pair pair = two_fold_plate(0.5, -1.0, 2.0, 0.3);
  pair.target[1] = pair.target[0];  // the edge (0, 1) collapses in the target
  const Pose_mesh pm(pair);
  BOOST_CHECK_THROW(DG(pm.mesh, pm.mesh.points(), pm.target), IM::Invalid_input);
  BOOST_CHECK_THROW(DG(pm.mesh, pm.target, pm.mesh.points()), IM::Invalid_input);
}

BOOST_AUTO_TEST_CASE(a_polyhedron_morphs_as_a_surface_mesh)
{
  const IM::Pose_pair pair = two_fold_plate(-2.5, 2.8, 1.2, -0.4);
  const Pose_mesh pm(pair);
  Polyhedron polyhedron;
  IM::make_mesh(pair.source, pair.triangles, polyhedron);
  auto target = get(CGAL::dynamic_vertex_property_t<Point>(), polyhedron);
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), polyhedron);
  IM::set_pose(polyhedron, pair.target, target);
  const IM::Deformation_gradient_interpolation<Polyhedron> p_dg(polyhedron, get(CGAL::vertex_point, polyhedron),
                                                                 target);
  const DG sm_dg(pm.mesh, pm.mesh.points(), pm.target);
  p_dg.pose_at(0.4, frame);
  sm_dg.pose_at(0.4, pm.frame);
  BOOST_TEST(max_distance_across(polyhedron, frame, pm.mesh, pm.frame) < 1e-12);
}

BOOST_AUTO_TEST_CASE(finger_figures)
{
  const std::filesystem::path folder = data_dir / "goast/finger";
  if(skip_without_data(folder / "finger0.ply") || skip_without_data(folder / "finger1.ply")) return;
  const File_pair fp(folder / "finger0.ply", folder / "finger1.ply");

  const DG dg(fp.mesh, fp.mesh.points(), fp.target);
  const Lerp lerp(fp.mesh, fp.mesh.points(), fp.target);
  check_endpoints(dg, fp.mesh, fp.mesh.points(), fp.target, fp.frame, "finger, deformation gradients");
  const double dg_rms = mean_length_rms(dg, fp.mesh, fp.mesh.points(), fp.target, fp.frame);
  const double lerp_rms = mean_length_rms(lerp, fp.mesh, fp.mesh.points(), fp.target, fp.frame);

  const auto start = std::chrono::steady_clock::now();
  for(int k = 0; k <= 10; ++k) dg.pose_at(k / 10.0, fp.frame);
  const double ms_per_frame =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / 11;

  BOOST_TEST_MESSAGE("finger (" << num_vertices(fp.mesh) << " V): DG mean RMS " << dg_rms << ", lerp mean RMS "
                                << lerp_rms << ", DG " << ms_per_frame << " ms/frame");
  BOOST_TEST(dg_rms < 4e-3);
  BOOST_TEST(std::abs(lerp_rms - 7.05e-2) < 0.05 * 7.05e-2, "lerp mean RMS " << lerp_rms);
  BOOST_TEST(dg.number_of_factorizations() == 1u);
}

BOOST_AUTO_TEST_CASE(the_wolf_with_three_components)
{
  const std::filesystem::path folder = data_dir / "hyperspectral-skinning/wolf";
  if(skip_without_data(folder / "wolf_rest.obj") || skip_without_data(folder / "wolf-3.obj")) return;
  const File_pair fp(folder / "wolf_rest.obj", folder / "wolf-3.obj");

  const DG dg(fp.mesh, fp.mesh.points(), fp.target);
  BOOST_TEST(dg.number_of_components() == 3u);
  check_endpoints(dg, fp.mesh, fp.mesh.points(), fp.target, fp.frame, "wolf, deformation gradients");
  const double dg_rms = mean_length_rms(dg, fp.mesh, fp.mesh.points(), fp.target, fp.frame);
  const double lerp_rms =
    mean_length_rms(Lerp(fp.mesh, fp.mesh.points(), fp.target), fp.mesh, fp.mesh.points(), fp.target, fp.frame);
  BOOST_TEST_MESSAGE("wolf (" << num_vertices(fp.mesh) << " V): DG mean RMS " << dg_rms << ", lerp mean RMS "
                              << lerp_rms);
  BOOST_TEST(std::isfinite(dg_rms));
  BOOST_TEST(dg_rms < lerp_rms);
}
