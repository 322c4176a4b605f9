// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_FIT_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_FIT_H

#include <CGAL/Isometric_morphing/internal/Parallel_for.h>
#include <CGAL/Isometric_morphing/internal/Setup_progress.h>
#include <CGAL/Isometric_morphing/internal/Sparse_factorization.h>
#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Thrown when the Gauss-Newton fit cannot evaluate its energy (a degenerate face or a non-finite coordinate in
// the start), instead of returning a garbage frame.
class Gauss_newton_failure : public std::runtime_error
{
public:
  explicit Gauss_newton_failure(const std::string& message) : std::runtime_error(message) {}
};

// The Gauss-Newton fit's parameters.
struct Gauss_newton_options
{
  double bending_weight = 0.1;       // w
  int max_iterations = 8;            // Levenberg-Marquardt steps (accepted or not)
  int max_cg_iterations = 15;        // per step
  double cg_tolerance = 0.05;        // relative residual of the step's linear system (inexact Newton)
  double relative_decrease = 1e-4;   // stop when a step lowers E by less than this fraction
  int max_rejections_in_a_row = 3;   // stop after this many rejected steps in a row (0: no limit; see fit())
  double good_start_energy = 0;      // a start whose E is at most this is returned unchanged
  double exact_mean_square = 1e-20;  // a start whose mean squared residual is below this is returned unchanged
  std::size_t number_of_threads = 1; // of one fit's products and solves (the same result for any number)
  const Setup_progress* progress = nullptr;  // a setup's fit checks in at every step (it may be cancelled)
};

// Minimizes the isometric energy over vertex positions x (dense indices): the relative edge-length errors and
// the dihedral-angle errors weighted by w, against their targets,
//
//   E(x) = sum_edges ((|x_j - x_i| - l_e) / l_e)^2 + w^2 sum_hinges wrap(theta_h(x) - Theta_h)^2,
//
// theta_h the signed dihedral angle of an interior edge, atan2((n_f x n_g) . e, n_f . n_g), with the edge a -> b
// oriented as in its face f = (a, b, c) and g = (b, a, d) the face on the other side.
//
// Levenberg-Marquardt: each step solves (J^T J + lambda D) dx = -J^T r inexactly by conjugate gradients, J^T J
// applied matrix-free (no factorization per step). The preconditioner is a Laplacian with edge weights 1 / l_e^2
// (the scale of the length terms), one block per coordinate, factored once by the constructor; D is its
// diagonal. J is kept in single precision: it only shapes the steps, and the products, most of a fit's time,
// read less memory; E and its gradient J^T r are evaluated in double precision (see Linearization). A step that
// does not lower E is shortened twice (to half, then a quarter) before lambda is raised 8x; after three such
// rejected steps in a row the fit stops (Options::max_rejections_in_a_row). The energy is
// invariant under rigid motions: the damping lambda D makes the step's system definite (the gauge), and the
// gradient has no rigid component, so the result stays where the start is.
//
// The constructor does the per-mesh work; fit() is const and uses only its own buffers, so frames can be
// computed in parallel, each deterministic. One fit can also use several threads (Options::number_of_threads):
// J^T J v by vertices (each vertex sums its terms in one fixed order) and the preconditioner's solves by two
// subtrees of its factor (Sparse_factorization::solve_points()), so that its result is the same bit for bit.
template <class SolverTraits = Default_solver_traits>
class Gauss_newton_fit
{
public:
  typedef Eigen::Vector3d Vector3;
  typedef std::array<std::uint32_t, 2> Edge;   // (i, j)
  typedef std::array<std::uint32_t, 4> Hinge;  // (a, b, c, d): faces (a, b, c) and (b, a, d)

  typedef Gauss_newton_options Options;

  struct Report
  {
    double start_energy = 0, energy = 0;
    int iterations = 0, cg_iterations = 0, rejected_steps = 0;
  };

  Gauss_newton_fit() = default;

