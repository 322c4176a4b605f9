// On the third-party pose pairs of ../shared/data: rigid motions of real meshes (the wolf has three components)
// follow the screw of the motion with every method, and the default method beats both baselines.
// The data is not part of the project: without it this program prints SKIPPED and exits with 77, which ctest
// reports as a skipped test.
#define BOOST_TEST_NO_MAIN
#include <boost/test/unit_test.hpp>

#include "screw_reference.h"
#include "test_support.h"
#include "../../src/pose_pair_io.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <iostream>
#include <string>

using namespace test;

namespace {

const std::string data = ISOMETRIC_MORPHING_DATA_DIR;
typedef IM::Isometric_morph<Surface_mesh> Morph;

auto with(IM::Reconstruction_method method)
{
  return IM::parameters::reconstruction_method(method);
}

isometric_morph_io::Pose_pair_mesh rigidly_moved(const std::string& file, const Eigen::Isometry3d& motion)
{
  isometric_morph_io::Pose_pair_mesh pm;
  pm.mesh = isometric_morph_io::read_mesh(data + "/" + file);
  pm.target = pm.mesh.add_property_map<Vertex, Point>("v:target").first;
  for(Vertex v : vertices(pm.mesh)) {
    const Eigen::Vector3d q = motion * vec(pm.mesh.point(v));
    pm.target[v] = Point(q.x(), q.y(), q.z());
  }
  return pm;
}

// Largest distance of the frame at `t` from the source moved along the screw of `motion` (independent ScLERP).
template <class AnyMorph>
double distance_from_screw_path(const AnyMorph& morph, const isometric_morph_io::Pose_pair_mesh& pm,
                                const Eigen::Isometry3d& motion, double t)
{
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), pm.mesh);
  morph.pose_at(t, frame);
  const Eigen::Isometry3d screw = Dual_quaternion(motion).power(t);
  double d = 0;
  for(Vertex v : vertices(pm.mesh)) d = std::max(d, (vec(get(frame, v)) - screw * vec(pm.mesh.point(v))).norm());
  return d;
}

} // namespace

BOOST_AUTO_TEST_CASE(rigid_motions_of_real_meshes_follow_their_screw)
{
  // Every component, and so the whole mesh (the wolf has three components), moves along the screw of the
  // motion: rigid as a whole in every frame, with every method and the deformation-gradient baseline.
  for(const std::string file : {"goast/finger/finger0.ply", "hyperspectral-skinning/wolf/wolf_rest.obj"}) {
    for(double degrees : {30.0, 120.0, 179.0}) {
      const Eigen::Isometry3d motion =
        rigid_motion(degrees, Eigen::Vector3d(0.2, -1, 0.7), Eigen::Vector3d(0.3, 1.5, -2));
      const isometric_morph_io::Pose_pair_mesh pm = rigidly_moved(file, motion);
      const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
      for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::average,
                                              IM::Reconstruction_method::least_squares,
                                              IM::Reconstruction_method::refined}) {
        const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
        for(double t : {0.0, 0.3, 0.5, 1.0})
          BOOST_TEST(distance_from_screw_path(morph, pm, motion, t) < 1e-9 * diagonal,
                     file << " " << degrees << " degrees, " << method << " at t = " << t);
      }
      const IM::Deformation_gradient_interpolation<Surface_mesh> gradient(pm.mesh, pm.mesh.points(), pm.target);
      for(double t : {0.3, 0.5})
        BOOST_TEST(distance_from_screw_path(gradient, pm, motion, t) < 1e-9 * diagonal,
                   file << " " << degrees << " degrees, deformation gradient at t = " << t);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_wolf_has_three_components_each_reproduced_at_the_ends)
{
  const auto pm = isometric_morph_io::read_pose_pair(data + "/hyperspectral-skinning/wolf/wolf_rest.obj",
                                                     data + "/hyperspectral-skinning/wolf/wolf-3.obj");
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), pm.mesh);
  const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
  for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::refined}) {
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
    BOOST_TEST(morph.number_of_components() == 3u);
    morph.pose_at(0, frame);
    BOOST_TEST(max_distance(pm.mesh, frame, pm.mesh.points()) < 1e-9 * diagonal);
    morph.pose_at(1, frame);
    BOOST_TEST(max_distance(pm.mesh, frame, pm.target) < 1e-9 * diagonal);
  }
}

BOOST_AUTO_TEST_CASE(the_default_method_beats_both_baselines)
{
  struct Pair { const char* source; const char* target; };
  for(const Pair& p : {Pair{"goast/finger/finger0.ply", "goast/finger/finger1.ply"},
                       Pair{"hyperspectral-skinning/wolf/wolf_rest.obj", "hyperspectral-skinning/wolf/wolf-3.obj"}}) {
    const auto pm = isometric_morph_io::read_pose_pair(data + "/" + p.source, data + "/" + p.target);
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target);
    BOOST_TEST(morph.method() == IM::Reconstruction_method::refined);
    const IM::Linear_interpolation<Surface_mesh> lerp(pm.mesh, pm.mesh.points(), pm.target);
    const IM::Deformation_gradient_interpolation<Surface_mesh> dg(pm.mesh, pm.mesh.points(), pm.target);
    const auto ours = IM::sequence_quality(pm.mesh, morph, pm.mesh.points(), pm.target, 11, Kernel());
    const auto linear = IM::sequence_quality(pm.mesh, lerp, pm.mesh.points(), pm.target, 11, Kernel());
    const auto gradient = IM::sequence_quality(pm.mesh, dg, pm.mesh.points(), pm.target, 11, Kernel());
    BOOST_TEST_MESSAGE(p.source << ": refined " << ours.mean_rms << ", lerp " << linear.mean_rms << ", DG " << gradient.mean_rms);
    BOOST_TEST(ours.mean_rms < linear.mean_rms, p.source);
    BOOST_TEST(ours.mean_rms < gradient.mean_rms, p.source << ": refined " << ours.mean_rms << ", DG " << gradient.mean_rms);
    BOOST_TEST(ours.mean_dihedral_deviation <= std::max(2 * linear.mean_dihedral_deviation, 0.5), p.source);
  }
}

int main(int argc, char* argv[])
{
  if(!std::filesystem::is_directory(data)) {
    std::cout << "SKIPPED: the third-party meshes are not in " << data << " (see ../shared/README.md)\n";
    return 77;
  }
  return boost::unit_test::unit_test_main([] { return true; }, argc, argv);
}
