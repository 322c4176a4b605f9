// The API as a user meets it: the one-line constructor, the free function, each named parameter doing what it
// says, the kernels agreeing, and the output-map rule with Polyhedron_3.
#define BOOST_TEST_MODULE test_api
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/SparseLU>

#include <algorithm>
#include <vector>

using namespace test;
typedef IM::Isometric_morph<Surface_mesh> Morph;
typedef IM::Reconstruction_method Method;

namespace {

// The frame at t as doubles, in vertex order.
template <class Mesh, class MorphType>
std::vector<Eigen::Vector3d> frame_at(const Mesh& mesh, const MorphType& morph, double t)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type
    P;
  auto frame = get(CGAL::dynamic_vertex_property_t<P>(), mesh);
  morph.pose_at(t, frame);
  std::vector<Eigen::Vector3d> result;
  for(auto v : vertices(mesh)) {
    const P& p = get(frame, v);
    result.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return result;
}

double max_distance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b)
{
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

// The pose pair as two meshes of any point type.
template <class Mesh>
void two_meshes(const IM::Pose_pair& pair, Mesh& source, Mesh& target)
{
  IM::make_mesh(pair.source, pair.triangles, source);
  IM::make_mesh(pair.target, pair.triangles, target);
}

std::vector<Eigen::Vector3d> as_vectors(const Points& points)
{
  std::vector<Eigen::Vector3d> result;
  for(const auto& p : points) result.emplace_back(p[0], p[1], p[2]);
  return result;
}

double frame_rms(const Pose_mesh& pm, const Morph& morph, double t)
{
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), pm.mesh);
  morph.pose_at(t, frame);
  return IM::relative_length_error(pm.mesh, pm.mesh.points(), pm.target, t, frame, Kernel()).rms;
}

} // namespace

// Two meshes and nothing else: frame 0 is the source, frame 1 the target, and the frames are those of the
// one-mesh form with the target as a second point map.
BOOST_AUTO_TEST_CASE(one_line_constructor)
{
  const IM::Pose_pair pair = IM::folded_plate(6, 3, {2, 4}, {0.4, -0.8}, {1.1, 0.3});
  Surface_mesh source, target;
  two_meshes(pair, source, target);
  const Morph morph(source, target);
  BOOST_TEST(morph.method() == Method::refined);
  BOOST_TEST(max_distance(frame_at(source, morph, 0), as_vectors(pair.source)) < 1e-9);
  BOOST_TEST(max_distance(frame_at(source, morph, 1), as_vectors(pair.target)) < 1e-9);

  const Pose_mesh pm(pair);
  const Morph one_mesh(pm.mesh, pm.mesh.points(), pm.target);
  BOOST_TEST(max_distance(frame_at(source, morph, 0.4), frame_at(pm.mesh, one_mesh, 0.4)) == 0.0);
}

// The free function gives the class's frame, with the same named parameters.
BOOST_AUTO_TEST_CASE(free_function_is_the_class_for_one_frame)
{
  const Pose_mesh pm(stretched_plate());
  for(Method method : {Method::automatic, Method::tree, Method::least_squares}) {
    const auto np = IM::parameters::reconstruction_method(method);
    auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), pm.mesh);
    IM::isometric_morph_pose(pm.mesh, pm.mesh.points(), pm.target, 0.37, frame, np);
    std::vector<Eigen::Vector3d> free_frame;
    for(auto v : vertices(pm.mesh)) free_frame.push_back(vec(get(frame, v)));
    BOOST_TEST(max_distance(free_frame, frame_at(pm.mesh, Morph(pm.mesh, pm.mesh.points(), pm.target, np), 0.37)) ==
               0.0);
  }
  // and refuses what the class refuses
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), pm.mesh);
  BOOST_CHECK_THROW(IM::isometric_morph_pose(pm.mesh, pm.mesh.points(), pm.target, std::nan(""), frame),
                    IM::Invalid_input);
}

BOOST_AUTO_TEST_CASE(reconstruction_method_chooses_the_method)
{
  const Pose_mesh plate(IM::folded_plate(4, 2, {1, 3}, {0.9, -2.0}, {-0.4, 1.5}));
  const Pose_mesh polygon(IM::random_bent_polygon(12, 3));
  BOOST_TEST(Morph(plate.mesh, plate.mesh.points(), plate.target).method() == Method::refined);
  BOOST_TEST(Morph(polygon.mesh, polygon.mesh.points(), polygon.target).method() == Method::polygon);
  for(Method method : {Method::tree, Method::average, Method::exponential, Method::least_squares})
    BOOST_TEST(Morph(plate.mesh, plate.mesh.points(), plate.target, IM::parameters::reconstruction_method(method))
                 .method() == method);
  // the polygon method refuses a mesh that is not a triangulated polygon
  BOOST_CHECK_THROW(Morph(plate.mesh, plate.mesh.points(), plate.target,
                          IM::parameters::reconstruction_method(Method::polygon)),
                    IM::Invalid_input);
}