  // `preconditioner_lengths` (one per edge, > 0) weigh the preconditioner: lengths of the mesh near the frames'.
  Gauss_newton_fit(std::size_t number_of_vertices, const std::vector<Edge>& edges, const std::vector<Hinge>& hinges,
                   const std::vector<double>& preconditioner_lengths, const Options& options = Options())
    : m_n(number_of_vertices), m_edges(edges), m_hinges(hinges), m_options(options)
  {
    // The rows of J (residuals_and_jacobian()) are Eigen's int indices.
    if(double(edges.size()) + double(hinges.size()) >= 2147483648.0)
      throw Gauss_newton_failure("the mesh has too many edges (at most about a billion)");
    std::vector<Eigen::Triplet<double> > entries;
    entries.reserve(4 * edges.size() + m_n);
    m_diagonal.assign(m_n, 0.0);
    for(std::size_t k = 0; k < edges.size(); ++k) {
      const double weight = 1.0 / (preconditioner_lengths[k] * preconditioner_lengths[k]);
      const std::uint32_t i = edges[k][0], j = edges[k][1];
      m_diagonal[i] += weight;
      m_diagonal[j] += weight;
      entries.emplace_back(i, j, -weight);
      entries.emplace_back(j, i, -weight);
    }
    // The Laplacian is singular (translations): a tiny multiple of the diagonal makes it definite; the
    // preconditioned residual's mean is then projected out.
    for(std::size_t v = 0; v < m_n; ++v) {
      if(!(m_diagonal[v] > 0))
        throw Gauss_newton_failure("vertex " + std::to_string(v) + " is on no edge");
      entries.emplace_back(v, v, (1 + 1e-8) * m_diagonal[v]);
    }
    if(!m_preconditioner.factor(m_n, entries, 0, /* for_two_threads = */ true))
      throw Gauss_newton_failure("the factorization of the preconditioner failed");
  }

  // The signed dihedral angle of the hinge (a, b, c, d) as in the class comment; +infinity if a face is
  // degenerate (no angle).
  static double dihedral_angle(const Vector3& a, const Vector3& b, const Vector3& c, const Vector3& d)
  {
    const Vector3 e = b - a;
    const Vector3 n_f = e.cross(c - a), n_g = (a - b).cross(d - b);
    if(!(n_f.squaredNorm() > 0 && n_g.squaredNorm() > 0))
      return HUGE_VAL;
    return std::atan2(n_f.cross(n_g).dot(e), n_f.dot(n_g) * e.norm());
  }

  const Options& options() const { return m_options; }
  void set_options(const Options& options) { m_options = options; }

  // E at x for the targets (lengths by edge, angles by hinge); +infinity if a face is degenerate.
  double energy(const std::vector<double>& lengths, const std::vector<double>& angles,
                const std::vector<Vector3>& x) const
  {
    return energy(lengths, angles, x, m_options.bending_weight);
  }

private:
  double energy(const std::vector<double>& lengths, const std::vector<double>& angles, const std::vector<Vector3>& x,
                double w) const
  {
    double sum = 0;
    for(std::size_t k = 0; k < m_edges.size(); ++k) {
      const double r = length_residual(k, lengths, x);
      sum += r * r;
    }
    for(std::size_t h = 0; h < m_hinges.size(); ++h) {
      const double s = w * angle_residual(h, angles, x);
      sum += s * s;
    }
    return std::isfinite(sum) ? sum : HUGE_VAL;
  }

public:
  // The residual vector r (edges, then hinges, times w) and its Jacobian (rows of r, 3 columns per vertex).
  void residuals_and_jacobian(const std::vector<double>& lengths, const std::vector<double>& angles,
                              const std::vector<Vector3>& x, Eigen::VectorXd& r,
                              Eigen::SparseMatrix<double>& jacobian) const
  {
    const std::size_t m = m_edges.size();
    r.resize(m + m_hinges.size());
    std::vector<Eigen::Triplet<double> > entries;
    for(std::size_t k = 0; k < m; ++k) {
      Vector3 g;
      r[k] = edge_row(k, lengths, x, g);
      for(int c = 0; c < 3; ++c) {
        entries.emplace_back(k, 3 * m_edges[k][1] + c, g[c]);
        entries.emplace_back(k, 3 * m_edges[k][0] + c, -g[c]);
      }
    }
    for(std::size_t h = 0; h < m_hinges.size(); ++h) {
      Vector3 g[4];
      r[m + h] = hinge_row(h, angles, x, m_options.bending_weight, g);
      for(int corner = 0; corner < 4; ++corner)
        for(int c = 0; c < 3; ++c) entries.emplace_back(m + h, 3 * m_hinges[h][corner] + c, g[corner][c]);
    }
    jacobian.resize(r.size(), 3 * m_n);
    jacobian.setFromTriplets(entries.begin(), entries.end());
  }

