// The Gauss-Newton fit of the isometric energy (internal/reconstruction/Gauss_newton_fit.h): its analytic Jacobian
// against central finite differences of its own residuals, its energy against the package's independent metric
// functions, exact starts kept exactly, a lower energy from a perturbed start, its stop after three rejected steps in a
// row, a good start kept, and a clear exception on a degenerate start; the correction curve of its starts
// (Correction_curve.h): its nodes, a parabola reproduced on all of [0, 1] (also by a curve of scalars), C1 at the
// nodes, the same curve for any order of insertion; the parallel loop of the setup (Parallel_for.h): every task once,
// on any number of threads, and the lowest task's exception; the preconditioner's solve by two subtrees of its factor
// (Sparse_factorization.h) against Eigen's direct solve, the same bits on any number of threads.
#define BOOST_TEST_MODULE gauss_newton
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <CGAL/Isometric_morphing/internal/Parallel_for.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Correction_curve.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Isometric_energy_terms.h>

#include <CGAL/boost/graph/generators.h>

#include <atomic>
#include <random>
#include <stdexcept>
#include <thread>

using namespace test;
namespace internal = CGAL::Isometric_morphing::internal;
typedef internal::Gauss_newton_fit<> Fit;
typedef Eigen::Vector3d V3;

namespace {

// An icosahedron (closed) and a plate (with a border), their vertices moved randomly: a generic pose.
Surface_mesh perturbed_icosahedron(unsigned seed)
{
  Surface_mesh mesh;
  CGAL::make_icosahedron(mesh, Point(0, 0, 0), 1.0);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> shift(-0.15, 0.15);
  for(Vertex v : vertices(mesh)) {
    const Point p = mesh.point(v);
    mesh.point(v) = Point(p.x() + shift(random), p.y() + shift(random), p.z() + shift(random));
  }
  return mesh;
}

std::vector<V3> positions(const Surface_mesh& mesh)
{
  std::vector<V3> x;
  for(Vertex v : vertices(mesh)) x.push_back(vec(mesh.point(v)));
  return x;
}

// The problem of morphing `mesh` onto itself moved by `moved` (targets at t from both poses).
struct Problem
{
  Surface_mesh mesh;
  Surface_mesh::Property_map<Vertex, Point> target;
  internal::Mesh_indices<Surface_mesh> index;
  internal::Isometric_energy_terms terms;
  Fit fit;

  template <class Move>
  Problem(const Surface_mesh& m, Move moved)
    : mesh(m), target(mesh.add_property_map<Vertex, Point>("v:target").first), index(mesh),
      terms((fill(moved), mesh), index, mesh.points(), target, Kernel()),
      fit(mesh.number_of_vertices(), terms.edge_ends, terms.hinges, terms.mean_lengths())
  {}

  template <class Move>
  int fill(Move moved)
  {
    for(Vertex v : vertices(mesh)) target[v] = moved(mesh.point(v));
    return 0;
  }
};

// A rigid motion (a quarter turn about z and a shift), and the mesh's vertices moved randomly by up to 0.05 per
// coordinate: a start away from the minimum of its targets.
Point quarter_turn(const Point& q) { return Point(-q.y(), q.x(), q.z() + 3); }

std::vector<V3> noisy_positions(const Surface_mesh& mesh, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> shift(-0.05, 0.05);
  std::vector<V3> x = positions(mesh);
  for(V3& q : x) q += V3(shift(random), shift(random), shift(random));
  return x;
}

} // namespace

