// The generators of large pairs (rolled_plate(), bumpy_torus()) make what they say, and the general methods
// morph such pairs of 125k faces (a side of 250 quads; 88 in the sanitizer build, about 10x slower: 15.5k faces,
// still enough vertices for the Gauss-Newton setup's thread team): the endpoints are reproduced, the
// gauss-newton frames are more isometric than the refined ones (E computed here from the mesh's own edges and
// dihedral angles, as in METRICS.md), and its frames do not depend on the number of threads.
#define BOOST_TEST_MODULE large_meshes
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <cmath>
#include <vector>

using namespace test;

namespace {

typedef IM::Isometric_morph<Surface_mesh> Morph;

#ifndef ISOMETRIC_MORPHING_LARGE_SIDE
#define ISOMETRIC_MORPHING_LARGE_SIDE 250
#endif
const std::size_t side = ISOMETRIC_MORPHING_LARGE_SIDE;

// The edge lengths of a pose, in edge order.
template <class VPM>
std::vector<double> lengths(const Surface_mesh& mesh, VPM vpm)
{
  std::vector<double> result;
  for(auto e : edges(mesh))
    result.push_back((vec(get(vpm, source(e, mesh))) - vec(get(vpm, target(e, mesh)))).norm());
  return result;
}

double largest_relative_difference(const std::vector<double>& a, const std::vector<double>& b)
{
  double d = 0;
  for(std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]) / a[k]);
  return d;
}

} // namespace

BOOST_AUTO_TEST_CASE(a_rolled_plate_is_nearly_isometric_without_stretch_and_not_with_it)
{
  const Pose_mesh bent(IM::rolled_plate(30, 20, 1.5, 4.0, 0.0));
  BOOST_TEST(num_faces(bent.mesh) == 2u * 30 * 20);
  // The unit squares wrap cylinders of radii 30 / 1.5 and 30 / 4: an edge across the axis becomes a chord,
  // shorter than its arc by a relative 1 / (24 R^2) (up to higher orders), the only change of length.
  const std::vector<double> source = lengths(bent.mesh, bent.mesh.points());
  const double chords = 1 / (24 * 7.5 * 7.5) - 1 / (24 * 20.0 * 20.0);
  const double change = largest_relative_difference(source, lengths(bent.mesh, bent.target));
  BOOST_TEST(change > 0.9 * chords);
  BOOST_TEST(change < 1.1 * chords);
  // vertex (30, 0) of the source: at the end of an arc of 1.5 rad of radius 20
  const Point corner = bent.mesh.point(Vertex(30));
  BOOST_TEST(std::abs(corner.x() - 20 * std::sin(1.5)) < 1e-12);
  BOOST_TEST(std::abs(corner.z() - 20 * (1 - std::cos(1.5))) < 1e-12);
  // with a stretch of 0.2 along y at the far end
  const Pose_mesh stretched(IM::rolled_plate(30, 20, 1.5, 4.0, 0.2));
  const double stretch = largest_relative_difference(source, lengths(stretched.mesh, stretched.target));
  BOOST_TEST(stretch > 0.15);
  BOOST_TEST(stretch < 0.25);
}

BOOST_AUTO_TEST_CASE(a_bumpy_torus_is_closed_outward_and_not_isometric)
{
  const Pose_mesh pm(IM::bumpy_torus(60, 30));
  const Surface_mesh& mesh = pm.mesh;
  BOOST_TEST(num_faces(mesh) == 2u * 60 * 30);
  BOOST_TEST(CGAL::is_closed(mesh));
  BOOST_TEST(CGAL::Polygon_mesh_processing::is_outward_oriented(mesh));
  // the volume of the bumpy tube: close to 2 pi^2 R r^2 = 59.2 for R = 3, r = 1
  const double volume = CGAL::Polygon_mesh_processing::volume(mesh);
  BOOST_TEST(volume > 50);
  BOOST_TEST(volume < 66);
  // Euler characteristic 0: a torus
  BOOST_TEST(int(num_vertices(mesh)) - int(num_edges(mesh)) + int(num_faces(mesh)) == 0);
  BOOST_TEST(largest_relative_difference(lengths(mesh, mesh.points()), lengths(mesh, pm.target)) > 0.1);
}

BOOST_AUTO_TEST_CASE(a_large_plate_is_morphed_and_gauss_newton_is_more_isometric)
{
  const Pose_mesh pm(IM::rolled_plate(side, side, 2.0, 4.0, 0.2));
  const Surface_mesh& mesh = pm.mesh;
  BOOST_TEST(num_faces(mesh) == 2 * side * side);
  const Morph refined(mesh, mesh.points(), pm.target,
                      IM::parameters::reconstruction_method(IM::Reconstruction_method::refined));
  const Morph gauss_newton(
    mesh, mesh.points(), pm.target,
    IM::parameters::reconstruction_method(IM::Reconstruction_method::gauss_newton).number_of_threads(2));
  BOOST_TEST(endpoint_error(pm, refined) < 1e-9);
  BOOST_TEST(endpoint_error(pm, gauss_newton) < 1e-9);
  for(double t : {0.3, 0.5}) {
    refined.pose_at(t, pm.frame);
    const double e_refined = isometric_energy(mesh, mesh.points(), pm.target, t, pm.frame, 0.1);
    gauss_newton.pose_at(t, pm.frame);
    const double e_ours = isometric_energy(mesh, mesh.points(), pm.target, t, pm.frame, 0.1);
    BOOST_TEST_MESSAGE("t = " << t << ": E refined " << e_refined << ", E gauss-newton " << e_ours);
    BOOST_TEST(e_ours < 0.5 * e_refined, "t = " << t << ": E " << e_ours << " against refined's " << e_refined);
  }
  // the same frames from a setup on one thread
  const Morph on_one_thread(mesh, mesh.points(), pm.target,
                            IM::parameters::reconstruction_method(IM::Reconstruction_method::gauss_newton));
  Frame_checksum ours, theirs;
  ours.add_frame(mesh, gauss_newton, 0.3);
  theirs.add_frame(mesh, on_one_thread, 0.3);
  BOOST_TEST(ours.value == theirs.value);
}

BOOST_AUTO_TEST_CASE(a_large_torus_is_morphed_by_the_refined_method)
{
  const Pose_mesh pm(IM::bumpy_torus(side, side));
  const Surface_mesh& mesh = pm.mesh;
  BOOST_TEST(num_faces(mesh) == 2 * side * side);
  const Morph refined(mesh, mesh.points(), pm.target,
                      IM::parameters::reconstruction_method(IM::Reconstruction_method::refined));
  BOOST_TEST(endpoint_error(pm, refined) < 1e-9);
  // in between, more isometric than linear vertex interpolation
  const double t = 0.5;
  refined.pose_at(t, pm.frame);
  const double e_refined = isometric_energy(mesh, mesh.points(), pm.target, t, pm.frame, 0.1);
  for(auto v : vertices(mesh)) {
    const Eigen::Vector3d p = 0.5 * (vec(mesh.point(v)) + vec(pm.target[v]));
    pm.frame[v] = Point(p.x(), p.y(), p.z());
  }
  const double e_linear = isometric_energy(mesh, mesh.points(), pm.target, t, pm.frame, 0.1);
  BOOST_TEST_MESSAGE("t = 0.5: E refined " << e_refined << ", E linear " << e_linear);
  BOOST_TEST(e_refined < e_linear);
}