  // Moves x (the start on entry) to a lower E; returns the energies and the work done.
  Report fit(const std::vector<double>& lengths, const std::vector<double>& angles, std::vector<Vector3>& x) const
  {
    return fit(lengths, angles, x, m_options);
  }

  // The same with other options (the bending weight included).
  Report fit(const std::vector<double>& lengths, const std::vector<double>& angles, std::vector<Vector3>& x,
             const Options& options) const
  {
    Report report;
    report.start_energy = report.energy = energy(lengths, angles, x, options.bending_weight);
    if(!(report.energy < HUGE_VAL))
      throw Gauss_newton_failure("the start frame has a degenerate face or a non-finite coordinate");
    const double residual_count = double(m_edges.size() + m_hinges.size());
    if(report.energy <= options.exact_mean_square * residual_count || report.energy <= options.good_start_energy)
      return report;  // already a minimum (an exact case) or close enough to one: unchanged

    // This thread's buffers, named by references: the team's other threads run lambdas that must see these, not
    // their own thread-local ones.
    thread_local Linearization lin_buffer;
    thread_local Eigen::VectorXd gradient_buffer, step_buffer;
    thread_local std::vector<Vector3> trial_buffer;
    Linearization& lin = lin_buffer;
    Eigen::VectorXd &gradient = gradient_buffer, &step = step_buffer;
    std::vector<Vector3>& trial = trial_buffer;
    Thread_team<> team(options.number_of_threads);
    double lambda = 1e-3;
    int rejections_in_a_row = 0;
    for(int it = 0; it < options.max_iterations; ++it) {
      if(options.progress) options.progress->check();
      ++report.iterations;
      linearize(lengths, angles, x, options.bending_weight, lin, gradient);
      report.cg_iterations += solve_step(lin, lambda, gradient, options, team, step);
      trial.resize(m_n);
      for(std::size_t v = 0; v < m_n; ++v) trial[v] = x[v] - step.segment<3>(3 * v);
      double trial_energy = energy(lengths, angles, trial, options.bending_weight);
      // A step that does not lower E is tried at half and a quarter of its length first: an evaluation of E
      // costs about one conjugate-gradient iteration, a new solve with more damping tens.
      for(double scale = 0.5; !(trial_energy < report.energy) && scale >= 0.25; scale /= 2) {
        for(std::size_t v = 0; v < m_n; ++v) trial[v] = x[v] - scale * step.segment<3>(3 * v);
        trial_energy = energy(lengths, angles, trial, options.bending_weight);
      }
      if(trial_energy < report.energy) {
        const double decrease = report.energy - trial_energy;
        x.swap(trial);
        report.energy = trial_energy;
        lambda = std::max(lambda / 4, 1e-8);
        rejections_in_a_row = 0;
        if(decrease < options.relative_decrease * trial_energy)
          break;
      } else {
        ++report.rejected_steps;
        lambda *= 8;
        if(lambda > 1e8) break;  // no step lowers E: x is as good as this iteration gets
        // Steps rejected in a row: mostly a sliver face next to x that a step would flip (its normal turns over,
        // and the dihedral errors of its edges jump by about pi: an in-plane motion the linearization does not
        // see). The damping then grows by orders of magnitude before a step passes, and those steps lower E by
        // little: on the cheburashka the first anchor's last 13 steps (10 of them rejected, 702 of its 1562
        // conjugate-gradient iterations) lowered E by 0.08%.
        if(++rejections_in_a_row == options.max_rejections_in_a_row) break;
      }
    }
    return report;
  }

private:
  // J at x for the steps' systems, in single precision (J^T J + lambda D is as symmetric for the rounded J): for
  // edge k, its residual's gradient with respect to x_j (x_i's is its opposite); for hinge h, one gradient per
  // corner, after the edges.
  struct Linearization
  {
    std::vector<Eigen::Vector3f> gradient;
  };