BOOST_AUTO_TEST_CASE(jacobian_matches_finite_differences)
{
  for(unsigned seed : {1u, 2u, 3u}) {
    Problem p(perturbed_icosahedron(seed), [](const Point& q) { return Point(q.x() * 1.2, q.y(), q.z() - 0.3 * q.x()); });
    const double t = 0.4;
    const auto lengths = p.terms.lengths_at(t), angles = p.terms.angles_at(t);
    std::vector<V3> x = positions(p.mesh);
    Eigen::VectorXd r;
    Eigen::SparseMatrix<double> jacobian;
    p.fit.residuals_and_jacobian(lengths, angles, x, r, jacobian);
    const Eigen::MatrixXd dense(jacobian);
    const double step = 1e-6;
    double worst = 0;
    for(std::size_t v = 0; v < x.size(); ++v)
      for(int c = 0; c < 3; ++c) {
        std::vector<V3> plus = x, minus = x;
        plus[v][c] += step;
        minus[v][c] -= step;
        Eigen::VectorXd r_plus, r_minus;
        Eigen::SparseMatrix<double> unused;
        p.fit.residuals_and_jacobian(lengths, angles, plus, r_plus, unused);
        p.fit.residuals_and_jacobian(lengths, angles, minus, r_minus, unused);
        const Eigen::VectorXd difference = (r_plus - r_minus) / (2 * step);
        worst = std::max(worst, (difference - dense.col(3 * v + c)).cwiseAbs().maxCoeff());
      }
    BOOST_TEST_MESSAGE("largest Jacobian entry error, seed " << seed << ": " << worst);
    BOOST_TEST(worst < 1e-6);
    BOOST_TEST(dense.cwiseAbs().maxCoeff() > 0.1);  // the comparison compares something
  }
}

BOOST_AUTO_TEST_CASE(energy_matches_the_package_metrics)
{
  // E's two sums, computed independently from the metric functions of morph_quality.h.
  Problem p(perturbed_icosahedron(4), [](const Point& q) { return Point(q.x(), q.y() * 0.8, q.z() + q.y() * q.y()); });
  Surface_mesh::Property_map<Vertex, Point> frame = p.mesh.add_property_map<Vertex, Point>("v:frame").first;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> shift(-0.05, 0.05);
  std::vector<V3> x;
  for(Vertex v : vertices(p.mesh)) {
    const Point q = p.mesh.point(v);
    frame[v] = Point(q.x() + shift(random), q.y() + shift(random), q.z() + shift(random));
    x.push_back(vec(frame[v]));
  }
  const double t = 0.3;
  const auto errors = IM::relative_length_errors(p.mesh, p.mesh.points(), p.target, t, frame, Kernel());
  double lengths_part = 0, angles_part = 0;
  for(double e : errors) lengths_part += e * e;
  for(auto e : edges(p.mesh)) {
    const double theta0 = IM::signed_dihedral_angle(p.mesh, p.mesh.points(), e, Kernel());
    const double change = std::remainder(IM::signed_dihedral_angle(p.mesh, p.target, e, Kernel()) - theta0, 2 * CGAL_PI);
    const double d = std::remainder(IM::signed_dihedral_angle(p.mesh, frame, e, Kernel()) - theta0 - t * change, 2 * CGAL_PI);
    angles_part += d * d;
  }
  const double expected = lengths_part + 0.01 * angles_part;
  const double energy = p.fit.energy(p.terms.lengths_at(t), p.terms.angles_at(t), x);
  BOOST_TEST(lengths_part > 1e-4);
  BOOST_TEST(angles_part > 1e-4);
  BOOST_TEST(std::abs(energy - expected) <= 1e-12 * expected);
}

