// The `gauss-newton` reconstruction method through the public Isometric_morph API: exact cases stay exact,
// endpoints are reproduced, the isometric energy E is lower than the refined method's (on a generated pair
// without an isometric path and on the finger of ../shared/data, skipped visibly without it) and on the finger
// within 10% of a long run of the fit, on a generated pair within 12% also at times between the anchors, a
// coherent motion (no jump from frame to frame); where the source and the target lie on two branches of minima
// (a popping dome), every frame near its basin's minimum with one switch where the branches are equal; the
// frames do not depend on the number of threads, a callback follows the setup and can stop it, the bending
// weight moves the result the expected way, and bad options get a clear error, in the library and in the tool.
#define BOOST_TEST_MODULE gauss_newton_method
#include <boost/test/unit_test.hpp>

#include "test_support.h"
#include "tool_workspace.h"
#include "../../src/pose_pair_io.h"

#include <CGAL/Isometric_morphing/internal/method_names.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Isometric_energy_terms.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

using namespace test;

namespace {

typedef IM::Isometric_morph<Surface_mesh> Morph;

auto with(IM::Reconstruction_method method, double bending_weight = 0.1)
{
  return IM::parameters::reconstruction_method(method).bending_weight(bending_weight);
}

// Frames of `morph` equal to those of `reference` bit for bit, and the endpoints and lengths exact.
void check_exact_as(const Pose_mesh& pm, const Morph& morph, const Morph& reference)
{
  const Surface_mesh& mesh = pm.mesh;
  const double diagonal = bounding_box_diagonal(mesh, mesh.points());
  const auto other = pm.frame;
  Surface_mesh copy = mesh;
  auto reference_frame = copy.add_property_map<Vertex, Point>("v:reference").first;
  for(int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    morph.pose_at(t, other);
    reference.pose_at(t, reference_frame);
    BOOST_TEST(max_distance_across(mesh, other, copy, reference_frame) == 0.0, "t = " << t);
    const double error = IM::relative_length_error(mesh, mesh.points(), pm.target, t, other, Kernel()).max;
    BOOST_TEST(error < 1e-9, "t = " << t << ": max relative length error " << error);
  }
  morph.pose_at(0.0, other);
  BOOST_TEST(max_distance(mesh, other, mesh.points()) < 1e-9 * diagonal);
  morph.pose_at(1.0, other);
  BOOST_TEST(max_distance(mesh, other, pm.target) < 1e-9 * diagonal);
}

// The budget of a long run of the fit, the reference for E (as in gauss_newton_benchmark).
IM::internal::Gauss_newton_options long_run_options()
{
  IM::internal::Gauss_newton_options options;
  options.max_iterations = 60;
  options.max_cg_iterations = 300;
  options.cg_tolerance = 1e-3;
  options.relative_decrease = 1e-7;
  options.max_rejections_in_a_row = 0;
  return options;
}

// A grid over [-1, 1]^2 with a dome of height `up` in the source and `down`, downwards, in the target: along the
// shape-space line the lengths stay the dome's while the dihedral angles pass through 0 at t = 0.5, so every frame
// has two minima, a dome up and a dome down, and the source and the target lie on different ones.
IM::Pose_pair popping_dome(std::size_t n, double up, double down)
{
  IM::Pose_pair pair;
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * double(i) / double(n), y = -1 + 2.0 * double(j) / double(n), r2 = x * x + y * y;
      const double bump = r2 < 1 ? (1 - r2) * (1 - r2) : 0;
      pair.source.push_back({x, y, up * bump});
      pair.target.push_back({x, y, -down * bump});
    }
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      pair.triangles.push_back({a, b, d});
      pair.triangles.push_back({a, d, c});
    }
  return pair;
}

} // namespace