  double length_residual(std::size_t k, const std::vector<double>& lengths, const std::vector<Vector3>& x) const
  {
    return ((x[m_edges[k][1]] - x[m_edges[k][0]]).norm() - lengths[k]) / lengths[k];
  }

  double angle_residual(std::size_t h, const std::vector<double>& angles, const std::vector<Vector3>& x) const
  {
    const Hinge& q = m_hinges[h];
    return std::remainder(dihedral_angle(x[q[0]], x[q[1]], x[q[2]], x[q[3]]) - angles[h], 2 * CGAL_PI);
  }

  // Edge k's residual at x; `gradient` its gradient with respect to x_j.
  double edge_row(std::size_t k, const std::vector<double>& lengths, const std::vector<Vector3>& x,
                  Vector3& gradient) const
  {
    const Vector3 d = x[m_edges[k][1]] - x[m_edges[k][0]];
    const double length = d.norm();
    gradient = d / (length * lengths[k]);
    return (length - lengths[k]) / lengths[k];
  }

  // Hinge h's residual at x (w times its angle's error); `g` its gradients by corner.
  double hinge_row(std::size_t h, const std::vector<double>& angles, const std::vector<Vector3>& x, double w,
                   Vector3 (&g)[4]) const
  {
    const Hinge& q = m_hinges[h];
    const Vector3 &a = x[q[0]], &b = x[q[1]], &c = x[q[2]], &d = x[q[3]];
    const Vector3 e = b - a;
    const Vector3 n_f = e.cross(c - a), n_g = (a - b).cross(d - b);
    const double e_length = e.norm();
    const double theta = std::atan2(n_f.cross(n_g).dot(e), n_f.dot(n_g) * e_length);
    // The dihedral angle's gradient (Bridson et al. 2003): the wing vertices move along their face normals,
    // scaled by one over their heights; the edge's ends share the opposite so that translations change nothing.
    const Vector3 u_f = n_f / n_f.squaredNorm(), u_g = n_g / n_g.squaredNorm();
    const Vector3 unit = e / e_length;
    g[2] = -w * e_length * u_f;
    g[3] = -w * e_length * u_g;
    g[0] = -w * ((c - b).dot(unit) * u_f + (d - b).dot(unit) * u_g);
    g[1] = w * ((c - a).dot(unit) * u_f + (d - a).dot(unit) * u_g);
    return w * std::remainder(theta - angles[h], 2 * CGAL_PI);
  }

  // J at x into `lin`, and the gradient J^T r (each vertex sums its terms from zero in the order of J's rows).
  void linearize(const std::vector<double>& lengths, const std::vector<double>& angles,
                 const std::vector<Vector3>& x, double w, Linearization& lin, Eigen::VectorXd& gradient) const
  {
    const std::size_t m = m_edges.size();
    lin.gradient.resize(m + 4 * m_hinges.size());
    gradient.setZero(3 * m_n);
    for(std::size_t k = 0; k < m; ++k) {
      Vector3 g;
      const double r = edge_row(k, lengths, x, g);
      lin.gradient[k] = g.cast<float>();
      const Vector3 term = r * g;
      gradient.segment<3>(3 * m_edges[k][1]) += term;
      gradient.segment<3>(3 * m_edges[k][0]) -= term;
    }
    for(std::size_t h = 0; h < m_hinges.size(); ++h) {
      Vector3 g[4];
      const double r = hinge_row(h, angles, x, w, g);
      for(int c = 0; c < 4; ++c) {
        lin.gradient[m + 4 * h + c] = g[c].cast<float>();
        gradient.segment<3>(3 * m_hinges[h][c]) += r * g[c];
      }
    }
  }