BOOST_AUTO_TEST_CASE(exact_start_is_returned_unchanged)
{
  // A rigid motion: at every t the source itself has E = 0 (up to rounding), so the fit must not move it.
  const double c = std::cos(0.7), s = std::sin(0.7);
  Problem p(perturbed_icosahedron(6), [&](const Point& q) { return Point(c * q.x() - s * q.y() + 2, s * q.x() + c * q.y(), q.z() - 1); });
  for(double t : {0.0, 0.5, 1.0}) {
    std::vector<V3> x = positions(p.mesh);
    const std::vector<V3> start = x;
    const Fit::Report report = p.fit.fit(p.terms.lengths_at(t), p.terms.angles_at(t), x);
    BOOST_TEST(report.start_energy < 1e-20);
    BOOST_TEST(report.iterations == 0);
    double moved = 0;
    for(std::size_t v = 0; v < x.size(); ++v) moved = std::max(moved, (x[v] - start[v]).norm());
    BOOST_TEST(moved <= 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(perturbed_start_reaches_the_isometric_pose)
{
  // Targets of a rigid motion (E = 0 at the source), start = the source with noise: the fit must bring E down
  // by orders of magnitude and the shape back to the source's up to a rigid motion.
  Problem p(perturbed_icosahedron(7), quarter_turn);
  std::vector<V3> x = noisy_positions(p.mesh, 8);
  Fit::Options options;
  options.max_iterations = 30;
  options.max_cg_iterations = 200;
  options.cg_tolerance = 1e-6;
  options.relative_decrease = 0;
  p.fit.set_options(options);
  const Fit::Report report = p.fit.fit(p.terms.lengths_at(0.5), p.terms.angles_at(0.5), x);
  BOOST_TEST_MESSAGE("E " << report.start_energy << " -> " << report.energy << " in " << report.iterations
                     << " steps, " << report.cg_iterations << " CG iterations");
  BOOST_TEST(report.start_energy > 1e-3);
  BOOST_TEST(report.energy < 1e-16);
  Surface_mesh::Property_map<Vertex, Point> frame = p.mesh.add_property_map<Vertex, Point>("v:frame").first;
  for(Vertex v : vertices(p.mesh)) frame[v] = Point(x[p.index(v)].x(), x[p.index(v)].y(), x[p.index(v)].z());
  BOOST_TEST(rigid_alignment_residual(p.mesh, p.mesh.points(), frame) < 1e-7);
}

BOOST_AUTO_TEST_CASE(a_fit_stops_after_three_rejected_steps_in_a_row)
{
  // Once the fit of the problem above is at its minimum (E at rounding level), no step lowers E: with no limit
  // the fit goes on rejecting steps, with the default it stops at the third in a row. Its result is then the
  // no-limit fit's after as many steps, and after three fewer (they changed nothing).
  Problem p(perturbed_icosahedron(7), quarter_turn);
  const std::vector<V3> start = noisy_positions(p.mesh, 8);
  const auto lengths = p.terms.lengths_at(0.5), angles = p.terms.angles_at(0.5);
  Fit::Options options;
  options.max_iterations = 60;
  options.max_cg_iterations = 200;
  options.relative_decrease = 0;
  BOOST_TEST(options.max_rejections_in_a_row == 3);
  std::vector<V3> stopped = start;
  const Fit::Report report = p.fit.fit(lengths, angles, stopped, options);
  BOOST_TEST_MESSAGE("stopped after " << report.iterations << " steps, " << report.rejected_steps << " rejected, E "
                     << report.energy);
  BOOST_TEST(report.energy < 1e-16);
  BOOST_TEST(report.rejected_steps >= 3);
  options.max_rejections_in_a_row = 0;
  std::vector<V3> unlimited = start;
  const Fit::Report unlimited_report = p.fit.fit(lengths, angles, unlimited, options);
  BOOST_TEST(unlimited_report.iterations > report.iterations);
  BOOST_TEST(unlimited_report.rejected_steps > report.rejected_steps);
  for(int fewer : {0, 3}) {
    options.max_iterations = report.iterations - fewer;
    std::vector<V3> x = start;
    const Fit::Report shorter = p.fit.fit(lengths, angles, x, options);
    BOOST_TEST(shorter.energy == report.energy);
    BOOST_TEST(shorter.rejected_steps == report.rejected_steps - fewer);
    for(std::size_t v = 0; v < x.size(); ++v) BOOST_TEST((x[v] - stopped[v]).norm() == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(a_good_start_is_returned_unchanged)
{
  // A start whose E is at most good_start_energy is returned unchanged, bit for bit, with no step; a start
  // above it is fitted exactly as without the option. The same problem as above.
  Problem p(perturbed_icosahedron(7), quarter_turn);
  const std::vector<V3> start = noisy_positions(p.mesh, 8);
  const auto lengths = p.terms.lengths_at(0.5), angles = p.terms.angles_at(0.5);
  Fit::Options options;
  std::vector<V3> free_x = start;
  const Fit::Report free_run = p.fit.fit(lengths, angles, free_x, options);
  BOOST_TEST(free_run.iterations > 0);
  BOOST_TEST(free_run.energy < 0.1 * free_run.start_energy);
  for(double factor : {1.0, 1.5}) {
    options.good_start_energy = factor * free_run.start_energy;
    std::vector<V3> x = start;
    const Fit::Report kept = p.fit.fit(lengths, angles, x, options);
    BOOST_TEST(kept.iterations == 0);
    BOOST_TEST(kept.energy == free_run.start_energy);
    for(std::size_t v = 0; v < x.size(); ++v) BOOST_TEST((x[v] - start[v]).norm() == 0.0);
  }
  options.good_start_energy = 0.99 * free_run.start_energy;
  std::vector<V3> x = start;
  const Fit::Report fitted = p.fit.fit(lengths, angles, x, options);
  BOOST_TEST(fitted.iterations == free_run.iterations);
  BOOST_TEST(fitted.energy == free_run.energy);
  for(std::size_t v = 0; v < x.size(); ++v) BOOST_TEST((x[v] - free_x[v]).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(degenerate_start_is_refused)
{
  Problem p(perturbed_icosahedron(9), [](const Point& q) { return Point(q.x() * 1.1, q.y(), q.z()); });
  std::vector<V3> x = positions(p.mesh);
  x[p.terms.edge_ends[0][1]] = x[p.terms.edge_ends[0][0]];  // an edge of length 0: its two faces collapse
  BOOST_CHECK_THROW(p.fit.fit(p.terms.lengths_at(0.5), p.terms.angles_at(0.5), x), internal::Gauss_newton_failure);
  x = positions(p.mesh);
  x[2].x() = std::nan("");
  BOOST_CHECK_THROW(p.fit.fit(p.terms.lengths_at(0.5), p.terms.angles_at(0.5), x), internal::Gauss_newton_failure);
}

namespace {

// Per vertex v, the parabola t (1 - t) c_v (zero at 0 and 1), and a curve with its values at the given times as
// nodes, inserted in the order given.
V3 parabola(double t, std::size_t v) { return t * (1 - t) * V3(1.0 + double(v), -2.0, 0.5 * double(v)); }

internal::Correction_curve parabola_curve(const std::vector<double>& times, std::size_t vertices)
{
  internal::Correction_curve curve;
  for(double t : times) {
    std::vector<V3> values;
    for(std::size_t v = 0; v < vertices; ++v) values.push_back(parabola(t, v));
    curve.insert(t, values);
  }
  return curve;
}

// k / 8 for each k
std::vector<double> eighths(const std::vector<int>& ks)
{
  std::vector<double> times;
  for(int k : ks) times.push_back(k / 8.0);
  return times;
}

std::vector<V3> curve_at(const internal::Correction_curve& curve, double t, std::size_t vertices)
{
  std::vector<V3> p(vertices, V3(0.25, 0.5, -1.0));  // what it is added to
  curve.add_to(t, p);
  for(V3& q : p) q -= V3(0.25, 0.5, -1.0);
  return p;
}

} // namespace

BOOST_AUTO_TEST_CASE(correction_curve_passes_its_nodes_and_reproduces_a_parabola)
{
  const std::size_t n = 3;
  const internal::Correction_curve curve = parabola_curve(eighths({1, 7, 2, 6, 3, 5, 4}), n);
  BOOST_TEST(!curve.empty());
  BOOST_TEST(internal::Correction_curve().empty());
  // Nothing is added at 0, 1 and outside, or by an empty curve.
  for(double t : {-0.5, 0.0, 1.0, 1.5})
    for(const V3& q : curve_at(curve, t, n)) BOOST_TEST(q.norm() == 0.0, "t = " << t);
  for(const V3& q : curve_at(internal::Correction_curve(), 0.5, n)) BOOST_TEST(q.norm() == 0.0);
  for(int k = 1; k < 8; ++k) {
    const std::vector<V3> p = curve_at(curve, k / 8.0, n);
    for(std::size_t v = 0; v < n; ++v) BOOST_TEST((p[v] - parabola(k / 8.0, v)).norm() < 1e-15, "node " << k);
  }
  // Bessel's velocities at the nodes and the end velocities at 0 and 1 are the parabola's own: the cubic is the
  // parabola on all of [0, 1] (with the secant at the ends it is not, on the end segments), for evenly and
  // unevenly spaced nodes, and for a single node.
  for(const internal::Correction_curve& c : {curve, parabola_curve({0.8, 0.1, 0.35}, n), parabola_curve({0.3}, n)})
    for(int j = 1; j < 80; ++j) {
      const double t = j / 80.0;
      const std::vector<V3> p = curve_at(c, t, n);
      for(std::size_t v = 0; v < n; ++v) BOOST_TEST((p[v] - parabola(t, v)).norm() < 1e-14, "t = " << t);
    }
  // C1 at every node, the end segments included (one-sided difference quotients).
  const double h = 1e-6;
  for(int k = 1; k < 8; ++k) {
    const double t = k / 8.0;
    const std::vector<V3> before = curve_at(curve, t - h, n), at = curve_at(curve, t, n), after = curve_at(curve, t + h, n);
    for(std::size_t v = 0; v < n; ++v) {
      const V3 left = (at[v] - before[v]) / h, right = (after[v] - at[v]) / h;
      BOOST_TEST((left - right).norm() < 1e-4 * (1 + right.norm()), "node " << k << ": " << left.transpose()
                                                                            << " against " << right.transpose());
    }
  }
  // The same curve of one scalar per node (as the anchors' energies are interpolated): the parabola too.
  typedef Eigen::Matrix<double, 1, 1> Scalar;
  internal::Node_curve<Scalar> scalar;
  for(double t : {0.8, 0.1, 0.35}) scalar.insert(t, {Scalar::Constant(parabola(t, 0).x())});
  for(int j = 1; j < 80; ++j) {
    const double t = j / 80.0;
    std::vector<Scalar> value(1, Scalar::Constant(0.5));
    scalar.add_to(t, value);
    BOOST_TEST(std::abs(value[0][0] - 0.5 - parabola(t, 0).x()) < 1e-14, "t = " << t);
  }
  // The order of insertion does not matter, bit for bit.
  const internal::Correction_curve sorted = parabola_curve(eighths({1, 2, 3, 4, 5, 6, 7}), n);
  for(double t : {0.05, 0.3, 0.5, 0.77, 0.99}) {
    const std::vector<V3> a = curve_at(curve, t, n), b = curve_at(sorted, t, n);
    for(std::size_t v = 0; v < n; ++v) BOOST_TEST((a[v] - b[v]).norm() == 0.0, "t = " << t);
  }
}

BOOST_AUTO_TEST_CASE(the_parallel_loop_runs_every_task_once_and_rethrows_the_lowest_failure)
{
  for(std::size_t threads : {0, 1, 2, 3, 8}) {
    std::vector<std::atomic<int> > calls(5);
    std::vector<std::thread::id> by(5);
    internal::parallel_for(5, threads, [&](std::size_t i) {
      ++calls[i];
      by[i] = std::this_thread::get_id();
    });
    for(std::size_t i = 0; i < 5; ++i) BOOST_TEST(calls[i] == 1, threads << " threads, task " << i);
    if(threads <= 1)  // the calling thread alone
      for(std::size_t i = 0; i < 5; ++i) BOOST_TEST((by[i] == std::this_thread::get_id()));
  }
  for(std::size_t threads : {1, 2, 4}) {
    std::vector<std::atomic<int> > calls(6);
    std::string message;
    try {
      internal::parallel_for(6, threads, [&](std::size_t i) {
        ++calls[i];
        if(i == 4 || i == 1) throw std::runtime_error("task " + std::to_string(i));
      });
    } catch(const std::runtime_error& e) {
      message = e.what();
    }
    BOOST_TEST(message == "task 1", threads << " threads");
    for(std::size_t i = 0; i < 6; ++i) BOOST_TEST(calls[i] == 1, threads << " threads, task " << i);
  }
}

BOOST_AUTO_TEST_CASE(a_thread_team_runs_every_part_once_a_step)
{
  const bool parallel = internal::runs_in_parallel<CGAL::Parallel_if_available_tag>();
  const std::thread::id main_thread = std::this_thread::get_id();
  for(std::size_t threads : {0, 1, 2, 3}) {
    internal::Thread_team<> team(threads);
    BOOST_TEST(team.parts() == (parallel ? std::max<std::size_t>(threads, 1) : 1u));
    std::vector<std::atomic<int> > calls(team.parts());
    std::atomic<bool> parts_right(true), elsewhere(false);  // set by the parts: Boost.Test is for this thread
    for(int step = 1; step <= 200; ++step) {
      team.run([&](std::size_t part, std::size_t parts) {
        if(parts != team.parts()) parts_right = false;
        ++calls[part];
        if(std::this_thread::get_id() != main_thread) elsewhere = true;
      });
      BOOST_REQUIRE(parts_right);
      for(std::size_t part = 0; part < team.parts(); ++part)
        BOOST_REQUIRE_MESSAGE(calls[part] == step, threads << " threads, part " << part << ", step " << step);
    }
    // one part: the calling thread's (with more, TBB's threads take parts when they are free: not checked here,
    // a speed matter measured by the benchmarks)
    if(team.parts() == 1) BOOST_TEST(!elsewhere);
  }
  // Sequential_tag: the calling thread only, whatever the number asked for
  internal::Thread_team<CGAL::Sequential_tag> alone(4);
  BOOST_TEST(alone.parts() == 1u);
}

BOOST_AUTO_TEST_CASE(a_fit_on_several_threads_is_the_same_bit_for_bit)
{
  // The same problem as above, the fit's products and solves shared by 1 to 4 threads.
  Problem p(perturbed_icosahedron(7), quarter_turn);
  const auto lengths = p.terms.lengths_at(0.5), angles = p.terms.angles_at(0.5);
  Fit::Options options;
  options.max_iterations = 6;
  options.max_cg_iterations = 40;
  std::vector<V3> alone = noisy_positions(p.mesh, 8);
  const Fit::Report one = p.fit.fit(lengths, angles, alone, options);
  BOOST_TEST(one.energy < 0.1 * one.start_energy);
  for(std::size_t threads : {2, 3, 4}) {
    options.number_of_threads = threads;
    std::vector<V3> x = noisy_positions(p.mesh, 8);
    const Fit::Report shared = p.fit.fit(lengths, angles, x, options);
    BOOST_TEST(shared.energy == one.energy, threads << " threads");
    BOOST_TEST(shared.cg_iterations == one.cg_iterations, threads << " threads");
    for(std::size_t v = 0; v < x.size(); ++v) BOOST_TEST((x[v] - alone[v]).norm() == 0.0);
  }
}

namespace {

// The Laplacian of `components` triangulated grids of size x size vertices, with random edge weights, made definite
// as the fit's preconditioner is (a tiny multiple of the diagonal added).
std::vector<Eigen::Triplet<double> > grid_laplacian(int size, int components, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  std::vector<Eigen::Triplet<double> > entries;
  const int n = components * size * size;
  std::vector<double> diagonal(std::size_t(n), 0.0);
  auto edge = [&](int i, int j) {
    const double w = weight(random);
    entries.emplace_back(i, j, -w);
    entries.emplace_back(j, i, -w);
    diagonal[std::size_t(i)] += w;
    diagonal[std::size_t(j)] += w;
  };
  for(int c = 0; c < components; ++c)
    for(int y = 0; y < size; ++y)
      for(int x = 0; x < size; ++x) {
        const int v = (c * size + y) * size + x;
        if(x + 1 < size) edge(v, v + 1);
        if(y + 1 < size) edge(v, v + size);
        if(x + 1 < size && y + 1 < size) edge(v, v + size + 1);
      }
  for(int v = 0; v < n; ++v) entries.emplace_back(v, v, (1 + 1e-8) * diagonal[std::size_t(v)]);
  return entries;
}

} // namespace

BOOST_AUTO_TEST_CASE(the_preconditioner_solves_by_subtrees_as_a_direct_solve_does)
{
  typedef internal::Sparse_factorization<CGAL::Isometric_morphing::Default_solver_traits> Factorization;
  for(int components : {1, 2}) {
    const int size = 60;
    const std::size_t n = std::size_t(components * size * size);
    const std::vector<Eigen::Triplet<double> > entries = grid_laplacian(size, components, 11);
    Factorization split;
    BOOST_REQUIRE(split.factor(n, entries, 0, true));
    // two subtrees of at least a third of the columns each, and a top of a few percent
    const std::array<std::size_t, 2> ends = split.subtree_ends();
    BOOST_TEST(3 * ends[0] >= n);
    BOOST_TEST(3 * (ends[1] - ends[0]) >= n);
    BOOST_TEST(10 * (n - ends[1]) <= n);
    // against Eigen's LDL^T, column by column, each solution minus its mean
    const Eigen::Index size_n = Eigen::Index(n);
    Eigen::SparseMatrix<double> matrix(size_n, size_n);
    matrix.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > direct(matrix);
    BOOST_REQUIRE(direct.info() == Eigen::Success);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> coordinate(-1, 1);
    Eigen::VectorXd r(3 * n);
    for(Eigen::Index i = 0; i < r.size(); ++i) r[i] = coordinate(random);
    Eigen::VectorXd expected(3 * n);
    for(int c = 0; c < 3; ++c) {
      Eigen::VectorXd column(size_n);
      for(std::size_t v = 0; v < n; ++v) column[Eigen::Index(v)] = r[Eigen::Index(3 * v + c)];
      const Eigen::VectorXd solution = direct.solve(column);
      for(std::size_t v = 0; v < n; ++v) expected[Eigen::Index(3 * v + c)] = solution[Eigen::Index(v)] - solution.mean();
    }
    Eigen::VectorXd alone(3 * n);
    internal::Thread_team<> one(1);
    split.solve_points(r, alone, one);
    BOOST_TEST((alone - expected).norm() <= 1e-9 * expected.norm(), components << " components");
    // the same bits on more threads
    for(std::size_t threads : {2, 3}) {
      internal::Thread_team<> team(threads);
      Eigen::VectorXd shared(3 * n);
      split.solve_points(r, shared, team);
      BOOST_TEST((shared - alone).cwiseAbs().maxCoeff() == 0.0, threads << " threads, " << components << " components");
    }
    // unsplit: the whole factor in one subtree, the same solution to rounding
    Factorization whole;
    BOOST_REQUIRE(whole.factor(n, entries));
    BOOST_TEST((whole.subtree_ends() == std::array<std::size_t, 2>{n, n}));
    Eigen::VectorXd unsplit(3 * n);
    whole.solve_points(r, unsplit, one);
    BOOST_TEST((unsplit - expected).norm() <= 1e-9 * expected.norm());
  }
}