BOOST_AUTO_TEST_CASE(exact_cases_stay_exact)
{
  std::vector<IM::Pose_pair> pairs = {IM::random_bent_polygon(27, 1), IM::random_bent_polygon(41, 3),
                                      IM::folded_plate(6, 3, {2, 4}, {0.5, -1.0}, {2.0, 0.3}),
                                      IM::sheared_tube(CGAL_PI / 2, CGAL_PI / 3)};
  // A rigid motion of a mesh with interior vertices and no isometric freedom: the bulged plate moved.
  IM::Pose_pair rigid = stretched_plate();
  const Eigen::Isometry3d motion = Eigen::Translation3d(1, -2, 0.5) * Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized());
  for(std::size_t i = 0; i < rigid.source.size(); ++i) {
    const Eigen::Vector3d q = motion * Eigen::Vector3d(rigid.target[i][0], rigid.target[i][1], rigid.target[i][2]);
    rigid.source[i] = rigid.target[i];
    rigid.target[i] = {q.x(), q.y(), q.z()};
  }
  pairs.push_back(rigid);
  for(const IM::Pose_pair& pair : pairs) {
    const Pose_mesh pm(pair);
    const Morph gauss_newton(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton));
    const Morph refined(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::refined));
    BOOST_TEST(gauss_newton.method() == IM::Reconstruction_method::gauss_newton);
    BOOST_TEST(gauss_newton.uses_exact_walk());
    check_exact_as(pm, gauss_newton, refined);
  }
}

BOOST_AUTO_TEST_CASE(endpoints_are_reproduced_and_E_is_lower_than_refined)
{
  const Pose_mesh pm(stretched_plate());
  const Surface_mesh& mesh = pm.mesh;
  const Morph gauss_newton(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton));
  const Morph refined(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::refined));
  BOOST_TEST(!gauss_newton.uses_exact_walk());
  BOOST_TEST(gauss_newton.number_of_factorizations() == 2u);
  BOOST_TEST(endpoint_error(pm, gauss_newton) < 1e-9);
  for(int k = 1; k < 10; ++k) {
    const double t = k / 10.0;
    refined.pose_at(t, pm.frame);
    const double e_refined = isometric_energy(mesh, mesh.points(), pm.target, t, pm.frame, 0.1);
    gauss_newton.pose_at(t, pm.frame);
    const double e_ours = isometric_energy(mesh, mesh.points(), pm.target, t, pm.frame, 0.1);
    BOOST_TEST_MESSAGE("t = " << t << ": E refined " << e_refined << ", E gauss-newton " << e_ours);
    BOOST_TEST(e_ours < 0.5 * e_refined, "t = " << t << ": E " << e_ours << " against refined's " << e_refined);
  }
}

BOOST_AUTO_TEST_CASE(the_finger_is_more_isometric_than_with_refined)
{
  const std::string data = ISOMETRIC_MORPHING_DATA_DIR;
  const std::string source = data + "/goast/finger/finger0.ply", target = data + "/goast/finger/finger1.ply";
  if(!std::filesystem::exists(source) || !std::filesystem::exists(target)) {
    say_skipped("the finger pair is not in " + data);
    BOOST_WARN_MESSAGE(false, "the finger pair is not in " + data + ": this case is skipped");
    return;
  }
  auto pm = isometric_morph_io::read_pose_pair(source, target);
  const Surface_mesh& mesh = pm.mesh;
  const Morph gauss_newton(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton));
  const Morph refined(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::refined));
  auto frame = pm.mesh.add_property_map<Vertex, Point>("v:frame").first;
  for(double t : {0.25, 0.5, 0.75}) {
    refined.pose_at(t, frame);
    const double e_refined = isometric_energy(mesh, mesh.points(), pm.target, t, frame, 0.1);
    const double rms_refined = IM::relative_length_error(mesh, mesh.points(), pm.target, t, frame, Kernel()).rms;
    gauss_newton.pose_at(t, frame);
    const double e_ours = isometric_energy(mesh, mesh.points(), pm.target, t, frame, 0.1);
    const double rms_ours = IM::relative_length_error(mesh, mesh.points(), pm.target, t, frame, Kernel()).rms;
    BOOST_TEST_MESSAGE("finger t = " << t << ": E " << e_ours << " (refined " << e_refined << "), RMS " << rms_ours
                                     << " (refined " << rms_refined << ")");
    BOOST_TEST(e_ours < 0.5 * e_refined, "t = " << t << ": E " << e_ours << " against refined's " << e_refined);
    BOOST_TEST(rms_ours < rms_refined / 2, "t = " << t << ": RMS " << rms_ours << " against refined's " << rms_refined);
  }
}