BOOST_AUTO_TEST_CASE(root_face_is_the_root)
{
  const Pose_mesh pm(IM::folded_plate(4, 2, {1, 3}, {0.9, -2.0}, {-0.4, 1.5}));
  const Morph by_default(pm.mesh, pm.mesh.points(), pm.target, IM::parameters::reconstruction_method(Method::tree));
  for(auto f : faces(pm.mesh)) {
    if(f == by_default.root_face()) continue;
    const Morph morph(pm.mesh, pm.mesh.points(), pm.target,
                      IM::parameters::reconstruction_method(Method::tree).root_face(f));
    BOOST_TEST(morph.root_face() == f);
  }
}

BOOST_AUTO_TEST_CASE(candidate_budget_bounds_the_exponential_method)
{
  const Pose_mesh pm(IM::folded_plate(4, 2, {1, 3}, {0.9, -2.0}, {-0.4, 1.5}));
  const auto exponential = IM::parameters::reconstruction_method(Method::exponential);
  BOOST_CHECK_THROW(Morph(pm.mesh, pm.mesh.points(), pm.target, exponential.candidate_budget(3)),
                    IM::Candidate_budget_exceeded);
  BOOST_CHECK_NO_THROW(Morph(pm.mesh, pm.mesh.points(), pm.target, exponential));  // the default: 1e7
}

// More iterations lower the error; a tolerance of 1 stops after the first, one of 0 goes on.
BOOST_AUTO_TEST_CASE(refinement_iterations_and_tolerance)
{
  const Pose_mesh pm(stretched_plate());
  const auto refined = IM::parameters::reconstruction_method(Method::refined);
  const double start = frame_rms(pm, Morph(pm.mesh, pm.mesh.points(), pm.target, refined.refinement_iterations(0)), 0.5);
  const double one = frame_rms(pm, Morph(pm.mesh, pm.mesh.points(), pm.target, refined), 0.5);
  const double ten = frame_rms(pm, Morph(pm.mesh, pm.mesh.points(), pm.target,
                                         refined.refinement_iterations(10).refinement_tolerance(0)), 0.5);
  BOOST_TEST(one < start);
  BOOST_TEST(ten < one);
  const Morph stops(pm.mesh, pm.mesh.points(), pm.target, refined.refinement_iterations(10).refinement_tolerance(1));
  const Morph goes_on(pm.mesh, pm.mesh.points(), pm.target, refined.refinement_iterations(10).refinement_tolerance(0));
  BOOST_TEST(max_distance(frame_at(pm.mesh, stops, 0.5), frame_at(pm.mesh, goes_on, 0.5)) > 1e-6);
  BOOST_TEST(frame_rms(pm, stops, 0.5) > ten);
}

// The two-mesh form reads each mesh's points through its own vertex_point_map, and the package's parameters
// chain with CGAL's in either order.
BOOST_AUTO_TEST_CASE(vertex_point_maps_and_geom_traits)
{
  const IM::Pose_pair pair = IM::sheared_tube();
  const Pose_mesh pm(pair);
  Surface_mesh source, target;
  two_meshes(pair, source, target);
  // the poses in other maps, the meshes' own points swapped so that a morph ignoring the maps fails
  auto source_map = source.add_property_map<Vertex, Point>("v:pose").first;
  auto target_map = target.add_property_map<Vertex, Point>("v:pose").first;
  IM::set_pose(source, pair.source, source_map);
  IM::set_pose(target, pair.target, target_map);
  IM::set_pose(source, pair.target, source.points());
  IM::set_pose(target, pair.source, target.points());
  const Morph morph(source, target,
                    IM::parameters::vertex_point_map(source_map).reconstruction_method(Method::tree).geom_traits(Kernel()),
                    CGAL::parameters::vertex_point_map(target_map));
  const Morph reference(pm.mesh, pm.mesh.points(), pm.target, IM::parameters::reconstruction_method(Method::tree));
  BOOST_TEST(morph.method() == Method::tree);
  for(double t : {0.0, 0.6, 1.0})
    BOOST_TEST(max_distance(frame_at(source, morph, t), frame_at(pm.mesh, reference, t)) == 0.0);
}