  // The range [begin, end) of `count` items that is part `part` of `parts`.
  static std::pair<std::size_t, std::size_t> share(std::size_t count, std::size_t part, std::size_t parts)
  {
    return {count * part / parts, count * (part + 1) / parts};
  }

  // q = J^T J v, the vertices of part `part` of `parts` (q sized by the caller), in one pass over J's rows: a
  // row's value of J v is spread to its vertices of the part at once. Each vertex sums its terms from zero in the
  // order of J's rows (the edges, then the hinges), so that the result is the same for any number of parts; a row
  // across parts is evaluated by each.
  void apply_gauss_newton(const Linearization& lin, const Eigen::VectorXd& v, Eigen::VectorXd& q, std::size_t part,
                          std::size_t parts) const
  {
    const auto [first, end] = share(m_n, part, parts);
    auto in_part = [first = first, end = end](std::uint32_t vertex) { return first <= vertex && vertex < end; };
    q.segment(3 * first, 3 * (end - first)).setZero();
    const std::size_t m = m_edges.size();
    for(std::size_t k = 0; k < m; ++k) {
      const std::uint32_t i = m_edges[k][0], j = m_edges[k][1];
      if(!(in_part(i) || in_part(j))) continue;
      const Vector3 gradient = lin.gradient[k].template cast<double>();
      const Vector3 g = gradient.dot(v.segment<3>(3 * j) - v.segment<3>(3 * i)) * gradient;
      if(in_part(j)) q.segment<3>(3 * j) += g;
      if(in_part(i)) q.segment<3>(3 * i) -= g;
    }
    for(std::size_t h = 0; h < m_hinges.size(); ++h) {
      const Hinge& corners = m_hinges[h];
      if(!(in_part(corners[0]) || in_part(corners[1]) || in_part(corners[2]) || in_part(corners[3]))) continue;
      Vector3 g[4];
      double y = 0;
      for(int c = 0; c < 4; ++c) {
        g[c] = lin.gradient[m + 4 * h + c].template cast<double>();
        y += g[c].dot(v.segment<3>(3 * corners[c]));
      }
      for(int c = 0; c < 4; ++c)
        if(in_part(corners[c])) q.segment<3>(3 * corners[c]) += y * g[c];
    }
  }

  // Solves (J^T J + lambda D) step = gradient by preconditioned conjugate gradients from 0; returns the number of
  // iterations.
  int solve_step(const Linearization& lin, double lambda, const Eigen::VectorXd& gradient, const Options& options,
                 Thread_team<>& team, Eigen::VectorXd& step) const
  {
    thread_local Eigen::VectorXd buffers[4];  // of this thread, named by references (see fit())
    Eigen::VectorXd &r = buffers[0], &z = buffers[1], &p = buffers[2], &q = buffers[3];
    step.setZero(3 * m_n);
    r = gradient;
    z.resize(3 * m_n);
    q.resize(3 * m_n);
    m_preconditioner.solve_points(r, z, team);  // z = M^-1 r, the translation part removed
    p = z;
    double rz = r.dot(z);
    const double stop = options.cg_tolerance * gradient.norm();
    int it = 0;
    while(it < options.max_cg_iterations) {
      ++it;
      team.run([&](std::size_t part, std::size_t parts) { apply_gauss_newton(lin, p, q, part, parts); });
      for(std::size_t v = 0; v < m_n; ++v) q.segment<3>(3 * v) += lambda * m_diagonal[v] * p.segment<3>(3 * v);
      const double alpha = rz / p.dot(q);
      step += alpha * p;
      r -= alpha * q;
      if(r.norm() <= stop) break;
      m_preconditioner.solve_points(r, z, team);
      const double rz_next = r.dot(z);
      p = z + (rz_next / rz) * p;
      rz = rz_next;
    }
    return it;
  }

  std::size_t m_n = 0;
  std::vector<Edge> m_edges;
  std::vector<Hinge> m_hinges;
  Options m_options;
  std::vector<double> m_diagonal;  // D, one per vertex (the same for its three coordinates)
  Sparse_factorization<SolverTraits> m_preconditioner;  // the Laplacian M
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_FIT_H