BOOST_AUTO_TEST_CASE(the_finger_is_within_10_percent_of_a_long_run)
{
  // E at t = 0.5 against a long run of the same fit (60 steps of up to 300 CG iterations) from the refined frame,
  // E computed independently by isometric_energy() (measured: 1.01x, gauss_newton_benchmark).
  const std::string data = ISOMETRIC_MORPHING_DATA_DIR;
  const std::string source = data + "/goast/finger/finger0.ply", target = data + "/goast/finger/finger1.ply";
  if(!std::filesystem::exists(source) || !std::filesystem::exists(target)) {
    say_skipped("the finger pair is not in " + data);
    BOOST_WARN_MESSAGE(false, "the finger pair is not in " + data + ": this case is skipped");
    return;
  }
  namespace internal = IM::internal;
  auto pm = isometric_morph_io::read_pose_pair(source, target);
  const Surface_mesh& mesh = pm.mesh;
  const double t = 0.5;
  const Morph gauss_newton(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton));
  const Morph refined(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::refined));
  auto frame = pm.mesh.add_property_map<Vertex, Point>("v:frame").first;
  gauss_newton.pose_at(t, frame);
  const double e_ours = isometric_energy(mesh, mesh.points(), pm.target, t, frame, 0.1);

  const internal::Mesh_indices<Surface_mesh> index(mesh);
  const internal::Isometric_energy_terms terms(mesh, index, mesh.points(), pm.target, Kernel());
  const internal::Gauss_newton_fit<> fit(mesh.number_of_vertices(), terms.edge_ends, terms.hinges, terms.mean_lengths());
  const IM::internal::Gauss_newton_options long_run = long_run_options();
  refined.pose_at(t, frame);
  std::vector<Eigen::Vector3d> x(mesh.number_of_vertices());
  for(Vertex v : vertices(mesh)) x[index(v)] = vec(frame[v]);
  fit.fit(terms.lengths_at(t), terms.angles_at(t), x, long_run);
  for(Vertex v : vertices(mesh)) frame[v] = Point(x[index(v)].x(), x[index(v)].y(), x[index(v)].z());
  const double e_long = isometric_energy(mesh, mesh.points(), pm.target, t, frame, 0.1);
  BOOST_TEST_MESSAGE("finger t = 0.5: E " << e_ours << ", long run " << e_long);
  BOOST_TEST(e_long > 0);
  BOOST_TEST(e_ours <= 1.1 * e_long, "E " << e_ours << " against the long run's " << e_long);
}