// EPICK, EPECK, Simple_cartesian<double> and <float>: all compute in double, so the three double-convertible
// kernels give the same frames; float rounds them to float.
BOOST_AUTO_TEST_CASE(kernels_agree)
{
  const IM::Pose_pair pair = IM::folded_plate(6, 3, {2, 4}, {0.4, -0.8}, {1.1, 0.3});
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_exact_constructions_kernel::Point_3> Exact_mesh;
  typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> Cartesian_mesh;
  typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<float>::Point_3> Float_mesh;
  Surface_mesh source, target;
  Exact_mesh exact_source, exact_target;
  Cartesian_mesh cartesian_source, cartesian_target;
  Float_mesh float_source, float_target;
  two_meshes(pair, source, target);
  two_meshes(pair, exact_source, exact_target);
  two_meshes(pair, cartesian_source, cartesian_target);
  two_meshes(pair, float_source, float_target);
  const Morph epick(source, target);
  const IM::Isometric_morph<Exact_mesh> epeck(exact_source, exact_target);
  const IM::Isometric_morph<Cartesian_mesh> cartesian(cartesian_source, cartesian_target);
  const IM::Isometric_morph<Float_mesh> single(float_source, float_target);
  for(double t : {0.0, 0.3, 0.7, 1.0}) {
    const std::vector<Eigen::Vector3d> reference = frame_at(source, epick, t);
    BOOST_TEST(max_distance(frame_at(exact_source, epeck, t), reference) < 1e-12);
    BOOST_TEST(max_distance(frame_at(cartesian_source, cartesian, t), reference) < 1e-12);
    // the float poses are the double ones rounded (relative 6e-8 on coordinates up to about 6)
    BOOST_TEST(max_distance(frame_at(float_source, single, t), reference) < 1e-5);
  }
}

// Polyhedron_3's descriptors are handles into the source: the frame goes to a dynamic property map of the
// source, and the source's own points stay as they are.
BOOST_AUTO_TEST_CASE(polyhedron_writes_into_a_dynamic_map_and_keeps_the_source)
{
  const IM::Pose_pair pair = IM::sheared_tube();
  Polyhedron source, target;
  two_meshes(pair, source, target);
  const IM::Isometric_morph<Polyhedron> morph(source, target);
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), source);
  morph.pose_at(0.5, frame);
  std::vector<Eigen::Vector3d> source_after, polyhedron_frame;
  for(auto v : vertices(source)) {
    source_after.push_back(vec(v->point()));
    polyhedron_frame.push_back(vec(get(frame, v)));
  }
  BOOST_TEST(max_distance(source_after, as_vectors(pair.source)) == 0.0);
  const Pose_mesh pm(pair);
  BOOST_TEST(max_distance(polyhedron_frame, frame_at(pm.mesh, Morph(pm.mesh, pm.mesh.points(), pm.target), 0.5)) <
             1e-12);
  BOOST_TEST(max_distance(polyhedron_frame, as_vectors(pair.source)) > 0.1);  // the frame is not the source
}

BOOST_AUTO_TEST_CASE(a_solver_given_through_the_traits_gives_the_same_morph)
{
  // Eigen's sparse LU through CGAL's traits takes the generic path of the solves (a linear_solver() call a
  // right-hand side, on one thread), the default its own: the frames agree to rounding, for each method that
  // solves sparse systems, on a stretched plate (no exact walk: the fits and the Gauss-Newton preconditioner
  // all solve).
  typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType> > LU_traits;
  typedef IM::Isometric_morph<Surface_mesh, Kernel, LU_traits> LU_morph;
  const Pose_mesh pm(stretched_plate());
  for(const Method method : {Method::least_squares, Method::refined, Method::gauss_newton}) {
    const auto np = IM::parameters::reconstruction_method(method).refinement_iterations(4).number_of_threads(2);
    const Morph by_default(pm.mesh, pm.mesh.points(), pm.target, np);
    const LU_morph by_lu(pm.mesh, pm.mesh.points(), pm.target, np);
    BOOST_TEST(!by_default.uses_exact_walk());
    BOOST_TEST(by_lu.number_of_factorizations() == by_default.number_of_factorizations());
    for(const double t : {0.25, 0.5, 0.8}) {
      const std::vector<Eigen::Vector3d> a = frame_at(pm.mesh, by_default, t), b = frame_at(pm.mesh, by_lu, t);
      const double moved = max_distance(a, frame_at(pm.mesh, by_default, 0.0));
      BOOST_TEST(max_distance(a, b) <= 1e-9, IM::method_name(method) << " at t = " << t << ": " << max_distance(a, b));
      BOOST_TEST(moved > 0.1);  // the frames differ from the source: the comparison means something
    }
  }
}

BOOST_AUTO_TEST_CASE(the_concurrency_tag_changes_no_frame)
{
  // The Gauss-Newton setup on TBB's threads (Parallel_tag, when linked with TBB) and on the calling thread alone
  // (Sequential_tag, whatever number_of_threads says): the same frames, bit for bit.
  typedef IM::Isometric_morph<Surface_mesh, Kernel, IM::Default_solver_traits, CGAL::Sequential_tag> Sequential;
  const Pose_mesh pm(stretched_plate());
  const auto np = IM::parameters::reconstruction_method(Method::gauss_newton).number_of_threads(4);
  const Morph parallel(pm.mesh, pm.mesh.points(), pm.target, np);
  const Sequential alone(pm.mesh, pm.mesh.points(), pm.target, np);
  BOOST_TEST(!parallel.uses_exact_walk());
  for(const double t : {0.1, 0.5, 0.9})
    BOOST_TEST(max_distance(frame_at(pm.mesh, parallel, t), frame_at(pm.mesh, alone, t)) == 0.0, "t = " << t);
}
