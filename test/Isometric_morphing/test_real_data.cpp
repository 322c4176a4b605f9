// On the third-party pose pairs of ../shared/data: rigid motions of real meshes stay rigid with every method, a
// mesh of several components is morphed component by component, and the default method beats both baselines.
// The data is not part of the project: without it this program prints SKIPPED and exits with 77, which ctest
// reports as a skipped test.
#define BOOST_TEST_NO_MAIN
#include <boost/test/unit_test.hpp>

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

Morph::Options with(IM::Reconstruction_method method)
{
  Morph::Options options;
  options.method = method;
  return options;
}

isometric_morph_io::Pose_pair_mesh rigidly_moved(const std::string& file)
{
  isometric_morph_io::Pose_pair_mesh pm;
  pm.mesh = isometric_morph_io::read_mesh(data + "/" + file);
  pm.target = pm.mesh.add_property_map<Vertex, Point>("v:target").first;
  const Eigen::AngleAxisd turn(2.2, Eigen::Vector3d(0.2, -1, 0.7).normalized());
  for(Vertex v : vertices(pm.mesh)) {
    const Eigen::Vector3d q = turn * vec(pm.mesh.point(v)) + Eigen::Vector3d(0.3, 1.5, -2);
    pm.target[v] = Point(q.x(), q.y(), q.z());
  }
  return pm;
}

} // namespace

BOOST_AUTO_TEST_CASE(rigid_motions_of_real_meshes_morph_rigidly)
{
  // Each component moves by its own interpolated rigid motion (about its own root vertex): the wolf's three
  // components are each rigid, not rigid together.
  for(const std::string file : {"goast/finger/finger0.ply", "hyperspectral-skinning/wolf/wolf_rest.obj"}) {
    isometric_morph_io::Pose_pair_mesh pm = rigidly_moved(file);
    auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), pm.mesh);
    const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
    auto face_component = pm.mesh.add_property_map<Surface_mesh::Face_index, std::size_t>("f:component").first;
    const std::size_t components = CGAL::Polygon_mesh_processing::connected_components(pm.mesh, face_component);
    std::vector<std::size_t> vertex_component(num_vertices(pm.mesh));
    for(auto f : faces(pm.mesh))
      for(auto v : vertices_around_face(halfedge(f, pm.mesh), pm.mesh)) vertex_component[v] = face_component[f];
    for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::average,
                                            IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined}) {
      const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
      for(double t : {0.0, 0.3, 0.5, 1.0}) {
        morph.pose_at(t, frame);
        for(std::size_t c = 0; c < components; ++c)
          BOOST_TEST(rigid_alignment_residual(pm.mesh, pm.mesh.points(), frame,
                                              [&](Vertex v) { return vertex_component[v] == c; }) < 1e-9 * diagonal,
                     file << " " << method << " component " << c << " at t = " << t);
      }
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