BOOST_AUTO_TEST_CASE(frames_between_the_anchors_are_within_12_percent_of_a_long_run_and_coherent)
{
  // The anchors are at k / 8: at times between them the frame starts from the interpolated correction, and
  // takes no step where that start is within 1.1x of the minimum's E estimated from the anchors (a little above
  // the minimum: 12% is the bound). E there against the lower of two long runs of the fit, from our frame and
  // from refined's (measured: within 1.022x, and 1.068x at t = 0.025, whose start needs no step; with a step at
  // every frame and longer anchor fits within 1.0001x; without the anchors 1.05-1.08x). t = 0.025 and 0.975,
  // the first and the last interior frames of 41, lie between an end and the first anchor, where the correction
  // curve's end velocities matter (test_gauss_newton checks those velocities).
  namespace internal = IM::internal;
  const Pose_mesh pm(stretched_plate());
  const Surface_mesh& mesh = pm.mesh;
  const Morph gauss_newton(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton));
  const Morph refined(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::refined));
  const internal::Mesh_indices<Surface_mesh> index(mesh);
  const internal::Isometric_energy_terms terms(mesh, index, mesh.points(), pm.target, Kernel());
  const internal::Gauss_newton_fit<> fit(mesh.number_of_vertices(), terms.edge_ends, terms.hinges, terms.mean_lengths());
  const IM::internal::Gauss_newton_options long_run = long_run_options();
  auto positions = [&](const Morph& morph, double t) {
    morph.pose_at(t, pm.frame);
    std::vector<Eigen::Vector3d> x(mesh.number_of_vertices());
    for(Vertex v : vertices(mesh)) x[index(v)] = vec(pm.frame[v]);
    return x;
  };
  for(double t : {0.025, 0.06, 0.3, 0.55, 0.81, 0.975}) {
    const std::vector<Eigen::Vector3d> ours = positions(gauss_newton, t);
    const double e_ours = fit.energy(terms.lengths_at(t), terms.angles_at(t), ours);
    double e_long = HUGE_VAL;
    for(std::vector<Eigen::Vector3d> x : {ours, positions(refined, t)})
      e_long = std::min(e_long, fit.fit(terms.lengths_at(t), terms.angles_at(t), x, long_run).energy);
    BOOST_TEST_MESSAGE("t = " << t << ": E " << e_ours << ", long run " << e_long);
    BOOST_TEST(e_long > 0);
    BOOST_TEST(e_ours <= 1.12 * e_long, "t = " << t << ": E " << e_ours << " against the long run's " << e_long);
  }
  // Coherence (../shared/METRICS.md): with 41 frames, the largest RMS vertex step at most 1.5x the median.
  std::vector<double> steps;
  std::vector<Eigen::Vector3d> previous = positions(gauss_newton, 0);
  for(int k = 1; k <= 40; ++k) {
    const std::vector<Eigen::Vector3d> x = positions(gauss_newton, k / 40.0);
    double sum = 0;
    for(std::size_t v = 0; v < x.size(); ++v) sum += (x[v] - previous[v]).squaredNorm();
    steps.push_back(std::sqrt(sum / double(x.size())));
    previous = x;
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + 20, sorted.end());
  const double jump = *std::max_element(steps.begin(), steps.end()) / sorted[20];
  BOOST_TEST_MESSAGE("jump ratio " << jump);
  BOOST_TEST(jump <= 1.5);
}

// Neither on the threads that compute the frames nor on those of the setup (the anchors of a bisection level are
// fitted at once).
BOOST_AUTO_TEST_CASE(frames_do_not_depend_on_the_number_of_threads)
{
  const Pose_mesh pm(stretched_plate());
  const Surface_mesh& mesh = pm.mesh;
  const Morph morph(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton));
  const Morph set_up_on_three(mesh, mesh.points(), pm.target,
                              with(IM::Reconstruction_method::gauss_newton).number_of_threads(3));
  const int frames = 12;
  auto checksums_with = [&](const Morph& m, int threads) {
    std::vector<std::uint64_t> sums(frames);
    std::vector<std::thread> workers;
    for(int w = 0; w < threads; ++w)
      workers.emplace_back([&, w] {
        const Surface_mesh copy = mesh;  // its frame maps are this thread's
        for(int k = w; k < frames; k += threads) {
          Frame_checksum sum;
          sum.add_frame(copy, m, k / double(frames - 1));
          sums[k] = sum.value;
        }
      });
    for(std::thread& worker : workers) worker.join();
    return sums;
  };
  const std::vector<std::uint64_t> one = checksums_with(morph, 1);
  BOOST_TEST(checksums_with(morph, 3) == one, boost::test_tools::per_element());
  BOOST_TEST(checksums_with(morph, 1) == one, boost::test_tools::per_element());  // and after other frames here
  BOOST_TEST(checksums_with(set_up_on_three, 1) == one, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(the_callback_follows_the_setup_on_the_calling_thread_and_stops_it)
{
  const Pose_mesh pm(stretched_plate());
  const Surface_mesh& mesh = pm.mesh;
  const Morph plain(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton));
  const auto caller = std::this_thread::get_id();
  for(std::size_t threads : {1, 2}) {
    std::vector<double> shares;
    bool elsewhere = false;
    const std::function<bool(double)> follow = [&](double share) {
      shares.push_back(share);
      elsewhere = elsewhere || std::this_thread::get_id() != caller;
      return true;
    };
    const Morph followed(mesh, mesh.points(), pm.target,
                         with(IM::Reconstruction_method::gauss_newton).number_of_threads(threads).callback(follow));
    BOOST_TEST(!elsewhere);
    BOOST_TEST(shares.front() == 0.0);
    BOOST_TEST(shares.back() == 1.0);
    BOOST_TEST(std::is_sorted(shares.begin(), shares.end()));
    // the anchors' fits check in at every step: many calls between the path (0.1) and the end
    const auto during_fits = std::count_if(shares.begin(), shares.end(), [](double s) { return s > 0.1 && s < 1; });
    BOOST_TEST(during_fits >= 10, during_fits << " calls during the fits, " << threads << " threads");
    for(double t : {0.3, 0.5, 0.8}) {
      Frame_checksum a, b;
      a.add_frame(mesh, plain, t);
      b.add_frame(mesh, followed, t);
      BOOST_TEST(a.value == b.value, "t = " << t);
    }

    // stopped once half the setup is done: the constructor throws at once, without asking again
    std::size_t calls = 0, calls_when_stopped = 0;
    const std::function<bool(double)> stop_at_half = [&](double share) {
      ++calls;
      if(share >= 0.5 && calls_when_stopped == 0) calls_when_stopped = calls;
      return share < 0.5;
    };
    BOOST_CHECK_THROW(Morph(mesh, mesh.points(), pm.target,
                            with(IM::Reconstruction_method::gauss_newton).number_of_threads(threads).callback(stop_at_half)),
                      IM::Setup_cancelled);
    BOOST_TEST(calls_when_stopped > 0);
    BOOST_TEST(calls == calls_when_stopped);
  }
  // any method: a callback that says stop at its first call stops the setup there
  BOOST_CHECK_THROW(Morph(mesh, mesh.points(), pm.target,
                          IM::parameters::callback(std::function<bool(double)>([](double) { return false; }))),
                    IM::Setup_cancelled);
}

BOOST_AUTO_TEST_CASE(a_larger_bending_weight_bends_more_faithfully_and_stretches_more)
{
  const Pose_mesh pm(stretched_plate());
  const Surface_mesh& mesh = pm.mesh;
  const Morph light(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton, 0.03));
  const Morph heavy(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton, 1.0));
  for(double t : {0.3, 0.5, 0.7}) {
    light.pose_at(t, pm.frame);
    const double rms_light = IM::relative_length_error(mesh, mesh.points(), pm.target, t, pm.frame, Kernel()).rms;
    const double dihedral_light = IM::mean_dihedral_deviation(mesh, mesh.points(), pm.target, t, pm.frame, Kernel());
    heavy.pose_at(t, pm.frame);
    const double rms_heavy = IM::relative_length_error(mesh, mesh.points(), pm.target, t, pm.frame, Kernel()).rms;
    const double dihedral_heavy = IM::mean_dihedral_deviation(mesh, mesh.points(), pm.target, t, pm.frame, Kernel());
    BOOST_TEST_MESSAGE("t = " << t << ": w = 0.03: RMS " << rms_light << ", dihedral " << dihedral_light
                              << "; w = 1: RMS " << rms_heavy << ", dihedral " << dihedral_heavy);
    BOOST_TEST(dihedral_heavy < dihedral_light, "t = " << t);
    BOOST_TEST(rms_heavy > rms_light, "t = " << t);
  }
}

BOOST_AUTO_TEST_CASE(a_bad_bending_weight_is_refused_with_a_clear_error)
{
  const Pose_mesh pm(stretched_plate());
  for(double w : {-0.1, std::nan(""), HUGE_VAL}) {
    try {
      const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton, w));
      BOOST_ERROR("the bending weight " << w << " was accepted");
    } catch(const IM::Invalid_input& e) {
      BOOST_TEST(std::string(e.what()).find("the bending weight must be a finite number of at least 0") !=
                   std::string::npos,
                 e.what());
    }
  }
}

BOOST_AUTO_TEST_CASE(the_method_is_named_gauss_newton)
{
  BOOST_TEST(std::string(IM::method_name(IM::Reconstruction_method::gauss_newton)) == "gauss-newton");
  BOOST_TEST((IM::internal::method_from_name("gauss-newton") == IM::Reconstruction_method::gauss_newton));
}

BOOST_AUTO_TEST_CASE(the_tool_runs_the_method_and_refuses_a_bad_bending_weight)
{
  const Tool_workspace ws("gauss_newton_method");
  ws.write_pair(stretched_plate(), "plate");
  std::string errors;
  BOOST_TEST(ws.run(ws.pair("plate") + " -m gauss-newton --bending-weight 0.5 -f none -o " + ws.file("out") +
                      " --metrics " + ws.file("m.json"), errors) == 0, errors);
  BOOST_TEST(Tool_workspace::read(ws.file("m.json")).find("\"gauss-newton\"") != std::string::npos);
  for(const std::string w : {"-1", "nan", "inf", "x"}) {
    BOOST_TEST(ws.run(ws.pair("plate") + " -m gauss-newton --bending-weight " + w + " -f none -o " + ws.file("out"),
                      errors) == 2, w);
    BOOST_TEST(errors.find("error: option --bending-weight expects a number") != std::string::npos, errors);
  }
}

BOOST_AUTO_TEST_CASE(where_the_ends_lie_on_two_branches_the_morph_switches_once_where_they_are_equal)
{
  // The popping dome: the source's branch (dome up) is the lower one before t = 0.5, the target's after. The
  // morph follows the lower branch at every frame of 41 (E within 1.5x of the minimum of the frame's basin, a long
  // run of the fit from it), and switches once, between two frames of about the same E (the step there is the
  // only one above 1.5x the median).
  namespace internal = IM::internal;
  const std::size_t n = 10;
  const Pose_mesh pm(popping_dome(n, 0.6, 0.5));
  const Surface_mesh& mesh = pm.mesh;
  const Morph morph(mesh, mesh.points(), pm.target, with(IM::Reconstruction_method::gauss_newton));
  const internal::Mesh_indices<Surface_mesh> index(mesh);
  const internal::Isometric_energy_terms terms(mesh, index, mesh.points(), pm.target, Kernel());
  const internal::Gauss_newton_fit<> fit(mesh.number_of_vertices(), terms.edge_ends, terms.hinges, terms.mean_lengths());
  const IM::internal::Gauss_newton_options long_run = long_run_options();
  std::vector<std::vector<Eigen::Vector3d> > frames;
  std::vector<double> energies;
  for(int k = 0; k <= 40; ++k) {
    const double t = k / 40.0;
    morph.pose_at(t, pm.frame);
    std::vector<Eigen::Vector3d> x(mesh.number_of_vertices());
    for(Vertex v : vertices(mesh)) x[index(v)] = vec(pm.frame[v]);
    energies.push_back(fit.energy(terms.lengths_at(t), terms.angles_at(t), x));
    frames.push_back(x);
    if(k == 0 || k == 40) continue;
    const double basin = fit.fit(terms.lengths_at(t), terms.angles_at(t), x, long_run).energy;
    BOOST_TEST(energies.back() <= 1.5 * basin, "t = " << t << ": E " << energies.back() << ", its basin's " << basin);
  }
  // The dome's height at its centre over the corner's: up, then down.
  const std::size_t centre = (n / 2) * (n + 1) + n / 2;
  auto height = [&](const std::vector<Eigen::Vector3d>& x) {
    const Eigen::Vector3d e1 = (x[n] - x[0]).normalized(), e2 = (x[n * (n + 1)] - x[0]).normalized();
    return (x[centre] - x[0]).dot(e1.cross(e2).normalized());
  };
  std::vector<double> steps;
  for(int k = 1; k <= 40; ++k) {
    double sum = 0;
    for(std::size_t v = 0; v < frames[k].size(); ++v) sum += (frames[k][v] - frames[k - 1][v]).squaredNorm();
    steps.push_back(std::sqrt(sum / double(frames[k].size())));
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + 20, sorted.end());
  const int pop = int(std::max_element(steps.begin(), steps.end()) - steps.begin()) + 1;  // frames pop - 1, pop
  for(int k = 1; k <= 40; ++k)
    if(k != pop) BOOST_TEST(steps[k - 1] <= 1.5 * sorted[20], "step to frame " << k);
  for(int k = 0; k <= 40; ++k) BOOST_TEST((height(frames[k]) > 0) == (k < pop), "frame " << k);
  const double before = energies[pop - 1], after = energies[pop];
  BOOST_TEST_MESSAGE("the switch between t = " << (pop - 1) / 40.0 << " and " << pop / 40.0 << ": E " << before
                     << " and " << after);
  BOOST_TEST(std::abs(before - after) <= 0.1 * std::max(before, after));
}
